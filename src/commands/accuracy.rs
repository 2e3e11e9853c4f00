//! `discs accuracy`: the accuracy lab, written as tables, CSV, PNGs, a recording and its guide,
//! `accuracy.md`.

use super::failure::Failure;
use discs::error::InputError;
use discs::integrators::Integrator;
use discs::lab::{self, render};
use discs::output::{Destination, Output};
use std::path::Path;
use std::time::Instant;

/// Run the lab for `integrators` and write its outputs into `out`, creating the folder if it
/// does not exist yet. The folder is checked to be writable before the lab's work starts.
///
/// # Errors
/// [`Failure::Input`] when the folder cannot be created or written; [`Failure::Run`] when an
/// output cannot be written.
pub fn accuracy(out: &Path, integrators: &[Integrator]) -> Result<(), Failure> {
    std::fs::create_dir_all(out).map_err(|e| {
        InputError::new(
            "--out",
            format!("cannot create folder '{}': {e}", out.display()),
        )
    })?;
    let rrd = Output::prepare(&Destination::File(out.join("accuracy.rrd")))?;
    // The lab has no step boundary to stop at: a signal ends it at once, without its files.
    discs::interrupt::exit_on_signal(
        rrd.temporary_file()
            .map(Path::to_path_buf)
            .into_iter()
            .collect(),
    );
    let started = Instant::now();
    let report = lab::run(integrators);
    let tables = lab::doc::tables(&report);
    for (_, table) in &tables {
        say!("{}", table.markdown());
    }
    let write = |name: &str, text: String| -> anyhow::Result<()> {
        std::fs::write(out.join(name), text)
            .map_err(|e| anyhow::anyhow!("cannot write {}: {e}", out.join(name).display()))
    };
    write("accuracy.csv", render::samples_csv(&report))?;
    for (name, table) in &tables {
        write(name, table.csv())?;
    }
    write("energy_growth.csv", render::growth_csv(&report))?;
    write("accuracy.md", lab::doc::markdown(&report))?;
    render::plot(&report, &out.join("accuracy.png"))?;
    render::plot_growth(&report, &out.join("energy_growth.png"))?;
    render::plot_eos(&report, &out.join("eos.png"))?;
    rrd.record(render::blueprint(), |rec| render::record(&report, &rec))?;
    say!(
        "wrote accuracy.csv, accuracy_table.csv, stability.csv, long_runs.csv, energy_growth.csv, energy_growth_table.csv, collisions.csv, eos.csv, accuracy.png, energy_growth.png, eos.png, accuracy.rrd and accuracy.md to {} in {:.1} s",
        out.display(),
        started.elapsed().as_secs_f64()
    );
    Ok(())
}
