//! The accuracy lab behind `discs accuracy`: every integrator on reference problems with
//! known answers, measuring the speed/accuracy trade and the stability limits.
//!
//! - [`problems`]: a drag fall, a Kepler ellipse (e = 0.6) and the bouncing ball, with their
//!   exact solutions;
//! - [`dt_sweep`]: error, energy error and cost over more than three decades of dt, with the
//!   fitted convergence order;
//! - [`limits`]: measured stability limits under stiff drag and on orbits;
//! - [`bounce`]: bounce heights against e², and the energy of 100 Kepler orbits;
//! - [`render`]: the printed tables, the CSV files, the work-precision PNG and the `.rrd`.

pub mod bounce;
pub mod doc;
pub mod dt_sweep;
pub mod limits;
pub mod problems;
pub mod render;

use crate::integrators::Integrator;
use crate::walls::WallModel;
use dt_sweep::Sample;
use problems::Problem;

/// Steps per orbit and orbits of the long Kepler run.
pub const LONG_STEPS_PER_ORBIT: u64 = 1000;
/// See [`LONG_STEPS_PER_ORBIT`].
pub const LONG_ORBITS: u64 = 100;
/// Frames per orbit of [`Integrator::Ias15`]'s long Kepler run: IAS15 carries nothing from
/// one step to the next, so each frame costs it a cold start (about 90 force evaluations);
/// at 4 frames per orbit it takes about 1,800 evaluations per orbit, against 1,500 with one.
pub const IAS15_STEPS_PER_ORBIT: u64 = 4;
/// Frames per orbit of `integrator`'s long Kepler run: [`LONG_STEPS_PER_ORBIT`], or
/// [`IAS15_STEPS_PER_ORBIT`] for IAS15.
#[must_use]
pub fn long_steps_per_orbit(integrator: Integrator) -> u64 {
    match integrator {
        Integrator::Ias15 { .. } => IAS15_STEPS_PER_ORBIT,
        _ => LONG_STEPS_PER_ORBIT,
    }
}
/// The orbits of the growth study: the largest |ΔE/E| within each, on one Kepler run of
/// the last of them at [`LONG_STEPS_PER_ORBIT`] (adaptive methods: their own sub-steps).
pub const GROWTH_ORBITS: [u64; 5] = [1, 10, 100, 1_000, 10_000];
/// The bounce check: dt, bounces for e = 1, and the restitutions for the e² check.
pub const BOUNCE_DT_S: f64 = 1e-3;
/// See [`BOUNCE_DT_S`].
pub const ELASTIC_BOUNCES: usize = 1000;
/// See [`BOUNCE_DT_S`].
pub const RESTITUTIONS: [f64; 4] = [0.3, 0.5, 0.8, 0.95];
/// Bounces compared between exact and lecture walls.
pub const LECTURE_BOUNCES: usize = 100;

/// One integrator's convergence on one problem.
#[derive(Clone, Debug, PartialEq)]
pub struct Convergence {
    /// The problem.
    pub problem: Problem,
    /// The integrator.
    pub integrator: Integrator,
    /// The fitted order of the state error, over the finest points of the asymptotic run
    /// ([`dt_sweep::fitted_order`]), when at least three lie in it.
    pub order: Option<f64>,
    /// Every sample of the sweep.
    pub samples: Vec<Sample>,
}

/// One integrator's stability limits: measured and theoretical.
#[derive(Clone, Debug, PartialEq)]
pub struct Stability {
    /// The integrator.
    pub integrator: Integrator,
    /// Largest stable dt/τ under drag, measured.
    pub drag: limits::Measured,
    /// Largest stable ω·dt on an orbit, measured.
    pub orbit: limits::Measured,
}

/// One integrator's long-time and bounce behaviour.
#[derive(Clone, Debug, PartialEq)]
pub struct LongRun {
    /// The integrator.
    pub integrator: Integrator,
    /// Largest relative energy error within each of the 100 Kepler orbits.
    pub kepler_energy: Vec<f64>,
    /// The largest relative energy error within each orbit of [`GROWTH_ORBITS`] (fewer when
    /// the run blew up), from the same run.
    pub growth: Vec<(u64, f64)>,
    /// The fitted exponent p of |ΔE/E| ∝ orbits^p over [`GROWTH_ORBITS`]: about 0 when
    /// bounded, 1 when linear, ½ for Brouwer's random walk of round-off.
    pub growth_exponent: Option<f64>,
    /// Whether it grows by more than 10% from orbit 10 to 100 (explicit Euler is flagged so).
    pub energy_grows: bool,
    /// Worst |h_k/h_0 − 1| over the elastic bounces with exact walls.
    pub elastic_height_error: f64,
    /// How many of the [`ELASTIC_BOUNCES`] bounces the run reached (a first-order method's
    /// ball gains or loses height, so its flights no longer fit the planned time).
    pub elastic_bounces: usize,
    /// Worst |h_{k+1}/h_k − e²| for each of [`RESTITUTIONS`].
    pub restitution_ratio_error: Vec<f64>,
    /// Relative energy change after [`LECTURE_BOUNCES`] elastic bounces with the lecture's
    /// end-of-step flip, h_100/h_0 − 1.
    pub lecture_energy_change: f64,
}

/// The many-disc problem: the `collisions` scene (N = 200, e = 1, gravity) for
/// [`MANY_DISCS_DURATION_S`] at each of [`MANY_DISCS_DTS_S`].
pub const MANY_DISCS_DTS_S: [f64; 4] = [4e-3, 2e-3, 1e-3, 5e-4];
/// See [`MANY_DISCS_DTS_S`].
pub const MANY_DISCS_DURATION_S: f64 = 2.0;

/// One integrator at one dt on the many-disc problem.
#[derive(Clone, Debug, PartialEq)]
pub struct ManyDiscs {
    /// The integrator.
    pub integrator: Integrator,
    /// The time step in seconds.
    pub dt_s: f64,
    /// The final relative drift of E_kin + E_pot + E_diss.
    pub final_drift: f64,
    /// Contacts resolved per step, on average.
    pub contacts_per_step: f64,
    /// Disc-steps per second of wall-clock time (varies by ±30% between runs).
    pub disc_steps_per_s: f64,
}

/// The many-disc problem for `integrator` at `dt_s`.
#[must_use]
pub fn many_discs(integrator: Integrator, dt_s: f64) -> ManyDiscs {
    let entry = crate::scenes::find("collisions").expect("the collisions scene");
    let mut params = (entry.defaults)();
    params.integrator = integrator;
    params.dt_s = dt_s;
    params.duration_s = MANY_DISCS_DURATION_S;
    let mut scene = entry.build(params).expect("the collisions scene builds");
    let started = std::time::Instant::now();
    let summary = scene
        .simulate(&mut ())
        .ok()
        .and_then(|s| s.first().cloned());
    let wall_s = started.elapsed().as_secs_f64().max(1e-9);
    let w = &scene.runs[0].world;
    let contacts = w.collisions.as_ref().map_or(0, |c| c.stats.total_contacts);
    ManyDiscs {
        integrator,
        dt_s,
        final_drift: summary.map_or(f64::INFINITY, |s| s.final_drift),
        contacts_per_step: contacts as f64 / w.steps_taken.max(1) as f64,
        disc_steps_per_s: w.discs.len() as f64 * w.steps_taken as f64 / wall_s,
    }
}

/// The equation of state: a force-free gas of [`EOS_DISCS`] equal discs at each of these
/// area fractions, for [`EOS_DURATION_S`] ([`crate::thermo`]).
pub const EOS_ETAS: [f64; 6] = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6];
/// See [`EOS_ETAS`].
pub const EOS_DISCS: usize = 4000;
/// See [`EOS_ETAS`].
pub const EOS_DURATION_S: f64 = 40.0;

/// One area fraction of the equation of state.
#[derive(Clone, Debug, PartialEq)]
pub struct EosPoint {
    /// The area fraction asked for (`--area-fraction`).
    pub eta: f64,
    /// What the meter read, or why it read nothing.
    pub reading: Result<crate::thermo::Reading, String>,
}

/// The equation of state at `eta`: [`equal_gas`] with [`EOS_DISCS`] discs for
/// [`EOS_DURATION_S`].
#[must_use]
pub fn eos_point(eta: f64) -> EosPoint {
    EosPoint {
        eta,
        reading: equal_gas(EOS_DISCS, eta, EOS_DURATION_S),
    }
}

/// What the meter reads of `gas` with `n` equal discs covering `eta` of the box for
/// `duration_s`, or why it reads nothing (the scene refused, the run failed, no Z).
///
/// # Errors
/// The reason there is no reading, as a phrase.
pub fn equal_gas(n: usize, eta: f64, duration_s: f64) -> Result<crate::thermo::Reading, String> {
    let entry = crate::scenes::find("gas").expect("the gas scene");
    let mut params = (entry.defaults)();
    params.n_discs = n;
    params.radius_ratio = 1.0;
    params.area_fraction = Some(eta);
    params.duration_s = duration_s;
    entry
        .build(params)
        .map_err(|e| e.to_string())
        .and_then(|mut scene| {
            scene.simulate(&mut ()).map_err(|e| e.to_string())?;
            scene.runs[0]
                .world
                .thermo_reading()
                .unwrap_or_else(|| Err("no meter".to_owned()))
        })
}

/// Everything `discs accuracy` measures.
#[derive(Clone, Debug, PartialEq)]
pub struct Report {
    /// Per problem and integrator.
    pub convergence: Vec<Convergence>,
    /// Per integrator.
    pub stability: Vec<Stability>,
    /// Per integrator.
    pub long_runs: Vec<LongRun>,
    /// Per integrator and dt.
    pub many_discs: Vec<ManyDiscs>,
    /// Per area fraction of [`EOS_ETAS`].
    pub eos: Vec<EosPoint>,
}

/// One integrator on one problem, over the problem's whole dt sweep.
#[must_use]
pub fn convergence(problem: Problem, integrator: Integrator) -> Convergence {
    let samples = dt_sweep::sweep(problem, integrator);
    Convergence {
        problem,
        integrator,
        order: dt_sweep::fitted_order(&samples),
        samples,
    }
}

/// One integrator's long Kepler run and bounce checks.
#[must_use]
pub fn long_run(integrator: Integrator) -> LongRun {
    let last = GROWTH_ORBITS[GROWTH_ORBITS.len() - 1];
    let by_orbit =
        bounce::kepler_energy_by_orbit(integrator, long_steps_per_orbit(integrator), last);
    let kepler_energy = by_orbit[..by_orbit.len().min(LONG_ORBITS as usize)].to_vec();
    let growth: Vec<(u64, f64)> = GROWTH_ORBITS
        .iter()
        .filter_map(|&n| by_orbit.get(n as usize - 1).map(|&e| (n, e)))
        .collect();
    let elastic = bounce::bounce_heights(
        integrator,
        1.0,
        BOUNCE_DT_S,
        ELASTIC_BOUNCES,
        WallModel::Exact,
    );
    let lecture = bounce::bounce_heights(
        integrator,
        1.0,
        BOUNCE_DT_S,
        LECTURE_BOUNCES,
        WallModel::Lecture,
    );
    LongRun {
        integrator,
        growth_exponent: growth_exponent(&growth),
        growth,
        energy_grows: bounce::energy_grows(&kepler_energy),
        kepler_energy,
        elastic_height_error: bounce::worst_height_error(&elastic),
        elastic_bounces: elastic.len() - 1,
        restitution_ratio_error: RESTITUTIONS
            .iter()
            .map(|&e| {
                bounce::worst_ratio_error(
                    &bounce::bounce_heights(integrator, e, BOUNCE_DT_S, 50, WallModel::Exact),
                    e,
                )
            })
            .collect(),
        lecture_energy_change: lecture.last().map_or(f64::NAN, |h| h / lecture[0] - 1.0),
    }
}

/// The least-squares slope of log |ΔE/E| against log orbits, over the finite, non-zero
/// points; `None` with fewer than 3.
#[must_use]
pub fn growth_exponent(growth: &[(u64, f64)]) -> Option<f64> {
    let points: Vec<(f64, f64)> = growth
        .iter()
        .filter(|(_, e)| *e > 0.0 && e.is_finite())
        .map(|&(n, e)| ((n as f64).ln(), e.ln()))
        .collect();
    dt_sweep::slope(&points)
}

/// Run the whole lab for `integrators`.
#[must_use]
pub fn run(integrators: &[Integrator]) -> Report {
    Report {
        convergence: Problem::ALL
            .iter()
            .flat_map(|&p| integrators.iter().map(move |&i| convergence(p, i)))
            .collect(),
        stability: integrators
            .iter()
            .map(|&integrator| Stability {
                integrator,
                drag: limits::drag_limit(integrator),
                orbit: limits::orbit_limit(integrator),
            })
            .collect(),
        long_runs: integrators.iter().map(|&i| long_run(i)).collect(),
        many_discs: integrators
            .iter()
            .flat_map(|&i| {
                MANY_DISCS_DTS_S
                    .iter()
                    .map(move |&dt_s| many_discs(i, dt_s))
            })
            .collect(),
        // Independent runs, one per core; each is the same whatever the thread.
        eos: {
            use rayon::prelude::*;
            EOS_ETAS.par_iter().map(|&eta| eos_point(eta)).collect()
        },
    }
}
