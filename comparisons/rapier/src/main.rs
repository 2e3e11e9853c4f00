//! A discs scene file, run in rapier2d-f64 with its defaults (sleeping on), for the
//! side-by-side pile rows of `discs bench --vs-rapier`: the same discs, box, gravity, restitution,
//! step and duration, frictionless, with walls as fixed boxes. It prints the run's speed in
//! disc-steps per second, how many bodies sleep at the end, and E_kin + E_pot at the start
//! and the end (rapier keeps no ledger of what it dissipates, so with e < 1 the two differ by
//! the inelastic losses and whatever else the solver adds or takes). Given a second argument,
//! a wall time in seconds, it stops stepping once that much time has passed, and reports the
//! steps it took; it also reports its peak resident memory.
//!
//! `discs bench --vs-rapier target/release/discs-vs-rapier` writes the scenes, runs this on
//! each and the same file in discs, and writes the table. By hand, for one pile:
//!
//! ```text
//! discs collisions --restitution 0.5 --n 2000 --print-discs > pile.toml
//! cargo run --release --manifest-path comparisons/rapier/Cargo.toml -- pile.toml
//! discs run pile.toml --quiet --save pile.rrd
//! ```

use rapier2d_f64::prelude::*;
use serde::Deserialize;
use std::time::Instant;

#[derive(Deserialize)]
struct SceneFile {
    run: Run,
    #[serde(rename = "box")]
    walls: BoxTable,
    forces: Forces,
    disc: Vec<Disc>,
}

#[derive(Deserialize)]
struct Run {
    dt_s: f64,
    duration_s: f64,
}

#[derive(Deserialize)]
struct BoxTable {
    width_m: f64,
    height_m: f64,
    restitution: f64,
}

#[derive(Deserialize)]
struct Forces {
    gravity_m_s2: f64,
}

#[derive(Deserialize)]
struct Disc {
    position_m: [f64; 2],
    velocity_m_s: Option<[f64; 2]>,
    mass_kg: f64,
    radius_m: f64,
}

/// E_kin + E_pot of the discs, in joules, with the potential m·g·y.
fn energy_j(world: &PhysicsWorld, handles: &[RigidBodyHandle], g_m_s2: f64) -> f64 {
    handles
        .iter()
        .map(|&h| {
            let b = &world.bodies[h];
            let (m, v, y) = (b.mass(), b.linvel(), b.translation().y);
            0.5 * m * v.length_squared() + m * g_m_s2 * y
        })
        .sum()
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    const USAGE: &str = "usage: discs-vs-rapier SCENE.toml [WALL_LIMIT_S] (a scene file with [[disc]] entries; stop after WALL_LIMIT_S seconds of stepping, > 0)";
    let path = std::env::args().nth(1).ok_or(USAGE)?;
    let wall_limit_s = match std::env::args().nth(2) {
        None => f64::INFINITY,
        Some(text) => match text.parse::<f64>() {
            Ok(s) if s > 0.0 => s,
            _ => return Err(format!("WALL_LIMIT_S '{text}': {USAGE}").into()),
        },
    };
    let file: SceneFile = toml::from_str(&std::fs::read_to_string(&path)?)?;
    let e = file.walls.restitution;
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::new(0.0, -file.forces.gravity_m_s2);
    world.integration_parameters.dt = file.run.dt_s;
    let (w, h) = (file.walls.width_m, file.walls.height_m);
    // The walls: four fixed boxes, one box side thick, outside the box.
    let t = w.max(h);
    for (x, y, hx, hy) in [
        (0.5 * w, -0.5 * t, 0.5 * w + t, 0.5 * t),
        (0.5 * w, h + 0.5 * t, 0.5 * w + t, 0.5 * t),
        (-0.5 * t, 0.5 * h, 0.5 * t, 0.5 * h + t),
        (w + 0.5 * t, 0.5 * h, 0.5 * t, 0.5 * h + t),
    ] {
        world.insert_collider(
            ColliderBuilder::cuboid(hx, hy)
                .translation(Vector::new(x, y))
                .friction(0.0)
                .restitution(e),
            None,
        );
    }
    let handles: Vec<RigidBodyHandle> = file
        .disc
        .iter()
        .map(|d| {
            let [vx, vy] = d.velocity_m_s.unwrap_or([0.0, 0.0]);
            let body = RigidBodyBuilder::dynamic()
                .translation(Vector::new(d.position_m[0], d.position_m[1]))
                .linvel(Vector::new(vx, vy));
            let collider = ColliderBuilder::ball(d.radius_m)
                .mass(d.mass_kg)
                .friction(0.0)
                .restitution(e);
            world.insert(body, collider).0
        })
        .collect();
    let g = file.forces.gravity_m_s2;
    let steps = (file.run.duration_s / file.run.dt_s).round() as u64;
    let start_j = energy_j(&world, &handles, g);
    let started = Instant::now();
    let mut taken = 0_u64;
    while taken < steps && started.elapsed().as_secs_f64() < wall_limit_s {
        world.step();
        taken += 1;
    }
    let wall_s = started.elapsed().as_secs_f64();
    let end_j = energy_j(&world, &handles, g);
    let asleep = handles
        .iter()
        .filter(|&&h| world.bodies[h].is_sleeping())
        .count();
    let n = handles.len();
    let peak_mib = peak_resident_mib();
    let stopped = if taken < steps {
        format!(", stopped at the wall limit of {wall_limit_s} s after {taken} of {steps} steps")
    } else {
        String::new()
    };
    println!(
        "rapier2d-f64 0.36: {n} discs, {taken} steps in {wall_s:.2} s ({:.3e} disc-steps/s){stopped}, \
         {asleep} of {n} asleep at the end; E_kin + E_pot {start_j:.6e} J at the start, \
         {end_j:.6e} J at the end ({:+.3e} of it); peak memory {peak_mib:.0} MiB",
        n as f64 * taken as f64 / wall_s,
        (end_j - start_j) / start_j.abs()
    );
    // The same figures for `discs bench --vs-rapier`, which reads this line.
    println!(
        "discs-vs-rapier n={n} steps={taken} wall_s={wall_s} asleep={asleep} start_j={start_j:e} end_j={end_j:e} peak_mib={peak_mib}"
    );
    Ok(())
}

/// The process's peak resident memory (VmHWM in `/proc/self/status`), in MiB; NaN where the
/// system does not say.
fn peak_resident_mib() -> f64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|status| {
            let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
            let kib: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
            Some(kib / 1024.0)
        })
        .unwrap_or(f64::NAN)
}
