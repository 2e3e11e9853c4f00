//! Free fall: under uniform gravity alone the exact motion is p(t) = p0 + v0·t + g·t²/2.
//!
//! Midpoint, RK4 and velocity Verlet are exact for constant acceleration, so they must match
//! the parabola to round-off at any dt. Explicit Euler is first order: it falls too slowly,
//! ending exactly g·t·dt/2 above the parabola (the lecture's loop moves with the velocity
//! from the start of each step), and semi-implicit Euler ends the same distance below it;
//! halving dt halves the error.

use crate::common;

use discs::forces::{Body, ForceSet, Gravity};
use discs::integrators::Integrator;
use glam::DVec2;

/// Relative round-off allowed for the exact methods after 1000 steps.
const ROUND_OFF_REL: f64 = 1e-12;
/// Allowed deviation of the measured first-order error from g·t·dt/2, relative.
const EULER_ERROR_REL: f64 = 1e-9;
/// Allowed deviation of the measured convergence order from theory.
const ORDER_TOL: f64 = 0.05;

const G_M_S2: f64 = 9.81;
const P0_M: DVec2 = DVec2::new(5000.0, 5000.0);
const V0_M_S: DVec2 = DVec2::new(3.0, 20.0);
const T_S: f64 = 10.0;

fn fall(integrator: Integrator, dt_s: f64) -> DVec2 {
    let forces = ForceSet {
        gravity: Some(Gravity { g_m_s2: G_M_S2 }),
        ..ForceSet::default()
    };
    let body = Body {
        mass_kg: 2.0,
        radius_m: 0.5,
    };
    let world = common::lone_disc_after(forces, integrator, dt_s, T_S, P0_M, V0_M_S, body);
    world.discs.pos_m[0]
}

fn exact() -> DVec2 {
    P0_M + V0_M_S * T_S + DVec2::new(0.0, -G_M_S2) * T_S * T_S / 2.0
}

#[test]
fn second_and_fourth_order_methods_are_exact_for_constant_gravity() {
    let displacement_m = (exact() - P0_M).length();
    for integrator in [Integrator::Midpoint, Integrator::Rk4, Integrator::Verlet] {
        for dt_s in [0.1, 0.01] {
            let error_m = (fall(integrator, dt_s) - exact()).length();
            let rel = error_m / displacement_m;
            assert!(
                rel < ROUND_OFF_REL,
                "{integrator} at dt = {dt_s} s: position error {error_m:.3e} m ({rel:.3e} of the displacement), expected round-off below {ROUND_OFF_REL:e}"
            );
        }
    }
}

#[test]
fn euler_methods_miss_the_parabola_by_exactly_g_t_dt_over_2() {
    for (integrator, sign) in [
        (Integrator::Euler, 1.0),
        (Integrator::SemiImplicitEuler, -1.0),
    ] {
        for dt_s in [0.01, 0.005] {
            let above_m = (fall(integrator, dt_s) - exact()).y;
            let expected_m = sign * G_M_S2 * T_S * dt_s / 2.0;
            let rel = (above_m - expected_m).abs() / expected_m.abs();
            assert!(
                rel < EULER_ERROR_REL,
                "{integrator} at dt = {dt_s} s: ends {above_m:.9} m above the parabola, theory {expected_m:.9} m (relative difference {rel:.3e})"
            );
        }
    }
}

#[test]
fn euler_methods_converge_at_first_order() {
    for integrator in [Integrator::Euler, Integrator::SemiImplicitEuler] {
        let e1 = (fall(integrator, 0.01) - exact()).length();
        let e2 = (fall(integrator, 0.005) - exact()).length();
        let order = common::observed_order(e1, e2);
        assert!(
            (order - 1.0).abs() < ORDER_TOL,
            "{integrator}: measured order {order:.4} (errors {e1:.3e} m, {e2:.3e} m), expected 1 ± {ORDER_TOL}"
        );
    }
}
