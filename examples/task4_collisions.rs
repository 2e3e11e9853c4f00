//! The lecture's task 4: discs colliding with each other (and the walls) under gravity. This is the `collisions` scene from the table, with its
//! defaults; change `params` to explore.
//!
//! Run with `cargo run --release --example task4_collisions`, then `rerun task4_collisions.rrd`.

fn main() -> anyhow::Result<()> {
    let entry = discs::scenes::find("collisions").expect("collisions is in the scene table");
    let params = (entry.defaults)();
    let mut scene = entry.build(params)?;
    let summaries = discs::record::save_scene(&mut scene, "task4_collisions.rrd".as_ref())?;
    for (run, s) in scene.runs.iter().zip(&summaries) {
        println!(
            "{}: {} discs, {} steps, energy drift {:+.2e}",
            run.label,
            run.world.discs.len(),
            s.steps,
            s.final_drift
        );
    }
    println!("saved task4_collisions.rrd");
    Ok(())
}
