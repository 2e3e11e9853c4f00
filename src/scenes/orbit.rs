//! `orbit`: task 5. N discs (default 20) at random positions are pulled toward the box centre
//! by a softened inverse-square force of strength k (default 50 m³/s²). Each starts on a
//! counter-clockwise tangent at 70–100 % of the local circular speed, so the orbits are
//! ellipses of various eccentricities; discs far out may still touch the walls and bounce.

use super::{random, Lane, SceneParams};
use crate::error::InputError;
use crate::forces::Body;
use crate::world::Discs;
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
    let mut rng = random::rng(p.seed);
    let box_m = DVec2::new(p.width_m, p.height_m);
    let centre_m = 0.5 * box_m;
    let eps2 = p.softening_m * p.softening_m;
    let mut discs = Discs::default();
    for placed in random::place(p, &mut rng, DVec2::ZERO, box_m)? {
        let mass_kg = random::mass_kg(p, &mut rng, placed.radius_m);
        let r_m = placed.pos_m - centre_m;
        let r2 = r_m.length_squared();
        // Circular speed of the softened force: v² = k·r²/(r² + ε²)^{3/2}.
        let circular_m_s = (p.central_strength_m3_s2 * r2 / (r2 + eps2).powf(1.5)).sqrt();
        let tangent = r_m.perp().normalize_or_zero();
        let vel_m_s = tangent * circular_m_s * rng.random_range(0.7..=1.0);
        let color = random::color(&mut rng);
        discs.push(
            placed.pos_m,
            vel_m_s,
            Body {
                mass_kg,
                radius_m: placed.radius_m,
            },
            color,
        );
    }
    Ok(discs)
}
