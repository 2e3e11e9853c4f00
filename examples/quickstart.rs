//! The library in a dozen lines: take the lecture's task 3 (`drag`) from the scene table,
//! change its viscosities, run it through the one simulation loop and record it.
//!
//! Run with `cargo run --release --example quickstart`, then open the file with
//! `rerun quickstart.rrd`.

fn main() -> anyhow::Result<()> {
    let entry = discs::scenes::find("drag").expect("drag is in the scene table");
    let mut params = (entry.defaults)();
    params.viscosities_pa_s = vec![0.5, 5.0];
    let mut scene = entry.build(params)?;
    let summaries = discs::record::save_scene(&mut scene, "quickstart.rrd".as_ref())?;
    for (run, summary) in scene.runs.iter().zip(&summaries) {
        let terminal = run.world.terminal_speed_m_s().unwrap_or(f64::NAN);
        println!(
            "{}: mean speed {:.3} m/s (terminal {terminal:.3} m/s), drift {:+.2e}",
            run.label,
            run.world.mean_speed_m_s(),
            summary.final_drift
        );
    }
    println!("saved quickstart.rrd");
    Ok(())
}
