//! The classical fourth-order Runge–Kutta method.
//!
//! - Order 4; exact for constant acceleration.
//! - 4 force evaluations per step.
//! - Not symplectic, but its energy error on an orbit is tiny (it shrinks as dt⁴). Stable on
//!   a harmonic orbit for ω·dt < 2√2.
//! - Drag enters all four slopes like any other force; the linear-drag stability limit is
//!   dt < 2.785τ.

use super::contract::{DiscState, Increment, Rates};

/// One RK4 step on (x, v, E_diss).
#[inline]
pub(super) fn step(s: DiscState, dt_s: f64, rates: &impl Rates) -> Increment {
    let h = 0.5 * dt_s;
    let (x0, v0) = (s.pos_m, s.vel_m_s);
    let k1 = rates.rate(x0, v0);
    let (x2, v2) = (x0 + v0 * h, v0 + k1.accel_m_s2 * h);
    let k2 = rates.rate(x2, v2);
    let (x3, v3) = (x0 + v2 * h, v0 + k2.accel_m_s2 * h);
    let k3 = rates.rate(x3, v3);
    let (x4, v4) = (x0 + v3 * dt_s, v0 + k3.accel_m_s2 * dt_s);
    let k4 = rates.rate(x4, v4);
    let sixth = dt_s / 6.0;
    let dv = k1.accel_m_s2 + 2.0 * k2.accel_m_s2 + 2.0 * k3.accel_m_s2 + k4.accel_m_s2;
    let dw = k1.dissipation_w + 2.0 * k2.dissipation_w + 2.0 * k3.dissipation_w + k4.dissipation_w;
    Increment {
        pos_m: (v0 + 2.0 * v2 + 2.0 * v3 + v4) * sixth,
        vel_m_s: dv * sixth,
        dissipated_j: dw * sixth,
    }
}
