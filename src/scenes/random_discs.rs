//! `discs`: task 2. N discs (default 100) with random non-overlapping positions, random
//! velocities, masses, radii and colours, all drawn from `--seed`.

use super::lane::Lane;
use super::params::SceneParams;
use super::random;
use crate::error::InputError;
use crate::store::Discs;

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
    random::scatter(p, |rng, _| random::isotropic_velocity_m_s(rng, p.speed_m_s))
}
