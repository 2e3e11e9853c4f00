//! The settled pile, held to today's model of its collapse: a 600-disc `collisions` pile at
//! e = 0, 0.5 and 0.8 (seed 1) ends with its centre of mass within 0.5% of the height today's
//! model gives, its bulk area fraction within 0.005 and 95% of its discs asleep within 20% of
//! the same time, its drift at most 1e-9 and no push. These are the fidelity bounds a new
//! model of the collapse must keep (`discs bench --fidelity` measures them at full size). The
//! bounds are tight enough to tell piles apart: the same piles from seed 2 miss them.

use discs::bench::fidelity::{measure, FidelityRow};

/// Discs in each pile.
const N: usize = 600;
/// Today's piles from seed 1, as `discs bench --fidelity --sizes 600 --restitution 0,0.5,0.8
/// --seeds 1` prints them: (e, centre-of-mass height in m, bulk area fraction, 95% asleep at
/// in s).
const TODAY: [(f64, f64, f64, f64); 3] = [
    (0.0, 1.4970, 0.8376, 2.17),
    (0.5, 1.4997, 0.8213, 2.36),
    (0.8, 1.4888, 0.8451, 3.02),
];
/// The centre of mass's height may move by this fraction.
const HEIGHT_TOL: f64 = 0.005;
/// The bulk area fraction may move by this much.
const AREA_FRACTION_TOL: f64 = 0.005;
/// The time until 95% sleep may move by this fraction.
const ASLEEP_AT_TOL: f64 = 0.2;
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
fn the_settled_pile_keeps_todays_height_density_sleep_time_and_ledger() {
    for today in TODAY {
        let e = today.0;
        let r = measure(N, e, 1).expect("the pile runs");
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

#[test]
fn another_seeds_pile_misses_the_bounds() {
    // The guard: the bounds are narrower than the spread between seeds, so a pile that
    // changed would be caught.
    let missed: usize = TODAY
        .iter()
        .map(|&today| misses(&measure(N, today.0, 2).expect("the pile runs"), today).len())
        .sum();
    assert!(
        missed >= TODAY.len(),
        "seed 2's piles missed only {missed} bounds of today's seed-1 piles"
    );
}
