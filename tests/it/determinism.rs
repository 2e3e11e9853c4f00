//! Reproducibility: the random initial conditions come only from `--seed`, and a run is a
//! pure function of its parameters. The same seed must give the same final state bit for
//! bit; different seeds must give different initial and final states.

use crate::common;

use discs::scenes::Scene;
use discs::world::World;

const STEPS: u64 = 2000;

fn run(scene: &str, seed: u64) -> (Scene, Scene) {
    let initial = common::scene(scene, |p| {
        p.seed = seed;
        p.duration_s = STEPS as f64 * p.dt_s;
    });
    let mut fin = initial.clone();
    fin.simulate(&mut ()).expect("no blow-up");
    (initial, fin)
}

/// Every f64 of the state as raw bits, so that even a sign of zero must agree.
fn bits(w: &World) -> Vec<u64> {
    let d = &w.discs;
    let mut v: Vec<u64> = Vec::new();
    for i in 0..d.len() {
        let (p, u) = (d.pos_m[i], d.vel_m_s[i]);
        v.extend(
            [
                p.x,
                p.y,
                u.x,
                u.y,
                d.mass_kg[i],
                d.radius_m[i],
                d.dissipated_j[i],
            ]
            .map(f64::to_bits),
        );
    }
    v
}

#[test]
fn same_seed_gives_an_identical_final_state() {
    for scene in ["discs", "orbit"] {
        let (_, a) = run(scene, 42);
        let (_, b) = run(scene, 42);
        for (ra, rb) in a.runs.iter().zip(&b.runs) {
            assert_eq!(
                ra.world.steps_taken, STEPS,
                "{scene}: ran {} steps",
                ra.world.steps_taken
            );
            assert!(
                bits(&ra.world) == bits(&rb.world),
                "{scene}: two runs with seed 42 differ"
            );
        }
    }
}

#[test]
fn different_seeds_give_different_states() {
    for scene in ["discs", "orbit"] {
        let (a0, a) = run(scene, 1);
        let (b0, b) = run(scene, 2);
        let same_start = bits(&a0.runs[0].world) == bits(&b0.runs[0].world);
        let same_end = bits(&a.runs[0].world) == bits(&b.runs[0].world);
        assert!(
            !same_start,
            "{scene}: seeds 1 and 2 gave the same initial conditions"
        );
        assert!(
            !same_end,
            "{scene}: seeds 1 and 2 gave the same final state"
        );
    }
}

#[test]
fn random_discs_do_not_overlap_at_the_start() {
    for seed in 0..20 {
        let (s, _) = run("discs", seed);
        let d = &s.runs[0].world.discs;
        for i in 0..d.len() {
            for j in i + 1..d.len() {
                let gap_m = (d.pos_m[i] - d.pos_m[j]).length() - d.radius_m[i] - d.radius_m[j];
                assert!(
                    gap_m >= 0.0,
                    "seed {seed}: discs {i} and {j} overlap by {:.3e} m",
                    -gap_m
                );
            }
        }
    }
}
