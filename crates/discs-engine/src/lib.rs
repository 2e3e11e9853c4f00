//! `discs-engine`: the physics of `discs`, 2D discs in a box the way the computer-animation
//! lecture "Taylor series in practice" teaches it, with no recording attached. It depends on
//! neither Rerun nor a command line; the `discs` crate builds its scenes, recordings and tools
//! on top of it.
//!
//! A disc dropped in a 10 m box with gravity, stepped for 10 s of velocity Verlet, and its
//! energy ledger read back:
//!
//! ```
//! use discs_engine::forces::{Body, ForceSet, Gravity};
//! use discs_engine::{glam::DVec2, integrators::Integrator, world::World};
//!
//! let forces = ForceSet { gravity: Some(Gravity { g_m_s2: 9.81 }), ..ForceSet::default() };
//! let body = Body { mass_kg: 1.0, radius_m: 0.25 };
//! let start = (DVec2::new(5.0, 5.0), DVec2::new(4.0, 3.0));
//! let mut world = World::one_disc(forces, (Integrator::Verlet, 1e-3), 10.0, start, body);
//! let before = world.energy();
//! for _ in 0..10_000 {
//!     world.step()?;
//! }
//! let after = world.energy();
//! println!("t = {} s: E_kin {:.6} J, E_pot {:.6} J", world.time_s(), after.kinetic_j, after.potential_j);
//! assert!(after.drift_from(&before).abs() < 1e-6, "drift {:e}", after.drift_from(&before));
//! # Ok::<(), discs_engine::world::BlowUp>(())
//! ```
//!
//! The pieces, in the order a step flows through them:
//! - [`param`]: the parameter table, every scene parameter's flag, file key, unit and range
//!   declared once, and the [`error::InputError`] that names one;
//! - [`values`]: what values a parameter takes, and how its range is stated;
//! - [`store`]: the discs, one array per property;
//! - [`world`]: the discs, forces, walls and integrator of one run, and one [`world::World::step`];
//! - [`forces`] and [`integrators`]: one file per force and per method;
//! - [`walls`]: reflection that keeps every disc inside the box;
//! - [`collide`]: disc–disc contacts, with a neighbour-list broadphase built on a uniform grid,
//!   and sleeping discs;
//! - [`parallel`]: when work runs on every core, and the ordered chunk map that keeps results
//!   bit-identical whatever the number of threads;
//! - [`energy`]: the energy ledger (kinetic, potential, dissipated) and the drift;
//! - [`thermo`] and [`granular`]: a gas's temperature, pressure and Z; a dissipating or falling
//!   gas's granular temperature and density against height;
//! - [`simulate`]: the one loop, reporting frames to an [`simulate::Observer`];
//! - [`stability`]: each integrator's stability limits and the warning for a dt past them.

pub mod collide;
pub mod energy;
pub mod error;
pub mod forces;
pub mod granular;
pub mod integrators;
pub mod parallel;
pub mod param;
pub mod simulate;
pub mod stability;
pub mod store;
pub mod thermo;
pub mod values;
pub mod walls;
pub mod world;

/// The vector type of every position and velocity, re-exported so that a user of the engine
/// names the same `glam` version it was built with.
pub use glam;
