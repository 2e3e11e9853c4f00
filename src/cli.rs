//! Command-line flags, and their conversion into a checked configuration before any work starts.
//!
//! The scene subcommands are generated from [`discs::scenes::SCENES`], so `discs --help` and
//! `discs list` always agree with the table.

use clap::{Args, Command, FromArgMatches};
use discs::error::InputError;
use discs::integrators::Integrator;
use discs::output::{Destination, Output};
use discs::record::Playback;
use discs::scenes::file::{GroupFlags, SceneFile, Source};
use discs::scenes::{self, Scene, SceneEntry, SceneParams, MAX_DISCS, MAX_STEPS};
use discs::walls::WallModel;
use std::path::PathBuf;

// The flags of a scene run: the integrator, then the flags `compare` shares.
// (A plain comment: a doc comment here would replace each scene's own `about`.)
#[derive(Args, Debug, Clone, Default)]
pub struct RunArgs {
    /// Integrator [default: per scene]
    #[arg(long, value_name = "NAME", value_enum)]
    pub integrator: Option<Integrator>,
    /// Print the scene as a scene file (TOML) on stdout and exit without running, to start a file of your own: `discs bounce --print-scene > my.toml`
    #[arg(long)]
    pub print_scene: bool,
    #[command(flatten)]
    pub scene: SceneArgs,
}

// Flags shared by every scene and by `compare`. Each is optional: an absent flag keeps the
// scene's default.
#[derive(Args, Debug, Clone, Default)]
pub struct SceneArgs {
    /// Local error tolerance of the adaptive dopri5 integrator, or IAS15's step-control
    /// parameter ε, in [1e-15, 1] [default: 1e-9]
    #[arg(long, value_name = "TOL", allow_negative_numbers = true)]
    pub tolerance: Option<f64>,
    /// Wall bounces [default: exact]
    #[arg(long, value_name = "HOW", value_enum)]
    pub walls: Option<WallModel>,
    /// Time step in seconds, > 0; `compare` takes a comma-separated list and runs each (a dt sweep) [default: 0.01 for ball, 0.001 otherwise]
    #[arg(
        long,
        value_name = "SECONDS",
        allow_negative_numbers = true,
        value_delimiter = ','
    )]
    pub dt: Option<Vec<f64>>,
    /// Simulated time in seconds, > 0 [default: 10, or 20 for bounce, discs and orbit]
    #[arg(
        long,
        value_name = "SECONDS",
        allow_negative_numbers = true,
        conflicts_with = "steps"
    )]
    pub duration: Option<f64>,
    /// Number of steps instead of --duration, in [1, 10^10]
    #[arg(long, value_name = "N", allow_negative_numbers = true, value_parser = whole(1, MAX_STEPS))]
    pub steps: Option<u64>,
    /// Number of discs, in [1, 10^7] (per viscosity in drag) [default: per scene]
    #[arg(long, value_name = "N", allow_negative_numbers = true, value_parser = whole(1, MAX_DISCS as u64))]
    pub n: Option<u64>,
    /// Seed of the random initial conditions, in [0, 2^64 - 1] [default: 1]
    #[arg(long, value_name = "SEED", allow_negative_numbers = true, value_parser = whole(0, u64::MAX))]
    pub seed: Option<u64>,
    /// Stokes-drag viscosities in Pa·s, comma-separated, each ≥ 0; one run per value
    /// [default: 1,3,10 for drag, none otherwise]
    #[arg(
        long,
        value_name = "PA_S",
        value_delimiter = ',',
        allow_negative_numbers = true
    )]
    pub viscosity: Option<Vec<f64>>,
    /// Gravity in m/s², pointing down, ≥ 0 [default: 9.81 for ball, drag and collisions, 0 otherwise]
    #[arg(long, value_name = "M_S2", allow_negative_numbers = true)]
    pub gravity: Option<f64>,
    /// Restitution e of wall bounces and disc contacts, in [0, 1] [default: 1]
    #[arg(long, value_name = "E", allow_negative_numbers = true)]
    pub restitution: Option<f64>,
    /// Box width in metres, in (0, 10^6] [default: 10]
    #[arg(long, value_name = "M", allow_negative_numbers = true)]
    pub width: Option<f64>,
    /// Box height in metres, in (0, 10^6] [default: 10]
    #[arg(long, value_name = "M", allow_negative_numbers = true)]
    pub height: Option<f64>,
    /// Disc radius in metres (the largest radius in random scenes) [default: per scene]
    #[arg(long, value_name = "M", allow_negative_numbers = true)]
    pub radius: Option<f64>,
    /// Disc mass in kilograms (the mass of a largest disc in random scenes) [default: 1]
    #[arg(long, value_name = "KG", allow_negative_numbers = true)]
    pub mass: Option<f64>,
    /// Initial speed in m/s, ≥ 0 (the largest speed in random scenes) [default: per scene]
    #[arg(long, value_name = "M_S", allow_negative_numbers = true)]
    pub speed: Option<f64>,
    /// Strength k of the pull toward the box centre in m³/s², ≥ 0 [default: 50 for orbit, 0 otherwise]
    #[arg(long, value_name = "M3_S2", allow_negative_numbers = true)]
    pub central_strength: Option<f64>,
    /// Softening length of the central pull in metres, > 0 [default: 0.25]
    #[arg(long, value_name = "M", allow_negative_numbers = true)]
    pub softening: Option<f64>,
    /// Make the discs collide with each other (with --restitution) [default: on for gas and collisions]
    #[arg(long)]
    pub collide: bool,
    /// Fraction of the box covered by discs, in (0, 0.45]; sets the largest radius from --n (overrides --radius) [default: 0.15 for gas, 0.25 for collisions]
    #[arg(long, value_name = "PHI", allow_negative_numbers = true)]
    pub area_fraction: Option<f64>,
    /// Log one frame in K steps, ≥ 1 [default: one frame per 10 ms of simulated time]
    #[arg(long, value_name = "K", allow_negative_numbers = true, value_parser = whole(1, u64::MAX))]
    pub log_every: Option<u64>,
    /// Keep recording when the energy runs away, to show an explosion on purpose (a non-finite state still stops the run)
    #[arg(long)]
    pub allow_blowup: bool,
    /// Print no progress bar and no summary (warnings and errors still go to stderr)
    #[arg(long)]
    pub quiet: bool,
    #[command(flatten)]
    pub output: OutputArgs,
}

// Where the recording goes; the same flag names as Rerun's examples (`rerun::clap::RerunArgs`).
#[derive(Args, Debug, Clone, Default)]
pub struct OutputArgs {
    /// Save the recording to this .rrd file; a device such as /dev/null or a FIFO is written in place, a link is followed, and - means stdout [default: <scene>.rrd in the current folder]
    #[arg(long, value_name = "PATH", conflicts_with_all = ["spawn", "connect", "stdout"])]
    pub save: Option<PathBuf>,
    /// Write the recording to standard output, for `discs bounce --stdout | rerun -` (the summary goes to stderr)
    #[arg(long, short = 'o', conflicts_with_all = ["spawn", "connect"])]
    pub stdout: bool,
    /// Stream to a newly spawned Rerun viewer (needs `rerun` on PATH) instead of saving
    #[arg(long, conflicts_with = "connect")]
    pub spawn: bool,
    /// Stream to a running Rerun viewer at URL (rerun+http://HOST:PORT/proxy) [default: rerun+http://127.0.0.1:9876/proxy]
    #[arg(long, value_name = "URL", num_args = 0..=1)]
    pub connect: Option<Option<String>>,
    /// Open the recording at its last frame, with whole curves, instead of playing it from the start
    #[arg(long)]
    pub open_at_end: bool,
}

/// What the user asked for, fully checked.
pub enum Action {
    /// Print the scene table.
    List,
    /// Print what a recording holds.
    Inspect(PathBuf),
    /// Run the benchmark at these sizes.
    Bench(Vec<usize>),
    /// Run the long-run memory benchmark.
    BenchLongRuns,
    /// Run the collisions scene's whole default run at these sizes.
    BenchPile(Vec<usize>),
    /// Run the accuracy lab for these integrators, writing into this folder.
    Accuracy {
        /// The output folder: an existing folder, or a path where nothing is yet.
        out: PathBuf,
        /// The integrators to include.
        integrators: Vec<Integrator>,
    },
    /// Run a scene.
    Run(Job),
    /// Print a scene file.
    PrintScene(String),
    /// Run one scene through several integrators (boxed: it carries the scene's parameters).
    Compare(Box<Comparison>),
}

/// A scene run, fully checked: its scene, where its recording goes and how it is shown.
pub struct Job {
    /// The scene, built from checked parameters (boxed: it is far larger than the other
    /// actions).
    pub scene: Box<Scene>,
    /// Where the recording goes, checked.
    pub output: Output,
    /// How the viewer starts playing it.
    pub playback: Playback,
    /// Whether to print progress and the summary.
    pub quiet: bool,
    /// Whether the summary gives each run's measured cost (for comparisons).
    pub costs: bool,
}

/// `discs compare`: the scene's checked parameters, the integrators, and the run settings.
pub struct Comparison {
    /// The scene to compare on.
    pub entry: &'static SceneEntry,
    /// Its parameters, the scene's defaults overridden by the flags.
    pub params: SceneParams,
    /// The integrators, in the order given.
    pub integrators: Vec<Integrator>,
    /// The time steps of a dt sweep, in seconds (empty: the scene's dt).
    pub dts_s: Vec<f64>,
    /// Where the recording goes, checked.
    pub output: Output,
    /// How the viewer starts playing it.
    pub playback: Playback,
    /// Whether to print progress and the summary.
    pub quiet: bool,
}

/// The whole command line, with one subcommand per scene.
#[must_use]
pub fn command() -> Command {
    let all = Integrator::ALL.len();
    let lecture: Vec<&str> = Integrator::LECTURE.iter().map(|i| i.name()).collect();
    let mut cmd = Command::new("discs")
        .version(env!("CARGO_PKG_VERSION"))
        .about(
            "2D discs from the 'Taylor series in practice' lecture, recorded to Rerun .rrd files",
        )
        .subcommand_required(true)
        .arg_required_else_help(true)
        .subcommand(Command::new("list").about("List the scenes"))
        .subcommand(
            RunArgs::augment_args(
                Command::new("run")
                    .about("Run a scene file (TOML; - reads standard input); flags override the file")
                    .arg(
                        clap::arg!(<FILE> "the scene file, or - for standard input (see `discs <scene> --print-scene`)")
                            .value_parser(clap::value_parser!(PathBuf)),
                    ),
            )
            .long_about(None)
            .after_help("Defaults: the file's values; a field it leaves out takes the default the README's \"Scene files\" lists (verlet, dt 0.001 s, 10 s, a 10 × 10 m box, no forces). A flag overrides both."),
        )
        .subcommand(
            Command::new("accuracy")
                .about("Run every integrator on reference problems with known answers: convergence, cost, stability limits, bounce exactness")
                .arg(
                    clap::arg!(--out <DIR> "folder for accuracy.csv, stability.csv, long_runs.csv, accuracy.png and accuracy.rrd; created if missing")
                        .value_parser(clap::value_parser!(PathBuf))
                        .default_value("."),
                )
                .arg(
                    clap::arg!(--integrators <LIST>)
                        .help(format!("comma-separated integrators to include [default: all {all}]"))
                        .value_parser(clap::value_parser!(Integrator))
                        .value_delimiter(','),
                ),
        )
        .subcommand(
            SceneArgs::augment_args(
                Command::new("compare")
                    .about("Run one scene through several integrators from the same start, in one recording")
                    .arg(clap::arg!(<SCENE> "the scene to compare on (see `discs list`)"))
                    .arg(
                        clap::arg!(--integrators <LIST>)
                            .help(format!("comma-separated integrators [default: {}]", lecture.join(",")))
                            .visible_alias("integrator")
                            .value_parser(clap::value_parser!(Integrator))
                            .value_delimiter(','),
                    ),
            )
            .long_about(None),
        )
        .subcommand(
            Command::new("bench")
                .about("Benchmark the gas scene at growing N with logging off: speed, time split, memory, logging cost")
                .arg(
                    clap::arg!(--sizes <LIST> "comma-separated disc counts [default: 1000,10000,100000,1000000]")
                        .value_delimiter(',')
                        .value_parser(whole(1, MAX_DISCS as u64)),
                )
                .arg(clap::arg!(--"long-runs" "instead: memory through one logged 10^7-step run of bounce, and of recording gas at N = 10^6"))
                .arg(clap::arg!(--pile "instead: the collisions scene (gravity, e = 1) over its whole default 10 s at --sizes [default: 200,10000]")
                    .conflicts_with("long-runs")),
        )
        .subcommand(
            Command::new("inspect")
                .about("Print the entities, components and timelines of an .rrd recording")
                .arg(clap::arg!(<FILE> "the .rrd file").value_parser(clap::value_parser!(PathBuf))),
        );
    for scene in scenes::SCENES {
        let sub = RunArgs::augment_args(Command::new(scene.name))
            .about(scene.about)
            .long_about(None)
            .after_help(defaults_help(&(scene.defaults)()));
        cmd = cmd.subcommand(sub);
    }
    cmd
}

/// The scene's defaults, shown under its `--help`: the same listing as a recording's
/// `parameters` document.
fn defaults_help(p: &SceneParams) -> String {
    let flags: Vec<String> = p
        .settings()
        .into_iter()
        .map(|s| format!("{} {}", s.flag, s.value))
        .collect();
    format!("Defaults for this scene: {}", flags.join(", "))
}

/// A command line that was rejected.
pub enum CliError {
    /// Help or version was asked for (exit 0), or nothing was given (exit 2): clap prints it.
    Shown(clap::Error),
    /// Malformed: unknown flag or scene, unparsable number. One line, with clap's tips.
    Usage(String),
    /// Well-formed but out of range.
    Input(InputError),
}

impl From<InputError> for CliError {
    fn from(e: InputError) -> Self {
        CliError::Input(e)
    }
}

impl From<clap::Error> for CliError {
    fn from(e: clap::Error) -> Self {
        use clap::error::ErrorKind;
        match e.kind() {
            ErrorKind::DisplayHelp
            | ErrorKind::DisplayVersion
            | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => CliError::Shown(e),
            kind => {
                let hint = match kind {
                    ErrorKind::InvalidSubcommand => {
                        format!(" (scenes: {}; see `discs list`)", scenes::scene_names())
                    }
                    _ => " (see --help)".to_owned(),
                };
                CliError::Usage(format!("{}{hint}", one_line(&e.render().to_string())))
            }
        }
    }
}

/// Clap's error as one line: its first line, with what follows it up to the usage (the
/// missing arguments, the possible values, "a similar argument exists") folded in.
fn one_line(rendered: &str) -> String {
    let mut line = String::new();
    for part in rendered.lines().map(str::trim) {
        if part.starts_with("Usage:") || part.starts_with("For more information") {
            break;
        }
        if part.is_empty() {
            continue;
        }
        if !line.is_empty() {
            line.push_str(if line.ends_with(':') { " " } else { "; " });
        }
        line.push_str(part);
    }
    if line.is_empty() {
        "invalid command line".to_owned()
    } else {
        line
    }
}

/// Parse and check the command line.
///
/// # Errors
/// A usage error for malformed flags, or an [`InputError`] for a value out of range.
pub fn parse(args: impl IntoIterator<Item = std::ffi::OsString>) -> Result<Action, CliError> {
    let matches = command().try_get_matches_from(args)?;
    let (name, sub) = matches.subcommand().expect("subcommand_required");
    match name {
        "list" => Ok(Action::List),
        "accuracy" => {
            let out = sub
                .get_one::<PathBuf>("out")
                .expect("has a default")
                .clone();
            if out.exists() && !out.is_dir() {
                return Err(InputError::new(
                    "--out",
                    format!("'{}' is not a folder", out.display()),
                )
                .into());
            }
            let integrators = integrator_list(sub, &Integrator::ALL);
            Ok(Action::Accuracy { out, integrators })
        }
        "bench" if sub.get_flag("long-runs") => Ok(Action::BenchLongRuns),
        "bench" if sub.get_flag("pile") => {
            Ok(Action::BenchPile(match sub.get_many::<u64>("sizes") {
                None => vec![200, 10_000],
                Some(sizes) => sizes.map(|&n| n as usize).collect(),
            }))
        }
        "bench" => Ok(Action::Bench(match sub.get_many::<u64>("sizes") {
            None => vec![1_000, 10_000, 100_000, 1_000_000],
            Some(sizes) => sizes.map(|&n| n as usize).collect(),
        })),
        "compare" => compare_action(sub),
        "run" => file_action(sub),
        "inspect" => Ok(Action::Inspect(
            sub.get_one::<PathBuf>("FILE").expect("required").clone(),
        )),
        _ => scene_action(name, sub),
    }
}

/// `discs <scene> …`: the scene built from checked parameters, and its output.
fn scene_action(name: &str, sub: &clap::ArgMatches) -> Result<Action, CliError> {
    let entry = scenes::find(name).expect("subcommands come from the scene table");
    let args = RunArgs::from_arg_matches(sub)?;
    if args.scene.dt.as_ref().is_some_and(|d| d.len() > 1) {
        return Err(InputError::new(
            "--dt",
            format!("takes one value here; `discs compare {name} --dt 0.01,0.005` sweeps dt"),
        )
        .into());
    }
    let params = args.scene.params(entry, args.integrator)?;
    if args.print_scene {
        let file = SceneFile::of_builtin(entry, &params)?;
        return Ok(Action::PrintScene(
            file.to_toml(&format!("discs {name} --print-scene"))?,
        ));
    }
    run_job(entry.build(params)?, &args.scene)
}

/// The run of `scene`, recorded where `args` say, to `<scene name>.rrd` by default.
fn run_job(scene: Scene, args: &SceneArgs) -> Result<Action, CliError> {
    let output = args.output.prepare(&scene.name)?;
    Ok(Action::Run(Job {
        scene: Box::new(scene),
        output,
        playback: args.output.playback(),
        quiet: args.quiet,
        costs: false,
    }))
}

/// `discs run FILE …`: the file read and parsed, the flags applied over it, the scene built
/// and checked; or, with `--print-scene`, the file with the flags applied, as TOML.
fn file_action(sub: &clap::ArgMatches) -> Result<Action, CliError> {
    let path = sub.get_one::<PathBuf>("FILE").expect("required");
    let args = RunArgs::from_arg_matches(sub)?;
    if args.scene.dt.as_ref().is_some_and(|d| d.len() > 1) {
        return Err(InputError::new(
            "--dt",
            "takes one value here; `discs compare <scene> --dt 0.01,0.005` sweeps dt",
        )
        .into());
    }
    let source = read_scene_file(path)?;
    let file = source.parse()?;
    let stem = if path.as_os_str() == "-" {
        "scene".to_owned()
    } else {
        path.file_stem()
            .map_or("scene".to_owned(), |s| s.to_string_lossy().into_owned())
    };
    let params = args.scene.apply(file.params(&source)?, args.integrator)?;
    let flags = args.scene.group_flags();
    let given = |flag: &str| {
        args.scene.given(flag) || (flag == "--integrator" && args.integrator.is_some())
    };
    let scene = file.build(&source, &stem, params.clone(), &flags, given)?;
    if args.print_scene {
        let merged = file.with_flags(&params, &flags);
        let shown = path.display();
        return Ok(Action::PrintScene(
            merged.to_toml(&format!("discs run {shown} --print-scene"))?,
        ));
    }
    run_job(scene, &args.scene)
}

/// A scene file's text: the file at `path`, or standard input for `-`.
fn read_scene_file(path: &std::path::Path) -> Result<Source, InputError> {
    let (file, text) = if path.as_os_str() == "-" {
        (
            "<stdin>".to_owned(),
            std::io::read_to_string(std::io::stdin()),
        )
    } else {
        (path.display().to_string(), std::fs::read_to_string(path))
    };
    let text = text.map_err(|e| {
        InputError::at(
            file.clone(),
            format!("cannot be read as a UTF-8 text file: {e}"),
        )
    })?;
    Ok(Source { file, text })
}

/// `discs compare <scene> …`: the scene, its parameters, the integrators and the output.
fn compare_action(sub: &clap::ArgMatches) -> Result<Action, CliError> {
    let scene_name = sub.get_one::<String>("SCENE").expect("required");
    let entry = scenes::find(scene_name).ok_or_else(|| {
        InputError::new(
            "compare",
            format!(
                "unknown scene '{scene_name}' (scenes: {})",
                scenes::scene_names()
            ),
        )
    })?;
    let args = SceneArgs::from_arg_matches(sub)?;
    let params = args.params(entry, None)?;
    let output = args.output.prepare(&format!("compare-{}", entry.name))?;
    Ok(Action::Compare(Box::new(Comparison {
        entry,
        params,
        dts_s: args.dt.clone().unwrap_or_default(),
        integrators: integrator_list(sub, &Integrator::LECTURE),
        output,
        playback: args.output.playback(),
        quiet: args.quiet,
    })))
}

impl SceneArgs {
    /// The scene's defaults overridden by the given flags and `integrator` (not yet
    /// range-checked; the scene checks them when it is built).
    ///
    /// # Errors
    /// `--tolerance` for an integrator other than dopri5 and ias15.
    pub fn params(
        &self,
        entry: &SceneEntry,
        integrator: Option<Integrator>,
    ) -> Result<SceneParams, InputError> {
        self.apply((entry.defaults)(), integrator)
    }

    /// The options of a scene file's `[[random]]` groups that the flags set.
    #[must_use]
    pub fn group_flags(&self) -> GroupFlags {
        GroupFlags {
            n: self.n,
            seed: self.seed,
            radius_m: self.radius,
            mass_kg: self.mass,
            speed_m_s: self.speed,
            area_fraction: self.area_fraction,
        }
    }

    /// Whether the command line gave the flag that sets the parameter `flag` names.
    #[must_use]
    pub fn given(&self, flag: &str) -> bool {
        match flag {
            "--tolerance" => self.tolerance.is_some(),
            "--walls" => self.walls.is_some(),
            "--dt" => self.dt.is_some(),
            "--duration" => self.duration.is_some() || self.steps.is_some(),
            "--n" => self.n.is_some(),
            "--seed" => self.seed.is_some(),
            "--viscosity" => self.viscosity.is_some(),
            "--gravity" => self.gravity.is_some(),
            "--restitution" => self.restitution.is_some(),
            "--width" => self.width.is_some(),
            "--height" => self.height.is_some(),
            "--radius" => self.radius.is_some(),
            "--mass" => self.mass.is_some(),
            "--speed" => self.speed.is_some(),
            "--central-strength" => self.central_strength.is_some(),
            "--softening" => self.softening.is_some(),
            "--area-fraction" => self.area_fraction.is_some(),
            "--log-every" => self.log_every.is_some(),
            _ => false,
        }
    }

    /// `p` overridden by the given flags and `integrator` (not yet range-checked).
    ///
    /// # Errors
    /// `--tolerance` for an integrator other than dopri5 and ias15.
    pub fn apply(
        &self,
        mut p: SceneParams,
        integrator: Option<Integrator>,
    ) -> Result<SceneParams, InputError> {
        set(&mut p.integrator, integrator);
        if let Some(tol) = self.tolerance {
            match &mut p.integrator {
                other if other.tolerance().is_some() => p.integrator = other.with_tolerance(tol),
                other => {
                    return Err(InputError::new(
                        "--tolerance",
                        format!("applies only to --integrator dopri5 or ias15, not {other}"),
                    ))
                }
            }
        }
        set(&mut p.walls, self.walls);
        if let Some(dts) = &self.dt {
            p.dt_s = dts[0];
        }
        set(&mut p.duration_s, self.duration);
        if let Some(steps) = self.steps {
            p.duration_s = steps as f64 * p.dt_s;
        }
        if let Some(n) = self.n {
            p.n_discs = usize::try_from(n).unwrap_or(usize::MAX);
        }
        set(&mut p.seed, self.seed);
        if let Some(v) = &self.viscosity {
            p.viscosities_pa_s.clone_from(v);
        }
        set(&mut p.gravity_m_s2, self.gravity);
        set(&mut p.restitution, self.restitution);
        set(&mut p.width_m, self.width);
        set(&mut p.height_m, self.height);
        set(&mut p.radius_m, self.radius);
        if self.radius.is_some() {
            p.area_fraction = None;
        }
        if self.area_fraction.is_some() {
            p.area_fraction = self.area_fraction;
        }
        p.collide |= self.collide;
        p.allow_blowup |= self.allow_blowup;
        set(&mut p.mass_kg, self.mass);
        set(&mut p.speed_m_s, self.speed);
        set(&mut p.central_strength_m3_s2, self.central_strength);
        set(&mut p.softening_m, self.softening);
        if self.log_every.is_some() {
            p.log_every = self.log_every;
        }
        Ok(p)
    }
}

/// The `--integrators` list of a subcommand, or `default` when it is absent.
fn integrator_list(sub: &clap::ArgMatches, default: &[Integrator]) -> Vec<Integrator> {
    match sub.get_many::<Integrator>("integrators") {
        None => default.to_vec(),
        Some(list) => list.copied().collect(),
    }
}

/// A parser for a whole number in [lo, hi], whose error states the range.
fn whole(lo: u64, hi: u64) -> impl Fn(&str) -> Result<u64, String> + Clone + Send + Sync + 'static {
    move |text: &str| match text.parse::<i128>() {
        Ok(v) if (i128::from(lo)..=i128::from(hi)).contains(&v) => Ok(v as u64),
        _ => Err(format!("must be a whole number in [{lo}, {hi}]")),
    }
}

fn set<T: Copy>(field: &mut T, flag: Option<T>) {
    if let Some(v) = flag {
        *field = v;
    }
}

impl OutputArgs {
    /// The chosen destination, checked; `<default_name>.rrd` when no flag is given.
    ///
    /// # Errors
    /// As [`Output::prepare`].
    pub fn prepare(&self, default_name: &str) -> Result<Output, InputError> {
        let dest = if self.spawn {
            Destination::Spawn
        } else if let Some(url) = &self.connect {
            Destination::Connect(url.clone())
        } else if self.stdout {
            Destination::Stdout
        } else {
            Destination::File(
                self.save
                    .clone()
                    .unwrap_or_else(|| PathBuf::from(format!("{default_name}.rrd"))),
            )
        };
        Output::prepare(&dest)
    }

    /// How the viewer starts playing the recording.
    #[must_use]
    pub fn playback(&self) -> Playback {
        if self.open_at_end {
            Playback::AtEnd
        } else {
            Playback::FromStart
        }
    }
}
