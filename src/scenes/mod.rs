//! The named scenes: a table that the CLI, the examples and the tests all build from.
//!
//! Each scene is a function from plain [`SceneParams`] to a [`Scene`]. A scene holds one run
//! per viscosity in [`SceneParams::viscosities_pa_s`] (or a single run when the list is
//! empty); every run starts from the same initial conditions.

mod ball;
mod bounce;
pub mod collapse;
pub mod column;
mod drag;
pub mod file;
mod gas;
mod lane;
mod orbit;
mod params;
mod random;
mod random_discs;
mod shade;
mod value;

pub use lane::Lane;
pub use params::{
    bytes_per_disc_frame, flags_markdown, steps_in, whole_range, CheckedParams, SceneParams,
    Setting, Value, BYTES_PER_DISC_FRAME, DEFAULT_RECORDING_BYTES, MAX_AREA_FRACTION,
    MAX_ARROW_DISCS, MAX_BOX_SIDE_M, MAX_DISCS, MAX_STEPS, MAX_VISCOSITIES, PHASE_TRAIL_BYTES,
    PHASE_TRAIL_POINTS,
};

use crate::collide::{Collisions, ContactMode};
use crate::error::InputError;
use crate::forces::{CentralPull, ForceSet, Gravity, StokesDrag};
use crate::friction::Friction;
use crate::integrators::Integrator;
use crate::law::ContactLaw;
use crate::param::Param;
use crate::simulate::{simulate, simulate_from, Observer, RunSummary, Schedule};
use crate::store::Discs;
use crate::walls::Walls;
use crate::world::World;
use glam::DVec2;

/// One simulation inside a scene.
#[derive(Clone, Debug, PartialEq)]
pub struct Run {
    /// Unique within the scene, safe in an entity path: the integrator's name for a single run,
    /// `mu_<viscosity>` in a viscosity sweep.
    pub label: String,
    /// The world it advances.
    pub world: World,
    /// Where it goes on from a checkpoint (`discs resume`); `None` for a run from step 0.
    pub resumed: Option<Resumed>,
}

/// A run that goes on from a checkpoint: its drift's origin, and how many more steps it takes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Resumed {
    /// What its drift is measured from, and its largest drift so far.
    pub origin: crate::world::checkpoint::RunOrigin,
    /// The steps it takes from the checkpoint.
    pub steps: u64,
}

/// A scene ready to run.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// The scene's name from [`SCENES`], or a scene file's name without `.toml`.
    pub name: String,
    /// What its recording's phase-space view plots.
    pub phase: Phase,
    /// The checked parameters it was built from.
    pub params: CheckedParams,
    /// Its runs.
    pub runs: Vec<Run>,
    /// Whether the recording draws each run in a box of its own, side by side (`discs
    /// compare`, whose runs start alike and would hide each other in one box), instead of
    /// all runs in one box (a single run, or the lanes of `drag`).
    pub tiled: bool,
    /// The scene file that builds it, as `--print-scene` writes it: stored once in its
    /// recording, with the checkpoints, for `discs resume`. `None` where the scene was not
    /// built from a command line or a file (the tests' scenes).
    pub scene_file: Option<String>,
}

impl Scene {
    /// How many steps each run takes and how often it reports a frame.
    #[must_use]
    pub fn schedule(&self) -> Schedule {
        Schedule {
            steps: self.params.steps(),
            log_every: self.params.log_every(),
        }
    }

    /// The schedule of one run: the scene's, or for a run of a dt sweep (`discs compare
    /// --dt …`), the same duration at that run's dt, with its own default log interval.
    #[must_use]
    pub fn schedule_of(&self, run: &Run) -> Schedule {
        if let Some(r) = run.resumed {
            return Schedule {
                steps: r.steps,
                log_every: self.params.log_every(),
            };
        }
        if run.world.dt_s == self.params.dt_s {
            return self.schedule();
        }
        let mut p = (*self.params).clone();
        p.dt_s = run.world.dt_s;
        Schedule {
            steps: p.steps(),
            log_every: p.log_every(),
        }
    }

    /// Steps over all runs.
    #[must_use]
    pub fn total_steps(&self) -> u64 {
        self.runs.iter().map(|r| self.schedule_of(r).steps).sum()
    }

    /// How large the recording and how long the run will be, roughly, before it starts: the
    /// frames times [`BYTES_PER_DISC_FRAME`] (plus [`PHASE_TRAIL_BYTES`] per run), and the
    /// disc-steps at [`ASSUMED_DISC_STEPS_PER_S`] (for a pile that sleeps, those of its
    /// collapse at the rate of colliding discs under forces), plus, for an inelastic pile
    /// under gravity, the contacts of its collapse that fall in the run's span of simulated
    /// time ([`collapse::collapse_seconds`]).
    #[must_use]
    pub fn estimate(&self) -> Estimate {
        // The kind of run, as an index into ASSUMED_DISC_STEPS_PER_S.
        let kind = |r: &Run| match r.world.contact_mode() {
            Some(ContactMode::Impulses) => 0,
            None => 1,
            Some(ContactMode::Events) if collapse::collapses(&r.world) && r.world.sleeps() => 3,
            Some(ContactMode::Events) => 2,
        };
        let mut e = Estimate {
            bytes: 0.0,
            seconds: 0.0,
            checkpoint_bytes: 0.0,
        };
        for r in &self.runs {
            let every = self
                .params
                .checkpoint_every_s
                .map(|s| steps_in(s, r.world.dt_s));
            let s = self.schedule_of(r);
            let discs = r.world.discs.len();
            let frames = (s.steps / s.log_every.max(1) + 1) as f64;
            e.bytes += frames * (discs as f64 * bytes_per_disc_frame(discs) + PHASE_TRAIL_BYTES);
            let checkpoints = 1 + every.map_or(0, |k| s.steps.saturating_sub(1) / k);
            let per_disc = CHECKPOINT_BYTES_PER_DISC[usize::from(r.world.collisions.is_some())];
            e.checkpoint_bytes += checkpoints as f64 * discs as f64 * per_disc;
            let (dt_s, k) = (r.world.dt_s, kind(r));
            let from_s = r.world.steps_taken as f64 * dt_s;
            let span_s = (from_s, from_s + s.steps as f64 * dt_s);
            // A pile that sleeps runs at the rate of one awake until its collapse is over.
            let awake_steps = match k {
                3 => (collapse::collapse_end_s(&r.world).min(span_s.1) - from_s).max(0.0) / dt_s,
                _ => 0.0,
            };
            let rate = ASSUMED_DISC_STEPS_PER_S;
            e.seconds +=
                discs as f64 * (awake_steps / rate[2] + (s.steps as f64 - awake_steps) / rate[k]);
            if collapse::collapses(&r.world) {
                e.seconds += collapse::collapse_seconds(&r.world, span_s);
            }
        }
        e.bytes += e.checkpoint_bytes;
        e
    }

    /// One line per run: its label, discs, steps and final energy drift.
    #[must_use]
    pub fn report(&self, summaries: &[RunSummary]) -> String {
        self.runs
            .iter()
            .zip(summaries)
            .map(|(run, s)| {
                format!(
                    "{}: {} discs, {} steps, energy drift {:+.2e}",
                    run.label,
                    run.world.discs.len(),
                    s.steps,
                    s.final_drift
                )
            })
            .collect::<Vec<_>>()
            .join("\n")
    }

    /// Run every run in turn through [`simulate`].
    ///
    /// # Errors
    /// The first run's error ([`crate::world::BlowUp`] or an observer's).
    pub fn simulate(&mut self, observer: &mut impl Observer) -> anyhow::Result<Vec<RunSummary>> {
        let schedules: Vec<Schedule> = self.runs.iter().map(|r| self.schedule_of(r)).collect();
        self.runs
            .iter_mut()
            .zip(schedules)
            .map(|(run, schedule)| match run.resumed {
                Some(r) => simulate_from(&run.label, &mut run.world, schedule, observer, r.origin),
                None => simulate(&run.label, &mut run.world, schedule, observer),
            })
            .collect()
    }
}

/// Disc-steps per second that [`Scene::estimate`] assumes on 2 cores, from `discs bench` and the
/// runs in `docs/performance.md`: a force-free colliding gas, discs without collisions,
/// colliding discs under forces, and an inelastic pile that sleeps once its collapse is over
/// (whose collapse runs at the rate before, and whose contacts [`Scene::estimate`] counts
/// apart).
pub const ASSUMED_DISC_STEPS_PER_S: [f64; 4] = [2e7, 1e7, 3e6, 2e7];

/// A run's rough size and duration, for the warning before a large run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Estimate {
    /// Bytes of recording, its checkpoints included.
    pub bytes: f64,
    /// Seconds of wall time.
    pub seconds: f64,
    /// Of the bytes, those of its checkpoints ([`CHECKPOINT_BYTES_PER_DISC`]).
    pub checkpoint_bytes: f64,
}

/// Bytes of recording per disc that one checkpoint takes, without and with collisions, after
/// the recording's compression. A checkpoint holds every f64 of the state: the discs' own 64
/// bytes (position, velocity, mass, radius, colour, dissipated energy, identity, sleep), the
/// 32 of the compensated sums' carries, and with collisions the contact stage between steps
/// (its neighbour list, the list's anchor positions and grid, and the TC rule's memory),
/// about 80 more before compression. Measured as a recording's growth: 71 bytes a disc for
/// `orbit`, 131 for the `collisions` pile at N = 10⁴ and 134 for the `gas` at 10⁶, whose size
/// before compression `discs bench --long-runs` gives.
pub const CHECKPOINT_BYTES_PER_DISC: [f64; 2] = [80.0, 140.0];

/// A row of the scene table.
pub struct SceneEntry {
    /// The scene's name on the command line.
    pub name: &'static str,
    /// One line for `discs list` and `--help`.
    pub about: &'static str,
    /// Its default parameters.
    pub defaults: fn() -> SceneParams,
    /// `Some(n)` when the scene has exactly `n` discs and `--n` may not change it.
    pub fixed_discs: Option<usize>,
    /// How its discs are placed, from checked parameters.
    pub layout: Layout,
    /// What the recording's phase-space view plots for disc 0.
    pub phase: Phase,
}

/// How a scene places its discs: the closed set of generators behind the scene table, and
/// behind the `[[random]]` groups of scene files ([`mod@file`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Layout {
    /// `ball`: one disc at rest at the box's centre (thrown down at `--speed`).
    Ball,
    /// `bounce`: one disc at (W/4, H/3) launched at `--speed` at 37°.
    Bounce,
    /// `discs`, `gas`, `collisions`: N random non-overlapping discs over the whole box, random
    /// directions at speeds up to `--speed`.
    Scatter,
    /// `drag`: N identical discs at rest in a row at the top of each run's vertical lane.
    Lanes,
    /// `orbit`: N random discs on tangents at 70–100 % of the central pull's circular speed.
    Orbits,
    /// `column`: N discs packed in a column against the left wall, at rest.
    Column,
}

impl Layout {
    /// Build one run's discs from checked parameters.
    ///
    /// # Errors
    /// The discs do not fit (named by `--n`).
    pub fn discs(self, p: &SceneParams, lane: Lane) -> Result<Discs, InputError> {
        match self {
            Layout::Ball => ball::discs(p, lane),
            Layout::Bounce => bounce::discs(p, lane),
            Layout::Scatter => random_discs::discs(p, lane),
            Layout::Lanes => drag::discs(p, lane),
            Layout::Orbits => orbit::discs(p, lane),
            Layout::Column => column::discs(p, lane),
        }
    }

    /// Its name in a scene file's `[[random]]` group, for the random layouts; `None` for the
    /// one-disc layouts, which a scene file lists as a `[[disc]]`.
    #[must_use]
    pub fn random_name(self) -> Option<&'static str> {
        match self {
            Layout::Ball | Layout::Bounce | Layout::Column => None,
            Layout::Scatter => Some("scatter"),
            Layout::Lanes => Some("lanes"),
            Layout::Orbits => Some("orbits"),
        }
    }

    /// The random layouts, in the order a scene file's error lists them.
    pub const RANDOM: [Layout; 3] = [Layout::Scatter, Layout::Lanes, Layout::Orbits];
}

/// Which coordinate of disc 0 the recording's phase-space view plots against its velocity
/// (the portrait numerical-methods courses draw: Euler spirals outward, a symplectic method
/// closes its curve).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Phase {
    /// Height y against v_y, in m and m/s: a disc under gravity.
    Vertical,
    /// x against v_x, in m and m/s: a disc moving between the side walls.
    Horizontal,
    /// Distance r from the box's centre against the radial velocity v_r, in m and m/s: an
    /// orbit about the central pull.
    Radial,
}

impl Phase {
    /// The (coordinate, velocity) pair of a disc at `pos_m` moving at `vel_m_s`, in a box
    /// whose centre is `centre_m`.
    #[must_use]
    pub fn point(self, pos_m: DVec2, vel_m_s: DVec2, centre_m: DVec2) -> [f64; 2] {
        match self {
            Phase::Vertical => [pos_m.y, vel_m_s.y],
            Phase::Horizontal => [pos_m.x, vel_m_s.x],
            Phase::Radial => {
                let rel = pos_m - centre_m;
                let r = rel.length();
                let v_r = if r > 0.0 { rel.dot(vel_m_s) / r } else { 0.0 };
                [r, v_r]
            }
        }
    }

    /// The view's title: what is plotted against what.
    #[must_use]
    pub fn title(self) -> &'static str {
        match self {
            Phase::Vertical => "Phase space of disc 0: v_y (m/s) against y (m)",
            Phase::Horizontal => "Phase space of disc 0: v_x (m/s) against x (m)",
            Phase::Radial => "Phase space of disc 0: v_r (m/s) against r (m)",
        }
    }
}

/// Every scene, in the order of the lecture's tasks.
pub const SCENES: &[SceneEntry] = &[
    SceneEntry {
        name: "ball",
        about: "the lecture's bouncing ball: one disc dropped under gravity, explicit Euler",
        defaults: ball::defaults,
        fixed_discs: Some(1),
        layout: Layout::Ball,
        phase: Phase::Vertical,
    },
    SceneEntry {
        name: "bounce",
        about: "task 1: one disc moving in both directions, bouncing off all four walls",
        defaults: bounce::defaults,
        fixed_discs: Some(1),
        layout: Layout::Bounce,
        phase: Phase::Horizontal,
    },
    SceneEntry {
        name: "discs",
        about: "task 2: N discs with random positions, velocities, masses, radii and colours",
        defaults: random_discs::defaults,
        fixed_discs: None,
        layout: Layout::Scatter,
        phase: Phase::Vertical,
    },
    SceneEntry {
        name: "drag",
        about: "task 3: discs falling under gravity and Stokes drag, one run per viscosity",
        defaults: drag::defaults,
        fixed_discs: None,
        layout: Layout::Lanes,
        phase: Phase::Vertical,
    },
    SceneEntry {
        name: "collisions",
        about: "task 4: N random discs colliding with each other under gravity",
        defaults: gas::collisions_defaults,
        fixed_discs: None,
        layout: Layout::Scatter,
        phase: Phase::Vertical,
    },
    SceneEntry {
        name: "gas",
        about: "task 4: a hard-disc gas, elastic collisions, no gravity or drag",
        defaults: gas::gas_defaults,
        fixed_discs: None,
        layout: Layout::Scatter,
        phase: Phase::Horizontal,
    },
    SceneEntry {
        name: "orbit",
        about: "task 5: discs pulled toward the box centre by an inverse-square force",
        defaults: orbit::defaults,
        fixed_discs: None,
        layout: Layout::Orbits,
        phase: Phase::Radial,
    },
    SceneEntry {
        name: "column",
        about: "rough discs: a column of discs released against the left wall spreads into a heap whose slope grows with --friction",
        defaults: column::defaults,
        fixed_discs: None,
        layout: Layout::Column,
        phase: Phase::Horizontal,
    },
];

/// The names of all scenes, comma-separated, for error messages.
#[must_use]
pub fn scene_names() -> String {
    SCENES.iter().map(|s| s.name).collect::<Vec<_>>().join(", ")
}

/// Look a scene up by name.
#[must_use]
pub fn find(name: &str) -> Option<&'static SceneEntry> {
    SCENES.iter().find(|s| s.name == name)
}

impl SceneEntry {
    /// Validate `params` and build the scene.
    ///
    /// # Errors
    /// The first parameter out of range, or discs that do not fit in the box.
    pub fn build(&self, params: SceneParams) -> Result<Scene, InputError> {
        let params = params.check()?;
        if let Some(n) = self.fixed_discs {
            if params.n_discs != n {
                return Err(InputError::param(
                    Param::N,
                    format!(
                        "scene '{}' has exactly {n} disc, got {}; `discs discs --n {}` has that many",
                        self.name, params.n_discs, params.n_discs
                    ),
                ));
            }
        }
        let runs = build_runs(&params, |p, lane| self.layout.discs(p, lane))?;
        Ok(Scene {
            name: self.name.to_owned(),
            phase: self.phase,
            params,
            runs,
            tiled: false,
            scene_file: None,
        })
    }

    /// Build the scene from its defaults.
    ///
    /// # Errors
    /// Never for the shipped scenes; kept fallible like [`SceneEntry::build`].
    pub fn build_default(&self) -> Result<Scene, InputError> {
        self.build((self.defaults)())
    }
}

/// One run per viscosity of `params` (or one run), each with the discs `discs` builds for its
/// lane, the box's walls, the forces and, when asked, the contacts: the part of building a
/// scene that the scene table and scene files share.
///
/// # Errors
/// The discs' own errors.
pub(crate) fn build_runs(
    params: &CheckedParams,
    mut discs: impl FnMut(&SceneParams, Lane) -> Result<Discs, InputError>,
) -> Result<Vec<Run>, InputError> {
    let walls = Walls {
        width_m: params.width_m,
        height_m: params.height_m,
        model: params.walls,
    };
    let law = ContactLaw {
        friction: Friction {
            coefficient: params.friction,
            tangential_restitution: params.effective_tangential_restitution(),
        },
        ..ContactLaw::with_restitution(params.restitution)
            .with_rest_speed(params.rest_speed_m_s())
            .with_sleep(params.effective_sleep_speed_m_s())
    };
    let sweep: Vec<(String, Option<f64>)> = if params.viscosities_pa_s.is_empty() {
        vec![(params.integrator.name().to_owned(), None)]
    } else {
        params
            .viscosities_pa_s
            .iter()
            .map(|&mu| (viscosity_label(mu), Some(mu)))
            .collect()
    };
    let count = sweep.len();
    sweep
        .into_iter()
        .enumerate()
        .map(|(index, (label, viscosity_pa_s))| {
            let discs = discs(params, Lane { index, count })?;
            let forces = forces(params, viscosity_pa_s);
            let mut world = World::new(discs, forces, walls, params.integrator, params.dt_s);
            world.allow_blowup = params.allow_blowup;
            world.law = law;
            if params.collide {
                world.collisions = Some(Collisions::new());
            }
            Ok(Run {
                label,
                world,
                resumed: None,
            })
        })
        .collect()
}

/// The same scene through several integrators, and optionally several time steps, from the
/// same initial conditions, as one scene. Each run is labelled by its integrator (`rk4`, or
/// `rk4/mu_0.1` in a viscosity sweep); with more than one dt in `dts_s`, by its dt too
/// (`rk4/dt_0.005`, or `dt_0.005` for a single integrator). Each run's discs are drawn in the
/// run's own colour, so their curves share one plot and their discs one box. An empty `dts_s`
/// keeps the parameters' dt.
///
/// # Errors
/// The scene's own input errors (each dt is checked as `--dt` is), an empty integrator list,
/// or a dt listed twice.
pub fn compare(
    entry: &SceneEntry,
    params: &SceneParams,
    integrators: &[Integrator],
    dts_s: &[f64],
) -> Result<Scene, InputError> {
    if integrators.is_empty() {
        return Err(InputError::new(
            "--integrators",
            "needs at least one integrator",
        ));
    }
    let dts: Vec<f64> = if dts_s.is_empty() {
        vec![params.dt_s]
    } else {
        dts_s.to_vec()
    };
    if let Some(dup) = dts
        .iter()
        .enumerate()
        .find(|(k, dt)| dts[..*k].contains(dt))
    {
        return Err(InputError::param(
            Param::Dt,
            format!("lists {} s twice; give each time step once", dup.1),
        ));
    }
    let mut runs = Vec::new();
    let mut built_params = None;
    for (integrator, dt_s) in integrators
        .iter()
        .flat_map(|&i| dts.iter().map(move |&dt| (i, dt)))
    {
        let mut p = params.clone();
        p.integrator = integrator;
        p.dt_s = dt_s;
        let scene = entry.build(p)?;
        built_params = Some(scene.params.clone());
        // One hue per integrator, darker for a finer dt: a method's runs read as one family.
        let finer = dts.iter().filter(|&&d| d > dt_s).count();
        let color = shade::shaded(integrator.color_rgb(), finer, dts.len());
        let sweep = scene.runs.len() > 1;
        for mut run in scene.runs {
            let mut parts = Vec::new();
            if integrators.len() > 1 || dts.len() == 1 {
                parts.push(integrator.name().to_owned());
            }
            if dts.len() > 1 {
                parts.push(dt_label(dt_s));
            }
            if sweep {
                parts.push(run.label.clone());
            }
            run.label = parts.join("/");
            run.world.discs.color_rgb.fill(color);
            runs.push(run);
        }
    }
    let tiled = runs.len() > 1;
    Ok(Scene {
        name: entry.name.to_owned(),
        phase: entry.phase,
        params: built_params.expect("at least one integrator"),
        runs,
        tiled,
        scene_file: None,
    })
}

/// The run label of a time step in a dt sweep: `dt_0.005`.
#[must_use]
pub fn dt_label(dt_s: f64) -> String {
    format!("dt_{dt_s}")
}

/// The run label of a viscosity: `mu_0.1`, `mu_10`.
#[must_use]
pub fn viscosity_label(viscosity_pa_s: f64) -> String {
    format!("mu_{viscosity_pa_s}")
}

/// The forces the parameters ask for: each is present only when its strength is non-zero.
fn forces(p: &SceneParams, viscosity_pa_s: Option<f64>) -> ForceSet {
    ForceSet {
        gravity: (p.gravity_m_s2 > 0.0).then_some(Gravity {
            g_m_s2: p.gravity_m_s2,
        }),
        drag: viscosity_pa_s
            .filter(|&mu| mu > 0.0)
            .map(|viscosity_pa_s| StokesDrag { viscosity_pa_s }),
        central: (p.central_strength_m3_s2 > 0.0).then_some(CentralPull {
            centre_m: DVec2::new(0.5 * p.width_m, 0.5 * p.height_m),
            strength_m3_s2: p.central_strength_m3_s2,
            softening_m: p.softening_m,
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_circular_orbit_sits_at_one_point_of_the_radial_phase_plane() {
        let centre = DVec2::new(5.0, 5.0);
        for angle in [0.0_f64, 1.0, 2.5, 4.0] {
            let (s, c) = angle.sin_cos();
            let pos = centre + 2.0 * DVec2::new(c, s);
            let vel = 3.0 * DVec2::new(-s, c);
            let [r, v_r] = Phase::Radial.point(pos, vel, centre);
            assert!(
                (r - 2.0).abs() < 1e-12 && v_r.abs() < 1e-12,
                "angle {angle}: r {r}, v_r {v_r}; expected 2 and 0"
            );
        }
        assert_eq!(
            Phase::Vertical.point(DVec2::new(1.0, 2.0), DVec2::new(3.0, 4.0), centre),
            [2.0, 4.0]
        );
        assert_eq!(
            Phase::Horizontal.point(DVec2::new(1.0, 2.0), DVec2::new(3.0, 4.0), centre),
            [1.0, 3.0]
        );
    }
}
