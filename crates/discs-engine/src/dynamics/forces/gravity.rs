//! Uniform gravity: a = (0, −g), potential energy m·g·y measured from the floor y = 0.

use super::force::{Body, Force};
use glam::DVec2;

/// Uniform gravity pointing down (−y).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Gravity {
    /// Magnitude g in m/s², ≥ 0. The CLI default is 9.81 in scenes that fall, 0 elsewhere.
    pub g_m_s2: f64,
}

impl Force for Gravity {
    fn depends_on_velocity(&self) -> bool {
        false
    }
    fn acceleration_m_s2(&self, _pos_m: DVec2, _vel_m_s: DVec2, _body: Body) -> DVec2 {
        DVec2::new(0.0, -self.g_m_s2)
    }
    fn potential_energy_j(&self, pos_m: DVec2, body: Body) -> f64 {
        body.mass_kg * self.g_m_s2 * pos_m.y
    }
}
