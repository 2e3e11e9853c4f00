//! `discs lecture`: the lecture "Taylor series in practice" ("Szereg Taylora w praktyce") in
//! one recording, a tab per chapter, each with a text panel whose numbers come from the runs
//! it shows.
//!
//! 1. *The Taylor series*: f(x) = sin(x)·e^(−x) and its polynomials around π with 1, 2 and
//!    5 terms past f(π), and their error |f − Tₙ| against x, log₁₀.
//! 2. *From the series to a step*: the lecture's own loop (`y = y + v*dt; v = v + g*dt;
//!    if (y < R) v = −v`: explicit Euler with the wall flip) beside Verlet with the event-exact
//!    bounce, from the same drop.
//! 3. *Better steps*: midpoint, RK4 and Verlet on the ball and on the orbit.
//! 4. *The assignment* ("Dyski"): the five tasks as short runs.
//!
//! Each chapter logs under its own root (`taylor/…`, `step/…`, `better/…`, `tasks/…`) so
//! that one recording holds them all. [`run`] computes everything and, on an enabled stream,
//! logs it; [`Facts`] holds the figures the texts quote.

mod chapters;
mod curves;
mod layout;
mod series;
mod text;

pub use chapters::{Facts, RunFigures, BOUNCES, CHAPTERS, TASKS, TASK_COLOURS};
pub use layout::{blueprint, layout, PLOTS};
pub use series::{derivative, f, taylor, DEGREES};
pub use text::{figure, text};

use crate::integrators::Integrator;
use crate::scenes::{self, Scene, SceneParams};
use crate::simulate::{Frame, Observer};
use crate::walls::WallModel;
use crate::world::World;
use rerun::RecordingStream;
use std::f64::consts::PI;

/// Logs one chapter's runs under its root, and keeps each run's figures: the discs in a box
/// per run (`<root>/<scene>/world/<run>/discs`), the total energy and log₁₀ |drift|.
struct Chapter<'a> {
    rec: &'a RecordingStream,
    root: String,
    /// What the series' names say before the run's label (`task 3: `), or nothing.
    tag: String,
    /// Per run, in run order: disc 0's bounces.
    bounces: Vec<Bounces>,
    run_index: usize,
    runs: usize,
    /// The colour of every run's curves and box name, when the chapter gives one (a task of
    /// chapter 4, so that no two tasks share a colour); else each run's discs' first colour.
    colour: Option<[u8; 3]>,
    /// Per run whose discs may sleep, which slept when its colours were last logged: the
    /// sleeping discs are drawn dimmed, as in a scene's recording.
    drawn_asleep: std::collections::HashMap<String, Vec<bool>>,
}

/// Disc 0's bounces in one run, and the drift over the first [`BOUNCES`] of them.
#[derive(Default)]
struct Bounces {
    /// Bounces seen: v_y turned from down to up.
    count: usize,
    /// Disc 0's last v_y.
    last_vy_m_s: f64,
    /// The drift at the [`BOUNCES`]-th bounce.
    drift_at_last: Option<f64>,
    /// The largest |drift| before it.
    largest_drift: f64,
}

impl Observer for Chapter<'_> {
    fn begin_run(&mut self, run: &str, world: &World) -> anyhow::Result<()> {
        self.bounces.push(Bounces::default());
        if !self.rec.is_enabled() {
            self.run_index += 1;
            return Ok(());
        }
        let d = &world.discs;
        let (w, h) = (world.walls.width_m as f32, world.walls.height_m as f32);
        let [x, y] = crate::record::tile_offset_m(self.run_index, self.runs, w, h);
        self.run_index += 1;
        let base = format!("{}/world/{run}", self.root);
        let rgb = self.colour.or_else(|| d.color_rgb.first().copied());
        crate::record::log_tile(self.rec, &base, (Some(run), rgb), [x, y], (w, h))?;
        let [r, g, b] = rgb.unwrap_or([200; 3]);
        let radii = rerun::Points2D::update_fields()
            .with_radii(d.by_id(d.radius_m.iter().map(|&r| r as f32)));
        // Discs that may sleep take their colours per frame, dimmed while asleep: static
        // colours would hide those.
        let styled = if world.sleeps() {
            radii
        } else {
            radii.with_colors(
                d.by_id(d.color_rgb.iter().copied())
                    .into_iter()
                    .map(|[r, g, b]| rerun::Color::from_rgb(r, g, b)),
            )
        };
        self.rec.log_static(format!("{base}/discs"), &styled)?;
        for (what, name) in [("energy", "total energy"), ("log_drift", "log₁₀|drift|")] {
            self.rec.log_static(
                format!("{}/{what}/{run}", self.root),
                &rerun::SeriesLines::new()
                    .with_names([format!("{name} ({}{run})", self.tag)])
                    .with_colors([rerun::Color::from_rgb(r, g, b)]),
            )?;
        }
        Ok(())
    }

    fn frame(&mut self, f: &Frame<'_>) -> anyhow::Result<()> {
        let world = f.world;
        if let Some(b) = self.bounces.last_mut() {
            let vy = world.discs.vel_m_s[0].y;
            if b.last_vy_m_s < 0.0 && vy > 0.0 {
                b.count += 1;
                if b.count == BOUNCES {
                    b.drift_at_last = Some(f.drift);
                }
            }
            b.last_vy_m_s = vy;
            if b.count < BOUNCES {
                b.largest_drift = b.largest_drift.max(f.drift.abs());
            }
        }
        if !self.rec.is_enabled() {
            return Ok(());
        }
        let run = f.run;
        self.rec.set_duration_secs("sim_time", world.time_s());
        if world.sleeps() {
            let d = &world.discs;
            let asleep = d.by_id(d.asleep.iter().copied());
            if self.drawn_asleep.get(run) != Some(&asleep) {
                let colours = d.by_id(d.color_rgb.iter().copied());
                self.rec.log(
                    format!("{}/world/{run}/discs", self.root),
                    &rerun::Points2D::update_fields().with_colors(
                        colours
                            .iter()
                            .zip(&asleep)
                            .map(|(&c, &sleeping)| crate::record::drawn_color(c, sleeping)),
                    ),
                )?;
                self.drawn_asleep.insert(run.to_owned(), asleep);
            }
        }
        self.rec.log(
            format!("{}/world/{run}/discs", self.root),
            &rerun::Points2D::update_fields().with_positions(crate::record::view_positions(
                &world.discs,
                world.walls.height_m,
            )),
        )?;
        self.rec.log(
            format!("{}/energy/{run}", self.root),
            &rerun::Scalars::single(f.energy.total_j()),
        )?;
        self.rec.log(
            format!("{}/log_drift/{run}", self.root),
            &rerun::Scalars::single(f.drift.abs().max(crate::record::DRIFT_FLOOR).log10()),
        )?;
        Ok(())
    }
}

/// Run `scene` with its frames logged under `root`, returning each run's figures and the
/// chapter observer (for the bounces).
fn play<'a>(
    rec: &'a RecordingStream,
    root: String,
    tag: String,
    colour: Option<[u8; 3]>,
    scene: &mut Scene,
) -> anyhow::Result<(Vec<RunFigures>, Chapter<'a>)> {
    let mut chapter = Chapter {
        rec,
        root,
        tag,
        bounces: Vec::new(),
        run_index: 0,
        runs: scene.runs.len(),
        colour,
        drawn_asleep: std::collections::HashMap::new(),
    };
    let summaries = scene.simulate(&mut chapter)?;
    let figures = scene
        .runs
        .iter()
        .zip(&summaries)
        .map(|(r, s)| RunFigures {
            label: r.label.clone(),
            largest_drift: s.max_abs_drift,
            final_drift: s.final_drift,
            force_evaluations: r.world.force_evaluations,
            asleep: (r.world.discs.sleeping(), r.world.discs.len()),
        })
        .collect();
    Ok((figures, chapter))
}

/// `scene` built from its defaults edited by `edit`, through `integrators` (one run each,
/// labelled by integrator) or as the scene's own runs when `integrators` is empty.
fn build(
    name: &str,
    integrators: &[Integrator],
    edit: impl FnOnce(&mut SceneParams),
) -> anyhow::Result<Scene> {
    let entry = scenes::find(name).ok_or_else(|| anyhow::anyhow!("no scene {name}"))?;
    let mut params = (entry.defaults)();
    edit(&mut params);
    Ok(if integrators.is_empty() {
        entry.build(params)?
    } else {
        scenes::compare(entry, &params, integrators, &[])?
    })
}

/// The frames a lecture run logs, at most: enough to play smoothly, few enough that the
/// whole recording stays small.
pub const FRAMES_PER_RUN: u64 = 600;

/// A log interval of about [`FRAMES_PER_RUN`] frames over `duration_s` at `dt_s`.
#[must_use]
pub fn log_every(duration_s: f64, dt_s: f64) -> Option<u64> {
    Some(((duration_s / dt_s) as u64 / FRAMES_PER_RUN).max(1))
}

/// Run the whole lecture, logging it to `rec` when it is enabled; the figures either way.
///
/// # Errors
/// When a run fails or the stream rejects the data.
pub fn run(rec: &RecordingStream) -> anyhow::Result<Facts> {
    // 1. The Taylor series.
    let at = [PI - 1.0, PI + 1.0];
    let taylor_errors = at.map(|x| DEGREES.map(|n| (taylor(n, PI, x) - f(x)).abs()));
    if rec.is_enabled() {
        curves::log_taylor(rec)?;
    }
    // 2. The lecture's loop beside the event-exact bounce, one box each.
    let (lecture_gain, exact_drift) = step_chapter(rec)?;
    // 3. Better steps, on the ball and on the orbit.
    let methods = [Integrator::Midpoint, Integrator::Rk4, Integrator::Verlet];
    let mut better = Vec::new();
    for name in ["ball", "orbit"] {
        let mut scene = build(name, &methods, |p| {
            p.log_every = log_every(p.duration_s, p.dt_s);
        })?;
        let (figures, _) = play(
            rec,
            format!("better/{name}"),
            String::new(),
            None,
            &mut scene,
        )?;
        better.push((name.to_owned(), figures));
    }
    // 4. The assignment: each task as a short run.
    let tasks = task_chapter(rec)?;
    let facts = Facts {
        taylor_errors,
        lecture_gain,
        exact_drift,
        better,
        tasks,
    };
    if rec.is_enabled() {
        for (k, (root, _, _)) in CHAPTERS.iter().enumerate() {
            rec.log_static(
                format!("{root}/text"),
                &rerun::TextDocument::from_markdown(text(k, &facts)),
            )?;
        }
    }
    Ok(facts)
}

/// Chapter 2: the lecture's loop beside the event-exact bounce, one box each. The ball falls
/// from the box's middle; ten bounces take about 20 s. Returns the loop's relative energy
/// change after [`BOUNCES`] bounces and the event bounce's largest |drift| over them.
fn step_chapter(rec: &RecordingStream) -> anyhow::Result<(f64, f64)> {
    let duration_s = 21.0;
    let mut lecture = build("ball", &[Integrator::Euler], |p| {
        p.walls = WallModel::Lecture;
        p.duration_s = duration_s;
        p.log_every = Some(1);
    })?;
    lecture.runs[0].label = "lecture_loop".to_owned();
    let mut exact = build("ball", &[Integrator::Verlet], |p| {
        p.duration_s = duration_s;
        p.log_every = Some(1);
    })?;
    exact.runs[0].label = "event_bounce".to_owned();
    exact.runs[0].world.discs.color_rgb.fill([80, 160, 255]);
    lecture.runs.append(&mut exact.runs);
    lecture.tiled = true;
    let (_, chapter) = play(rec, "step".to_owned(), String::new(), None, &mut lecture)?;
    let lecture_gain = chapter.bounces[0].drift_at_last.unwrap_or(f64::NAN);
    let exact_drift = chapter.bounces[1].largest_drift;
    Ok((lecture_gain, exact_drift))
}

/// Chapter 4: each task of the assignment as a short run ([`TASKS`]), its figures by task.
fn task_chapter(rec: &RecordingStream) -> anyhow::Result<Vec<(String, Vec<RunFigures>)>> {
    let mut tasks = Vec::new();
    for ((task, name, restitution), colour) in TASKS.into_iter().zip(TASK_COLOURS) {
        let mut scene = build(name, &[], |p| {
            if let Some(e) = restitution {
                p.restitution = e;
            }
            p.duration_s = p.duration_s.min(10.0);
            p.log_every = log_every(p.duration_s, p.dt_s);
        })?;
        scene.tiled = scene.runs.len() > 1;
        let label = format!("task_{task}");
        let (figures, _) = play(
            rec,
            format!("tasks/{label}"),
            format!("task {task}: "),
            colour,
            &mut scene,
        )?;
        tasks.push((label, figures));
    }
    Ok(tasks)
}
