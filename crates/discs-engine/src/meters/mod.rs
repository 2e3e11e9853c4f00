//! What a run is measured by, without changing it: a gas's temperature, pressure and Z, and a
//! granular gas's temperature and density against height.

pub mod granular;
pub mod thermo;
