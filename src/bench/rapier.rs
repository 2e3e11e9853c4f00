//! `discs bench --vs-rapier BIN`: the `collisions` pile run here and in rapier2d-f64 on the
//! same discs. The discs are written once as a scene file (what `--print-discs` writes); the
//! comparison harness in `comparisons/rapier`, a separate Cargo project that this crate never
//! builds, runs that file in rapier with its defaults (sleeping on, frictionless), and this
//! crate runs the same file as `discs run FILE` does, logging on. Both are timed over their
//! whole run, the fastest of [`crate::bench::REPEATS`] runs each, in turns; the harness times
//! its own steps, this side its whole recorded run.

use crate::record;
use crate::scenes::{self, file::SceneFile, file::Source};
use crate::table::Table;
use std::path::Path;
use std::time::Instant;

/// The line of the harness's output that this module reads: it starts with this word, and
/// its fields are `key=value` pairs.
pub const HARNESS_LINE: &str = "discs-vs-rapier";

/// What the harness reports of one run.
#[derive(Clone, Debug, PartialEq)]
pub struct RapierRun {
    /// Its whole line, as printed for people.
    pub summary: String,
    /// Bodies it ran.
    pub n: usize,
    /// Steps it took: fewer than its scene's when it stopped at its wall limit.
    pub steps: u64,
    /// Seconds its steps took.
    pub wall_s: f64,
    /// Bodies asleep at the end.
    pub asleep: usize,
    /// E_kin + E_pot at the end against the start, relative to the start: the inelastic
    /// losses and whatever else the solver adds or takes (rapier keeps no ledger).
    pub mechanical_change: f64,
    /// Its peak resident memory in MiB, where the harness reports it.
    pub peak_mib: Option<f64>,
}

/// One row of the side-by-side table.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    /// Discs.
    pub n: usize,
    /// Restitution of the discs and the walls.
    pub restitution: f64,
    /// Steps, the same on both sides.
    pub steps: u64,
    /// Simulated seconds: the steps times the step.
    pub simulated_s: f64,
    /// Rapier's run.
    pub rapier: RapierRun,
    /// Seconds this crate's whole recorded run took.
    pub wall_s: f64,
    /// Our E_kin + E_pot change, relative, as [`RapierRun::mechanical_change`].
    pub mechanical_change: f64,
    /// Our final drift: (E_kin + E_pot + E_diss) against the start, relative, the ledger's
    /// error.
    pub final_drift: f64,
    /// Of it, what position corrections put there, relative.
    pub correction: f64,
    /// Discs asleep at the end.
    pub asleep: usize,
}

/// Parse the harness's [`HARNESS_LINE`] out of its standard output.
///
/// # Errors
/// When the line is missing or a field is missing or not a number.
pub fn parse_harness(stdout: &str) -> anyhow::Result<RapierRun> {
    let summary = stdout
        .lines()
        .find(|l| l.starts_with("rapier2d"))
        .unwrap_or_default()
        .to_owned();
    let line = stdout
        .lines()
        .find(|l| l.starts_with(HARNESS_LINE))
        .ok_or_else(|| {
            anyhow::anyhow!("--vs-rapier: the harness printed no '{HARNESS_LINE}' line")
        })?;
    let field = |key: &str| -> anyhow::Result<f64> {
        line.split_whitespace()
            .find_map(|kv| kv.strip_prefix(key)?.strip_prefix('='))
            .and_then(|v| v.parse::<f64>().ok())
            .ok_or_else(|| anyhow::anyhow!("--vs-rapier: the harness's line has no number {key}"))
    };
    let (start_j, end_j) = (field("start_j")?, field("end_j")?);
    Ok(RapierRun {
        summary,
        n: field("n")? as usize,
        steps: field("steps")? as u64,
        wall_s: field("wall_s")?,
        asleep: field("asleep")? as usize,
        mechanical_change: (end_j - start_j) / start_j.abs().max(f64::MIN_POSITIVE),
        peak_mib: field("peak_mib").ok().filter(|m| m.is_finite()),
    })
}

/// The `collisions` pile's whole default run, in simulated seconds: what `--duration` may
/// shorten, and what a shortened rapier run is extrapolated to.
#[must_use]
pub fn whole_run_s() -> f64 {
    let entry = scenes::find("collisions").expect("collisions is in the table");
    (entry.defaults)().duration_s
}

/// The scene file and the recording [`measure`] keeps in `folder` while it runs the pile of
/// `n` discs at restitution `e`, named for this process: what an interrupted run removes.
#[must_use]
pub fn files(n: usize, e: f64, folder: &Path) -> [std::path::PathBuf; 2] {
    let stem = format!("vs-rapier-{n}-{e}-{}", std::process::id());
    [
        folder.join(format!("{stem}.toml")),
        folder.join(format!("{stem}.rrd")),
    ]
}

/// How much of the pile [`measure`] runs: its first `duration_s` seconds (`None`: its whole
/// run), and the wall time after which the harness stops (`None`: none), both sides then
/// covering only the steps the harness took.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Span {
    /// Simulated seconds from the start of the pile; `None` for its whole run.
    pub duration_s: Option<f64>,
    /// Seconds of wall time after which the harness stops stepping; `None` for no limit.
    pub rapier_limit_s: Option<f64>,
}

/// The `collisions` pile of `n` discs at restitution `e`, over `span`, run `repeats` times in
/// the harness `bin` and here, in turns (harness, here, harness, here, …), its scene file and
/// recording kept in `folder` while they run. Each side's fastest run is kept, since on a
/// shared machine noise only ever slows a run down; this side's runs must end in the same
/// bits. When the harness stops at its wall limit, this side runs the same steps it took.
///
/// # Errors
/// When the scene cannot be built, a file cannot be written, the harness fails or takes no
/// step within its limit, a run blows up, or this side's repeats differ.
pub fn measure(
    (n, e): (usize, f64),
    span: Span,
    (bin, folder): (&Path, &Path),
    repeats: usize,
) -> anyhow::Result<Row> {
    let entry = scenes::find("collisions").expect("collisions is in the table");
    let mut p = (entry.defaults)();
    p.n_discs = n;
    p.restitution = e;
    let mut command = format!("discs collisions --n {n} --restitution {e}");
    if let Some(s) = span.duration_s {
        p.duration_s = s;
        command.push_str(&format!(" --duration {s}"));
    }
    let built = entry.build(p.clone())?;
    // The scene file of the pile's first `duration_s` seconds, every disc listed.
    let file_of = |duration_s: f64, command: &str| -> anyhow::Result<String> {
        let mut q = p.clone();
        q.duration_s = duration_s;
        Ok(SceneFile::of_builtin(entry, &q)?
            .listing(&built)
            .to_toml(&format!("{command} --print-discs"))?)
    };
    let text = file_of(p.duration_s, &command)?;
    let scheduled = (p.duration_s / p.dt_s).round() as u64;
    let [path, rrd] = files(n, e, folder);
    std::fs::write(&path, &text)
        .map_err(|err| anyhow::anyhow!("cannot write '{}': {err}", path.display()))?;
    let source = Source {
        file: path.display().to_string(),
        text,
    };
    let fastest = fastest_of(repeats, || {
        let rapier = run_harness(bin, &path, n, span.rapier_limit_s)?;
        if span.rapier_limit_s.is_none() || rapier.steps >= scheduled {
            return run_here(&source, &rrd, e, rapier);
        }
        if rapier.steps == 0 {
            anyhow::bail!(
                "--rapier-limit: the harness took no step of the {n} discs within {} s",
                span.rapier_limit_s.unwrap_or_default()
            );
        }
        // The same steps here as the harness took.
        let taken_s = rapier.steps as f64 * p.dt_s;
        let taken = crate::table::plain(taken_s, 6);
        let shorter = Source {
            file: source.file.clone(),
            text: file_of(
                taken_s,
                &format!("discs collisions --n {n} --restitution {e} --duration {taken}"),
            )?,
        };
        let row = run_here(&shorter, &rrd, e, rapier)?;
        if row.steps != row.rapier.steps {
            anyhow::bail!(
                "--rapier-limit: the harness took {} steps and this side {} over the same {taken} s",
                row.rapier.steps,
                row.steps
            );
        }
        Ok(row)
    });
    let _ = std::fs::remove_file(&path);
    fastest
}

/// The fastest of `repeats` (at least one) calls of `run`, each side's wall time apart: the
/// first error, or an error when two of this side's runs end in different states.
fn fastest_of(repeats: usize, mut run: impl FnMut() -> anyhow::Result<Row>) -> anyhow::Result<Row> {
    let mut best = run()?;
    for _ in 1..repeats {
        let row = run()?;
        if row.final_drift.to_bits() != best.final_drift.to_bits() || row.asleep != best.asleep {
            anyhow::bail!(
                "--vs-rapier: two runs of the same {} discs here ended apart (drift {:e} against {:e})",
                row.n,
                row.final_drift,
                best.final_drift
            );
        }
        if row.rapier.wall_s < best.rapier.wall_s {
            best.rapier = row.rapier;
        }
        best.wall_s = best.wall_s.min(row.wall_s);
    }
    Ok(best)
}

/// One run of the harness `bin` on the scene file at `path`, which lists `n` discs, stopped
/// after `limit_s` seconds of its wall time if given.
fn run_harness(
    bin: &Path,
    path: &Path,
    n: usize,
    limit_s: Option<f64>,
) -> anyhow::Result<RapierRun> {
    let out = std::process::Command::new(bin)
        .arg(path)
        .args(limit_s.map(|s| s.to_string()))
        .output()
        .map_err(|err| anyhow::anyhow!("--vs-rapier: cannot run '{}': {err}", bin.display()))?;
    if !out.status.success() {
        anyhow::bail!(
            "--vs-rapier: '{}' failed ({}): {}",
            bin.display(),
            out.status,
            String::from_utf8_lossy(&out.stderr).trim()
        );
    }
    let run = parse_harness(&String::from_utf8_lossy(&out.stdout))?;
    if run.n != n {
        anyhow::bail!(
            "--vs-rapier: the harness ran {} discs, not the {n} of its scene file",
            run.n
        );
    }
    Ok(run)
}

/// One run here of the scene file `source`, as `discs run FILE` does, recorded to `rrd`
/// (removed after), beside the harness's run `rapier`.
fn run_here(source: &Source, rrd: &Path, e: f64, rapier: RapierRun) -> anyhow::Result<Row> {
    let mut scene = source.scene("pile")?;
    let started = Instant::now();
    let summary = record::save_scene(&mut scene, rrd);
    let wall_s = started.elapsed().as_secs_f64();
    let _ = std::fs::remove_file(rrd);
    let summary = summary?.remove(0);
    let world = &scene.runs[0].world;
    let m0 = summary.initial_energy.mechanical_j();
    Ok(Row {
        n: world.discs.len(),
        restitution: e,
        steps: summary.steps,
        simulated_s: summary.steps as f64 * scene.params.dt_s,
        rapier,
        wall_s,
        mechanical_change: (summary.final_energy.mechanical_j() - m0)
            / m0.abs().max(f64::MIN_POSITIVE),
        final_drift: summary.final_drift,
        correction: super::correction_share(world, &summary),
        asleep: world.discs.sleeping(),
    })
}

/// The side-by-side table of piles run over their first `duration_s` seconds, Markdown, with
/// rapier's whole run extrapolated: its wall time times the whole run's length over the
/// seconds it simulated, as if every later second cost what the first ones did. A row whose
/// harness stopped at its wall limit covers only the steps it took, on both sides, and says so.
#[must_use]
pub fn first_seconds_table(rows: &[Row], duration_s: f64) -> String {
    let whole_s = whole_run_s();
    let mut t = Table::new(&[
        "e",
        "N",
        "simulated (s)",
        "steps",
        "rapier: wall time (s)",
        "rapier: disc-steps/s",
        "rapier: peak memory (MiB)",
        "discs: wall time (s)",
        "discs: disc-steps/s",
        "discs: drift (its error)",
        "discs against rapier",
        &format!("rapier: whole {whole_s} s, extrapolated (s)"),
    ]);
    for r in rows {
        let disc_steps = r.n as f64 * r.steps as f64;
        // Stopped short of `duration_s` by more than round-off of the steps' sum.
        let stopped = r.simulated_s < duration_s * (1.0 - 1e-9);
        let rapier_wall = if stopped {
            format!(
                "{:.2}, stopped at its wall limit short of {duration_s} s",
                r.rapier.wall_s
            )
        } else {
            format!("{:.2}", r.rapier.wall_s)
        };
        t.push(vec![
            r.restitution.to_string(),
            r.n.to_string(),
            crate::table::plain(r.simulated_s, 6),
            r.steps.to_string(),
            rapier_wall,
            format!("{:.2e}", disc_steps / r.rapier.wall_s),
            r.rapier
                .peak_mib
                .map_or_else(|| "not reported".to_owned(), |m| format!("{m:.0}")),
            format!("{:.2}", r.wall_s),
            format!("{:.2e}", disc_steps / r.wall_s),
            format!("{:+.1e}", r.final_drift),
            format!("{:.1}×", r.rapier.wall_s / r.wall_s),
            format!(
                "about {:.0}, extrapolated",
                r.rapier.wall_s * whole_s / r.simulated_s
            ),
        ]);
    }
    t.markdown()
}

/// The side-by-side table, Markdown.
#[must_use]
pub fn table(rows: &[Row]) -> String {
    let mut t = Table::new(&[
        "e",
        "N",
        "steps",
        "rapier: wall time (s)",
        "rapier: disc-steps/s",
        "rapier: asleep at the end",
        "rapier: E_kin + E_pot change",
        "discs: wall time (s)",
        "discs: disc-steps/s",
        "discs: asleep at the end",
        "discs: E_kin + E_pot change",
        "discs: drift (its error)",
        "discs: of it, pushes",
        "discs against rapier",
    ]);
    for r in rows {
        let disc_steps = r.n as f64 * r.steps as f64;
        t.push(vec![
            r.restitution.to_string(),
            r.n.to_string(),
            r.steps.to_string(),
            format!("{:.2}", r.rapier.wall_s),
            format!("{:.2e}", disc_steps / r.rapier.wall_s),
            r.rapier.asleep.to_string(),
            format!("{:+.3e}", r.rapier.mechanical_change),
            format!("{:.2}", r.wall_s),
            format!("{:.2e}", disc_steps / r.wall_s),
            r.asleep.to_string(),
            format!("{:+.3e}", r.mechanical_change),
            format!("{:+.1e}", r.final_drift),
            format!("{:+.1e}", r.correction),
            format!("{:.1}×", r.rapier.wall_s / r.wall_s),
        ]);
    }
    t.markdown()
}

#[cfg(test)]
mod tests {
    //! The harness's line is read field by field, and a line without its numbers is an error
    //! that names the flag, not a zero; each side keeps its fastest run.
    use super::*;

    #[test]
    fn the_harness_line_is_read_and_a_broken_one_is_refused() {
        let out = "rapier2d-f64 0.36: 2 discs\ndiscs-vs-rapier n=2 steps=10 wall_s=1.5 asleep=2 start_j=-4 end_j=-5\n";
        let run = parse_harness(out).expect("a whole line parses");
        assert_eq!(run.wall_s, 1.5);
        assert_eq!(run.asleep, 2);
        assert_eq!(run.mechanical_change, -0.25, "(-5 - -4) / |-4|");
        assert_eq!(run.summary, "rapier2d-f64 0.36: 2 discs");
        assert_eq!(run.steps, 10, "the steps it took");
        assert_eq!(run.peak_mib, None, "no peak memory reported");
        let with_memory = |peak: &str| {
            parse_harness(&format!(
                "discs-vs-rapier n=2 steps=4 wall_s=1 asleep=0 start_j=1 end_j=1 peak_mib={peak}"
            ))
            .expect("a whole line parses")
            .peak_mib
        };
        assert_eq!(with_memory("12.5"), Some(12.5));
        assert_eq!(with_memory("NaN"), None, "a system that does not say");
        let broken = parse_harness("discs-vs-rapier n=2 wall_s=x asleep=2 start_j=1 end_j=1")
            .expect_err("wall_s is not a number");
        assert!(
            broken.to_string().starts_with("--vs-rapier:"),
            "names the flag: {broken}"
        );
        assert!(parse_harness("nothing here").is_err());
    }

    fn row(rapier_s: f64, here_s: f64, drift: f64) -> Row {
        Row {
            n: 2,
            restitution: 0.5,
            steps: 10,
            simulated_s: 0.01,
            rapier: RapierRun {
                summary: format!("{rapier_s}"),
                n: 2,
                steps: 10,
                wall_s: rapier_s,
                asleep: 2,
                mechanical_change: -0.5,
                peak_mib: None,
            },
            wall_s: here_s,
            mechanical_change: -0.5,
            final_drift: drift,
            correction: 0.0,
            asleep: 2,
        }
    }

    #[test]
    fn each_side_keeps_its_fastest_run_and_this_side_must_repeat_itself() {
        let mut runs = vec![
            row(3.0, 1.0, 1e-15),
            row(2.0, 1.5, 1e-15),
            row(4.0, 0.5, 1e-15),
        ]
        .into_iter();
        let best = fastest_of(3, || Ok(runs.next().expect("three runs"))).expect("all agree");
        assert_eq!(best.rapier.wall_s, 2.0, "rapier's fastest");
        assert_eq!(best.rapier.summary, "2", "with its own line");
        assert_eq!(best.wall_s, 0.5, "this side's fastest, from another repeat");
        let mut apart = vec![row(3.0, 1.0, 1e-15), row(3.0, 1.0, 2e-15)].into_iter();
        let err = fastest_of(2, || Ok(apart.next().expect("two runs"))).expect_err("drifts differ");
        assert!(err.to_string().contains("ended apart"), "{err}");
    }
}
