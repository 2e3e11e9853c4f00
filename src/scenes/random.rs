//! Random initial conditions shared by the random scenes: a seeded generator, non-overlapping
//! positions, radii and colours.
//!
//! Positions come from a jittered lattice: the box is cut into square cells at least one
//! largest diameter wide, `n` distinct cells are drawn at random, and each disc is placed
//! uniformly inside its cell. Discs in different cells cannot overlap, placement is O(n),
//! and "does it fit" has an exact answer (cells ≥ n) instead of a rejection loop that may
//! never end. When the discs are small, cells are enlarged to about 4n in all so positions
//! spread over the whole box.

use super::params::SceneParams;
use crate::error::InputError;
use crate::forces::Body;
use crate::param::Param;
use crate::store::Discs;
use glam::DVec2;
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;

/// The generator: PCG-64, whose output stream is fixed by its specification, seeded from the
/// scene's `--seed`. Together with the pinned `rand` version in Cargo.lock, the same seed
/// gives the same initial conditions bit for bit.
#[must_use]
pub(super) fn rng(seed: u64) -> Pcg64 {
    Pcg64::seed_from_u64(seed)
}

/// A disc's place and size.
pub(super) struct Placed {
    pub pos_m: DVec2,
    pub radius_m: f64,
}

/// Place `p.n_discs` non-overlapping discs with radii uniform in [ratio·R, R] inside the
/// sub-rectangle `[origin, origin + size]` of the box.
pub(super) fn place(
    p: &SceneParams,
    rng: &mut Pcg64,
    origin_m: DVec2,
    size_m: DVec2,
) -> Result<Vec<Placed>, InputError> {
    let n = p.n_discs;
    let spread_m = (size_m.x * size_m.y / (4.0 * n as f64)).sqrt();
    let cell_m = (2.0 * p.radius_m).max(spread_m);
    let cols = (size_m.x / cell_m).floor();
    let rows = (size_m.y / cell_m).floor();
    if cols * rows < n as f64 {
        let fit = (size_m.x / (2.0 * p.radius_m)).floor() * (size_m.y / (2.0 * p.radius_m)).floor();
        return Err(InputError::param(
            Param::N,
            format!(
                "{n} discs of radius up to {} m do not fit in a {} × {} m area (at most {fit}); lower {} or {}, or enlarge the box",
                p.radius_m,
                size_m.x,
                size_m.y,
                Param::N,
                Param::Radius
            ),
        ));
    }
    let cols = cols as usize;
    let cells = rand::seq::index::sample(rng, cols * rows as usize, n);
    Ok(cells
        .into_iter()
        .map(|cell| {
            let radius_m = rng.random_range(p.radius_ratio * p.radius_m..=p.radius_m);
            let corner_m =
                origin_m + cell_m * DVec2::new((cell % cols) as f64, (cell / cols) as f64);
            let room_m = cell_m - 2.0 * radius_m;
            let jitter_m = DVec2::new(rng.random::<f64>(), rng.random::<f64>()) * room_m;
            Placed {
                pos_m: corner_m + radius_m + jitter_m,
                radius_m,
            }
        })
        .collect())
}

/// Random discs over the whole box: place them, then draw each one's mass, its velocity from
/// `velocity_m_s(rng, position)`, and its colour, in that order.
pub(super) fn scatter(
    p: &SceneParams,
    mut velocity_m_s: impl FnMut(&mut Pcg64, DVec2) -> DVec2,
) -> Result<Discs, InputError> {
    let mut rng = rng(p.seed);
    let box_m = DVec2::new(p.width_m, p.height_m);
    let mut discs = Discs::default();
    for placed in place(p, &mut rng, DVec2::ZERO, box_m)? {
        let mass_kg = mass_kg(p, &mut rng, placed.radius_m);
        let vel_m_s = velocity_m_s(&mut rng, placed.pos_m);
        let color = color(&mut rng);
        let body = Body {
            mass_kg,
            radius_m: placed.radius_m,
        };
        discs.push(placed.pos_m, vel_m_s, body, color);
    }
    Ok(discs)
}

/// A disc's mass: `mass·(r/R)²·u` with u uniform in [0.5, 1.5], so bigger discs tend to be
/// heavier, with a random density.
pub(super) fn mass_kg(p: &SceneParams, rng: &mut Pcg64, radius_m: f64) -> f64 {
    let area_ratio = (radius_m / p.radius_m).powi(2);
    p.mass_kg * area_ratio * rng.random_range(0.5..=1.5)
}

/// A velocity with a uniformly random direction and a speed uniform in [0, max].
pub(super) fn isotropic_velocity_m_s(rng: &mut Pcg64, max_speed_m_s: f64) -> DVec2 {
    let angle = rng.random_range(0.0..std::f64::consts::TAU);
    let speed = rng.random::<f64>() * max_speed_m_s;
    speed * DVec2::from_angle(angle)
}

/// A bright colour with a random hue.
pub(super) fn color(rng: &mut Pcg64) -> [u8; 3] {
    hsv_to_rgb(rng.random::<f64>(), 0.75, 0.95)
}

/// Hue, saturation, value in [0, 1] to sRGB bytes.
pub(super) fn hsv_to_rgb(h: f64, s: f64, v: f64) -> [u8; 3] {
    let h6 = (h.fract() * 6.0).min(5.999_999);
    let sector = h6.floor();
    let f = h6 - sector;
    let (p, q, t) = (v * (1.0 - s), v * (1.0 - s * f), v * (1.0 - s * (1.0 - f)));
    let (r, g, b) = match sector as u8 {
        0 => (v, t, p),
        1 => (q, v, p),
        2 => (p, v, t),
        3 => (p, q, v),
        4 => (t, p, v),
        _ => (v, p, q),
    };
    [r, g, b].map(|c| (c * 255.0).round() as u8)
}
