//! `discs`: task 2. N discs (default 100) with random non-overlapping positions, random
//! velocities, masses, radii and colours, all drawn from `--seed`.

use super::{random, Lane, SceneParams};
use crate::error::InputError;
use crate::forces::Body;
use crate::world::Discs;
use glam::DVec2;

pub(super) fn defaults() -> SceneParams {
    SceneParams {
        duration_s: 20.0,
        n_discs: 100,
        radius_m: 0.2,
        speed_m_s: 2.0,
        ..SceneParams::default()
    }
}

pub(super) fn discs(p: &SceneParams, _lane: Lane) -> Result<Discs, InputError> {
    let mut rng = random::rng(p.seed);
    let box_m = DVec2::new(p.width_m, p.height_m);
    let mut discs = Discs::default();
    for placed in random::place(p, &mut rng, DVec2::ZERO, box_m)? {
        let mass_kg = random::mass_kg(p, &mut rng, placed.radius_m);
        let vel_m_s = random::velocity_m_s(&mut rng, p.speed_m_s);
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
