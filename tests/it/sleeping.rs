//! Sleeping discs end a settled inelastic pile's cost without touching its ledger:
//! - a pile that settles (e = 0.5 under gravity) ends with at least 95% of its discs asleep,
//!   no overlap deeper than 1e-3 of a radius, a correction of exactly 0 and |drift| ≤ 1e-9,
//!   and the same pile with sleeping off fails on its share asleep, so the check can fail;
//! - a ball dropped on a sleeping pile wakes the discs it strikes, the ledger closes to 1e-9
//!   over the impact, and its rebound matches the same drop, from the same state a step
//!   before the blow, with the pile awake and sleeping off, to the 1e-2 m that one step of
//!   free fall of the struck disc allows, while a pile that no blow wakes misses it by far;
//! - a disc at the top of its flight never sleeps, and elastic piles never sleep;
//! - whether a disc sleeps never depends on how the neighbour list was kept;
//! - sleeping off is today's contact stage bit for bit (the golden fingerprint's `-awake`
//!   rows).

use crate::common;

use discs::collide::Collisions;
use discs::forces::{Body, ForceSet, Gravity};
use discs::integrators::Integrator;
use discs::law::ContactLaw;
use discs::simulate::{Frame, Observer};
use discs::store::Discs;
use discs::walls::{WallModel, Walls};
use discs::world::World;
use glam::DVec2;

/// Share of a settled pile's discs that must be asleep at the end.
const ASLEEP_SHARE: f64 = 0.95;
/// Deepest overlap a settling pile may show at any frame, as a fraction of the smaller radius.
const DEEPEST_OVERLAP: f64 = 1e-3;
/// The |drift| a settled pile may end with, and the ledger's closure over an impact, relative
/// to |E0|.
const LEDGER: f64 = 1e-9;
/// How closely the rebound of a ball dropped on a sleeping pile must match the same drop on
/// the pile awake, in metres. A hard disc under gravity is at rest only at the instant of a
/// contact, so the awake pile's struck disc falls freely for up to a step before the blow and
/// meets it up to g·dt (1e-2 m/s) faster: that moves this rebound by 2.3e-3 m. A sleeping
/// disc that the blow failed to wake sends the ball back 0.8 m higher.
const REBOUND_M: f64 = 1e-2;

/// g in m/s², and the step.
const G_M_S2: f64 = 9.81;
const DT_S: f64 = 1e-3;

/// The `collisions` pile at N = 600 and e = 0.5, settled for 3 s (it is at rest by about
/// 2 s), with `sleep_speed_m_s` (`None`: the default, the rest speed). Every failed goal of a
/// settled pile, in words; empty when it meets them all.
fn settled_pile_failures(sleep_speed_m_s: Option<f64>) -> Vec<String> {
    let mut scene = common::scene("collisions", |p| {
        p.n_discs = 600;
        p.restitution = 0.5;
        p.duration_s = 3.0;
        p.log_every = Some(10);
        p.sleep_speed_m_s = sleep_speed_m_s;
    });
    let mut watch = common::OverlapWatch::default();
    scene.simulate(&mut watch).expect("no blow-up");
    let d = &scene.runs[0].world.discs;
    let asleep = d.sleeping() as f64 / d.len() as f64;
    let mut failures = Vec::new();
    if asleep < ASLEEP_SHARE {
        failures.push(format!(
            "{:.1}% of the discs asleep, below {}%",
            100.0 * asleep,
            100.0 * ASLEEP_SHARE
        ));
    }
    if watch.deepest > DEEPEST_OVERLAP {
        failures.push(format!(
            "an overlap of {:.2e} of a radius, above {DEEPEST_OVERLAP:e}",
            watch.deepest
        ));
    }
    if watch.correction != 0.0 {
        failures.push(format!(
            "a correction of {:+.3e}, not exactly 0",
            watch.correction
        ));
    }
    if watch.drift.abs() > LEDGER {
        failures.push(format!("a drift of {:+.3e}, above {LEDGER:e}", watch.drift));
    }
    failures
}

#[test]
fn a_pile_that_settles_falls_asleep_without_a_push() {
    let failures = settled_pile_failures(None);
    assert!(failures.is_empty(), "the settled pile has {failures:?}");
}

#[test]
fn the_settled_pile_check_fails_with_sleeping_off() {
    // The same pile awake to the end: it settles without a push too (the TC rule over a
    // sliding window leaves no overlap to push), but no disc sleeps, so it fails on its share
    // asleep. If sleeping did nothing, the test above would fail the same way.
    let failures = settled_pile_failures(Some(0.0));
    assert!(
        failures.iter().any(|f| f.contains("asleep")),
        "with sleeping off the pile should fail on its share asleep, but has {failures:?}"
    );
}

/// A box 2 m wide and 6 m high, walls and contacts with e = 0.5 and the rest speed the scenes
/// use under gravity, sleeping at the rest speed: `discs` in it.
fn inelastic_box(discs: Discs) -> World {
    let rest_speed_m_s = discs::law::REST_SPEED_PER_G_DT * G_M_S2 * DT_S;
    let walls = Walls {
        width_m: 2.0,
        height_m: 6.0,
        model: WallModel::Exact,
    };
    let forces = ForceSet {
        gravity: Some(Gravity { g_m_s2: G_M_S2 }),
        ..ForceSet::default()
    };
    let mut w = World::new(discs, forces, walls, Integrator::Verlet, DT_S);
    w.law = ContactLaw::with_restitution(0.5)
        .with_rest_speed(rest_speed_m_s)
        .with_sleep(rest_speed_m_s);
    w.collisions = Some(Collisions::new());
    w
}

/// Three rows of nine discs of radius 0.1 m on the floor, a hair apart, and last a ball of the
/// same size at rest 4 m up, nearly over the middle disc of the top row.
fn pile_and_ball() -> World {
    let mut d = Discs::default();
    let body = Body {
        mass_kg: 1.0,
        radius_m: 0.1,
    };
    for row in 0..3 {
        for col in 0..9 {
            let x = 0.12 + 0.2005 * f64::from(col) + 0.1 * f64::from(row % 2);
            let y = 0.1 + 0.1735 * f64::from(row) + 1e-3;
            d.push(DVec2::new(x, y), DVec2::ZERO, body, [200, 200, 200]);
        }
    }
    d.push(DVec2::new(0.925, 4.0), DVec2::ZERO, body, [255, 80, 80]);
    inelastic_box(d)
}

/// Step `w` until its last disc (the ball) has bounced and reached the top of its rebound;
/// that height.
fn rebound_apex_m(w: &mut World) -> f64 {
    let ball = w.discs.len() - 1;
    let mut rising = false;
    for _ in 0..2000 {
        w.step().expect("no blow-up");
        let k = w.discs.slot_of(ball as u32).expect("the ball");
        let vy = w.discs.vel_m_s[k].y;
        if vy > 0.0 {
            rising = true;
        } else if rising {
            return w.discs.pos_m[k].y;
        }
    }
    panic!("the ball never rebounded");
}

#[test]
fn a_ball_dropped_on_a_sleeping_pile_wakes_it_and_rebounds_as_from_an_awake_one() {
    let mut w = pile_and_ball();
    let pile = w.discs.len() - 1;
    let e0 = w.energy().total_j().abs();
    // Fall until the ball is a step above the pile's top: the pile has long settled.
    while w.discs.pos_m[pile].y > 0.1 + 2.0 * 0.1735 + 0.1 + 0.1 + 0.012 {
        w.step().expect("no blow-up");
    }
    assert_eq!(
        w.discs.sleeping(),
        pile,
        "the pile should be asleep before the ball arrives"
    );
    let before_j = w.energy().total_j();
    // The same drop from this moment, the pile awake and sleeping off.
    let mut awake = w.clone();
    awake.discs.asleep.fill(false);
    awake.law.sleep_speed_m_s = 0.0;
    // And the fault the test must catch: a pile that no blow wakes, struck as a wall.
    let mut unwakeable = w.clone();
    unwakeable.law.wake_speed_m_s = f64::INFINITY;
    let woken_before = w.collisions.as_ref().map_or(0, |c| c.stats.woken);
    let apex_m = rebound_apex_m(&mut w);
    let apex_awake_m = rebound_apex_m(&mut awake);
    let apex_unwakeable_m = rebound_apex_m(&mut unwakeable);
    assert!(
        (apex_unwakeable_m - apex_awake_m).abs() > 10.0 * REBOUND_M,
        "a pile that is never woken rebounds the ball to {apex_unwakeable_m} m, too close to the \
         awake pile's {apex_awake_m} m for this test to tell them apart"
    );
    let woken = w.collisions.as_ref().map_or(0, |c| c.stats.woken) - woken_before;
    assert!(woken > 0, "the ball's blow woke no disc");
    let closure = (w.energy().total_j() - before_j) / e0;
    assert!(
        closure.abs() <= LEDGER,
        "the ledger moved by {closure:+.3e} of |E0| over the impact (at most {LEDGER:e})"
    );
    assert_eq!(w.correction_j, 0.0, "the impact needed a push");
    assert!(
        (apex_m - apex_awake_m).abs() <= REBOUND_M,
        "the ball rebounded to {apex_m} m off the sleeping pile and {apex_awake_m} m off the \
         awake one: {:.2e} m apart (at most {REBOUND_M:e})",
        (apex_m - apex_awake_m).abs()
    );
}

#[test]
fn a_disc_at_the_top_of_its_flight_is_not_put_to_sleep() {
    let body = Body {
        mass_kg: 1.0,
        radius_m: 0.1,
    };
    let mut d = Discs::default();
    // Thrown up from the floor: 2.5 m/s rises 0.32 m, and stands still at the top.
    d.push(
        DVec2::new(1.0, 0.1),
        DVec2::new(0.0, 2.5),
        body,
        [255, 255, 255],
    );
    let mut w = inelastic_box(d);
    let (mut apexes, mut slept_at) = (0, None);
    let mut last_vy = 2.5;
    for step in 0..5000 {
        w.step().expect("no blow-up");
        let (y, vy) = (w.discs.pos_m[0].y, w.discs.vel_m_s[0].y);
        if last_vy > 0.0 && vy <= 0.0 && y > 0.1 + 0.01 {
            apexes += 1;
        }
        last_vy = vy;
        if w.discs.is_asleep(0) {
            assert!(
                y - 0.1 < 1e-3,
                "the disc fell asleep {:.3e} m above the floor at step {step}",
                y - 0.1
            );
            slept_at.get_or_insert(step);
        }
    }
    assert!(
        apexes >= 3,
        "only {apexes} flights were watched at their top"
    );
    // Not passing vacuously: the same disc does sleep once it lies on the floor.
    assert!(
        slept_at.is_some(),
        "the disc never fell asleep on the floor"
    );
}

#[test]
fn elastic_piles_never_sleep() {
    let mut scene = common::scene("collisions", |p| {
        p.duration_s = 2.0;
        p.log_every = Some(100);
        // Asked to sleep, an elastic pile still has nothing to lose.
        p.sleep_speed_m_s = Some(1.0);
    });
    assert_eq!(scene.params.restitution, 1.0);
    let mut most = 0;
    struct Most<'a>(&'a mut usize);
    impl Observer for Most<'_> {
        fn frame(&mut self, f: &Frame<'_>) -> anyhow::Result<()> {
            *self.0 = (*self.0).max(f.world.discs.sleeping());
            Ok(())
        }
    }
    scene.simulate(&mut Most(&mut most)).expect("no blow-up");
    assert_eq!(most, 0, "{most} discs of an elastic pile fell asleep");
}

#[test]
fn whether_a_disc_sleeps_does_not_depend_on_how_the_neighbour_list_was_kept() {
    // The same e = 0.5 pile twice, once keeping the list through steps in which a few discs
    // left its reach (their partners found in the grid) and once building it again at every
    // such step: which discs sleep, and so every state, must agree bit for bit. Asking the
    // list which discs touch, the first differed at step 2,312, where a disc out of the
    // list's reach missed a support it touched.
    let pile = || {
        common::scene("collisions", |p| {
            p.n_discs = 1000;
            p.restitution = 0.5;
        })
        .runs
        .remove(0)
        .world
    };
    let (mut kept, mut rebuilt) = (pile(), pile());
    rebuilt
        .collisions
        .as_mut()
        .expect("collides")
        .settings
        .stray_search_limit = 0.0;
    for step in 1..=3000 {
        kept.step().expect("no blow-up");
        rebuilt.step().expect("no blow-up");
        let (a, b) = (&kept.discs, &rebuilt.discs);
        assert!(
            a.pos_m == b.pos_m && a.vel_m_s == b.vel_m_s && a.asleep == b.asleep,
            "step {step}: the two lists disagree on {} discs ({} and {} asleep)",
            (0..a.len())
                .filter(|&k| a.pos_m[k] != b.pos_m[k] || a.asleep[k] != b.asleep[k])
                .count(),
            a.sleeping(),
            b.sleeping()
        );
    }
    let searched = kept
        .collisions
        .as_ref()
        .map_or(0, |c| c.stats.searched_paths);
    assert!(
        searched > 0,
        "no path left the list's reach: the test proves nothing"
    );
    assert!(
        kept.discs.sleeping() > 900,
        "only {} discs fell asleep",
        kept.discs.sleeping()
    );
}
