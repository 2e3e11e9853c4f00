//! The lecture's bouncing ball, integrated exactly as the lecture writes it (explicit Euler:
//! `y = y + v·dt; v = v + g·dt`, dt = 0.01 s) next to velocity Verlet, from the same drop, in
//! one recording. Euler's energy grows at every bounce; Verlet's stays put.
//!
//! Run with `cargo run --release --example bouncing_ball`, then `rerun bouncing_ball.rrd`.

use discs::integrators::Integrator;

fn main() -> anyhow::Result<()> {
    let entry = discs::scenes::find("ball").expect("ball is in the scene table");
    let params = (entry.defaults)();
    let mut scene = discs::scenes::compare(
        entry,
        &params,
        &[Integrator::Euler, Integrator::Verlet],
        &[],
    )?;
    let summaries = discs::record::save_scene(&mut scene, "bouncing_ball.rrd".as_ref())?;
    for (run, s) in scene.runs.iter().zip(&summaries) {
        println!(
            "{}: energy drift after {} s: {:+.3e}",
            run.label,
            run.world.time_s(),
            s.final_drift
        );
    }
    println!("saved bouncing_ball.rrd");
    Ok(())
}
