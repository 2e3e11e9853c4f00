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

use crate::integrators::Integrator;
use crate::scenes::{self, Scene, SceneParams};
use crate::simulate::{Frame, Observer};
use crate::walls::WallModel;
use crate::world::World;
use rerun::RecordingStream;
use std::f64::consts::PI;

/// The lecture's function, f(x) = sin(x)·e^(−x).
#[must_use]
pub fn f(x: f64) -> f64 {
    x.sin() * (-x).exp()
}

/// The k-th derivative of [`f`] at x: 2^(k/2)·e^(−x)·sin(x + 3kπ/4), since
/// f = Im(e^((−1+i)x)) and −1 + i = √2·e^(3iπ/4).
#[must_use]
pub fn derivative(k: u32, x: f64) -> f64 {
    2f64.powf(f64::from(k) / 2.0) * (-x).exp() * (x + 3.0 * f64::from(k) * PI / 4.0).sin()
}

/// The Taylor polynomial of [`f`] around `a` up to degree `n` (n terms past f(a)), at x.
#[must_use]
pub fn taylor(n: u32, a: f64, x: f64) -> f64 {
    let mut factorial = 1.0;
    (0..=n)
        .map(|k| {
            if k > 0 {
                factorial *= f64::from(k);
            }
            derivative(k, a) * (x - a).powi(k as i32) / factorial
        })
        .sum()
}

/// The degrees chapter 1 draws: 1, 2 and 5 terms past f(π).
pub const DEGREES: [u32; 3] = [1, 2, 5];
/// Bounces after which chapter 2 reads the energies.
pub const BOUNCES: usize = 10;

/// The chapters, in the lecture's order: (root, tab title, the lecture's Polish heading).
pub const CHAPTERS: [(&str, &str, &str); 4] = [
    ("taylor", "1. The Taylor series", "Teoria: Szereg Taylora"),
    (
        "step",
        "2. From the series to a step",
        "Metoda Eulera · Aplikacja w animacji (odbijająca się piłka)",
    ),
    (
        "better",
        "3. Better steps",
        "Dalej: Metoda MidPoint · Metoda RK4 · Metoda Verleta",
    ),
    ("tasks", "4. The assignment", "Zadania „Dyski”"),
];

/// One run's figures: its label, largest |drift| over its frames, final drift and force
/// evaluations.
#[derive(Clone, Debug, PartialEq)]
pub struct RunFigures {
    /// The run's label (`rk4`, `mu_0.1`).
    pub label: String,
    /// Largest |relative drift| over the reported frames.
    pub largest_drift: f64,
    /// Relative drift at the last step.
    pub final_drift: f64,
    /// Force evaluations.
    pub force_evaluations: u64,
    /// Discs asleep at the end, of how many.
    pub asleep: (usize, usize),
}

/// Every figure the chapters' texts quote.
#[derive(Clone, Debug, PartialEq)]
pub struct Facts {
    /// |f − Tₙ| at π − 1 and π + 1, for each of [`DEGREES`].
    pub taylor_errors: [[f64; 3]; 2],
    /// The lecture loop's relative energy change after [`BOUNCES`] bounces.
    pub lecture_gain: f64,
    /// The event-exact bounce's largest |drift| over its first [`BOUNCES`] bounces.
    pub exact_drift: f64,
    /// Chapter 3: per scene (`ball`, `orbit`), each method's figures.
    pub better: Vec<(String, Vec<RunFigures>)>,
    /// Chapter 4: per task (`1. bounce`, …), each run's figures.
    pub tasks: Vec<(String, Vec<RunFigures>)>,
}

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

/// The assignment's tasks as chapter 4 runs them: (task, scene, restitution when not the
/// scene's own). Task 4 runs twice: elastic, and at e = 0.5, where the pile comes to rest.
pub const TASKS: [(&str, &str, Option<f64>); 6] = [
    ("1", "bounce", None),
    ("2", "discs", None),
    ("3", "drag", None),
    ("4", "collisions", None),
    ("4b", "collisions", Some(0.5)),
    ("5", "orbit", None),
];

/// Each task's colour in chapter 4's drift plot and on its box's name, no two alike: grey,
/// orange, the drag lanes' own (red, green, blue), yellow, pink and cyan.
pub const TASK_COLOURS: [Option<[u8; 3]>; 6] = [
    Some(crate::record::NEUTRAL_RGB),
    Some([230, 159, 0]),
    None,
    Some([240, 228, 66]),
    Some([204, 121, 167]),
    Some([0, 200, 200]),
];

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
        log_taylor(rec)?;
    }
    // 2. The lecture's loop beside the event-exact bounce, one box each. The ball falls
    // from the box's middle; ten bounces take about 20 s.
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

/// Chapter 1's curves as 2D line strips: f and its polynomials (`taylor/curves/…`, y scaled
/// by [`TAYLOR_Y_SCALE`] and clipped to ±[`TAYLOR_Y_CLIP`]), and log₁₀ of each error
/// (`taylor/errors/…`), against x from π − 3 to π + 3, with grid lines at π + k.
fn log_taylor(rec: &RecordingStream) -> anyhow::Result<()> {
    let xs: Vec<f64> = (0..=600).map(|i| PI - 3.0 + f64::from(i) / 100.0).collect();
    let px = |x: f64| ((x - PI) * TAYLOR_X_SCALE) as f32;
    let colours = [
        crate::record::NEUTRAL_RGB,
        [80, 140, 240],
        [240, 160, 40],
        [90, 200, 90],
    ];
    // f itself (no degree), then each polynomial.
    let mut curves: Vec<(String, Option<u32>)> = vec![("f(x) = sin(x)·e^(−x)".to_owned(), None)];
    for n in DEGREES {
        curves.push((format!("{n} term{}", if n > 1 { "s" } else { "" }), Some(n)));
    }
    // Each curve's name right of its plot, level with where the curve leaves it, moved
    // apart where two would overlap ([`crate::record::spread`]).
    let mut curve_ends = Vec::new();
    let mut error_ends = Vec::new();
    for (k, (_, degree)) in curves.iter().enumerate() {
        let g = |x: f64| degree.map_or_else(|| f(x), |n| taylor(n, PI, x));
        let [r, gr, b] = colours[k];
        let colour = rerun::Color::from_rgb(r, gr, b);
        // Clipped: a strip breaks where the polynomial leaves the plot.
        let mut strips: Vec<Vec<[f32; 2]>> = vec![Vec::new()];
        for &x in &xs {
            let y = g(x);
            if y.abs() <= TAYLOR_Y_CLIP {
                strips
                    .last_mut()
                    .expect("a strip")
                    .push([px(x), (-y * TAYLOR_Y_SCALE) as f32]);
            } else if !strips.last().expect("a strip").is_empty() {
                strips.push(Vec::new());
            }
        }
        strips.retain(|s| s.len() > 1);
        if let Some(&[_, y]) = strips.last().and_then(|s| s.last()) {
            curve_ends.push((k, f64::from(y)));
        }
        rec.log_static(
            format!("taylor/curves/{k}"),
            &rerun::LineStrips2D::new(strips)
                .with_colors([colour])
                .with_radii([0.04]),
        )?;
        if k > 0 {
            let errors: Vec<[f32; 2]> = xs
                .iter()
                .map(|&x| {
                    let e = (g(x) - f(x)).abs().max(1e-17).log10();
                    [px(x), (-e * TAYLOR_ERROR_SCALE) as f32]
                })
                .collect();
            if let Some(&[_, y]) = errors.last() {
                error_ends.push((k, f64::from(y)));
            }
            rec.log_static(
                format!("taylor/errors/{k}"),
                &rerun::LineStrips2D::new([errors])
                    .with_colors([colour])
                    .with_radii([0.04]),
            )?;
        }
    }
    for (root, ends) in [
        ("taylor/curves", &curve_ends),
        ("taylor/errors", &error_ends),
    ] {
        let wanted: Vec<f64> = ends.iter().map(|&(_, y)| y).collect();
        let at = crate::record::spread(&wanted, TAYLOR_NAME_GAP);
        for (&(k, _), y) in ends.iter().zip(at) {
            let [r, gr, b] = colours[k];
            rec.log_static(
                format!("{root}/{k}/name"),
                &rerun::Points2D::new([[px(PI + 3.0) + TAYLOR_NAME_RIGHT, y as f32]])
                    .with_labels([curves[k].0.as_str()])
                    .with_colors([rerun::Color::from_rgb(r, gr, b)])
                    .with_radii([0.0]),
            )?;
        }
    }
    // Grids: x = π + k, and the decades of the error.
    let grey = rerun::Color::from_rgb(90, 90, 90);
    let x_ticks: Vec<f64> = (-3..=3).map(|k| PI + f64::from(k)).collect();
    let (lo, hi) = (
        -TAYLOR_Y_CLIP * TAYLOR_Y_SCALE,
        TAYLOR_Y_CLIP * TAYLOR_Y_SCALE,
    );
    let labels = |root: &str, y_label: f32| -> anyhow::Result<()> {
        rec.log_static(
            format!("{root}/grid/x"),
            &rerun::Points2D::new(x_ticks.iter().map(|&x| [px(x), y_label]))
                .with_labels(x_ticks.iter().map(|&x| {
                    let k = (x - PI).round() as i32;
                    match k {
                        0 => "π".to_owned(),
                        k => format!("π {} {}", if k > 0 { "+" } else { "−" }, k.abs()),
                    }
                }))
                .with_colors([rerun::Color::from_rgb(200, 200, 200)])
                .with_radii([0.02]),
        )?;
        Ok(())
    };
    rec.log_static(
        "taylor/curves/grid",
        &rerun::LineStrips2D::new(
            x_ticks
                .iter()
                .map(|&x| vec![[px(x), lo as f32], [px(x), hi as f32]])
                .chain([vec![[px(PI - 3.0), 0.0], [px(PI + 3.0), 0.0]]]),
        )
        .with_colors([grey])
        .with_radii([0.01]),
    )?;
    labels("taylor/curves", (hi * 1.08) as f32)?;
    let values = [-0.2, -0.1, 0.0, 0.1, 0.2];
    rec.log_static(
        "taylor/curves/grid/y",
        &rerun::Points2D::new(
            values
                .iter()
                .map(|&v| [px(PI - 3.3), (-v * TAYLOR_Y_SCALE) as f32]),
        )
        .with_labels(values.iter().map(|v| format!("{v}")))
        .with_colors([rerun::Color::from_rgb(200, 200, 200)])
        .with_radii([0.02]),
    )?;
    let decades: Vec<i32> = (-16..=0).step_by(2).collect();
    let top = 0.0;
    let bottom = 16.0 * TAYLOR_ERROR_SCALE;
    rec.log_static(
        "taylor/errors/grid",
        &rerun::LineStrips2D::new(
            x_ticks
                .iter()
                .map(|&x| vec![[px(x), top as f32], [px(x), bottom as f32]])
                .chain(decades.iter().map(|&d| {
                    let y = (-f64::from(d) * TAYLOR_ERROR_SCALE) as f32;
                    vec![[px(PI - 3.0), y], [px(PI + 3.0), y]]
                })),
        )
        .with_colors([grey])
        .with_radii([0.01]),
    )?;
    rec.log_static(
        "taylor/errors/grid/y",
        &rerun::Points2D::new(
            decades
                .iter()
                .map(|&d| [px(PI - 3.3), (-f64::from(d) * TAYLOR_ERROR_SCALE) as f32]),
        )
        .with_labels(decades.iter().map(|d| format!("1e{d}")))
        .with_colors([rerun::Color::from_rgb(200, 200, 200)])
        .with_radii([0.02]),
    )?;
    labels("taylor/errors", (bottom * 1.05) as f32)?;
    Ok(())
}

/// The least distance between two of chapter 1's curve names, in view units: a label's
/// height.
const TAYLOR_NAME_GAP: f64 = 0.3;
/// How far right of chapter 1's plots the curves' names are centred, in view units: half
/// the longest name's width.
const TAYLOR_NAME_RIGHT: f32 = 1.4;

/// Chapter 1's view units per unit of x.
const TAYLOR_X_SCALE: f64 = 1.0;
/// Chapter 1's view units per unit of f.
const TAYLOR_Y_SCALE: f64 = 10.0;
/// The largest |f| chapter 1 draws.
const TAYLOR_Y_CLIP: f64 = 0.25;
/// Chapter 1's view units per decade of error.
const TAYLOR_ERROR_SCALE: f64 = 0.25;

/// `3.6e-6`: a figure as the texts quote it.
#[must_use]
pub fn figure(x: f64) -> String {
    format!("{x:.2e}")
}

/// Chapter `k`'s text (0-based), from the figures.
#[must_use]
pub fn text(k: usize, facts: &Facts) -> String {
    let (_, title, polish) = CHAPTERS[k];
    let body = match k {
        0 => {
            let [minus, plus] = facts.taylor_errors;
            let mut table = crate::table::Table::new(&["x", "1 term", "2 terms", "5 terms"]);
            for (x, errors) in [("π − 1", minus), ("π + 1", plus)] {
                let mut row = vec![x.to_owned()];
                row.extend(errors.iter().map(|&e| figure(e)));
                table.push(row);
            }
            let table = table.markdown();
            format!(
                "The lecture starts from Taylor's expansion: a smooth f near x₀ is a polynomial in \
(x − x₀), f(x₀ + h) = f(x₀) + f′(x₀)·h + f″(x₀)·h²/2 + …, and a few terms already do.\n\n\
Here f(x) = sin(x)·e^(−x), expanded around π with 1, 2 and 5 terms past f(π). Top: f \
(grey) and the polynomials; below: their error |f − Tₙ|, log₁₀. \"The near neighbourhood \
need not be so near\": one unit from π the errors are\n\n\
{table}\n\
Each term more wins a factor; the error dips to round-off only at π itself.\n\n\
**Try next:** `cargo run --release --example taylor_series`."
            )
        }
        1 => format!(
            "Cut the series after the first term and it becomes a step: with a = g, \
p(t₀ + dt) = p(t₀) + v·dt + g·dt²/2 + …, and dropping dt² gives explicit Euler, a first-order \
method. The lecture's algorithm:\n\n\
1. set the position y(0) and the velocity v(0);\n\
2. loop:\n\
3. y = y + v·dt;\n\
4. v = v + g·dt;\n\
5. if y < R, v = −v (the bounce);\n\
6. draw the ball;\n\
7. back to 2.\n\n\
and its code:\n\n```\ny = y + v*dt;\nv = v + g*dt;\nif (y < RADIUS) v = -v;\n```\n\n\
Left box: that loop (dt = 0.01 s). Right box: Verlet with the bounce located in time \
(`--walls exact`), from the same drop. After {BOUNCES} bounces the lecture loop's energy \
has changed by **{}** of its start: Euler's drift and the flip at the end of the step \
both add energy. The event bounce's largest drift over the same bounces is **{}**: \
round-off. Watch the left ball climb higher at every bounce.\n\n\
**Try next:** `discs compare ball --dt 0.01,0.005,0.0025`.",
            figure(facts.lecture_gain),
            figure(facts.exact_drift)
        ),
        2 => {
            let mut table = crate::table::Table::new(&[
                "scene",
                "method",
                "largest |drift|",
                "force evaluations",
            ]);
            for (scene, runs) in &facts.better {
                for r in runs {
                    table.push(vec![
                        scene.to_string(),
                        r.label.clone(),
                        figure(r.largest_drift),
                        r.force_evaluations.to_string(),
                    ]);
                }
            }
            let rows = table.markdown();
            format!(
                "More of the series per step buys accuracy. Midpoint takes a half step to \
evaluate the force in the middle (second order), RK4 four evaluations per step (fourth \
order), and Verlet, x(t + dt) = x + v·dt + a·dt²/2 with the velocity from the average of \
the old and new accelerations, is second order and symplectic: its energy error stays \
bounded instead of growing. On the ball, under constant gravity, the path is a parabola \
and all three are exact: only round-off shows. On the orbit each method's error shows its \
order:\n\n{rows}\n\
The cost is the column on the right: RK4 pays four force evaluations per step.\n\n\
**Try next:** `discs compare orbit --dt 0.002,0.001,0.0005`."
            )
        }
        _ => {
            let about = [
                ("task_1", "Task 1, one disc that bounces off the walls and never sticks out past them (`discs bounce`)."),
                ("task_2", "Task 2, N discs with random positions, velocities, masses, sizes and colours (`discs discs`)."),
                ("task_3", "Task 3, Stokes drag F = −6πμRv at several viscosities: each lane falls to its own terminal speed (`discs drag`)."),
                ("task_4", "Task 4, collisions between discs, elastic: a hot gas under gravity that never settles (`discs collisions`)."),
                ("task_4b", "Task 4 with e = 0.5: the pile settles and its discs fall asleep (`discs collisions --restitution 0.5`)."),
                ("task_5", "Task 5, an inverse-square pull toward the centre of the box (`discs orbit`)."),
            ];
            let mut list = String::new();
            for (task, runs) in &facts.tasks {
                let what = about.iter().find(|(t, _)| t == task).map_or("", |(_, w)| w);
                let drifts: Vec<String> = runs
                    .iter()
                    .map(|r| {
                        let asleep = match r.asleep {
                            (0, _) => String::new(),
                            (k, n) => format!(" ({k} of {n} discs asleep)"),
                        };
                        format!("{} {}{asleep}", r.label, figure(r.final_drift))
                    })
                    .collect();
                list.push_str(&format!(
                    "- **{task}**: {what} Final drift: {}.\n",
                    drifts.join(", ")
                ));
            }
            format!(
                "The assignment, \"Dyski\", in five tasks, each a short run here with its final \
energy drift (E − E0)/|E0|, the ledger counting what drag, inelastic contacts and sleeping \
take:\n\n{list}\n\
**Try next:** any task at your own settings, e.g. `discs collisions --n 2000 --restitution 0.5`."
            )
        }
    };
    format!("# {title}\n\n*{polish}*\n\n{body}\n")
}

/// The lecture's plots, by origin: none shows its legend, which covers the curves; each
/// view's name says which colour is which.
pub const PLOTS: [&str; 5] = [
    "/step/energy",
    "/step/log_drift",
    "/better/ball/log_drift",
    "/better/orbit/log_drift",
    "/tasks",
];

/// The lecture's layout: one tab per chapter, each its views beside its text; only chapter
/// `only` (1-based) when given. Chapter 1's plots are framed to show their axes' numbers and
/// their curves' names, and chapter 2's boxes whole; no plot shows a legend ([`PLOTS`]).
#[must_use]
pub fn layout(only: Option<usize>) -> crate::output::Layout {
    let (lo, hi) = (
        -TAYLOR_Y_CLIP * TAYLOR_Y_SCALE,
        TAYLOR_Y_CLIP * TAYLOR_Y_SCALE,
    );
    let right = 3.0 * TAYLOR_X_SCALE + 2.0 * f64::from(TAYLOR_NAME_RIGHT) + 0.3;
    let bottom = 16.0 * TAYLOR_ERROR_SCALE;
    // Chapter 2's two boxes side by side, framed whole with their names above them.
    let ball = scenes::find("ball").map(|e| (e.defaults)());
    let (w, h) = ball.map_or((10.0, 10.0), |p| (p.width_m, p.height_m));
    let [x1, _] = crate::record::tile_offset_m(1, 2, w as f32, h as f32);
    let margin = crate::record::BOX_MARGIN * w.max(h);
    crate::output::Layout {
        blueprint: blueprint(only),
        bounds: vec![
            (
                "/taylor/curves".to_owned(),
                [-3.9, right, lo - 0.2, hi * 1.2],
            ),
            (
                "/taylor/errors".to_owned(),
                [-3.9, right, -0.3, bottom * 1.12],
            ),
            (
                "/step/world".to_owned(),
                [-margin, f64::from(x1) + w + margin, -margin, h + margin],
            ),
        ],
        hidden_legends: PLOTS.iter().map(|&p| p.to_owned()).collect(),
    }
}

/// The lecture's views and panels ([`layout`]).
#[must_use]
pub fn blueprint(only: Option<usize>) -> rerun::blueprint::Blueprint {
    use rerun::blueprint::components::{LoopMode, PanelState, PlayState};
    use rerun::blueprint::{
        Blueprint, BlueprintPanel, ContainerLike, Horizontal, SelectionPanel, Spatial2DView, Tabs,
        TextDocumentView, TimePanel, TimeSeriesView, Vertical,
    };
    let text = |root: &str| -> ContainerLike {
        TextDocumentView::new("What it shows")
            .with_origin(format!("/{root}/text"))
            .into()
    };
    let chapter = |k: usize, views: Vec<ContainerLike>| -> ContainerLike {
        let (root, title, _) = CHAPTERS[k];
        Horizontal::new([Vertical::new(views).into(), text(root)])
            .with_column_shares([0.62, 0.38])
            .with_name(title)
            .into()
    };
    let tabs = vec![
        chapter(
            0,
            vec![
                Spatial2DView::new("f and its Taylor polynomials around π")
                    .with_origin("/taylor/curves")
                    .into(),
                Spatial2DView::new("log₁₀ |f − Tₙ| (up: larger)")
                    .with_origin("/taylor/errors")
                    .into(),
            ],
        ),
        chapter(
            1,
            vec![
                Spatial2DView::new("The lecture's loop (left) and the event bounce (right)")
                    .with_origin("/step/world")
                    .into(),
                TimeSeriesView::new(
                    "Total energy (J): the lecture's loop red, the event bounce blue",
                )
                .with_origin("/step/energy")
                .into(),
                TimeSeriesView::new("log₁₀ |drift|: the lecture's loop red, the event bounce blue")
                    .with_origin("/step/log_drift")
                    .into(),
            ],
        ),
        chapter(
            2,
            vec![
                TimeSeriesView::new("Ball: log₁₀ |drift| of midpoint green, rk4 blue, verlet pink")
                    .with_origin("/better/ball/log_drift")
                    .into(),
                TimeSeriesView::new(
                    "Orbit: log₁₀ |drift| of midpoint green, rk4 blue, verlet pink",
                )
                .with_origin("/better/orbit/log_drift")
                .into(),
            ],
        ),
        chapter(
            3,
            vec![
                rerun::blueprint::Grid::new(TASKS.map(|(t, scene, _)| {
                    ContainerLike::from(
                        Spatial2DView::new(format!("Task {t}: discs {scene}"))
                            .with_origin(format!("/tasks/task_{t}/world")),
                    )
                }))
                .into(),
                TimeSeriesView::new(
                    "log₁₀ |drift| of every task, in the colour of its box's names",
                )
                .with_origin("/tasks")
                .with_contents(TASKS.map(|(t, _, _)| format!("+ /tasks/task_{t}/log_drift/**")))
                .into(),
            ],
        ),
    ];
    let tabs: Vec<ContainerLike> = tabs
        .into_iter()
        .enumerate()
        .filter(|(k, _)| only.is_none_or(|n| n == k + 1))
        .map(|(_, t)| t)
        .collect();
    Blueprint::new(Tabs::new(tabs))
        .with_blueprint_panel(BlueprintPanel::new().with_state(PanelState::Collapsed))
        .with_selection_panel(SelectionPanel::new().with_state(PanelState::Collapsed))
        .with_time_panel(
            TimePanel::new()
                .with_state(PanelState::Collapsed)
                .with_timeline("sim_time")
                .with_play_state(PlayState::Playing)
                .with_loop_mode(LoopMode::All),
        )
}
