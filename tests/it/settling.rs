//! A disc that strikes a sleeping floor slowly settles on it in at most two events, the
//! impact and its settling, where its bounces on a support at rest would have been a series
//! of ever smaller ones: the settle books exactly the kinetic energy of the first impact,
//! ½mv_n², into E_diss (the whole series' loss, in closed form), the disc falls asleep, and
//! the ledger closes to 1e-9 with no push. With settling off the same drop takes the series,
//! many more events, so the count can fail.

use crate::common;

use discs::forces::Body;
use discs::law::{CollapseModel, REST_SPEED_PER_G_DT};
use discs::store::Discs;
use discs::world::World;
use glam::DVec2;

/// g in m/s², and the step.
const G_M_S2: f64 = 9.81;
const DT_S: f64 = 1e-3;
/// Restitution of the drop.
const E: f64 = 0.5;
/// The discs' radius and mass.
const RADIUS_M: f64 = 0.1;
const MASS_KG: f64 = 1.0;
/// How far the dropped disc falls before it strikes the floor: it strikes at
/// √(2·g·h) = 0.63 m/s, below the wake speed (24 × 4·g·dt = 0.94 m/s), so the floor stays
/// asleep.
const DROP_M: f64 = 0.02;
/// The most events the settle may take: the impact and its settling.
const SETTLE_EVENTS: u64 = 2;
/// How closely the settle's booking must match ½mv_n², relative to it: round-off.
const BOOKING_TOL: f64 = 1e-12;
/// The ledger's bound, relative to |E0|.
const LEDGER: f64 = 1e-9;
/// Steps the drop is followed for: its fall takes 64.
const STEPS: usize = 400;

/// A floor of nine sleeping discs resting on the bottom wall of a 2 m × 6 m box, a hair apart,
/// and one disc at rest `DROP_M` above the top of the middle one, straight over it, under
/// gravity with e = 0.5, the rest speed and sleeping as the scenes set them, and `model`.
fn drop_on_a_sleeping_floor(model: CollapseModel) -> World {
    let body = Body {
        mass_kg: MASS_KG,
        radius_m: RADIUS_M,
    };
    let mut d = Discs::default();
    for col in 0..9 {
        let x = 0.15 + 0.2005 * f64::from(col);
        d.push(DVec2::new(x, RADIUS_M), DVec2::ZERO, body, [200, 200, 200]);
    }
    d.asleep.fill(true);
    let over = d.pos_m[4] + DVec2::new(0.0, 2.0 * RADIUS_M + DROP_M);
    d.push(over, DVec2::ZERO, body, [255, 80, 80]);
    let mut w = common::colliding_under_gravity(d, (2.0, 6.0), DT_S, E);
    let rest_speed_m_s = REST_SPEED_PER_G_DT * G_M_S2 * DT_S;
    w.law = w
        .law
        .with_rest_speed(rest_speed_m_s)
        .with_sleep(rest_speed_m_s);
    model.apply(&mut w.law);
    w
}

/// What the drop did: the events of the contact stage (contacts and wall bounces) until the
/// dropped disc fell asleep, E_diss just after its first impact, whether it fell asleep, the
/// final drift relative to |E0| and the correction.
struct Drop {
    events: u64,
    booked_at_impact_j: f64,
    asleep: bool,
    drift: f64,
    correction_j: f64,
}

fn drop(model: CollapseModel) -> Drop {
    let mut w = drop_on_a_sleeping_floor(model);
    let e0 = w.energy().total_j();
    let dropped = w.discs.len() - 1;
    let events = |w: &World| {
        let stats = &w.collisions.as_ref().expect("collisions on").stats;
        stats.total_contacts + stats.wall_bounces
    };
    let mut booked_at_impact_j = None;
    for _ in 0..STEPS {
        w.step().expect("no blow-up");
        if booked_at_impact_j.is_none() && events(&w) > 0 {
            booked_at_impact_j = Some(w.energy().dissipated_j);
        }
        let k = w.discs.slot_of(dropped as u32).expect("the dropped disc");
        if w.discs.is_asleep(k) {
            break;
        }
    }
    let k = w.discs.slot_of(dropped as u32).expect("the dropped disc");
    let energy = w.energy();
    Drop {
        events: events(&w),
        booked_at_impact_j: booked_at_impact_j.expect("the disc struck the floor"),
        asleep: w.discs.is_asleep(k),
        drift: (energy.total_j() - e0) / e0.abs(),
        correction_j: energy.correction_j,
    }
}

#[test]
fn a_disc_dropped_on_a_sleeping_floor_settles_in_two_events_and_books_its_impact() {
    let r = drop(CollapseModel::default());
    // The disc falls DROP_M from rest: it strikes at v_n = √(2·g·h).
    let impact_j = 0.5 * MASS_KG * 2.0 * G_M_S2 * DROP_M;
    assert!(
        r.events <= SETTLE_EVENTS,
        "the drop took {} events to settle, above {SETTLE_EVENTS}",
        r.events
    );
    assert!(r.asleep, "the dropped disc is awake after {STEPS} steps");
    let off = (r.booked_at_impact_j / impact_j - 1.0).abs();
    assert!(
        off <= BOOKING_TOL,
        "the impact booked {:.15e} J into E_diss, ½mv_n² is {impact_j:.15e} J: off by {off:.1e}",
        r.booked_at_impact_j
    );
    assert!(
        r.drift.abs() <= LEDGER,
        "the ledger drifted by {:+.3e}",
        r.drift
    );
    assert_eq!(r.correction_j, 0.0, "a push moved the ledger");
}

#[test]
fn without_settling_the_same_drop_takes_its_bounce_series() {
    let model = CollapseModel {
        settle: false,
        ..CollapseModel::default()
    };
    let r = drop(model);
    assert!(
        r.events > SETTLE_EVENTS,
        "with settling off the drop took {} events, within {SETTLE_EVENTS}: the test above would not catch a settle that does nothing",
        r.events
    );
}
