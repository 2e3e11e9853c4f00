//! The settled pile, held to the model of its collapse: a 600-disc `collisions` pile at
//! e = 0, 0.5 and 0.8 (seed 1) ends with its centre of mass within 0.5% of the height the
//! model gives, its bulk area fraction within 0.005 and 95% of its discs asleep within 20% of
//! the same time, its drift at most 1e-9 and no push. These are the fidelity bounds a change
//! to the model of the collapse must keep; `discs bench --fidelity` compares two models on
//! them at full size, over three seeds (docs/physics.md). The bounds are tight enough to tell
//! piles apart: the same piles from seed 2 miss them, and so does an earlier model of the
//! collapse (`lossy`: the TC rule counting only the lossy events, with no hold and no
//! settle). At this size they are tighter than the spread between seeds (0.014 in area
//! fraction between seeds 1–3 at e = 0), so a change of the model moves one seed's figures past them as a
//! change of seed does, and the test holds today's model, not the per-step one that the
//! full-size bounds are set against.

use discs::bench::fidelity::{measure, FidelityRow, AREA_FRACTION_TOL, ASLEEP_AT_TOL, HEIGHT_TOL};
use discs::law::CollapseModel;

/// Discs in each pile.
const N: usize = 600;
/// The piles from seed 1, as `discs bench --fidelity --sizes 600 --restitution 0,0.5,0.8
/// --seeds 1` prints them: (e, centre-of-mass height in m, bulk area fraction, 95% asleep at
/// in s).
const TODAY: [(f64, f64, f64, f64); 3] = [
    (0.0, 1.4958, 0.8335, 2.10),
    (0.5, 1.5039, 0.8260, 2.29),
    (0.8, 1.4914, 0.8265, 3.43),
];
/// An earlier model, by name ([`CollapseModel::named`]).
const BEFORE: &str = "lossy";
/// The ledger's bound.
const DRIFT_TOL: f64 = 1e-9;

/// What in `r` misses today's pile `(e, height, fraction, asleep at)`, if anything.
fn misses(r: &FidelityRow, (_, height_m, fraction, asleep_s): (f64, f64, f64, f64)) -> Vec<String> {
    let mut missed = Vec::new();
    if (r.com_height_m / height_m - 1.0).abs() > HEIGHT_TOL {
        missed.push(format!(
            "centre of mass {:.4} m, today {height_m}",
            r.com_height_m
        ));
    }
    if (r.bulk_area_fraction - fraction).abs() > AREA_FRACTION_TOL {
        missed.push(format!(
            "bulk area fraction {:.4}, today {fraction}",
            r.bulk_area_fraction
        ));
    }
    match r.asleep_at_s {
        Some(t) if (t / asleep_s - 1.0).abs() <= ASLEEP_AT_TOL => {}
        t => missed.push(format!("95% asleep at {t:?} s, today {asleep_s}")),
    }
    missed
}

#[test]
fn the_settled_pile_keeps_the_models_height_density_sleep_time_and_ledger() {
    for today in TODAY {
        let e = today.0;
        let r = measure(N, e, 1, CollapseModel::default()).expect("the pile runs");
        let missed = misses(&r, today);
        assert!(missed.is_empty(), "e = {e}: {}", missed.join("; "));
        assert!(
            r.final_drift.abs() <= DRIFT_TOL,
            "e = {e}: drift {:e}",
            r.final_drift
        );
        assert_eq!(r.correction, 0.0, "e = {e}: pushes moved the ledger");
    }
}

/// How many bounds of today's seed-1 piles the piles of `seed` under `model` miss.
fn missed(seed: u64, model: CollapseModel) -> usize {
    TODAY
        .iter()
        .map(|&today| {
            misses(
                &measure(N, today.0, seed, model).expect("the pile runs"),
                today,
            )
            .len()
        })
        .sum()
}

#[test]
fn another_seeds_pile_misses_the_bounds() {
    // The guard: the bounds are narrower than the spread between seeds, so a pile that
    // changed would be caught.
    let missed = missed(2, CollapseModel::default());
    assert!(
        missed >= TODAY.len(),
        "seed 2's piles missed only {missed} bounds of today's seed-1 piles"
    );
}

#[test]
fn an_earlier_model_misses_the_bounds() {
    // The guard: a change of the model is caught as a change of seed is.
    let before = CollapseModel::named(BEFORE).expect("a model");
    let missed = missed(1, before);
    assert!(
        missed >= 2,
        "the piles of {BEFORE} missed only {missed} bounds of today's (want at least 2)"
    );
}
