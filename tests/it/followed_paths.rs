//! A disc the contact stage follows through a wall bounce ends the step on the path its
//! contacts were tested against, even when it meets no other disc. Where the TC rule gives
//! that bounce another restitution than the law's (elastic, for a disc with many recent
//! events), the integrate stage's own bounce, at the law's e, is not the disc's path: keeping
//! it would leave the disc where no contact was looked for, and a pile could end a step with
//! two discs pushed out of each other (at N = 10⁵, e = 0.5, this was the one push of the run).
//!
//! The scene, under gravity with e = 0.5 and a TC rule that makes every event elastic: disc 0
//! moves at 1 m/s into the left wall, which it reaches half-way through the step; disc 1 rests
//! 0.1 mm above it, close enough that detection hands the pair to the contact stage, which
//! follows disc 0 through the bounce as an event. The two never touch: their relative motion
//! is horizontal, and they are farther apart than their radii vertically.

use crate::common;

use discs::forces::Body;
use discs::law::TcRule;
use discs::store::Discs;
use discs::world::World;
use glam::DVec2;

/// Radius of both discs, metres.
const RADIUS_M: f64 = 0.1;
/// Speed of disc 0 into the wall, m/s.
const SPEED_M_S: f64 = 1.0;
/// The step, seconds.
const DT_S: f64 = 1e-3;
/// The law's restitution, which the integrate stage's bounce has.
const RESTITUTION: f64 = 0.5;
/// Vertical gap between the two discs, metres: inside the cheap rejection's reach, so the
/// pair is looked at, but never closed.
const GAP_M: f64 = 1e-4;
/// Allowed relative error of the speed after the elastic bounce, and of the energy ledger.
const REL_TOL: f64 = 1e-12;

fn scene() -> World {
    let body = Body {
        mass_kg: 1.0,
        radius_m: RADIUS_M,
    };
    let mut discs = Discs::default();
    // Half a step's flight from the left wall.
    let x_m = RADIUS_M + 0.5 * SPEED_M_S * DT_S;
    discs.push(
        DVec2::new(x_m, 5.0),
        DVec2::new(-SPEED_M_S, 0.0),
        body,
        [255, 0, 0],
    );
    discs.push(
        DVec2::new(x_m, 5.0 + 2.0 * RADIUS_M + GAP_M),
        DVec2::ZERO,
        body,
        [0, 255, 0],
    );
    let mut w = common::colliding_under_gravity(discs, (10.0, 10.0), DT_S, RESTITUTION);
    // Every event elastic: the bounce as an event is elastic, the integrate stage's is not.
    w.law.tc = TcRule::PerStep { events: 0 };
    w
}

#[test]
fn a_followed_disc_whose_bounce_the_tc_rule_made_elastic_leaves_the_wall_elastically() {
    let mut w = scene();
    let before = w.energy();
    w.step().expect("finite");
    let c = w.collisions.as_ref().expect("collisions on");
    assert_eq!(
        (c.stats.wall_bounces, c.stats.total_contacts),
        (1, 0),
        "the scene no longer has disc 0 followed through one bounce without a contact"
    );
    let vx = w.discs.vel_m_s[0].x;
    let rel = (vx - SPEED_M_S).abs() / SPEED_M_S;
    assert!(
        rel <= REL_TOL,
        "disc 0 leaves the wall at {vx:.6} m/s, expected the elastic {SPEED_M_S} (relative error \
         {rel:.3e}; {:.6} is the integrate stage's bounce at e = {RESTITUTION})",
        RESTITUTION * SPEED_M_S
    );
    let drift = w.energy().drift_from(&before);
    assert!(
        drift.abs() <= REL_TOL,
        "the elastic bounce changed the ledger by {drift:.3e} of its energy"
    );
}
