//! The lecture's task 1: one disc moving in both directions bounces off the walls without ever sticking out past them. This is the `bounce` scene from the table, with one
//! parameter changed to show what the task is about.
//!
//! Run with `cargo run --release --example task1_bounce`, then `rerun task1_bounce.rrd`.

fn main() -> anyhow::Result<()> {
    let entry = discs::scenes::find("bounce").expect("bounce is in the scene table");
    let mut params = (entry.defaults)();
    params.speed_m_s = 6.0; // m/s, launched at 37°
    let mut scene = entry.build(params)?;
    let summaries = discs::record::save_scene(&mut scene, "task1_bounce.rrd".as_ref())?;
    println!("{}", scene.report(&summaries));
    println!("saved task1_bounce.rrd");
    Ok(())
}
