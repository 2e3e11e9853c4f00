//! A gas that loses energy or falls: its granular temperature, the rate at which the ledger
//! gains dissipated energy and, under gravity, its density against height beside the
//! barometric law.
//!
//! - **Granular temperature** T_g = (1/N)·Σ ½·m_i·|v_i − u|², u the centre-of-mass velocity:
//!   the kinetic energy of the discs' motion about their common drift, per disc. In 2D it is
//!   the kT of a gas at rest (E_kin = N·kT), and it stays meaningful where kT is not: in a
//!   pile whose discs sleep, or in a gas that cools ([`granular_temperature_j`]).
//! - **Dissipation rate:** the energy the ledger books as dissipated (inelastic contacts,
//!   walls, drag, discs put to sleep) per second, between two readings.
//! - **Haff's law.** A force-free gas of equal discs (diameter σ, mass m, number density n)
//!   with restitution e < 1 cools homogeneously as T(t) = T₀/(1 + t/t₀)². On average a
//!   collision loses (1 − e²)·kT, and collisions come at the Enskog rate per disc
//!   ω = 2·n·σ·χ·√(π·kT/m), χ the contact value of the pair correlation (Henderson's
//!   (1 − 7η/16)/(1 − η)²), so that dT/dt = −(1 − e²)·ω·T/2. Then 1/√T rises linearly at
//!   a rate that does not depend on T₀ ([`haff_slope`]), and t₀ = 4/((1 − e²)·ω₀).
//!   Haff (1983), J. Fluid Mech. 134, 401; Brilliantov & Pöschel, *Kinetic Theory of
//!   Granular Gases* (2004), ch. 7.
//! - **The barometric law.** A dilute gas at one temperature kT under gravity g has its
//!   discs of mass m at height y with density ∝ exp(−m·g·y/kT), each centre between its
//!   radius r and H − r ([`HeightBins::law`]). A dense layer (the bottom of a deep gas, or a
//!   pile) departs from it: there the pressure is Z·n·kT, not n·kT, and the layer is
//!   thinner than the law says. Only an elastic gas comes to one temperature.

use glam::DVec2;

/// The granular temperature of discs with velocities `vel_m_s` and masses `mass_kg`:
/// (1/N)·Σ ½·m_i·|v_i − u|², u their centre-of-mass velocity, in J. 0 for no discs.
#[must_use]
pub fn granular_temperature_j(vel_m_s: &[DVec2], mass_kg: &[f64]) -> f64 {
    let mass = mass_kg.iter().sum::<f64>();
    if vel_m_s.is_empty() || mass <= 0.0 {
        return 0.0;
    }
    let momentum: DVec2 = vel_m_s.iter().zip(mass_kg).map(|(v, &m)| *v * m).sum();
    let u = momentum / mass;
    vel_m_s
        .iter()
        .zip(mass_kg)
        .map(|(v, &m)| 0.5 * m * (*v - u).length_squared())
        .sum::<f64>()
        / vel_m_s.len() as f64
}

/// The contact value χ = g(σ) of the pair correlation of hard discs at area fraction `eta`,
/// from Henderson's equation of state: Z = 1 + 2·η·χ, so χ = (1 − 7η/16)/(1 − η)².
#[must_use]
pub fn henderson_contact_value(eta: f64) -> f64 {
    (1.0 - 7.0 * eta / 16.0) / ((1.0 - eta) * (1.0 - eta))
}

/// The Enskog collision rate per disc, ω = 2·n·σ·χ·√(π·kT/m), in 1/s, of equal discs of
/// diameter `diameter_m` and mass `mass_kg` at number density `n_per_m2` and area fraction
/// `eta`, at temperature `kt_j`.
#[must_use]
pub fn enskog_collision_rate_hz(
    n_per_m2: f64,
    diameter_m: f64,
    mass_kg: f64,
    eta: f64,
    kt_j: f64,
) -> f64 {
    2.0 * n_per_m2
        * diameter_m
        * henderson_contact_value(eta)
        * (std::f64::consts::PI * kt_j / mass_kg).sqrt()
}

/// Haff's law's rate of rise of 1/√T, d(T^(−1/2))/dt = (1 − e²)·ω/(4·√T), in 1/(s·√J), for
/// equal discs as in [`enskog_collision_rate_hz`] with restitution `restitution`. Since ω
/// goes as √T, it is the same at every temperature.
#[must_use]
pub fn haff_slope(n_per_m2: f64, diameter_m: f64, mass_kg: f64, eta: f64, restitution: f64) -> f64 {
    let omega_at_1_j = enskog_collision_rate_hz(n_per_m2, diameter_m, mass_kg, eta, 1.0);
    (1.0 - restitution * restitution) * omega_at_1_j / 4.0
}

/// Bins of the height histogram.
pub const HEIGHT_BINS: usize = 30;

/// The bins of a histogram of the discs' heights: [`HEIGHT_BINS`] bins from the floor to the
/// ceiling. The measured heights and the barometric law are densities (fraction of discs per
/// metre of height) over the same bins.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HeightBins {
    /// The bins' width, in m.
    pub width_m: f64,
}

impl HeightBins {
    /// The bins of a box `height_m` tall.
    #[must_use]
    pub fn new(height_m: f64) -> Self {
        Self {
            width_m: height_m / HEIGHT_BINS as f64,
        }
    }

    /// The bins' centres, in m above the floor.
    #[must_use]
    pub fn centres_m(&self) -> Vec<f64> {
        (0..HEIGHT_BINS)
            .map(|k| (k as f64 + 0.5) * self.width_m)
            .collect()
    }

    /// The measured densities of the heights of the centres `pos_m` (fraction of discs per m).
    #[must_use]
    pub fn measured(&self, pos_m: &[DVec2]) -> Vec<f64> {
        crate::meters::thermo::densities(
            pos_m.iter().map(|p| p.y),
            pos_m.len(),
            self.width_m,
            HEIGHT_BINS,
        )
    }

    /// The barometric law's densities for discs of masses `mass_kg` and radii `radius_m`
    /// (all of them, or an even sample) under gravity `g_m_s2` at temperature `kt_j`: each
    /// disc's centre distributed as exp(−m·g·y/kT) between r and H − r, averaged over the
    /// discs. `None` when kT or g is not positive, where the law has no width.
    #[must_use]
    pub fn law(
        &self,
        mass_kg: &[f64],
        radius_m: &[f64],
        g_m_s2: f64,
        kt_j: f64,
    ) -> Option<Vec<f64>> {
        if !(kt_j > 0.0 && g_m_s2 > 0.0) || mass_kg.is_empty() {
            return None;
        }
        let height_m = self.width_m * HEIGHT_BINS as f64;
        let mut density = vec![0.0; HEIGHT_BINS];
        for (&m, &r) in mass_kg.iter().zip(radius_m) {
            let scale_m = kt_j / (m * g_m_s2);
            let span_m = (height_m - 2.0 * r).max(0.0);
            // The fraction of this disc's time below y: a truncated exponential on [r, H − r].
            let below = |y: f64| {
                let x = (y - r).clamp(0.0, span_m);
                (-x / scale_m).exp_m1() / (-span_m / scale_m).exp_m1()
            };
            for (k, d) in density.iter_mut().enumerate() {
                let (lo, hi) = (k as f64 * self.width_m, (k + 1) as f64 * self.width_m);
                *d += below(hi) - below(lo);
            }
        }
        let scale = 1.0 / (mass_kg.len() as f64 * self.width_m);
        Some(density.iter().map(|d| d * scale).collect())
    }
}

#[cfg(test)]
mod tests {
    //! The granular temperature is the kinetic energy about the centre of mass (Galilean
    //! invariant, and E_kin/N at rest); the barometric law is a density that integrates to 1
    //! whose scale height is kT/(m·g).
    use super::*;

    #[test]
    fn the_granular_temperature_ignores_a_common_drift() {
        let vel = [
            DVec2::new(1.0, 0.0),
            DVec2::new(-1.0, 0.0),
            DVec2::new(0.0, 2.0),
        ];
        let mass = [1.0, 1.0, 0.0];
        let drift = DVec2::new(3.0, -4.0);
        let moved: Vec<DVec2> = vel.iter().map(|v| *v + drift).collect();
        let (t, t_moved) = (
            granular_temperature_j(&vel, &mass),
            granular_temperature_j(&moved, &mass),
        );
        assert!((t - 1.0 / 3.0).abs() < 1e-15, "T_g at rest: {t}");
        assert!((t - t_moved).abs() < 1e-14, "T_g {t} moved to {t_moved}");
        assert_eq!(granular_temperature_j(&[], &[]), 0.0);
    }

    #[test]
    fn the_barometric_law_is_a_density_with_the_scale_height() {
        // A box of 30 scale heights, in bins of one: the first holds 1 − 1/e of the discs.
        let bins = HeightBins::new(30.0);
        let (m, g, kt) = (2.0, 9.81, 19.62);
        let law = bins.law(&[m], &[0.0], g, kt).expect("a law");
        let total: f64 = law.iter().map(|d| d * bins.width_m).sum();
        assert!((total - 1.0).abs() < 1e-12, "integral {total}");
        let first = law[0] * bins.width_m;
        let expected = 1.0 - (-1.0f64).exp();
        assert!(
            (first - expected).abs() < 1e-12,
            "first bin {first}, expected {expected}"
        );
        assert_eq!(bins.law(&[m], &[0.0], g, 0.0), None);
    }
}
