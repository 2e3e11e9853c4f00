//! What an integrator carries for one disc from step to step.

use super::ias15::Warm;
use glam::DVec2;

/// What one disc's integrator carries from one step to the next, for the methods that keep
/// something ([`super::Integrator::keeps_memory`]). A world holds one per disc and makes it
/// [`Default`] (cold) wherever the state changes outside the integrator: a bounce, a contact.
/// IAS15's state is boxed, so that a world of Blanes–Moan discs keeps 24 bytes a disc, not
/// the 200 of IAS15's polynomial.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum Memory {
    /// Nothing carried: the first step, or after a bounce or a contact.
    #[default]
    Cold,
    /// IAS15's last force polynomial and next sub-step length.
    Ias15(Box<Warm>),
    /// The Blanes–Moan methods' last force, at the position the step ended at: the first kick
    /// of the next step uses it instead of evaluating it again (first same as last).
    LastAccel(DVec2),
}

impl Memory {
    /// Run `step` with IAS15's state from this memory (cold if it holds none), and keep it.
    pub(super) fn with_ias15<T>(
        memory: Option<&mut Memory>,
        step: impl FnOnce(Option<&mut Warm>) -> T,
    ) -> T {
        let Some(m) = memory else {
            return step(None);
        };
        let mut warm = match std::mem::take(m) {
            Memory::Ias15(warm) => warm,
            _ => Box::default(),
        };
        let out = step(Some(&mut warm));
        *m = Memory::Ias15(warm);
        out
    }

    /// Run `step` with the last force from this memory (none if it holds none), and keep the
    /// one it leaves.
    pub(super) fn with_last_accel<T>(
        memory: Option<&mut Memory>,
        step: impl FnOnce(Option<&mut Option<DVec2>>) -> T,
    ) -> T {
        let Some(m) = memory else {
            return step(None);
        };
        let mut last = match *m {
            Memory::LastAccel(a) => Some(a),
            _ => None,
        };
        let out = step(Some(&mut last));
        *m = last.map_or(Memory::Cold, Memory::LastAccel);
        out
    }
}
