//! The `discs` command: parse, validate, run, report.
//!
//! This is the only place that prints errors and picks exit codes: 0 on success, 2 for bad
//! input (nothing is run and no file is written), 1 when a run fails after it started.

mod cli;

/// `println!` that ignores a closed stdout (`discs accuracy | head` must not panic).
macro_rules! say {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stdout(), $($arg)*);
    }};
}

use cli::{Action, CliError};
use discs::error::InputError;
use discs::record::{self, PendingFile, Playback, Recorder, Sink};
use discs::scenes::{self, Scene};
use discs::simulate::{Frame, Observer};
use std::process::ExitCode;
use std::time::Instant;

fn main() -> ExitCode {
    discs::interrupt::install();
    let failure = match cli::parse(std::env::args_os()) {
        Ok(action) => match run(action) {
            Ok(()) => return ExitCode::SUCCESS,
            Err(failure) => failure,
        },
        Err(CliError::Input(e)) => Failure::Input(e),
        Err(CliError::Clap(e)) => return clap_error(&e),
    };
    match failure {
        Failure::Input(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
        Failure::Run(e) => {
            eprintln!("error: {e:#}");
            run_exit_code(&e)
        }
    }
}

/// Why a command failed.
enum Failure {
    /// Bad input, found before anything ran or was written: exit code 2.
    Input(InputError),
    /// The run started and then failed: exit code 1.
    Run(anyhow::Error),
}

/// The exit code of a failed run: 128 + signal when interrupted, else 1.
fn run_exit_code(e: &anyhow::Error) -> ExitCode {
    match e.downcast_ref::<discs::interrupt::Interrupted>() {
        Some(i) => ExitCode::from(i.exit_code()),
        None => ExitCode::FAILURE,
    }
}

impl From<InputError> for Failure {
    fn from(e: InputError) -> Self {
        Failure::Input(e)
    }
}

impl From<anyhow::Error> for Failure {
    fn from(e: anyhow::Error) -> Self {
        Failure::Run(e)
    }
}

/// Help and version go to stdout as clap prints them; every other clap error becomes one line.
fn clap_error(e: &clap::Error) -> ExitCode {
    use clap::error::ErrorKind;
    match e.kind() {
        ErrorKind::DisplayHelp
        | ErrorKind::DisplayVersion
        | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
            let _ = e.print();
            let asked = matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion);
            ExitCode::from(if asked { 0 } else { 2 })
        }
        kind => {
            let rendered = e.render().to_string();
            let first = rendered.lines().next().unwrap_or("invalid command line");
            let hint = match kind {
                ErrorKind::InvalidSubcommand => {
                    format!(" (scenes: {}; see `discs list`)", scenes::scene_names())
                }
                _ => " (see --help)".to_owned(),
            };
            eprintln!("{first}{hint}");
            ExitCode::from(2)
        }
    }
}

fn run(action: Action) -> Result<(), Failure> {
    match action {
        Action::List => {
            for s in scenes::SCENES {
                say!("{:<8} {}", s.name, s.about);
            }
            Ok(())
        }
        Action::Inspect(path) => Ok(inspect(&path)?),
        Action::Bench(sizes) => Ok(bench(&sizes)?),
        Action::BenchLongRuns => Ok(bench_long_runs()?),
        Action::Accuracy { out, integrators } => {
            // Check the folder can be written before the lab's minute of work.
            let rrd = PendingFile::prepare(&out.join("accuracy.rrd"))?;
            Ok(accuracy(&out, &integrators, rrd)?)
        }
        Action::Run {
            scene,
            sink,
            playback,
            quiet,
        } => {
            let pending = match &sink {
                Sink::Save(path) => Some(PendingFile::prepare(path)?),
                Sink::Connect(url) => {
                    record::check_viewer(url.as_deref()).map_err(|why| {
                        anyhow::anyhow!("--connect: {why}; start one with `rerun`, or leave out --connect to save an .rrd file")
                    })?;
                    None
                }
                Sink::Spawn => None,
            };
            Ok(run_scene(*scene, &sink, pending, playback, quiet)?)
        }
    }
}

/// A progress bar on stderr, shown only once a run has taken more than a second and only
/// when stderr is a terminal.
struct Progress {
    bar: indicatif::ProgressBar,
    started: Instant,
    shown: bool,
    runs_done: u64,
    steps_per_run: u64,
}

impl Progress {
    fn new(scene: &Scene) -> Self {
        let steps_per_run = scene.schedule().steps;
        let total = steps_per_run * scene.runs.len() as u64;
        let bar = indicatif::ProgressBar::with_draw_target(
            Some(total),
            indicatif::ProgressDrawTarget::hidden(),
        );
        if let Ok(style) =
            indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} steps, {eta} left")
        {
            bar.set_style(style);
        }
        Progress {
            bar,
            started: Instant::now(),
            shown: false,
            runs_done: 0,
            steps_per_run,
        }
    }
}

impl Observer for Progress {
    fn stop_signal(&mut self) -> Option<i32> {
        discs::interrupt::received()
    }
    fn begin_run(&mut self, _run: &str, world: &discs::world::World) -> anyhow::Result<()> {
        if world.step == 0 && self.bar.position() > 0 {
            self.runs_done += 1;
        }
        Ok(())
    }
    fn frame(&mut self, f: &Frame<'_>) -> anyhow::Result<()> {
        use std::io::IsTerminal as _;
        if !self.shown
            && self.started.elapsed().as_secs_f64() > 1.0
            && std::io::stderr().is_terminal()
        {
            self.bar
                .set_draw_target(indicatif::ProgressDrawTarget::stderr());
            self.shown = true;
        }
        self.bar
            .set_position(self.runs_done * self.steps_per_run + f.world.step);
        Ok(())
    }
}

fn run_scene(
    mut scene: Scene,
    sink: &Sink,
    pending: Option<PendingFile>,
    playback: Playback,
    quiet: bool,
) -> anyhow::Result<()> {
    let rec = record::open_stream(sink, pending.as_ref(), playback)
        .map_err(|e| viewer_error(sink, &e))?;
    for run in &scene.runs {
        if let Some(warning) = run.world.stability_warning() {
            eprintln!("warning: {}: {warning}", run.label);
        }
    }
    let started = Instant::now();
    let progress = Progress::new(&scene);
    let mut recorder = Recorder::new(rec, &scene)?;
    if pending.is_some() {
        recorder = recorder.checking_writes();
    }
    let mut observers = (recorder, progress);
    let result = scene.simulate(&mut observers);
    let (recorder, progress) = observers;
    progress.bar.finish_and_clear();
    // The file sink writes its footer only when the last clone of the stream is dropped.
    drop(recorder);
    let wall_s = started.elapsed().as_secs_f64();
    let saved = match (pending.map(PendingFile::commit).transpose(), &result) {
        (Ok(saved), _) => saved,
        // A write failure stops the run: say where, then what became of the file.
        (Err(e), Err(run)) => return Err(e.context(format!("{run:#}"))),
        (Err(e), Ok(_)) => return Err(e),
    };
    let summaries = match (result, &saved) {
        (Err(e), Some(path)) => {
            return Err(e.context(format!(
                "{} keeps every frame recorded before",
                path.display()
            )));
        }
        (result, _) => result?,
    };
    if quiet {
        return Ok(());
    }
    let disc_steps: f64 = scene
        .runs
        .iter()
        .map(|r| r.world.discs.len() as f64 * r.world.step as f64)
        .sum();
    let runs = scene.runs.len();
    let steps = summaries.first().map_or(0, |s| s.steps);
    let drift = if runs == 1 {
        format!("{:+.3e}", summaries[0].final_drift)
    } else {
        let each: Vec<String> = scene
            .runs
            .iter()
            .zip(&summaries)
            .map(|(r, s)| format!("{} {:+.2e}", r.label, s.final_drift))
            .collect();
        each.join(", ")
    };
    let counted = if runs == 1 {
        format!("{steps} steps")
    } else {
        format!("{runs} runs × {steps} steps")
    };
    let output = match saved {
        Some(path) => format!("saved {} (view: rerun {})", path.display(), path.display()),
        None => "streamed to the viewer".to_owned(),
    };
    let simulated_s = scene.runs.first().map_or(0.0, |r| r.world.time_s());
    say!(
        "{}: {counted}, {simulated_s:.3} s simulated in {wall_s:.2} s ({:.2e} disc-steps/s), final drift {drift}; {output}",
        scene.name,
        disc_steps / wall_s.max(1e-9)
    );
    Ok(())
}

fn accuracy(
    out: &std::path::Path,
    integrators: &[discs::integrators::Integrator],
    rrd: PendingFile,
) -> anyhow::Result<()> {
    use discs::lab::{self, output};
    let started = Instant::now();
    let report = lab::run(integrators);
    let tables = [
        ("accuracy", output::convergence_table(&report)),
        ("stability", output::stability_table(&report)),
        ("long_runs", output::long_run_table(&report)),
    ];
    for (_, table) in &tables {
        say!("{table}");
    }
    std::fs::write(out.join("accuracy.csv"), output::samples_csv(&report))?;
    for (name, table) in &tables[1..] {
        std::fs::write(out.join(format!("{name}.csv")), output::table_csv(table))?;
    }
    std::fs::write(
        out.join("accuracy_table.csv"),
        output::table_csv(&tables[0].1),
    )?;
    output::plot(&report, &out.join("accuracy.png"))?;
    let rec = record::open_stream(
        &Sink::Save(rrd.dest().to_path_buf()),
        Some(&rrd),
        Playback::AtEnd,
    )?;
    output::record(&report, &rec)?;
    drop(rec);
    rrd.commit()?;
    say!(
        "wrote accuracy.csv, accuracy_table.csv, stability.csv, long_runs.csv, accuracy.png and accuracy.rrd to {} in {:.1} s",
        out.display(),
        started.elapsed().as_secs_f64()
    );
    Ok(())
}

fn bench(sizes: &[usize]) -> anyhow::Result<()> {
    use discs::bench;
    for layout in bench::Layout::ALL {
        let mut rows = Vec::new();
        for &n in sizes {
            let row = bench::measure(n, layout)?;
            eprintln!("N = {n}: {:.2e} disc-steps/s", row.disc_steps_per_s);
            rows.push(row);
        }
        say!("`gas`, {}:\n\n{}", layout.title(), bench::table(&rows));
    }
    let n = 100_000.min(*sizes.iter().max().unwrap_or(&100_000));
    let (slowdown, bytes) = bench::logging_cost(n, 200, &std::env::temp_dir())?;
    say!("logging gas at N = {n} every 10 steps: {slowdown:.2}× the unlogged time, {bytes:.1} bytes of .rrd per disc per logged frame");
    Ok(())
}

fn bench_long_runs() -> anyhow::Result<()> {
    let folder = std::env::temp_dir();
    let log_every = 100;
    let at = [
        10_000, 100_000, 200_000, 500_000, 1_000_000, 2_000_000, 5_000_000, 10_000_000,
    ];
    let (samples, bytes) = discs::bench::long_run(&at, log_every, &folder)?;
    say!(
        "One `bounce` run of {} steps, logged every {log_every} steps ({:.1} MB of .rrd):\n",
        at[at.len() - 1],
        bytes as f64 / 1e6
    );
    say!("| steps so far | logged frames | wall time (s) | resident memory (MiB) | peak so far (MiB) |\n|---|---|---|---|---|");
    for s in samples {
        say!(
            "| {} | {} | {:.1} | {:.0} | {:.0} |",
            s.step,
            s.step / log_every + 1,
            s.wall_s,
            s.resident_mib,
            s.peak_mib
        );
    }
    // Then a 10⁶-disc scene, recorded, with its own peak.
    let (n, steps, every) = (1_000_000, 100, 10);
    let (peak, bytes) = discs::bench::large_scene_peak(n, steps, every, &folder)?;
    say!(
        "\n`gas` at N = {n}, {steps} steps logged every {every}: peak memory {peak:.0} MiB, {:.1} MB of .rrd",
        bytes as f64 / 1e6
    );
    Ok(())
}

/// One line for a stream that could not be opened.
fn viewer_error(sink: &Sink, e: &anyhow::Error) -> anyhow::Error {
    let first = e.to_string().lines().next().unwrap_or_default().to_owned();
    match sink {
        Sink::Spawn => anyhow::anyhow!(
            "--spawn: no Rerun viewer could be started ({first}); install one with `pip install rerun-sdk==0.36.3`, or leave out --spawn to save an .rrd file"
        ),
        Sink::Connect(_) => anyhow::anyhow!(
            "--connect: no Rerun viewer answered ({first}); start one with `rerun`, or leave out --connect to save an .rrd file"
        ),
        Sink::Save(path) => anyhow::anyhow!("--save: cannot write {} ({first})", path.display()),
    }
}

fn inspect(path: &std::path::Path) -> anyhow::Result<()> {
    let contents = discs::rrd::read(path)?;
    say!(
        "timelines: {}",
        contents
            .timelines
            .iter()
            .cloned()
            .collect::<Vec<_>>()
            .join(", ")
    );
    say!("blueprint chunks: {}", contents.blueprint_chunks);
    for (entity, components) in &contents.components {
        let rows = contents.rows.get(entity).copied().unwrap_or(0);
        let kind = if contents.static_entities.contains(entity) {
            " static"
        } else {
            ""
        };
        say!(
            "{entity}{kind} ({rows} rows): {}",
            components.iter().cloned().collect::<Vec<_>>().join(", ")
        );
    }
    Ok(())
}
