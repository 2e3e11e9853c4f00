//! `discs-engine`: the physics of `discs`, 2D discs in a box the way the computer-animation
//! lecture "Taylor series in practice" teaches it, with no recording attached. It depends on
//! neither Rerun nor a command line; the `discs` crate builds its scenes, recordings and tools
//! on top of it.
//!
//! A disc dropped in a 10 m box with gravity, stepped for 10 s of velocity Verlet, and its
//! energy ledger read back:
//!
//! ```
//! use discs_engine::dynamics::forces::{Body, ForceSet, Gravity};
//! use discs_engine::{dynamics::integrators::Integrator, glam::DVec2, pipeline::world::World};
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
//! # Ok::<(), discs_engine::pipeline::world::BlowUp>(())
//! ```
//!
//! The rooms, a folder for each layer, from the ground up:
//! - [`config`]: the parameter table ([`config::param`]), every scene parameter's flag, file
//!   key, unit and range declared once, the values each takes ([`config::values`]), and the
//!   [`config::error::InputError`] that names a bad one;
//! - [`energy`]: the energy ledger (kinetic, potential, dissipated) and the drift;
//!   [`parallel`]: when work runs on every core, and the ordered chunk map that keeps results
//!   bit-identical whatever the number of threads;
//! - [`dynamics`]: the discs, one array per property ([`dynamics::store`]), and how one moves
//!   between contacts: [`dynamics::forces`] and [`dynamics::integrators`], one file per force
//!   and per method, and each integrator's stability limits ([`dynamics::stability`]);
//! - [`meters`]: a gas's temperature, pressure and Z ([`meters::thermo`]); a dissipating or
//!   falling gas's granular temperature and density against height ([`meters::granular`]);
//! - [`contact`]: the walls' reflection that keeps every disc inside the box
//!   ([`contact::walls`]), and disc–disc contacts ([`contact::collide`]), with a neighbour-list
//!   broadphase built on a uniform grid, events in time order and sleeping discs;
//! - [`pipeline`]: the discs, forces, walls and integrator of one run and its step
//!   ([`pipeline::world`]), and the one loop, reporting frames to an observer
//!   ([`pipeline::simulate`]).

pub mod config;
pub mod contact;
pub mod dynamics;
pub mod energy;
pub mod meters;
pub mod parallel;
pub mod pipeline;

/// The vector type of every position and velocity, re-exported so that a user of the engine
/// names the same `glam` version it was built with.
pub use glam;
