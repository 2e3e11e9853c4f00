//! The lecture's task 3: Stokes drag F = -6πμRv for several viscosities, each approaching its terminal speed m·g/(6πμR). This is the `drag` scene from the table, with one
//! parameter changed to show what the task is about.
//!
//! Run with `cargo run --release --example task3_drag`, then `rerun task3_drag.rrd`.

fn main() -> anyhow::Result<()> {
    let entry = discs::scenes::find("drag").expect("drag is in the scene table");
    let mut params = (entry.defaults)();
    params.viscosities_pa_s = vec![0.2, 2.0, 20.0]; // Pa·s, one run and one lane each
    let mut scene = entry.build(params)?;
    let summaries = discs::record::save_scene(&mut scene, "task3_drag.rrd".as_ref())?;
    println!("{}", scene.report(&summaries));
    println!("saved task3_drag.rrd");
    Ok(())
}
