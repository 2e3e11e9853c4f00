//! The Rerun observer: turns frames into a `.rrd` recording (or a live viewer stream).
//!
//! Entity layout (the 2D view is y-down, so y is flipped to H − y when logged):
//! - `world/box`: the walls, static line strips.
//! - `world/<run>/discs`: `Points2D`, positions per frame, radii and colours static.
//! - `world/<run>/velocity`: `Arrows2D` from each disc, as long as the distance it covers in
//!   [`ARROW_TIME_S`] seconds (only up to [`MAX_ARROW_DISCS`] discs).
//! - `energy/<run>/{kinetic,potential,dissipated,total}` in joules, `drift/<run>`,
//!   `momentum/<run>/{x,y}` in kg·m/s, `speed/<run>/{mean,terminal}` in m/s and, with
//!   collisions, `contacts/<run>` (contacts found in the step): scalar series.
//! - `parameters`: a static text document listing the scene's parameters.
//!
//! Timelines: `step` (sequence) and `sim_time` (duration). The wall-clock `log_time`
//! timeline is turned off, so the same run gives the same recording content.

use crate::error::InputError;
use crate::scenes::Scene;
use crate::simulate::{Frame, Observer};
use crate::world::World;
use anyhow::Context as _;
use rerun::blueprint::{Blueprint, Horizontal, Spatial2DView, TimeSeriesView, Vertical};
use rerun::{RecordingStream, RecordingStreamBuilder};
use std::path::{Path, PathBuf};

/// Above this many discs no velocity arrows are logged: they would hide the discs and double
/// the recording.
pub const MAX_ARROW_DISCS: usize = 10_000;

/// Velocity arrows show the distance covered in this many seconds.
pub const ARROW_TIME_S: f64 = 0.2;

/// The application id recordings are filed under in the viewer.
pub const APP_ID: &str = "discs";

/// How often, in wall-clock time, a recorder saving to a file checks that the file writer is
/// still writing (see [`Recorder::checking_writes`]).
pub const WRITE_CHECK_EVERY: std::time::Duration = std::time::Duration::from_secs(1);

/// Logs a scene's frames to a [`RecordingStream`].
pub struct Recorder {
    rec: RecordingStream,
    height_m: f64,
    /// When the file writer was last checked; `None` when writes are not checked.
    write_checked: Option<std::time::Instant>,
}

impl Recorder {
    /// Start recording `scene`: logs the box and the parameters statically.
    ///
    /// # Errors
    /// When the stream rejects the static data.
    pub fn new(rec: RecordingStream, scene: &Scene) -> anyhow::Result<Self> {
        let p = &scene.params;
        let recorder = Recorder {
            rec,
            height_m: p.height_m,
            write_checked: None,
        };
        if !recorder.rec.is_enabled() {
            return Ok(recorder);
        }
        recorder.rec.set_log_time_enabled(false);
        let (w, h) = (p.width_m as f32, p.height_m as f32);
        recorder.rec.log_static(
            "world/box",
            &rerun::LineStrips2D::new([[[0.0, 0.0], [w, 0.0], [w, h], [0.0, h], [0.0, 0.0]]])
                .with_colors([rerun::Color::from_rgb(200, 200, 200)]),
        )?;
        recorder.rec.log_static(
            "parameters",
            &rerun::TextDocument::from_markdown(parameters_markdown(scene)),
        )?;
        Ok(recorder)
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
        self.rec.log_static(
            format!("world/{run}/discs"),
            &rerun::Points2D::update_fields()
                .with_radii(d.by_id(d.radius_m.iter().map(|&r| r as f32)))
                .with_colors(
                    d.by_id(d.color_rgb.iter().copied())
                        .into_iter()
                        .map(|[r, g, b]| rerun::Color::from_rgb(r, g, b)),
                ),
        )?;
        for kind in ["kinetic", "potential", "dissipated", "total"] {
            self.series(format!("energy/{run}/{kind}"), format!("{kind} ({run})"))?;
        }
        self.run_series(format!("drift/{run}"), format!("drift ({run})"), world)?;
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
        let h = self.height_m;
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
                &rerun::Arrows2D::from_vectors(arrows).with_origins(positions),
            )?;
        }
        let e = f.energy;
        self.scalar(format!("energy/{run}/kinetic"), e.kinetic_j)?;
        self.scalar(format!("energy/{run}/potential"), e.potential_j)?;
        self.scalar(format!("energy/{run}/dissipated"), e.dissipated_j)?;
        self.scalar(format!("energy/{run}/total"), e.total_j())?;
        self.scalar(format!("drift/{run}"), f.drift)?;
        self.scalar(format!("momentum/{run}/x"), f.momentum_kg_m_s.x)?;
        self.scalar(format!("momentum/{run}/y"), f.momentum_kg_m_s.y)?;
        self.scalar(format!("speed/{run}/mean"), world.mean_speed_m_s())?;
        if let Some(terminal) = world.terminal_speed_m_s() {
            self.scalar(format!("speed/{run}/terminal"), terminal)?;
        }
        if let Some(c) = &world.collisions {
            self.scalar(format!("contacts/{run}"), c.contacts as f64)?;
        }
        Ok(())
    }
}

/// The scene's parameters as a Markdown table, logged into every recording.
#[must_use]
pub fn parameters_markdown(scene: &Scene) -> String {
    let p = &scene.params;
    let viscosities = if p.viscosities_pa_s.is_empty() {
        "none".to_owned()
    } else {
        p.viscosities_pa_s
            .iter()
            .map(f64::to_string)
            .collect::<Vec<_>>()
            .join(", ")
    };
    let rows = [
        ("scene", scene.name.to_owned()),
        ("integrator", p.integrator.name().to_owned()),
        ("dt", format!("{} s", p.dt_s)),
        (
            "duration",
            format!("{} s ({} steps)", p.duration_s, p.steps()),
        ),
        ("log every", format!("{} steps", p.log_every())),
        ("discs", p.n_discs.to_string()),
        ("seed", p.seed.to_string()),
        ("box", format!("{} × {} m", p.width_m, p.height_m)),
        ("radius", format!("{} m", p.radius_m)),
        ("mass", format!("{} kg", p.mass_kg)),
        ("speed", format!("{} m/s", p.speed_m_s)),
        ("gravity", format!("{} m/s²", p.gravity_m_s2)),
        ("viscosity", format!("{viscosities} Pa·s")),
        ("restitution", p.restitution.to_string()),
        (
            "central strength",
            format!("{} m³/s²", p.central_strength_m3_s2),
        ),
        ("softening", format!("{} m", p.softening_m)),
    ];
    let mut md = String::from("| parameter | value |\n|---|---|\n");
    for (k, v) in rows {
        md.push_str(&format!("| {k} | {v} |\n"));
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
            Spatial2DView::new("Box").with_origin("/world").into(),
            Vertical::new([
                TimeSeriesView::new("Energy (J)")
                    .with_origin("/energy")
                    .into(),
                TimeSeriesView::new("Relative drift (E - E0)/|E0|")
                    .with_origin("/drift")
                    .into(),
                TimeSeriesView::new("Speed (m/s)")
                    .with_origin("/speed")
                    .into(),
            ])
            .into(),
        ])
        .with_column_shares([0.55, 0.45]),
    )
    .with_blueprint_panel(BlueprintPanel::new().with_state(PanelState::Collapsed))
    .with_selection_panel(SelectionPanel::new().with_state(PanelState::Collapsed))
    .with_time_panel(time_panel)
}

/// Where a recording goes.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Sink {
    /// An `.rrd` file, written to a temporary file beside it and renamed into place at the end.
    Save(PathBuf),
    /// A newly spawned viewer (needs `rerun` on PATH).
    Spawn,
    /// A running viewer at this URL (Rerun's default when `None`).
    Connect(Option<String>),
}

/// An output file being written: the stream writes `temp`, and [`PendingFile::commit`] renames
/// it to `dest`. Dropped without commit, it deletes `temp`, so `dest` is never clobbered by a
/// run that did not start.
#[derive(Debug)]
pub struct PendingFile {
    temp: PathBuf,
    dest: PathBuf,
    committed: bool,
}

impl PendingFile {
    /// Check that `dest` can be written, by creating the temporary file beside it.
    ///
    /// # Errors
    /// `--save` with the reason, when `dest` is a folder, its folder does not exist, or the
    /// folder cannot be written.
    pub fn prepare(dest: &Path) -> Result<Self, InputError> {
        let shown = dest.display();
        if dest.is_dir() {
            return Err(InputError::new(
                "--save",
                format!("'{shown}' is a folder; give a file path such as run.rrd"),
            ));
        }
        let name = dest
            .file_name()
            .ok_or_else(|| InputError::new("--save", format!("'{shown}' has no file name")))?;
        let folder = match dest.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        if !folder.is_dir() {
            return Err(InputError::new(
                "--save",
                format!("folder '{}' does not exist", folder.display()),
            ));
        }
        let temp = folder.join(format!(
            ".{}.{}.partial",
            name.to_string_lossy(),
            std::process::id()
        ));
        std::fs::OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(&temp)
            .map_err(|e| {
                InputError::new(
                    "--save",
                    format!("cannot write in folder '{}': {e}", folder.display()),
                )
            })?;
        Ok(PendingFile {
            temp,
            dest: dest.to_path_buf(),
            committed: false,
        })
    }

    /// The temporary path the stream writes to.
    #[must_use]
    pub fn temp_path(&self) -> &Path {
        &self.temp
    }

    /// The final path.
    #[must_use]
    pub fn dest(&self) -> &Path {
        &self.dest
    }

    /// Move the finished file into place. Call only after every clone of the stream is
    /// dropped: the file sink writes its footer on drop.
    ///
    /// # Errors
    /// When the recording is incomplete, because the disk filled up or a write failed: the
    /// temporary file is then removed and `dest` is left as it was. When the rename fails
    /// (the temporary file is then left for inspection).
    pub fn commit(mut self) -> anyhow::Result<PathBuf> {
        if !crate::rrd::is_complete(&self.temp)? {
            anyhow::bail!(
                "could not write the recording {} completely (disk full or a write error); \
                 the incomplete file was removed and {} was left as it was",
                self.dest.display(),
                self.dest.display()
            );
        }
        std::fs::rename(&self.temp, &self.dest).with_context(|| {
            format!(
                "could not move {} to {}",
                self.temp.display(),
                self.dest.display()
            )
        })?;
        self.committed = true;
        Ok(self.dest.clone())
    }
}

impl Drop for PendingFile {
    fn drop(&mut self) {
        if !self.committed {
            let _ = std::fs::remove_file(&self.temp);
        }
    }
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
    let pending = PendingFile::prepare(path)?;
    let rec = open_stream(
        &Sink::Save(path.to_path_buf()),
        Some(&pending),
        Playback::FromStart,
    )?;
    let recorder = Recorder::new(rec, scene)?.checking_writes();
    let mut observers = (recorder, watcher);
    let result = scene.simulate(&mut observers);
    drop(observers); // the file is complete only once the stream is dropped
    pending.commit()?;
    result
}

/// Rerun's default viewer address for `--connect` without a URL.
pub const DEFAULT_VIEWER_URL: &str = "rerun+http://127.0.0.1:9876/proxy";

/// Check that a viewer listens at `url` (Rerun's default when `None`), with a one-second TCP
/// connection. Rerun's gRPC sink connects lazily and would otherwise drop the whole run
/// silently when nothing listens.
///
/// # Errors
/// One line naming the address, when nothing answers or the URL has no host:port.
pub fn check_viewer(url: Option<&str>) -> Result<(), String> {
    use std::net::ToSocketAddrs as _;
    let url = url.unwrap_or(DEFAULT_VIEWER_URL);
    let after_scheme = url.split_once("://").map_or(url, |(_, rest)| rest);
    let host_port = after_scheme.split('/').next().unwrap_or_default();
    let addrs: Vec<_> = host_port
        .to_socket_addrs()
        .map_err(|e| format!("cannot read host:port from '{url}' ({e})"))?
        .collect();
    let timeout = std::time::Duration::from_secs(1);
    if addrs
        .iter()
        .any(|a| std::net::TcpStream::connect_timeout(a, timeout).is_ok())
    {
        Ok(())
    } else {
        Err(format!("no Rerun viewer answered at {host_port}"))
    }
}

/// Open a recording stream to `sink` with the default [`blueprint`]. For [`Sink::Save`],
/// `pending` must come from [`PendingFile::prepare`] for that path.
///
/// # Errors
/// When the file cannot be created, or no viewer can be spawned or reached.
pub fn open_stream(
    sink: &Sink,
    pending: Option<&PendingFile>,
    playback: Playback,
) -> anyhow::Result<RecordingStream> {
    let builder = RecordingStreamBuilder::new(APP_ID).with_default_blueprint(blueprint(playback));
    Ok(match (sink, pending) {
        (Sink::Save(_), Some(file)) => builder.save(file.temp_path())?,
        (Sink::Save(path), None) => builder.save(path)?,
        (Sink::Spawn, _) => builder.spawn()?,
        (Sink::Connect(None), _) => builder.connect_grpc()?,
        (Sink::Connect(Some(url)), _) => builder.connect_grpc_opts(url.clone())?,
    })
}
