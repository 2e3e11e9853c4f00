//! The Rerun observer: turns frames into a `.rrd` recording (or a live viewer stream).
//!
//! Entity layout (the 2D view is y-down, so y is flipped to H − y when logged):
//! - `world/box`: the walls, static line strips. In a comparison ([`Scene::tiled`]) each run
//!   has its own, `world/<run>/box`, and `world/<run>` a static translation that puts its
//!   box beside the others in a grid ([`tile_offset_m`]).
//! - `world/<run>/discs`: `Points2D`, positions per frame, radii and colours static.
//! - `world/<run>/velocity`: `Arrows2D` from each disc, as long as the distance it covers in
//!   [`ARROW_TIME_S`] seconds (only up to [`MAX_ARROW_DISCS`] discs).
//! - `energy/<run>/{kinetic,potential,dissipated,total}` in joules, `drift/<run>`,
//!   `log_drift/<run>` (log₁₀ max(|drift|, [`DRIFT_FLOOR`]), so 1e-8 and 1e-4 read apart),
//!   `momentum/<run>/{x,y}` in kg·m/s, `speed/<run>/{mean,terminal}` in m/s and, with
//!   collisions, `contacts/<run>` (contacts resolved in the step) and `drift/<run>/correction`, drawn in
//!   the drift plot (the potential energy moved by end-of-step overlap pushes, relative to |E0|: the part of the
//!   drift that is the contact model's, not the integrator's): scalar series.
//! - `phase/<run>`: `LineStrips2D`, disc 0's phase-space trail, the last
//!   [`PHASE_TRAIL_POINTS`] frames of (coordinate, velocity) as the scene's [`Phase`] chooses
//!   (y against v_y, x against v_x, or r against v_r), velocity drawn upward. The whole trail
//!   is logged again at each frame, so a frame costs at most that many points.
//! - `parameters`: a static text document listing the scene's parameters.
//!
//! Timelines: `step` (sequence) and `sim_time` (duration). The wall-clock `log_time`
//! timeline is turned off, so the same run gives the same recording content.
//!
//! Where the recording goes, and how it is finished, is [`crate::output`]'s job.

use crate::output::{Destination, Layout, Output};
use crate::param::Param;
use crate::scenes::{Phase, Scene};
use crate::simulate::{Frame, Observer};
use crate::world::World;
use rerun::blueprint::{
    Blueprint, ContainerLike, Horizontal, Spatial2DView, Tabs, TextDocumentView, TimeSeriesView,
    Vertical,
};
use rerun::RecordingStream;
use std::path::Path;

pub use crate::scenes::{MAX_ARROW_DISCS, PHASE_TRAIL_POINTS};

/// The floor of the log-scale drift view: a run whose |drift| is below it (an exact run, or
/// round-off) is drawn as a flat line at log₁₀ of it.
pub const DRIFT_FLOOR: f64 = 1e-17;

/// Velocity arrows show the distance covered in this many seconds.
pub const ARROW_TIME_S: f64 = 0.2;

/// How often, in wall-clock time, a recorder saving to a file checks that the file writer is
/// still writing (see [`Recorder::checking_writes`]).
pub const WRITE_CHECK_EVERY: std::time::Duration = std::time::Duration::from_secs(1);

/// Logs a scene's frames to a [`RecordingStream`].
pub struct Recorder {
    rec: RecordingStream,
    /// When the file writer was last checked; `None` when writes are not checked.
    write_checked: Option<std::time::Instant>,
    /// What the phase-space view plots.
    phase: Phase,
    /// Each run's phase-space trail, oldest first, in the view's coordinates.
    trails: std::collections::HashMap<String, std::collections::VecDeque<[f32; 2]>>,
}

impl Recorder {
    /// Start recording `scene`: logs the box and the parameters statically.
    ///
    /// # Errors
    /// When the stream rejects the static data.
    pub fn new(rec: RecordingStream, scene: &Scene) -> anyhow::Result<Self> {
        let recorder = Recorder {
            rec,
            write_checked: None,
            phase: scene.phase,
            trails: std::collections::HashMap::new(),
        };
        if !recorder.rec.is_enabled() {
            return Ok(recorder);
        }
        recorder.rec.set_log_time_enabled(false);
        // Every run of a scene shares one box; draw the walls the physics uses.
        let walls = scene.runs.first().map(|r| r.world.walls);
        let (w, h) = walls.map_or((0.0, 0.0), |b| (b.width_m as f32, b.height_m as f32));
        let walls_strip = || {
            rerun::LineStrips2D::new([[[0.0, 0.0], [w, 0.0], [w, h], [0.0, h], [0.0, 0.0]]])
                .with_colors([rerun::Color::from_rgb(200, 200, 200)])
        };
        if scene.tiled {
            // One box per run, in a grid, so that no run hides another.
            let n = scene.runs.len();
            for (k, run) in scene.runs.iter().enumerate() {
                let [x, y] = tile_offset_m(k, n, w, h);
                recorder.rec.log_static(
                    format!("world/{}", run.label),
                    &rerun::Transform3D::from_translation([x, y, 0.0]),
                )?;
                recorder
                    .rec
                    .log_static(format!("world/{}/box", run.label), &walls_strip())?;
            }
        } else {
            recorder.rec.log_static("world/box", &walls_strip())?;
        }
        recorder.rec.log_static(
            "parameters",
            &rerun::TextDocument::from_markdown(parameters_markdown(scene, None)),
        )?;
        Ok(recorder)
    }

    /// Log the parameters document again, now with each run's final drift and measured cost
    /// (`results`, in run order), so the recording carries the speed/accuracy trade.
    ///
    /// # Errors
    /// When the stream rejects the document.
    pub fn log_results(&self, scene: &Scene, results: &[(f64, RunCost)]) -> anyhow::Result<()> {
        if self.rec.is_enabled() {
            self.rec.log_static(
                "parameters",
                &rerun::TextDocument::from_markdown(parameters_markdown(scene, Some(results))),
            )?;
        }
        Ok(())
    }

    /// Check, every [`WRITE_CHECK_EVERY`] of wall time, that the stream's file writer is still
    /// alive, so a run whose disk fills up stops with an error within about a second instead
    /// of computing frames that can no longer be saved. Rerun's file writer stops at its first
    /// write error and only logs it; a flush then fails. For file sinks only: a live viewer
    /// that is closed would fail the check too.
    #[must_use]
    pub fn checking_writes(mut self) -> Self {
        self.write_checked = Some(std::time::Instant::now());
        self
    }

    fn check_writes(&mut self, step: u64) -> anyhow::Result<()> {
        let Some(checked) = self.write_checked else {
            return Ok(());
        };
        if checked.elapsed() < WRITE_CHECK_EVERY {
            return Ok(());
        }
        self.write_checked = Some(std::time::Instant::now());
        self.rec
            .flush_blocking()
            .map_err(|e| anyhow::anyhow!("the file writer stopped by step {step} ({e})"))
    }

    fn series(&self, path: String, name: String) -> anyhow::Result<()> {
        self.rec
            .log_static(path, &rerun::SeriesLines::new().with_names([name]))?;
        Ok(())
    }

    /// A series drawn in the run's disc colour, when all its discs share one (the lanes of a
    /// viscosity sweep, the integrators of `discs compare`), so curve and discs match.
    fn run_series(&self, path: String, name: String, world: &World) -> anyhow::Result<()> {
        let colors = &world.discs.color_rgb;
        let lines = rerun::SeriesLines::new().with_names([name]);
        let lines = match colors.first() {
            Some(&[r, g, b]) if colors.iter().all(|c| *c == colors[0]) => {
                lines.with_colors([rerun::Color::from_rgb(r, g, b)])
            }
            _ => lines,
        };
        self.rec.log_static(path, &lines)?;
        Ok(())
    }

    /// Add disc 0's phase-space point to the run's trail, drop the oldest past
    /// [`PHASE_TRAIL_POINTS`], and log the trail.
    fn log_phase(&mut self, run: &str, world: &World) -> anyhow::Result<()> {
        let d = &world.discs;
        let Some(k) = d.slot_of(0) else {
            return Ok(());
        };
        let centre_m = 0.5 * glam::DVec2::new(world.walls.width_m, world.walls.height_m);
        let [q, p] = self.phase.point(d.pos_m[k], d.vel_m_s[k], centre_m);
        let trail = self.trails.entry(run.to_owned()).or_default();
        // The view is y-down: velocity is drawn upward.
        push_bounded(trail, [q as f32, -p as f32], PHASE_TRAIL_POINTS);
        self.rec.log(
            format!("phase/{run}"),
            &rerun::LineStrips2D::update_fields().with_strips([trail.iter().copied()]),
        )?;
        Ok(())
    }

    fn scalar(&self, path: String, value: f64) -> anyhow::Result<()> {
        self.rec.log(path, &rerun::Scalars::single(value))?;
        Ok(())
    }
}

impl Observer for Recorder {
    fn begin_run(&mut self, run: &str, world: &World) -> anyhow::Result<()> {
        if !self.rec.is_enabled() {
            return Ok(());
        }
        let d = &world.discs;
        // In identity order, as the positions are logged.
        let colors: Vec<rerun::Color> = d
            .by_id(d.color_rgb.iter().copied())
            .into_iter()
            .map(|[r, g, b]| rerun::Color::from_rgb(r, g, b))
            .collect();
        let mut styled = rerun::Points2D::update_fields()
            .with_radii(d.by_id(d.radius_m.iter().map(|&r| r as f32)))
            .with_colors(colors.iter().copied());
        if !d.label_by_id.is_empty() {
            styled = styled
                .with_labels(d.label_by_id.iter().map(String::as_str))
                .with_show_labels(true);
        }
        self.rec.log_static(format!("world/{run}/discs"), &styled)?;
        if let Some([r, g, b]) = d.slot_of(0).map(|k| d.color_rgb[k]) {
            self.rec.log_static(
                format!("phase/{run}"),
                &rerun::LineStrips2D::update_fields()
                    .with_colors([rerun::Color::from_rgb(r, g, b)]),
            )?;
        }
        self.trails.insert(run.to_owned(), Default::default());
        if d.len() <= MAX_ARROW_DISCS {
            // Each arrow in its disc's colour, so a run's arrows share its discs' colour.
            self.rec.log_static(
                format!("world/{run}/velocity"),
                &rerun::Arrows2D::update_fields().with_colors(colors),
            )?;
        }
        for kind in ["kinetic", "potential", "dissipated"] {
            self.series(format!("energy/{run}/{kind}"), format!("{kind} ({run})"))?;
        }
        self.run_series(
            format!("energy/{run}/total"),
            format!("total ({run})"),
            world,
        )?;
        self.run_series(format!("drift/{run}"), format!("drift ({run})"), world)?;
        self.run_series(
            format!("log_drift/{run}"),
            format!("log₁₀|drift| ({run})"),
            world,
        )?;
        for axis in ["x", "y"] {
            self.series(
                format!("momentum/{run}/{axis}"),
                format!("p_{axis} ({run})"),
            )?;
        }
        self.run_series(
            format!("speed/{run}/mean"),
            format!("mean speed ({run})"),
            world,
        )?;
        if world.terminal_speed_m_s().is_some() {
            self.series(
                format!("speed/{run}/terminal"),
                format!("terminal speed ({run})"),
            )?;
        }
        if world.collisions.is_some() {
            self.series(
                format!("contacts/{run}"),
                format!("contacts per step ({run})"),
            )?;
            self.series(
                format!("drift/{run}/correction"),
                format!("contact correction ΔE_pot/|E0| ({run})"),
            )?;
        }
        Ok(())
    }

    fn frame(&mut self, f: &Frame<'_>) -> anyhow::Result<()> {
        if !self.rec.is_enabled() {
            return Ok(());
        }
        let (run, world) = (f.run, f.world);
        self.check_writes(world.step)?;
        self.rec.set_time_sequence("step", world.step as i64);
        self.rec.set_duration_secs("sim_time", world.time_s());
        let d = &world.discs;
        let h = world.walls.height_m;
        // In identity order: the static radii and colours are, and storage order may change.
        let positions: Vec<[f32; 2]> =
            d.by_id(d.pos_m.iter().map(|p| [p.x as f32, (h - p.y) as f32]));
        self.rec.log(
            format!("world/{run}/discs"),
            &rerun::Points2D::update_fields().with_positions(positions.iter().copied()),
        )?;
        if d.len() <= MAX_ARROW_DISCS {
            let arrows = d.by_id(
                d.vel_m_s
                    .iter()
                    .map(|v| [(v.x * ARROW_TIME_S) as f32, (-v.y * ARROW_TIME_S) as f32]),
            );
            self.rec.log(
                format!("world/{run}/velocity"),
                &rerun::Arrows2D::update_fields()
                    .with_vectors(arrows)
                    .with_origins(positions),
            )?;
        }
        self.log_phase(run, world)?;
        let e = f.energy;
        self.scalar(format!("energy/{run}/kinetic"), e.kinetic_j)?;
        self.scalar(format!("energy/{run}/potential"), e.potential_j)?;
        self.scalar(format!("energy/{run}/dissipated"), e.dissipated_j)?;
        self.scalar(format!("energy/{run}/total"), e.total_j())?;
        self.scalar(format!("drift/{run}"), f.drift)?;
        self.scalar(
            format!("log_drift/{run}"),
            f.drift.abs().max(DRIFT_FLOOR).log10(),
        )?;
        self.scalar(format!("momentum/{run}/x"), f.momentum_kg_m_s.x)?;
        self.scalar(format!("momentum/{run}/y"), f.momentum_kg_m_s.y)?;
        self.scalar(format!("speed/{run}/mean"), world.mean_speed_m_s())?;
        if let Some(terminal) = world.terminal_speed_m_s() {
            self.scalar(format!("speed/{run}/terminal"), terminal)?;
        }
        if let Some(c) = &world.collisions {
            self.scalar(format!("contacts/{run}"), c.contacts as f64)?;
            self.scalar(format!("drift/{run}/correction"), f.correction)?;
        }
        Ok(())
    }
}

/// Append `point` to `trail`, dropping the oldest points beyond `cap`.
fn push_bounded(trail: &mut std::collections::VecDeque<[f32; 2]>, point: [f32; 2], cap: usize) {
    while trail.len() >= cap.max(1) {
        trail.pop_front();
    }
    trail.push_back(point);
}

/// Where run `k` of `n` is drawn in a tiled recording ([`Scene::tiled`]): a grid of
/// ⌈√n⌉ columns of W×H boxes with a gap of 5% of the larger side, in the view's y-down
/// coordinates.
#[must_use]
pub fn tile_offset_m(k: usize, n: usize, w: f32, h: f32) -> [f32; 2] {
    let cols = (n as f64).sqrt().ceil().max(1.0) as usize;
    let gap = 0.05 * w.max(h);
    [(k % cols) as f32 * (w + gap), (k / cols) as f32 * (h + gap)]
}

/// What one run cost: measured by the caller's clock around the run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunCost {
    /// Force evaluations the integrator made.
    pub force_evaluations: u64,
    /// Disc-steps per second of wall-clock time.
    pub disc_steps_per_s: f64,
}

impl RunCost {
    /// The cost of `run`, which took `wall_s` seconds.
    #[must_use]
    pub fn of(run: &crate::scenes::Run, wall_s: f64) -> Self {
        let w = &run.world;
        RunCost {
            force_evaluations: w.force_evaluations,
            disc_steps_per_s: w.discs.len() as f64 * w.step as f64 / wall_s.max(1e-9),
        }
    }
}

/// The scene's parameters as Markdown, logged into every recording: one row per flag (from
/// [`crate::scenes::CheckedParams::settings`], the listing `--help` shows too), then one row
/// per run with its own integrator, dt, viscosity and discs, and, once the runs are done
/// (`results`), each run's final drift and measured cost. Settings that differ between runs
/// (the integrators of `discs compare`) appear only in the runs table.
#[must_use]
pub fn parameters_markdown(scene: &Scene, results: Option<&[(f64, RunCost)]>) -> String {
    let mixed = scene
        .runs
        .windows(2)
        .any(|w| w[0].world.integrator != w[1].world.integrator);
    let mut md = format!(
        "| parameter | value |\n|---|---|\n| scene | {} |\n",
        scene.name
    );
    for s in scene.params.settings() {
        if mixed && matches!(s.param, Param::Integrator | Param::Tolerance) {
            continue;
        }
        md.push_str(&format!("| {} | {} |\n", s.param, s.value));
    }
    let mut columns = vec!["run", "integrator", "dt", "viscosity", "discs"];
    if results.is_some() {
        columns.extend(["final drift", "force evaluations", "disc-steps/s"]);
    }
    md.push('\n');
    md.push_str(&markdown_head(&columns));
    for (k, run) in scene.runs.iter().enumerate() {
        let w = &run.world;
        let integrator = match w.integrator {
            crate::integrators::Integrator::Dopri5 { tolerance } => {
                format!("dopri5 (tolerance {tolerance})")
            }
            crate::integrators::Integrator::Ias15 { epsilon } => {
                format!("ias15 (ε {epsilon})")
            }
            other => other.name().to_owned(),
        };
        let viscosity = w
            .forces
            .drag
            .map_or("none".to_owned(), |d| format!("{} Pa·s", d.viscosity_pa_s));
        md.push_str(&format!(
            "| {} | {integrator} | {} s | {viscosity} | {} |",
            run.label,
            w.dt_s,
            w.discs.len()
        ));
        if let Some((drift, cost)) = results.and_then(|r| r.get(k)) {
            md.push_str(&format!(
                " {drift:+.3e} | {} | {:.2e} |",
                cost.force_evaluations, cost.disc_steps_per_s
            ));
        }
        md.push('\n');
    }
    md
}

/// How the viewer starts playing a recording.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Playback {
    /// Play on the `sim_time` timeline at real speed from the start, looping. The default.
    #[default]
    FromStart,
    /// Follow the newest data: a finished file opens at its last frame, with the whole
    /// curves drawn; a live run is watched as it is computed.
    AtEnd,
}

/// The default layout: the box on the left, energy, drift and speed plots on the right, the
/// side panels collapsed, playing on `sim_time`.
#[must_use]
pub fn blueprint(playback: Playback) -> Blueprint {
    layout(playback, None, None, false)
}

/// [`blueprint`] for `scene`, with its phase-space view below the box, and the box view
/// pinned to the box (or the grid of boxes) plus a margin of [`BOX_MARGIN`], so its framing
/// never changes between loads. With several runs (a viscosity sweep, `discs compare`), the
/// energy plot shows each run's total only, in the run's colour, so the legend stays readable;
/// the kinetic, potential and dissipated series stay in the recording (`energy/<run>/…`, one
/// click away in the viewer's entity tree).
#[must_use]
pub fn scene_blueprint(playback: Playback, scene: &Scene) -> Layout {
    let totals: Vec<String> = scene
        .runs
        .iter()
        .map(|r| format!("+ /energy/{}/total", r.label))
        .collect();
    let contacts = scene.runs.iter().any(|r| r.world.collisions.is_some());
    let blueprint = layout(
        playback,
        (scene.runs.len() > 1).then_some(totals),
        Some(scene.phase),
        contacts,
    );
    Layout {
        blueprint,
        bounds: vec![("/world".to_owned(), box_bounds_m(scene))],
    }
}

/// The box view's margin around the walls, as a fraction of the larger extent: room for the
/// velocity arrows of discs at the walls.
pub const BOX_MARGIN: f64 = 0.08;

/// What the box view shows: [x_min, x_max, y_min, y_max] in the view's coordinates, the box
/// (or, in a tiled recording, the grid of boxes) plus [`BOX_MARGIN`].
#[must_use]
pub fn box_bounds_m(scene: &Scene) -> [f64; 4] {
    let Some(walls) = scene.runs.first().map(|r| r.world.walls) else {
        return [0.0, 1.0, 0.0, 1.0];
    };
    let (w, h) = (walls.width_m as f32, walls.height_m as f32);
    let n = if scene.tiled { scene.runs.len() } else { 1 };
    let (mut x1, mut y1) = (w, h);
    for k in 0..n {
        let [x, y] = tile_offset_m(k, n, w, h);
        (x1, y1) = (x1.max(x + w), y1.max(y + h));
    }
    let m = BOX_MARGIN * f64::from(x1.max(y1));
    [-m, f64::from(x1) + m, -m, f64::from(y1) + m]
}

/// The layout, with the energy plot limited to `energy_contents` when given. With `phase`
/// (a scene's recording), a phase-space view below the box, and the speed plot shares tabs
/// with momentum, the contact counts (when `contacts`) and the parameters document.
fn layout(
    playback: Playback,
    energy_contents: Option<Vec<String>>,
    phase: Option<Phase>,
    contacts: bool,
) -> Blueprint {
    use rerun::blueprint::components::{LoopMode, PanelState, PlayState};
    use rerun::blueprint::{BlueprintPanel, SelectionPanel, TimePanel};
    let time_panel = TimePanel::new()
        .with_state(PanelState::Collapsed)
        .with_timeline("sim_time")
        .with_playback_speed(1.0);
    let time_panel = match playback {
        Playback::FromStart => time_panel
            .with_play_state(PlayState::Playing)
            .with_loop_mode(LoopMode::All),
        Playback::AtEnd => time_panel.with_play_state(PlayState::Following),
    };
    Blueprint::new(
        Horizontal::new([
            match phase {
                Some(phase) => Vertical::new([
                    Spatial2DView::new("Box").with_origin("/world").into(),
                    Spatial2DView::new(phase.title())
                        .with_origin("/phase")
                        .into(),
                ])
                .with_row_shares([0.65, 0.35])
                .into(),
                None => Spatial2DView::new("Box").with_origin("/world").into(),
            },
            Vertical::new([
                match energy_contents {
                    Some(totals) => TimeSeriesView::new("Total energy per run (J)")
                        .with_origin("/energy")
                        .with_contents(totals)
                        .into(),
                    None => TimeSeriesView::new("Energy (J)")
                        .with_origin("/energy")
                        .into(),
                },
                TimeSeriesView::new("log₁₀ |drift| (floor 1e-17: exact)")
                    .with_origin("/log_drift")
                    .into(),
                TimeSeriesView::new("Relative drift (E - E0)/|E0|")
                    .with_origin("/drift")
                    .into(),
                match phase {
                    // A scene's recording: the other series and the parameters, one tab away.
                    Some(_) => {
                        let mut tabs: Vec<ContainerLike> = vec![
                            TimeSeriesView::new("Speed (m/s)")
                                .with_origin("/speed")
                                .into(),
                            TimeSeriesView::new("Momentum (kg·m/s)")
                                .with_origin("/momentum")
                                .into(),
                        ];
                        if contacts {
                            tabs.push(
                                TimeSeriesView::new("Contacts per step")
                                    .with_origin("/contacts")
                                    .into(),
                            );
                        }
                        tabs.push(
                            TextDocumentView::new("Parameters")
                                .with_origin("/parameters")
                                .into(),
                        );
                        Tabs::new(tabs).into()
                    }
                    None => TimeSeriesView::new("Speed (m/s)")
                        .with_origin("/speed")
                        .into(),
                },
            ])
            .into(),
        ])
        .with_column_shares([0.55, 0.45]),
    )
    .with_blueprint_panel(BlueprintPanel::new().with_state(PanelState::Collapsed))
    .with_selection_panel(SelectionPanel::new().with_state(PanelState::Collapsed))
    .with_time_panel(time_panel)
}

/// Run `scene` and save it to the `.rrd` file at `path` with the default layout: written
/// beside `path` and moved into place once the stream is closed, so a failed start leaves an
/// existing file untouched. Returns each run's summary.
///
/// # Errors
/// An unwritable path, or the first error of a run (the frames before it are kept).
pub fn save_scene(
    scene: &mut Scene,
    path: &Path,
) -> anyhow::Result<Vec<crate::simulate::RunSummary>> {
    save_scene_watched(scene, path, &mut ())
}

/// [`save_scene`], with `watcher` also told every frame, after the recorder (the long-run
/// benchmark samples the process's memory this way).
///
/// # Errors
/// As [`save_scene`].
pub fn save_scene_watched(
    scene: &mut Scene,
    path: &Path,
    watcher: &mut impl Observer,
) -> anyhow::Result<Vec<crate::simulate::RunSummary>> {
    let output = Output::prepare(&Destination::File(path.to_path_buf()))?;
    let recorded = output.record(scene_blueprint(Playback::FromStart, scene), |rec| {
        let recorder = Recorder::new(rec, scene)?.checking_writes();
        scene.simulate(&mut (recorder, watcher))
    })?;
    Ok(recorded.value)
}

/// A Markdown table's header row and separator line, for `columns`.
#[must_use]
pub fn markdown_head(columns: &[&str]) -> String {
    format!(
        "| {} |\n|{}\n",
        columns.join(" | "),
        "---|".repeat(columns.len())
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_phase_trail_keeps_only_its_newest_points() {
        let mut trail = std::collections::VecDeque::new();
        for k in 0..(PHASE_TRAIL_POINTS + 10) {
            push_bounded(&mut trail, [k as f32, 0.0], PHASE_TRAIL_POINTS);
        }
        assert_eq!(
            trail.len(),
            PHASE_TRAIL_POINTS,
            "the trail must stay bounded"
        );
        assert_eq!(
            trail.front().map(|p| p[0]),
            Some(10.0),
            "the oldest must go first"
        );
    }
}
