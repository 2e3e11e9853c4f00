//! The work-precision views of a dt sweep ([`crate::sweep`]), drawn as 2D charts with their
//! own labelled grid: log₁₀ |drift| up, against log₁₀ dt (`sweep/dt/…`) and against log₁₀
//! force evaluations (`sweep/cost/…`), one colour per integrator, a dot per run, each
//! integrator named beside its line. A time-series view plots against
//! the viewer's one active timeline, so these are charts in the 2D view instead, which need
//! no timeline and show the whole sweep at once.

use super::entities::Entities;
use super::parameters::{parameters_markdown, RunCost};
use crate::scenes::Scene;
use crate::sweep::{Family, Point};
use rerun::RecordingStream;

/// A chart's width over its height, in the view's units.
pub const ASPECT: f64 = 1.4;
/// The chart's height in the view's units, whatever the decades it spans.
pub const HEIGHT: f64 = 100.0;
/// The grid's grey.
const GRID_RGB: [u8; 3] = [90, 90, 90];
/// The gap between the grid and its labels, as a fraction of the axis's span.
const LABEL_GAP: f64 = 0.06;
/// The labels' grey.
const LABEL_RGB: [u8; 3] = [200, 200, 200];

/// The most decades an axis labels each of; over more, every other one.
const MAX_LABELLED_DECADES: f64 = 6.0;

/// One axis of a chart, in log₁₀ of its quantity: its range and where its grid lines go.
struct Axis {
    lo: f64,
    hi: f64,
    ticks: Vec<f64>,
}

impl Axis {
    /// The axis over `values` (log₁₀ already), padded by a tenth of the span, with grid lines
    /// at every decade, or at 1, 2 and 5 of each decade when the span is under two decades.
    fn over(values: impl Iterator<Item = f64>) -> Option<Self> {
        let (lo, hi) = values
            .filter(|v| v.is_finite())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                (lo.min(v), hi.max(v))
            });
        if !lo.is_finite() {
            return None;
        }
        let pad = 0.1 * (hi - lo).max(0.3);
        let (lo, hi) = (lo - pad, hi + pad);
        let steps: &[f64] = if hi - lo < 2.0 {
            &[1.0, 2.0, 5.0]
        } else {
            &[1.0]
        };
        // Over many decades, a grid line every other decade, so that the labels do not
        // crowd each other.
        let every = if hi - lo > MAX_LABELLED_DECADES { 2 } else { 1 };
        let mut ticks = Vec::new();
        for decade in (lo.floor() as i32)..=(hi.ceil() as i32) {
            if decade.rem_euclid(every) != 0 {
                continue;
            }
            for &m in steps {
                let t = f64::from(decade) + m.log10();
                if (lo..=hi).contains(&t) {
                    ticks.push(t);
                }
            }
        }
        Some(Self { lo, hi, ticks })
    }
}

/// Where a point (log₁₀ x, log₁₀ y) lands in the view (y down, so larger errors are drawn
/// higher): the x axis spans `ASPECT·HEIGHT`, the y axis `HEIGHT`.
fn place(x: &Axis, y: &Axis, (px, py): (f64, f64)) -> [f32; 2] {
    let sx = ASPECT * HEIGHT / (x.hi - x.lo);
    let sy = HEIGHT / (y.hi - y.lo);
    [((px - x.lo) * sx) as f32, ((y.hi - py) * sy) as f32]
}

/// How far right of the grid the families' names sit, as a fraction of the x axis's span.
const NAME_RIGHT: f64 = 0.45;
/// The least vertical distance between two families' names, as a fraction of the y axis's
/// span: a label's height, so that none covers another.
const NAME_GAP: f64 = 0.16;

/// `1e-6`, or `2e-3` for 2·10⁻³: a tick's label.
fn tick_label(t: f64) -> String {
    format!("{:.0e}", 10f64.powf(t))
}

/// How a chart reads a run: its x (`x_name`, at `x_of` a run) and its drift.
type XAxis<'a> = (&'a str, fn(&Point) -> f64);

/// log₁₀ of a run's final |drift|, or of its largest when `largest`, floored at
/// [`super::style::DRIFT_FLOOR`].
fn drift(p: &Point, largest: bool) -> f64 {
    let d = if largest {
        p.largest_drift
    } else {
        p.final_drift.abs()
    };
    d.max(super::style::DRIFT_FLOOR).log10()
}

/// Draw one chart under `root`: its grid with labels (`x_name` below the axis), then per
/// family its name and its lines ([`log_family`]), at x = `x_of` a run.
fn chart(
    rec: &RecordingStream,
    root: &str,
    (families, colours): (&[Family], &[Vec<[u8; 3]>]),
    (x_name, x_of): XAxis<'_>,
) -> anyhow::Result<()> {
    let points = || families.iter().flat_map(|f| f.points.iter());
    let (Some(x), Some(y)) = (
        Axis::over(points().map(x_of)),
        Axis::over(points().flat_map(|p| [drift(p, false), drift(p, true)])),
    ) else {
        return Ok(());
    };
    log_grid(rec, root, (&x, &y), x_name)?;
    // Each family's name right of the grid, level with its final |drift| at the right end,
    // moved apart where two would overlap; an empty point past them keeps them in view.
    let ends: Vec<f64> = families
        .iter()
        .map(|f| {
            f.points
                .iter()
                .max_by(|a, b| x_of(a).total_cmp(&x_of(b)))
                .map_or(y.lo, |p| drift(p, false))
        })
        .collect();
    let name_at = super::style::spread(&ends, NAME_GAP * (y.hi - y.lo));
    let name_x = x.hi + NAME_RIGHT * (x.hi - x.lo);
    let edge = place(&x, &y, (x.hi + 2.0 * NAME_RIGHT * (x.hi - x.lo), y.lo));
    rec.log_static(
        format!("{root}/grid/edge"),
        &rerun::Points2D::new([edge]).with_radii([0.0]),
    )?;
    for ((f, shades), &name_y) in families.iter().zip(colours).zip(&name_at) {
        let [r, g, b] = shades[0];
        rec.log_static(
            format!("{root}/{}/name", f.integrator),
            &rerun::Points2D::new([place(&x, &y, (name_x, name_y))])
                .with_labels([f.integrator.name()])
                .with_colors([rerun::Color::from_rgb(r, g, b)])
                .with_radii([0.0]),
        )?;
    }
    for (f, shades) in families.iter().zip(colours) {
        log_family(
            rec,
            &format!("{root}/{}", f.integrator),
            (f, shades),
            (&x, &y),
            x_of,
        )?;
    }
    Ok(())
}

/// A chart's grid and its labels, which sit outside it: the x ticks' below it with the axis's
/// name `x_name` once below them, the y ticks' to its left.
fn log_grid(
    rec: &RecordingStream,
    root: &str,
    (x, y): (&Axis, &Axis),
    x_name: &str,
) -> anyhow::Result<()> {
    let mut grid = Vec::new();
    let mut labels = Vec::new();
    let mut at = Vec::new();
    let (below, left) = (LABEL_GAP * (y.hi - y.lo), 2.0 * LABEL_GAP * (x.hi - x.lo));
    for &t in &x.ticks {
        grid.push(vec![place(x, y, (t, y.lo)), place(x, y, (t, y.hi))]);
        labels.push(tick_label(t));
        at.push(place(x, y, (t, y.lo - below)));
    }
    labels.push(x_name.to_owned());
    at.push(place(x, y, (0.5 * (x.lo + x.hi), y.lo - 3.5 * below)));
    for &t in &y.ticks {
        grid.push(vec![place(x, y, (x.lo, t)), place(x, y, (x.hi, t))]);
        labels.push(tick_label(t));
        at.push(place(x, y, (x.lo - left, t)));
    }
    let [r, g, b] = GRID_RGB;
    rec.log_static(
        format!("{root}/grid"),
        &rerun::LineStrips2D::new(grid)
            .with_colors([rerun::Color::from_rgb(r, g, b)])
            .with_radii([0.15]),
    )?;
    let [r, g, b] = LABEL_RGB;
    rec.log_static(
        format!("{root}/grid/labels"),
        &rerun::Points2D::new(at)
            .with_labels(labels)
            .with_colors([rerun::Color::from_rgb(r, g, b)])
            .with_radii([0.4]),
    )?;
    Ok(())
}

/// One family's lines under `base`: its final |drift| (a thick line with a marker per run, in
/// the run's shade) and its largest |drift| (a thin line), in its first run's colour.
fn log_family(
    rec: &RecordingStream,
    base: &str,
    (f, shades): (&Family, &[[u8; 3]]),
    (x, y): (&Axis, &Axis),
    x_of: fn(&Point) -> f64,
) -> anyhow::Result<()> {
    let line = |largest: bool| -> Vec<[f32; 2]> {
        f.points
            .iter()
            .map(|p| place(x, y, (x_of(p), drift(p, largest))))
            .collect()
    };
    let [r, g, b] = shades[0];
    let colour = rerun::Color::from_rgb(r, g, b);
    rec.log_static(
        format!("{base}/largest"),
        &rerun::LineStrips2D::new([line(true)])
            .with_colors([colour])
            .with_radii([0.25]),
    )?;
    let finals = line(false);
    rec.log_static(
        format!("{base}/final"),
        &rerun::LineStrips2D::new([finals.clone()])
            .with_colors([colour])
            .with_radii([0.7]),
    )?;
    rec.log_static(
        format!("{base}/final/runs"),
        &rerun::Points2D::new(finals)
            .with_colors(
                shades
                    .iter()
                    .map(|&[r, g, b]| rerun::Color::from_rgb(r, g, b)),
            )
            .with_radii([1.6]),
    )?;
    Ok(())
}

/// Log the sweep's two charts. `colours` holds each family's runs' colours, in the family's
/// order.
///
/// # Errors
/// When the stream rejects the data.
pub fn log(
    rec: &RecordingStream,
    families: &[Family],
    colours: &[Vec<[u8; 3]>],
) -> anyhow::Result<()> {
    let runs = (families, colours);
    chart(
        rec,
        Entities::SWEEP_DT,
        runs,
        ("dt (s)", |p| p.dt_s.log10()),
    )?;
    let cost = |p: &Point| (p.force_evaluations.max(1) as f64).log10();
    chart(rec, Entities::SWEEP_COST, runs, ("force evaluations", cost))?;
    Ok(())
}

/// A dt sweep's work-precision views, and the parameters document again with each
/// integrator's observed order: `points` holds each run's final and largest drift and cost,
/// in run order, and `results` each run's final drift and cost. Nothing for a single dt.
///
/// # Errors
/// When the stream rejects the data.
pub(super) fn log_sweep(
    rec: &RecordingStream,
    scene: &Scene,
    results: &[(f64, RunCost)],
    points: &[Point],
) -> anyhow::Result<()> {
    let families = crate::sweep::families(points);
    if families.is_empty() {
        return Ok(());
    }
    // The parameters document ends with each integrator's observed order.
    let mut doc = parameters_markdown(scene, Some(results));
    doc.push_str("\n## Observed order on this scene\n\nThe slope of log₁₀ of the largest |drift| against log₁₀ dt (`src/sweep.rs`):\n\n");
    for f in &families {
        doc.push_str(&format!("- {}\n", f.line()));
    }
    rec.log_static(
        Entities::PARAMETERS,
        &rerun::TextDocument::from_markdown(doc),
    )?;
    let colour_of = |p: &Point| {
        scene
            .runs
            .iter()
            .find(|r| r.world.integrator == p.integrator && r.world.dt_s == p.dt_s)
            .and_then(|r| r.world.discs.color_rgb.first().copied())
            .unwrap_or([200, 200, 200])
    };
    let colours: Vec<Vec<[u8; 3]>> = families
        .iter()
        .map(|f| f.points.iter().map(colour_of).collect())
        .collect();
    log(rec, &families, &colours)
}
