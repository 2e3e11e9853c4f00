//! Long-time energy on a Kepler ellipse (e = 0.6), over 100 orbits at 1000 steps per orbit.
//!
//! Symplectic methods conserve a nearby "shadow" energy, so their energy error oscillates
//! (peaking at each pericentre) without growing: its largest value within orbit 100 must be
//! within 10% of its largest value within orbit 10. RK4 is not symplectic, but its
//! dissipation is tiny: the relative energy error must stay below 1e-6 over all 100 orbits.
//! Explicit Euler's energy grows without bound, and the lab must flag it. Over 10,000 orbits
//! the growth study fits an exponent of about 0 to a bounded method (Verlet) and about 1 to
//! a linearly growing one (dopri5).

use discs::integrators::Integrator;
use discs::lab::{self, bounce};

/// Allowed growth of a symplectic method's per-orbit energy error from orbit 10 to 100.
const BOUNDED_GROWTH: f64 = 0.10;
/// RK4's allowed relative energy error over the whole run.
const RK4_ENERGY: f64 = 1e-6;

fn energy_by_orbit(integrator: Integrator) -> Vec<f64> {
    let errors =
        bounce::kepler_energy_by_orbit(integrator, lab::LONG_STEPS_PER_ORBIT, lab::LONG_ORBITS);
    assert_eq!(
        errors.len() as u64,
        lab::LONG_ORBITS,
        "{integrator} did not finish 100 orbits"
    );
    errors
}

#[test]
fn symplectic_energy_error_is_bounded() {
    for integrator in [
        Integrator::SemiImplicitEuler,
        Integrator::Verlet,
        Integrator::Yoshida4,
    ] {
        let e = energy_by_orbit(integrator);
        let growth = e[99] / e[9] - 1.0;
        assert!(
            growth < BOUNDED_GROWTH,
            "{integrator}: energy error {:.3e} in orbit 10, {:.3e} in orbit 100 (growth {:+.1}%), allowed {}%",
            e[9],
            e[99],
            100.0 * growth,
            100.0 * BOUNDED_GROWTH
        );
        assert!(
            !bounce::energy_grows(&e),
            "{integrator}: the lab flags it as growing"
        );
    }
}

#[test]
fn rk4_energy_error_stays_below_1e_6() {
    let e = energy_by_orbit(Integrator::Rk4);
    let worst = e.iter().copied().fold(0.0, f64::max);
    assert!(
        worst < RK4_ENERGY,
        "RK4's relative energy error reached {worst:.3e}, allowed {RK4_ENERGY:e}"
    );
}

#[test]
fn explicit_euler_is_flagged() {
    let e = bounce::kepler_energy_by_orbit(
        Integrator::Euler,
        lab::LONG_STEPS_PER_ORBIT,
        lab::LONG_ORBITS,
    );
    assert!(
        bounce::energy_grows(&e),
        "explicit Euler's energy errors by orbit {e:?} were not flagged as growing"
    );
    let (at_10, last) = (e[9], *e.last().unwrap());
    assert!(
        last > 10.0 * at_10,
        "explicit Euler should grow by far more than 10%: {at_10:.3e} → {last:.3e}"
    );
}

/// The growth study's fitted exponent of a bounded method, at most (about 0).
const BOUNDED_EXPONENT: f64 = 0.1;
/// The band for a method whose energy error grows linearly (exponent about 1).
const LINEAR_EXPONENT: std::ops::RangeInclusive<f64> = 0.9..=1.1;

#[test]
fn the_growth_study_tells_bounded_from_linear_over_ten_thousand_orbits() {
    // Verlet's error is bounded (exponent 0); dopri5's, a fixed tolerance per sub-step
    // without symplecticity, grows linearly (exponent 1) from orbit 1 to orbit 10,000.
    let verlet = lab::long_run(Integrator::Verlet);
    let dopri5 = lab::long_run(Integrator::Dopri5 {
        tolerance: discs::integrators::DEFAULT_TOLERANCE,
    });
    for r in [&verlet, &dopri5] {
        assert_eq!(
            r.growth.len(),
            lab::GROWTH_ORBITS.len(),
            "{}: the run ended early: {:?}",
            r.integrator,
            r.growth
        );
    }
    let p = verlet.growth_exponent.expect("fitted");
    assert!(
        p.abs() <= BOUNDED_EXPONENT,
        "verlet: growth exponent {p:.3} (|p| ≤ {BOUNDED_EXPONENT}); {:?}",
        verlet.growth
    );
    let p = dopri5.growth_exponent.expect("fitted");
    assert!(
        LINEAR_EXPONENT.contains(&p),
        "dopri5: growth exponent {p:.3}, expected in {LINEAR_EXPONENT:?}; {:?}",
        dopri5.growth
    );
}
