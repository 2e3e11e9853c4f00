//! Forces acting on a single disc.
//!
//! Every force is a small type implementing [`Force`]. A scene holds a [`ForceSet`]: each force
//! is an `Option`, and an absent force costs nothing, not even a branch per disc beyond the
//! `Option` check. Forces act on one disc at a time; interactions between discs (collisions)
//! are impulses handled outside the integrator.
//!
//! Coordinates are physics coordinates: x to the right, y **up**, SI units throughout.

mod central;
mod drag;
mod force;
mod gravity;

pub use central::CentralPull;
pub use drag::StokesDrag;
pub use force::{Body, Force};
pub use gravity::Gravity;

use glam::DVec2;

/// The forces of a scene. `None` means the scene does not have that force.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ForceSet {
    /// Uniform gravity, pointing down (−y). Default: none.
    pub gravity: Option<Gravity>,
    /// Stokes drag F = −6πμRv. Default: none.
    pub drag: Option<StokesDrag>,
    /// Inverse-square pull toward a fixed centre. Default: none.
    pub central: Option<CentralPull>,
}

impl ForceSet {
    /// Whether no force acts: every disc then flies in a straight line, x + v·dt, which every
    /// integrator gives exactly, so a step need evaluate nothing (the `gas` scene).
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.gravity.is_none() && self.drag.is_none() && self.central.is_none()
    }

    /// The constant part of the acceleration (gravity), in m/s².
    #[must_use]
    pub fn constant_acceleration_m_s2(&self) -> DVec2 {
        self.gravity
            .map_or(DVec2::ZERO, |g| DVec2::new(0.0, -g.g_m_s2))
    }

    /// The linear drag rate γ = 6πμR/m = 1/τ of this disc, in 1/s (0 without drag).
    #[must_use]
    pub fn drag_rate_per_s(&self, body: Body) -> f64 {
        self.drag
            .map_or(0.0, |d| d.coefficient_kg_s(body) / body.mass_kg)
    }

    /// The acceleration at the position `base_m + offset_m[0] + offset_m[1]`, with the
    /// central pull's offset from its centre taken as ((base − centre) + offset₀) + offset₁
    /// ([`crate::dynamics::integrators::Rates::rate_near`]).
    #[must_use]
    pub fn acceleration_near_m_s2(
        &self,
        base_m: DVec2,
        [offset_m, low_m]: [DVec2; 2],
        vel_m_s: DVec2,
        body: Body,
    ) -> DVec2 {
        // Gravity and drag do not depend on the position.
        self.gravity.acceleration_m_s2(base_m, vel_m_s, body)
            + self.drag.acceleration_m_s2(base_m, vel_m_s, body)
            + self.central.map_or(DVec2::ZERO, |c| {
                c.acceleration_at_m_s2(((base_m - c.centre_m) + offset_m) + low_m)
            })
    }

    /// The potential energy at `base_m + offset_m`, with the central pull's offset from its
    /// centre taken as (base − centre) + offset, as [`ForceSet::acceleration_near_m_s2`].
    #[must_use]
    pub fn potential_energy_near_j(&self, base_m: DVec2, offset_m: DVec2, body: Body) -> f64 {
        // Gravity's potential is linear: the offset (below the base's last bit for a carry)
        // would only round away.
        self.gravity.potential_energy_j(base_m, body)
            + self.drag.potential_energy_j(base_m, body)
            + self.central.map_or(0.0, |c| {
                c.potential_energy_at_j((base_m - c.centre_m) + offset_m, body)
            })
    }

    /// The position-dependent rest of the acceleration (the central pull), in m/s².
    #[must_use]
    pub fn position_acceleration_m_s2(&self, pos_m: DVec2, body: Body) -> DVec2 {
        self.central.acceleration_m_s2(pos_m, DVec2::ZERO, body)
    }
}

impl Force for ForceSet {
    fn depends_on_velocity(&self) -> bool {
        self.gravity.depends_on_velocity()
            || self.drag.depends_on_velocity()
            || self.central.depends_on_velocity()
    }
    fn acceleration_m_s2(&self, pos_m: DVec2, vel_m_s: DVec2, body: Body) -> DVec2 {
        self.gravity.acceleration_m_s2(pos_m, vel_m_s, body)
            + self.drag.acceleration_m_s2(pos_m, vel_m_s, body)
            + self.central.acceleration_m_s2(pos_m, vel_m_s, body)
    }
    fn potential_energy_j(&self, pos_m: DVec2, body: Body) -> f64 {
        self.gravity.potential_energy_j(pos_m, body)
            + self.drag.potential_energy_j(pos_m, body)
            + self.central.potential_energy_j(pos_m, body)
    }
    fn dissipation_w(&self, vel_m_s: DVec2, body: Body) -> f64 {
        self.gravity.dissipation_w(vel_m_s, body)
            + self.drag.dissipation_w(vel_m_s, body)
            + self.central.dissipation_w(vel_m_s, body)
    }
}
