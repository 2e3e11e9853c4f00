//! Explicit (forward) Euler: the lecture's loop `y = y + v·dt; v = v + g·dt`.
//!
//! - Order 1: the global error shrinks linearly with dt.
//! - 1 force evaluation per step, at the start of the step.
//! - Not symplectic: on an orbit the energy grows every step; under gravity alone the disc
//!   falls too slowly, ending g·t·dt/2 above the exact parabola.
//! - Drag is evaluated explicitly at the old velocity; the step is unstable for dt > 2τ,
//!   with τ = m/(6πμR). On a harmonic (or near-circular) orbit it is unstable at any dt.

use super::contract::{DiscState, Increment, Rates};

/// One explicit Euler step: every increment uses the state at the start of the step.
#[inline]
pub(super) fn step(s: DiscState, dt_s: f64, rates: &impl Rates) -> Increment {
    let r = rates.rate(s.pos_m, s.vel_m_s);
    Increment {
        pos_m: s.vel_m_s * dt_s,
        vel_m_s: r.accel_m_s2 * dt_s,
        dissipated_j: r.dissipation_w * dt_s,
    }
}
