//! Dormand–Prince 5(4): an adaptive, error-controlled Runge–Kutta method.
//!
//! The user asks for an accuracy (`--tolerance`) instead of trusting dt: each disc crosses
//! every step of length dt in as many sub-steps as the error estimate requires. The embedded
//! fourth-order solution estimates the local error of the fifth-order one; a sub-step is
//! accepted when, for every component y of (x, v, E_diss), the estimate is at most
//! tolerance·(1 + |y|) in SI units, and the next sub-step length is
//! h·clamp(0.9·err^{−1/5}, 0.2, 5), never longer than what is left of dt.
//!
//! - Order 5 (local extrapolation of the 5(4) pair).
//! - 7 force evaluations for a step covered by one sub-step (the first slope of each step is
//!   computed afresh), 6 more for every further accepted or rejected sub-step (7 stages, the
//!   last reused as the next sub-step's first). With a loose tolerance one sub-step covers
//!   the whole dt.
//! - Not symplectic; its energy error follows the tolerance.
//! - Drag enters every stage like any other force. The step-size control keeps it stable
//!   whatever dt is: stiff drag just costs more sub-steps.
//! - Each step starts with a sub-step of length dt (no hint is carried between steps), so a
//!   dt far larger than the needed sub-step wastes a few rejected attempts per step.

use super::contract::{DiscState, Increment, Rate, Rates};
use glam::DVec2;

/// The default `--tolerance`.
pub const DEFAULT_TOLERANCE: f64 = 1e-9;

/// Shortest sub-step, as a fraction of dt: below it the sub-step is accepted whatever its
/// error, so a step always finishes.
const MIN_FRACTION: f64 = 1e-12;

/// The Runge–Kutta matrix; its last row is the fifth-order solution's weights (FSAL).
const A: [&[f64]; 6] = [
    &[1.0 / 5.0],
    &[3.0 / 40.0, 9.0 / 40.0],
    &[44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0],
    &[
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
    ],
    &[
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
    ],
    &[
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
/// Fifth-order weights minus fourth-order weights: the error estimate.
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

/// The derivative of (x, v, E_diss).
#[derive(Clone, Copy)]
struct Slope {
    pos: DVec2,
    vel: DVec2,
    diss: f64,
}

fn slope(rates: &impl Rates, x: DVec2, v: DVec2) -> Slope {
    let Rate {
        accel_m_s2,
        dissipation_w,
    } = rates.rate(x, v);
    Slope {
        pos: v,
        vel: accel_m_s2,
        diss: dissipation_w,
    }
}

/// One attempted sub-step of length `h` from (x, v), given the slope `k1` there: the
/// fifth-order solution, its dissipation increment, the slope at the solution (the next
/// sub-step's k1), and the scaled error estimate (≤ 1 means accept).
struct Attempt {
    pos: DVec2,
    vel: DVec2,
    diss: f64,
    k_end: Slope,
    err: f64,
}

fn attempt(
    rates: &impl Rates,
    (x, v, w): (DVec2, DVec2, f64),
    k1: Slope,
    h: f64,
    tolerance: f64,
) -> Attempt {
    let mut k = [k1; 7];
    for (stage, row) in A.iter().enumerate() {
        let (mut dx, mut dv, mut dw) = (DVec2::ZERO, DVec2::ZERO, 0.0);
        for (kj, a) in k.iter().zip(row.iter()) {
            dx += kj.pos * *a;
            dv += kj.vel * *a;
            dw += kj.diss * *a;
        }
        k[stage + 1] = slope(rates, x + dx * h, v + dv * h);
        if stage == A.len() - 1 {
            let (x1, v1, w1) = (x + dx * h, v + dv * h, w + dw * h);
            let (mut ex, mut ev, mut ew) = (DVec2::ZERO, DVec2::ZERO, 0.0);
            for (kj, e) in k.iter().zip(E.iter()) {
                ex += kj.pos * *e;
                ev += kj.vel * *e;
                ew += kj.diss * *e;
            }
            let scaled = |err: f64, a: f64, b: f64| {
                (err * h).abs() / (tolerance * (1.0 + a.abs().max(b.abs())))
            };
            let err = scaled(ex.x, x.x, x1.x)
                .max(scaled(ex.y, x.y, x1.y))
                .max(scaled(ev.x, v.x, v1.x))
                .max(scaled(ev.y, v.y, v1.y))
                .max(scaled(ew, w, w1));
            return Attempt {
                pos: x1,
                vel: v1,
                diss: w1,
                k_end: k[6],
                err,
            };
        }
    }
    unreachable!("the last row of A returns")
}

/// Cross one step of length `dt_s` in adaptive sub-steps.
pub(super) fn step(s: DiscState, dt_s: f64, rates: &impl Rates, tolerance: f64) -> Increment {
    let (mut x, mut v, mut w) = (s.pos_m, s.vel_m_s, 0.0);
    let (mut done_s, mut h) = (0.0, dt_s);
    let mut k1 = slope(rates, x, v);
    while done_s < dt_s {
        h = h.min(dt_s - done_s);
        let a = attempt(rates, (x, v, w), k1, h, tolerance);
        if !a.err.is_finite() {
            // A non-finite state: hand it back for the caller to report.
            (x, v, w) = (a.pos, a.vel, a.diss);
            break;
        }
        if a.err <= 1.0 || h <= MIN_FRACTION * dt_s {
            (x, v, w, k1) = (a.pos, a.vel, a.diss, a.k_end);
            done_s += h;
        }
        h *= if a.err == 0.0 {
            5.0
        } else {
            (0.9 * a.err.powf(-0.2)).clamp(0.2, 5.0)
        };
    }
    Increment {
        pos_m: x - s.pos_m,
        vel_m_s: v - s.vel_m_s,
        dissipated_j: w,
    }
}
