//! The neighbour list must never hide a contact from the contact stage, even from a disc that
//! a contact knocks farther within one step than the list's skin allows. The list vouches for
//! a disc only while it stays within half its skin of where it was listed; a disc knocked past
//! that in mid-step must still meet the disc lying on its new path at the right moment, not
//! pass into it and be parted a step late from a deep overlap. The same holds when two discs
//! are knocked out of the list's reach toward each other.
//!
//! The scenes: under gravity, a heavy disc at 200 m/s (0.2 m per 1 ms step) strikes a light
//! disc at rest, which leaves at about 400 m/s.
//! - One disc ahead: a third disc lies 0.35 m ahead on that line, farther than the light
//!   disc's skin (0.3 m), so the list built at the step's start does not pair them, yet the
//!   light disc reaches it 0.88 ms into the step.
//! - Two knocked discs: a second heavy disc strikes a second light disc from the other side.
//!   The two light discs, 0.7 m apart, fly at each other and meet 0.88 ms into the step. Each
//!   is far from where the list saw the other, so only the pairing of two strayed discs finds
//!   their contact.

use crate::common;

use discs::forces::Body;
use discs::store::Discs;
use discs::world::World;
use glam::DVec2;

/// Radius of every disc, metres (the list's common skin is 3 of them).
const RADIUS_M: f64 = 0.1;
/// Mass of a heavy disc, kilograms; the light ones have 1 kg.
const HEAVY_KG: f64 = 1e3;
/// Mass of a light disc, kilograms.
const LIGHT_KG: f64 = 1.0;
/// Speed of a heavy disc at the start, m/s.
const HEAVY_M_S: f64 = 200.0;
/// Gap between a heavy disc and the light disc it strikes, metres: they touch at once.
const STRIKE_GAP_M: f64 = 1e-4;
/// Gap between the light disc and the third one, metres: wider than the light disc's skin.
const AHEAD_GAP_M: f64 = 0.35;
/// Gap between the two light discs of the second scene, metres.
const FACING_GAP_M: f64 = 0.7;
/// Height of every disc, metres.
const Y_M: f64 = 2.0;
/// Deepest overlap allowed after the step, as a fraction of a radius (the contact stage's own
/// `OVERLAP_TOLERANCE`).
const OVERLAP_FRACTION: f64 = 1e-9;
/// Allowed relative error of a speed against the chain of elastic impacts.
const SPEED_REL: f64 = 1e-6;

/// Both impacts elastic and head-on: a light disc leaves a heavy one at 2M/(M+m)·v.
fn knocked_m_s() -> f64 {
    2.0 * HEAVY_KG / (HEAVY_KG + LIGHT_KG) * HEAVY_M_S
}

fn heavy() -> Body {
    Body {
        mass_kg: HEAVY_KG,
        radius_m: RADIUS_M,
    }
}

fn light() -> Body {
    Body {
        mass_kg: LIGHT_KG,
        radius_m: RADIUS_M,
    }
}

fn world(discs: Discs) -> World {
    common::colliding_under_gravity(discs, (100.0, 10.0), 1e-3, 1.0)
}

/// Disc 0 heavy, disc 1 light, disc 2 light and `AHEAD_GAP_M` ahead of disc 1.
fn one_ahead() -> World {
    let mut discs = Discs::default();
    discs.push(
        DVec2::new(1.0, Y_M),
        DVec2::new(HEAVY_M_S, 0.0),
        heavy(),
        [255, 0, 0],
    );
    let light_x = 1.0 + 2.0 * RADIUS_M + STRIKE_GAP_M;
    discs.push(DVec2::new(light_x, Y_M), DVec2::ZERO, light(), [0, 255, 0]);
    discs.push(
        DVec2::new(light_x + 2.0 * RADIUS_M + AHEAD_GAP_M, Y_M),
        DVec2::ZERO,
        light(),
        [0, 0, 255],
    );
    world(discs)
}

/// Discs 0 and 3 heavy, moving toward each other; discs 1 and 2 light, between them and
/// `FACING_GAP_M` apart.
fn two_knocked() -> World {
    let mut discs = Discs::default();
    let light_1_x = 1.0 + 2.0 * RADIUS_M + STRIKE_GAP_M;
    let light_2_x = light_1_x + 2.0 * RADIUS_M + FACING_GAP_M;
    let heavy_2_x = light_2_x + 2.0 * RADIUS_M + STRIKE_GAP_M;
    discs.push(
        DVec2::new(1.0, Y_M),
        DVec2::new(HEAVY_M_S, 0.0),
        heavy(),
        [255, 0, 0],
    );
    discs.push(
        DVec2::new(light_1_x, Y_M),
        DVec2::ZERO,
        light(),
        [0, 255, 0],
    );
    discs.push(
        DVec2::new(light_2_x, Y_M),
        DVec2::ZERO,
        light(),
        [0, 0, 255],
    );
    discs.push(
        DVec2::new(heavy_2_x, Y_M),
        DVec2::new(-HEAVY_M_S, 0.0),
        heavy(),
        [255, 255, 0],
    );
    world(discs)
}

/// Step once and check that a path did leave the list's reach (so the scene tests what it
/// says), that light discs `a` and `b` do not overlap, and that no pair was left overlapping.
fn step_and_check_contact(w: &mut World, a: usize, b: usize) {
    w.step().expect("finite");
    let c = w.collisions.as_ref().expect("collisions on");
    assert!(
        c.stats.strayed_paths >= 1,
        "no path left the list's reach (strayed_paths {}): the scene no longer knocks a disc past its skin",
        c.stats.strayed_paths
    );
    let p = &w.discs.pos_m;
    let overlap = (2.0 * RADIUS_M - (p[b] - p[a]).length()) / RADIUS_M;
    assert!(
        overlap <= OVERLAP_FRACTION,
        "discs {a} and {b} ended the step {overlap:.3e} radii deep in each other: their contact was missed"
    );
    assert_eq!(c.stats.overlaps_left, 0, "a pair was left overlapping");
}

/// Relative error of `v_m_s` against `expected_m_s`.
fn speed_error(v_m_s: f64, expected_m_s: f64) -> f64 {
    (v_m_s - expected_m_s).abs() / expected_m_s.abs()
}

#[test]
fn a_disc_knocked_past_its_skin_meets_the_disc_on_its_path_in_the_same_step() {
    let mut w = one_ahead();
    step_and_check_contact(&mut w, 1, 2);
    // The light disc hands all of its speed to the third disc, of equal mass.
    let expected_m_s = knocked_m_s();
    let v = w.discs.vel_m_s[2].x;
    let rel = speed_error(v, expected_m_s);
    assert!(
        rel <= SPEED_REL,
        "the third disc moves at {v:.6} m/s after the step, expected {expected_m_s:.6} (relative error {rel:.3e})"
    );
}

#[test]
fn two_discs_knocked_past_their_skins_toward_each_other_meet_in_the_same_step() {
    let mut w = two_knocked();
    step_and_check_contact(&mut w, 1, 2);
    let c = w.collisions.as_ref().expect("collisions on");
    assert!(
        c.stats.strayed_paths >= 2,
        "only {} path left the list's reach: the scene no longer knocks both light discs out",
        c.stats.strayed_paths
    );
    // Equal masses meeting head-on exchange their velocities: each light disc turns back.
    let expected_m_s = knocked_m_s();
    for (k, sign) in [(1, -1.0), (2, 1.0)] {
        let v = w.discs.vel_m_s[k].x;
        let rel = speed_error(v, sign * expected_m_s);
        assert!(
            rel <= SPEED_REL,
            "light disc {k} moves at {v:.6} m/s after the step, expected {:.6} (relative error {rel:.3e})",
            sign * expected_m_s
        );
    }
}
