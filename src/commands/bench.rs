//! `discs bench`: speed, time split and memory of `gas` at growing N; `--long-runs`: memory
//! through long recorded runs.

use discs::bench::{self, doc};
use discs::law::CollapseModel;
use std::fmt::Write as _;
use std::path::Path;

/// `a,b,c` of a list of numbers, as a flag takes it.
fn list<T: ToString>(items: &[T]) -> String {
    items
        .iter()
        .map(ToString::to_string)
        .collect::<Vec<_>>()
        .join(",")
}

/// For each of `restitutions`, the row of the most discs among `rows`, whose restitution and
/// disc count `key` gives: the row a part's headline quotes.
fn largest_per_restitution<'a, R>(
    rows: &'a [R],
    restitutions: &[f64],
    key: impl Fn(&R) -> (f64, usize),
) -> Vec<&'a R> {
    restitutions
        .iter()
        .filter_map(|&e| {
            rows.iter()
                .filter(|r| key(r).0 == e)
                .max_by_key(|r| key(r).1)
        })
        .collect()
}

/// Where a part's headline rows say they come from.
const BY: &str = "docs/performance.md";

/// Print `section`, and write it as `part`'s section of `out/performance.md` when asked.
fn report(out: Option<&Path>, part: doc::Part, section: &str) -> anyhow::Result<()> {
    if let Some(dir) = out {
        std::fs::create_dir_all(dir)
            .map_err(|e| anyhow::anyhow!("--out: cannot create folder '{}': {e}", dir.display()))?;
        doc::write(dir, part, section)?;
        say!(
            "wrote its section of {}",
            dir.join("performance.md").display()
        );
    }
    Ok(())
}

/// The speed table for both layouts at `sizes`, then the cost of logging.
///
/// # Errors
/// When a scene cannot be built, a run blows up or a file cannot be written.
pub fn bench(sizes: &[usize], out: Option<&Path>) -> anyhow::Result<()> {
    let command = format!("discs bench --sizes {}", list(sizes));
    let mut section = doc::measured_by(&command);
    let mut headline = Vec::new();
    let mut smooth: Vec<bench::Row> = Vec::new();
    for layout in bench::Layout::ALL {
        let mut rows = Vec::new();
        for &n in sizes {
            let row = bench::measure(n, layout)?;
            tell!("N = {n}: {:.2e} disc-steps/s", row.disc_steps_per_s);
            rows.push(row);
        }
        let table = bench::table(&rows);
        say!("`gas`, {}:\n\n{table}", layout.title());
        let _ = write!(section, "`gas`, {}:\n\n{table}\n", layout.title());
        let threads = rayon::current_num_threads();
        match layout {
            bench::Layout::Rough => {
                // What friction costs: each size's time per disc-step against the smooth gas's,
                // each the fastest of its six runs (one thread or all), since noise only ever
                // slows a run down.
                let fastest =
                    |r: &bench::Row| r.disc_steps_per_s.max(r.one_thread_disc_steps_per_s);
                let cost = |r: &bench::Row, s: &bench::Row| fastest(s) / fastest(r);
                let ratios: Vec<String> = rows
                    .iter()
                    .zip(&smooth)
                    .map(|(r, s)| format!("{:.2}× at N = {}", cost(r, s), r.n))
                    .collect();
                let line = format!(
                    "The rough gas against the smooth one, time per disc-step, each the fastest of its six runs: {}.",
                    ratios.join(", ")
                );
                say!("{line}");
                let _ = write!(section, "{line}\n\n");
                if let Some((r, s)) = rows.iter().zip(&smooth).rev().find(|(r, _)| r.n <= 100_000) {
                    headline.push(discs::table::row(&[
                        format!(
                            "`discs gas --n {} {}` against `discs gas --n {}`, logging off",
                            r.n,
                            bench::ROUGH_FLAGS,
                            r.n
                        ),
                        format!("{:.2}× the time per disc-step", cost(r, s)),
                        format!("`{command}`, {BY}"),
                    ]));
                }
            }
            bench::Layout::SameBox => {
                smooth.clone_from(&rows);
                let r = rows
                    .iter()
                    .rev()
                    .find(|r| r.n <= 100_000)
                    .unwrap_or(&rows[0]);
                headline.push(discs::table::row(&[
                    format!("`discs gas --n {}`, logging off, {threads} threads", r.n),
                    format!("{:.2e} disc-steps/s", r.disc_steps_per_s),
                    format!("`{command}`, {BY}"),
                ]));
            }
            bench::Layout::SameDensity => {
                let ns: Vec<f64> = rows.iter().map(|r| 1e9 / r.disc_steps_per_s).collect();
                let (lo, hi) = ns
                    .iter()
                    .fold((f64::MAX, 0.0_f64), |(lo, hi), &t| (lo.min(t), hi.max(t)));
                headline.push(discs::table::row(&[
                    format!(
                        "time per disc-step of the same gas from N = {} to {}",
                        rows[0].n,
                        rows[rows.len() - 1].n
                    ),
                    format!("{lo:.0} to {hi:.0} ns"),
                    format!("`{command}`, {BY}"),
                ]));
            }
        }
    }
    let n = 100_000.min(*sizes.iter().max().unwrap_or(&100_000));
    let (slowdown, bytes) = bench::logging_cost(n, 200, &std::env::temp_dir())?;
    let logging = format!("Logging `gas` at N = {n} every 10 steps: {slowdown:.2}× the unlogged time, {bytes:.1} bytes of .rrd per disc per logged frame.");
    say!("{logging}");
    let _ = write!(
        section,
        "{logging}\n\nIn short:\n\n{}",
        discs::gendoc::headline(&headline)
    );
    report(out, doc::Part::Gas, &section)
}

/// The `collisions` scene's whole default run at each of `sizes`, for each of
/// `restitutions`.
///
/// # Errors
/// When a scene cannot be built or a run blows up.
pub fn pile(
    sizes: &[usize],
    restitutions: &[f64],
    models: &[CollapseModel],
    out: Option<&Path>,
) -> anyhow::Result<()> {
    let mut rows = Vec::new();
    for &model in models {
        for &e in restitutions {
            for &n in sizes {
                let row = bench::measure_pile(n, e, model)?;
                tell!(
                    "model {}, e = {e}, N = {n}: {:.2e} disc-steps/s",
                    model.name(),
                    row.disc_steps_per_s
                );
                rows.push(row);
            }
        }
    }
    let table = bench::pile_table(&rows);
    say!(
        "`collisions` (gravity 9.81 m/s², Verlet, dt 1 ms), its whole default 10 s; with e < 1 the pile settles and its discs sleep:\n\n{table}"
    );
    let command = format!(
        "discs bench --pile --sizes {} --restitution {}{}",
        list(sizes),
        list(restitutions),
        model_flag(models)
    );
    let mut headline = Vec::new();
    for r in largest_per_restitution(&rows, restitutions, |r| (r.restitution, r.n)) {
        let e = r.restitution;
        let rest = if e < 1.0 {
            format!(
                " ({:.2e} in its second half)",
                r.second_half_disc_steps_per_s
            )
        } else {
            String::new()
        };
        headline.push(discs::table::row(&[
            format!(
                "`discs collisions --restitution {e} --n {}`, its whole 10 s, logging off",
                r.n
            ),
            format!(
                "{:.2e} disc-steps/s{rest}, drift {:+.1e}, pushes {:+.1e}, {:.1}% asleep",
                r.disc_steps_per_s,
                r.final_drift,
                r.correction,
                100.0 * r.asleep
            ),
            format!("`{command}`, {BY}"),
        ]));
    }
    let section = format!(
        "{}{table}\nIn short:\n\n{}",
        doc::measured_by(&command),
        discs::gendoc::headline(&headline)
    );
    report(out, doc::Part::Pile, &section)
}

/// The settled `collisions` pile at each of `sizes`, `restitutions` and `seeds`: what a model
/// of its collapse must keep ([`bench::fidelity`]).
///
/// # Errors
/// When a scene cannot be built, a run blows up or a file cannot be written.
pub fn fidelity(
    sizes: &[usize],
    restitutions: &[f64],
    seeds: &[u64],
    models: &[CollapseModel],
    out: Option<&Path>,
) -> anyhow::Result<()> {
    let mut rows = Vec::new();
    for &model in models {
        for &n in sizes {
            for &e in restitutions {
                for &seed in seeds {
                    let row = bench::fidelity::measure(n, e, seed, model)?;
                    tell!(
                        "model {}, N = {n}, e = {e}, seed {seed}: centre of mass at {:.4} m",
                        model.name(),
                        row.com_height_m
                    );
                    rows.push(row);
                }
            }
        }
    }
    let mut table = bench::fidelity::table(&rows);
    if let Some(comparison) = bench::fidelity::comparison(&rows) {
        table = format!("{table}\n{comparison}");
    }
    say!("{table}");
    if let Some(dir) = out {
        let command = format!(
            "discs bench --fidelity --sizes {} --restitution {} --seeds {}{}",
            list(sizes),
            list(restitutions),
            list(seeds),
            model_flag(models)
        );
        let path = dir.join("physics.md");
        let text = std::fs::read_to_string(&path)
            .map_err(|e| anyhow::anyhow!("--out: cannot read '{}': {e}", path.display()))?;
        let content = format!("Written by `{command}`.\n\n{table}");
        let text = discs::gendoc::with_block(&text, bench::fidelity::BLOCK, &content).ok_or_else(
            || {
                anyhow::anyhow!(
                    "--out: '{}' has no {} block to write into",
                    path.display(),
                    bench::fidelity::BLOCK
                )
            },
        )?;
        std::fs::write(&path, text)
            .map_err(|e| anyhow::anyhow!("--out: cannot write '{}': {e}", path.display()))?;
        say!("wrote its block of {}", path.display());
    }
    Ok(())
}

/// The `collisions` pile at each of `sizes` and `restitutions`, run in the rapier harness
/// `bin` and here on the same discs, side by side: over the whole run, or with
/// `span.duration_s` over its first seconds only (as far as the harness gets within
/// `span.rapier_limit_s`), into a section of its own.
///
/// # Errors
/// When a scene cannot be built, a file cannot be written, the harness fails or a run blows
/// up.
pub fn vs_rapier(
    bin: &Path,
    (sizes, restitutions): (&[usize], &[f64]),
    span: bench::rapier::Span,
    out: Option<&Path>,
) -> anyhow::Result<()> {
    let duration_s = span.duration_s;
    let folder = std::env::temp_dir();
    let mut cleanup = Vec::new();
    for &e in restitutions {
        for &n in sizes {
            cleanup.extend(bench::rapier::files(n, e, &folder));
        }
    }
    discs::interrupt::exit_on_signal(cleanup);
    // A run of the first seconds is for piles whose runs take minutes, over which the noise
    // of a shared machine averages out: each side runs once.
    let repeats = if duration_s.is_some() {
        1
    } else {
        bench::REPEATS
    };
    let mut rows = Vec::new();
    for &e in restitutions {
        for &n in sizes {
            let row = bench::rapier::measure((n, e), span, (bin, &folder), repeats)?;
            tell!("{}", row.rapier.summary);
            tell!(
                "discs: {n} discs, {} steps in {:.2} s, drift {:+.3e}, {} of {n} asleep at the end",
                row.steps,
                row.wall_s,
                row.final_drift,
                row.asleep
            );
            rows.push(row);
        }
    }
    let mut command = format!(
        "discs bench --vs-rapier {} --sizes {} --restitution {}",
        bin.display(),
        list(sizes),
        list(restitutions)
    );
    if let Some(s) = duration_s {
        let table = bench::rapier::first_seconds_table(&rows, s);
        say!("{table}");
        command.push_str(&format!(" --duration {s}"));
        if let Some(limit_s) = span.rapier_limit_s {
            command.push_str(&format!(" --rapier-limit {limit_s}"));
        }
        let section = format!("{}{table}", doc::measured_by(&command));
        return report(out, doc::Part::VsRapierFirst, &section);
    }
    let table = bench::rapier::table(&rows);
    say!("{table}");
    let mut headline = Vec::new();
    for r in largest_per_restitution(&rows, restitutions, |r| (r.restitution, r.n)) {
        headline.push(discs::table::row(&[
    format!("`discs collisions --restitution {} --n {}` beside rapier2d-f64 on the same discs, logging on", r.restitution, r.n),
    format!("{:.1}× rapier's speed; E_kin + E_pot {:+.1}% here, at a drift of {:+.1e}, and {:+.1}% in rapier", r.rapier.wall_s / r.wall_s, 100.0 * r.mechanical_change, r.final_drift, 100.0 * r.rapier.mechanical_change),
    format!("`{command}`, {BY}"),
]));
    }
    let section = format!(
        "{}{table}\nIn short:\n\n{}",
        doc::measured_by(&command),
        discs::gendoc::headline(&headline)
    );
    report(out, doc::Part::VsRapier, &section)
}

/// Memory through one logged 10⁷-step run of `bounce`, then the peak of recording `gas` at
/// 10⁶ discs.
///
/// # Errors
/// When a file cannot be written or a run fails.
pub fn long_runs(out: Option<&Path>) -> anyhow::Result<()> {
    let folder = std::env::temp_dir();
    let log_every = 100;
    let at = [
        10_000, 100_000, 200_000, 500_000, 1_000_000, 2_000_000, 5_000_000, 10_000_000,
    ];
    let (samples, bytes) = bench::long_run(&at, log_every, &folder)?;
    let mut section = format!(
        "{}One `bounce` run of {} steps, logged every {log_every} steps ({:.1} MB of .rrd):\n\n",
        doc::measured_by("discs bench --long-runs"),
        at[at.len() - 1],
        bytes as f64 / 1e6
    );
    let mut table = discs::table::Table::new(&[
        "steps so far",
        "logged frames",
        "wall time (s)",
        "resident memory (MiB)",
        "peak so far (MiB)",
    ]);
    for s in &samples {
        table.push(vec![
            s.step.to_string(),
            (s.step / log_every + 1).to_string(),
            format!("{:.1}", s.wall_s),
            format!("{:.0}", s.resident_mib),
            format!("{:.0}", s.peak_mib),
        ]);
    }
    section.push_str(&table.markdown());
    let (n, steps, every) = (1_000_000, 100, 10);
    let large = bench::large_scene_peak(n, steps, every, &folder)?;
    let _ = writeln!(
        section,
        "\n`gas` at N = {n}, {steps} steps logged every {every}: peak memory {:.0} MiB, {:.1} MB of .rrd. Of it, the run's exact checkpoint at its end holds {:.1} MB before the recording's compression, {:.0} bytes per disc.\n",
        large.peak_mib,
        large.rrd_bytes as f64 / 1e6,
        large.checkpoint_bytes as f64 / 1e6,
        large.checkpoint_bytes as f64 / n as f64
    );
    say!("{section}");
    let mut headline = Vec::new();
    if let (Some(first), Some(last)) = (samples.first(), samples.last()) {
        headline.push(discs::table::row(&[
            format!(
                "resident memory of one logged `bounce` run, {} to {} steps",
                first.step, last.step
            ),
            format!(
                "{:.0} to {:.0} MiB ({:.1} MB of .rrd)",
                first.resident_mib,
                last.resident_mib,
                bytes as f64 / 1e6
            ),
            format!("`discs bench --long-runs`, {BY}"),
        ]));
    }
    let _ = write!(
        section,
        "In short:\n\n{}",
        discs::gendoc::headline(&headline)
    );
    report(out, doc::Part::LongRuns, &section)
}

/// The `--model` flag that asks for `models`, with its leading space; empty for the
/// default model alone.
fn model_flag(models: &[CollapseModel]) -> String {
    if models == [CollapseModel::default()] {
        return String::new();
    }
    let names: Vec<String> = models.iter().map(CollapseModel::name).collect();
    format!(" --model {}", names.join(","))
}
