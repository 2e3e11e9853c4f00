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
//! - Velocity-dependent forces (drag) would make the kicks implicit. With drag the step is
//!   instead the same triple jump of exponential-leapfrog steps (gravity and Stokes drag
//!   exact, the central pull as kicks; see `blanes_moan`): order 4 with drag too, 3
//!   evaluations per step, exact on a drag fall and stable at any dt/τ.

use super::{DiscState, Increment, Rates};

/// w₁ = 1/(2 − ∛2).
const W1: f64 = 1.351_207_191_959_657_8;
/// w₀ = 1 − 2·w₁.
const W0: f64 = -1.702_414_383_919_315_6;
const C1: f64 = W1 / 2.0;
const C2: f64 = (W0 + W1) / 2.0;
const D1: f64 = W1;
const D2: f64 = W0;
/// The weights of the three Verlet (or, under drag, exponential-leapfrog) steps.
pub(super) const TRIPLE_JUMP: [f64; 3] = [W1, W0, W1];

/// One Yoshida step.
#[inline]
pub(super) fn step(s: DiscState, dt_s: f64, rates: &impl Rates) -> Increment {
    if rates.depends_on_velocity() {
        return super::blanes_moan::compose(s, dt_s, rates, &TRIPLE_JUMP);
    }
    let (mut x, mut v) = (s.pos_m, s.vel_m_s);
    let kick = |x, v: &mut glam::DVec2, d: f64| {
        *v += rates.rate(x, *v).accel_m_s2 * (d * dt_s);
    };
    x += v * (C1 * dt_s);
    kick(x, &mut v, D1);
    x += v * (C2 * dt_s);
    kick(x, &mut v, D2);
    x += v * (C2 * dt_s);
    kick(x, &mut v, D1);
    x += v * (C1 * dt_s);
    Increment {
        pos_m: x - s.pos_m,
        vel_m_s: v - s.vel_m_s,
        dissipated_j: 0.0,
    }
}
