//! Time integrators, one file per method, all behind one small contract.
//!
//! Forces in `discs` act on each disc separately (collisions are impulses applied after the
//! step), so an integrator advances one disc's [`DiscState`] by `dt_s` given a [`Rates`] hook
//! that returns the acceleration and the dissipated power at any (position, velocity).
//!
//! The state carries the energy dissipated so far, E_diss, as a third variable with
//! dE_diss/dt = P_diss(v). Each method integrates it with the same scheme it uses for x and v,
//! so the energy balance E_kin + E_pot + E_diss = E0 holds to the method's own order and the
//! logged drift measures integrator error alone.
//!
//! | method | order | force evaluations per step | symplectic |
//! |---|---|---|---|
//! | [`Integrator::Euler`] | 1 | 1 | no |
//! | [`Integrator::SemiImplicitEuler`] | 1 | 1 | yes |
//! | [`Integrator::Midpoint`] | 2 | 2 | no |
//! | [`Integrator::Rk4`] | 4 | 4 | no |
//! | [`Integrator::Verlet`] | 2 | 2 | yes |

mod euler;
mod midpoint;
mod rk4;
mod semi_implicit_euler;
mod verlet;

use crate::forces::{Body, Force};
use glam::DVec2;
use std::fmt;
use std::str::FromStr;

/// One disc's dynamic state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DiscState {
    /// Position in metres (y up).
    pub pos_m: DVec2,
    /// Velocity in m/s.
    pub vel_m_s: DVec2,
    /// Mechanical energy this disc has lost to velocity-dependent forces so far, in joules.
    pub dissipated_j: f64,
}

/// The time derivative of the velocity and of the dissipated energy.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rate {
    /// dv/dt in m/s².
    pub accel_m_s2: DVec2,
    /// dE_diss/dt in watts (≥ 0).
    pub dissipation_w: f64,
}

/// The force hook an integrator calls.
pub trait Rates {
    /// Acceleration and dissipated power at this position and velocity.
    fn rate(&self, pos_m: DVec2, vel_m_s: DVec2) -> Rate;
    /// Whether [`Rates::rate`] depends on the velocity.
    fn depends_on_velocity(&self) -> bool;
}

/// The forces of a scene acting on one particular disc.
pub struct DiscForces<'a, F: Force> {
    /// The forces.
    pub forces: &'a F,
    /// The disc they act on.
    pub body: Body,
}

impl<F: Force> Rates for DiscForces<'_, F> {
    #[inline]
    fn rate(&self, pos_m: DVec2, vel_m_s: DVec2) -> Rate {
        Rate {
            accel_m_s2: self.forces.acceleration_m_s2(pos_m, vel_m_s, self.body),
            dissipation_w: self.forces.dissipation_w(vel_m_s, self.body),
        }
    }
    #[inline]
    fn depends_on_velocity(&self) -> bool {
        self.forces.depends_on_velocity()
    }
}

/// Named sub-step: change the velocity by `accel · h`.
#[inline]
#[must_use]
pub(crate) fn kick(vel_m_s: DVec2, accel_m_s2: DVec2, h_s: f64) -> DVec2 {
    vel_m_s + accel_m_s2 * h_s
}

/// Named sub-step: move the position by `vel · h`.
#[inline]
#[must_use]
pub(crate) fn drift(pos_m: DVec2, vel_m_s: DVec2, h_s: f64) -> DVec2 {
    pos_m + vel_m_s * h_s
}

/// The integration methods, chosen by name on the command line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Integrator {
    /// Explicit (forward) Euler, the lecture's loop: `x += v·dt; v += a·dt`.
    Euler,
    /// Semi-implicit (symplectic) Euler: `v += a·dt; x += v·dt`.
    SemiImplicitEuler,
    /// Explicit midpoint, a second-order Runge–Kutta method.
    Midpoint,
    /// The classical fourth-order Runge–Kutta method.
    Rk4,
    /// Velocity Verlet (kick–drift–kick leapfrog).
    Verlet,
}

impl Integrator {
    /// Every integrator, in order of the lecture.
    pub const ALL: [Integrator; 5] = [
        Integrator::Euler,
        Integrator::SemiImplicitEuler,
        Integrator::Midpoint,
        Integrator::Rk4,
        Integrator::Verlet,
    ];

    /// The name used on the command line and in recordings.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Integrator::Euler => "euler",
            Integrator::SemiImplicitEuler => "semi-implicit-euler",
            Integrator::Midpoint => "midpoint",
            Integrator::Rk4 => "rk4",
            Integrator::Verlet => "verlet",
        }
    }

    /// Global order of accuracy for smooth forces.
    #[must_use]
    pub fn order(self) -> u32 {
        match self {
            Integrator::Euler | Integrator::SemiImplicitEuler => 1,
            Integrator::Midpoint | Integrator::Verlet => 2,
            Integrator::Rk4 => 4,
        }
    }

    /// Force evaluations per step.
    #[must_use]
    pub fn force_evaluations(self) -> u32 {
        match self {
            Integrator::Euler | Integrator::SemiImplicitEuler => 1,
            Integrator::Midpoint | Integrator::Verlet => 2,
            Integrator::Rk4 => 4,
        }
    }

    /// Whether the method is symplectic for velocity-independent forces.
    #[must_use]
    pub fn is_symplectic(self) -> bool {
        matches!(self, Integrator::SemiImplicitEuler | Integrator::Verlet)
    }

    /// Advance one disc by `dt_s` seconds.
    #[inline]
    #[must_use]
    pub fn step(self, state: DiscState, dt_s: f64, rates: &impl Rates) -> DiscState {
        match self {
            Integrator::Euler => euler::step(state, dt_s, rates),
            Integrator::SemiImplicitEuler => semi_implicit_euler::step(state, dt_s, rates),
            Integrator::Midpoint => midpoint::step(state, dt_s, rates),
            Integrator::Rk4 => rk4::step(state, dt_s, rates),
            Integrator::Verlet => verlet::step(state, dt_s, rates),
        }
    }
}

impl fmt::Display for Integrator {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// The names [`Integrator::from_str`] accepts, for error messages.
pub const INTEGRATOR_NAMES: &str = "euler, semi-implicit-euler, midpoint, rk4, verlet";

impl FromStr for Integrator {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "euler" | "explicit-euler" => Ok(Integrator::Euler),
            "semi-implicit-euler" | "symplectic-euler" => Ok(Integrator::SemiImplicitEuler),
            "midpoint" | "rk2" => Ok(Integrator::Midpoint),
            "rk4" => Ok(Integrator::Rk4),
            "verlet" | "velocity-verlet" => Ok(Integrator::Verlet),
            other => Err(format!(
                "unknown integrator '{other}' (allowed: {INTEGRATOR_NAMES})"
            )),
        }
    }
}
