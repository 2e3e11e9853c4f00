//! `discs bench`: its flags, and the checked [`Action`] they make: the gas, `--pile`,
//! `--vs-rapier` or `--long-runs`, with each part's default sizes and restitutions.

use super::action::Action;
use super::error::CliError;
use super::values::{restitution, whole};
use clap::{ArgMatches, Command};
use discs::error::InputError;
use discs::law::{
    CollapseModel, TcRule, ELASTIC_AFTER_EVENTS, HOLD_AFTER_EVENTS, TC_WINDOW_STEPS,
    WAKE_PER_SLEEP, WINDOW_ELASTIC_AFTER_EVENTS,
};
use discs::scenes::MAX_DISCS;
use std::path::PathBuf;

/// The `bench` subcommand.
pub(super) fn command() -> Command {
    Command::new("bench")
        .about("Benchmark the gas scene at growing N with logging off: speed, time split, memory, logging cost")
        .arg(
            clap::arg!(--sizes <LIST> "comma-separated disc counts [default: 1000,10000,100000,1000000; with --pile 200,10000; with --vs-rapier 1000,2000,10000]")
                .value_delimiter(',')
                .value_parser(whole(1, MAX_DISCS as u64)),
        )
        .arg(
            clap::arg!(--out <DIR> "also write the tables into DIR/performance.md, each part (gas, --pile, --vs-rapier, --long-runs) in its own section, the other sections kept; DIR is created if missing")
                .value_parser(clap::value_parser!(PathBuf)),
        )
        .arg(clap::arg!(--"long-runs" "instead: memory through one logged 10^7-step run of bounce, and of recording gas at N = 10^6"))
        .arg(clap::arg!(--pile "instead: the collisions scene (gravity) over its whole default 10 s at --sizes, for each --restitution")
            .conflicts_with("long-runs"))
        .arg(
            clap::arg!(--"vs-rapier" <BIN> "instead: the collisions pile at --sizes [default: 1000,2000,10000] and each --restitution [default: 0.5], written as a scene file and run in the rapier harness BIN (comparisons/rapier, built apart) and here with logging on, side by side")
                .value_parser(clap::value_parser!(PathBuf))
                .conflicts_with_all(["long-runs", "pile"]),
        )
        .arg(
            clap::arg!(--duration <SECONDS> "with --vs-rapier: both sides simulate only the first SECONDS of each pile, in (0, 10], into a section of its own, with rapier's whole 10 s extrapolated from it: for sizes whose whole run in rapier takes too long")
                .value_parser(first_seconds),
        )
        .arg(
            clap::arg!(--"rapier-limit" <SECONDS> "with --vs-rapier --duration: stop rapier's run of a pile after SECONDS of its wall time; both sides then cover only the steps it took, and its whole run is extrapolated from them; > 0 s [default: none]")
                .value_parser(wall_limit),
        )
        .arg(clap::arg!(--fidelity "instead: the settled collisions pile at --sizes [default: 2000,10000], each --restitution [default: 0,0.5,0.8] and --seeds: its centre-of-mass height, bulk area fraction, time until 95% of its discs sleep and ledger; with --out, into DIR/physics.md")
            .conflicts_with_all(["long-runs", "pile", "vs-rapier"]))
        .arg(
            clap::arg!(--seeds <LIST> "with --fidelity: comma-separated seeds, each a row per size and restitution [default: 1,2,3]")
                .value_delimiter(',')
                .value_parser(clap::value_parser!(u64)),
        )
        .arg(
            clap::arg!(--model <LIST>).help(format!(
                "with --pile or --fidelity: comma-separated models of the inelastic collapse, each a row per size and restitution. A model is a TC rule: {today} (today's: a disc whose recent events weigh {window} over {steps} steps has its further contacts made elastic, a disc that has had {hold} events in a step is held at rest for the rest of it, and a disc that strikes a sleeping one slowly and rests there settles at the impact), window (the TC rule alone), lossy (an earlier rule: only the lossy events count, at {events}), per-step (the rule before the window), off, or lossy:EVENTS:STEPS[:ELASTIC] (the elastic events weighing ELASTIC, 0 by default), window:EVENTS:STEPS and per-step:EVENTS for other parameters. A lossy or window rule's name may be followed by +hold:H, which holds a disc at rest for the rest of the step once it has had H events in it. Any rule's name may then be followed by +settle, which settles a disc that strikes a sleeping one slowly and rests there (without it, none settles). It may end in +wake:W, the wake speed in sleep speeds (today's: {wake}); {filed} is the model the settled pile's fidelity bounds are held to. With --fidelity and two models, the second's means are set against the first's [default: {today}]",
                today = CollapseModel::default().name(),
                hold = HOLD_AFTER_EVENTS,
                events = ELASTIC_AFTER_EVENTS,
                steps = TC_WINDOW_STEPS,
                window = WINDOW_ELASTIC_AFTER_EVENTS,
                wake = WAKE_PER_SLEEP,
                filed = CollapseModel::FILED.name()
            ))
                .value_delimiter(',')
                .value_parser(model),
        )
        .arg(
            clap::arg!(--restitution <LIST> "with --pile, --fidelity or --vs-rapier: comma-separated restitutions in [0, 1], each a row per size; an inelastic pile settles and sleeps [default: 1,0.5 with --pile]")
                .value_delimiter(',')
                .value_parser(restitution),
        )
}

/// The part of the benchmark `sub` asks for, its flags checked.
pub(super) fn action(sub: &ArgMatches) -> Result<Action, CliError> {
    let out = bench_out(sub)?;
    let (pile, vs_rapier) = (sub.get_flag("pile"), sub.get_one::<PathBuf>("vs-rapier"));
    let fidelity = sub.get_flag("fidelity");
    if sub.contains_id("restitution") && !pile && !fidelity && vs_rapier.is_none() {
        return Err(InputError::new(
            "--restitution",
            "is taken only with --pile, --fidelity or --vs-rapier",
        )
        .into());
    }
    if sub.contains_id("duration") && vs_rapier.is_none() {
        return Err(InputError::new("--duration", "is taken only with --vs-rapier").into());
    }
    if sub.contains_id("rapier-limit") && !sub.contains_id("duration") {
        return Err(InputError::new(
            "--rapier-limit",
            "is taken only with --vs-rapier and --duration",
        )
        .into());
    }
    if sub.contains_id("seeds") && !fidelity {
        return Err(InputError::new("--seeds", "is taken only with --fidelity").into());
    }
    if sub.contains_id("model") && !fidelity && !pile {
        return Err(InputError::new("--model", "is taken only with --pile or --fidelity").into());
    }
    let models = sub
        .get_many::<CollapseModel>("model")
        .map_or_else(|| vec![CollapseModel::default()], |r| r.copied().collect());
    if fidelity {
        let seeds = sub
            .get_many::<u64>("seeds")
            .map_or_else(|| vec![1, 2, 3], |s| s.copied().collect());
        return Ok(Action::BenchFidelity {
            sizes: sizes(sub, &[2_000, 10_000]),
            restitutions: restitutions(sub, &[0.0, 0.5, 0.8]),
            seeds,
            models,
            out,
        });
    }
    if sub.get_flag("long-runs") {
        return Ok(Action::BenchLongRuns { out });
    }
    if let Some(bin) = vs_rapier {
        if !bin.is_file() {
            return Err(InputError::new(
                "--vs-rapier",
                format!(
                    "'{}' is not a file: build the harness with `{}` and give comparisons/rapier/target/release/discs-vs-rapier",
                    bin.display(),
                    discs::bench::doc::RAPIER_BUILD
                ),
            )
            .into());
        }
        return Ok(Action::BenchVsRapier {
            bin: bin.clone(),
            sizes: sizes(sub, &[1_000, 2_000, 10_000]),
            restitutions: restitutions(sub, &[0.5]),
            span: discs::bench::rapier::Span {
                duration_s: sub.get_one::<f64>("duration").copied(),
                rapier_limit_s: sub.get_one::<f64>("rapier-limit").copied(),
            },
            out,
        });
    }
    if pile {
        return Ok(Action::BenchPile {
            sizes: sizes(sub, &[200, 10_000]),
            restitutions: restitutions(sub, &[1.0, 0.5]),
            models,
            out,
        });
    }
    Ok(Action::Bench {
        sizes: sizes(sub, &[1_000, 10_000, 100_000, 1_000_000]),
        out,
    })
}

/// `--sizes`, or `default`.
fn sizes(sub: &ArgMatches, default: &[usize]) -> Vec<usize> {
    sub.get_many::<u64>("sizes")
        .map_or_else(|| default.to_vec(), |s| s.map(|&n| n as usize).collect())
}

/// `--restitution`, or `default`.
fn restitutions(sub: &ArgMatches, default: &[f64]) -> Vec<f64> {
    sub.get_many::<f64>("restitution")
        .map_or_else(|| default.to_vec(), |list| list.copied().collect())
}

/// `bench --out DIR`: a folder, or a path where nothing is yet.
fn bench_out(sub: &ArgMatches) -> Result<Option<PathBuf>, CliError> {
    match sub.get_one::<PathBuf>("out") {
        Some(out) if out.exists() && !out.is_dir() => {
            Err(InputError::new("--out", format!("'{}' is not a folder", out.display())).into())
        }
        out => Ok(out.cloned()),
    }
}

/// A parser for `--duration` with `--vs-rapier`: seconds in (0, the pile's whole run].
fn first_seconds(text: &str) -> Result<f64, String> {
    let whole_s = discs::bench::rapier::whole_run_s();
    match text.parse::<f64>() {
        Ok(s) if s > 0.0 && s <= whole_s => Ok(s),
        _ => Err(format!("must be a number of seconds in (0, {whole_s}]")),
    }
}

/// A parser for `--rapier-limit`: seconds of wall time, > 0 and finite.
fn wall_limit(text: &str) -> Result<f64, String> {
    match text.parse::<f64>() {
        Ok(s) if s > 0.0 && s.is_finite() => Ok(s),
        _ => Err("must be a number of seconds > 0".to_owned()),
    }
}

/// A parser for a collapse model's name in `--model`.
fn model(text: &str) -> Result<CollapseModel, String> {
    CollapseModel::named(text).ok_or_else(|| {
        let names: Vec<&str> = TcRule::ALL.iter().map(|(name, _)| *name).collect();
        format!(
            "'{text}' is not a collapse model; a model is a TC rule, {}, window:EVENTS:STEPS (EVENTS ≥ 1, STEPS > 0), lossy:EVENTS:STEPS[:ELASTIC] (the same, and ELASTIC in [0, 1)) or per-step:EVENTS (≥ 1), a lossy or window rule optionally followed by +hold:H (H ≥ 1), and all optionally followed by +wake:W, the wake speed in sleep speeds (W > 0)",
            names.join(", ")
        )
    })
}
