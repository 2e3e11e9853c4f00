//! The one small contract every method works to: a disc's state and the increment of a step,
//! the force hook a method calls, and the named kick and drift sub-steps.

use crate::dynamics::forces::{Body, Force, ForceSet};
use glam::DVec2;

/// One disc's dynamic state.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct DiscState {
    /// Position in metres (y up).
    pub pos_m: DVec2,
    /// Velocity in m/s.
    pub vel_m_s: DVec2,
    /// Mechanical energy this disc has lost to velocity-dependent forces so far, in joules.
    pub dissipated_j: f64,
}

/// The change of a [`DiscState`] over one step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Increment {
    /// Δx in metres.
    pub pos_m: DVec2,
    /// Δv in m/s.
    pub vel_m_s: DVec2,
    /// ΔE_diss in joules.
    pub dissipated_j: f64,
}

/// What of an [`Increment`] lies below its last bit: the compensation of a method that sums
/// its sub-steps compensated ([`super::Integrator::Ias15`]); zero for the others. Adding it with the
/// increment keeps a long run's round-off from recurring orbit after orbit.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Rounding {
    /// Below Δx, in metres.
    pub pos_m: DVec2,
    /// Below Δv, in m/s.
    pub vel_m_s: DVec2,
}

impl DiscState {
    /// This state plus `inc`, added plainly (no compensation).
    #[must_use]
    pub fn plus(self, inc: Increment) -> DiscState {
        DiscState {
            pos_m: self.pos_m + inc.pos_m,
            vel_m_s: self.vel_m_s + inc.vel_m_s,
            dissipated_j: self.dissipated_j + inc.dissipated_j,
        }
    }
}

/// The time derivative of the velocity and of the dissipated energy.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rate {
    /// dv/dt in m/s².
    pub accel_m_s2: DVec2,
    /// dE_diss/dt in watts (≥ 0).
    pub dissipation_w: f64,
}

/// The forces split as a = c − γ·v + a_rest(x): a constant acceleration c (gravity), a linear
/// drag rate γ = 6πμR/m (Stokes drag), and the rest, which depends on position only.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinearSplit {
    /// c in m/s².
    pub constant_m_s2: DVec2,
    /// γ = 1/τ in 1/s, ≥ 0.
    pub drag_rate_per_s: f64,
    /// The disc's mass in kg, for the dissipated energy.
    pub mass_kg: f64,
}

/// The force hook an integrator calls.
pub trait Rates {
    /// Acceleration and dissipated power at this position and velocity.
    fn rate(&self, pos_m: DVec2, vel_m_s: DVec2) -> Rate;
    /// [`Rates::rate`] at the position `base_m + offset_m[0] + offset_m[1]`, for a caller
    /// that keeps a position's parts apart (IAS15: the step's start, the sub-step's offset
    /// from it, and the node's from that, plus what lies below their last bits): the central
    /// pull then takes the disc's offset from its centre as
    /// ((base − centre) + offset₀) + offset₁, rounded once at its own scale instead of at the
    /// base's. Default: the plain sum.
    fn rate_near(&self, base_m: DVec2, offset_m: [DVec2; 2], vel_m_s: DVec2) -> Rate {
        self.rate(base_m + offset_m[0] + offset_m[1], vel_m_s)
    }
    /// Whether [`Rates::rate`] depends on the velocity.
    fn depends_on_velocity(&self) -> bool;
    /// The linear part of the forces, for [`super::Integrator::ExpLeapfrog`].
    fn split(&self) -> LinearSplit;
    /// The position-dependent rest a_rest(x) of the forces, in m/s².
    fn rest_m_s2(&self, pos_m: DVec2) -> DVec2;
}

/// The forces of a scene acting on one particular disc.
pub struct DiscForces<'a> {
    /// The forces.
    pub forces: &'a ForceSet,
    /// The disc they act on.
    pub body: Body,
}

impl Rates for DiscForces<'_> {
    #[inline]
    fn rate_near(&self, base_m: DVec2, offset_m: [DVec2; 2], vel_m_s: DVec2) -> Rate {
        Rate {
            accel_m_s2: self
                .forces
                .acceleration_near_m_s2(base_m, offset_m, vel_m_s, self.body),
            dissipation_w: self.forces.dissipation_w(vel_m_s, self.body),
        }
    }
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
    #[inline]
    fn split(&self) -> LinearSplit {
        LinearSplit {
            constant_m_s2: self.forces.constant_acceleration_m_s2(),
            drag_rate_per_s: self.forces.drag_rate_per_s(self.body),
            mass_kg: self.body.mass_kg,
        }
    }
    #[inline]
    fn rest_m_s2(&self, pos_m: DVec2) -> DVec2 {
        self.forces.position_acceleration_m_s2(pos_m, self.body)
    }
}

/// Named sub-step: change the velocity by `accel · h`.
#[inline]
#[must_use]
pub(crate) fn kick(vel_m_s: DVec2, accel_m_s2: DVec2, h_s: f64) -> DVec2 {
    vel_m_s + accel_m_s2 * h_s
}

/// The acceleration in a kick–drift chain that runs on the offsets Δx, Δv from its start
/// `s` (`yoshida4`, `blanes_moan`): at the position s.pos + Δx + `low_m`, its parts kept
/// apart ([`Rates::rate_near`]), and the velocity s.vel + Δv.
#[inline]
#[must_use]
pub(crate) fn accel_at_offset(
    rates: &impl Rates,
    s: DiscState,
    low_m: DVec2,
    dx: DVec2,
    dv: DVec2,
) -> DVec2 {
    rates
        .rate_near(s.pos_m, [dx, low_m], s.vel_m_s + dv)
        .accel_m_s2
}

/// Named sub-step: move the position by `vel · h`.
#[inline]
#[must_use]
pub(crate) fn drift(pos_m: DVec2, vel_m_s: DVec2, h_s: f64) -> DVec2 {
    pos_m + vel_m_s * h_s
}
