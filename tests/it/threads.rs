//! Results do not depend on the number of threads: a world above the parallel threshold,
//! with collisions, list rebuilds and reorderings into cell order, ends in the same state bit
//! for bit on 1 thread and on 2, and so does a world with forces that goes through the
//! integrator and the walls' located bounces.

use crate::common;

use discs::parallel::PARALLEL_ABOVE;
use discs::world::{World, REORDER_EVERY};

/// Steps per run: several reorderings and neighbour-list builds.
const STEPS: u64 = 3 * REORDER_EVERY + 5;

fn run_on(threads: usize, mut world: World) -> World {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("thread pool");
    assert_eq!(pool.current_num_threads(), threads);
    pool.install(|| {
        for _ in 0..STEPS {
            world.step().expect("no blow-up");
        }
    });
    world
}

fn state_bits(w: &World) -> Vec<u64> {
    let d = &w.discs;
    let by_id = |v: &[glam::DVec2]| -> Vec<u64> {
        d.by_id(v.iter().copied())
            .iter()
            .flat_map(|p| [p.x.to_bits(), p.y.to_bits()])
            .collect()
    };
    let mut bits = by_id(&d.pos_m);
    bits.extend(by_id(&d.vel_m_s));
    bits.extend(d.by_id(d.dissipated_j.iter().map(|e| e.to_bits())));
    bits.push(w.inelastic_loss_j.to_bits());
    bits.push(w.force_evaluations);
    bits
}

fn check(name: &str, world: World) {
    assert!(
        discs::parallel::is_parallel(world.discs.len()),
        "{name}: {} discs do not exceed the threshold {PARALLEL_ABOVE}; the test proves nothing",
        world.discs.len()
    );
    let start = state_bits(&world);
    let one = run_on(1, world.clone());
    let two = run_on(2, world);
    assert_ne!(state_bits(&one), start, "{name}: nothing moved");
    let (a, b) = (state_bits(&one), state_bits(&two));
    let differ = a.iter().zip(&b).filter(|(x, y)| x != y).count();
    assert_eq!(
        differ,
        0,
        "{name}: {differ} of {} words differ between 1 and 2 threads",
        a.len()
    );
}

#[test]
fn a_colliding_gas_is_bit_identical_on_one_and_two_threads() {
    let n = PARALLEL_ABOVE + 3000;
    let scene = common::scene("gas", |p| p.n_discs = n);
    let world = scene.runs[0].world.clone();
    check("gas", world.clone());
    let mut moved = run_on(2, world);
    let c = moved.collisions.as_ref().expect("gas collides");
    assert!(
        c.stats.total_contacts > 0 && c.neighbours().builds > 1,
        "the run must exercise contacts ({}) and list rebuilds ({})",
        c.stats.total_contacts,
        c.neighbours().builds
    );
    // The storage order changed, so the id mapping is exercised too.
    moved.discs.id.sort_unstable();
    assert!(moved
        .discs
        .id
        .iter()
        .enumerate()
        .all(|(k, &id)| id as usize == k));
}

#[test]
fn discs_under_forces_are_bit_identical_on_one_and_two_threads() {
    let n = PARALLEL_ABOVE + 3000;
    let scene = common::scene("orbit", |p| {
        p.n_discs = n;
        p.radius_m = 0.001;
        p.integrator = discs::integrators::Integrator::Rk4;
    });
    check("orbit", scene.runs[0].world.clone());
}
