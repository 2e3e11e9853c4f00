//! Exponential leapfrog: the stiff-drag choice. The forces are split as
//! a = c − γ·v + a_rest(x), with c the gravity, γ = 6πμR/m = 1/τ the Stokes drag rate and
//! a_rest the central pull. The affine part (drift with gravity and drag) has an exact
//! solution, the drag fall
//!
//!   v(t) = v_T + (v₀ − v_T)·e^{−γt},  x(t) = x₀ + v_T·t + (v₀ − v_T)·(1 − e^{−γt})/γ,
//!   v_T = c/γ,
//!
//! and the rest is a kick v += a_rest(x)·h at fixed x. One step is half an exact affine flow,
//! a full kick, and the other half (Strang splitting).
//!
//! - Order 2.
//! - 1 force evaluation per step (the rest, at the midpoint).
//! - Exact for gravity plus Stokes drag at any dt: a falling disc reaches exactly the terminal
//!   velocity m·g/(6πμR), however large dt/τ is. Stable at any dt/τ.
//! - Without drag it is leapfrog with gravity in the drift: symplectic, and stable on an orbit
//!   for ω·dt < 2.

use super::{DiscState, Increment, LinearSplit, Rates};
use glam::DVec2;

/// Below this γ·t the affine flow uses its Taylor form, which has no cancellation.
const SMALL_RATE_TIME: f64 = 1e-8;

/// The exact flow of x′ = v, v′ = c − γ·v for `t_s` seconds: the displacement (not the new
/// position, so no precision is lost to large coordinates), the new velocity, and the energy
/// the drag takes, m·γ·∫|v|² dt.
fn affine(v: DVec2, t_s: f64, split: LinearSplit) -> (DVec2, DVec2, f64) {
    let (c, gamma) = (split.constant_m_s2, split.drag_rate_per_s);
    if gamma * t_s < SMALL_RATE_TIME {
        let dx = v * t_s + c * (0.5 * t_s * t_s);
        let v1 = v + c * t_s;
        // ∫|v|² dt ≈ t·(|v0|² + |v1|²)/2, times m·γ: negligible, but kept consistent.
        let work = split.mass_kg * gamma * 0.5 * t_s * (v.length_squared() + v1.length_squared());
        return (dx, v1, work);
    }
    let vt = c / gamma;
    let decay = (-gamma * t_s).exp();
    let one_minus = -(-gamma * t_s).exp_m1();
    let u = v - vt;
    let dx = vt * t_s + u * (one_minus / gamma);
    let v1 = vt + u * decay;
    // ∫|v_T + u·e^{−γt}|² dt = |v_T|²·t + 2·v_T·u·(1 − e^{−γt})/γ + |u|²·(1 − e^{−2γt})/(2γ).
    let one_minus_2 = -(-2.0 * gamma * t_s).exp_m1();
    let integral = vt.length_squared() * t_s
        + 2.0 * vt.dot(u) * one_minus / gamma
        + u.length_squared() * one_minus_2 / (2.0 * gamma);
    (dx, v1, split.mass_kg * gamma * integral)
}

/// One exponential-leapfrog step.
#[inline]
pub(super) fn step(s: DiscState, dt_s: f64, rates: &impl Rates) -> Increment {
    let split = rates.split();
    let h = 0.5 * dt_s;
    let (dx1, v, w1) = affine(s.vel_m_s, h, split);
    let v = v + rates.rest_m_s2(s.pos_m + dx1) * dt_s;
    let (dx2, v, w2) = affine(v, h, split);
    Increment {
        pos_m: dx1 + dx2,
        vel_m_s: v - s.vel_m_s,
        dissipated_j: w1 + w2,
    }
}
