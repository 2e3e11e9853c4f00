//! The lecture's task 3: Stokes drag F = -6πμRv for several viscosities, each approaching its terminal speed. This is the `drag` scene from the table, with its
//! defaults; change `params` to explore.
//!
//! Run with `cargo run --release --example task3_drag`, then `rerun task3_drag.rrd`.

fn main() -> anyhow::Result<()> {
    let entry = discs::scenes::find("drag").expect("drag is in the scene table");
    let params = (entry.defaults)();
    let mut scene = entry.build(params)?;
    let summaries = discs::record::save_scene(&mut scene, "task3_drag.rrd".as_ref())?;
    for (run, s) in scene.runs.iter().zip(&summaries) {
        println!(
            "{}: {} discs, {} steps, energy drift {:+.2e}",
            run.label,
            run.world.discs.len(),
            s.steps,
            s.final_drift
        );
    }
    println!("saved task3_drag.rrd");
    Ok(())
}
