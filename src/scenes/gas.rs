//! `gas` and `collisions`: task 4, discs that collide with each other.
//!
//! `gas` is a hard-disc gas (not an ideal one: the discs take up room): N discs (default
//! 1000) covering 15% of the box, with no gravity and no drag and elastic (e = 1) collisions
//! with each other and the walls. Energy
//! and momentum are then conserved exactly by the dynamics, so it is the test bed for
//! conservation and for speed. `collisions` is the same with gravity (default 9.81 m/s²) and
//! 200 discs covering 25% of the box, so the discs pile up and keep bouncing.
//!
//! Both place discs like `discs` (random, non-overlapping, from `--seed`); the largest radius
//! follows from `--area-fraction` and N, so that any N fills the box alike.

use super::params::SceneParams;

pub(super) fn gas_defaults() -> SceneParams {
    SceneParams {
        duration_s: 10.0,
        n_discs: 1000,
        speed_m_s: 1.0,
        collide: true,
        area_fraction: Some(0.15),
        ..SceneParams::default()
    }
}

pub(super) fn collisions_defaults() -> SceneParams {
    SceneParams {
        duration_s: 10.0,
        n_discs: 200,
        speed_m_s: 2.0,
        gravity_m_s2: 9.81,
        collide: true,
        area_fraction: Some(0.25),
        ..SceneParams::default()
    }
}
