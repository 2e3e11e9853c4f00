//! What a force is: the body it acts on, and the contract every force keeps.

use glam::DVec2;

/// The properties of a disc that forces depend on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Body {
    /// Mass in kilograms. Always > 0.
    pub mass_kg: f64,
    /// Radius in metres. Always > 0.
    pub radius_m: f64,
}

/// A force acting on one disc.
pub trait Force {
    /// Whether [`Force::acceleration_m_s2`] reads the velocity. Integrators that split position
    /// and velocity updates (velocity Verlet) need to know.
    fn depends_on_velocity(&self) -> bool;

    /// Acceleration a = F/m in m/s² of a disc at `pos_m` moving at `vel_m_s`.
    #[must_use]
    fn acceleration_m_s2(&self, pos_m: DVec2, vel_m_s: DVec2, body: Body) -> DVec2;

    /// Potential energy in joules of a conservative force; 0 for a dissipative one.
    #[must_use]
    fn potential_energy_j(&self, _pos_m: DVec2, _body: Body) -> f64 {
        0.0
    }

    /// Power in watts taken out of the disc's mechanical energy (≥ 0), 0 for a conservative
    /// force. Integrated over time it is the dissipated energy E_diss.
    #[must_use]
    fn dissipation_w(&self, _vel_m_s: DVec2, _body: Body) -> f64 {
        0.0
    }
}

/// An absent force: contributes nothing.
impl<F: Force> Force for Option<F> {
    fn depends_on_velocity(&self) -> bool {
        self.as_ref().is_some_and(F::depends_on_velocity)
    }
    fn acceleration_m_s2(&self, pos_m: DVec2, vel_m_s: DVec2, body: Body) -> DVec2 {
        self.as_ref()
            .map_or(DVec2::ZERO, |f| f.acceleration_m_s2(pos_m, vel_m_s, body))
    }
    fn potential_energy_j(&self, pos_m: DVec2, body: Body) -> f64 {
        self.as_ref()
            .map_or(0.0, |f| f.potential_energy_j(pos_m, body))
    }
    fn dissipation_w(&self, vel_m_s: DVec2, body: Body) -> f64 {
        self.as_ref()
            .map_or(0.0, |f| f.dissipation_w(vel_m_s, body))
    }
}
