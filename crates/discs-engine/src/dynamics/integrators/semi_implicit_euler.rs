//! Semi-implicit (symplectic) Euler: kick, then drift with the new velocity.
//!
//! - Order 1.
//! - 1 force evaluation per step.
//! - Symplectic for velocity-independent forces: on an orbit the energy error oscillates but
//!   does not grow. Stable on a harmonic orbit for ω·dt < 2.
//! - Drag is evaluated explicitly at the old velocity (stable for dt < 2τ), and the dissipated
//!   power is taken at the old velocity too.

use super::contract::{kick, DiscState, Increment, Rates};

/// One semi-implicit Euler step.
#[inline]
pub(super) fn step(s: DiscState, dt_s: f64, rates: &impl Rates) -> Increment {
    let r = rates.rate(s.pos_m, s.vel_m_s);
    let vel_m_s = kick(s.vel_m_s, r.accel_m_s2, dt_s);
    Increment {
        pos_m: vel_m_s * dt_s,
        vel_m_s: r.accel_m_s2 * dt_s,
        dissipated_j: r.dissipation_w * dt_s,
    }
}
