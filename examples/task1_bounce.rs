//! The lecture's task 1: one disc moving in both directions bounces off the walls without ever sticking out past them. This is the `bounce` scene from the table, with its
//! defaults; change `params` to explore.
//!
//! Run with `cargo run --release --example task1_bounce`, then `rerun task1_bounce.rrd`.

fn main() -> anyhow::Result<()> {
    let entry = discs::scenes::find("bounce").expect("bounce is in the scene table");
    let params = (entry.defaults)();
    let mut scene = entry.build(params)?;
    let summaries = discs::record::save_scene(&mut scene, "task1_bounce.rrd".as_ref())?;
    for (run, s) in scene.runs.iter().zip(&summaries) {
        println!(
            "{}: {} discs, {} steps, energy drift {:+.2e}",
            run.label,
            run.world.discs.len(),
            s.steps,
            s.final_drift
        );
    }
    println!("saved task1_bounce.rrd");
    Ok(())
}
