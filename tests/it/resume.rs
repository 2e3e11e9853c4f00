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
use discs::simulate::{simulate, simulate_from, Observer, RunState, RunSummary, Schedule};
use discs::world::checkpoint::{Checkpoint, CheckpointError, Forgotten, CHECKPOINT_FORMAT, MAGIC};
use discs::world::World;

/// Frames are reported every this many steps, as a recording would: they read the world and
/// must change nothing.
const LOG_EVERY: u64 = 10;

/// Keeps the last checkpoint a run offers, as the recorder does.
#[derive(Default)]
struct Keep(Option<Vec<u8>>);

impl Observer for Keep {
    fn checkpoint(&mut self, state: &RunState<'_>) -> anyhow::Result<()> {
        self.0 = Some(state.bytes());
        Ok(())
    }
}

fn schedule(steps: u64) -> Schedule {
    Schedule {
        steps,
        log_every: LOG_EVERY,
    }
}

/// The run never stopped and the run stopped at `stop`, checkpointed, read back (with
/// `forget` left out) and taken on to `steps`: their end checkpoints and summaries.
fn both_ways(
    world: &World,
    steps: u64,
    stop: u64,
    forget: Option<Forgotten>,
) -> ((Vec<u8>, RunSummary), (Vec<u8>, RunSummary)) {
    let mut whole = world.clone();
    let mut kept = Keep::default();
    let whole_summary = simulate("resume", &mut whole, schedule(steps), &mut kept).expect("runs");
    let whole_bytes = kept.0.take().expect("a checkpoint at the end");
    let mut first = world.clone();
    simulate("resume", &mut first, schedule(stop), &mut kept).expect("runs");
    let bytes = kept.0.take().expect("a checkpoint at the end");
    let Checkpoint { origin, mut world } = Checkpoint::read(&bytes).expect("it reads back");
    if let Some(part) = forget {
        world = world.forgetting(part);
    }
    let resumed = simulate_from(
        "resume",
        &mut world,
        schedule(steps - stop),
        &mut kept,
        origin,
    )
    .expect("runs");
    let resumed_bytes = kept.0.take().expect("a checkpoint at the end");
    ((whole_bytes, whole_summary), (resumed_bytes, resumed))
}

/// Panics unless the stopped and resumed run ends in the uninterrupted run's bits.
fn assert_continues(what: &str, world: &World, steps: u64, stop: u64) {
    let ((whole, whole_summary), (resumed, resumed_summary)) = both_ways(world, steps, stop, None);
    assert_eq!(
        (resumed_summary.steps, resumed_summary.first_step),
        (steps, stop),
        "{what}: the resumed run counts its steps from the run's step 0"
    );
    let summary = |s: &RunSummary| {
        let e = s.final_energy;
        [
            s.final_drift,
            s.max_abs_drift,
            e.kinetic_j,
            e.potential_j,
            e.dissipated_j,
            e.correction_j,
        ]
        .map(f64::to_bits)
    };
    assert_eq!(
        summary(&resumed_summary),
        summary(&whole_summary),
        "{what}: the resumed run's final drift, largest drift and energies (as bits) differ from the run never stopped's: {resumed_summary:?} against {whole_summary:?}"
    );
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

/// IAS15 on the lab's Kepler ellipse (e = 0.6) at its steps per orbit.
fn kepler() -> World {
    let ias15 = Integrator::Ias15 {
        epsilon: DEFAULT_EPSILON,
    };
    let dt_s = Problem::Kepler.end_time_s() / discs::lab::IAS15_STEPS_PER_ORBIT as f64;
    Problem::Kepler.world(ias15, dt_s)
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
    simulate("resume", &mut at_stop, schedule(1800), &mut ()).expect("runs");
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
    let world = kepler();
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
    let kepler = kepler();
    let ((whole, _), (cold, _)) = both_ways(&kepler, 400, 137, Some(Forgotten::IntegratorMemory));
    assert!(
        whole != cold,
        "IAS15 resumed without its predictor ended in the same bits, so the test could not see a lost memory"
    );
    for (what, world, steps, stop) in [
        ("e = 0.5 pile", pile(0.5, 600), 2600, 1800),
        ("e = 1 pile", pile(1.0, 300), 1500, 700),
    ] {
        let ((whole, _), (fresh, _)) =
            both_ways(&world, steps, stop, Some(Forgotten::ContactStage));
        assert!(
            whole != fresh,
            "{what} resumed with a fresh contact stage ended in the same bits, so the test could not see a lost one"
        );
    }
}

#[test]
fn bytes_that_are_not_this_builds_checkpoint_are_refused() {
    let world = pile(0.5, 50);
    let bytes = Checkpoint::write(
        &world,
        &discs::world::checkpoint::RunOrigin::at_start(&world),
    );
    assert!(
        bytes.starts_with(&MAGIC),
        "a checkpoint starts with its magic"
    );
    assert_eq!(
        Checkpoint::read(b"not a checkpoint at all"),
        Err(CheckpointError::NotACheckpoint)
    );
    let mut other = bytes.clone();
    other[MAGIC.len()..MAGIC.len() + 4].copy_from_slice(&(CHECKPOINT_FORMAT + 1).to_le_bytes());
    assert_eq!(
        Checkpoint::read(&other),
        Err(CheckpointError::Format {
            found: CHECKPOINT_FORMAT + 1
        })
    );
    for cut in [MAGIC.len() + 2, bytes.len() / 2, bytes.len() - 1] {
        let damaged = Checkpoint::read(&bytes[..cut]);
        assert!(
            matches!(damaged, Err(CheckpointError::Damaged(_))),
            "a checkpoint cut at byte {cut} of {} read as {:?}",
            bytes.len(),
            damaged.map(|c| c.world.steps_taken)
        );
    }
}

/// The layout guard: the checkpoints of three small worlds (an e = 1 pile after 20 steps, with
/// its neighbour list, grid and tables filled; IAS15 on the Kepler ellipse after 3 steps, with
/// its predictor; a gas after 20 steps, with its meter), as their total length and FNV-1a hash,
/// and the format they were written under. Elastic runs never change in a bit, so these move
/// only when a field of the state is added, removed or changes type, or when a default
/// changes what a field holds (the default TC rule is another variant of the same enum, so
/// its law is longer). In the first case a file of the old layout would be misread, so raise
/// `CHECKPOINT_FORMAT` and write the new figures here; in the second, write the new figures
/// under the same format.
const LAYOUT: (u32, usize, u64) = (5, 50_347, 0x3bb6_4e26_2dad_e930);

#[test]
fn the_checkpoint_format_changes_with_the_layout_of_the_state() {
    let mut pile = pile(1.0, 60);
    let mut kepler = kepler();
    let mut gas = common::scene("gas", |p| p.n_discs = 200).runs[0]
        .world
        .clone();
    let mut bytes = Vec::new();
    for (world, steps) in [(&mut pile, 20), (&mut kepler, 3), (&mut gas, 20)] {
        simulate("layout", world, schedule(steps), &mut ()).expect("runs");
        let origin = discs::world::checkpoint::RunOrigin::at_start(world);
        bytes.extend(Checkpoint::write(world, &origin));
    }
    let hash = bytes.iter().fold(0xcbf2_9ce4_8422_2325_u64, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    });
    let now = (CHECKPOINT_FORMAT, bytes.len(), hash);
    assert!(
        now == LAYOUT,
        "the state's layout changed: {} bytes, hash {hash:#018x} under format {CHECKPOINT_FORMAT}; LAYOUT holds {LAYOUT:?}. Raise CHECKPOINT_FORMAT and set LAYOUT to the new figures",
        bytes.len()
    );
}
