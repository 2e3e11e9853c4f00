//! Bounce heights of the ball, and the long Kepler run: the lab's checks of wall exactness
//! and of long-time energy behaviour.

use super::problems::{Problem, G_M_S2};
use crate::forces::{Body, ForceSet, Gravity};
use crate::integrators::Integrator;
use crate::simulate::{simulate, Frame, Observer, Schedule};
use crate::walls::WallModel;
use crate::world::World;
use glam::DVec2;
use std::f64::consts::TAU;

/// Drop height above the contact point, in metres.
pub const DROP_HEIGHT_M: f64 = 1.0;
const RADIUS_M: f64 = 0.25;

/// Records the apex height after every bounce: h = (y − R) + v_y²/(2g), exact on a parabola.
struct Apexes {
    last_vy: f64,
    heights_m: Vec<f64>,
}

impl Observer for Apexes {
    fn frame(&mut self, f: &Frame<'_>) -> anyhow::Result<()> {
        let (p, v) = (f.world.discs.pos_m[0], f.world.discs.vel_m_s[0]);
        if self.last_vy < 0.0 && v.y > 0.0 {
            self.heights_m
                .push(p.y - RADIUS_M + v.y * v.y / (2.0 * G_M_S2));
        }
        self.last_vy = v.y;
        Ok(())
    }
}

/// Apex heights above the floor contact of a ball dropped from [`DROP_HEIGHT_M`] with
/// restitution `e`: the drop height first, then one per bounce, for up to `bounces` bounces
/// (fewer when the flights become shorter than 20 steps).
#[must_use]
pub fn bounce_heights(
    integrator: Integrator,
    e: f64,
    dt_s: f64,
    bounces: usize,
    model: WallModel,
) -> Vec<f64> {
    let flight_s = |k: i32| 2.0 * (2.0 * DROP_HEIGHT_M * e.powi(2 * k) / G_M_S2).sqrt();
    let bounces = (1..=bounces as i32)
        .take_while(|&k| flight_s(k) > 20.0 * dt_s)
        .count();
    let total_s: f64 = 0.5 * flight_s(0) + (1..=bounces as i32).map(flight_s).sum::<f64>()
        - 0.25 * flight_s(bounces as i32);
    let body = Body {
        mass_kg: 1.0,
        radius_m: RADIUS_M,
    };
    let forces = ForceSet {
        gravity: Some(Gravity { g_m_s2: G_M_S2 }),
        ..ForceSet::default()
    };
    let start = (DVec2::new(5.0, RADIUS_M + DROP_HEIGHT_M), DVec2::ZERO);
    let mut world = World::one_disc(forces, (integrator, dt_s), 10.0, start, body);
    world.law.restitution = e;
    world.walls.model = model;
    let mut apexes = Apexes {
        last_vy: 0.0,
        heights_m: vec![DROP_HEIGHT_M],
    };
    let steps = (total_s / dt_s).ceil() as u64;
    // A blow-up ends the list early; the heights so far are still reported.
    let _ = simulate(
        Problem::Ball.name(),
        &mut world,
        Schedule {
            steps,
            log_every: 1,
        },
        &mut apexes,
    );
    apexes.heights_m.truncate(bounces + 1);
    apexes.heights_m
}

/// The largest |h_{k+1}/h_k − e²| over consecutive heights.
#[must_use]
pub fn worst_ratio_error(heights_m: &[f64], e: f64) -> f64 {
    heights_m
        .windows(2)
        .map(|w| (w[1] / w[0] - e * e).abs())
        .fold(0.0, f64::max)
}

/// The largest |h_k/h_0 − 1| (for e = 1, where every bounce should return to the drop height).
#[must_use]
pub fn worst_height_error(heights_m: &[f64]) -> f64 {
    heights_m
        .iter()
        .map(|h| (h / heights_m[0] - 1.0).abs())
        .fold(0.0, f64::max)
}

/// The largest relative energy error |E − E0|/|E0| within each orbit of the Kepler problem.
struct OrbitMaxima {
    e0_j: f64,
    steps_per_orbit: u64,
    maxima: Vec<f64>,
}

impl Observer for OrbitMaxima {
    fn frame(&mut self, f: &Frame<'_>) -> anyhow::Result<()> {
        if f.world.steps_taken == 0 {
            return Ok(());
        }
        let orbit = ((f.world.steps_taken - 1) / self.steps_per_orbit) as usize;
        if self.maxima.len() <= orbit {
            self.maxima.push(0.0);
        }
        let error = (f.energy.total_j() - self.e0_j).abs() / self.e0_j.abs();
        self.maxima[orbit] = self.maxima[orbit].max(error);
        Ok(())
    }
}

/// The Kepler problem for `orbits` periods at `steps_per_orbit`: the largest relative energy
/// error within each orbit (a shorter list if the run blew up). The maximum over an orbit, not
/// the value at its end: a symplectic method's error peaks at every pericentre, and sampling at
/// multiples of the exact period drifts in phase as the numerical orbit precesses.
#[must_use]
pub fn kepler_energy_by_orbit(
    integrator: Integrator,
    steps_per_orbit: u64,
    orbits: u64,
) -> Vec<f64> {
    let mut world = Problem::Kepler.world(integrator, TAU / steps_per_orbit as f64);
    let mut maxima = OrbitMaxima {
        e0_j: world.energy().total_j(),
        steps_per_orbit,
        maxima: Vec::new(),
    };
    let schedule = Schedule {
        steps: steps_per_orbit * orbits,
        log_every: 1,
    };
    let _ = simulate(Problem::Kepler.name(), &mut world, schedule, &mut maxima);
    maxima.maxima
}

/// Energy errors below this are round-off, too noisy to call a trend.
pub const ENERGY_NOISE_FLOOR: f64 = 1e-12;

/// Whether the energy error grows secularly: its maximum over the last orbit exceeds its
/// maximum over orbit 10 by more than 10% (and more than [`ENERGY_NOISE_FLOOR`]). A run that
/// blew up, or was shorter than 10 orbits, counts as growing.
#[must_use]
pub fn energy_grows(errors_by_orbit: &[f64]) -> bool {
    match (errors_by_orbit.get(9), errors_by_orbit.last()) {
        // Written so that a NaN error counts as growing.
        (Some(&at_10), Some(&last)) => {
            last.partial_cmp(&(1.1 * at_10 + ENERGY_NOISE_FLOOR)) != Some(std::cmp::Ordering::Less)
        }
        _ => true,
    }
}
