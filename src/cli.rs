//! Command-line flags, and their conversion into a checked configuration before any work starts.
//!
//! The scene subcommands are generated from [`discs::scenes::SCENES`], so `discs --help` and
//! `discs list` always agree with the table.

use clap::parser::ValueSource;
use clap::{Arg, ArgAction, ArgMatches, Args, Command, FromArgMatches};
use discs::error::InputError;
use discs::integrators::{Integrator, DEFAULT_EPSILON, DEFAULT_TOLERANCE};
use discs::output::{Destination, Output, DEFAULT_VIEWER_URL};
use discs::param::{compact, FileKey, Kind, Param, Spec, PARAMS};
use discs::record::Playback;
use discs::scenes::file::{GroupFlags, SceneFile, Source};
use discs::scenes::{self, Scene, SceneParams, Value};
use discs::walls::WallModel;
use std::path::PathBuf;

mod action;
mod bench;
mod error;
mod resume;
mod values;

pub use action::{Action, Comparison, Job};
pub use error::CliError;
use values::{integrators, wall_models, whole};

// The flags of a scene run that are not scene parameters: those come from the parameter
// table (`param_args`). (A plain comment: a doc comment here would replace each scene's own
// `about`.)
#[derive(Args, Debug, Clone, Default)]
pub struct RunArgs {
    /// Print the scene as a scene file (TOML) on stdout and exit without running, to start a file of your own: `discs bounce --print-scene > my.toml`
    #[arg(long)]
    pub print_scene: bool,
    /// Print the scene as a scene file with every disc listed as a `[[disc]]` entry, random groups drawn, and exit: the same discs for another program to read
    #[arg(long, conflicts_with = "print_scene")]
    pub print_discs: bool,
    #[command(flatten)]
    pub common: CommonArgs,
}

// The flags that every scene run and `compare` share and that are not scene parameters.
#[derive(Args, Debug, Clone, Default)]
pub struct CommonArgs {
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
    #[arg(long, value_name = "URL", num_args = 0..=1, default_missing_value = DEFAULT_VIEWER_URL)]
    pub connect: Option<String>,
    /// Open the recording at its last frame, with whole curves, instead of playing it from the start
    #[arg(long)]
    pub open_at_end: bool,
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
            Command::new("lecture")
                .about("Write the lecture 'Taylor series in practice' as one recording, a tab per chapter (start here)")
                .arg(
                    clap::arg!(--save <PATH> "where the recording goes")
                        .value_parser(clap::value_parser!(PathBuf))
                        .default_value("lecture.rrd"),
                )
                .arg(
                    clap::arg!(--chapter <N> "show only chapter N, 1 to 4 [default: all, a tab each]")
                        .value_parser(clap::value_parser!(String)),
                ),
        )
        .subcommand(Command::new("flags").about(
            "Print the scene parameters as a Markdown table: flag, scene-file key, allowed values, meaning",
        ))
        .subcommand(run_command())
        .subcommand(accuracy_command())
        .subcommand(compare_command())
        .subcommand(resume::command())
        .subcommand(bench::command())
        .subcommand(
            Command::new("inspect")
                .about("Print the entities, components and timelines of an .rrd recording")
                .arg(clap::arg!(<FILE> "the .rrd file").value_parser(clap::value_parser!(PathBuf)))
                .after_help("Exit codes: 0 for a complete recording; 1 for a damaged or truncated one (summarised as far as it reads, then one line on what is missing); 2 for a missing file, a file that is not a recording, or a wrong command line."),
        );
    for scene in scenes::SCENES {
        let defaults = (scene.defaults)();
        let sub = RunArgs::augment_args(param_args(
            Command::new(scene.name),
            Defaults::Scene(&defaults),
        ))
        .about(scene.about)
        .long_about(None)
        .after_help(defaults_help(&defaults));
        cmd = cmd.subcommand(sub);
    }
    cmd
}

/// The `run` subcommand: a scene file, and every scene parameter's flag to override it.
fn run_command() -> Command {
    RunArgs::augment_args(param_args(
        Command::new("run")
            .about("Run a scene file (TOML; - reads standard input); flags override the file")
            .arg(
                clap::arg!(<FILE> "the scene file, or - for standard input (see `discs <scene> --print-scene`)")
                    .value_parser(clap::value_parser!(PathBuf)),
            ),
        Defaults::File,
    ))
    .long_about(None)
    .after_help("Defaults: the file's values; a field it leaves out takes the default shown with its flag. A flag overrides both.")
}

/// The `accuracy` subcommand.
fn accuracy_command() -> Command {
    let all = Integrator::ALL.len();
    Command::new("accuracy")
        .about("Run every integrator on reference problems with known answers: convergence, cost, stability limits, bounce exactness")
        .arg(
            clap::arg!(--out <DIR> "folder for accuracy.md, its CSVs (accuracy.csv, stability.csv, …), its plots and accuracy.rrd; created if missing")
                .value_parser(clap::value_parser!(PathBuf))
                .default_value("."),
        )
        .arg(
            clap::arg!(--integrators <LIST>)
                .help(format!("comma-separated integrators to include [default: all {all}]"))
                .value_parser(integrators())
                .value_delimiter(','),
        )
}

/// The `compare` subcommand: one scene through several integrators.
fn compare_command() -> Command {
    let lecture: Vec<&str> = Integrator::LECTURE.iter().map(|i| i.name()).collect();
    CommonArgs::augment_args(param_args(
        Command::new("compare")
            .about(
                "Run one scene through several integrators from the same start, in one recording",
            )
            .arg(clap::arg!(<SCENE> "the scene to compare on (see `discs list`)"))
            .arg(
                clap::arg!(--integrators <LIST>)
                    .help(format!(
                        "comma-separated integrators [default: {}]",
                        lecture.join(",")
                    ))
                    .visible_alias("integrator")
                    .value_parser(integrators())
                    .value_delimiter(','),
            ),
        Defaults::Scenes,
    ))
    .long_about(None)
}

/// The scene's defaults, shown under its `--help`: the same listing as a recording's
/// `parameters` document.
fn defaults_help(p: &SceneParams) -> String {
    let flags: Vec<String> = p
        .settings()
        .into_iter()
        .map(|s| format!("{} {}", s.param, s.value))
        .collect();
    format!("Defaults for this scene: {}", flags.join(", "))
}

/// What `--help` shows as each scene parameter's default.
#[derive(Clone, Copy)]
enum Defaults<'a> {
    /// A scene's subcommand: that scene's value.
    Scene(&'a SceneParams),
    /// `discs run`: the value a scene file's field takes when it leaves it out.
    File,
    /// `discs compare`: the scene's, whichever it is.
    Scenes,
}

/// `cmd` with an argument for every scene parameter of the table ([`discs::param::PARAMS`]);
/// `compare` takes no `--integrator` (its `--integrators` lists them).
fn param_args(mut cmd: Command, defaults: Defaults<'_>) -> Command {
    let file_defaults = SceneParams::default();
    for spec in &PARAMS {
        if matches!(defaults, Defaults::Scenes) && spec.param == Param::Integrator {
            continue;
        }
        let shown = match defaults {
            Defaults::Scene(p) => p.shown(spec.param),
            Defaults::File => match spec.key {
                FileKey::Group(_) => Some("the group's".to_owned()),
                FileKey::Scene(..) => file_defaults.shown(spec.param),
            },
            Defaults::Scenes => Some("the scene's".to_owned()),
        };
        cmd = cmd.arg(param_arg(spec, shown));
    }
    cmd
}

/// The clap argument of one parameter, with its range and `default` in its help.
fn param_arg(spec: &Spec, default: Option<String>) -> Arg {
    let range = spec.kind.describe(spec.unit);
    let default = match (spec.param, default) {
        (_, Some(d)) => Some(d),
        (Param::Tolerance, None) => Some(format!(
            "{} for dopri5, {} for ias15",
            compact(DEFAULT_TOLERANCE),
            compact(DEFAULT_EPSILON)
        )),
        (_, None) => None,
    };
    let mut help = spec.help.to_owned();
    if let Some(range) = range {
        help.push_str(&format!("; {range}"));
    }
    if let Some(default) = default {
        help.push_str(&format!(" [default: {default}]"));
    }
    let arg = Arg::new(spec.long())
        .long(spec.long())
        .help(help)
        .allow_negative_numbers(true);
    let arg = match spec.kind {
        Kind::Switch => arg.action(ArgAction::SetTrue),
        Kind::Real(_) if spec.param == Param::Dt => real_list(arg, spec),
        Kind::Real(_) => arg
            .value_name(spec.value_name)
            .value_parser(clap::value_parser!(f64)),
        Kind::Reals { .. } => real_list(arg, spec),
        Kind::Whole { lo, hi } => arg.value_name(spec.value_name).value_parser(whole(lo, hi)),
        Kind::Name if spec.param == Param::Walls => {
            arg.value_name(spec.value_name).value_parser(wall_models())
        }
        Kind::Name => arg.value_name(spec.value_name).value_parser(integrators()),
    };
    if spec.param == Param::Steps {
        arg.conflicts_with(Param::Duration.spec().long())
    } else {
        arg
    }
}

/// A comma-separated list of reals (`--viscosity`, and `--dt`, which `compare` sweeps).
fn real_list(arg: Arg, spec: &Spec) -> Arg {
    arg.value_name(spec.value_name)
        .value_parser(clap::value_parser!(f64))
        .value_delimiter(',')
        .action(ArgAction::Append)
}

/// The scene parameters a command line gave, read from clap's matches: a value counts as
/// given when clap says it came from the command line.
#[derive(Clone, Debug, Default)]
pub struct Given {
    /// The given values, in table order (`--dt`'s first value).
    pub values: Vec<(Param, Value)>,
    /// Every `--dt` value, for `compare`'s sweep.
    pub dts_s: Option<Vec<f64>>,
}

impl Given {
    /// The scene parameters `m` gives.
    fn of(m: &ArgMatches) -> Given {
        let mut given = Given::default();
        for spec in &PARAMS {
            let id = spec.long();
            if m.try_contains_id(id).is_err()
                || m.value_source(id) != Some(ValueSource::CommandLine)
            {
                continue;
            }
            let reals = || -> Vec<f64> {
                m.get_many::<f64>(id)
                    .into_iter()
                    .flatten()
                    .copied()
                    .collect()
            };
            let value = match spec.kind {
                Kind::Switch => Value::Switch(true),
                Kind::Real(_) if spec.param == Param::Dt => {
                    let dts = reals();
                    let first = dts[0];
                    given.dts_s = Some(dts);
                    Value::Real(first)
                }
                Kind::Real(_) => Value::Real(*m.get_one::<f64>(id).expect("given")),
                Kind::Reals { .. } => Value::Reals(reals()),
                Kind::Whole { .. } => Value::Whole(*m.get_one::<u64>(id).expect("given")),
                Kind::Name if spec.param == Param::Walls => {
                    Value::Walls(*m.get_one::<WallModel>(id).expect("given"))
                }
                Kind::Name => Value::Integrator(*m.get_one::<Integrator>(id).expect("given")),
            };
            given.values.push((spec.param, value));
        }
        given
    }

    /// Whether the command line set `param` (`--steps` sets the duration).
    #[must_use]
    pub fn sets(&self, param: Param) -> bool {
        let has = |p: Param| self.values.iter().any(|(q, _)| *q == p);
        has(param) || (param == Param::Duration && has(Param::Steps))
    }

    /// `p` with the given values set over it, in table order (not yet range-checked; the
    /// scene checks them when it is built).
    ///
    /// # Errors
    /// `--tolerance` for an integrator other than dopri5 and ias15.
    pub fn apply(&self, mut p: SceneParams) -> Result<SceneParams, InputError> {
        for (param, value) in &self.values {
            p.set(*param, Some(value.clone()))?;
        }
        Ok(p)
    }

    /// `--dt` with more than one value, where one is allowed.
    fn check_one_dt(&self, scene: &str) -> Result<(), InputError> {
        if self.dts_s.as_ref().is_some_and(|d| d.len() > 1) {
            return Err(InputError::param(
                Param::Dt,
                format!(
                    "takes one value here; `discs compare {scene} {} 0.01,0.005` sweeps dt",
                    Param::Dt
                ),
            ));
        }
        Ok(())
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
        "lecture" => {
            let path = sub
                .get_one::<PathBuf>("save")
                .expect("has a default")
                .clone();
            let chapters = discs::lecture::CHAPTERS.len();
            let chapter = match sub.get_one::<String>("chapter") {
                None => None,
                Some(text) => match text.parse::<usize>() {
                    Ok(n) if (1..=chapters).contains(&n) => Some(n),
                    _ => {
                        return Err(InputError::new(
                            "--chapter",
                            format!("must be a chapter number from 1 to {chapters}, not '{text}'"),
                        )
                        .into())
                    }
                },
            };
            Ok(Action::Lecture {
                output: Output::prepare(&Destination::File(path))?,
                chapter,
            })
        }
        "flags" => Ok(Action::Flags),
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
        "bench" => bench::action(sub),
        "compare" => compare_action(sub),
        "run" => file_action(sub),
        "resume" => resume::action(sub),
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
    let given = Given::of(sub);
    given.check_one_dt(name)?;
    let params = given.apply((entry.defaults)())?;
    if args.print_scene || args.print_discs {
        let mut file = SceneFile::of_builtin(entry, &params)?;
        let flag = if args.print_discs {
            file = file.listing(&entry.build(params)?);
            "--print-discs"
        } else {
            "--print-scene"
        };
        return Ok(Action::PrintScene(
            file.to_toml(&format!("discs {name} {flag}"))?,
        ));
    }
    // The scene file the recording stores for `discs resume` (a scene that has none runs
    // without it, and cannot be resumed).
    let scene_file = SceneFile::of_builtin(entry, &params)
        .and_then(|f| f.to_toml(&format!("discs {name} --print-scene")))
        .ok();
    let mut scene = entry.build(params)?;
    scene.scene_file = scene_file;
    run_job(scene, &args.common)
}

/// The run of `scene`, recorded where `args` say, to `<scene name>.rrd` by default.
fn run_job(scene: Scene, args: &CommonArgs) -> Result<Action, CliError> {
    let output = args.output.prepare(&scene.name)?;
    Ok(Action::Run(Job {
        scene: Box::new(scene),
        output,
        playback: args.output.playback(),
        quiet: args.quiet,
        costs: false,
        notes: Vec::new(),
        resumed: None,
    }))
}

/// `discs run FILE …`: the file read and parsed, the flags applied over it, the scene built
/// and checked; or, with `--print-scene`, the file with the flags applied, as TOML.
fn file_action(sub: &clap::ArgMatches) -> Result<Action, CliError> {
    let path = sub.get_one::<PathBuf>("FILE").expect("required");
    let args = RunArgs::from_arg_matches(sub)?;
    let given = Given::of(sub);
    given.check_one_dt("<scene>")?;
    let source = read_scene_file(path)?;
    let file = source.parse()?;
    let stem = if path.as_os_str() == "-" {
        "scene".to_owned()
    } else {
        path.file_stem()
            .map_or("scene".to_owned(), |s| s.to_string_lossy().into_owned())
    };
    let params = given.apply(file.params(&source)?)?;
    let flags = GroupFlags::of(&given.values);
    let mut scene = file.build(&source, &stem, params.clone(), &flags, |p| given.sets(p))?;
    if !(args.print_scene || args.print_discs) {
        let shown = path.display();
        scene.scene_file = file
            .with_flags(&source, &params, &flags)
            .and_then(|f| f.to_toml(&format!("discs run {shown} --print-scene")))
            .ok();
    }
    if args.print_scene || args.print_discs {
        let mut merged = file.with_flags(&source, &params, &flags)?;
        let flag = if args.print_discs {
            merged = merged.listing(&scene);
            "--print-discs"
        } else {
            "--print-scene"
        };
        let shown = path.display();
        return Ok(Action::PrintScene(
            merged.to_toml(&format!("discs run {shown} {flag}"))?,
        ));
    }
    run_job(scene, &args.common)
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
    let args = CommonArgs::from_arg_matches(sub)?;
    let given = Given::of(sub);
    let params = given.apply((entry.defaults)())?;
    let output = args.output.prepare(&format!("compare-{}", entry.name))?;
    Ok(Action::Compare(Box::new(Comparison {
        entry,
        params,
        dts_s: given.dts_s.clone().unwrap_or_default(),
        integrators: integrator_list(sub, &Integrator::LECTURE),
        output,
        playback: args.output.playback(),
        quiet: args.quiet,
    })))
}

/// The `--integrators` list of a subcommand, or `default` when it is absent.
fn integrator_list(sub: &clap::ArgMatches, default: &[Integrator]) -> Vec<Integrator> {
    match sub.get_many::<Integrator>("integrators") {
        None => default.to_vec(),
        Some(list) => list.copied().collect(),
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
