//! `discs resume FILE.rrd`: a recorded run goes on from a checkpoint, checked before any work
//! starts. The scene comes from the scene file the recording stores, each run's world from
//! its checkpoint, and the flags may change only what leaves the state's shape alone.

use super::{param_args, CliError, CommonArgs, Defaults, Given};
use super::{Action, Job};
use clap::{Args, Command, FromArgMatches};
use discs::error::InputError;
use discs::param::Param;
use discs::rrd::{Saved, SavedCheckpoint};
use discs::scenes::file::{GroupFlags, Source};
use discs::scenes::{Resumed, Scene};
use discs::world::checkpoint::Checkpoint;
use std::path::{Path, PathBuf};

/// The parameters a resumed run may change that change its physics: a resumed run that
/// changes one is a branch, not the recorded run going on. They leave the state's shape (its
/// discs, box, walls and contact stage) as it is.
const PHYSICS: [Param; 10] = [
    Param::Dt,
    Param::Integrator,
    Param::Tolerance,
    Param::Restitution,
    Param::Friction,
    Param::TangentialRestitution,
    Param::SleepSpeed,
    Param::Gravity,
    Param::CentralStrength,
    Param::Softening,
];

/// The recording's own parameters, which a resumed run may change too. (`--duration` and
/// `--steps` say how much more to run.)
const RECORDING: [Param; 3] = [Param::LogEvery, Param::CheckpointEvery, Param::AllowBlowup];

/// Whether a resumed run may change `param` ([`PHYSICS`] and [`RECORDING`]).
fn may_change(param: Param) -> bool {
    PHYSICS.contains(&param) || RECORDING.contains(&param)
}

/// The flags of [`may_change`]'s parameters, comma-separated.
fn changeable_flags() -> String {
    PHYSICS
        .iter()
        .chain(&RECORDING)
        .map(ToString::to_string)
        .collect::<Vec<_>>()
        .join(", ")
}

/// A checkpoint's time within this of `--at` counts as at it.
const AT_TOLERANCE_S: f64 = 1e-9;

/// The `resume` subcommand.
pub fn command() -> Command {
    CommonArgs::augment_args(param_args(
        Command::new("resume")
            .about("Go on with a recorded run from its last checkpoint, into a new recording")
            .arg(
                clap::arg!(<FILE> "the .rrd recording to go on from")
                    .value_parser(clap::value_parser!(PathBuf)),
            )
            .arg(
                clap::arg!(--until <SECONDS> "go on until this simulated time, instead of --duration more")
                    .value_parser(clap::value_parser!(f64))
                    .allow_negative_numbers(true)
                    .conflicts_with_all(["duration", "steps"]),
            )
            .arg(
                clap::arg!(--at <SECONDS> "start from the checkpoint at or before this simulated time, instead of the last: a branch of the run, which may change --dt, --integrator, --restitution and the forces")
                    .value_parser(clap::value_parser!(f64))
                    .allow_negative_numbers(true),
            ),
        Defaults::File,
    ))
    .long_about(None)
    .after_help(format!(
        "--duration S runs S more seconds and --steps N more steps; without either, or --until, the runs go on to the end of the recorded scene's duration. Every run goes on to the same end time. The flags other than those may change only {}; the recording is saved to <FILE's name>-resumed.rrd by default. Exit codes: 0 when the runs finish; 2 for a file without a checkpoint, of another checkpoint format, or a wrong command line.",
        changeable_flags()
    ))
}

/// How much more to run.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Until {
    /// To this simulated time.
    Time(f64),
    /// This much more simulated time, after the latest checkpoint resumed.
    More(f64),
    /// This many more steps.
    Steps(u64),
    /// To the end of the recorded scene's duration.
    SceneEnd,
}

/// `discs resume FILE …`, checked: the file read, the scene built from its scene file with
/// the flags applied, each run's world set from its checkpoint.
///
/// # Errors
/// An [`InputError`] naming the file or the flag.
pub fn action(sub: &clap::ArgMatches) -> Result<Action, CliError> {
    let path = sub.get_one::<PathBuf>("FILE").expect("required").clone();
    let args = CommonArgs::from_arg_matches(sub)?;
    let mut given = Given::of(sub);
    given.check_one_dt("<scene>")?;
    let until = until(sub, &mut given)?;
    if let Some((param, _)) = given.values.iter().find(|(p, _)| !may_change(*p)) {
        return Err(InputError::param(
            *param,
            format!(
                "cannot change when a run resumes: it changes the state's shape; a resumed run may change {}",
                changeable_flags()
            ),
        )
        .into());
    }
    let at_s = sub.get_one::<f64>("at").copied();
    if let Some(t) = at_s {
        if !(t >= 0.0 && t.is_finite()) {
            return Err(InputError::new("--at", format!("must be a time ≥ 0 s, got {t}")).into());
        }
    }
    let shown = path.display().to_string();
    let stem = path
        .file_stem()
        .map_or("scene".to_owned(), |s| s.to_string_lossy().into_owned());
    let default_name = format!("{stem}-resumed");
    let to_file = !(args.output.spawn || args.output.stdout || args.output.connect.is_some());
    let out = args
        .output
        .save
        .clone()
        .unwrap_or_else(|| PathBuf::from(format!("{default_name}.rrd")));
    if to_file && same_file(&out, &path) {
        return Err(InputError::new(
            "--save",
            format!(
                "would overwrite {shown}, the recording it resumes; save the resumed run elsewhere"
            ),
        )
        .into());
    }
    let saved = read(&path)?;
    let text = saved.scene_file.clone().ok_or_else(|| {
        InputError::at(
            shown.clone(),
            "holds checkpoints but no scene file to rebuild its scene from (its scene could not be written as one when it was recorded), so it cannot be resumed",
        )
    })?;
    let source = Source {
        file: format!("{shown} (its scene file)"),
        text,
    };
    let file = source.parse()?;
    let file_params = file.params(&source)?;
    let mut params = given.apply(file_params.clone())?;
    // The resumed scene's duration is where its runs end, so its parameters document and its
    // stored scene file say so.
    let resumed_s = chosen_times(&saved, at_s).fold(0.0, f64::max);
    params.duration_s = match until {
        Until::Time(t) => t,
        Until::More(s) => resumed_s + s,
        Until::Steps(n) => resumed_s + n as f64 * params.dt_s,
        Until::SceneEnd => params.duration_s,
    };
    let flags = GroupFlags::of(&given.values);
    let mut scene = file.build(&source, &stem, params.clone(), &flags, |p| given.sets(p))?;
    scene.scene_file = file
        .with_flags(&source, &params, &flags)
        .and_then(|f| f.to_toml(&format!("discs resume {shown} --print-scene")))
        .ok();
    let changed: Vec<String> = PHYSICS
        .iter()
        .filter(|&&p| given.sets(p) && file_params.get(p) != params.get(p))
        .map(|&p| {
            let value = |q: &discs::scenes::SceneParams| q.shown(p).unwrap_or_else(|| "off".into());
            format!("{p} {} (was {})", value(&params), value(&file_params))
        })
        .collect();
    let notes = set_worlds(&mut scene, &saved, at_s, !changed.is_empty(), &shown)?;
    set_steps(&mut scene, until)?;
    let output = args.output.prepare(&default_name)?;
    let claim = if changed.is_empty() {
        format!("resumed from {shown}")
    } else {
        format!(
            "resumed from {shown} with {}, so it is a branch, not the recorded run",
            changed.join(", ")
        )
    };
    Ok(Action::Run(Job {
        scene: Box::new(scene),
        output,
        playback: args.output.playback(),
        quiet: args.quiet,
        costs: false,
        notes,
        resumed: Some(claim),
    }))
}

/// `--until`, `--duration` and `--steps` as how much more to run; the latter two are taken
/// out of `given`, where they would set the scene's own duration.
fn until(sub: &clap::ArgMatches, given: &mut Given) -> Result<Until, InputError> {
    let mut until = Until::SceneEnd;
    if let Some(&t) = sub.get_one::<f64>("until") {
        if !(t > 0.0 && t.is_finite()) {
            return Err(InputError::new(
                "--until",
                format!("must be a time > 0 s, got {t}"),
            ));
        }
        until = Until::Time(t);
    }
    for (param, value) in std::mem::take(&mut given.values) {
        match (param, value) {
            (Param::Duration, discs::scenes::Value::Real(s)) => until = Until::More(s),
            (Param::Steps, discs::scenes::Value::Whole(n)) => until = Until::Steps(n),
            (param, value) => given.values.push((param, value)),
        }
    }
    Ok(until)
}

/// The recording's scene file and checkpoints, or the one line that says why it has none.
fn read(path: &Path) -> Result<Saved, InputError> {
    let shown = path.display().to_string();
    let saved = discs::rrd::read_saved(path).map_err(|e| {
        match e.downcast_ref::<discs::rrd::NotARecording>() {
            Some(not) => InputError::at(
                shown.clone(),
                format!("is not an .rrd recording: {}", not.reason),
            ),
            None => InputError::at(shown.clone(), format!("cannot be read: {e:#}")),
        }
    })?;
    if saved.checkpoints.values().all(Vec::is_empty) {
        let why = match &saved.damage {
            Some(d) if d.messages == 0 => "is not an .rrd recording: not one message of it decodes",
            Some(_) => "is truncated before its first checkpoint, so there is nothing to resume from",
            None => "holds no checkpoint: it was recorded by a build of discs before checkpoints, or by `discs lecture` or `discs accuracy`, whose runs cannot be resumed",
        };
        return Err(InputError::at(shown, why));
    }
    Ok(saved)
}

/// The simulated time of each checkpoint the runs go on from: each run's last, or its last
/// at or before `at_s`.
fn chosen_times(saved: &Saved, at_s: Option<f64>) -> impl Iterator<Item = f64> + '_ {
    saved
        .checkpoints
        .values()
        .filter_map(move |list| choose(list, at_s))
        .map(|c| c.sim_time_s)
}

/// A run's checkpoint to go on from: its last, or its last at or before `at_s`.
fn choose(list: &[SavedCheckpoint], at_s: Option<f64>) -> Option<&SavedCheckpoint> {
    match at_s {
        None => list.last(),
        Some(t) => list
            .iter()
            .rev()
            .find(|c| c.sim_time_s <= t + AT_TOLERANCE_S * t.max(1.0)),
    }
}

/// Each run's world from its checkpoint: the last, or with `at_s` the last at or before it (a
/// run without one starts at step 0, as the scene file builds it). Under changed physics the
/// checkpoint's state goes on under the rebuilt world's parameters ([`discs::world::World::branch`]).
/// Returns the notes to print before the run.
fn set_worlds(
    scene: &mut Scene,
    saved: &Saved,
    at_s: Option<f64>,
    branch: bool,
    shown: &str,
) -> Result<Vec<String>, InputError> {
    let mut notes = Vec::new();
    if let Some(damage) = &saved.damage {
        notes.push(format!(
            "note: {shown} is {damage}; resuming from its last complete checkpoint"
        ));
    }
    if saved
        .runs
        .iter()
        .any(|label| !scene.runs.iter().any(|r| &r.label == label))
    {
        // Runs its scene file does not build (`discs compare`'s, one per integrator and dt):
        // each run is its checkpoint's world, which holds its own integrator and dt.
        if branch {
            return Err(InputError::at(
                shown.to_owned(),
                "holds runs its scene file does not build (a `discs compare` recording), which go on only as recorded: drop the flags that change the physics",
            ));
        }
        let template = scene.runs[0].world.clone();
        scene.runs = saved
            .runs
            .iter()
            .map(|label| discs::scenes::Run {
                label: label.clone(),
                world: template.clone(),
                resumed: None,
            })
            .collect();
        scene.tiled = scene.runs.len() > 1;
        notes.push(format!(
            "note: {shown} is a `discs compare` recording: it resumes the {} runs it holds checkpoints of",
            scene.runs.len()
        ));
    }
    for run in &mut scene.runs {
        let list = saved
            .checkpoints
            .get(&run.label)
            .map_or(&[][..], Vec::as_slice);
        let Some(c) = choose(list, at_s) else {
            notes.push(format!(
                "note: run {} has no checkpoint{}, so it starts at step 0",
                run.label,
                at_s.map_or(String::new(), |t| format!(" at or before {t} s"))
            ));
            continue;
        };
        let Checkpoint { origin, world } = Checkpoint::read(&c.bytes).map_err(|e| {
            InputError::at(
                shown.to_owned(),
                format!(
                    "its checkpoint of run {} at step {} is {e}",
                    run.label, c.step
                ),
            )
        })?;
        if world.discs.len() != run.world.discs.len() {
            return Err(InputError::at(
                shown.to_owned(),
                format!(
                    "its checkpoint of run {} holds {} discs, and its scene file builds {}",
                    run.label,
                    world.discs.len(),
                    run.world.discs.len()
                ),
            ));
        }
        notes.push(format!(
            "note: run {} resumes from its checkpoint at step {} (t = {} s)",
            run.label,
            c.step,
            seconds(world.time_s())
        ));
        run.world = if branch {
            world.branch(&run.world)
        } else {
            world
        };
        run.resumed = Some(Resumed { origin, steps: 0 });
    }
    Ok(notes)
}

/// Each run's steps to the common end `until` sets.
fn set_steps(scene: &mut Scene, until: Until) -> Result<(), InputError> {
    let latest_s = scene
        .runs
        .iter()
        .map(|r| r.world.time_s())
        .fold(0.0, f64::max);
    // The scene's duration was set to the common end (`action`).
    let end_s = match until {
        Until::Steps(_) => None,
        _ => Some(scene.params.duration_s),
    };
    for run in &mut scene.runs {
        let w = &run.world;
        let steps = match (until, end_s) {
            (Until::Steps(n), _) => n,
            (_, Some(end)) => ((end - w.time_s()) / w.dt_s * (1.0 - 1e-12))
                .ceil()
                .max(0.0) as u64,
            (_, None) => 0,
        };
        let origin = run.resumed.map_or_else(
            || discs::world::checkpoint::RunOrigin::at_start(w),
            |r| r.origin,
        );
        run.resumed = Some(Resumed { origin, steps });
    }
    if scene
        .runs
        .iter()
        .all(|r| r.resumed.is_some_and(|r| r.steps == 0))
    {
        let (flag, why) = match until {
            Until::Time(t) => ("--until", format!("{t} s is not after the checkpoint, at {latest_s} s")),
            Until::SceneEnd => (
                "--duration",
                format!(
                    "the runs ended at the scene's full {} s; give --duration S to run S more seconds, or --until T",
                    scene.params.duration_s
                ),
            ),
            _ => ("--duration", "leaves nothing to run".to_owned()),
        };
        return Err(InputError::new(flag, why));
    }
    Ok(())
}

/// Whether `a` and `b` name the same file (the one that exists compared by its canonical
/// path).
fn same_file(a: &Path, b: &Path) -> bool {
    match (a.canonicalize(), b.canonicalize()) {
        (Ok(x), Ok(y)) => x == y,
        _ => false,
    }
}

/// A simulated time for a note, to the microsecond: `1.394`, not `1.3940000000000001`.
fn seconds(t_s: f64) -> String {
    discs::table::plain(t_s, 6)
}
