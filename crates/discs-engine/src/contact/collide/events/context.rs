//! What one step's event loop reads and returns: the step's start, its forces and length, and
//! what the contact stage did to the energy ledger.

use crate::contact::collide::dynamics::{Dynamics, StepStart};
use crate::dynamics::integrators::DiscState;

/// What the contact stage did to the energy ledger in one step.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Resolution {
    /// Kinetic energy removed by inelastic impacts and wall bounces, joules: goes into
    /// E_diss (it replaces the integrate stage's wall losses of the discs followed here).
    pub loss_j: f64,
    /// Potential energy changed by end-of-step overlap pushes and wall clamps, joules: not
    /// counted into E_diss, so the drift shows it.
    pub correction_j: f64,
}

/// Everything one step's event loop reads.
pub(super) struct Ctx<'a, 'b, D: Dynamics> {
    pub(super) start: &'a StepStart<'b>,
    pub(super) dynamics: &'a D,
    pub(super) dt_s: f64,
}

/// Disc `k`'s state at the start of the step.
pub(super) fn start_state(start: &StepStart<'_>, k: usize) -> DiscState {
    DiscState {
        pos_m: start.pos_m[k],
        vel_m_s: start.vel_m_s[k],
        dissipated_j: start.dissipated_j[k],
    }
}
