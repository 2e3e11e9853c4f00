//! Velocity Verlet: half kick, drift, half kick.
//!
//! - Order 2; exact for constant acceleration.
//! - 2 force evaluations per step (the first equals the previous step's second when nothing
//!   changed the velocity in between; this implementation does not cache it, so the state
//!   stays just (x, v)).
//! - Symplectic and time-reversible for velocity-independent forces: on an orbit the energy
//!   error stays bounded for ever. Stable on a harmonic orbit for ω·dt < 2.
//! - Velocity-dependent forces (drag) break the explicit form, because the closing half kick
//!   needs a(x₁, v₁) before v₁ is known. When the forces declare a velocity dependence, the
//!   closing force is evaluated at the predicted velocity v₀ + a₀·dt, which is accurate to
//!   O(dt²) and keeps the method second order (its linear-drag stability limit is then 2τ).
//!   The dissipated energy uses the trapezoidal rule on the same two evaluations.

use super::contract::{drift, kick, DiscState, Increment, Rates};

/// One velocity Verlet step.
#[inline]
pub(super) fn step(s: DiscState, dt_s: f64, rates: &impl Rates) -> Increment {
    let h = 0.5 * dt_s;
    let r0 = rates.rate(s.pos_m, s.vel_m_s);
    let half_vel = kick(s.vel_m_s, r0.accel_m_s2, h);
    let pos_m = drift(s.pos_m, half_vel, dt_s);
    let closing_vel = if rates.depends_on_velocity() {
        kick(s.vel_m_s, r0.accel_m_s2, dt_s)
    } else {
        half_vel
    };
    let r1 = rates.rate(pos_m, closing_vel);
    Increment {
        pos_m: half_vel * dt_s,
        vel_m_s: (r0.accel_m_s2 + r1.accel_m_s2) * h,
        dissipated_j: (r0.dissipation_w + r1.dissipation_w) * h,
    }
}
