//! How the box view draws: the walls, each tile of a grid of boxes, the discs' centres in the
//! view's coordinates, a run's colour and a sleeping disc's, and a bounded trail.

use super::entities::{EnergyPart, Entities};
use super::tiles::{tile_ranks, Grid};
use crate::scenes::Scene;
use crate::world::World;
use rerun::RecordingStream;

/// The walls of a `w`×`h` box, in the view's coordinates, grey.
fn walls_strip(w: f32, h: f32) -> rerun::LineStrips2D {
    rerun::LineStrips2D::new([[[0.0, 0.0], [w, 0.0], [w, h], [0.0, h], [0.0, 0.0]]])
        .with_colors([rerun::Color::from_rgb(200, 200, 200)])
}

/// How far above its box a box's name sits, as a fraction of the box's height.
pub(super) const NAME_ABOVE: f32 = 0.16;

/// One tile of a grid of boxes, rooted at `tile`: its static translation by `offset`, its
/// walls ([`Entities::tile_box`]) and, when given, its name in `rgb` centred above it
/// ([`Entities::tile_name`]), so that each box (or each column of a sweep) says whose it is.
///
/// # Errors
/// When the stream rejects the data.
pub fn log_tile(
    rec: &RecordingStream,
    tile: &str,
    (name, rgb): (Option<&str>, Option<[u8; 3]>),
    [x, y]: [f32; 2],
    (w, h): (f32, f32),
) -> anyhow::Result<()> {
    rec.log_static(tile, &rerun::Transform3D::from_translation([x, y, 0.0]))?;
    rec.log_static(Entities::tile_box(tile), &walls_strip(w, h))?;
    let [r, g, b] = rgb.unwrap_or([200; 3]);
    if let Some(name) = name {
        rec.log_static(
            Entities::tile_name(tile),
            &rerun::Points2D::new([[0.5 * w, -NAME_ABOVE * h]])
                .with_labels([name])
                .with_colors([rerun::Color::from_rgb(r, g, b)])
                .with_radii([0.0]),
        )?;
    }
    Ok(())
}

/// The discs' centres in the 2D view's coordinates (y down from the ceiling at `height_m`),
/// in identity order: the static radii and colours are, and storage order may change.
#[must_use]
pub fn view_positions(d: &crate::store::Discs, height_m: f64) -> Vec<[f32; 2]> {
    d.by_id(
        d.pos_m
            .iter()
            .map(|p| [p.x as f32, (height_m - p.y) as f32]),
    )
}

/// A run's colour in the plots: its discs' colour when they all share one (the lanes of a
/// viscosity sweep, the integrators of `discs compare`), so curve and discs match, else
/// grey ([`super::NEUTRAL_RGB`]), the one colour the plots' names give a lone run.
#[must_use]
pub fn run_color(world: &World) -> [u8; 3] {
    let colors = &world.discs.color_rgb;
    match colors.first() {
        Some(&c) if colors.iter().all(|&o| o == c) => c,
        _ => EnergyPart::Total.color(),
    }
}

/// The brightness of a view's second series, as a fraction of the run's colour.
pub const SECOND_SERIES_BRIGHTNESS: f64 = 0.55;

/// A sleeping disc's colour: its own at this fraction of its brightness.
pub const ASLEEP_BRIGHTNESS: f64 = 0.35;

/// `rgb` dimmed as a sleeping disc is drawn.
#[must_use]
pub fn dimmed([r, g, b]: [u8; 3]) -> [u8; 3] {
    [r, g, b].map(|c| (f64::from(c) * ASLEEP_BRIGHTNESS).round() as u8)
}

/// A disc's colour as drawn: its own, or [`dimmed`] while it sleeps.
#[must_use]
pub fn drawn_color(rgb: [u8; 3], asleep: bool) -> rerun::Color {
    let [r, g, b] = if asleep { dimmed(rgb) } else { rgb };
    rerun::Color::from_rgb(r, g, b)
}

/// Append `point` to `trail`, dropping the oldest points beyond `cap`.
pub(super) fn push_bounded(
    trail: &mut std::collections::VecDeque<[f32; 2]>,
    point: [f32; 2],
    cap: usize,
) {
    while trail.len() >= cap.max(1) {
        trail.pop_front();
    }
    trail.push_back(point);
}

/// The box, or in a tiled recording one box per run in a grid, so that no run hides another,
/// each named above it; runs that share one box are each named above their discs.
///
/// # Errors
/// When the stream rejects the data.
pub(super) fn log_boxes(rec: &RecordingStream, scene: &Scene) -> anyhow::Result<()> {
    // Every run of a scene shares one box; draw the walls the physics uses.
    let walls = scene.runs.first().map(|r| r.world.walls);
    let (w, h) = walls.map_or((0.0, 0.0), |b| (b.width_m as f32, b.height_m as f32));
    if scene.tiled {
        // One box per run, in a grid, so that no run hides another.
        let grid = Grid::of(scene);
        let ranks = tile_ranks(scene);
        for (k, run) in scene.runs.iter().enumerate() {
            // A sweep's column is named once, by its integrator, above its top box; the
            // view's name gives the rows' dt.
            let name = if grid.per_column.is_some() {
                run.world.integrator.name().to_owned()
            } else {
                run.label.replace('/', " ").replace("dt_", "dt ")
            };
            let name = grid.named(ranks[k]).then_some(name.as_str());
            log_tile(
                rec,
                &Entities::run(&run.label),
                (name, run.world.discs.color_rgb.first().copied()),
                grid.offset_m(ranks[k], w, h),
                (w, h),
            )?;
        }
    } else {
        rec.log_static(Entities::BOX, &walls_strip(w, h))?;
        if scene.runs.len() > 1 {
            // Runs that share the box (the lanes of a viscosity sweep): each named above
            // its discs, in its colour, as its curves are.
            for run in &scene.runs {
                let d = &run.world.discs;
                let x_m = d.pos_m.iter().map(|p| p.x).sum::<f64>() / d.len().max(1) as f64;
                let [r, g, b] = run_color(&run.world);
                rec.log_static(
                    Entities::run_name(&run.label),
                    &rerun::Points2D::new([[x_m as f32, -0.5 * NAME_ABOVE * h]])
                        .with_labels([run.label.as_str()])
                        .with_colors([rerun::Color::from_rgb(r, g, b)])
                        .with_radii([0.0]),
                )?;
            }
        }
    }
    Ok(())
}
