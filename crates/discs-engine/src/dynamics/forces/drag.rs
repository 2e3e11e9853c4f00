//! Stokes drag on a sphere, F = −6πμRv, so a = F/m (the lecture's task 3).
//!
//! The disc is treated as a sphere of the same radius moving through a fluid of dynamic
//! viscosity μ, in the creeping-flow (low Reynolds number) regime where Stokes' law holds.
//! The velocity relaxes with time constant τ = m/(6πμR) toward the terminal velocity
//! g·τ = m·g/(6πμR).

use super::force::{Body, Force};
use glam::DVec2;
use std::f64::consts::PI;

/// Linear (Stokes) drag.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct StokesDrag {
    /// Dynamic viscosity μ in Pa·s, ≥ 0 (water ≈ 0.001, glycerine ≈ 1.4).
    pub viscosity_pa_s: f64,
}

impl StokesDrag {
    /// Drag coefficient b = 6πμR in kg/s, so that F = −b·v.
    #[must_use]
    pub fn coefficient_kg_s(&self, body: Body) -> f64 {
        6.0 * PI * self.viscosity_pa_s * body.radius_m
    }

    /// Relaxation time τ = m/(6πμR) in seconds; infinite when μ = 0.
    #[must_use]
    pub fn relaxation_time_s(&self, body: Body) -> f64 {
        body.mass_kg / self.coefficient_kg_s(body)
    }
}

impl Force for StokesDrag {
    fn depends_on_velocity(&self) -> bool {
        true
    }
    fn acceleration_m_s2(&self, _pos_m: DVec2, vel_m_s: DVec2, body: Body) -> DVec2 {
        -self.coefficient_kg_s(body) / body.mass_kg * vel_m_s
    }
    fn dissipation_w(&self, vel_m_s: DVec2, body: Body) -> f64 {
        self.coefficient_kg_s(body) * vel_m_s.length_squared()
    }
}
