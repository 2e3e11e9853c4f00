//! A run goes on from its checkpoint bit for bit: a world stepped S steps, written to a
//! checkpoint, read back and stepped T − S more ends in the same bits (every f64 of its
//! state, compared as the bytes of its own checkpoint) as the world stepped T steps without
//! a stop. Checked on the scenes the issue names, at reduced sizes:
//! - the e = 1 pile, which never sleeps;
//! - the e = 0.5 pile, stopped while a share of it sleeps;
//! - the gas above the parallel threshold (its integrate stage and reordering run in chunks);
//! - IAS15 on the e = 0.6 Kepler ellipse, whose predictor carries from step to step;
//! - the drag scene, one run per viscosity.
//!
//! The guards: a restored world that forgets its integrator memory, or its contact stage,
//! does not end in the same bits, so the comparison can fail.

use crate::common;

use discs::integrators::{Integrator, DEFAULT_EPSILON};
use discs::lab::problems::Problem;
use discs::simulate::{simulate, Schedule};
use discs::world::checkpoint::{CheckpointError, Forgotten, CHECKPOINT_FORMAT, MAGIC};
use discs::world::World;

/// Frames are reported every this many steps, as a recording would: they read the world and
/// must change nothing.
const LOG_EVERY: u64 = 10;

fn run(world: &mut World, steps: u64) {
    let schedule = Schedule {
        steps,
        log_every: LOG_EVERY,
    };
    simulate("resume", world, schedule, &mut ()).expect("no blow-up");
}

/// The world after `steps` steps without a stop, and after `stop` steps, a checkpoint, a
/// restore (with `forget` left out) and the rest: their checkpoints.
fn both_ways(
    world: &World,
    steps: u64,
    stop: u64,
    forget: Option<Forgotten>,
) -> (Vec<u8>, Vec<u8>) {
    let mut whole = world.clone();
    run(&mut whole, steps);
    let mut first = world.clone();
    run(&mut first, stop);
    let bytes = first.checkpoint();
    let mut resumed = World::from_checkpoint(&bytes).expect("its own checkpoint reads back");
    if let Some(part) = forget {
        resumed = resumed.forgetting(part);
    }
    run(&mut resumed, steps - stop);
    assert_eq!(
        resumed.steps_taken, whole.steps_taken,
        "the step count goes on"
    );
    (whole.checkpoint(), resumed.checkpoint())
}

/// Panics unless the stopped and resumed run ends in the uninterrupted run's bits.
fn assert_continues(what: &str, world: &World, steps: u64, stop: u64) {
    let (whole, resumed) = both_ways(world, steps, stop, None);
    assert!(
        whole == resumed,
        "{what}: stopped at step {stop} and resumed to {steps}, the state differs from the run never stopped ({} against {} bytes{})",
        resumed.len(),
        whole.len(),
        first_difference(&whole, &resumed)
    );
}

fn first_difference(a: &[u8], b: &[u8]) -> String {
    a.iter()
        .zip(b)
        .position(|(x, y)| x != y)
        .map_or(String::new(), |k| format!(", first different byte {k}"))
}

fn pile(restitution: f64, n: usize) -> World {
    let scene = common::scene("collisions", |p| {
        p.n_discs = n;
        p.restitution = restitution;
    });
    scene.runs[0].world.clone()
}

#[test]
fn the_elastic_pile_goes_on_in_the_same_bits() {
    assert_continues("e = 1 pile, N = 300", &pile(1.0, 300), 1500, 700);
}

#[test]
fn the_settling_pile_goes_on_in_the_same_bits_with_its_sleepers() {
    let world = pile(0.5, 600);
    let mut at_stop = world.clone();
    run(&mut at_stop, 1800);
    let asleep = at_stop.discs.sleeping();
    assert!(
        asleep > 0 && asleep < 600,
        "the checkpoint must fall while some discs sleep and some do not: {asleep} of 600 asleep"
    );
    assert_continues("e = 0.5 pile, N = 600", &world, 2600, 1800);
}

#[test]
fn the_parallel_gas_goes_on_in_the_same_bits() {
    let n = discs::parallel::PARALLEL_ABOVE + 3_616;
    let scene = common::scene("gas", |p| p.n_discs = n);
    assert_continues("gas, N = 20,000", &scene.runs[0].world, 60, 23);
}

#[test]
fn ias15_on_the_kepler_ellipse_goes_on_in_the_same_bits() {
    let ias15 = Integrator::Ias15 {
        epsilon: DEFAULT_EPSILON,
    };
    let dt_s = Problem::Kepler.end_time_s() / discs::lab::IAS15_STEPS_PER_ORBIT as f64;
    let world = Problem::Kepler.world(ias15, dt_s);
    assert_continues("IAS15, Kepler e = 0.6", &world, 400, 137);
}

#[test]
fn every_drag_run_goes_on_in_the_same_bits() {
    let scene = common::scene("drag", |_| {});
    assert!(
        scene.runs.len() > 1,
        "the drag scene has a run per viscosity"
    );
    for r in &scene.runs {
        assert_continues(&format!("drag, {}", r.label), &r.world, 1500, 611);
    }
}

#[test]
fn a_resume_that_forgets_the_integrator_memory_or_the_contact_stage_differs() {
    let ias15 = Integrator::Ias15 {
        epsilon: DEFAULT_EPSILON,
    };
    let dt_s = Problem::Kepler.end_time_s() / discs::lab::IAS15_STEPS_PER_ORBIT as f64;
    let kepler = Problem::Kepler.world(ias15, dt_s);
    let (whole, cold) = both_ways(&kepler, 400, 137, Some(Forgotten::IntegratorMemory));
    assert!(
        whole != cold,
        "IAS15 resumed without its predictor ended in the same bits, so the test could not see a lost memory"
    );
    for (what, world, steps, stop) in [
        ("e = 0.5 pile", pile(0.5, 600), 2600, 1800),
        ("e = 1 pile", pile(1.0, 300), 1500, 700),
    ] {
        let (whole, fresh) = both_ways(&world, steps, stop, Some(Forgotten::ContactStage));
        assert!(
            whole != fresh,
            "{what} resumed with a fresh contact stage ended in the same bits, so the test could not see a lost one"
        );
    }
}

#[test]
fn bytes_that_are_not_this_builds_checkpoint_are_refused() {
    let bytes = pile(0.5, 50).checkpoint();
    assert!(
        bytes.starts_with(&MAGIC),
        "a checkpoint starts with its magic"
    );
    assert_eq!(
        World::from_checkpoint(b"not a checkpoint at all"),
        Err(CheckpointError::NotACheckpoint)
    );
    let mut other = bytes.clone();
    other[MAGIC.len()..MAGIC.len() + 4].copy_from_slice(&(CHECKPOINT_FORMAT + 1).to_le_bytes());
    assert_eq!(
        World::from_checkpoint(&other),
        Err(CheckpointError::Format {
            found: CHECKPOINT_FORMAT + 1
        })
    );
    for cut in [MAGIC.len() + 2, bytes.len() / 2, bytes.len() - 1] {
        let damaged = World::from_checkpoint(&bytes[..cut]);
        assert!(
            matches!(damaged, Err(CheckpointError::Damaged(_))),
            "a checkpoint cut at byte {cut} of {} read as {:?}",
            bytes.len(),
            damaged.map(|w| w.steps_taken)
        );
    }
}
