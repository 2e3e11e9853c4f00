//! IAS15, the 15th-order adaptive Gauss–Radau integrator: on the Kepler ellipse (e = 0.6) it
//! keeps the energy at round-off for 10,000 orbits, its error growing like round-off's
//! random walk (exponent near ½, not 1 as for dopri5) at fewer than 2,000 force evaluations
//! per orbit; on the drag fall and the bouncing ball (walls located inside its steps) it is
//! at least as exact as dopri5, for fewer evaluations (on the drag fall at the ε that matches
//! dopri5's accuracy); and under drag, walls and contacts together the `collisions` pile keeps
//! its energy ledger at round-off.

use discs::integrators::{Integrator, DEFAULT_EPSILON};
use discs::lab::{self, bounce, dt_sweep, problems::Problem};

const IAS15: Integrator = Integrator::Ias15 {
    epsilon: DEFAULT_EPSILON,
};
const DOPRI5: Integrator = Integrator::Dopri5 {
    tolerance: discs::integrators::DEFAULT_TOLERANCE,
};

/// The largest |ΔE/E| allowed over the first 1,000 Kepler orbits, and over all 10,000: the
/// issue's goals, against 4.2e-7 for dopri5 and 2.9e-4 for Verlet at 10,000 orbits. Measured
/// 4.9e-15 and 2.0e-14. They hold because the disc's position is kept to the last bit of its
/// offset from the central pull: IAS15's forces see the step's start and the offsets from it
/// apart ([`discs::integrators::Rates::rate_near`]), and the world adds IAS15's increment and
/// its low part apart. Rounded at the box's scale (the centre sits at (5, 5) m) the same run
/// reached 1.9e-13 and 7.5e-13, so this test would catch that.
const ENERGY_1000_ORBITS: f64 = 2e-14;
const ENERGY_10000_ORBITS: f64 = 6e-14;
/// Force evaluations per Kepler orbit at the lab's frames ([`lab::IAS15_STEPS_PER_ORBIT`]).
const MAX_EVALUATIONS_PER_ORBIT: f64 = 2000.0;
/// The growth exponent of the largest error within orbit 100, 1,000 and 10,000 (the issue's
/// range; below orbit 100 the error is a few units of the last bit): Brouwer's ½.
const GROWTH_EXPONENT: std::ops::RangeInclusive<f64> = 0.3..=0.7;

#[test]
fn ias15_keeps_the_kepler_energy_at_round_off_for_ten_thousand_orbits() {
    let by_orbit = bounce::kepler_energy_by_orbit(IAS15, lab::IAS15_STEPS_PER_ORBIT, 10_000);
    assert_eq!(by_orbit.len(), 10_000, "the run stopped early");
    let worst = |orbits: usize| by_orbit[..orbits].iter().copied().fold(0.0, f64::max);
    assert!(
        worst(1000) <= ENERGY_1000_ORBITS,
        "max |ΔE/E| over 1,000 orbits is {:.2e} (allowed {ENERGY_1000_ORBITS:.1e})",
        worst(1000)
    );
    assert!(
        worst(10_000) <= ENERGY_10000_ORBITS,
        "max |ΔE/E| over 10,000 orbits is {:.2e} (allowed {ENERGY_10000_ORBITS:.1e})",
        worst(10_000)
    );
    let growth: Vec<(u64, f64)> = lab::GROWTH_ORBITS
        .iter()
        .filter(|&&n| n >= 100)
        .map(|&n| (n, by_orbit[n as usize - 1]))
        .collect();
    let p = lab::growth_exponent(&growth).expect("three finite points");
    assert!(
        GROWTH_EXPONENT.contains(&p),
        "growth exponent {p:.2} (within-orbit maxima {growth:?}); Brouwer's law is ½"
    );
    // The guard: dopri5, whose error grows linearly, fails the same exponent test.
    let dopri5: Vec<(u64, f64)> = bounce::kepler_energy_by_orbit(DOPRI5, 100, 1000)
        .iter()
        .enumerate()
        .filter(|(k, _)| [0, 9, 99, 999].contains(k))
        .map(|(k, &e)| (k as u64 + 1, e))
        .collect();
    let q = lab::growth_exponent(&dopri5).expect("four finite points");
    assert!(
        !GROWTH_EXPONENT.contains(&q),
        "dopri5's exponent {q:.2} passes the test meant to tell Brouwer from linear growth"
    );
}

#[test]
fn ias15_takes_fewer_than_two_thousand_evaluations_per_orbit() {
    let orbits = 20;
    let mut world = Problem::Kepler.world(
        IAS15,
        std::f64::consts::TAU / lab::IAS15_STEPS_PER_ORBIT as f64,
    );
    for _ in 0..orbits * lab::IAS15_STEPS_PER_ORBIT {
        world.step().expect("no blow-up");
    }
    let per_orbit = world.force_evaluations as f64 / orbits as f64;
    assert!(
        per_orbit <= MAX_EVALUATIONS_PER_ORBIT,
        "{per_orbit:.0} force evaluations per orbit (allowed {MAX_EVALUATIONS_PER_ORBIT})"
    );
}

#[test]
fn ias15_is_at_least_as_exact_as_dopri5_on_the_drag_fall_and_the_ball() {
    for problem in [Problem::DragFall, Problem::Ball] {
        let steps = dt_sweep::ADAPTIVE_STEPS;
        let (a, b) = (
            dt_sweep::measure(problem, IAS15, steps),
            dt_sweep::measure(problem, DOPRI5, steps),
        );
        let error = |s: &dt_sweep::Sample| s.position_error.max(s.velocity_error);
        assert!(
            error(&a) <= error(&b).max(ROUND_OFF),
            "{problem:?}: ias15's state error {:.2e} against dopri5's {:.2e}",
            error(&a),
            error(&b)
        );
        println!(
            "{problem:?}: ias15 {:.2e} in {} evaluations, dopri5 {:.2e} in {}",
            error(&a),
            a.force_evaluations,
            error(&b),
            b.force_evaluations
        );
        if problem == Problem::Ball {
            // The walls locate each bounce on IAS15's recorded path: 160 evaluations. Had
            // each trial time been integrated afresh, as for the other methods, it would be
            // 2,240, more than dopri5's 1,960.
            assert!(
                a.force_evaluations < b.force_evaluations,
                "Ball: ias15 takes {} evaluations, dopri5 {}",
                a.force_evaluations,
                b.force_evaluations
            );
        }
    }
}

#[test]
fn on_the_drag_fall_ias15_is_as_exact_as_dopri5_for_fewer_evaluations() {
    // The work-precision comparison: dopri5 at its default tolerance against IAS15 at the
    // ε that matches its accuracy most cheaply. (At the default ε IAS15 is far more exact,
    // 4.9e-15 against 1.7e-11, and takes more: 1,151 against 778.)
    let steps = dt_sweep::ADAPTIVE_STEPS;
    let error = |s: &dt_sweep::Sample| s.position_error.max(s.velocity_error);
    let dopri5 = dt_sweep::measure(Problem::DragFall, DOPRI5, steps);
    let cheapest = [1e-2, 1e-4, 1e-6, 1e-8, DEFAULT_EPSILON]
        .iter()
        .map(|&epsilon| dt_sweep::measure(Problem::DragFall, Integrator::Ias15 { epsilon }, steps))
        .filter(|s| error(s) <= error(&dopri5))
        .min_by_key(|s| s.force_evaluations)
        .expect("some ε is as exact as dopri5");
    assert!(
        cheapest.force_evaluations < dopri5.force_evaluations,
        "ias15 needs {} evaluations for {:.2e}, dopri5 {} for {:.2e}",
        cheapest.force_evaluations,
        error(&cheapest),
        dopri5.force_evaluations,
        error(&dopri5)
    );
}

/// State errors below this are round-off, where "at least as exact" is a coin toss.
const ROUND_OFF: f64 = 1e-14;

#[test]
fn ias15_keeps_the_ledger_of_a_pile_under_gravity() {
    let run = lab::many_discs(IAS15, 1e-3);
    assert!(
        run.final_drift.abs() <= PILE_DRIFT,
        "collisions with ias15: final drift {:+.2e} (allowed {PILE_DRIFT:.0e})",
        run.final_drift
    );
    assert!(
        run.contacts_per_step > 1.0,
        "only {:.2} contacts per step; the test would not exercise contacts",
        run.contacts_per_step
    );
}

/// The `collisions` pile's drift with IAS15 (Verlet, exact under gravity, reads 1e-16).
const PILE_DRIFT: f64 = 1e-12;

#[test]
fn two_discs_from_one_state_each_bounce_on_their_own_path() {
    // Two discs start at the same place and speed, but differ in mass, so drag slows them
    // differently; both reach the floor in the first step. Each must end as it would alone:
    // the walls may answer a disc from its own recorded path only, not from the other's.
    // (The lecture's walls take one path per step from the step's start, the state both
    // discs share, so a path kept for the wrong disc would be used there.)
    use discs::forces::{Body, ForceSet, Gravity, StokesDrag};
    use discs::simulate::{simulate, Schedule};
    use discs::store::Discs;
    use discs::walls::{WallModel, Walls};
    use discs::world::World;
    use glam::DVec2;
    let forces = ForceSet {
        gravity: Some(Gravity { g_m_s2: 9.81 }),
        drag: Some(StokesDrag {
            viscosity_pa_s: 0.5,
        }),
        central: None,
    };
    let (pos, vel) = (DVec2::new(5.0, 0.3), DVec2::new(0.0, -2.0));
    let bodies = [
        Body {
            mass_kg: 1.0,
            radius_m: 0.25,
        },
        Body {
            mass_kg: 0.2,
            radius_m: 0.25,
        },
    ];
    let schedule = Schedule {
        steps: 3,
        log_every: 3,
    };
    for model in [WallModel::Exact, WallModel::Lecture] {
        let world = |discs: Discs| {
            let walls = Walls {
                width_m: 10.0,
                height_m: 10.0,
                model,
            };
            World::new(discs, forces.clone(), walls, IAS15, 0.1)
        };
        let alone: Vec<DVec2> = bodies
            .iter()
            .map(|&b| {
                let mut discs = Discs::default();
                discs.push(pos, vel, b, [255, 255, 255]);
                let mut w = world(discs);
                simulate("alone", &mut w, schedule, &mut ()).expect("runs");
                w.discs.vel_m_s[0]
            })
            .collect();
        let mut discs = Discs::default();
        for b in bodies {
            discs.push(pos, vel, b, [255, 255, 255]);
        }
        let mut w = world(discs);
        simulate("together", &mut w, schedule, &mut ()).expect("runs");
        for (k, expected) in alone.iter().enumerate() {
            let got = w.discs.vel_m_s[w.discs.slot_of(k as u32).expect("disc")];
            assert_eq!(
                got, *expected,
                "{model:?} walls: disc {k} ends at {got} m/s together, {expected} m/s alone"
            );
        }
        assert_ne!(alone[0], alone[1], "the two discs should end apart");
    }
}
