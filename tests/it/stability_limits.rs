//! Stability limits. An explicit method on stiff Stokes drag, dv/dt = −v/τ, is stable only
//! while dt/τ stays below its limit (Euler, midpoint, semi-implicit Euler, Verlet: 2; RK4:
//! 2.785; Yoshida and the Blanes–Moan methods, compositions of the exact drag flow, have none);
//! on an orbit of angular frequency ω only while ω·dt stays below its limit (semi-implicit
//! Euler and Verlet: 2; Yoshida: 1.573; RK4: 2√2; Blanes–Moan: 3.1635 and 3.1414), and
//! explicit Euler and midpoint are unstable at every dt. The accuracy lab measures each limit numerically
//! and it must match theory to 2%. The exponential leapfrog, which solves gravity plus drag
//! exactly, must be stable and exact far past every explicit limit, and the CLI must warn
//! before a run whose dt is past the limit.

use crate::common;

use discs::forces::{Body, ForceSet, Gravity, StokesDrag};
use discs::integrators::Integrator;
use discs::lab::limits::{self, Measured};
use discs::simulate::{simulate, Schedule};
use discs::stability::{self, Limit};
use glam::DVec2;
use std::f64::consts::PI;

/// Allowed relative distance of a measured limit from theory.
const LIMIT_TOL: f64 = 0.02;

fn assert_matches(what: &str, integrator: Integrator, measured: Measured, theory: Limit) {
    match (measured, theory) {
        (Measured::Below(m), Limit::Below(t)) => {
            let rel = (m - t).abs() / t;
            assert!(
                rel <= LIMIT_TOL,
                "{integrator} {what}: measured {m:.4}, theory {t:.4} ({:.2}% off, allowed 2%)",
                100.0 * rel
            );
        }
        (Measured::Never, Limit::Never) | (Measured::Unlimited, Limit::None) => {}
        other => panic!("{integrator} {what}: measured and theory disagree: {other:?}"),
    }
}

#[test]
fn drag_limits_match_theory() {
    for integrator in Integrator::ALL {
        assert_matches(
            "drag dt/τ",
            integrator,
            limits::drag_limit(integrator),
            stability::drag_limit(integrator),
        );
    }
}

#[test]
fn orbit_limits_match_theory() {
    for integrator in Integrator::ALL {
        assert_matches(
            "orbit ω·dt",
            integrator,
            limits::orbit_limit(integrator),
            stability::orbit_limit(integrator),
        );
    }
}

#[test]
fn exp_leapfrog_reaches_the_terminal_velocity_at_a_thousand_times_tau() {
    // τ = 1e-4 s, dt = 0.1 s: dt/τ = 1000, far past every explicit limit. Gravity plus
    // Stokes drag is the affine part that exp-leapfrog solves exactly, so the disc must sit on
    // m·g/(6πμR) after the first step, and the energy balance must hold.
    let body = Body {
        mass_kg: 1e-3,
        radius_m: 0.1,
    };
    let viscosity_pa_s = body.mass_kg / (6.0 * PI * body.radius_m * 1e-4);
    let forces = ForceSet {
        gravity: Some(Gravity { g_m_s2: 9.81 }),
        drag: Some(StokesDrag { viscosity_pa_s }),
        ..ForceSet::default()
    };
    let terminal_m_s = 9.81 * 1e-4;
    let start = DVec2::splat(common::LONE_BOX_M / 2.0);
    let mut world = common::lone_disc(
        forces,
        Integrator::ExpLeapfrog,
        0.1,
        start,
        DVec2::new(30.0, 0.0),
        body,
    );
    let summary = simulate(
        "stiff",
        &mut world,
        Schedule {
            steps: 100,
            log_every: 1,
        },
        &mut (),
    )
    .expect("stable at any dt");
    let v = world.discs.vel_m_s[0];
    let rel = (v - DVec2::new(0.0, -terminal_m_s)).length() / terminal_m_s;
    assert!(rel < 1e-9, "exp-leapfrog at dt = 1000τ: v = {v:?} m/s, terminal {terminal_m_s:e} m/s down (off by {rel:.2e})");
    assert!(
        summary.max_abs_drift < 1e-9,
        "exp-leapfrog at dt = 1000τ: E + E_diss drifted by {:.2e}",
        summary.max_abs_drift
    );
}

#[test]
fn the_cli_warns_before_a_run_past_the_limit_and_not_inside_it() {
    let dir = common::scratch("stability-warning");
    let past = common::discs(
        &dir,
        &[
            "drag",
            "--viscosity",
            "10",
            "--dt",
            "0.12",
            "--integrator",
            "euler",
            "--steps",
            "3",
        ],
    );
    let stderr = String::from_utf8_lossy(&past.stderr);
    assert!(
        stderr.contains("warning") && stderr.contains("stability limit"),
        "no warning at dt = 2.26τ with euler: {stderr:?}"
    );
    assert!(
        stderr.contains("exp-leapfrog"),
        "the warning should offer exp-leapfrog: {stderr:?}"
    );
    let inside = common::discs(
        &dir,
        &[
            "drag",
            "--viscosity",
            "10",
            "--dt",
            "0.05",
            "--integrator",
            "euler",
            "--steps",
            "3",
        ],
    );
    let stderr = String::from_utf8_lossy(&inside.stderr);
    assert!(
        inside.status.success() && !stderr.contains("warning"),
        "a warning at dt = 0.94τ: {stderr:?}"
    );
}
