//! The lecture's task 4: discs colliding with each other (and the walls) under gravity. This is the `collisions` scene from the table, with one
//! parameter changed to show what the task is about.
//!
//! Run with `cargo run --release --example task4_collisions`, then `rerun task4_collisions.rrd`.

fn main() -> anyhow::Result<()> {
    let entry = discs::scenes::find("collisions").expect("collisions is in the scene table");
    let mut params = (entry.defaults)();
    params.restitution = 0.8; // a little energy lost at every impact, counted as dissipated
    let mut scene = entry.build(params)?;
    let summaries = discs::record::save_scene(&mut scene, "task4_collisions.rrd".as_ref())?;
    println!("{}", scene.report(&summaries));
    println!("saved task4_collisions.rrd");
    Ok(())
}
