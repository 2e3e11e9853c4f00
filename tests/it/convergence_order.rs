//! Convergence order: halving dt divides the global error of the state (x, v) by 2^p, where
//! p is the method's order. The accuracy lab sweeps more than three decades of dt and fits p
//! over the finest samples of the asymptotic run, before the round-off floor; each fitted
//! order must lie within ±0.15
//! of theory: Euler 1, semi-implicit Euler 1, midpoint 2, RK4 4, velocity Verlet 2 (on the
//! drag fall, which is not periodic), and Yoshida's symplectic method 4 (on the Kepler
//! ellipse: drag would lower its order).

use crate::common;

use discs::integrators::Integrator;
use discs::lab::{self, problems::Problem};

/// Allowed distance of the fitted order from theory.
const ORDER_TOL: f64 = 0.15;

fn assert_order(problem: Problem, integrator: Integrator, theory: f64) {
    common::assert_fitted_order(problem, integrator, theory, ORDER_TOL);
}

#[test]
fn lecture_methods_converge_at_their_order_on_the_drag_fall() {
    for (integrator, theory) in [
        (Integrator::Euler, 1.0),
        (Integrator::SemiImplicitEuler, 1.0),
        (Integrator::Midpoint, 2.0),
        (Integrator::Rk4, 4.0),
        (Integrator::Verlet, 2.0),
    ] {
        assert_order(Problem::DragFall, integrator, theory);
    }
}

#[test]
fn yoshida_is_fourth_order_on_the_kepler_ellipse() {
    assert_order(Problem::Kepler, Integrator::Yoshida4, 4.0);
}

#[test]
fn rk4_and_verlet_keep_their_order_on_the_kepler_ellipse() {
    assert_order(Problem::Kepler, Integrator::Rk4, 4.0);
    assert_order(Problem::Kepler, Integrator::Verlet, 2.0);
}

#[test]
fn the_euler_methods_are_first_order_through_wall_bounces() {
    assert_order(Problem::Ball, Integrator::Euler, 1.0);
    assert_order(Problem::Ball, Integrator::SemiImplicitEuler, 1.0);
}

#[test]
fn dopri5_meets_a_tightening_tolerance() {
    // The user asks for an accuracy: each decade of tolerance must buy accuracy until
    // round-off, and the tightest must reach 1e-10 on the Kepler ellipse.
    let c = lab::convergence(Problem::Kepler, Integrator::Dopri5 { tolerance: 1e-9 });
    let errors: Vec<f64> = c.samples.iter().map(|s| s.state_error()).collect();
    let best = errors.iter().copied().fold(f64::INFINITY, f64::min);
    assert!(
        best < 1e-10,
        "dopri5's best error on Kepler is {best:.2e}; errors by tolerance {errors:?}"
    );
    assert!(
        errors.first().unwrap() > &(1e3 * best),
        "dopri5: loosening the tolerance from 1e-13 to 1e-2 should cost accuracy; errors {errors:?}"
    );
}
