//! `discs`: 2D discs in a box, simulated the way the computer-animation lecture "Taylor series
//! in practice" teaches it, and recorded to Rerun `.rrd` files.
//!
//! The pieces, in the order a frame flows through them:
//! - [`param`]: the parameter table, every scene parameter's flag, file key, unit and range
//!   declared once;
//! - [`scenes`]: the table of named scenes, each built from plain [`scenes::SceneParams`];
//! - [`store`]: the discs, one array per property;
//! - [`world`]: the discs, forces, walls and integrator of one run, and one [`world::World::step`];
//! - [`energy`]: the energy ledger (kinetic, potential, dissipated) and the drift;
//! - [`parallel`]: when work runs on every core, and the ordered chunk map that keeps results
//!   bit-identical whatever the number of threads;
//! - [`forces`] and [`integrators`]: one file per force and per method;
//! - [`walls`]: reflection that keeps every disc inside the box;
//! - [`collide`]: disc–disc contacts, with a neighbour-list broadphase built on a uniform grid;
//! - [`thermo`]: a force-free gas's temperature, pressure (virial and walls) and Z;
//! - [`granular`]: a gas that loses energy or falls: its granular temperature, dissipation
//!   rate and density against height beside the barometric law;
//! - [`lecture`]: `discs lecture`, the lecture in one recording, a tab per chapter;
//! - [`simulate`]: the one loop, reporting frames to an [`simulate::Observer`];
//! - [`stability`]: each integrator's stability limits and the warning for a dt past them;
//! - [`record`]: the Rerun observer, the default layout and the parameters document;
//! - [`output`]: where a recording goes (file, device, FIFO, stdout, viewer), owned from open
//!   to finish;
//! - [`rrd`]: reading a recording back;
//! - [`lab`]: the accuracy lab behind `discs accuracy`;
//! - [`fit`]: the least-squares line the lab, the sweeps and the tests fit;
//! - [`fingerprint`]: a bit-level fingerprint of the scenes' final states, the golden test's;
//! - [`mod@bench`]: the speed and memory benchmark behind `discs bench`;
//! - [`table`] and [`gendoc`]: the tables and generated blocks of the guides.

pub mod bench;
pub mod collide;
pub mod energy;
pub mod error;
pub mod fingerprint;
pub mod fit;
pub mod forces;
pub mod gendoc;
pub mod granular;
pub mod integrators;
pub mod interrupt;
pub mod lab;
pub mod lecture;
pub mod output;
pub mod parallel;
pub mod param;
#[cfg(test)]
mod readme;
pub mod record;
pub mod rrd;
pub mod scenes;
pub mod simulate;
pub mod stability;
pub mod store;
pub mod sweep;
pub mod table;
pub mod thermo;
pub mod walls;
pub mod world;
