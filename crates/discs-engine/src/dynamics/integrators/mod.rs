//! Time integrators, one file per method, all behind one small contract.
//!
//! Forces in `discs` act on each disc separately (collisions are impulses applied after the
//! step), so an integrator advances one disc's [`DiscState`] by `dt_s` given a [`Rates`] hook
//! that returns the acceleration and the dissipated power at any (position, velocity).
//!
//! The state carries the energy dissipated so far, E_diss, as a third variable with
//! dE_diss/dt = P_diss(v). Each method integrates it with the same scheme it uses for x and v,
//! so the energy balance E_kin + E_pot + E_diss = E0 holds to the method's own order and the
//! logged drift measures integrator error alone.
//!
//! | method | order | force evaluations per step | symplectic |
//! |---|---|---|---|
//! | [`Integrator::Euler`] | 1 | 1 | no |
//! | [`Integrator::SemiImplicitEuler`] | 1 | 1 | yes |
//! | [`Integrator::Midpoint`] | 2 | 2 | no |
//! | [`Integrator::Rk4`] | 4 | 4 | no |
//! | [`Integrator::Verlet`] | 2 | 2 | yes |
//! | [`Integrator::Yoshida4`] | 4 (with drag too) | 3 | yes (without drag) |
//! | [`Integrator::BlanesMoan4`] | 4 (with drag too) | 6 (the last force carried; 7 without); 3 with drag | yes (without drag) |
//! | [`Integrator::BlanesMoan6`] | 6 (with drag too) | 11 (12 without); 7 with drag | yes (without drag) |
//! | [`Integrator::ExpLeapfrog`] | 2 | 1 | yes (without drag) |
//! | [`Integrator::Dopri5`] | 5 | 7, plus 6 per extra sub-step (adaptive) | no |
//! | [`Integrator::Ias15`] | 15 | 8 at least: 1 + 7 per sweep, per sub-step (adaptive) | no (error at round-off) |
//!
//! An integrator returns the [`Increment`] of the step rather than the new state, so the
//! caller can add it with compensated summation (see [`crate::pipeline::world::World::step`]).

mod blanes_moan;
mod contract;
mod dopri5;
mod euler;
mod exp_leapfrog;
mod ias15;
mod memory;
mod midpoint;
mod rk4;
mod semi_implicit_euler;
mod verlet;
mod yoshida4;

pub use contract::{DiscForces, DiscState, Increment, LinearSplit, Rate, Rates, Rounding};
pub use dopri5::DEFAULT_TOLERANCE;
pub use ias15::{Dense, Warm, DEFAULT_EPSILON};
pub use memory::Memory;

use glam::DVec2;
use std::fmt;
use std::str::FromStr;

/// The integration methods, chosen by name on the command line.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum Integrator {
    /// Explicit (forward) Euler, the lecture's loop: `x += v·dt; v += a·dt`.
    Euler,
    /// Semi-implicit (symplectic) Euler: `v += a·dt; x += v·dt`.
    SemiImplicitEuler,
    /// Explicit midpoint, a second-order Runge–Kutta method.
    Midpoint,
    /// The classical fourth-order Runge–Kutta method.
    Rk4,
    /// Velocity Verlet (kick–drift–kick leapfrog).
    Verlet,
    /// Yoshida's fourth-order symplectic composition of Verlet steps.
    Yoshida4,
    /// Blanes and Moan's optimized fourth-order SRKN method (SRKN₆ᵇ).
    BlanesMoan4,
    /// Blanes and Moan's optimized sixth-order SRKN method (SRKN₁₁ᵇ).
    BlanesMoan6,
    /// Exponential leapfrog: gravity and Stokes drag exactly, the other forces as kicks.
    ExpLeapfrog,
    /// Adaptive Dormand–Prince 5(4).
    Dopri5 {
        /// Allowed local error per sub-step, relative to (1 + |value|) in SI units; > 0.
        /// Default [`DEFAULT_TOLERANCE`].
        tolerance: f64,
    },
    /// IAS15, the 15th-order Gauss–Radau predictor–corrector of REBOUND, adaptive.
    Ias15 {
        /// Rein and Spiegel's step-control parameter ε, > 0 (`--tolerance`): sub-steps are
        /// sized so that |b₆|/|a| ≈ ε. Default [`DEFAULT_EPSILON`].
        epsilon: f64,
    },
}

impl Integrator {
    /// Every integrator: the lecture's five, then the ones beyond it.
    pub const ALL: [Integrator; 11] = [
        Integrator::Euler,
        Integrator::SemiImplicitEuler,
        Integrator::Midpoint,
        Integrator::Rk4,
        Integrator::Verlet,
        Integrator::Yoshida4,
        Integrator::ExpLeapfrog,
        Integrator::Dopri5 {
            tolerance: DEFAULT_TOLERANCE,
        },
        Integrator::BlanesMoan4,
        Integrator::BlanesMoan6,
        Integrator::Ias15 {
            epsilon: DEFAULT_EPSILON,
        },
    ];

    /// The lecture's five fixed-step methods.
    pub const LECTURE: [Integrator; 5] = [
        Integrator::Euler,
        Integrator::SemiImplicitEuler,
        Integrator::Midpoint,
        Integrator::Rk4,
        Integrator::Verlet,
    ];

    /// The name used on the command line and in recordings.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Integrator::Euler => "euler",
            Integrator::SemiImplicitEuler => "semi-implicit-euler",
            Integrator::Midpoint => "midpoint",
            Integrator::Rk4 => "rk4",
            Integrator::Verlet => "verlet",
            Integrator::Yoshida4 => "yoshida4",
            Integrator::BlanesMoan4 => "blanes-moan4",
            Integrator::BlanesMoan6 => "blanes-moan6",
            Integrator::ExpLeapfrog => "exp-leapfrog",
            Integrator::Dopri5 { .. } => "dopri5",
            Integrator::Ias15 { .. } => "ias15",
        }
    }

    /// Its colour in a recording that compares integrators (`discs compare`): one hue per
    /// integrator, apart from the others on the viewer's dark background (midpoint's green
    /// and semi-implicit Euler's yellow included); a sweep of `discs compare` shades it by
    /// dt.
    #[must_use]
    pub fn color_rgb(self) -> [u8; 3] {
        match self {
            Integrator::Euler => [240, 80, 40],
            Integrator::SemiImplicitEuler => [255, 225, 25],
            Integrator::Midpoint => [60, 190, 75],
            Integrator::Rk4 => [40, 140, 255],
            Integrator::Verlet => [240, 60, 230],
            Integrator::Yoshida4 => [70, 240, 240],
            Integrator::BlanesMoan4 => [175, 120, 255],
            Integrator::BlanesMoan6 => [250, 170, 200],
            Integrator::ExpLeapfrog => [170, 255, 195],
            Integrator::Dopri5 { .. } => [200, 245, 60],
            Integrator::Ias15 { .. } => [255, 150, 110],
        }
    }

    /// Global order of accuracy for smooth forces, with drag too (the symplectic compositions
    /// switch to compositions of exponential leapfrog, which keep their order).
    #[must_use]
    pub fn order(self) -> u32 {
        match self {
            Integrator::Euler | Integrator::SemiImplicitEuler => 1,
            Integrator::Midpoint | Integrator::Verlet | Integrator::ExpLeapfrog => 2,
            Integrator::Rk4 | Integrator::Yoshida4 | Integrator::BlanesMoan4 => 4,
            Integrator::Dopri5 { .. } => 5,
            Integrator::BlanesMoan6 => 6,
            Integrator::Ias15 { .. } => 15,
        }
    }

    /// Whether the method solves gravity plus Stokes drag exactly at any dt
    /// ([`Integrator::ExpLeapfrog`], and the compositions of it that [`Integrator::Yoshida4`]
    /// and the Blanes–Moan methods take under drag): its error there is round-off, not
    /// dt^order.
    #[must_use]
    pub fn is_exact_for_linear_drag(self) -> bool {
        matches!(
            self,
            Integrator::ExpLeapfrog
                | Integrator::Yoshida4
                | Integrator::BlanesMoan4
                | Integrator::BlanesMoan6
        )
    }

    /// Whether dt sets the accuracy. [`Integrator::Dopri5`] and [`Integrator::Ias15`] adapt
    /// their own sub-steps to their tolerance, so their error does not converge with dt.
    #[must_use]
    pub fn is_fixed_step(self) -> bool {
        self.tolerance().is_none()
    }

    /// The tolerance of an adaptive method (dopri5's, or IAS15's ε); `None` for fixed steps.
    #[must_use]
    pub fn tolerance(self) -> Option<f64> {
        match self {
            Integrator::Dopri5 { tolerance } => Some(tolerance),
            Integrator::Ias15 { epsilon } => Some(epsilon),
            _ => None,
        }
    }

    /// The same method with the tolerance `tolerance`, when it is adaptive; itself otherwise.
    #[must_use]
    pub fn with_tolerance(self, tolerance: f64) -> Integrator {
        match self {
            Integrator::Dopri5 { .. } => Integrator::Dopri5 { tolerance },
            Integrator::Ias15 { .. } => Integrator::Ias15 { epsilon: tolerance },
            other => other,
        }
    }

    /// Force evaluations per step, for velocity-independent forces; the least for
    /// [`Integrator::Dopri5`], which adds 6 per extra sub-step, and [`Integrator::Ias15`],
    /// which adds 7 per extra sweep and 8 per extra sub-step. The Blanes–Moan methods take
    /// one more in a step without the last step's force ([`Memory`]); with drag,
    /// [`Integrator::BlanesMoan4`] takes 3 and [`Integrator::BlanesMoan6`] 7.
    #[must_use]
    pub fn force_evaluations(self) -> u32 {
        match self {
            Integrator::Euler | Integrator::SemiImplicitEuler | Integrator::ExpLeapfrog => 1,
            Integrator::Midpoint | Integrator::Verlet => 2,
            Integrator::Yoshida4 => 3,
            Integrator::Rk4 => 4,
            Integrator::BlanesMoan4 => 6,
            Integrator::Dopri5 { .. } => 7,
            Integrator::Ias15 { .. } => 8,
            Integrator::BlanesMoan6 => 11,
        }
    }

    /// Whether the method is symplectic for velocity-independent forces.
    #[must_use]
    pub fn is_symplectic(self) -> bool {
        matches!(
            self,
            Integrator::SemiImplicitEuler
                | Integrator::Verlet
                | Integrator::Yoshida4
                | Integrator::BlanesMoan4
                | Integrator::BlanesMoan6
                | Integrator::ExpLeapfrog
        )
    }

    /// The change of one disc's state over `dt_s` seconds.
    #[inline]
    #[must_use]
    pub fn increment(self, state: DiscState, dt_s: f64, rates: &impl Rates) -> Increment {
        match self {
            Integrator::Euler => euler::step(state, dt_s, rates),
            Integrator::SemiImplicitEuler => semi_implicit_euler::step(state, dt_s, rates),
            Integrator::Midpoint => midpoint::step(state, dt_s, rates),
            Integrator::Rk4 => rk4::step(state, dt_s, rates),
            Integrator::Verlet => verlet::step(state, dt_s, rates),
            Integrator::Yoshida4 => yoshida4::step(state, dt_s, rates, DVec2::ZERO),
            Integrator::BlanesMoan4 => blanes_moan::step(
                (state, DVec2::ZERO),
                dt_s,
                rates,
                &blanes_moan::SRKN6B,
                None,
            ),
            Integrator::BlanesMoan6 => blanes_moan::step(
                (state, DVec2::ZERO),
                dt_s,
                rates,
                &blanes_moan::SRKN11B,
                None,
            ),
            Integrator::ExpLeapfrog => exp_leapfrog::step(state, dt_s, rates),
            Integrator::Dopri5 { tolerance } => dopri5::step(state, dt_s, rates, tolerance),
            Integrator::Ias15 { epsilon } => {
                let (inc, low) = ias15::step(
                    (state, Rounding::default()),
                    dt_s,
                    rates,
                    epsilon,
                    (None, None),
                );
                Increment {
                    pos_m: inc.pos_m + low.pos_m,
                    vel_m_s: inc.vel_m_s + low.vel_m_s,
                    ..inc
                }
            }
        }
    }

    /// [`Integrator::increment`] for a caller that sums increments compensated and keeps each
    /// disc's memory between steps: `carry` is what of the state lies below its last bit, and
    /// the result's [`Rounding`] is what lies below the increment's and the state's last bits
    /// together (the new carry). IAS15 takes the carry into its sub-steps, so its forces see
    /// the position to the last bit of the disc's offset from the central pull, and with
    /// `warm` it starts from where its last step left off ([`Warm`]); the other methods hand
    /// the carry back unchanged and need no memory.
    #[inline]
    #[must_use]
    pub fn increment_with_rounding(
        self,
        state: DiscState,
        dt_s: f64,
        rates: &impl Rates,
        carry: Rounding,
        memory: Option<&mut Memory>,
    ) -> (Increment, Rounding) {
        match self {
            Integrator::Ias15 { epsilon } => Memory::with_ias15(memory, |warm| {
                ias15::step((state, carry), dt_s, rates, epsilon, (warm, None))
            }),
            Integrator::Yoshida4 => (yoshida4::step(state, dt_s, rates, carry.pos_m), carry),
            Integrator::BlanesMoan4 => (
                Memory::with_last_accel(memory, |last| {
                    blanes_moan::step(
                        (state, carry.pos_m),
                        dt_s,
                        rates,
                        &blanes_moan::SRKN6B,
                        last,
                    )
                }),
                carry,
            ),
            Integrator::BlanesMoan6 => (
                Memory::with_last_accel(memory, |last| {
                    blanes_moan::step(
                        (state, carry.pos_m),
                        dt_s,
                        rates,
                        &blanes_moan::SRKN11B,
                        last,
                    )
                }),
                carry,
            ),
            other => (other.increment(state, dt_s, rates), carry),
        }
    }

    /// Whether it keeps a [`Memory`] per disc between steps: IAS15's state, and the
    /// Blanes–Moan methods' last force.
    #[must_use]
    pub fn keeps_memory(self) -> bool {
        matches!(
            self,
            Integrator::Ias15 { .. } | Integrator::BlanesMoan4 | Integrator::BlanesMoan6
        )
    }

    /// Its path from `state` over `span_s`, queryable at any time within ([`Dense`]), for the
    /// methods that have one (IAS15); `None` for the others.
    #[must_use]
    pub fn dense(self, state: DiscState, span_s: f64, rates: &impl Rates) -> Option<Dense> {
        match self {
            Integrator::Ias15 { epsilon } => Some(Dense::new(state, span_s, rates, epsilon)),
            _ => None,
        }
    }

    /// Whether [`Integrator::increment_with_rounding`] folds the carry into its own rounding
    /// (IAS15), so the caller adds increment and rounding apart.
    #[must_use]
    pub fn folds_carry(self) -> bool {
        matches!(self, Integrator::Ias15 { .. })
    }

    /// One disc's state after `dt_s` seconds (the increment added plainly).
    #[inline]
    #[must_use]
    pub fn step(self, state: DiscState, dt_s: f64, rates: &impl Rates) -> DiscState {
        state.plus(self.increment(state, dt_s, rates))
    }
}

impl fmt::Display for Integrator {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl Integrator {
    /// Other names accepted on the command line.
    #[must_use]
    pub fn aliases(self) -> &'static [&'static str] {
        match self {
            Integrator::Euler => &["explicit-euler"],
            Integrator::SemiImplicitEuler => &["symplectic-euler"],
            Integrator::Midpoint => &["rk2"],
            Integrator::Rk4 => &[],
            Integrator::Verlet => &["velocity-verlet"],
            Integrator::Yoshida4 => &["forest-ruth"],
            Integrator::BlanesMoan4 => &["srkn6b"],
            Integrator::BlanesMoan6 => &["srkn11b"],
            Integrator::ExpLeapfrog => &["exponential"],
            Integrator::Dopri5 { .. } => &["dormand-prince"],
            Integrator::Ias15 { .. } => &["gauss-radau"],
        }
    }

    /// One line for `--help`: what the method is and when to use it.
    #[must_use]
    pub fn summary(self) -> &'static str {
        match self {
            Integrator::Euler => "explicit Euler, the lecture's loop (order 1)",
            Integrator::SemiImplicitEuler => "semi-implicit Euler (order 1, symplectic)",
            Integrator::Midpoint => "explicit midpoint (order 2)",
            Integrator::Rk4 => "classical Runge-Kutta (order 4)",
            Integrator::Verlet => "velocity Verlet (order 2, symplectic)",
            Integrator::Yoshida4 => "Forest-Ruth/Yoshida composition (order 4, symplectic)",
            Integrator::BlanesMoan4 => {
                "Blanes-Moan SRKN6b, the accurate order 4 (6 evaluations, symplectic)"
            }
            Integrator::BlanesMoan6 => "Blanes-Moan SRKN11b, order 6 (11 evaluations, symplectic)",
            Integrator::ExpLeapfrog => {
                "gravity and Stokes drag solved exactly, for stiff drag (order 2)"
            }
            Integrator::Dopri5 { .. } => "adaptive Dormand-Prince 5(4), with a tolerance",
            Integrator::Ias15 { .. } => {
                "REBOUND's IAS15, adaptive Gauss-Radau order 15, error at round-off (the tolerance is its epsilon)"
            }
        }
    }
}

impl FromStr for Integrator {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Integrator::ALL
            .into_iter()
            .find(|i| i.name() == s || i.aliases().contains(&s))
            .ok_or_else(|| {
                let names: Vec<&str> = Integrator::ALL.iter().map(|i| i.name()).collect();
                format!("unknown integrator '{s}' (allowed: {})", names.join(", "))
            })
    }
}
