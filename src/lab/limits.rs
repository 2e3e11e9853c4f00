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
    World::one_disc(forces, integrator, dt_s, 1e4, (pos_m, vel_m_s), body)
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
            let (mut lo, mut hi) = (z, next);
            for _ in 0..40 {
                let mid = 0.5 * (lo + hi);
                if stable(mid) {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            return Measured::Below(lo);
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

/// The measured largest stable ω·dt on an orbit; [`Measured::Never`] when the amplitude grows
/// by half already at ω·dt = 0.2 over 5000 steps.
#[must_use]
pub fn orbit_limit(integrator: Integrator) -> Measured {
    if orbit_growth(integrator, NEVER_Z, NEVER_STEPS) > NEVER_GROWTH {
        return Measured::Never;
    }
    first_instability(|z| orbit_growth(integrator, z, ORBIT_STEPS) <= ORBIT_GROWTH)
}
