//! The recording's look, shared by the recorder and its views: the neutral grey, how long
//! a velocity arrow is, the log-drift floor, the least range of the Z plot, how often a gas's
//! thermodynamics are logged, and how labels are moved apart.

use crate::world::World;

/// The floor of the log-scale drift view: a run whose |drift| is below it (an exact run, or
/// round-off) is drawn as a flat line at log₁₀ of it.
pub const DRIFT_FLOOR: f64 = 1e-17;

/// Velocity arrows show the distance covered in this many seconds, at most ([`arrow_time_s`]).
pub const ARROW_TIME_S: f64 = 0.2;
/// The longest a velocity arrow is drawn at the discs' starting rms speed, as a fraction of
/// the box's larger side: fast discs' arrows are shortened to it, so they do not bury the
/// box (a 10 m/s gas drew 2 m arrows in a 10 m box).
pub const ARROW_BOX_FRACTION: f64 = 0.04;

/// The time `world`'s velocity arrows show the distance covered in: [`ARROW_TIME_S`], or
/// less, so that an arrow at the discs' rms speed is at most [`ARROW_BOX_FRACTION`] of the
/// box's larger side.
#[must_use]
pub fn arrow_time_s(world: &World) -> f64 {
    let d = &world.discs;
    let mean_square =
        d.vel_m_s.iter().map(|v| v.length_squared()).sum::<f64>() / d.len().max(1) as f64;
    let side_m = world.walls.width_m.max(world.walls.height_m);
    let limit_s = ARROW_BOX_FRACTION * side_m / mean_square.sqrt();
    if limit_s.is_finite() {
        ARROW_TIME_S.min(limit_s)
    } else {
        ARROW_TIME_S
    }
}

/// Where labels wanted at heights `wanted` go so that none covers another: moved apart
/// until any two are at least `gap` apart:
/// sorted, pushed up from the lowest, then the whole set shifted back by the mean push, so
/// that it stays centred where it was wanted.
#[must_use]
pub fn spread(wanted: &[f64], gap: f64) -> Vec<f64> {
    let mut order: Vec<usize> = (0..wanted.len()).collect();
    order.sort_by(|&a, &b| wanted[a].total_cmp(&wanted[b]));
    let mut at = wanted.to_vec();
    for k in 1..order.len() {
        let (below, this) = (order[k - 1], order[k]);
        at[this] = at[this].max(at[below] + gap);
    }
    let shift = at.iter().zip(wanted).map(|(a, w)| a - w).sum::<f64>() / at.len().max(1) as f64;
    at.iter().map(|a| a - shift).collect()
}

/// The least range the Z plot shows, ± this fraction of the hard-disc reference: two
/// invisible series keep its autoscale from zooming into a band of a few percent with one
/// tick.
pub const Z_LEAST_RANGE: f64 = 0.1;

/// Simulated time between two logged values of a gas's thermodynamics (kT, Z, the speed
/// histogram and H): enough for the relaxation to play, at a small cost per logged frame.
pub const SPEEDS_EVERY_S: f64 = 0.05;

/// The plots' neutral colour: a lone run's series, the energy total, the laws drawn beside
/// a measurement. A mid grey, which reads on the native viewer's dark theme and on the web
/// viewer's light one alike (white vanished on the light one).
pub const NEUTRAL_RGB: [u8; 3] = [160, 160, 160];
