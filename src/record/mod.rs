//! The Rerun observer: turns frames into a `.rrd` recording (or a live viewer stream).
//!
//! Every entity path is named once, by [`Entities`]; [`entities::markdown_table`] lists them
//! with what each holds (the entity table of `docs/guide.md` is its output). The 2D view is y-down, so
//! y is flipped to H − y when logged.
//!
//! The parts: this file holds the [`Recorder`]; `blueprint` the default layout; `parameters`
//! the parameters document and the runs' costs; [`entities`] the entity paths.
//!
//! Timelines: `step` (sequence) and `sim_time` (duration). The wall-clock `log_time`
//! timeline is turned off, so the same run gives the same recording content.
//!
//! Where the recording goes, and how it is finished, is [`crate::output`]'s job.

mod blueprint;
pub mod entities;
mod parameters;
pub mod speeds;
mod style;
mod work_precision;

pub use blueprint::{
    blueprint, box_bounds_m, scene_blueprint, tile_offset_m, tile_ranks, Grid, Playback,
    BOX_MARGIN, MAX_NAMED_ORDER_RUNS, PLOTS,
};
pub use entities::{EnergyPart, Entities, ZPart};
pub use parameters::{parameters_markdown, RunCost};
pub use style::{
    arrow_time_s, spread, ARROW_BOX_FRACTION, ARROW_TIME_S, DRIFT_FLOOR, NEUTRAL_RGB,
    SPEEDS_EVERY_S, Z_LEAST_RANGE,
};

use crate::output::{Destination, Output};
use crate::scenes::{Phase, Scene};
use crate::simulate::{Frame, Observer};
use crate::world::World;
use rerun::RecordingStream;
use std::path::Path;

pub use crate::scenes::{MAX_ARROW_DISCS, PHASE_TRAIL_POINTS};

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
    /// The factor its velocity is drawn at ([`blueprint::phase_scale`]).
    phase_scale: f64,
    /// Each run's phase-space trail, oldest first, in the view's coordinates.
    trails: std::collections::HashMap<String, std::collections::VecDeque<[f32; 2]>>,
    /// Each run's sleeping discs as last drawn, in identity order (runs whose discs may
    /// sleep only): the awake and sleeping discs are logged whole again when it changes.
    drawn_asleep: std::collections::HashMap<String, Option<Vec<bool>>>,
    /// Each metered run's kT when its Maxwell–Boltzmann histogram was last logged: it is
    /// logged again only when kT moves (an elastic gas logs it once).
    laws_at_kt: std::collections::HashMap<String, f64>,
    /// Each metered run's speed chart and the bins it was drawn for, as its law was last
    /// logged ([`speeds`]).
    speed_charts: std::collections::HashMap<String, (speeds::SpeedChart, crate::thermo::SpeedBins)>,
    /// Each metered run's simulated time when its speed histogram was last logged.
    speeds_at_s: std::collections::HashMap<String, f64>,
    /// Each granular run's simulated time and dissipated energy when its granular
    /// thermodynamics were last logged ([`crate::granular`]).
    granular_at: std::collections::HashMap<String, (f64, f64)>,
    /// The run whose frames carry the drift plot's least range ([`DRIFT_LEAST_RANGE`]): the
    /// first, as the runs share one timeline.
    scale_run: Option<String>,
    /// Each run's velocity arrows' time ([`arrow_time_s`]), fixed at its start.
    arrow_s: std::collections::HashMap<String, f64>,
    /// Whether the scene has one run, whose energy plot shows every part, the total grey.
    single_run: bool,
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
            phase_scale: blueprint::phase_scale(scene),
            trails: std::collections::HashMap::new(),
            drawn_asleep: std::collections::HashMap::new(),
            laws_at_kt: std::collections::HashMap::new(),
            speeds_at_s: std::collections::HashMap::new(),
            speed_charts: std::collections::HashMap::new(),
            granular_at: std::collections::HashMap::new(),
            scale_run: None,
            arrow_s: std::collections::HashMap::new(),
            single_run: scene.runs.len() == 1,
        };
        if !recorder.rec.is_enabled() {
            return Ok(recorder);
        }
        recorder.rec.set_log_time_enabled(false);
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
                    &recorder.rec,
                    &Entities::run(&run.label),
                    (name, run.world.discs.color_rgb.first().copied()),
                    grid.offset_m(ranks[k], w, h),
                    (w, h),
                )?;
            }
        } else {
            recorder.rec.log_static(Entities::BOX, &walls_strip(w, h))?;
            if scene.runs.len() > 1 {
                // Runs that share the box (the lanes of a viscosity sweep): each named above
                // its discs, in its colour, as its curves are.
                for run in &scene.runs {
                    let d = &run.world.discs;
                    let x_m = d.pos_m.iter().map(|p| p.x).sum::<f64>() / d.len().max(1) as f64;
                    let [r, g, b] = run_color(&run.world);
                    recorder.rec.log_static(
                        Entities::run_name(&run.label),
                        &rerun::Points2D::new([[x_m as f32, -0.5 * NAME_ABOVE * h]])
                            .with_labels([run.label.as_str()])
                            .with_colors([rerun::Color::from_rgb(r, g, b)])
                            .with_radii([0.0]),
                    )?;
                }
            }
        }
        recorder.rec.log_static(
            Entities::PARAMETERS,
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
                Entities::PARAMETERS,
                &rerun::TextDocument::from_markdown(parameters_markdown(scene, Some(results))),
            )?;
        }
        Ok(())
    }

    /// Log the work-precision views of a dt sweep ([`crate::sweep`]), and the parameters
    /// document again with each integrator's observed order: `points` holds each run's final
    /// and largest drift and cost, in run order, and `results` what
    /// [`Recorder::log_results`] took. Nothing for a single dt.
    ///
    /// # Errors
    /// When the stream rejects the data.
    pub fn log_sweep(
        &self,
        scene: &Scene,
        results: &[(f64, RunCost)],
        points: &[crate::sweep::Point],
    ) -> anyhow::Result<()> {
        let families = crate::sweep::families(points);
        if families.is_empty() || !self.rec.is_enabled() {
            return Ok(());
        }
        // The parameters document ends with each integrator's observed order.
        let mut doc = parameters_markdown(scene, Some(results));
        doc.push_str("\n## Observed order on this scene\n\nThe slope of log₁₀ of the largest |drift| against log₁₀ dt (`src/sweep.rs`):\n\n");
        for f in &families {
            doc.push_str(&format!("- {}\n", f.line()));
        }
        self.rec.log_static(
            Entities::PARAMETERS,
            &rerun::TextDocument::from_markdown(doc),
        )?;
        let colour_of = |p: &crate::sweep::Point| {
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
        work_precision::log(&self.rec, &families, &colours)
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

    /// Wait until everything logged so far has been written.
    ///
    /// # Errors
    /// When the stream's writer has stopped: a full disk, or a reader that closed the pipe.
    pub fn flush(&self) -> anyhow::Result<()> {
        self.rec
            .flush_blocking()
            .map_err(|e| anyhow::anyhow!("the stream's writer stopped ({e})"))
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

    /// A series named `name`, in colour `rgb` when given, else in the viewer's own.
    fn series(&self, path: String, name: String, rgb: Option<[u8; 3]>) -> anyhow::Result<()> {
        let lines = rerun::SeriesLines::new().with_names([name]);
        let lines = match rgb {
            Some([r, g, b]) => lines.with_colors([rerun::Color::from_rgb(r, g, b)]),
            None => lines,
        };
        self.rec.log_static(path, &lines)?;
        Ok(())
    }

    /// A series drawn in the run's colour ([`run_color`]), so curve and discs match.
    fn run_series(&self, path: String, name: String, world: &World) -> anyhow::Result<()> {
        self.series(path, name, Some(run_color(world)))
    }

    /// A series drawn in the run's colour dimmed to [`SECOND_SERIES_BRIGHTNESS`]: the second
    /// series of a view (the terminal speed beside the mean, p_y beside p_x).
    fn dim_series(&self, path: String, name: String, world: &World) -> anyhow::Result<()> {
        let dim = run_color(world).map(|c| (f64::from(c) * SECOND_SERIES_BRIGHTNESS) as u8);
        self.series(path, name, Some(dim))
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
        let point = [q as f32, (-p * self.phase_scale) as f32];
        if d.is_asleep(k) && trail.back() == Some(&point) {
            // Asleep where the trail ends: the trail stays as it was, its last point at rest.
            return Ok(());
        }
        push_bounded(trail, point, PHASE_TRAIL_POINTS);
        self.rec.log(
            Entities::phase(run),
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
        if self.scale_run.is_none() {
            self.scale_run = Some(run.to_owned());
            let clear = rerun::Color::from_unmultiplied_rgba(0, 0, 0, 0);
            let invisible = |path: String, name: String| {
                self.rec.log_static(
                    path,
                    &rerun::SeriesLines::new()
                        .with_names([name])
                        .with_colors([clear]),
                )
            };
            if world.is_metered_gas() {
                for (path, _) in Entities::z_least_range() {
                    invisible(path, "least range shown".to_owned())?;
                }
            }
            for (path, sign) in Entities::drift_least_range() {
                let sign = if sign > 0.0 { "+" } else { "−" };
                invisible(
                    path,
                    format!("{sign}{DRIFT_LEAST_RANGE:e}: least range shown"),
                )?;
            }
        }
        let d = &world.discs;
        // In identity order, as the positions are logged.
        let colors: Vec<rerun::Color> = d
            .by_id(d.color_rgb.iter().copied())
            .into_iter()
            .map(|[r, g, b]| rerun::Color::from_rgb(r, g, b))
            .collect();
        if !sleeps(world) {
            // (Discs that may sleep are split between `discs` and `asleep`, each styled
            // whenever the split changes: [`Recorder::draw_discs`].)
            let mut styled = rerun::Points2D::update_fields()
                .with_radii(d.by_id(d.radius_m.iter().map(|&r| r as f32)))
                .with_colors(colors.iter().copied());
            if !d.label_by_id.is_empty() {
                styled = styled
                    .with_labels(d.label_by_id.iter().map(String::as_str))
                    .with_show_labels(true);
            }
            self.rec.log_static(Entities::discs(run), &styled)?;
        }
        if let Some([r, g, b]) = d.slot_of(0).map(|k| d.color_rgb[k]) {
            self.rec.log_static(
                Entities::phase(run),
                &rerun::LineStrips2D::update_fields()
                    .with_colors([rerun::Color::from_rgb(r, g, b)]),
            )?;
        }
        self.trails.insert(run.to_owned(), Default::default());
        self.arrow_s.insert(run.to_owned(), arrow_time_s(world));
        if d.len() <= MAX_ARROW_DISCS {
            // Each arrow in its disc's colour, so a run's arrows share its discs' colour.
            self.rec.log_static(
                Entities::velocity(run),
                &rerun::Arrows2D::update_fields().with_colors(colors),
            )?;
        }
        for part in [
            EnergyPart::Kinetic,
            EnergyPart::Potential,
            EnergyPart::Dissipated,
        ] {
            let name = format!("{} ({run})", part.name());
            self.series(Entities::energy(run, part), name, Some(part.color()))?;
        }
        let total_rgb = if self.single_run {
            EnergyPart::Total.color()
        } else {
            run_color(world)
        };
        self.series(
            Entities::energy(run, EnergyPart::Total),
            format!("total ({run})"),
            Some(total_rgb),
        )?;
        self.run_series(Entities::drift(run), format!("drift ({run})"), world)?;
        self.run_series(
            Entities::log_drift(run),
            format!("log₁₀|drift| ({run})"),
            world,
        )?;
        self.run_series(Entities::momentum(run, "x"), format!("p_x ({run})"), world)?;
        self.dim_series(Entities::momentum(run, "y"), format!("p_y ({run})"), world)?;
        self.run_series(
            Entities::mean_speed(run),
            format!("mean speed ({run})"),
            world,
        )?;
        if world.terminal_speed_m_s().is_some() {
            self.dim_series(
                Entities::terminal_speed(run),
                format!("terminal speed ({run})"),
                world,
            )?;
        }
        if world.collisions.is_some() {
            self.run_series(
                Entities::contacts(run),
                format!("contacts per step ({run})"),
                world,
            )?;
            self.dim_series(
                Entities::correction(run),
                format!("contact correction ΔE_pot/|E0| ({run})"),
                world,
            )?;
        }
        if sleeps(world) {
            self.run_series(
                Entities::sleeping(run),
                format!("sleeping discs ({run})"),
                world,
            )?;
            self.drawn_asleep.insert(run.to_owned(), None);
        }
        if world.is_metered_gas() {
            self.series(
                Entities::temperature(run),
                format!("kT = E_kin/N ({run})"),
                None,
            )?;
            self.run_series(
                Entities::boltzmann_h(run),
                format!("Boltzmann's H ({run})"),
                world,
            )?;
            for part in ZPart::ALL {
                self.series(Entities::z(run, part), part.legend(run), Some(part.color()))?;
            }
        }
        if world.is_granular() {
            self.run_series(
                Entities::granular_temperature(run),
                format!("granular temperature ({run})"),
                world,
            )?;
            if world.dissipates() {
                self.run_series(
                    Entities::dissipation(run),
                    format!("dissipation rate ({run})"),
                    world,
                )?;
            }
        }
        Ok(())
    }

    fn frame(&mut self, f: &Frame<'_>) -> anyhow::Result<()> {
        if !self.rec.is_enabled() {
            return Ok(());
        }
        let (run, world) = (f.run, f.world);
        self.check_writes(world.steps_taken)?;
        self.rec.set_time_sequence("step", world.steps_taken as i64);
        self.rec.set_duration_secs("sim_time", world.time_s());
        let d = &world.discs;
        let h = world.walls.height_m;
        let positions = view_positions(d, h);
        if sleeps(world) {
            self.draw_discs(run, world, &positions)?;
        } else {
            self.rec.log(
                Entities::discs(run),
                &rerun::Points2D::update_fields().with_positions(positions.iter().copied()),
            )?;
        }
        if d.len() <= MAX_ARROW_DISCS {
            let arrow_s = self.arrow_s.get(run).copied().unwrap_or(ARROW_TIME_S);
            let arrows = d.by_id(
                d.vel_m_s
                    .iter()
                    .map(|v| [(v.x * arrow_s) as f32, (-v.y * arrow_s) as f32]),
            );
            self.rec.log(
                Entities::velocity(run),
                &rerun::Arrows2D::update_fields()
                    .with_vectors(arrows)
                    .with_origins(positions),
            )?;
        }
        self.log_phase(run, world)?;
        let e = f.energy;
        self.scalar(Entities::energy(run, EnergyPart::Kinetic), e.kinetic_j)?;
        self.scalar(Entities::energy(run, EnergyPart::Potential), e.potential_j)?;
        self.scalar(
            Entities::energy(run, EnergyPart::Dissipated),
            e.dissipated_j,
        )?;
        self.scalar(Entities::energy(run, EnergyPart::Total), e.total_j())?;
        self.scalar(Entities::drift(run), f.drift)?;
        if self.scale_run.as_deref() == Some(run) {
            for (path, sign) in Entities::drift_least_range() {
                self.scalar(path, sign * DRIFT_LEAST_RANGE)?;
            }
        }
        self.scalar(
            Entities::log_drift(run),
            f.drift.abs().max(DRIFT_FLOOR).log10(),
        )?;
        self.scalar(Entities::momentum(run, "x"), f.momentum_kg_m_s.x)?;
        self.scalar(Entities::momentum(run, "y"), f.momentum_kg_m_s.y)?;
        self.scalar(Entities::mean_speed(run), world.mean_speed_m_s())?;
        if let Some(terminal) = world.terminal_speed_m_s() {
            self.scalar(Entities::terminal_speed(run), terminal)?;
        }
        if let Some(c) = &world.collisions {
            self.scalar(Entities::contacts(run), c.stats.contacts as f64)?;
            self.scalar(Entities::correction(run), f.correction)?;
        }
        if sleeps(world) {
            self.scalar(Entities::sleeping(run), d.sleeping() as f64)?;
        }
        let due = world.is_metered_gas()
            && self
                .speeds_at_s
                .get(run)
                .is_none_or(|&t| world.time_s() - t >= SPEEDS_EVERY_S - 1e-12);
        if due {
            // The thermodynamics move slowly: logged every SPEEDS_EVERY_S of simulated time.
            let kt_j = e.kinetic_j / d.len().max(1) as f64;
            self.scalar(Entities::temperature(run), kt_j)?;
            self.log_speeds(run, d, kt_j)?;
            self.speeds_at_s.insert(run.to_owned(), world.time_s());
            if let Some(Ok(z)) = world.thermo_reading() {
                self.scalar(Entities::z(run, ZPart::Virial), z.z_virial.0)?;
                self.scalar(Entities::z(run, ZPart::Wall), z.z_wall.0)?;
                let reference = z.kolafa_rottner().unwrap_or_else(|| z.henderson());
                self.scalar(Entities::z(run, ZPart::Reference), reference)?;
                if self.scale_run.as_deref() == Some(run) {
                    for (path, sign) in Entities::z_least_range() {
                        self.scalar(path, reference * (1.0 + sign * Z_LEAST_RANGE))?;
                    }
                }
            }
        }
        if world.is_granular() {
            self.log_granular(run, world, e.dissipated_j)?;
        }
        Ok(())
    }
}

impl Recorder {
    /// The speed histogram, Boltzmann's H and, when kT has moved by more than
    /// [`LAW_KT_TOLERANCE`] since it was last logged, the Maxwell–Boltzmann histogram at the
    /// frame's kT, averaged over at most [`MB_MASSES`] of the discs' masses, evenly spaced in
    /// storage ([`crate::thermo`]).
    fn log_speeds(&mut self, run: &str, d: &crate::store::Discs, kt_j: f64) -> anyhow::Result<()> {
        if kt_j.is_nan() || kt_j <= 0.0 {
            return Ok(());
        }
        let bins = crate::thermo::SpeedBins::new(&d.mass_kg, kt_j);
        let moved = self
            .laws_at_kt
            .get(run)
            .is_none_or(|&kt| (kt_j / kt - 1.0).abs() > LAW_KT_TOLERANCE);
        if moved {
            // The law, and the chart scaled to it: logged again only when kT moves.
            let stride = d.len().div_ceil(MB_MASSES).max(1);
            let masses: Vec<f64> = d.mass_kg.iter().step_by(stride).copied().collect();
            let peak = bins.law(&masses, kt_j).into_iter().fold(0.0, f64::max);
            let chart = speeds::SpeedChart::new(bins, peak);
            chart.log_grid(&self.rec, &format!("{}/{run}", Entities::SPEEDS))?;
            self.rec.log(
                Entities::maxwell_boltzmann(run),
                &speeds::law_strip(chart.law_curve(&masses, kt_j)),
            )?;
            self.laws_at_kt.insert(run.to_owned(), kt_j);
            self.speed_charts.insert(run.to_owned(), (chart, bins));
        }
        if let Some(&(chart, chart_bins)) = self.speed_charts.get(run) {
            self.rec.log(
                Entities::speeds(run),
                &speeds::measured_strip(chart.steps(chart_bins, &chart_bins.measured(&d.vel_m_s))),
            )?;
        }
        self.scalar(
            Entities::boltzmann_h(run),
            crate::thermo::boltzmann_h(&d.vel_m_s, &d.mass_kg, kt_j),
        )
    }
}

impl Recorder {
    /// A histogram as a bar chart: `values` over bins at `centres`, each `width` wide.
    fn histogram(
        &self,
        path: String,
        values: Vec<f64>,
        centres: &[f64],
        width: f64,
        [r, g, b, a]: [u8; 4],
    ) -> anyhow::Result<()> {
        self.rec.log(
            path,
            &rerun::BarChart::new(values)
                .with_abscissa(centres.to_vec())
                .with_widths(vec![width as f32; centres.len()])
                .with_color(rerun::Color::from_unmultiplied_rgba(r, g, b, a)),
        )?;
        Ok(())
    }

    /// A granular run's temperature, dissipation rate and, under gravity, its height
    /// histogram beside the barometric law ([`crate::granular`]), every [`SPEEDS_EVERY_S`] of
    /// simulated time. The law averages over at most [`MB_MASSES`] of the discs, evenly
    /// spaced in storage.
    fn log_granular(&mut self, run: &str, world: &World, dissipated_j: f64) -> anyhow::Result<()> {
        let now_s = world.time_s();
        let last = self.granular_at.get(run).copied();
        if last.is_some_and(|(t, _)| now_s - t < SPEEDS_EVERY_S - 1e-12) {
            return Ok(());
        }
        self.granular_at
            .insert(run.to_owned(), (now_s, dissipated_j));
        let d = &world.discs;
        let t_j = crate::granular::granular_temperature_j(&d.vel_m_s, &d.mass_kg);
        self.scalar(Entities::granular_temperature(run), t_j)?;
        if let Some((t, e)) = last.filter(|_| world.dissipates()) {
            self.scalar(Entities::dissipation(run), (dissipated_j - e) / (now_s - t))?;
        }
        let g = world.gravity_m_s2();
        if g <= 0.0 {
            return Ok(());
        }
        let bins = crate::granular::HeightBins::new(world.walls.height_m);
        let centres = bins.centres_m();
        self.histogram(
            Entities::heights(run),
            bins.measured(&d.pos_m),
            &centres,
            bins.width_m,
            HEIGHTS_RGBA,
        )?;
        let stride = d.len().div_ceil(MB_MASSES).max(1);
        let masses: Vec<f64> = d.mass_kg.iter().step_by(stride).copied().collect();
        let radii: Vec<f64> = d.radius_m.iter().step_by(stride).copied().collect();
        match bins.law(&masses, &radii, g, t_j) {
            Some(law) => {
                self.histogram(
                    Entities::barometric(run),
                    law,
                    &centres,
                    bins.width_m,
                    LAW_RGBA,
                )?;
            }
            // At rest the law has no width: no stale law stays drawn.
            None => self
                .rec
                .log(Entities::barometric(run), &rerun::Clear::flat())?,
        }
        Ok(())
    }
}

/// The least range the linear drift plot shows, ±this: two invisible series at ±1e-12 keep
/// its autoscale from blowing round-off (1e-16) up to fill the plot as a loud band, so an
/// exact run looks flat; larger drifts widen it as before, and the log plot carries the
/// small numbers.
pub const DRIFT_LEAST_RANGE: f64 = 1e-12;

/// The walls of a `w`×`h` box, in the view's coordinates, grey.
fn walls_strip(w: f32, h: f32) -> rerun::LineStrips2D {
    rerun::LineStrips2D::new([[[0.0, 0.0], [w, 0.0], [w, h], [0.0, h], [0.0, 0.0]]])
        .with_colors([rerun::Color::from_rgb(200, 200, 200)])
}

/// How far above its box a box's name sits, as a fraction of the box's height.
const NAME_ABOVE: f32 = 0.16;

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

/// The measured heights' bars (sky blue).
const HEIGHTS_RGBA: [u8; 4] = [86, 180, 233, 255];
/// A law's bars, grey and half transparent over the measured ones.
const LAW_RGBA: [u8; 4] = [160, 160, 160, 140];

/// The most masses the Maxwell–Boltzmann histogram averages over.
pub const MB_MASSES: usize = 1000;
/// The relative change of kT that logs the Maxwell–Boltzmann histogram again.
pub const LAW_KT_TOLERANCE: f64 = 1e-3;

/// A run's colour in the plots: its discs' colour when they all share one (the lanes of a
/// viscosity sweep, the integrators of `discs compare`), so curve and discs match, else
/// grey ([`NEUTRAL_RGB`]), the one colour the plots' names give a lone run.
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

/// Whether `world`'s discs may sleep ([`crate::collide::sleep`]).
fn sleeps(world: &World) -> bool {
    world.sleeps()
}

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

impl Recorder {
    /// Draw the discs of a run whose discs may sleep, `positions` in identity order: the
    /// awake ones in `discs`, every frame while any is awake, and the sleeping ones, dimmed,
    /// in `asleep`. Whenever which discs sleep has changed since the last frame, both are
    /// logged whole (positions, radii, colours, labels); otherwise the sleepers are not
    /// logged again, so a settled pile costs nothing per frame.
    fn draw_discs(
        &mut self,
        run: &str,
        world: &World,
        positions: &[[f32; 2]],
    ) -> anyhow::Result<()> {
        let d = &world.discs;
        let asleep = d.by_id(d.asleep.iter().copied());
        let Some(drawn) = self.drawn_asleep.get_mut(run) else {
            return Ok(());
        };
        let awake_positions = || {
            positions
                .iter()
                .zip(&asleep)
                .filter(|(_, &sleeping)| !sleeping)
                .map(|(p, _)| *p)
        };
        if drawn.as_ref() == Some(&asleep) {
            if asleep.contains(&false) {
                self.rec.log(
                    Entities::discs(run),
                    &rerun::Points2D::update_fields().with_positions(awake_positions()),
                )?;
            }
            return Ok(());
        }
        let radii = d.by_id(d.radius_m.iter().map(|&r| r as f32));
        let colors = d.by_id(d.color_rgb.iter().copied());
        for (entity, sleeping) in [(Entities::discs(run), false), (Entities::asleep(run), true)] {
            let pick = |k: &usize| asleep[*k] == sleeping;
            let ids: Vec<usize> = (0..asleep.len()).filter(pick).collect();
            let mut points = rerun::Points2D::update_fields()
                .with_positions(ids.iter().map(|&k| positions[k]))
                .with_radii(ids.iter().map(|&k| radii[k]))
                .with_colors(ids.iter().map(|&k| drawn_color(colors[k], sleeping)));
            if !d.label_by_id.is_empty() {
                points = points
                    .with_labels(ids.iter().map(|&k| d.label_by_id[k].as_str()))
                    .with_show_labels(true);
            }
            self.rec.log(entity, &points)?;
        }
        let (w, h) = (world.walls.width_m as f32, world.walls.height_m as f32);
        let count = asleep.iter().filter(|&&s| s).count();
        self.rec.log(
            Entities::asleep_count(run),
            &rerun::Points2D::new([[0.5 * w, (1.0 + 0.3 * NAME_ABOVE) * h]])
                .with_labels([format!("dim: asleep ({count} of {})", asleep.len())])
                .with_colors([rerun::Color::from_rgb(200, 200, 200)])
                .with_radii([0.0]),
        )?;
        *drawn = Some(asleep);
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
