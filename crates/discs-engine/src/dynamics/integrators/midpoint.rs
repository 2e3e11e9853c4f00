//! Explicit midpoint (RK2): take a half Euler step, then the full step with the midpoint slope.
//!
//! - Order 2; exact for constant acceleration (free fall), up to round-off.
//! - 2 force evaluations per step.
//! - Not symplectic: slow energy growth on orbits (weakly unstable on a harmonic orbit at any
//!   dt, since |1 + iz − z²/2| > 1).
//! - Drag enters both slopes like any other force (it is part of the ODE right-hand side);
//!   stable for dt < 2τ.

use super::contract::{drift, kick, DiscState, Increment, Rates};

/// One explicit midpoint step.
#[inline]
pub(super) fn step(s: DiscState, dt_s: f64, rates: &impl Rates) -> Increment {
    let h = 0.5 * dt_s;
    let r1 = rates.rate(s.pos_m, s.vel_m_s);
    let mid_pos = drift(s.pos_m, s.vel_m_s, h);
    let mid_vel = kick(s.vel_m_s, r1.accel_m_s2, h);
    let r2 = rates.rate(mid_pos, mid_vel);
    Increment {
        pos_m: mid_vel * dt_s,
        vel_m_s: r2.accel_m_s2 * dt_s,
        dissipated_j: r2.dissipation_w * dt_s,
    }
}
