//! Explicit (forward) Euler: the lecture's loop `y = y + v·dt; v = v + g·dt`.
//!
//! - Order 1: the global error shrinks linearly with dt.
//! - 1 force evaluation per step, at the start of the step.
//! - Not symplectic: on an orbit or a spring the energy grows every step; under gravity alone
//!   the position lags the exact parabola by g·t·dt/2.
//! - Drag is evaluated explicitly at the old velocity; the step is unstable for dt > 2τ,
//!   with τ = m/(6πμR).

use super::{drift, kick, DiscState, Rates};

/// One explicit Euler step: every increment uses the state at the start of the step.
#[inline]
pub(super) fn step(s: DiscState, dt_s: f64, rates: &impl Rates) -> DiscState {
    let r = rates.rate(s.pos_m, s.vel_m_s);
    DiscState {
        pos_m: drift(s.pos_m, s.vel_m_s, dt_s),
        vel_m_s: kick(s.vel_m_s, r.accel_m_s2, dt_s),
        dissipated_j: s.dissipated_j + r.dissipation_w * dt_s,
    }
}
