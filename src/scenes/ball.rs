//! `ball`: the lecture's bouncing ball. One disc starts at rest at (W/2, H/2) and falls under
//! gravity, moving vertically only, integrated by default with the lecture's explicit Euler
//! loop and dt = 0.01 s, so the energy it gains at every bounce is visible in the drift plot.

use super::lane::Lane;
use super::params::SceneParams;
use crate::error::InputError;
use crate::forces::Body;
use crate::integrators::Integrator;
use crate::store::Discs;
use glam::DVec2;

pub(super) fn defaults() -> SceneParams {
    SceneParams {
        integrator: Integrator::Euler,
        dt_s: 0.01,
        gravity_m_s2: 9.81,
        ..SceneParams::default()
    }
}

pub(super) fn discs(p: &SceneParams, _lane: Lane) -> Result<Discs, InputError> {
    let mut discs = Discs::default();
    discs.push(
        DVec2::new(0.5 * p.width_m, 0.5 * p.height_m),
        DVec2::new(0.0, -p.speed_m_s),
        Body {
            mass_kg: p.mass_kg,
            radius_m: p.radius_m,
        },
        [230, 80, 60],
    );
    Ok(discs)
}
