//! The one simulation loop, shared by the CLI, the examples and the tests.
//!
//! It knows nothing about Rerun: it hands frames to an [`Observer`]. The Rerun recorder is one
//! observer (the `discs` crate's `record::Recorder`); `()` is the no-op observer the tests use.

use crate::energy::Energy;
use crate::pipeline::world::checkpoint::{Checkpoint, RunOrigin};
use crate::pipeline::world::{BlowUpKind, World, RUNAWAY_FACTOR};
use glam::DVec2;

/// One logged frame.
#[derive(Clone, Copy, Debug)]
pub struct Frame<'a> {
    /// The run's label, unique within a scene (for example `verlet` or `mu_0.1`).
    pub run: &'a str,
    /// The world at this frame.
    pub world: &'a World,
    /// Its energies.
    pub energy: Energy,
    /// Relative drift (E − E0)/|E0| of E_kin + E_pot + E_diss; see [`Energy::drift_from`].
    pub drift: f64,
    /// Total momentum in kg·m/s.
    pub momentum_kg_m_s: DVec2,
    /// The contact stage's overlap corrections so far, ΔE_pot relative to |E0| (absolute
    /// when E0 = 0), like [`Frame::drift`]: the share of the drift that is not integrator
    /// error ([`Energy::correction_j`]).
    pub correction: f64,
}

/// Receives the frames of a run. Every method has a do-nothing default.
pub trait Observer {
    /// Called once before the first frame of a run.
    ///
    /// # Errors
    /// Any error stops the run and is returned by [`simulate`].
    fn begin_run(&mut self, _run: &str, _world: &World) -> anyhow::Result<()> {
        Ok(())
    }

    /// Called for step 0, every `log_every`-th step and the last step.
    ///
    /// # Errors
    /// Any error stops the run and is returned by [`simulate`].
    fn frame(&mut self, _frame: &Frame<'_>) -> anyhow::Result<()> {
        Ok(())
    }

    /// Asked before every step; `Some(signal)` stops the run there with
    /// [`Interrupted`]. Default: never stop.
    fn stop_signal(&mut self) -> Option<i32> {
        None
    }

    /// Steps between the checkpoints offered along a run of `world` (`--checkpoint-every`,
    /// at its dt), besides the one at its end and the one at a stop. Default: none along the
    /// run.
    fn checkpoint_every(&self, _world: &World) -> Option<u64> {
        None
    }

    /// Offered a checkpoint of the run: along it ([`Observer::checkpoint_every`]), at its end,
    /// and when a signal stops it. Its bytes are made only if asked for
    /// ([`RunState::bytes`]), so an observer that keeps none pays nothing.
    ///
    /// # Errors
    /// Any error stops the run and is returned by [`simulate`].
    fn checkpoint(&mut self, _state: &RunState<'_>) -> anyhow::Result<()> {
        Ok(())
    }
}

/// Why a checkpoint is offered.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CheckpointWhy {
    /// One of those every [`Observer::checkpoint_every`] steps.
    Along,
    /// The run has taken all its steps.
    End,
    /// A signal stopped the run at a step boundary.
    Stopped,
}

/// A run at a checkpoint, as offered to [`Observer::checkpoint`].
#[derive(Clone, Copy, Debug)]
pub struct RunState<'a> {
    /// The run's label.
    pub run: &'a str,
    /// Its world after its last step.
    pub world: &'a World,
    /// What its drift is measured from, and its largest drift so far.
    pub origin: RunOrigin,
    /// Why the checkpoint is offered.
    pub why: CheckpointWhy,
}

impl RunState<'_> {
    /// The checkpoint's bytes ([`Checkpoint::write`]).
    #[must_use]
    pub fn bytes(&self) -> Vec<u8> {
        Checkpoint::write(self.world, &self.origin)
    }
}

/// The no-op observer.
impl Observer for () {}

/// Two observers, each told everything in turn (the recorder and a progress bar, say).
impl<A: Observer, B: Observer> Observer for (A, B) {
    fn begin_run(&mut self, run: &str, world: &World) -> anyhow::Result<()> {
        self.0.begin_run(run, world)?;
        self.1.begin_run(run, world)
    }
    fn frame(&mut self, frame: &Frame<'_>) -> anyhow::Result<()> {
        self.0.frame(frame)?;
        self.1.frame(frame)
    }
    fn stop_signal(&mut self) -> Option<i32> {
        self.0.stop_signal().or_else(|| self.1.stop_signal())
    }
    fn checkpoint_every(&self, world: &World) -> Option<u64> {
        match (
            self.0.checkpoint_every(world),
            self.1.checkpoint_every(world),
        ) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        }
    }
    fn checkpoint(&mut self, state: &RunState<'_>) -> anyhow::Result<()> {
        self.0.checkpoint(state)?;
        self.1.checkpoint(state)
    }
}

/// An observer lent for one run, so its caller can read what it gathered afterwards.
impl<T: Observer> Observer for &mut T {
    fn begin_run(&mut self, run: &str, world: &World) -> anyhow::Result<()> {
        (**self).begin_run(run, world)
    }
    fn frame(&mut self, frame: &Frame<'_>) -> anyhow::Result<()> {
        (**self).frame(frame)
    }
    fn stop_signal(&mut self) -> Option<i32> {
        (**self).stop_signal()
    }
    fn checkpoint_every(&self, world: &World) -> Option<u64> {
        (**self).checkpoint_every(world)
    }
    fn checkpoint(&mut self, state: &RunState<'_>) -> anyhow::Result<()> {
        (**self).checkpoint(state)
    }
}

/// What a finished run reports.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunSummary {
    /// Steps taken: the world's step count at the end, counted from the run's step 0, also
    /// for a resumed run.
    pub steps: u64,
    /// The step the run started from in this process: 0, or a resumed checkpoint's step.
    pub first_step: u64,
    /// Energies at step 0.
    pub initial_energy: Energy,
    /// Energies at the last step.
    pub final_energy: Energy,
    /// Relative drift at the last step.
    pub final_drift: f64,
    /// Largest |drift| over the reported frames (every step when `log_every` is 1).
    pub max_abs_drift: f64,
}

/// How many steps to take and how often to report a frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Schedule {
    /// Steps to take, ≥ 0.
    pub steps: u64,
    /// Report one frame in `log_every` steps, ≥ 1 (step 0 and the last step are always
    /// reported). Energies are measured only at reported frames, so a larger value is cheaper.
    pub log_every: u64,
}

/// Run `world` for `schedule.steps` steps from its step 0, reporting frames to `observer`.
///
/// # Errors
/// A [`crate::pipeline::world::BlowUp`] when the state becomes non-finite, or when at a reported frame
/// the energy balance has moved by more than [`crate::pipeline::world::RUNAWAY_FACTOR`] times the
/// initial energy scale E_kin + |E_pot| (a scale of 0 disables that check). The frame that
/// blew up never reaches the observer. Otherwise the first error an observer returns.
pub fn simulate(
    run: &str,
    world: &mut World,
    schedule: Schedule,
    observer: &mut impl Observer,
) -> anyhow::Result<RunSummary> {
    let origin = RunOrigin::at_start(world);
    simulate_from(run, world, schedule, observer, origin)
}

/// Run `world`, which may be a checkpoint's, for `schedule.steps` more steps, its drift
/// measured from `origin`: frames fall on the same steps (multiples of `log_every` in the
/// world's own step count) and the summary reads as the run's that was never stopped.
///
/// # Errors
/// As [`simulate`].
pub fn simulate_from(
    run: &str,
    world: &mut World,
    schedule: Schedule,
    observer: &mut impl Observer,
    origin: RunOrigin,
) -> anyhow::Result<RunSummary> {
    let log_every = schedule.log_every.max(1);
    let initial_energy = origin.initial_energy;
    let first_step = world.steps_taken;
    let now = if first_step == 0 {
        initial_energy
    } else {
        world.energy()
    };
    let first = frame(run, world, now, &initial_energy);
    let mut summary = RunSummary {
        steps: first_step,
        first_step,
        initial_energy,
        final_energy: now,
        final_drift: if first_step == 0 { 0.0 } else { first.drift },
        max_abs_drift: origin.max_abs_drift,
    };
    let scale_j = initial_energy.kinetic_j + initial_energy.potential_j.abs();
    let every = observer.checkpoint_every(world).filter(|&k| k > 0);
    observer.begin_run(run, world)?;
    observer.frame(&first)?;
    for step in 1..=schedule.steps {
        if let Some(signal) = observer.stop_signal() {
            observer.checkpoint(&state_at(run, world, &summary, CheckpointWhy::Stopped))?;
            let done = world.steps_taken;
            return Err(Interrupted { signal, step: done }.into());
        }
        world.step()?;
        let at_step = world.steps_taken;
        summary.steps = at_step;
        let last = step == schedule.steps;
        if at_step.is_multiple_of(log_every) || last {
            let f = frame(run, world, world.energy(), &initial_energy);
            let moved = (f.energy.total_j() - initial_energy.total_j()).abs() / scale_j;
            if !world.allow_blowup && scale_j > 0.0 && moved > RUNAWAY_FACTOR {
                let disc = world.most_energetic_disc();
                return Err(world.blow_up(disc, BlowUpKind::Runaway(moved)).into());
            }
            summary.final_energy = f.energy;
            summary.final_drift = f.drift;
            summary.max_abs_drift = summary.max_abs_drift.max(f.drift.abs());
            observer.frame(&f)?;
        }
        if !last && every.is_some_and(|k| at_step.is_multiple_of(k)) {
            observer.checkpoint(&state_at(run, world, &summary, CheckpointWhy::Along))?;
        }
    }
    observer.checkpoint(&state_at(run, world, &summary, CheckpointWhy::End))?;
    Ok(summary)
}

/// The run at a checkpoint: its world, and its origin with its largest drift so far.
fn state_at<'a>(
    run: &'a str,
    world: &'a World,
    summary: &RunSummary,
    why: CheckpointWhy,
) -> RunState<'a> {
    RunState {
        run,
        world,
        origin: RunOrigin {
            initial_energy: summary.initial_energy,
            max_abs_drift: summary.max_abs_drift,
        },
        why,
    }
}

fn frame<'a>(run: &'a str, world: &'a World, energy: Energy, initial: &Energy) -> Frame<'a> {
    let e0 = initial.total_j().abs();
    let correction_j = energy.correction_j - initial.correction_j;
    Frame {
        run,
        world,
        energy,
        drift: energy.drift_from(initial),
        momentum_kg_m_s: world.momentum_kg_m_s(),
        correction: if e0 == 0.0 {
            correction_j
        } else {
            correction_j / e0
        },
    }
}

/// A run stopped by a signal at a step boundary.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Interrupted {
    /// The signal number.
    pub signal: i32,
    /// The last step completed.
    pub step: u64,
}

impl Interrupted {
    /// The conventional exit code, 128 + signal: 130 for SIGINT, 143 for SIGTERM.
    #[must_use]
    pub fn exit_code(&self) -> u8 {
        (128 + self.signal).clamp(0, 255) as u8
    }
}

impl std::fmt::Display for Interrupted {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "interrupted by {} after step {}",
            signal_name(self.signal),
            self.step
        )
    }
}

impl std::error::Error for Interrupted {}

/// The name of a stop signal: `SIGINT` (2) and `SIGTERM` (15), the two the CLI handles, by
/// their POSIX numbers; "a signal" for any other.
#[must_use]
pub fn signal_name(signal: i32) -> &'static str {
    match signal {
        2 => "SIGINT",
        15 => "SIGTERM",
        _ => "a signal",
    }
}
