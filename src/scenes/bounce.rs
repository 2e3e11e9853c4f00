//! `bounce`: task 1. One disc starts at (W/4, H/3) moving at `--speed` at 37° to the x axis,
//! and bounces off all four walls without ever sticking out past them.

use super::lane::Lane;
use super::params::SceneParams;
use crate::error::InputError;
use crate::forces::Body;
use crate::store::Discs;
use glam::DVec2;

pub(super) fn defaults() -> SceneParams {
    SceneParams {
        duration_s: 20.0,
        speed_m_s: 4.0,
        ..SceneParams::default()
    }
}

pub(super) fn discs(p: &SceneParams, _lane: Lane) -> Result<Discs, InputError> {
    let mut discs = Discs::default();
    let start_m = DVec2::new(0.25 * p.width_m, p.height_m / 3.0).clamp(
        DVec2::splat(p.radius_m),
        DVec2::new(p.width_m, p.height_m) - p.radius_m,
    );
    discs.push(
        start_m,
        p.speed_m_s * DVec2::from_angle(37f64.to_radians()),
        Body {
            mass_kg: p.mass_kg,
            radius_m: p.radius_m,
        },
        [60, 140, 230],
    );
    Ok(discs)
}
