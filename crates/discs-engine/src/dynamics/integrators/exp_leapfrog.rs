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

use super::contract::{DiscState, Increment, LinearSplit, Rates};
use glam::DVec2;

/// Below this |z| the φ-functions use their Taylor series, which has no cancellation. (z < 0
/// comes from the backward sub-steps of a composition; see `blanes_moan`.)
const SERIES_BELOW: f64 = 1e-3;

/// φ₁(z) = (1 − e^{−z})/z, tending to 1 as z → 0.
fn phi1(z: f64) -> f64 {
    if z.abs() < SERIES_BELOW {
        1.0 - z / 2.0 + z * z / 6.0 - z * z * z / 24.0
    } else {
        -(-z).exp_m1() / z
    }
}

/// φ₂(z) = (z − 1 + e^{−z})/z², tending to ½ as z → 0.
fn phi2(z: f64) -> f64 {
    if z.abs() < SERIES_BELOW {
        0.5 - z / 6.0 + z * z / 24.0 - z * z * z / 120.0
    } else {
        (z + (-z).exp_m1()) / (z * z)
    }
}

/// The exact flow of x′ = v, v′ = c − γ·v for `t_s` seconds, as increments (Δx, Δv) so no
/// precision is lost to large coordinates or speeds, with the energy the drag takes. That
/// energy follows from the flow's own energy theorem, d(½m|v|²)/dt = m·c·v − m·γ·|v|²:
/// ΔE_diss = m·c·Δx − ½m·(|v + Δv|² − |v|²).
fn affine(v: DVec2, t_s: f64, split: LinearSplit) -> (DVec2, DVec2, f64) {
    let (c, z) = (split.constant_m_s2, split.drag_rate_per_s * t_s);
    let p1 = phi1(z);
    let dv = c * (t_s * p1) - v * (z * p1);
    let dx = v * (t_s * p1) + c * (t_s * t_s * phi2(z));
    let m = split.mass_kg;
    let work = m * c.dot(dx) - 0.5 * m * (2.0 * v.dot(dv) + dv.length_squared());
    (dx, dv, work)
}

/// One exponential-leapfrog step; `dt_s` may be negative (a composition's backward sub-step).
#[inline]
pub(super) fn step(s: DiscState, dt_s: f64, rates: &impl Rates) -> Increment {
    let split = rates.split();
    let h = 0.5 * dt_s;
    let (dx1, dv1, w1) = affine(s.vel_m_s, h, split);
    let kick = rates.rest_m_s2(s.pos_m + dx1) * dt_s;
    let (dx2, dv2, w2) = affine(s.vel_m_s + dv1 + kick, h, split);
    Increment {
        pos_m: dx1 + dx2,
        vel_m_s: dv1 + kick + dv2,
        dissipated_j: w1 + w2,
    }
}

/// Exponential-leapfrog steps of lengths wₖ·dt in turn.
#[inline]
pub(super) fn compose(s: DiscState, dt_s: f64, rates: &impl Rates, weights: &[f64]) -> Increment {
    let mut total = Increment {
        pos_m: glam::DVec2::ZERO,
        vel_m_s: glam::DVec2::ZERO,
        dissipated_j: 0.0,
    };
    let mut state = s;
    for w in weights {
        let inc = step(state, w * dt_s, rates);
        state = state.plus(inc);
        total.pos_m += inc.pos_m;
        total.vel_m_s += inc.vel_m_s;
        total.dissipated_j += inc.dissipated_j;
    }
    total
}
