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

use super::contract::{DiscState, Increment, Rates};
use glam::DVec2;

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

/// One Yoshida step. `low_m` is what of the start position lies below its last bit (the
/// world's carry), seen by the forces.
///
/// The drifts and kicks run on the offsets Δx, Δv from the start state, as in
/// `blanes_moan`'s chain: a sub-step's position is rounded at the offset's scale, not at
/// the coordinate's, and the forces see ((x₀ − centre) + Δx) + `low_m`
/// ([`Rates::rate_near`]). Summed on the state, the round-off of the sub-steps set the
/// Kepler error from about 10⁻¹¹ down.
#[inline]
pub(super) fn step(s: DiscState, dt_s: f64, rates: &impl Rates, low_m: DVec2) -> Increment {
    if rates.depends_on_velocity() {
        return super::exp_leapfrog::compose(s, dt_s, rates, &TRIPLE_JUMP);
    }
    let (mut dx, mut dv) = (DVec2::ZERO, DVec2::ZERO);
    let kick = |dx: DVec2, dv: &mut DVec2, d: f64| {
        *dv += super::contract::accel_at_offset(rates, s, low_m, dx, *dv) * (d * dt_s);
    };
    let drift = |dx: &mut DVec2, dv: DVec2, c: f64| {
        let h_s = c * dt_s;
        *dx += s.vel_m_s * h_s + dv * h_s;
    };
    drift(&mut dx, dv, C1);
    kick(dx, &mut dv, D1);
    drift(&mut dx, dv, C2);
    kick(dx, &mut dv, D2);
    drift(&mut dx, dv, C2);
    kick(dx, &mut dv, D1);
    drift(&mut dx, dv, C1);
    Increment {
        pos_m: dx,
        vel_m_s: dv,
        dissipated_j: 0.0,
    }
}
