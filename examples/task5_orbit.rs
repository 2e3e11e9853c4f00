//! The lecture's task 5: a pull toward the box centre that falls off with the inverse square of the distance. This is the `orbit` scene from the table, with its
//! defaults; change `params` to explore.
//!
//! Run with `cargo run --release --example task5_orbit`, then `rerun task5_orbit.rrd`.

fn main() -> anyhow::Result<()> {
    let entry = discs::scenes::find("orbit").expect("orbit is in the scene table");
    let params = (entry.defaults)();
    let mut scene = entry.build(params)?;
    let summaries = discs::record::save_scene(&mut scene, "task5_orbit.rrd".as_ref())?;
    for (run, s) in scene.runs.iter().zip(&summaries) {
        println!(
            "{}: {} discs, {} steps, energy drift {:+.2e}",
            run.label,
            run.world.discs.len(),
            s.steps,
            s.final_drift
        );
    }
    println!("saved task5_orbit.rrd");
    Ok(())
}
