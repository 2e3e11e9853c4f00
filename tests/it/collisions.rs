//! Disc–disc collisions (the lecture's task 4). An impulse along the contact normal,
//! J = −(1 + e)(v_rel·n)/(1/m₁ + 1/m₂), must give the textbook outcome: normal velocities
//! v₁' = (m₁v₁ + m₂v₂ − m₂e(v₁ − v₂))/(m₁ + m₂) and v₂' = (m₁v₁ + m₂v₂ + m₁e(v₁ − v₂))/(m₁ + m₂),
//! tangential velocities unchanged, for head-on and oblique impacts, equal and unequal masses
//! (up to 10⁶ : 1), e = 1 and e < 1. A Newton's cradle must pass the motion down the line;
//! momentum must be conserved to 1e-12 over 10⁵ collisions; the e = 1 gas must keep its
//! energy; a fast disc must not pass through another; overlaps after a step must stay shallow;
//! and a dense packing must settle under gravity without exploding, its lost energy all in
//! E_diss (the ledger closes to 1e-9).

use crate::common;

use discs::collide::Collisions;
use discs::forces::{Body, ForceSet, Gravity};
use discs::integrators::Integrator;
use discs::law::ContactLaw;
use discs::simulate::{simulate, Schedule};
use discs::store::Discs;
use discs::walls::{WallModel, Walls};
use discs::world::World;
use glam::DVec2;

/// Allowed relative error of a post-collision velocity against the textbook formula.
const OUTCOME_REL: f64 = 1e-12;
/// Allowed |Σ Δp| over the whole run, relative to Σ m·|v|.
const MOMENTUM_REL: f64 = 1e-12;
/// Allowed relative energy drift of the elastic gas.
const GAS_ENERGY_REL: f64 = 1e-10;
/// Deepest overlap allowed after any step, as a fraction of the smaller radius. The contact
/// stage removes every overlap it finds; what remains comes from pushes into third discs and
/// is resolved in the next step.
const MAX_OVERLAP_FRACTION: f64 = 0.05;
/// |drift| of E_kin + E_pot + E_diss allowed for the settling e = 0.5 packing: Verlet is exact
/// under gravity, so the ledger closes to round-off when every contact is resolved at its time.
const PACKING_LEDGER: f64 = 1e-9;

fn two_discs(m: [f64; 2], r: [f64; 2], pos: [DVec2; 2], vel: [DVec2; 2], e: f64) -> World {
    let mut discs = Discs::default();
    for k in 0..2 {
        discs.push(
            pos[k],
            vel[k],
            Body {
                mass_kg: m[k],
                radius_m: r[k],
            },
            [255, 255, 255],
        );
    }
    colliding(discs, e)
}

/// Force-free discs colliding with restitution `e` in a 100 m box, with Verlet at dt = 1 ms.
fn colliding(discs: Discs, e: f64) -> World {
    let walls = Walls {
        width_m: 100.0,
        height_m: 100.0,
        model: WallModel::Exact,
    };
    let mut w = World::new(discs, ForceSet::default(), walls, Integrator::Verlet, 1e-3);
    w.law = ContactLaw::with_restitution(e);
    w.collisions = Some(Collisions::new());
    w
}

/// Textbook velocities after impact along `n`.
fn textbook(m: [f64; 2], v: [DVec2; 2], n: DVec2, e: f64) -> [DVec2; 2] {
    let (u1, u2) = (v[0].dot(n), v[1].dot(n));
    let p = m[0] * u1 + m[1] * u2;
    let w1 = (p - m[1] * e * (u1 - u2)) / (m[0] + m[1]);
    let w2 = (p + m[0] * e * (u1 - u2)) / (m[0] + m[1]);
    [v[0] + n * (w1 - u1), v[1] + n * (w2 - u2)]
}

fn check_outcome(m: [f64; 2], e: f64, impact_parameter_m: f64) {
    let r = [0.5, 0.3];
    let v = [DVec2::new(2.0, 0.0), DVec2::new(-1.0, 0.0)];
    let pos = [
        DVec2::new(40.0, 50.0),
        DVec2::new(45.0, 50.0 + impact_parameter_m),
    ];
    let mut w = two_discs(m, r, pos, v, e);
    // Contact normal for straight-line motion: where |d0 + v_rel·t| first equals R1 + R2.
    let (d0, rel, reach) = (pos[1] - pos[0], v[1] - v[0], r[0] + r[1]);
    let (a, b, c) = (
        rel.length_squared(),
        d0.dot(rel),
        d0.length_squared() - reach * reach,
    );
    let t = (-b - (b * b - a * c).sqrt()) / a;
    let n = (d0 + rel * t).normalize();
    simulate(
        "pair",
        &mut w,
        Schedule {
            steps: 3000,
            log_every: 3000,
        },
        &mut (),
    )
    .expect("no blow-up");
    let expected = textbook(m, v, n, e);
    for (k, (got, want)) in w.discs.vel_m_s.iter().zip(expected).enumerate() {
        let rel_err = (*got - want).length() / v[0].length();
        assert!(
            rel_err < OUTCOME_REL,
            "masses {m:?}, e = {e}, impact parameter {impact_parameter_m} m: disc {k} moves at {got:?}, textbook {want:?} (off by {rel_err:.2e})"
        );
    }
}

#[test]
fn head_on_and_oblique_collisions_match_the_textbook() {
    for m in [[1.0, 1.0], [1.0, 3.0], [1e6, 1.0], [1.0, 1e6]] {
        for e in [1.0, 0.5, 0.0] {
            for b in [0.0, 0.3, 0.7] {
                check_outcome(m, e, b);
            }
        }
    }
}

#[test]
fn newtons_cradle_passes_the_motion_down_the_line() {
    let n = 5;
    let r = 0.5;
    let mut discs = Discs::default();
    for k in 0..n {
        let x = 40.0 + 2.0 * r * k as f64;
        let v = if k == 0 {
            DVec2::new(1.0, 0.0)
        } else {
            DVec2::ZERO
        };
        let x = if k == 0 { x - 0.1 } else { x };
        discs.push(
            DVec2::new(x, 50.0),
            v,
            Body {
                mass_kg: 1.0,
                radius_m: r,
            },
            [255, 255, 255],
        );
    }
    let mut w = colliding(discs, 1.0);
    simulate(
        "cradle",
        &mut w,
        Schedule {
            steps: 1000,
            log_every: 1000,
        },
        &mut (),
    )
    .expect("no blow-up");
    let v: Vec<f64> = w.discs.vel_m_s.iter().map(|v| v.x).collect();
    for (k, vx) in v.iter().enumerate() {
        let expected = if k == n - 1 { 1.0 } else { 0.0 };
        assert!(
            (vx - expected).abs() < 1e-9,
            "cradle: disc {k} moves at {vx} m/s, expected {expected}; all {v:?}"
        );
    }
}

#[test]
fn momentum_is_conserved_over_a_hundred_thousand_collisions() {
    let mut scene = common::scene("gas", |p| {
        p.n_discs = 2000;
        p.area_fraction = Some(0.35);
        p.speed_m_s = 5.0;
        p.duration_s = 3.0;
        p.log_every = Some(1000);
    });
    scene.simulate(&mut ()).expect("no blow-up");
    let w = &scene.runs[0].world;
    let c = w.collisions.as_ref().expect("gas collides");
    let scale: f64 = w
        .discs
        .vel_m_s
        .iter()
        .zip(&w.discs.mass_kg)
        .map(|(v, m)| v.length() * m)
        .sum();
    let drift = c.stats.momentum_change_kg_m_s.length() / scale;
    assert!(
        c.stats.total_contacts >= 100_000,
        "only {} contacts; the test needs 10⁵",
        c.stats.total_contacts
    );
    assert!(drift < MOMENTUM_REL, "after {} contacts the contact stage changed momentum by {drift:.2e} of Σm|v|, allowed {MOMENTUM_REL:e}", c.stats.total_contacts);
}

#[test]
fn the_elastic_gas_keeps_its_energy_and_overlaps_stay_shallow() {
    let mut scene = common::scene("gas", |p| {
        p.n_discs = 400;
        p.area_fraction = Some(0.3);
        p.speed_m_s = 3.0;
        p.duration_s = 10.0;
        p.log_every = Some(20);
    });
    let mut watch = common::OverlapWatch::default();
    scene.simulate(&mut watch).expect("no blow-up");
    assert!(
        watch.max_drift < GAS_ENERGY_REL,
        "the e = 1 gas drifted by {:.2e}, allowed {GAS_ENERGY_REL:e}",
        watch.max_drift
    );
    assert!(
        watch.deepest < MAX_OVERLAP_FRACTION,
        "an overlap of {:.3} of the smaller radius, allowed {MAX_OVERLAP_FRACTION}",
        watch.deepest
    );
}

#[test]
fn a_fast_disc_does_not_pass_through_another() {
    // 2000 m/s at dt = 1 ms: 2 m per step, four diameters of the target.
    let v = [DVec2::new(2000.0, 0.0), DVec2::ZERO];
    let mut w = two_discs(
        [1.0, 1.0],
        [0.25, 0.25],
        [DVec2::new(10.0, 50.0), DVec2::new(50.0, 50.0)],
        v,
        1.0,
    );
    simulate(
        "fast",
        &mut w,
        Schedule {
            steps: 25,
            log_every: 25,
        },
        &mut (),
    )
    .expect("no blow-up");
    let vx: Vec<f64> = w.discs.vel_m_s.iter().map(|v| v.x).collect();
    assert!(
        (vx[0]).abs() < 1e-9 && (vx[1] - 2000.0).abs() < 1e-6,
        "the fast disc passed through: velocities {vx:?}"
    );
}

#[test]
fn a_dense_packing_settles_under_gravity_without_exploding() {
    // Equal discs on a hexagonal lattice covering 70% of the lower box, e = 0.5, g = 9.81.
    let (r, fraction) = (0.1, 0.7);
    let spacing = r * (2.0 * std::f64::consts::PI / (3f64.sqrt() * fraction)).sqrt();
    let (w_m, h_m) = (6.0, 6.0);
    let mut discs = Discs::default();
    let mut row = 0;
    loop {
        let y = r + row as f64 * spacing * 3f64.sqrt() / 2.0;
        if y > 0.6 * h_m {
            break;
        }
        let offset = if row % 2 == 0 { 0.0 } else { spacing / 2.0 };
        let mut x = r + offset;
        while x <= w_m - r {
            discs.push(
                DVec2::new(x, y),
                DVec2::ZERO,
                Body {
                    mass_kg: 1.0,
                    radius_m: r,
                },
                [255, 255, 255],
            );
            x += spacing;
        }
        row += 1;
    }
    let n = discs.len();
    let forces = ForceSet {
        gravity: Some(Gravity { g_m_s2: 9.81 }),
        ..ForceSet::default()
    };
    // The rest speed the scenes use under gravity with e < 1, against inelastic collapse.
    let rest_speed_m_s = discs::law::REST_SPEED_PER_G_DT * 9.81 * 1e-3;
    let walls = Walls {
        width_m: w_m,
        height_m: h_m,
        model: WallModel::Exact,
    };
    let mut world = World::new(discs, forces, walls, Integrator::Verlet, 1e-3);
    world.law = ContactLaw::with_restitution(0.5).with_rest_speed(rest_speed_m_s);
    world.collisions = Some(Collisions::new());
    let e0 = world.energy().mechanical_j();
    let ledger0 = world.energy();
    let mut watch = common::OverlapWatch::default();
    simulate(
        "packing",
        &mut world,
        Schedule {
            steps: 3000,
            log_every: 100,
        },
        &mut watch,
    )
    .expect("settles without blowing up");
    let e = world.energy().mechanical_j();
    assert!(
        e <= e0 * (1.0 + 1e-3),
        "{n} packed discs gained energy: {e0:.3} J → {e:.3} J"
    );
    // The ledger: what the pile lost is all in E_diss, with no push left to hide anything.
    let drift = world.energy().drift_from(&ledger0);
    let c = world.collisions.as_ref().expect("collides");
    assert!(
        drift.abs() <= PACKING_LEDGER,
        "{n} packed discs: drift {drift:e} (goal {PACKING_LEDGER:e}) after losing {:.3} of E0, \
         with {} overlaps left to the next step (deepest {:e} of a radius)",
        1.0 - e / e0,
        c.stats.overlaps_left,
        c.stats.deepest_overlap
    );
    assert!(
        1.0 - e / e0 > 0.01,
        "the packing lost only {:e} of its energy: the test proves nothing",
        1.0 - e / e0
    );
    let correction = world.energy().correction_j / ledger0.total_j();
    assert!(
        correction.abs() <= PACKING_LEDGER,
        "{n} packed discs: pushes changed E_pot by {correction:e} of E0 (goal {PACKING_LEDGER:e})"
    );
    let fastest = world
        .discs
        .vel_m_s
        .iter()
        .map(|v| v.length())
        .fold(0.0, f64::max);
    assert!(
        fastest < 2.0,
        "{n} packed discs: a disc moves at {fastest:.2} m/s after 3 s; the pile did not settle"
    );
    assert!(
        watch.deepest < 0.5,
        "{n} packed discs: overlap of {:.2} of a radius",
        watch.deepest
    );
}
