//! The lecture's task 2: N discs with random initial conditions, masses, sizes and colours. This is the `discs` scene from the table, with its
//! defaults; change `params` to explore.
//!
//! Run with `cargo run --release --example task2_random_discs`, then `rerun task2_random_discs.rrd`.

fn main() -> anyhow::Result<()> {
    let entry = discs::scenes::find("discs").expect("discs is in the scene table");
    let params = (entry.defaults)();
    let mut scene = entry.build(params)?;
    let summaries = discs::record::save_scene(&mut scene, "task2_random_discs.rrd".as_ref())?;
    for (run, s) in scene.runs.iter().zip(&summaries) {
        println!(
            "{}: {} discs, {} steps, energy drift {:+.2e}",
            run.label,
            run.world.discs.len(),
            s.steps,
            s.final_drift
        );
    }
    println!("saved task2_random_discs.rrd");
    Ok(())
}
