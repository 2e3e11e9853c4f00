//! The box: walls at x = 0, x = W, y = 0 and y = H that reflect discs with restitution e.
//!
//! After every step each disc is confined to R ≤ x ≤ W − R and R ≤ y ≤ H − R (the lecture's
//! task 1: a disc never sticks out past a wall). A disc that crossed a wall during the step
//! is mirrored back: the overshoot d becomes e·d on the inside and the normal velocity becomes
//! −e times itself. For constant velocity this is exactly where an event-driven bounce would
//! put the disc. A disc so fast that it would cross the box several times in one step is
//! reflected up to [`MAX_EXACT_REFLECTIONS`] times this way; past that the position is folded
//! back into the box (modulo 2·(W − 2R)), the velocity is multiplied by (−e)^k for k wall
//! crossings, and e no longer shortens the overshoot. A final clamp absorbs round-off, so the
//! bound holds at any speed and any dt for every finite state.

use glam::DVec2;

/// Mirror reflections done one by one before falling back to folding.
pub const MAX_EXACT_REFLECTIONS: u32 = 4;

/// A W×H box with reflecting walls.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Walls {
    /// Box width W in metres, > 0. CLI default 10 m.
    pub width_m: f64,
    /// Box height H in metres, > 0. CLI default 10 m.
    pub height_m: f64,
    /// Coefficient of restitution e in [0, 1]: the fraction of the normal speed kept at a
    /// bounce. CLI default 1 (perfectly elastic).
    pub restitution: f64,
}

impl Walls {
    /// Confine one disc of radius `radius_m`, reflecting it off any wall it crossed. Returns the
    /// new position and velocity. The caller must ensure 2R < W and 2R < H and a finite state.
    #[must_use]
    pub fn confine(&self, pos_m: DVec2, vel_m_s: DVec2, radius_m: f64) -> (DVec2, DVec2) {
        let (x, vx) = reflect_axis(
            pos_m.x,
            vel_m_s.x,
            radius_m,
            self.width_m - radius_m,
            self.restitution,
        );
        let (y, vy) = reflect_axis(
            pos_m.y,
            vel_m_s.y,
            radius_m,
            self.height_m - radius_m,
            self.restitution,
        );
        (DVec2::new(x, y), DVec2::new(vx, vy))
    }

    /// Whether a disc of this radius lies inside the box (R ≤ x ≤ W−R, R ≤ y ≤ H−R).
    #[must_use]
    pub fn contains(&self, pos_m: DVec2, radius_m: f64) -> bool {
        (radius_m..=self.width_m - radius_m).contains(&pos_m.x)
            && (radius_m..=self.height_m - radius_m).contains(&pos_m.y)
    }
}

/// Reflect a coordinate `x` moving at `v` back into [lo, hi].
fn reflect_axis(mut x: f64, mut v: f64, lo: f64, hi: f64, e: f64) -> (f64, f64) {
    for _ in 0..MAX_EXACT_REFLECTIONS {
        if x < lo {
            x = lo + e * (lo - x);
        } else if x > hi {
            x = hi - e * (x - hi);
        } else {
            return (x, v);
        }
        v *= -e;
    }
    if x < lo || x > hi {
        (x, v) = fold(x, v, lo, hi, e);
    }
    (x.clamp(lo, hi), v)
}

/// Fold a far-outside coordinate back into [lo, hi] for any number of wall crossings.
fn fold(x: f64, v: f64, lo: f64, hi: f64, e: f64) -> (f64, f64) {
    let span = hi - lo;
    let u = x - lo;
    let crossings = if u < 0.0 {
        (-u / span).ceil()
    } else {
        (u / span).floor()
    };
    let m = u.rem_euclid(2.0 * span);
    let folded = if m <= span { m } else { 2.0 * span - m };
    let sign = if crossings % 2.0 == 0.0 { 1.0 } else { -1.0 };
    (lo + folded, sign * e.powf(crossings) * v)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn single_bounce_mirrors_the_overshoot_scaled_by_e() {
        let (x, v) = reflect_axis(-0.2, -2.0, 0.0, 1.0, 0.5);
        assert!((x - 0.1).abs() < 1e-15, "x = {x}");
        assert!((v - 1.0).abs() < 1e-15, "v = {v}");
    }

    #[test]
    fn folding_matches_repeated_elastic_mirrors() {
        for &x0 in &[-10.3, -3.75, 2.5, 7.9, 1234.567] {
            let (mut x, mut v) = (x0, -1.0_f64);
            while !(0.0..=1.0).contains(&x) {
                (x, v) = if x < 0.0 { (-x, -v) } else { (2.0 - x, -v) };
            }
            let (xf, vf) = fold(x0, -1.0, 0.0, 1.0, 1.0);
            assert!((xf - x).abs() < 1e-9, "x0 = {x0}: fold {xf}, mirrors {x}");
            assert_eq!(vf, v, "x0 = {x0}: velocity sign");
        }
    }
}
