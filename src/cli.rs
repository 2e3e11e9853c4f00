//! Command-line flags, and their conversion into a checked configuration before any work starts.
//!
//! The scene subcommands are generated from [`discs::scenes::SCENES`], so `discs --help` and
//! `discs list` always agree with the table.

use clap::{Args, Command, FromArgMatches};
use discs::error::InputError;
use discs::integrators::Integrator;
use discs::record::{Playback, Sink};
use discs::scenes::{self, Scene, SceneEntry, SceneParams, MAX_DISCS, MAX_STEPS};
use discs::walls::WallModel;
use std::path::PathBuf;

// Flags shared by every scene. Each is optional: an absent flag keeps the scene's default.
// (A plain comment: a doc comment here would replace each scene's own `about`.)
#[derive(Args, Debug, Clone, Default)]
pub struct RunArgs {
    /// Integrator: euler, semi-implicit-euler, midpoint, rk4, verlet, yoshida4, exp-leapfrog (stiff drag) or dopri5 [default: per scene]
    #[arg(long, value_name = "NAME")]
    pub integrator: Option<String>,
    /// Local error tolerance of the adaptive dopri5 integrator, in [1e-15, 1] [default: 1e-9]
    #[arg(long, value_name = "TOL", allow_negative_numbers = true)]
    pub tolerance: Option<f64>,
    /// Wall bounces: exact (located in time inside the step) or lecture (flip the velocity at the end of the step, as the lecture does) [default: exact]
    #[arg(long, value_name = "HOW")]
    pub walls: Option<String>,
    /// Time step in seconds, > 0 [default: 0.01 for ball, 0.001 otherwise]
    #[arg(long, value_name = "SECONDS", allow_negative_numbers = true)]
    pub dt: Option<f64>,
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
    /// [default: 0.1,1,10 for drag, none otherwise]
    #[arg(
        long,
        value_name = "PA_S",
        value_delimiter = ',',
        allow_negative_numbers = true
    )]
    pub viscosity: Option<Vec<f64>>,
    /// Gravity in m/s², pointing down, ≥ 0 [default: 9.81 for ball and drag, 0 otherwise]
    #[arg(long, value_name = "M_S2", allow_negative_numbers = true)]
    pub gravity: Option<f64>,
    /// Wall restitution e in [0, 1] [default: 1]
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
    /// Save the recording to this .rrd file [default: <scene>.rrd in the current folder]
    #[arg(long, value_name = "PATH", conflicts_with_all = ["spawn", "connect"])]
    pub save: Option<PathBuf>,
    /// Stream to a newly spawned Rerun viewer (needs `rerun` on PATH) instead of saving
    #[arg(long, conflicts_with = "connect")]
    pub spawn: bool,
    /// Stream to a running Rerun viewer, at URL or Rerun's default address, instead of saving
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
    /// Run the accuracy lab for these integrators, writing into this folder.
    Accuracy {
        /// The output folder, checked to exist.
        out: PathBuf,
        /// The integrators to include.
        integrators: Vec<Integrator>,
    },
    /// Run a scene.
    Run {
        /// The scene, built from checked parameters (boxed: it is far larger than the other
        /// actions).
        scene: Box<Scene>,
        /// Where the recording goes.
        sink: Sink,
        /// How the viewer starts playing it.
        playback: Playback,
        /// Whether to print progress and the summary.
        quiet: bool,
    },
}

/// The whole command line, with one subcommand per scene.
#[must_use]
pub fn command() -> Command {
    let mut cmd = Command::new("discs")
        .version(env!("CARGO_PKG_VERSION"))
        .about(
            "2D discs from the 'Taylor series in practice' lecture, recorded to Rerun .rrd files",
        )
        .subcommand_required(true)
        .arg_required_else_help(true)
        .subcommand(Command::new("list").about("List the scenes"))
        .subcommand(
            Command::new("accuracy")
                .about("Run every integrator on reference problems with known answers: convergence, cost, stability limits, bounce exactness")
                .arg(
                    clap::arg!(--out <DIR> "folder for accuracy.csv, stability.csv, long_runs.csv, accuracy.png and accuracy.rrd")
                        .value_parser(clap::value_parser!(PathBuf))
                        .default_value("."),
                )
                .arg(
                    clap::arg!(--integrators <LIST> "comma-separated integrators to include [default: all seven]")
                        .value_delimiter(','),
                ),
        )
        .subcommand(
            RunArgs::augment_args(
                Command::new("compare")
                    .about("Run one scene through several integrators from the same start, in one recording")
                    .arg(clap::arg!(<SCENE> "the scene to compare on (see `discs list`)"))
                    .arg(
                        clap::arg!(--integrators <LIST> "comma-separated integrators [default: euler,semi-implicit-euler,midpoint,rk4,verlet]")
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
                .arg(clap::arg!(--"long-runs" "instead: memory through one logged 10^7-step run of bounce, and of recording gas at N = 10^6")),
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

/// The scene's defaults, shown under its `--help`.
fn defaults_help(p: &SceneParams) -> String {
    let viscosities = if p.viscosities_pa_s.is_empty() {
        "none".to_owned()
    } else {
        let list: Vec<String> = p.viscosities_pa_s.iter().map(f64::to_string).collect();
        format!("{} Pa·s", list.join(","))
    };
    format!(
        "Defaults for this scene: --integrator {} --dt {} s --duration {} s --n {} --seed {} \
         --viscosity {viscosities} --gravity {} m/s² --restitution {} --width {} m --height {} m \
         --radius {} m --mass {} kg --speed {} m/s --central-strength {} m³/s² --softening {} m \
         --log-every {} steps",
        p.integrator,
        p.dt_s,
        p.duration_s,
        p.n_discs,
        p.seed,
        p.gravity_m_s2,
        p.restitution,
        p.width_m,
        p.height_m,
        p.radius_m,
        p.mass_kg,
        p.speed_m_s,
        p.central_strength_m3_s2,
        p.softening_m,
        p.log_every()
    )
}

/// Parse and check the command line.
///
/// # Errors
/// A clap error for malformed flags, or an [`InputError`] for a value out of range.
pub fn parse(args: impl IntoIterator<Item = std::ffi::OsString>) -> Result<Action, CliError> {
    let matches = command()
        .try_get_matches_from(args)
        .map_err(CliError::Clap)?;
    let (name, sub) = matches.subcommand().expect("subcommand_required");
    match name {
        "list" => Ok(Action::List),
        "accuracy" => {
            let out = sub
                .get_one::<PathBuf>("out")
                .expect("has a default")
                .clone();
            if !out.is_dir() {
                return Err(CliError::Input(InputError::new(
                    "--out",
                    format!("folder '{}' does not exist", out.display()),
                )));
            }
            let integrators = integrator_list(sub, &Integrator::ALL)?;
            Ok(Action::Accuracy { out, integrators })
        }
        "bench" if sub.get_flag("long-runs") => Ok(Action::BenchLongRuns),
        "bench" => Ok(Action::Bench(match sub.get_many::<u64>("sizes") {
            None => vec![1_000, 10_000, 100_000, 1_000_000],
            Some(sizes) => sizes.map(|&n| n as usize).collect(),
        })),
        "compare" => {
            let scene_name = sub.get_one::<String>("SCENE").expect("required");
            let entry = scenes::find(scene_name).ok_or_else(|| {
                CliError::Input(InputError::new(
                    "compare",
                    format!(
                        "unknown scene '{scene_name}' (scenes: {})",
                        scenes::scene_names()
                    ),
                ))
            })?;
            let args = RunArgs::from_arg_matches(sub).map_err(CliError::Clap)?;
            if args.integrator.is_some() {
                return Err(CliError::Input(InputError::new(
                    "--integrator",
                    "compare takes a list: --integrators euler,rk4,…",
                )));
            }
            let integrators = integrator_list(sub, &Integrator::LECTURE)?;
            let params = args.params(entry).map_err(CliError::Input)?;
            let scene = scenes::compare(entry, &params, &integrators).map_err(CliError::Input)?;
            Ok(args.run_action(scene, format!("compare-{}", entry.name)))
        }
        "inspect" => Ok(Action::Inspect(
            sub.get_one::<PathBuf>("FILE").expect("required").clone(),
        )),
        _ => {
            let entry = scenes::find(name).expect("subcommands come from the scene table");
            let args = RunArgs::from_arg_matches(sub).map_err(CliError::Clap)?;
            let params = args.params(entry).map_err(CliError::Input)?;
            let scene = entry.build(params).map_err(CliError::Input)?;
            Ok(args.run_action(scene, entry.name.to_owned()))
        }
    }
}

/// A command line that was rejected.
pub enum CliError {
    /// Malformed: unknown flag or scene, unparsable number, or a help request.
    Clap(clap::Error),
    /// Well-formed but out of range.
    Input(InputError),
}

impl RunArgs {
    /// The run of an already built scene, saved by default to `<default_name>.rrd`.
    fn run_action(&self, scene: Scene, default_name: String) -> Action {
        Action::Run {
            scene: Box::new(scene),
            sink: self.output.sink(&default_name),
            playback: if self.output.open_at_end {
                Playback::AtEnd
            } else {
                Playback::FromStart
            },
            quiet: self.quiet,
        }
    }

    /// The scene's defaults overridden by the given flags (not yet range-checked; the scene
    /// checks them when it is built).
    ///
    /// # Errors
    /// An unknown integrator or an out-of-range `--steps`.
    pub fn params(&self, entry: &SceneEntry) -> Result<SceneParams, InputError> {
        let mut p = (entry.defaults)();
        if let Some(name) = &self.integrator {
            p.integrator = name
                .parse::<Integrator>()
                .map_err(|e| InputError::new("--integrator", e))?;
        }
        if let Some(tol) = self.tolerance {
            match &mut p.integrator {
                Integrator::Dopri5 { tolerance } => *tolerance = tol,
                other => {
                    return Err(InputError::new(
                        "--tolerance",
                        format!("applies only to --integrator dopri5, not {other}"),
                    ))
                }
            }
        }
        if let Some(how) = &self.walls {
            p.walls = match how.as_str() {
                "exact" => WallModel::Exact,
                "lecture" => WallModel::Lecture,
                other => {
                    return Err(InputError::new(
                        "--walls",
                        format!("unknown model '{other}' (allowed: exact, lecture)"),
                    ))
                }
            };
        }
        set(&mut p.dt_s, self.dt);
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
fn integrator_list(
    sub: &clap::ArgMatches,
    default: &[Integrator],
) -> Result<Vec<Integrator>, CliError> {
    match sub.get_many::<String>("integrators") {
        None => Ok(default.to_vec()),
        Some(names) => names
            .map(|n| {
                n.parse::<Integrator>()
                    .map_err(|e| CliError::Input(InputError::new("--integrators", e)))
            })
            .collect(),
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
    /// The chosen sink; saving `<scene>.rrd` when no flag is given.
    #[must_use]
    pub fn sink(&self, scene: &str) -> Sink {
        if self.spawn {
            Sink::Spawn
        } else if let Some(url) = &self.connect {
            Sink::Connect(url.clone())
        } else {
            Sink::Save(
                self.save
                    .clone()
                    .unwrap_or_else(|| PathBuf::from(format!("{scene}.rrd"))),
            )
        }
    }
}
