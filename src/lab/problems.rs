//! Reference problems whose exact answers are known, for the accuracy lab.
//!
//! Each is a one-disc [`World`] built from the library's own forces and walls, so the lab
//! measures exactly the code the scenes run.

use crate::forces::{Body, CentralPull, ForceSet, Gravity, StokesDrag};
use crate::integrators::Integrator;
use crate::world::World;
use glam::DVec2;
use std::f64::consts::{PI, TAU};

/// The lab's reference problems.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Problem {
    /// A fall under gravity with Stokes drag, τ = 0.5 s, from (50, 80) m at (3, 10) m/s, for
    /// 4τ, in a 100 m box it never reaches. Exact: the exponential relaxation to v_T.
    DragFall,
    /// A Kepler ellipse of eccentricity 0.6 and semi-major axis 1 m around k = 1 m³/s² with
    /// no softening, started at pericentre, for one period 2π s. Exact: back at the start,
    /// with E = −k·m/(2a) and L = m·r_p·v_p.
    Kepler,
    /// The bouncing ball, restitution 1: dropped from rest 4.75 m above the floor, for 10 s.
    /// Exact: a parabola of period 2·√(2h/g) repeated for ever.
    Ball,
}

/// Gravity of the drag and ball problems, m/s².
pub const G_M_S2: f64 = 9.81;
/// The Kepler orbit's eccentricity.
pub const KEPLER_ECCENTRICITY: f64 = 0.6;
const KEPLER_CENTRE_M: DVec2 = DVec2::new(5.0, 5.0);
const DRAG_TAU_S: f64 = 0.5;
const DRAG_P0_M: DVec2 = DVec2::new(50.0, 80.0);
const DRAG_V0_M_S: DVec2 = DVec2::new(3.0, 10.0);
const BALL_RADIUS_M: f64 = 0.25;
const BALL_Y0_M: f64 = 5.0;

impl Problem {
    /// Every problem.
    pub const ALL: [Problem; 3] = [Problem::DragFall, Problem::Kepler, Problem::Ball];

    /// Its name in tables and files.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Problem::DragFall => "drag-fall",
            Problem::Kepler => "kepler",
            Problem::Ball => "ball",
        }
    }

    /// The time at which the error is measured, in seconds.
    #[must_use]
    pub fn end_time_s(self) -> f64 {
        match self {
            Problem::DragFall => 4.0 * DRAG_TAU_S,
            Problem::Kepler => TAU,
            Problem::Ball => 10.0,
        }
    }

    /// The sweep of step counts over the end time: 13 or 14 values a factor 2 apart, over
    /// more than three decades of dt (up to 2¹⁸ steps per orbit for Kepler, so that even
    /// explicit Euler reaches its asymptotic regime).
    #[must_use]
    pub fn step_counts(self) -> Vec<u64> {
        let (first, count) = match self {
            Problem::DragFall => (8, 13),
            Problem::Kepler => (32, 14),
            Problem::Ball => (100, 13),
        };
        (0..count).map(|k| first << k).collect()
    }

    /// The length the position error is divided by, in metres: the distance travelled
    /// (drag), the semi-major axis (Kepler), the drop height (ball).
    #[must_use]
    pub fn length_scale_m(self) -> f64 {
        match self {
            Problem::DragFall => (exact_drag(self.end_time_s()).0 - DRAG_P0_M).length(),
            Problem::Kepler => 1.0,
            Problem::Ball => BALL_Y0_M - BALL_RADIUS_M,
        }
    }

    /// The problem's world at step 0.
    #[must_use]
    pub fn world(self, integrator: Integrator, dt_s: f64) -> World {
        let body = Body {
            mass_kg: 1.0,
            radius_m: 0.1,
        };
        let (forces, box_m, pos_m, vel_m_s, body) = match self {
            Problem::DragFall => {
                let viscosity_pa_s = body.mass_kg / (6.0 * PI * body.radius_m * DRAG_TAU_S);
                let forces = ForceSet {
                    gravity: Some(Gravity { g_m_s2: G_M_S2 }),
                    drag: Some(StokesDrag { viscosity_pa_s }),
                    central: None,
                };
                (forces, 100.0, DRAG_P0_M, DRAG_V0_M_S, body)
            }
            Problem::Kepler => {
                let (r_p, v_p) = kepler_pericentre();
                let forces = ForceSet {
                    central: Some(CentralPull {
                        centre_m: KEPLER_CENTRE_M,
                        strength_m3_s2: 1.0,
                        softening_m: 0.0,
                    }),
                    ..ForceSet::default()
                };
                (
                    forces,
                    10.0,
                    KEPLER_CENTRE_M + DVec2::new(r_p, 0.0),
                    DVec2::new(0.0, v_p),
                    body,
                )
            }
            Problem::Ball => {
                let body = Body {
                    mass_kg: 1.0,
                    radius_m: BALL_RADIUS_M,
                };
                let forces = ForceSet {
                    gravity: Some(Gravity { g_m_s2: G_M_S2 }),
                    ..ForceSet::default()
                };
                (forces, 10.0, DVec2::new(5.0, BALL_Y0_M), DVec2::ZERO, body)
            }
        };
        World::one_disc(forces, (integrator, dt_s), box_m, (pos_m, vel_m_s), body)
    }

    /// The velocity scale the velocity error is divided by, in m/s: the final exact speed
    /// (drag), the pericentre speed (Kepler), the impact speed (ball).
    #[must_use]
    pub fn speed_scale_m_s(self) -> f64 {
        match self {
            Problem::DragFall => exact_drag(self.end_time_s()).1.length(),
            Problem::Kepler => kepler_pericentre().1,
            Problem::Ball => (2.0 * G_M_S2 * (BALL_Y0_M - BALL_RADIUS_M)).sqrt(),
        }
    }

    /// The exact velocity at `t_s`.
    #[must_use]
    pub fn exact_vel_m_s(self, t_s: f64) -> DVec2 {
        match self {
            Problem::DragFall => exact_drag(t_s).1,
            Problem::Kepler => DVec2::new(0.0, kepler_pericentre().1),
            Problem::Ball => {
                let fall_s = (2.0 * (BALL_Y0_M - BALL_RADIUS_M) / G_M_S2).sqrt();
                let from_apex_s = t_s - 2.0 * fall_s * (t_s / (2.0 * fall_s)).round();
                DVec2::new(0.0, -G_M_S2 * from_apex_s)
            }
        }
    }

    /// The exact position at `t_s`.
    #[must_use]
    pub fn exact_pos_m(self, t_s: f64) -> DVec2 {
        match self {
            Problem::DragFall => exact_drag(t_s).0,
            Problem::Kepler => {
                // Only whole periods are needed: the orbit closes on itself.
                let periods = t_s / TAU;
                assert!(
                    (periods - periods.round()).abs() < 1e-9,
                    "Kepler is measured at whole periods"
                );
                KEPLER_CENTRE_M + DVec2::new(kepler_pericentre().0, 0.0)
            }
            Problem::Ball => {
                let fall_s = (2.0 * (BALL_Y0_M - BALL_RADIUS_M) / G_M_S2).sqrt();
                let from_apex_s = t_s - 2.0 * fall_s * (t_s / (2.0 * fall_s)).round();
                DVec2::new(5.0, BALL_Y0_M - 0.5 * G_M_S2 * from_apex_s * from_apex_s)
            }
        }
    }
}

/// Pericentre distance a(1 − e) and speed √(k(1 + e)/(a(1 − e))) of the Kepler problem.
fn kepler_pericentre() -> (f64, f64) {
    let e = KEPLER_ECCENTRICITY;
    (1.0 - e, ((1.0 + e) / (1.0 - e)).sqrt())
}

/// The exact angular momentum about the centre of the Kepler problem, kg·m²/s.
#[must_use]
pub fn kepler_angular_momentum() -> f64 {
    let (r_p, v_p) = kepler_pericentre();
    r_p * v_p
}

/// Angular momentum of disc 0 about the Kepler centre, kg·m²/s.
#[must_use]
pub fn angular_momentum(world: &World) -> f64 {
    let d = &world.discs;
    d.mass_kg[0] * (d.pos_m[0] - KEPLER_CENTRE_M).perp_dot(d.vel_m_s[0])
}

/// Exact position and velocity of the drag fall at `t_s`.
fn exact_drag(t_s: f64) -> (DVec2, DVec2) {
    let vt = DVec2::new(0.0, -G_M_S2 * DRAG_TAU_S);
    let decay = (-t_s / DRAG_TAU_S).exp();
    (
        DRAG_P0_M + vt * t_s + (DRAG_V0_M_S - vt) * DRAG_TAU_S * (1.0 - decay),
        vt + (DRAG_V0_M_S - vt) * decay,
    )
}
