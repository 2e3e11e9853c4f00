//! Chapter 1's mathematics: the lecture's function f(x) = sin(x)·e^(−x), its derivatives in
//! closed form, and its Taylor polynomials.

use std::f64::consts::PI;

/// The lecture's function, f(x) = sin(x)·e^(−x).
#[must_use]
pub fn f(x: f64) -> f64 {
    x.sin() * (-x).exp()
}

/// The k-th derivative of [`f`] at x: 2^(k/2)·e^(−x)·sin(x + 3kπ/4), since
/// f = Im(e^((−1+i)x)) and −1 + i = √2·e^(3iπ/4).
#[must_use]
pub fn derivative(k: u32, x: f64) -> f64 {
    2f64.powf(f64::from(k) / 2.0) * (-x).exp() * (x + 3.0 * f64::from(k) * PI / 4.0).sin()
}

/// The Taylor polynomial of [`f`] around `a` up to degree `n` (n terms past f(a)), at x.
#[must_use]
pub fn taylor(n: u32, a: f64, x: f64) -> f64 {
    let mut factorial = 1.0;
    (0..=n)
        .map(|k| {
            if k > 0 {
                factorial *= f64::from(k);
            }
            derivative(k, a) * (x - a).powi(k as i32) / factorial
        })
        .sum()
}

/// The degrees chapter 1 draws: 1, 2 and 5 terms past f(π).
pub const DEGREES: [u32; 3] = [1, 2, 5];
