//! A run that blew up: what was seen, where, and a dt that would be stable.

use crate::config::param::Param;
use crate::dynamics::integrators::Integrator;
use std::fmt;

/// A run that blew up: the step, disc and integrator where it was detected.
#[derive(Clone, Debug, PartialEq)]
pub struct BlowUp {
    /// The step where it was detected (1 = the first step).
    pub step: u64,
    /// The id of the first disc with a non-finite state, or of the disc with the most kinetic
    /// energy.
    pub disc: usize,
    /// The integrator in use.
    pub integrator: Integrator,
    /// The time step in seconds.
    pub dt_s: f64,
    /// What was seen.
    pub kind: BlowUpKind,
    /// A dt that would be stable for the scene ([`crate::dynamics::stability::stable_dt_s`]).
    pub suggested_dt_s: f64,
}

/// How a run blew up.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BlowUpKind {
    /// A position or velocity stopped being finite.
    NonFinite,
    /// The energy balance E_kin + E_pot + E_diss moved by more than [`RUNAWAY_FACTOR`] times
    /// the initial energy scale E_kin + |E_pot|; carries that ratio.
    Runaway(f64),
}

/// The energy change, in units of the initial energy scale, that counts as a runaway. No
/// stable run comes near it: explicit Euler on an orbit drifts by 0.45 over 20 s, while an
/// unstable dt grows the energy by factors of 10⁴ and more within a few steps.
pub const RUNAWAY_FACTOR: f64 = 1e3;

impl fmt::Display for BlowUp {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let what = match self.kind {
            BlowUpKind::NonFinite => "the state became non-finite".to_owned(),
            BlowUpKind::Runaway(ratio) => {
                format!("the energy ran away ({ratio:.2e} times its initial scale)")
            }
        };
        write!(
            f,
            "{what} at step {} (disc {}, integrator {}, dt {} s); try {} {:.2e}, or {} to record it anyway",
            self.step,
            self.disc,
            self.integrator,
            self.dt_s,
            Param::Dt,
            self.suggested_dt_s,
            Param::AllowBlowup
        )
    }
}

impl std::error::Error for BlowUp {}

/// A disc, by storage index, whose state stopped being finite within a step.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) struct NonFinite(pub(super) usize);
