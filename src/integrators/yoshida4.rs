//! Yoshida's fourth-order symplectic integrator (also found by Forest and Ruth): three
//! velocity-Verlet steps of lengths w₁·dt, w₀·dt, w₁·dt, with w₁ = 1/(2 − 2^{1/3}) and
//! w₀ = 1 − 2·w₁ < 0 (the middle step runs backward in time), merged into the
//! drift–kick form D(c₁) K(d₁) D(c₂) K(d₂) D(c₂) K(d₁) D(c₁).
//!
//! - Order 4 for velocity-independent forces.
//! - 3 force evaluations per step.
//! - Symplectic and time-reversible: on an orbit the energy error stays bounded, and it
//!   shrinks as dt⁴. Stable on a harmonic orbit for ω·dt < 1.573 (the negative middle step
//!   costs stability compared with Verlet's 2).
//! - Velocity-dependent forces (drag) make the kicks implicit; each kick is taken with a
//!   midpoint predictor for the velocity, v + d·h·a(x, v + d·h·a(x, v)/2), costing 6
//!   evaluations per step; the method is then guaranteed only second order (the tests measure
//!   3 on linear drag). For stiff drag use `--integrator exp-leapfrog`, for accurate drag `rk4` or
//!   `dopri5`.

use super::{DiscState, Increment, Rates};

/// w₁ = 1/(2 − ∛2).
const W1: f64 = 1.351_207_191_959_657_8;
/// w₀ = 1 − 2·w₁.
const W0: f64 = -1.702_414_383_919_315_6;
const C1: f64 = W1 / 2.0;
const C2: f64 = (W0 + W1) / 2.0;
const D1: f64 = W1;
const D2: f64 = W0;

/// One Yoshida step.
#[inline]
pub(super) fn step(s: DiscState, dt_s: f64, rates: &impl Rates) -> Increment {
    let (mut x, mut v, mut w) = (s.pos_m, s.vel_m_s, 0.0);
    let velocity_dependent = rates.depends_on_velocity();
    let kick = |x, v: &mut glam::DVec2, w: &mut f64, d: f64| {
        let h = d * dt_s;
        let r = rates.rate(x, *v);
        let r = if velocity_dependent {
            rates.rate(x, *v + r.accel_m_s2 * (0.5 * h))
        } else {
            r
        };
        *v += r.accel_m_s2 * h;
        *w += r.dissipation_w * h;
    };
    x += v * (C1 * dt_s);
    kick(x, &mut v, &mut w, D1);
    x += v * (C2 * dt_s);
    kick(x, &mut v, &mut w, D2);
    x += v * (C2 * dt_s);
    kick(x, &mut v, &mut w, D1);
    x += v * (C1 * dt_s);
    Increment {
        pos_m: x - s.pos_m,
        vel_m_s: v - s.vel_m_s,
        dissipated_j: w,
    }
}
