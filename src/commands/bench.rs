//! `discs bench`: speed, time split and memory of `gas` at growing N; `--long-runs`: memory
//! through long recorded runs.

use discs::bench;

/// The speed table for both layouts at `sizes`, then the cost of logging.
///
/// # Errors
/// When a scene cannot be built, a run blows up or a file cannot be written.
pub fn bench(sizes: &[usize]) -> anyhow::Result<()> {
    for layout in bench::Layout::ALL {
        let mut rows = Vec::new();
        for &n in sizes {
            let row = bench::measure(n, layout)?;
            tell!("N = {n}: {:.2e} disc-steps/s", row.disc_steps_per_s);
            rows.push(row);
        }
        say!("`gas`, {}:\n\n{}", layout.title(), bench::table(&rows));
    }
    let n = 100_000.min(*sizes.iter().max().unwrap_or(&100_000));
    let (slowdown, bytes) = bench::logging_cost(n, 200, &std::env::temp_dir())?;
    say!("logging gas at N = {n} every 10 steps: {slowdown:.2}× the unlogged time, {bytes:.1} bytes of .rrd per disc per logged frame");
    Ok(())
}

/// The `collisions` scene's whole default run at each of `sizes`, for each of
/// `restitutions`.
///
/// # Errors
/// When a scene cannot be built or a run blows up.
pub fn pile(sizes: &[usize], restitutions: &[f64]) -> anyhow::Result<()> {
    let mut rows = Vec::new();
    for &e in restitutions {
        for &n in sizes {
            let row = bench::measure_pile(n, e)?;
            tell!(
                "e = {e}, N = {n}: {:.2e} disc-steps/s",
                row.disc_steps_per_s
            );
            rows.push(row);
        }
    }
    say!(
        "`collisions` (gravity 9.81 m/s², Verlet, dt 1 ms), its whole default 10 s; with e < 1 the pile settles and its discs sleep:\n\n{}",
        bench::pile_table(&rows)
    );
    Ok(())
}

/// Memory through one logged 10⁷-step run of `bounce`, then the peak of recording `gas` at
/// 10⁶ discs.
///
/// # Errors
/// When a file cannot be written or a run fails.
pub fn long_runs() -> anyhow::Result<()> {
    let folder = std::env::temp_dir();
    let log_every = 100;
    let at = [
        10_000, 100_000, 200_000, 500_000, 1_000_000, 2_000_000, 5_000_000, 10_000_000,
    ];
    let (samples, bytes) = bench::long_run(&at, log_every, &folder)?;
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
    let (n, steps, every) = (1_000_000, 100, 10);
    let (peak, bytes) = bench::large_scene_peak(n, steps, every, &folder)?;
    say!(
        "\n`gas` at N = {n}, {steps} steps logged every {every}: peak memory {peak:.0} MiB, {:.1} MB of .rrd",
        bytes as f64 / 1e6
    );
    Ok(())
}
