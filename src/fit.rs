//! The least-squares line through points, shared by the lab's convergence orders, the energy
//! growth exponent, a sweep's observed orders and the tests' fits.

/// The least-squares line y = a + b·x through `points`: `(a, b)`. `None` with fewer than two
/// points or with all of them at one x, where no line is fixed.
#[must_use]
pub fn line(points: &[(f64, f64)]) -> Option<(f64, f64)> {
    if points.len() < 2 {
        return None;
    }
    let n = points.len() as f64;
    let (mx, my) = points
        .iter()
        .fold((0.0, 0.0), |(a, b), (x, y)| (a + x / n, b + y / n));
    let sxy: f64 = points.iter().map(|(x, y)| (x - mx) * (y - my)).sum();
    let sxx: f64 = points.iter().map(|(x, _)| (x - mx) * (x - mx)).sum();
    (sxx > 0.0).then(|| {
        let b = sxy / sxx;
        (my - b * mx, b)
    })
}

#[cfg(test)]
mod tests {
    //! The fit recovers the line its points lie on, and fixes none through one x.
    #[test]
    fn the_fit_recovers_its_line() {
        let points: Vec<(f64, f64)> = (0..5)
            .map(|k| (f64::from(k), 3.0 - 2.0 * f64::from(k)))
            .collect();
        let (a, b) = super::line(&points).expect("a line");
        assert!(
            (a - 3.0).abs() < 1e-12 && (b + 2.0).abs() < 1e-12,
            "a = {a}, b = {b}"
        );
        assert_eq!(super::line(&[(1.0, 2.0)]), None);
        assert_eq!(super::line(&[(1.0, 2.0), (1.0, 3.0)]), None);
    }
}
