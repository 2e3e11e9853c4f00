//! `orbit`: task 5. N discs (default 20) at random positions are pulled toward the box centre
//! by a softened inverse-square force of strength k (default 50 m³/s²). Each starts on a
//! counter-clockwise tangent at 70–100 % of the local circular speed, so the orbits are
//! ellipses of various eccentricities; discs far out may still touch the walls and bounce.

use super::lane::Lane;
use super::params::SceneParams;
use super::random;
use crate::error::InputError;
use crate::store::Discs;
use glam::DVec2;
use rand::Rng;

pub(super) fn defaults() -> SceneParams {
    SceneParams {
        duration_s: 20.0,
        n_discs: 20,
        radius_m: 0.2,
        central_strength_m3_s2: 50.0,
        ..SceneParams::default()
    }
}

pub(super) fn discs(p: &SceneParams, _lane: Lane) -> Result<Discs, InputError> {
    let centre_m = 0.5 * DVec2::new(p.width_m, p.height_m);
    let eps2 = p.softening_m * p.softening_m;
    random::scatter(p, |rng, pos_m| {
        let r_m = pos_m - centre_m;
        let r2 = r_m.length_squared();
        // Circular speed of the softened force: v² = k·r²/(r² + ε²)^{3/2}.
        let circular_m_s = (p.central_strength_m3_s2 * r2 / (r2 + eps2).powf(1.5)).sqrt();
        r_m.perp().normalize_or_zero() * circular_m_s * rng.random_range(0.7..=1.0)
    })
}
