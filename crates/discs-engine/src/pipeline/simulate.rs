//! The one simulation loop, shared by the CLI, the examples and the tests.
//!
//! It knows nothing about Rerun: it hands frames to an [`Observer`]. The Rerun recorder is one
//! observer (the `discs` crate's `record::Recorder`); `()` is the no-op observer the tests use.

use crate::energy::Energy;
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
}

/// What a finished run reports.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunSummary {
    /// Steps taken.
    pub steps: u64,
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

/// Run `world` for `schedule.steps` steps, reporting frames to `observer`.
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
    let log_every = schedule.log_every.max(1);
    let initial_energy = world.energy();
    let mut summary = RunSummary {
        steps: 0,
        initial_energy,
        final_energy: initial_energy,
        final_drift: 0.0,
        max_abs_drift: 0.0,
    };
    let scale_j = initial_energy.kinetic_j + initial_energy.potential_j.abs();
    observer.begin_run(run, world)?;
    observer.frame(&frame(run, world, initial_energy, &initial_energy))?;
    for step in 1..=schedule.steps {
        if let Some(signal) = observer.stop_signal() {
            let done = step - 1;
            return Err(Interrupted { signal, step: done }.into());
        }
        world.step()?;
        summary.steps = step;
        if step % log_every == 0 || step == schedule.steps {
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
    }
    Ok(summary)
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
