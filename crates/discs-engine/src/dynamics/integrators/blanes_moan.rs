//! Blanes and Moan's optimized symplectic Runge–Kutta–Nyström methods (J. Comput. Appl. Math.
//! 142 (2002) 313–330, Table 3), for forces that depend on position only, and a composition of
//! exponential-leapfrog steps for forces that also depend on the velocity (drag).
//!
//! **Without drag** a step is the kick–drift chain K(b₀) D(a₀) K(b₁) … D(a_{s−1}) K(b_s): the
//! kicks v += bᵢ·dt·a(x) use the whole acceleration (gravity and the central pull), the drifts
//! x += aᵢ·dt·v are free flight. The coefficients are the published ones, as Principia lists
//! them (`integrators/methods`):
//! - [`Integrator::BlanesMoan4`](super::Integrator::BlanesMoan4), "SRKN₆ᵇ": 6 stages,
//!   order 4, 6 force evaluations per step: the last kick's force is the first kick's of the
//!   next step (first same as last), and a world carries it in each disc's
//!   [`super::Memory`]; 7 for a step without it (the first, after a bounce or a contact, or
//!   the plain [`super::Integrator::increment`]). Its error constant
//!   is far below Forest–Ruth's (`yoshida4`): Blanes and Moan designed it for the smallest
//!   error per evaluation on x″ = f(x). Stable on a harmonic orbit for ω·dt < 3.1635.
//! - [`Integrator::BlanesMoan6`](super::Integrator::BlanesMoan6), "SRKN₁₁ᵇ": 11 stages,
//!   order 6, 11 evaluations per step (12 without the carried force). Stable for
//!   ω·dt < 3.1414.
//!
//! Both are symplectic and time-reversible (the coefficients are palindromic), so on an orbit
//! the energy error stays bounded.
//!
//! **With drag** the SRKN coefficients do not apply: they assume v′ depends on x alone, and
//! with a velocity-dependent force their order falls to 1. The step is then a composition of
//! the symmetric second-order exponential leapfrog S(h) (gravity and Stokes drag solved
//! exactly, the central pull as kicks; see `exp_leapfrog`), whose coefficients hold for any
//! symmetric method, dissipative or not:
//! - order 4: Yoshida's triple jump S(w₁h) S(w₀h) S(w₁h), w₁ = 1/(2 − ∛2), w₀ = 1 − 2w₁
//!   (`yoshida4`'s weights); 3 evaluations per step;
//! - order 6: Yoshida's (1990) solution A, S(w₃h) S(w₂h) S(w₁h) S(w₀h) S(w₁h) S(w₂h) S(w₃h)
//!   ([`YOSHIDA6`]); 7 evaluations per step.
//!
//! Each sub-step is exact for gravity plus drag, so the composition is too: on a drag fall
//! the error is round-off at any dt, and stiff drag is stable at any dt/τ. With the central
//! pull as well, the order is the composition's, 4 or 6. `yoshida4` takes the same triple
//! jump under drag.

use super::contract::{DiscState, Increment, Rates};
use super::yoshida4::TRIPLE_JUMP;
use glam::DVec2;

/// SRKN₆ᵇ drift coefficients a₀ … a₅ (Blanes and Moan 2002).
const SRKN6B_DRIFT: [f64; 6] = [
    0.245_298_957_184_271,
    0.604_872_665_711_08,
    -0.350_171_622_895_351,
    -0.350_171_622_895_351,
    0.604_872_665_711_08,
    0.245_298_957_184_271,
];

/// SRKN₆ᵇ kick coefficients b₀ … b₆.
const SRKN6B_KICK: [f64; 7] = [
    0.082_984_406_417_405_2,
    0.396_309_801_498_368,
    -0.039_056_304_922_348_6,
    0.119_524_194_013_150_8,
    -0.039_056_304_922_348_6,
    0.396_309_801_498_368,
    0.082_984_406_417_405_2,
];

/// SRKN₁₁ᵇ drift coefficients a₀ … a₁₀.
const SRKN11B_DRIFT: [f64; 11] = [
    0.123_229_775_946_271,
    0.290_553_797_799_558,
    -0.127_049_212_625_417,
    -0.246_331_761_062_075,
    0.357_208_872_795_928,
    0.204_777_054_291_47,
    0.357_208_872_795_928,
    -0.246_331_761_062_075,
    -0.127_049_212_625_417,
    0.290_553_797_799_558,
    0.123_229_775_946_271,
];

/// SRKN₁₁ᵇ kick coefficients b₀ … b₁₁.
const SRKN11B_KICK: [f64; 12] = [
    0.041_464_998_518_262_4,
    0.198_128_671_918_067,
    -0.040_006_192_104_153_3,
    0.075_253_984_301_580_7,
    -0.011_511_387_420_687_9,
    0.236_669_924_786_931_1,
    0.236_669_924_786_931_1,
    -0.011_511_387_420_687_9,
    0.075_253_984_301_580_7,
    -0.040_006_192_104_153_3,
    0.198_128_671_918_067,
    0.041_464_998_518_262_4,
];

/// Yoshida's (1990) sixth-order composition, solution A: w₃, w₂, w₁, w₀, w₁, w₂, w₃.
const YOSHIDA6: [f64; 7] = [
    0.784_513_610_477_557_3,
    0.235_573_213_359_358_1,
    -1.177_679_984_178_871,
    1.315_186_320_683_911_2,
    -1.177_679_984_178_871,
    0.235_573_213_359_358_1,
    0.784_513_610_477_557_3,
];

/// One of the two methods: its SRKN coefficients, and the composition of exponential
/// leapfrog it takes under drag.
pub(super) struct Scheme {
    drift: &'static [f64],
    kick: &'static [f64],
    with_drag: &'static [f64],
}

/// SRKN₆ᵇ (order 4), or the triple jump under drag: `blanes-moan4`.
pub(super) const SRKN6B: Scheme = Scheme {
    drift: &SRKN6B_DRIFT,
    kick: &SRKN6B_KICK,
    with_drag: &TRIPLE_JUMP,
};

/// SRKN₁₁ᵇ (order 6), or Yoshida's sixth-order composition under drag: `blanes-moan6`.
pub(super) const SRKN11B: Scheme = Scheme {
    drift: &SRKN11B_DRIFT,
    kick: &SRKN11B_KICK,
    with_drag: &YOSHIDA6,
};

/// One step of `scheme`. `low_m` is what of the start position lies below its last bit (the
/// world's carry), seen by the forces; `last` the carried force ([`srkn`]).
#[inline]
pub(super) fn step(
    (s, low_m): (DiscState, DVec2),
    dt_s: f64,
    rates: &impl Rates,
    scheme: &Scheme,
    last: Option<&mut Option<DVec2>>,
) -> Increment {
    if rates.depends_on_velocity() {
        super::exp_leapfrog::compose(s, dt_s, rates, scheme.with_drag)
    } else {
        srkn((s, low_m), dt_s, rates, (scheme.drift, scheme.kick), last)
    }
}

/// The kick–drift chain K(b₀) D(a₀) … D(a_{s−1}) K(b_s) for velocity-independent forces
/// (nothing is dissipated).
///
/// The chain runs on the offsets Δx, Δv from the start state, not on the state itself: a
/// sub-step's position is rounded at the offset's scale, and the forces see it as
/// ((x₀ − centre) + Δx) + `low_m` ([`Rates::rate_near`]). Summed on the state, each of the 6
/// or 11 drifts rounded x at the coordinate's last bit (16 times coarser than the offset
/// from the lab's centre at pericentre), and that round-off, not the method, set the error
/// from about 10⁻¹² down: the fitted order on Kepler fell short of 6.
#[inline]
fn srkn(
    (s, low_m): (DiscState, DVec2),
    dt_s: f64,
    rates: &impl Rates,
    (drift, kick): (&[f64], &[f64]),
    mut last: Option<&mut Option<DVec2>>,
) -> Increment {
    debug_assert_eq!(kick.len(), drift.len() + 1);
    let (mut dx, mut dv) = (DVec2::ZERO, DVec2::ZERO);
    let force = |dx: DVec2, dv: DVec2| super::contract::accel_at_offset(rates, s, low_m, dx, dv);
    // First same as last: the force where the last step ended, when the caller kept it.
    let mut carried = last.as_deref_mut().and_then(Option::take);
    for (a, b) in drift.iter().zip(kick) {
        let accel = carried.take().unwrap_or_else(|| force(dx, dv));
        dv = super::contract::kick(dv, accel, b * dt_s);
        let h_s = a * dt_s;
        dx = super::contract::drift(dx, s.vel_m_s, h_s) + dv * h_s;
    }
    let b_last = kick[drift.len()];
    let accel = force(dx, dv);
    if let Some(keep) = last {
        *keep = Some(accel);
    }
    dv = super::contract::kick(dv, accel, b_last * dt_s);
    Increment {
        pos_m: dx,
        vel_m_s: dv,
        dissipated_j: 0.0,
    }
}
