//! The discs and how each moves between contacts: the disc store, the forces on a disc, the
//! integrators that advance it, and the stability limits of each method.

pub mod forces;
pub mod integrators;
pub mod stability;
pub mod store;
