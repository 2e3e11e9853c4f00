//! The shade of a run in a dt sweep: each integrator's colour, darker for a finer dt.

/// The darkest shade a sweep gives its smallest dt, as a fraction of the colour's brightness.
pub const DARKEST_SHADE: f64 = 0.6;

/// `rgb` shaded for step `rank` of `count` time steps, ranked from the largest dt (0, the
/// colour itself) to the smallest ([`DARKEST_SHADE`] of it): darker is finer.
#[must_use]
pub fn shaded(rgb: [u8; 3], rank: usize, count: usize) -> [u8; 3] {
    let f = if count > 1 {
        1.0 - (1.0 - DARKEST_SHADE) * rank as f64 / (count - 1) as f64
    } else {
        1.0
    };
    rgb.map(|c| (f64::from(c) * f).round() as u8)
}
