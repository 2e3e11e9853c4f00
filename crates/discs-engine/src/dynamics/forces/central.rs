//! An inverse-square pull toward a fixed centre (the lecture's task 5), with Plummer softening.
//!
//! a = −k·r⃗ / (r² + ε²)^{3/2} and U = −k·m / √(r² + ε²), where r⃗ runs from the centre to the
//! disc. For r ≫ ε this is the inverse-square law F = −k·m·r̂/r². The softening length ε keeps
//! the force finite: at r = 0 the acceleration is exactly zero and U = −k·m/ε, so the centre
//! never produces a NaN or an infinite kick. With ε = 0 the force is the bare inverse square and
//! r = 0 is still answered with zero acceleration rather than NaN.

use super::force::{Body, Force};
use glam::DVec2;

/// Attraction toward `centre_m` with strength k (like G·M of a point mass).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct CentralPull {
    /// The attracting point in metres; scenes put it at the box centre (W/2, H/2).
    pub centre_m: DVec2,
    /// Strength k in m³/s², ≥ 0. A circular orbit of radius r has speed √(k/r).
    pub strength_m3_s2: f64,
    /// Softening length ε in metres, ≥ 0. CLI default 0.25 m.
    pub softening_m: f64,
}

impl CentralPull {
    /// The potential energy of `body` at `rel_m` from the centre, in joules.
    #[must_use]
    pub fn potential_energy_at_j(&self, rel_m: DVec2, body: Body) -> f64 {
        let r2 = rel_m.length_squared() + self.softening_m * self.softening_m;
        if r2 == 0.0 {
            return 0.0;
        }
        -self.strength_m3_s2 * body.mass_kg / r2.sqrt()
    }

    /// The acceleration of a disc at `rel_m` from the centre.
    #[must_use]
    pub fn acceleration_at_m_s2(&self, rel_m: DVec2) -> DVec2 {
        let r2 = rel_m.length_squared() + self.softening_m * self.softening_m;
        if r2 == 0.0 {
            return DVec2::ZERO;
        }
        -self.strength_m3_s2 * rel_m / (r2 * r2.sqrt())
    }
}

impl Force for CentralPull {
    fn depends_on_velocity(&self) -> bool {
        false
    }
    fn acceleration_m_s2(&self, pos_m: DVec2, _vel_m_s: DVec2, _body: Body) -> DVec2 {
        self.acceleration_at_m_s2(pos_m - self.centre_m)
    }
    fn potential_energy_j(&self, pos_m: DVec2, body: Body) -> f64 {
        self.potential_energy_at_j(pos_m - self.centre_m, body)
    }
}
