//! The dt sweep: error and cost of every integrator on every reference problem.

use super::problems::{angular_momentum, kepler_angular_momentum, Problem};
use crate::integrators::Integrator;
use crate::simulate::{simulate, Schedule};
use std::time::{Duration, Instant};

/// Errors below this are round-off and are left out of the order fit. The lab's Kepler
/// reference sits at about 1.3e-13 (the start position rounded to the coordinate's last bit,
/// carried through 10 orbits), the kick–drift methods reach it, and an error at 10× that is
/// still the method's.
pub const FIT_MIN_ERROR: f64 = 1e-12;
/// Errors above this are outside the asymptotic regime and are left out of the order fit.
pub const FIT_MAX_ERROR: f64 = 1e-2;
/// A halving of dt that shrinks the error by less than this ends the asymptotic run.
pub const STILL_CONVERGING: f64 = 1.5;
/// The order is fitted over this many of the finest samples of the asymptotic run.
///
/// An order is a statement about dt → 0, so it is read where dt is smallest. Coarser
/// samples can lie before the asymptotic regime: on the e = 0.6 ellipse, 32 steps an orbit
/// do not resolve the pericentre, and there `blanes-moan4`'s rate per halving swings 6.7,
/// 5.6, 3.0 before it settles at 3.8, 4.0, 4.1; a fit over all of them read 4.33. Three is
/// the fewest a least-squares slope needs with a check on its straightness, as the three
/// finest grids of Roache's observed order of accuracy.
pub const FIT_POINTS: usize = 3;
/// A run shorter than this is repeated until it is not, for a stable ns per disc-step.
const MIN_TIMED: Duration = Duration::from_millis(2);

/// One run of one integrator at one dt on one problem.
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    /// The reference problem.
    pub problem: Problem,
    /// The integrator.
    pub integrator: Integrator,
    /// Steps taken to the end time.
    pub steps: u64,
    /// The time step in seconds.
    pub dt_s: f64,
    /// The tolerance of an adaptive integrator (whose sweep is over tolerances, at 10 steps).
    pub tolerance: Option<f64>,
    /// |x − x_exact| at the end time, divided by the problem's length scale (∞ after a
    /// blow-up).
    pub position_error: f64,
    /// |v − v_exact| at the end time, divided by the problem's speed scale (∞ after a blow-up).
    pub velocity_error: f64,
    /// |E − E0|/|E0| of E_kin + E_pot + E_diss at the end time.
    pub energy_error: f64,
    /// The largest |E − E0|/|E0| over every step of the run. A symplectic method's energy
    /// error returns near zero at each pericentre, so the end value can flatter it by orders
    /// of magnitude; this one cannot.
    pub max_energy_error: f64,
    /// |L − L0|/|L0| at the end time, for the Kepler problem.
    pub angular_momentum_error: Option<f64>,
    /// Force evaluations over the run.
    pub force_evaluations: u64,
    /// Measured wall time per disc-step, nanoseconds.
    pub ns_per_disc_step: f64,
}

impl Sample {
    /// The global error of the whole state, max(position error, velocity error): what the
    /// convergence order is fitted to. (Position alone can mislead: semi-implicit Euler's
    /// positions after whole Kepler periods converge at second order, its velocities at first.)
    #[must_use]
    pub fn state_error(&self) -> f64 {
        self.position_error.max(self.velocity_error)
    }
}

/// Run `integrator` on `problem` with `steps` steps to the end time.
#[must_use]
pub fn measure(problem: Problem, integrator: Integrator, steps: u64) -> Sample {
    let dt_s = problem.end_time_s() / steps as f64;
    let schedule = Schedule {
        steps,
        log_every: steps,
    };
    let (mut repeats, mut elapsed) = (0u32, Duration::ZERO);
    let (world, outcome) = loop {
        let mut world = problem.world(integrator, dt_s);
        let started = Instant::now();
        let outcome = simulate(problem.name(), &mut world, schedule, &mut ());
        elapsed += started.elapsed();
        repeats += 1;
        if elapsed >= MIN_TIMED || outcome.is_err() {
            break (world, outcome);
        }
    };
    let ns_per_disc_step = elapsed.as_nanos() as f64 / (f64::from(repeats) * steps as f64);
    let Ok(summary) = outcome else {
        return Sample {
            problem,
            integrator,
            steps,
            dt_s,
            tolerance: tolerance(integrator),
            position_error: f64::INFINITY,
            velocity_error: f64::INFINITY,
            energy_error: f64::INFINITY,
            max_energy_error: f64::INFINITY,
            angular_momentum_error: None,
            force_evaluations: world.force_evaluations,
            ns_per_disc_step,
        };
    };
    let exact = problem.exact_pos_m(problem.end_time_s());
    let position_error = (world.discs.pos_m[0] - exact).length() / problem.length_scale_m();
    let exact_vel = problem.exact_vel_m_s(problem.end_time_s());
    let velocity_error = (world.discs.vel_m_s[0] - exact_vel).length() / problem.speed_scale_m_s();
    let e0 = summary.initial_energy.total_j();
    let energy_error = (summary.final_energy.total_j() - e0).abs() / e0.abs();
    let max_energy_error = largest_energy_error(problem, integrator, dt_s, steps);
    let angular_momentum_error = (problem == Problem::Kepler).then(|| {
        let l0 = kepler_angular_momentum();
        (angular_momentum(&world) - l0).abs() / l0.abs()
    });
    Sample {
        problem,
        integrator,
        steps,
        dt_s,
        tolerance: tolerance(integrator),
        position_error,
        velocity_error,
        energy_error,
        max_energy_error,
        angular_momentum_error,
        force_evaluations: world.force_evaluations,
        ns_per_disc_step,
    }
}

/// The largest |E − E0|/|E0| over every step of a run, in an untimed run of its own (a frame
/// at every step would slow the timed one).
fn largest_energy_error(problem: Problem, integrator: Integrator, dt_s: f64, steps: u64) -> f64 {
    let mut world = problem.world(integrator, dt_s);
    let schedule = Schedule {
        steps,
        log_every: 1,
    };
    simulate(problem.name(), &mut world, schedule, &mut ())
        .map_or(f64::INFINITY, |s| s.max_abs_drift)
}

fn tolerance(integrator: Integrator) -> Option<f64> {
    integrator.tolerance()
}

/// Frames of an adaptive run: the user asks for an accuracy, not a dt.
pub const ADAPTIVE_STEPS: u64 = 10;
/// The tolerances an adaptive integrator is swept over: 10⁻², 10⁻³, …, 10⁻¹³.
#[must_use]
pub fn tolerances() -> Vec<f64> {
    (2..=13).map(|k| 10f64.powi(-k)).collect()
}

/// The sweep of `problem` for `integrator`: every step count for a fixed-step method, every
/// tolerance (at [`ADAPTIVE_STEPS`] steps) for an adaptive one.
#[must_use]
pub fn sweep(problem: Problem, integrator: Integrator) -> Vec<Sample> {
    if integrator.is_fixed_step() {
        problem
            .step_counts()
            .into_iter()
            .map(|steps| measure(problem, integrator, steps))
            .collect()
    } else {
        tolerances()
            .into_iter()
            .map(|tolerance| {
                measure(
                    problem,
                    integrator.with_tolerance(tolerance),
                    ADAPTIVE_STEPS,
                )
            })
            .collect()
    }
}

/// The least-squares slope of log(state error) against log(dt) over the [`FIT_POINTS`]
/// finest samples of the asymptotic run: the samples whose error lies in [`FIT_MIN_ERROR`,
/// `FIT_MAX_ERROR`], from coarse to fine, up to the first halving that no longer shrinks the
/// error by [`STILL_CONVERGING`]. `None` with fewer than three such, and for an adaptive
/// sweep (whose dt does not change).
#[must_use]
pub fn fitted_order(samples: &[Sample]) -> Option<f64> {
    if samples.iter().any(|s| s.tolerance.is_some()) {
        return None;
    }
    // The asymptotic run: inside the window, and only while halving dt still divides the
    // error by at least 1.5 (past that the error sits on its round-off floor).
    let mut points: Vec<(f64, f64)> = Vec::new();
    let mut previous: Option<f64> = None;
    for s in samples {
        let error = s.state_error();
        if let Some(p) = previous {
            if error > p / STILL_CONVERGING && !points.is_empty() {
                break;
            }
        }
        previous = Some(error);
        if (FIT_MIN_ERROR..=FIT_MAX_ERROR).contains(&error) {
            points.push((s.dt_s.ln(), error.ln()));
        }
    }
    slope(&points[points.len().saturating_sub(FIT_POINTS)..])
}

/// The least-squares slope of y against x over `points` ([`crate::fit::line`]); `None` with
/// fewer than three.
#[must_use]
pub fn slope(points: &[(f64, f64)]) -> Option<f64> {
    if points.len() < 3 {
        return None;
    }
    crate::fit::line(points).map(|(_, b)| b)
}
