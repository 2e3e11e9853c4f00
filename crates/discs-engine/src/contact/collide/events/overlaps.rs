//! The overlap check at the end of a step under forces: what the event stage leaves too deep
//! is counted, and past a tolerance pushed apart, with the push logged as a correction.

use crate::contact::collide::dynamics::Dynamics;
use crate::contact::collide::settings::{OVERLAP_TOLERANCE, PUSH_TOLERANCE};
use crate::contact::collide::sleep::SleepState;
use crate::contact::collide::stats::ContactStats;
use crate::contact::collide::swept::{Candidate, Contact};
use crate::contact::walls::Rect;
use crate::dynamics::store::Discs;
use glam::DVec2;

/// The pairs the step looked at: those detection passed on, and those the event loop
/// resolved.
#[derive(Clone, Copy, Debug)]
pub(super) struct Pairs<'a> {
    /// The candidates detection found.
    pub(super) found: &'a [Candidate],
    /// The contacts the event loop resolved.
    pub(super) resolved: &'a [Contact],
}

/// Count the pairs left overlapping by more than [`OVERLAP_TOLERANCE`] of the smaller
/// radius (a disc past [`crate::contact::collide::settings::ContactSettings::max_events_per_disc_step`], or a graze missed on a strongly curved
/// path): the next step's contact parts them by velocity. Only an overlap deeper than
/// [`PUSH_TOLERANCE`] is pushed apart, the pushed discs clamped into the box. Returns the
/// potential energy the pushes changed.
pub(super) fn correct_overlaps(
    looked_at: Pairs<'_>,
    stats: &mut ContactStats,
    sleep: &SleepState,
    d: &mut Discs,
    dynamics: &impl Dynamics,
) -> f64 {
    // Positions change only by pushes, and only a pair deeper than the tolerance is
    // pushed: when no pair is, nothing below would change (the common case, and the
    // sort of every pair is a few percent of a pile's step).
    let Pairs { found, resolved } = looked_at;
    let pairs = || (found.iter().map(|k| (k.i, k.j))).chain(resolved.iter().map(|k| (k.i, k.j)));
    if !pairs().any(|(i, j)| overlap_depth(i, j, d) > OVERLAP_TOLERANCE) {
        return 0.0;
    }
    let Rect {
        width_m: w,
        height_m: h,
    } = dynamics.box_m();
    let mut correction_j = 0.0;
    let mut pairs = pairs().collect::<Vec<_>>();
    pairs.sort_unstable();
    pairs.dedup();
    for (i, j) in pairs {
        let gap = d.pos_m[j] - d.pos_m[i];
        let (ri, rj) = (d.radius_m[i], d.radius_m[j]);
        let depth = overlap_depth(i, j, d);
        if depth <= OVERLAP_TOLERANCE {
            continue;
        }
        stats.overlaps_left += 1;
        stats.deepest_overlap = stats.deepest_overlap.max(depth);
        if depth <= PUSH_TOLERANCE {
            continue;
        }
        let overlap = depth * ri.min(rj);
        let n = gap.try_normalize().unwrap_or(DVec2::X);
        // A sleeping disc stays where it is: the awake one is pushed clear of it.
        let weight = |k: usize| {
            if sleep.asleep_now(k, d) {
                0.0
            } else {
                1.0 / d.mass_kg[k]
            }
        };
        let (wi, wj) = (weight(i), weight(j));
        if wi + wj == 0.0 {
            continue;
        }
        for (k, shift) in [
            (i, -n * (overlap * wi / (wi + wj))),
            (j, n * (overlap * wj / (wi + wj))),
        ] {
            let body = d.body(k);
            let before = dynamics.potential_j(d.pos_m[k], body);
            let r = body.radius_m;
            d.pos_m[k] = (d.pos_m[k] + shift).clamp(DVec2::splat(r), DVec2::new(w - r, h - r));
            correction_j += dynamics.potential_j(d.pos_m[k], body) - before;
            stats.overlap_pushes += 1;
        }
    }
    correction_j
}

/// How deep discs i and j overlap, as a fraction of the smaller radius (negative when apart).
fn overlap_depth(i: usize, j: usize, d: &Discs) -> f64 {
    let gap = d.pos_m[j] - d.pos_m[i];
    let (ri, rj) = (d.radius_m[i], d.radius_m[j]);
    (ri + rj - gap.length()) / ri.min(rj)
}
