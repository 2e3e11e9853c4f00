//! Linear stability limits of the fixed-step integrators, and the check that warns a user
//! whose dt is past the limit for the scene.
//!
//! Two model problems set the limits:
//! - stiff Stokes drag, dv/dt = −v/τ: a method is stable while its amplification factor
//!   R(−dt/τ) has |R| ≤ 1 (explicit Euler, midpoint, semi-implicit Euler and Verlet with its
//!   velocity predictor: dt < 2τ; RK4: dt < 2.785τ; Yoshida and the Blanes–Moan methods,
//!   compositions of the exact drag flow under drag, at any dt);
//! - an orbit, modelled by the harmonic core of the softened central pull, with angular
//!   frequency ω = √(k/(r_p² + ε²)^{3/2}) at the closest approach r_p of the scene's orbits
//!   (√(k/ε³) for a disc that falls straight in): semi-implicit Euler and
//!   Verlet are stable for ω·dt < 2, Yoshida for ω·dt < 1.573, RK4 for ω·dt < 2√2, Blanes–Moan
//!   for ω·dt < 3.1635 (order 4) and 3.1414 (order 6), and explicit
//!   Euler and midpoint are unstable at every dt (their energy grows on any orbit).
//!
//! `discs accuracy` measures these limits numerically and the tests hold them to 2%.

use crate::config::param::Param;
use crate::dynamics::forces::ForceSet;
use crate::dynamics::integrators::Integrator;
use crate::dynamics::store::Discs;

/// A stability limit: the largest stable dt/τ (drag) or ω·dt (orbit).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Limit {
    /// Stable below this value.
    Below(f64),
    /// Unstable at every dt > 0.
    Never,
    /// No fixed limit: the method adapts its sub-steps ([`Integrator::Dopri5`],
    /// [`Integrator::Ias15`]) or treats the
    /// term exactly ([`Integrator::ExpLeapfrog`] under drag).
    None,
}

/// The largest stable dt/τ under explicit linear drag.
#[must_use]
pub fn drag_limit(integrator: Integrator) -> Limit {
    match integrator {
        Integrator::Euler
        | Integrator::SemiImplicitEuler
        | Integrator::Midpoint
        | Integrator::Verlet => Limit::Below(2.0),
        Integrator::Rk4 => Limit::Below(RK4_DRAG_LIMIT),
        Integrator::ExpLeapfrog
        | Integrator::Yoshida4
        | Integrator::BlanesMoan4
        | Integrator::BlanesMoan6
        | Integrator::Dopri5 { .. }
        | Integrator::Ias15 { .. } => Limit::None,
    }
}

/// The largest stable ω·dt on an orbit (harmonic model).
#[must_use]
pub fn orbit_limit(integrator: Integrator) -> Limit {
    match integrator {
        Integrator::Euler | Integrator::Midpoint => Limit::Never,
        Integrator::SemiImplicitEuler | Integrator::Verlet | Integrator::ExpLeapfrog => {
            Limit::Below(2.0)
        }
        Integrator::Yoshida4 => Limit::Below(YOSHIDA_ORBIT_LIMIT),
        Integrator::BlanesMoan4 => Limit::Below(BLANES_MOAN4_ORBIT_LIMIT),
        Integrator::BlanesMoan6 => Limit::Below(BLANES_MOAN6_ORBIT_LIMIT),
        Integrator::Rk4 => Limit::Below(2.0 * std::f64::consts::SQRT_2),
        Integrator::Dopri5 { .. } | Integrator::Ias15 { .. } => Limit::None,
    }
}

/// Where RK4's amplification factor on dv/dt = −v/τ, R(−z) = 1 − z + z²/2 − z³/6 + z⁴/24
/// with z = dt/τ, reaches −1 (so |R| = 1): z = 2.7853.
pub const RK4_DRAG_LIMIT: f64 = 2.785_293_563_405_282;

/// Yoshida's harmonic limit: where |trace| of its one-step matrix
/// D(c₁)K(d₁)D(c₂)K(d₂)D(c₂)K(d₁)D(c₁) for x″ = −x first reaches 2, at ω·dt = 1.5734.
pub const YOSHIDA_ORBIT_LIMIT: f64 = 1.573_401_947_434_54;

/// SRKN₆ᵇ's harmonic limit: where |trace| of its one-step matrix K(b₀)D(a₀)…K(b₆) for
/// x″ = −x first reaches 2, at ω·dt = 3.1635 (0.45 per force evaluation; Verlet's is 1). It is
/// unstable only up to 3.1685 (a narrow band above π), then again from 5.027.
pub const BLANES_MOAN4_ORBIT_LIMIT: f64 = 3.163_465_066_558_268;

/// SRKN₁₁ᵇ's harmonic limit, found the same way: ω·dt = 3.1414.
pub const BLANES_MOAN6_ORBIT_LIMIT: f64 = 3.141_431_087_753_14;

/// The scene's stiffest time scales: the smallest drag relaxation time τ and the largest
/// orbital angular frequency ω.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stiffness {
    /// min over discs of m/(6πμR) in seconds, when drag is present.
    pub tau_s: Option<f64>,
    /// The largest over discs of √(k/(r_p² + ε²)^{3/2}) in rad/s, when the central pull is
    /// present: the harmonic frequency at the closest approach r_p that each disc's orbit
    /// reaches from its start ([`pericentre_m`]). A disc falling straight in reaches the
    /// core, ω = √(k/ε³). Walls and contacts change orbits, so this is an estimate at the start.
    pub omega_rad_s: Option<f64>,
}

/// The closest approach to the centre in metres of a disc at `rel_m` from it moving at
/// `vel_m_s`, on the Kepler orbit of strength `k_m3_s2` it starts on: r_p = L²/(k(1 + e))
/// with L = |r × v| and e = √(1 + 2EL²/k²), E = v²/2 − k/r, at most its distance now
/// (the softening only shallows the well, so the true orbit stays at least this far out).
#[must_use]
pub fn pericentre_m(rel_m: glam::DVec2, vel_m_s: glam::DVec2, k_m3_s2: f64) -> f64 {
    let r_m = rel_m.length();
    if r_m == 0.0 || k_m3_s2 <= 0.0 {
        return r_m;
    }
    let l = rel_m.perp_dot(vel_m_s);
    let energy = 0.5 * vel_m_s.length_squared() - k_m3_s2 / r_m;
    let ecc = (1.0 + 2.0 * energy * l * l / (k_m3_s2 * k_m3_s2))
        .max(0.0)
        .sqrt();
    (l * l / (k_m3_s2 * (1.0 + ecc))).min(r_m)
}

impl Stiffness {
    /// The worst case of `forces` on the discs `d`, whatever their state: the central pull's
    /// core, ω = √(k/ε³), for a run that already blew up.
    #[must_use]
    pub fn worst(d: &Discs, forces: &ForceSet) -> Self {
        Stiffness {
            tau_s: shortest_relaxation_s(d, forces),
            omega_rad_s: forces.central.map(|c| harmonic_omega_rad_s(&c, 0.0)),
        }
    }

    /// Measure the discs `d` under `forces`, from their current state.
    #[must_use]
    pub fn of(d: &Discs, forces: &ForceSet) -> Self {
        let omega_rad_s = forces.central.map(|c| {
            if d.is_empty() {
                return harmonic_omega_rad_s(&c, 0.0);
            }
            (0..d.len())
                .map(|i| {
                    let r_p = pericentre_m(d.pos_m[i] - c.centre_m, d.vel_m_s[i], c.strength_m3_s2);
                    harmonic_omega_rad_s(&c, r_p)
                })
                .fold(0.0, f64::max)
        });
        Stiffness {
            tau_s: shortest_relaxation_s(d, forces),
            omega_rad_s,
        }
    }
}

/// The smallest drag relaxation time m/(6πμR) over the discs, when drag is present.
fn shortest_relaxation_s(d: &Discs, forces: &ForceSet) -> Option<f64> {
    forces.drag.map(|drag| {
        (0..d.len())
            .map(|i| drag.relaxation_time_s(d.body(i)))
            .fold(f64::INFINITY, f64::min)
    })
}

/// The harmonic frequency √(k/(r² + ε²)^{3/2}) of the softened pull `c` at distance `r_m`
/// from its centre: √(k/ε³) at the core.
fn harmonic_omega_rad_s(c: &crate::dynamics::forces::CentralPull, r_m: f64) -> f64 {
    let eps2 = c.softening_m * c.softening_m;
    (c.strength_m3_s2 / (r_m * r_m + eps2).powf(1.5)).sqrt()
}

/// A dt that is stable for `integrator` at these stiffnesses: half of its tightest limit for
/// the scene's drag and orbits, or a tenth of the current `dt_s` when no limit applies.
#[must_use]
pub fn stable_dt_s(stiff: &Stiffness, integrator: Integrator, dt_s: f64) -> f64 {
    let mut stable_s = f64::INFINITY;
    if let (Some(tau_s), Limit::Below(z)) = (stiff.tau_s, drag_limit(integrator)) {
        stable_s = stable_s.min(0.5 * z * tau_s);
    }
    if let (Some(omega), Limit::Below(z)) = (stiff.omega_rad_s, orbit_limit(integrator)) {
        stable_s = stable_s.min(0.5 * z / omega);
    }
    if stable_s.is_finite() && stable_s < dt_s {
        stable_s
    } else {
        0.1 * dt_s
    }
}

/// A warning for a `dt_s` past `integrator`'s limit at these stiffnesses, suggesting
/// [`stable_dt_s`]; `None` when dt is inside every limit.
#[must_use]
pub fn warning(stiff: &Stiffness, integrator: Integrator, dt_s: f64) -> Option<String> {
    let suggested_s = stable_dt_s(stiff, integrator, dt_s);
    let mut problems = Vec::new();
    if let (Some(tau_s), Limit::Below(limit)) = (stiff.tau_s, drag_limit(integrator)) {
        if dt_s > limit * tau_s {
            problems.push(format!(
                "dt = {dt_s} s exceeds {integrator}'s drag stability limit {limit:.3}·τ = {:.3e} s (τ = m/(6πμR) = {tau_s:.3e} s); use {dt} {suggested_s:.2e} or {int} exp-leapfrog (exact for drag at any dt)",
                limit * tau_s,
                dt = Param::Dt,
                int = Param::Integrator
            ));
        }
    }
    if let Some(omega) = stiff.omega_rad_s {
        match orbit_limit(integrator) {
            Limit::Below(limit) if omega * dt_s > limit => problems.push(format!(
                "ω·dt = {:.3} exceeds {integrator}'s orbit stability limit {limit:.3} (ω = {omega:.3e} rad/s at the closest approach of the discs' orbits); use {} {suggested_s:.2e}",
                omega * dt_s,
                Param::Dt
            )),
            Limit::Never => problems.push(format!(
                "{integrator} is unstable on orbits at any dt: expect the energy to grow; verlet, yoshida4 or rk4 stay bounded"
            )),
            _ => {}
        }
    }
    (!problems.is_empty()).then(|| problems.join("; "))
}

#[cfg(test)]
mod tests {
    use super::pericentre_m;
    use glam::DVec2;

    /// Round-off allowed on the closed-form pericentres, in metres.
    const PERICENTRE_TOL_M: f64 = 1e-12;

    #[test]
    fn the_pericentre_is_the_kepler_closest_approach() {
        let k = 50.0;
        // A circular orbit of radius 2 stays at 2.
        let circular = pericentre_m(
            DVec2::new(2.0, 0.0),
            DVec2::new(0.0, (k / 2.0_f64).sqrt()),
            k,
        );
        // The e = 0.6, a = 2.5 orbit from its apocentre (4 m) reaches 1 m.
        let eccentric = pericentre_m(DVec2::new(4.0, 0.0), DVec2::new(0.0, 5.0_f64.sqrt()), k);
        // Falling straight in reaches the centre.
        let radial = pericentre_m(DVec2::new(3.0, 0.0), DVec2::new(-1.0, 0.0), k);
        for (what, got, expected) in [
            ("circular", circular, 2.0),
            ("e = 0.6", eccentric, 1.0),
            ("radial", radial, 0.0),
        ] {
            assert!(
                (got - expected).abs() < PERICENTRE_TOL_M,
                "{what}: pericentre {got} m, expected {expected} m"
            );
        }
    }
}
