//! The lecture's task 5: a pull toward the box centre that falls off with the inverse square of the distance. This is the `orbit` scene from the table, with one
//! parameter changed to show what the task is about.
//!
//! Run with `cargo run --release --example task5_orbit`, then `rerun task5_orbit.rrd`.

fn main() -> anyhow::Result<()> {
    let entry = discs::scenes::find("orbit").expect("orbit is in the scene table");
    let mut params = (entry.defaults)();
    params.central_strength_m3_s2 = 80.0; // k in m³/s²: a circular orbit of radius r has speed √(k/r)
    let mut scene = entry.build(params)?;
    let summaries = discs::record::save_scene(&mut scene, "task5_orbit.rrd".as_ref())?;
    println!("{}", scene.report(&summaries));
    println!("saved task5_orbit.rrd");
    Ok(())
}
