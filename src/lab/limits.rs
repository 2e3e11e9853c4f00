//! Measured stability limits, on the two model problems of [`crate::stability`].

use crate::forces::{Body, CentralPull, ForceSet, StokesDrag};
use crate::integrators::Integrator;
use crate::simulate::{simulate, Frame, Observer, Schedule};
use crate::world::World;
use glam::DVec2;
use std::f64::consts::PI;

/// A measured limit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Measured {
    /// Stable up to this dt/τ or ω·dt, unstable just above it.
    Below(f64),
    /// Growing already at the smallest dt tried.
    Never,
    /// Stable over the whole range tried.
    Unlimited,
}

/// Steps per drag trial: stable means |v| after them is below |v0|.
const DRAG_STEPS: u64 = 64;
/// Steps per orbit trial, and the growth of the amplitude that counts as unstable.
const ORBIT_STEPS: u64 = 2000;
/// Steps per orbit trial for IAS15, whose every step takes about 6·ω·dt sub-steps of 20
/// evaluations (2000 steps per trial would take minutes over the scan); still enough to see
/// a per-step growth of 2.3%.
const IAS15_ORBIT_STEPS: u64 = 100;
const ORBIT_GROWTH: f64 = 10.0;
/// The "unstable at any dt" trial: this ω·dt for this many steps, growing past this factor.
const NEVER_Z: f64 = 0.2;
const NEVER_STEPS: u64 = 5000;
const NEVER_GROWTH: f64 = 1.5;
/// Orbit amplitude as a fraction of the softening length: deep in the harmonic core.
const ORBIT_AMPLITUDE: f64 = 1e-4;
/// Scan step and end of the scan in z; the first unstable z is then bisected.
const SCAN_STEP: f64 = 0.01;
const SCAN_END: f64 = 6.0;
/// The fine scan of the one-step map: many-stage methods have unstable bands narrower than
/// [`SCAN_STEP`] (Blanes–Moan's SRKN₆ᵇ is unstable only for 3.1635 < ω·dt < 3.1685 before
/// 5.027, a parametric resonance near ω·dt = π), which the growth scan steps over.
const MAP_SCAN_STEP: f64 = 1e-5;
/// The one-step map is unstable when its spectral radius exceeds 1 by more than this (a
/// symplectic map's is exactly 1 inside its stable range, up to round-off).
const MAP_RADIUS_TOL: f64 = 1e-9;
/// Amplitude of the one-step map's unit states, as a fraction of the softening length, about
/// a centre at the origin: the pull's nonlinearity (1.5·r²) and the rounding of the states
/// stay near 1e-14, far below [`MAP_RADIUS_TOL`].
const MAP_AMPLITUDE: f64 = 1e-7;

fn lone(
    forces: ForceSet,
    integrator: Integrator,
    dt_s: f64,
    pos_m: DVec2,
    vel_m_s: DVec2,
) -> World {
    let body = Body {
        mass_kg: 1.0,
        radius_m: 0.1,
    };
    World::one_disc(forces, (integrator, dt_s), 1e4, (pos_m, vel_m_s), body)
}

/// Whether dt = z·τ keeps |v| decaying under drag alone (τ = 1 s).
fn drag_stable(integrator: Integrator, z: f64) -> bool {
    let viscosity_pa_s = 1.0 / (6.0 * PI * 0.1);
    let forces = ForceSet {
        drag: Some(StokesDrag { viscosity_pa_s }),
        ..ForceSet::default()
    };
    let mut world = lone(
        forces,
        integrator,
        z,
        DVec2::splat(5e3),
        DVec2::new(1.0, 0.0),
    );
    let ok = simulate(
        "drag",
        &mut world,
        Schedule {
            steps: DRAG_STEPS,
            log_every: DRAG_STEPS,
        },
        &mut (),
    )
    .is_ok();
    ok && world.discs.vel_m_s[0].length() < 1.0
}

/// Tracks the largest distance from the centre.
struct Reach {
    centre_m: DVec2,
    max_m: f64,
}

impl Observer for Reach {
    fn frame(&mut self, f: &Frame<'_>) -> anyhow::Result<()> {
        self.max_m = self
            .max_m
            .max((f.world.discs.pos_m[0] - self.centre_m).length());
        Ok(())
    }
}

/// The largest amplitude, relative to the initial one, over `steps` steps at ω·dt = z in the
/// harmonic core of a softened central pull (k = 1, ε = 1, so ω = 1 rad/s).
fn orbit_growth(integrator: Integrator, z: f64, steps: u64) -> f64 {
    let centre_m = DVec2::splat(5e3);
    let central = CentralPull {
        centre_m,
        strength_m3_s2: 1.0,
        softening_m: 1.0,
    };
    let forces = ForceSet {
        central: Some(central),
        ..ForceSet::default()
    };
    let start_m = centre_m + DVec2::new(ORBIT_AMPLITUDE, 0.0);
    let mut world = lone(forces, integrator, z, start_m, DVec2::ZERO);
    let mut reach = Reach {
        centre_m,
        max_m: 0.0,
    };
    if simulate(
        "orbit",
        &mut world,
        Schedule {
            steps,
            log_every: 1,
        },
        &mut reach,
    )
    .is_err()
    {
        return f64::INFINITY;
    }
    reach.max_m / ORBIT_AMPLITUDE
}

/// Scan z upward from `SCAN_STEP` until `stable` fails, then bisect the edge.
fn first_instability(stable: impl Fn(f64) -> bool) -> Measured {
    if !stable(SCAN_STEP) {
        return Measured::Never;
    }
    let mut z = SCAN_STEP;
    while z < SCAN_END {
        let next = z + SCAN_STEP;
        if !stable(next) {
            return Measured::Below(last_stable(z, next, &stable));
        }
        z = next;
    }
    Measured::Unlimited
}

/// The measured largest stable dt/τ under explicit drag.
#[must_use]
pub fn drag_limit(integrator: Integrator) -> Measured {
    first_instability(|z| drag_stable(integrator, z))
}

/// The spectral radius of the integrator's one-step map at ω·dt = z on x″ = −x (ω = 1),
/// measured by stepping the two unit states through the integrator itself, along one axis in
/// the harmonic core of the softened pull (amplitude [`MAP_AMPLITUDE`]).
fn map_radius(integrator: Integrator, z: f64) -> f64 {
    use crate::integrators::{DiscForces, DiscState};
    let centre_m = DVec2::ZERO;
    let forces = ForceSet {
        central: Some(CentralPull {
            centre_m,
            strength_m3_s2: 1.0,
            softening_m: 1.0,
        }),
        ..ForceSet::default()
    };
    let rates = DiscForces {
        forces: &forces,
        body: Body {
            mass_kg: 1.0,
            radius_m: 0.1,
        },
    };
    let image = |x: f64, v: f64| {
        let s = DiscState {
            pos_m: centre_m + DVec2::new(x * MAP_AMPLITUDE, 0.0),
            vel_m_s: DVec2::new(v * MAP_AMPLITUDE, 0.0),
            dissipated_j: 0.0,
        };
        let inc = integrator.increment(s, z, &rates);
        (
            (s.pos_m.x - centre_m.x + inc.pos_m.x) / MAP_AMPLITUDE,
            (s.vel_m_s.x + inc.vel_m_s.x) / MAP_AMPLITUDE,
        )
    };
    let ((a, c), (b, d)) = (image(1.0, 0.0), image(0.0, 1.0));
    let (trace, det) = (a + d, a * d - b * c);
    let disc = trace * trace - 4.0 * det;
    if disc >= 0.0 {
        0.5 * (trace.abs() + disc.sqrt())
    } else {
        det.abs().sqrt()
    }
}

/// The first ω·dt in (0, `below`) where the one-step map's spectral radius exceeds 1, on a
/// grid of [`MAP_SCAN_STEP`], bisected; `None` when there is none.
fn first_map_instability(integrator: Integrator, below: f64) -> Option<f64> {
    let unstable = |z: f64| map_radius(integrator, z) > 1.0 + MAP_RADIUS_TOL;
    let steps = (below / MAP_SCAN_STEP) as u64;
    let hit = (1..=steps)
        .map(|k| k as f64 * MAP_SCAN_STEP)
        .find(|&z| unstable(z))?;
    Some(last_stable(hit - MAP_SCAN_STEP, hit, |z| !unstable(z)))
}

/// Bisections of a stability edge: 2⁻⁴⁰ of the scan step.
const EDGE_BISECTIONS: u32 = 40;

/// The edge between `lo` (stable) and `hi` (unstable), bisected [`EDGE_BISECTIONS`] times:
/// the last z found stable.
fn last_stable(mut lo: f64, mut hi: f64, stable: impl Fn(f64) -> bool) -> f64 {
    for _ in 0..EDGE_BISECTIONS {
        let mid = 0.5 * (lo + hi);
        if stable(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}

/// The measured largest stable ω·dt on an orbit: the first ω·dt where the amplitude grows
/// tenfold over 2000 steps (100 for IAS15), or, if earlier, where the one-step map's
/// spectral radius exceeds 1 (a band too narrow for the growth scan); [`Measured::Never`] when the amplitude grows
/// by half already at ω·dt = 0.2 over 5000 steps.
#[must_use]
pub fn orbit_limit(integrator: Integrator) -> Measured {
    if orbit_growth(integrator, NEVER_Z, NEVER_STEPS) > NEVER_GROWTH {
        return Measured::Never;
    }
    let steps = match integrator {
        Integrator::Ias15 { .. } => IAS15_ORBIT_STEPS,
        _ => ORBIT_STEPS,
    };
    let grown = first_instability(|z| orbit_growth(integrator, z, steps) <= ORBIT_GROWTH);
    if !integrator.is_fixed_step() {
        return grown;
    }
    let below = match grown {
        Measured::Below(z) => z,
        _ => SCAN_END,
    };
    match first_map_instability(integrator, below) {
        Some(z) => Measured::Below(z),
        None => grown,
    }
}
