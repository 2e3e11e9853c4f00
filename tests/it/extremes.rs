//! Numerical extremes: the integrators must stay correct, or fail loudly, far from comfortable
//! parameters.
//!
//! - Tiny steps: dt = 1e-7 s over 10⁶ steps must not let round-off swamp the result (the
//!   increments are added with compensated summation).
//! - A close approach: a Kepler ellipse of eccentricity 0.99 (pericentre 199 times closer than
//!   apocentre) keeps its energy to 1e-6 with the adaptive method, and within named bounds with
//!   the fixed-step symplectic ones.
//! - Extreme mass ratios: gravity gives every mass the same motion, so discs of 1e-9 and 1e9 kg
//!   must fall identically; under drag each must reach its own terminal velocity.
//! - Zero gravity and zero drag: a force-free scene conserves energy exactly.
//! - A blow-up is detected and reported with its disc, step and integrator and a stable dt
//!   to try, and no non-finite or runaway frame reaches the recording.

use crate::common;

use discs::forces::{Body, CentralPull, ForceSet, Gravity, StokesDrag};
use discs::integrators::Integrator;
use discs::simulate::{simulate, Frame, Observer, Schedule};
use discs::world::{BlowUp, BlowUpKind, RUNAWAY_FACTOR};
use glam::DVec2;
use std::f64::consts::{PI, TAU};

/// A force-free run bounces off elastic walls with exactly reversed velocities, so its drift
/// is exactly zero.
const FORCE_FREE_DRIFT: f64 = 0.0;
/// Allowed relative error after 10⁶ steps of 1e-7 s with an exact method.
const TINY_STEP_REL: f64 = 1e-13;
/// Allowed relative energy error over one e = 0.99 orbit for the adaptive method.
const CLOSE_APPROACH_ENERGY: f64 = 1e-6;
/// The same for fixed-step symplectic methods, whose pericentre passage (~7e-4 s at 14 m/s)
/// gets only about a hundred steps even at 10⁶ steps per orbit: they must survive it with a
/// bounded error, not match dopri5. Measured: Verlet 1.1e-3 at 10⁶ steps, Yoshida 3.8e-6 at
/// 2·10⁵ steps.
const VERLET_CLOSE_APPROACH: f64 = 5e-3;
const YOSHIDA_CLOSE_APPROACH: f64 = 2e-5;

#[test]
fn tiny_steps_are_not_swamped_by_round_off() {
    let g = 9.81;
    let forces = ForceSet {
        gravity: Some(Gravity { g_m_s2: g }),
        ..ForceSet::default()
    };
    let (p0, v0) = (DVec2::new(5000.0, 5000.0), DVec2::new(3.0, 2.0));
    let (dt_s, t_s) = (1e-7, 0.1);
    let body = Body {
        mass_kg: 1.0,
        radius_m: 0.1,
    };
    for integrator in [Integrator::Rk4, Integrator::Verlet, Integrator::ExpLeapfrog] {
        let w = common::lone_disc_after(forces.clone(), integrator, dt_s, t_s, p0, v0, body);
        let exact = p0 + v0 * t_s + DVec2::new(0.0, -g) * (0.5 * t_s * t_s);
        let rel = (w.discs.pos_m[0] - exact).length() / (exact - p0).length();
        assert!(rel < TINY_STEP_REL, "{integrator} at dt = 1e-7 s: relative error {rel:.2e} after 10⁶ steps, allowed {TINY_STEP_REL:e}");
    }
}

#[test]
fn an_eccentricity_099_orbit_keeps_its_energy() {
    let e: f64 = 0.99;
    let centre = DVec2::splat(common::LONE_BOX_M / 2.0);
    let (r_p, v_p) = (1.0 - e, ((1.0 + e) / (1.0 - e)).sqrt());
    let central = CentralPull {
        centre_m: centre,
        strength_m3_s2: 1.0,
        softening_m: 0.0,
    };
    let forces = ForceSet {
        central: Some(central),
        ..ForceSet::default()
    };
    let body = Body {
        mass_kg: 1.0,
        radius_m: 1e-3,
    };
    for (integrator, steps, bound) in [
        (
            Integrator::Dopri5 { tolerance: 1e-12 },
            1_000,
            CLOSE_APPROACH_ENERGY,
        ),
        (Integrator::Verlet, 1_000_000, VERLET_CLOSE_APPROACH),
        (Integrator::Yoshida4, 200_000, YOSHIDA_CLOSE_APPROACH),
    ] {
        let dt_s = TAU / steps as f64;
        let mut w = common::lone_disc(
            forces.clone(),
            integrator,
            dt_s,
            centre + DVec2::new(r_p, 0.0),
            DVec2::new(0.0, v_p),
            body,
        );
        let s = simulate(
            "e099",
            &mut w,
            Schedule {
                steps,
                log_every: 1,
            },
            &mut (),
        )
        .expect("no blow-up at pericentre");
        assert!(
            s.max_abs_drift < bound,
            "{integrator} ({steps} steps): energy error {:.2e} over an e = 0.99 orbit, allowed {bound:e}",
            s.max_abs_drift
        );
    }
}

#[test]
fn masses_1e9_apart_fall_identically_and_reach_their_own_terminal_velocity() {
    let g = 9.81;
    let start = DVec2::splat(common::LONE_BOX_M / 2.0);
    let light = Body {
        mass_kg: 1e-9,
        radius_m: 0.1,
    };
    let heavy = Body {
        mass_kg: 1e9,
        radius_m: 0.1,
    };
    let gravity = ForceSet {
        gravity: Some(Gravity { g_m_s2: g }),
        ..ForceSet::default()
    };
    for integrator in Integrator::ALL {
        let a = common::lone_disc_after(
            gravity.clone(),
            integrator,
            1e-3,
            2.0,
            start,
            DVec2::X,
            light,
        );
        let b = common::lone_disc_after(
            gravity.clone(),
            integrator,
            1e-3,
            2.0,
            start,
            DVec2::X,
            heavy,
        );
        assert_eq!(
            a.discs.pos_m[0], b.discs.pos_m[0],
            "{integrator}: 1e-9 kg and 1e9 kg fall differently"
        );
    }
    // Under drag: τ = m/(6πμR) is 5e-10 s for the light disc and 5e8 s for the heavy one.
    let drag = ForceSet {
        gravity: Some(Gravity { g_m_s2: g }),
        drag: Some(StokesDrag {
            viscosity_pa_s: 1.0,
        }),
        ..ForceSet::default()
    };
    for body in [light, heavy] {
        let w = common::lone_disc_after(
            drag.clone(),
            Integrator::ExpLeapfrog,
            1e-3,
            2.0,
            start,
            DVec2::ZERO,
            body,
        );
        let tau_s = body.mass_kg / (6.0 * PI * body.radius_m);
        let exact_vy = g * tau_s * (-2.0 / tau_s).exp_m1();
        let vy = w.discs.vel_m_s[0].y;
        assert!(
            (vy - exact_vy).abs() <= 1e-9 * exact_vy.abs(),
            "{} kg: v_y = {vy:e} m/s, exact {exact_vy:e} m/s",
            body.mass_kg
        );
    }
}

#[test]
fn zero_gravity_and_zero_drag_conserve_energy_exactly() {
    let dir = common::scratch("extremes-zero");
    let out = common::discs(
        &dir,
        &[
            "discs",
            "--gravity",
            "0",
            "--viscosity",
            "0",
            "--steps",
            "2000",
        ],
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let drift: f64 = stdout
        .split("final drift ")
        .nth(1)
        .and_then(|rest| rest.split(';').next())
        .and_then(|number| number.trim().parse().ok())
        .unwrap_or_else(|| panic!("no final drift in the summary: {stdout}"));
    assert!(
        drift.abs() <= FORCE_FREE_DRIFT,
        "a force-free run should not drift: {drift:e} (summary: {stdout})"
    );
}

/// Remembers whether any frame it saw held a non-finite value or a runaway energy.
#[derive(Default)]
struct Finite {
    frames: u64,
    /// A non-finite or runaway frame was seen.
    bad: bool,
    /// A non-finite frame was seen.
    non_finite: bool,
}

impl Observer for Finite {
    fn frame(&mut self, f: &Frame<'_>) -> anyhow::Result<()> {
        self.frames += 1;
        let d = &f.world.discs;
        self.non_finite |=
            !(d.pos_m.iter().all(|p| p.is_finite()) && d.vel_m_s.iter().all(|v| v.is_finite()));
        self.bad |= self.non_finite || f.drift.abs() > 1e3;
        Ok(())
    }
}

#[test]
fn a_blow_up_is_reported_and_never_recorded() {
    // Stokes drag with τ ≈ 5e-10 s integrated explicitly at dt = 1 ms: the energy explodes.
    for integrator in [Integrator::Euler, Integrator::Rk4, Integrator::Verlet] {
        let mut scene = common::scene("drag", |p| {
            p.integrator = integrator;
            p.viscosities_pa_s = vec![1e9];
            p.log_every = Some(1);
        });
        let mut seen = Finite::default();
        let err = scene
            .simulate(&mut seen)
            .expect_err("an explicit method past its limit blows up");
        let blow_up = err
            .downcast_ref::<BlowUp>()
            .unwrap_or_else(|| panic!("{integrator}: not a BlowUp: {err:#}"));
        let message = err.to_string();
        assert!(
            message.contains(&format!("step {}", blow_up.step))
                && message.contains(integrator.name())
                && message.contains("disc"),
            "{integrator}: the message must name step, disc and integrator: {message}"
        );
        assert!(
            message.contains("try --dt") && blow_up.suggested_dt_s < blow_up.dt_s,
            "{integrator}: the error should suggest a smaller, stable dt: {message}"
        );
        // Energies are checked every logged step, so the runaway is caught before the state
        // overflows.
        match blow_up.kind {
            BlowUpKind::Runaway(ratio) => assert!(
                ratio > RUNAWAY_FACTOR,
                "{integrator}: a runaway of only {ratio:e} × the energy scale was reported"
            ),
            BlowUpKind::NonFinite => {
                panic!("{integrator}: expected the runaway check to stop it first: {blow_up:?}")
            }
        }
        assert!(
            !seen.bad,
            "{integrator}: a non-finite or runaway frame reached the observer"
        );
        assert!(
            seen.frames >= 1,
            "{integrator}: the frames before the blow-up must be recorded"
        );
    }
}

#[test]
fn a_recorded_blow_up_ends_at_the_first_non_finite_state() {
    // With --allow-blowup the runaway is recorded on purpose, until the state overflows.
    // (Explicit Euler is left out: there its bounces off the floor, located with stable
    // sub-steps, keep the state finite, so it records the runaway to the end.)
    for integrator in [Integrator::Rk4, Integrator::Verlet, Integrator::Midpoint] {
        let mut scene = common::scene("drag", |p| {
            p.integrator = integrator;
            p.viscosities_pa_s = vec![1e9];
            p.log_every = Some(1);
            p.allow_blowup = true;
        });
        let mut seen = Finite::default();
        let err = scene
            .simulate(&mut seen)
            .expect_err("the state overflows within the run");
        let blow_up = err
            .downcast_ref::<BlowUp>()
            .unwrap_or_else(|| panic!("{integrator}: not a BlowUp: {err:#}"));
        assert_eq!(
            blow_up.kind,
            BlowUpKind::NonFinite,
            "{integrator}: {blow_up:?}"
        );
        assert_eq!(
            blow_up.step, scene.runs[0].world.steps_taken,
            "{integrator}: the report names the step that failed"
        );
        assert!(
            !seen.non_finite,
            "{integrator}: a non-finite frame reached the observer"
        );
        assert!(
            seen.frames >= 2,
            "{integrator}: frames before it are recorded"
        );
    }
}
