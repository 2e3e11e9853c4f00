//! Stokes drag: a disc under gravity and F = −6πμRv relaxes exponentially to the terminal
//! velocity. With τ = m/(6πμR) and v_T = (0, −g·τ), the exact motion is
//!
//!   v(t) = v_T + (v0 − v_T)·e^{−t/τ},  x(t) = x0 + v_T·t + (v0 − v_T)·τ·(1 − e^{−t/τ}).
//!
//! Every fixed-step integrator must converge to it at its theoretical order (exp-leapfrog, and
//! the compositions of it that yoshida4 and the Blanes–Moan methods take, solve it exactly, to
//! round-off), RK4
//! must match it to 1e-9,
//! and every integrator must settle on exactly v_T = m·g/(6πμR) (it is the fixed point of all
//! five schemes when dt is inside the stability limit).

use crate::common;

use discs::forces::{Body, ForceSet, Gravity, StokesDrag};
use discs::integrators::Integrator;
use glam::DVec2;
use std::f64::consts::PI;

/// Allowed deviation of the measured convergence order from theory.
const ORDER_TOL: f64 = 0.15;
/// Allowed relative error of a method that solves gravity plus drag exactly (round-off).
const EXACT_REL: f64 = 1e-12;
/// RK4's allowed relative error against the closed form at dt = τ/100.
const RK4_REL: f64 = 1e-9;
/// Allowed relative distance from the terminal velocity after 40 τ.
const TERMINAL_REL: f64 = 1e-9;

const G_M_S2: f64 = 9.81;
const VISCOSITY_PA_S: f64 = 2.0;
const BODY: Body = Body {
    mass_kg: 3.0,
    radius_m: 0.2,
};
const P0_M: DVec2 = DVec2::new(5000.0, 5000.0);
const V0_M_S: DVec2 = DVec2::new(4.0, 15.0);

fn tau_s() -> f64 {
    BODY.mass_kg / (6.0 * PI * VISCOSITY_PA_S * BODY.radius_m)
}

fn terminal_m_s() -> DVec2 {
    DVec2::new(0.0, -G_M_S2 * tau_s())
}

fn exact(t_s: f64) -> (DVec2, DVec2) {
    let (tau, vt) = (tau_s(), terminal_m_s());
    let decay = (-t_s / tau).exp();
    (
        P0_M + vt * t_s + (V0_M_S - vt) * tau * (1.0 - decay),
        vt + (V0_M_S - vt) * decay,
    )
}

fn run(integrator: Integrator, dt_s: f64, t_s: f64) -> (DVec2, DVec2) {
    let forces = ForceSet {
        gravity: Some(Gravity { g_m_s2: G_M_S2 }),
        drag: Some(StokesDrag {
            viscosity_pa_s: VISCOSITY_PA_S,
        }),
        ..ForceSet::default()
    };
    let world = common::lone_disc_after(forces, integrator, dt_s, t_s, P0_M, V0_M_S, BODY);
    (world.discs.pos_m[0], world.discs.vel_m_s[0])
}

/// The larger of the relative position and velocity errors at time `t_s`.
fn error(integrator: Integrator, dt_s: f64, t_s: f64) -> f64 {
    let (x, v) = run(integrator, dt_s, t_s);
    let (xe, ve) = exact(t_s);
    let scale_x = (xe - P0_M).length();
    ((x - xe).length() / scale_x).max((v - ve).length() / ve.length())
}

#[test]
fn every_integrator_converges_to_the_closed_form_at_its_order() {
    let t_s = 4.0 * tau_s();
    let dt_s = tau_s() / 20.0;
    for integrator in Integrator::ALL.into_iter().filter(|i| i.is_fixed_step()) {
        let (e1, e2) = (
            error(integrator, dt_s, t_s),
            error(integrator, dt_s / 2.0, t_s),
        );
        if integrator.is_exact_for_linear_drag() {
            assert!(
                e1.max(e2) < EXACT_REL,
                "{integrator} solves gravity + drag exactly, yet errs by {e1:.3e} and {e2:.3e}"
            );
            continue;
        }
        let order = common::observed_order(e1, e2);
        let theory = f64::from(integrator.order());
        assert!(
            (order - theory).abs() < ORDER_TOL,
            "{integrator}: measured order {order:.3} (errors {e1:.3e}, {e2:.3e}), theory {theory} ± {ORDER_TOL}"
        );
    }
}

#[test]
fn rk4_matches_the_closed_form() {
    let rel = error(Integrator::Rk4, tau_s() / 100.0, 4.0 * tau_s());
    assert!(
        rel < RK4_REL,
        "RK4 relative error {rel:.3e}, allowed {RK4_REL:e}"
    );
}

#[test]
fn every_integrator_settles_on_the_terminal_velocity() {
    let vt = terminal_m_s();
    for integrator in Integrator::ALL {
        let (_, v) = run(integrator, tau_s() / 10.0, 40.0 * tau_s());
        let rel = (v - vt).length() / vt.length();
        assert!(
            rel < TERMINAL_REL,
            "{integrator}: final velocity {v:?} m/s, terminal m·g/(6πμR) = {:.6} m/s down (relative distance {rel:.3e})",
            -vt.y
        );
    }
}
