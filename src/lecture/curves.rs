//! Chapter 1's views: f and its Taylor polynomials around π, and log₁₀ of their errors, as
//! 2D line strips with their grids and names.

use super::series::{f, taylor, DEGREES};
use rerun::RecordingStream;
use std::f64::consts::PI;

/// The curves' colours: f grey, then each polynomial's.
const COLOURS: [[u8; 3]; 4] = [
    crate::record::NEUTRAL_RGB,
    [80, 140, 240],
    [240, 160, 40],
    [90, 200, 90],
];

/// Where x lands on chapter 1's horizontal axis, in view units.
fn px(x: f64) -> f32 {
    ((x - PI) * TAYLOR_X_SCALE) as f32
}

/// Chapter 1's curves as 2D line strips: f and its polynomials (`taylor/curves/…`, y scaled
/// by [`TAYLOR_Y_SCALE`] and clipped to ±[`TAYLOR_Y_CLIP`]), and log₁₀ of each error
/// (`taylor/errors/…`), against x from π − 3 to π + 3, with grid lines at π + k.
pub(super) fn log_taylor(rec: &RecordingStream) -> anyhow::Result<()> {
    // f itself (no degree), then each polynomial.
    let mut curves: Vec<(String, Option<u32>)> = vec![("f(x) = sin(x)·e^(−x)".to_owned(), None)];
    for n in DEGREES {
        curves.push((format!("{n} term{}", if n > 1 { "s" } else { "" }), Some(n)));
    }
    let (curve_ends, error_ends) = log_curves(rec, &curves)?;
    // Each curve's name right of its plot, level with where the curve leaves it, moved
    // apart where two would overlap ([`crate::record::spread`]).
    for (root, ends) in [
        ("taylor/curves", &curve_ends),
        ("taylor/errors", &error_ends),
    ] {
        let wanted: Vec<f64> = ends.iter().map(|&(_, y)| y).collect();
        let at = crate::record::spread(&wanted, TAYLOR_NAME_GAP);
        for (&(k, _), y) in ends.iter().zip(at) {
            rec.log_static(
                format!("{root}/{k}/name"),
                &rerun::Points2D::new([[px(PI + 3.0) + TAYLOR_NAME_RIGHT, y as f32]])
                    .with_labels([curves[k].0.as_str()])
                    .with_colors([colour(COLOURS[k])])
                    .with_radii([0.0]),
            )?;
        }
    }
    log_curves_grid(rec)?;
    log_errors_grid(rec)
}

/// Where each curve leaves its plot: (the curve's index, the height there).
type Ends = Vec<(usize, f64)>;

/// Each curve of `curves` (a name, and a degree, none for f itself) and, for the
/// polynomials, its error; returns where each curve and each error leaves its plot, by curve.
fn log_curves(
    rec: &RecordingStream,
    curves: &[(String, Option<u32>)],
) -> anyhow::Result<(Ends, Ends)> {
    let xs: Vec<f64> = (0..=600).map(|i| PI - 3.0 + f64::from(i) / 100.0).collect();
    let mut curve_ends = Vec::new();
    let mut error_ends = Vec::new();
    for (k, (_, degree)) in curves.iter().enumerate() {
        let g = |x: f64| degree.map_or_else(|| f(x), |n| taylor(n, PI, x));
        let rgb = colour(COLOURS[k]);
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
                .with_colors([rgb])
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
                    .with_colors([rgb])
                    .with_radii([0.04]),
            )?;
        }
    }
    Ok((curve_ends, error_ends))
}

/// The grid's grey.
const GRID_GREY: [u8; 3] = [90, 90, 90];
/// The grid labels' grey.
const LABEL_GREY: [u8; 3] = [200, 200, 200];

/// An RGB triple as a colour.
fn colour([r, g, b]: [u8; 3]) -> rerun::Color {
    rerun::Color::from_rgb(r, g, b)
}

/// The x grid lines' positions: π + k for k in −3..=3.
fn x_ticks() -> Vec<f64> {
    (-3..=3).map(|k| PI + f64::from(k)).collect()
}

/// The x ticks' labels under `root`, at height `y_label`: π, π + 1, π − 1, …
fn log_x_labels(rec: &RecordingStream, root: &str, y_label: f32) -> anyhow::Result<()> {
    let x_ticks = x_ticks();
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
            .with_colors([colour(LABEL_GREY)])
            .with_radii([0.02]),
    )?;
    Ok(())
}

/// The curves' grid: x = π + k and the axis, and its labels.
fn log_curves_grid(rec: &RecordingStream) -> anyhow::Result<()> {
    let (lo, hi) = (
        -TAYLOR_Y_CLIP * TAYLOR_Y_SCALE,
        TAYLOR_Y_CLIP * TAYLOR_Y_SCALE,
    );
    rec.log_static(
        "taylor/curves/grid",
        &rerun::LineStrips2D::new(
            x_ticks()
                .iter()
                .map(|&x| vec![[px(x), lo as f32], [px(x), hi as f32]])
                .chain([vec![[px(PI - 3.0), 0.0], [px(PI + 3.0), 0.0]]]),
        )
        .with_colors([colour(GRID_GREY)])
        .with_radii([0.01]),
    )?;
    log_x_labels(rec, "taylor/curves", (hi * 1.08) as f32)?;
    let values = [-0.2, -0.1, 0.0, 0.1, 0.2];
    rec.log_static(
        "taylor/curves/grid/y",
        &rerun::Points2D::new(
            values
                .iter()
                .map(|&v| [px(PI - 3.3), (-v * TAYLOR_Y_SCALE) as f32]),
        )
        .with_labels(values.iter().map(|v| format!("{v}")))
        .with_colors([colour(LABEL_GREY)])
        .with_radii([0.02]),
    )?;
    Ok(())
}

/// The errors' grid: x = π + k and every other decade of the error, and its labels.
fn log_errors_grid(rec: &RecordingStream) -> anyhow::Result<()> {
    let decades: Vec<i32> = (-16..=0).step_by(2).collect();
    let top = 0.0;
    let bottom = 16.0 * TAYLOR_ERROR_SCALE;
    rec.log_static(
        "taylor/errors/grid",
        &rerun::LineStrips2D::new(
            x_ticks()
                .iter()
                .map(|&x| vec![[px(x), top as f32], [px(x), bottom as f32]])
                .chain(decades.iter().map(|&d| {
                    let y = (-f64::from(d) * TAYLOR_ERROR_SCALE) as f32;
                    vec![[px(PI - 3.0), y], [px(PI + 3.0), y]]
                })),
        )
        .with_colors([colour(GRID_GREY)])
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
        .with_colors([colour(LABEL_GREY)])
        .with_radii([0.02]),
    )?;
    log_x_labels(rec, "taylor/errors", (bottom * 1.05) as f32)
}

/// The least distance between two of chapter 1's curve names, in view units: a label's
/// height.
const TAYLOR_NAME_GAP: f64 = 0.3;
/// How far right of chapter 1's plots the curves' names are centred, in view units: half
/// the longest name's width.
pub(super) const TAYLOR_NAME_RIGHT: f32 = 1.4;

/// Chapter 1's view units per unit of x.
pub(super) const TAYLOR_X_SCALE: f64 = 1.0;
/// Chapter 1's view units per unit of f.
pub(super) const TAYLOR_Y_SCALE: f64 = 10.0;
/// The largest |f| chapter 1 draws.
pub(super) const TAYLOR_Y_CLIP: f64 = 0.25;
/// Chapter 1's view units per decade of error.
pub(super) const TAYLOR_ERROR_SCALE: f64 = 0.25;
