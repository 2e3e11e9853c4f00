//! The lecture's task 2: N discs with random initial conditions, masses, sizes and colours. This is the `discs` scene from the table, with one
//! parameter changed to show what the task is about.
//!
//! Run with `cargo run --release --example task2_random_discs`, then `rerun task2_random_discs.rrd`.

fn main() -> anyhow::Result<()> {
    let entry = discs::scenes::find("discs").expect("discs is in the scene table");
    let mut params = (entry.defaults)();
    params.n_discs = 150;
    params.seed = 7; // the same seed always gives the same discs
    let mut scene = entry.build(params)?;
    let summaries = discs::record::save_scene(&mut scene, "task2_random_discs.rrd".as_ref())?;
    println!("{}", scene.report(&summaries));
    println!("saved task2_random_discs.rrd");
    Ok(())
}
