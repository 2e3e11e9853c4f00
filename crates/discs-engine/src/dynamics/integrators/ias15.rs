//! IAS15: a 15th-order Gauss–Radau predictor–corrector with adaptive steps (Everhart 1985;
//! Rein and Spiegel 2015, MNRAS 446, 1424, the integrator of REBOUND).
//!
//! Over a sub-step of length h from (x₀, v₀), the force is a polynomial in τ = t/h,
//! a(τ) = a₀ + b₀τ + b₁τ² + … + b₆τ⁷, and position and velocity are its integrals:
//! v(τ) = v₀ + h·(a₀τ + b₀τ²/2 + … + b₆τ⁸/8) and
//! x(τ) = x₀ + hτv₀ + h²·(a₀τ²/2 + b₀τ³/6 + … + b₆τ⁹/72).
//! The b are fitted to the force at the 7 Gauss–Radau nodes of (0, 1), by divided differences
//! (Newton's form, its coefficients g) updated node by node, and the sweep over the nodes is
//! repeated, each sweep evaluating the force on the positions and velocities the last one
//! predicted, until b₆ stops changing (to 1e-16 of the force, or it stagnates). The energy
//! dissipated by drag is integrated the same way, from the dissipated power.
//!
//! - **Order 15** per sub-step; in practice its error is round-off.
//! - **Step control** (Rein and Spiegel's): b₆ estimates the error, and the next sub-step is
//!   h·(ε / (|b₆| / |a|))^{1/7}, with ε the one parameter (`--tolerance`, default 1e-9 as in
//!   REBOUND; it is not a local error tolerance). A sub-step whose successor would be less
//!   than a quarter of it is rejected and redone; sub-steps grow at most 4× at a time.
//! - **Evaluations:** 1 at the start of each sub-step plus 7 per sweep; a step covered by one
//!   sub-step whose force is constant (gravity) takes 8.
//! - **Not symplectic,** but its error is round-off's random walk (Brouwer's law, √t), since
//!   each sub-step is accurate to machine precision. The sub-step sums are compensated.
//! - **Drag** enters every node like any other force, velocities predicted too; the iteration
//!   converges for any force that is smooth over the sub-step.
//! - **Memory between steps** ([`Warm`]): a world keeps each disc's last force polynomial and
//!   the control's next sub-step length, so a step starts where the last one ended, its b
//!   predicted. Without it (the first step, after a bounce or a contact, or the plain
//!   [`super::Integrator::increment`]) a step starts with a sub-step of dt and b = 0 and pays
//!   for the rejections that size it. Within a step the b of each sub-step predict the next
//!   one's.
//! - **Dense output** ([`Dense`]): a call can record its sub-steps' polynomials and then give
//!   the state at any time within it without new evaluations; the walls locate a bounce on
//!   it.
//! - **Rounding:** the positions the forces see are kept as the step's start plus offsets
//!   ([`super::Rates::rate_near`]), and the sums are compensated, seeded with the caller's
//!   carry, so the central pull sees a disc's offset from its centre to that offset's own
//!   last bit.

use super::contract::DiscState;
use super::contract::{Increment, Rate, Rates, Rounding};
use glam::DVec2;
use std::sync::OnceLock;

/// The default ε, as in REBOUND.
pub const DEFAULT_EPSILON: f64 = 1e-9;

/// The Gauss–Radau nodes of (0, 1), with 0 first, to the digits they are published with.
#[allow(clippy::excessive_precision)]
const NODES: [f64; 8] = [
    0.0,
    0.056_262_560_536_922_146_465_652_191_031_8,
    0.180_240_691_736_892_364_987_579_942_780,
    0.352_624_717_113_169_637_373_907_769_648,
    0.547_153_626_330_555_383_001_448_554_766,
    0.734_210_177_215_410_531_523_210_605_558,
    0.885_320_946_839_095_768_090_359_771_030,
    0.977_520_613_561_287_501_891_174_488_626,
];

/// Most predictor–corrector sweeps per sub-step.
const MAX_SWEEPS: u32 = 12;
/// The sweeps stop once b₆ changes by less than this fraction of the force.
const CONVERGED: f64 = 1e-16;
/// A sub-step whose successor would be shorter than this fraction of it is redone; sub-steps
/// grow by at most its inverse.
const SAFETY: f64 = 0.25;
/// The first sub-step of a step is a guess (dt, or what is left of it): it is redone unless
/// the control would make its successor at least this fraction of it.
const COLD_START: f64 = 0.75;
/// Shortest sub-step, as a fraction of dt: below it a sub-step is accepted whatever its
/// error, so a step always finishes.
const MIN_FRACTION: f64 = 1e-12;

/// The force (acceleration and dissipated power) as one vector of three components.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
struct F3 {
    a: DVec2,
    p: f64,
}

impl F3 {
    fn of(r: Rate) -> Self {
        F3 {
            a: r.accel_m_s2,
            p: r.dissipation_w,
        }
    }
    fn add(self, o: F3) -> F3 {
        F3 {
            a: self.a + o.a,
            p: self.p + o.p,
        }
    }
    fn sub(self, o: F3) -> F3 {
        F3 {
            a: self.a - o.a,
            p: self.p - o.p,
        }
    }
    fn scale(self, k: f64) -> F3 {
        F3 {
            a: self.a * k,
            p: self.p * k,
        }
    }
    /// The largest component of the acceleration, in absolute value: the scale of the error
    /// control (the dissipated power, in other units, follows the velocity).
    fn max_abs(self) -> f64 {
        self.a.x.abs().max(self.a.y.abs())
    }

    fn is_finite(self) -> bool {
        self.a.is_finite() && self.p.is_finite()
    }
}

/// Constants derived once from [`NODES`].
struct Tables {
    /// `c[k][j]`: the coefficient of τ^j in τ(τ − h₁)…(τ − h_k), k = 0..6, j = 1..k + 1.
    c: [[f64; 8]; 7],
    /// Binomial coefficients C(k, j), k, j ≤ 7, for the next sub-step's prediction.
    binom: [[f64; 8]; 8],
}

fn tables() -> &'static Tables {
    static T: OnceLock<Tables> = OnceLock::new();
    T.get_or_init(|| {
        let mut c = [[0.0; 8]; 7];
        // τ, then multiply by (τ − h_k) for k = 1, 2, …
        let mut poly = [0.0; 9];
        poly[1] = 1.0;
        for (k, row) in c.iter_mut().enumerate() {
            if k > 0 {
                let mut next = [0.0; 9];
                for j in 0..8 {
                    next[j + 1] += poly[j];
                    next[j] -= NODES[k] * poly[j];
                }
                poly = next;
            }
            row.copy_from_slice(&poly[..8]);
        }
        let mut binom = [[0.0; 8]; 8];
        for k in 0..8 {
            binom[k][0] = 1.0;
            for j in 1..=k {
                binom[k][j] = binom[k - 1][j - 1] + if j < k { binom[k - 1][j] } else { 0.0 };
            }
        }
        Tables { c, binom }
    })
}

/// What one disc's IAS15 carries from one step to the next, as REBOUND carries it from
/// sub-step to sub-step: the force polynomial of its last sub-step, that sub-step's length and
/// the length the control asks for next. Without it (cold, or after a bounce or a contact)
/// each step starts from a guess, dt itself, with nothing predicted, and pays for the
/// rejections that size it.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Warm {
    a0: F3,
    b: [F3; 7],
    /// The last sub-step's length, seconds; 0 when cold.
    h_s: f64,
    /// The next sub-step's length, seconds.
    next_s: f64,
}

impl Warm {
    /// Whether it carries nothing (the first step, or a state changed outside the integrator).
    #[must_use]
    pub fn is_cold(&self) -> bool {
        self.h_s == 0.0
    }
}

/// One accepted sub-step of a [`Dense`] path: where it starts and its force polynomial.
#[derive(Clone, Copy, Debug)]
pub(super) struct Piece {
    t0_s: f64,
    h_s: f64,
    /// Its start's offset from the path's start, and the compensation of that sum.
    x0: [DVec2; 2],
    v0: DVec2,
    w0: f64,
    a0: F3,
    b: [F3; 7],
}

/// IAS15's path over one call, as its sub-steps' force polynomials: the state at any time
/// within it, without evaluating the force again (dense output). The walls locate a bounce on
/// it, instead of integrating afresh from the same start for every trial time.
#[derive(Clone, Debug)]
pub struct Dense {
    start: DiscState,
    span_s: f64,
    end: DiscState,
    pieces: Vec<Piece>,
}

impl Dense {
    /// IAS15 from `s` over `span_s` seconds, recorded.
    pub(super) fn new(s: DiscState, span_s: f64, rates: &impl Rates, epsilon: f64) -> Self {
        let mut pieces = Vec::new();
        let start = (s, Rounding::default());
        let (inc, low) = step(start, span_s, rates, epsilon, (None, Some(&mut pieces)));
        let end = s.plus(Increment {
            pos_m: inc.pos_m + low.pos_m,
            vel_m_s: inc.vel_m_s + low.vel_m_s,
            ..inc
        });
        Dense {
            start: s,
            span_s,
            end,
            pieces,
        }
    }

    /// Where the path starts.
    #[must_use]
    pub fn start(&self) -> DiscState {
        self.start
    }

    /// How long it is, seconds.
    #[must_use]
    pub fn span_s(&self) -> f64 {
        self.span_s
    }

    /// The state `t_s` seconds in, for 0 ≤ t_s ≤ the span: at the end exactly the call's own
    /// end state, inside from the sub-step's polynomial there.
    #[must_use]
    pub fn at(&self, t_s: f64) -> DiscState {
        if t_s >= self.span_s {
            return self.end;
        }
        let Some(p) = self
            .pieces
            .iter()
            .rev()
            .find(|p| p.t0_s <= t_s)
            .or(self.pieces.first())
        else {
            return self.end;
        };
        let poly = Poly {
            a0: p.a0,
            b: p.b,
            g: [F3::default(); 7],
        };
        let (dv, dx, dw) = poly.at((t_s - p.t0_s) / p.h_s, p.h_s, p.v0);
        DiscState {
            pos_m: self.start.pos_m + (p.x0[0] + (p.x0[1] + dx)),
            vel_m_s: p.v0 + dv,
            dissipated_j: self.start.dissipated_j + p.w0 + dw,
        }
    }
}

/// The polynomial of one sub-step: a₀ and b₀…b₆, with the Newton coefficients g₀…g₆ of the
/// same polynomial.
#[derive(Clone, Copy, Debug, Default)]
struct Poly {
    a0: F3,
    b: [F3; 7],
    g: [F3; 7],
}

impl Poly {
    /// The Newton coefficients from the b: `b[j−1] = Σ_{k ≥ j−1} g[k]·c[k][j]`, triangular
    /// with a unit diagonal.
    fn set_g_from_b(&mut self, t: &Tables) {
        for k in (0..7).rev() {
            let mut g = self.b[k];
            for m in k + 1..7 {
                g = g.sub(self.g[m].scale(t.c[m][k + 1]));
            }
            self.g[k] = g;
        }
    }

    /// Velocity and position changes (and the dissipated energy) at τ, from v₀ over `h`.
    fn at(&self, tau: f64, h: f64, v0: DVec2) -> (DVec2, DVec2, f64) {
        // Σ p_j τ^{j+1}/(j+1) and Σ p_j τ^{j+2}/((j+1)(j+2)), p₀ = a₀, p_j = b_{j−1}.
        let (mut dv, mut dx, mut tp) = (F3::default(), F3::default(), tau);
        for j in 0..8 {
            let p = if j == 0 { self.a0 } else { self.b[j - 1] };
            let jf = j as f64;
            dv = dv.add(p.scale(tp / (jf + 1.0)));
            dx = dx.add(p.scale(tp * tau / ((jf + 1.0) * (jf + 2.0))));
            tp *= tau;
        }
        (dv.a * h, v0 * (h * tau) + dx.a * (h * h), dv.p * h)
    }

    /// The next sub-step's length over this one's, before the limits: the step control of
    /// Pham, Rein and Spiegel (2024, REBOUND's default), √(2|a|²/(|a′|² + √(|a″|²|a|²)))
    /// times (5040·ε)^{1/7}, from the force polynomial's value and derivatives at the end of
    /// the sub-step (in units of the sub-step). That time scale vanishes where the force
    /// passes through zero (a disc crossing the centre of a softened pull), and the steps
    /// would collapse there; the same estimate one derivative up, from a′, a″ and a‴, is
    /// taken when it is longer. 1/[`SAFETY`] without a force.
    fn step_ratio(&self, epsilon: f64) -> f64 {
        // The value and first three derivatives of a(τ) at τ = 1, squared.
        let mut d = [self.a0.a, DVec2::ZERO, DVec2::ZERO, DVec2::ZERO];
        for (k, b) in self.b.iter().enumerate() {
            let p = (k + 1) as f64;
            d[0] += b.a;
            d[1] += b.a * p;
            d[2] += b.a * (p * (p - 1.0));
            d[3] += b.a * (p * (p - 1.0) * (p - 2.0));
        }
        let y = d.map(DVec2::length_squared);
        let scale2 = |lo: f64, mid: f64, hi: f64| 2.0 * lo / (mid + (hi * lo).sqrt());
        let timescale2 = scale2(y[0], y[1], y[2]).max(scale2(y[1], y[2], y[3]));
        if self.a0.a.length_squared() > 0.0 && timescale2.is_normal() {
            timescale2.sqrt() * (5040.0 * epsilon).powf(1.0 / 7.0)
        } else {
            1.0 / SAFETY
        }
    }

    /// The b of the sub-step `q` times as long that starts at τ = `from` (1: the next one;
    /// 0: this one redone shorter), from P(from + q·σ).
    fn predicted(&self, from: f64, q: f64, t: &Tables) -> [F3; 7] {
        let p = |k: usize| if k == 0 { self.a0 } else { self.b[k - 1] };
        let mut b = [F3::default(); 7];
        for (j, bj) in b.iter_mut().enumerate() {
            let j = j + 1;
            let mut sum = F3::default();
            for k in j..8 {
                sum = sum.add(p(k).scale(t.binom[k][j] * from.powi((k - j) as i32)));
            }
            *bj = sum.scale(q.powi(j as i32));
        }
        b
    }
}

/// Two-sum: add `x` to the compensated sum (`s`, `c`).
fn add_compensated(s: &mut DVec2, c: &mut DVec2, x: DVec2) {
    for axis in 0..2 {
        let (a, b) = (s[axis], x[axis] + c[axis]);
        let sum = a + b;
        let bv = sum - a;
        c[axis] = (a - (sum - bv)) + (b - bv);
        s[axis] = sum;
    }
}

/// Cross one step of length `dt_s` in adaptive IAS15 sub-steps with parameter `epsilon`:
/// the increment, and what of it lies below its last bit (the compensation of its sums).
///
/// `warm` is the disc's memory from the last step, if kept, and `record` collects the
/// sub-steps' polynomials for a dense path. `carry` is what of the state lies below its last bit (the caller's compensation): it seeds
/// the compensations of the sums, so the position each force sees is `s.pos_m` plus an offset
/// kept apart from it ([`Rates::rate_near`]), exact to the offset's last bit, and the rounding
/// returned holds the carry too.
pub(super) fn step(
    (s, carry): (DiscState, Rounding),
    dt_s: f64,
    rates: &impl Rates,
    epsilon: f64,
    (mut warm, mut record): (Option<&mut Warm>, Option<&mut Vec<Piece>>),
) -> (Increment, Rounding) {
    let t = tables();
    let mut sums = Sums {
        dx: DVec2::ZERO,
        cx: carry.pos_m,
        dv: DVec2::ZERO,
        cv: carry.vel_m_s,
        w: 0.0,
    };
    let mut done_s = 0.0;
    // `started`: whether the sub-step length comes from the control (an accepted sub-step
    // before it, in this step or, warm, in the last), not from the guess dt.
    let (mut h, mut predicted, mut started) = warm_start(warm.as_deref(), dt_s, t);
    // Whether `predicted` came from a previous sub-step of this step (not a start or a redo).
    let mut carried = false;
    while done_s < dt_s {
        h = h.min(dt_s - done_s);
        // The sub-step's start: its offset from the step's start (kept as the sum and its
        // compensation), and its velocity.
        let x0 = [sums.dx, sums.cx];
        let v0 = s.vel_m_s + (sums.dv + sums.cv);
        let mut poly = Poly {
            a0: F3::of(rates.rate_near(s.pos_m, x0, v0)),
            b: predicted,
            g: [F3::default(); 7],
        };
        poly.set_g_from_b(t);
        // The corrector.
        let a_end = sweep(&mut poly, (s.pos_m, x0, v0), h, rates, t);
        if !a_end.is_finite() || poly.b.iter().any(|b| !b.is_finite()) {
            return non_finite();
        }
        // The step control.
        let ratio = poly.step_ratio(epsilon);
        if rejected(ratio, started, h, dt_s) {
            // Redo from the same start, shorter, predicted from this polynomial.
            predicted = poly.predicted(0.0, ratio, t);
            carried = false;
            h *= ratio;
            continue;
        }
        if let Some(pieces) = record.as_deref_mut() {
            pieces.push(Piece {
                t0_s: done_s,
                h_s: h,
                x0,
                v0,
                w0: sums.w,
                a0: poly.a0,
                b: poly.b,
            });
        }
        sums.add_sub_step(&poly, v0, h);
        done_s += h;
        started = true;
        let next = h * ratio.min(1.0 / SAFETY);
        let q = next.min(dt_s - done_s) / h;
        // The predictor for the next sub-step.
        predicted = predict_next(&poly, &predicted, q, carried, t);
        carried = true;
        if done_s >= dt_s {
            if let Some(w) = warm.as_deref_mut() {
                *w = Warm {
                    a0: poly.a0,
                    b: poly.b,
                    h_s: h,
                    next_s: next,
                };
            }
        }
        h = next;
    }
    sums.finish()
}

/// The running sums of one step's increment, each with its compensation (what of it lies
/// below its last bit), and the dissipated energy.
struct Sums {
    dx: DVec2,
    cx: DVec2,
    dv: DVec2,
    cv: DVec2,
    w: f64,
}

impl Sums {
    /// Add the end of an accepted sub-step of length `h` from velocity `v0`, term by term
    /// from the smallest, each added compensated (as REBOUND does): on a periodic orbit the
    /// same roundings recur every orbit, and would add up linearly.
    fn add_sub_step(&mut self, poly: &Poly, v0: DVec2, h: f64) {
        for j in (0..8).rev() {
            let p = if j == 0 { poly.a0 } else { poly.b[j - 1] };
            let jf = j as f64;
            add_compensated(
                &mut self.dx,
                &mut self.cx,
                p.a * (h * h / ((jf + 1.0) * (jf + 2.0))),
            );
            add_compensated(&mut self.dv, &mut self.cv, p.a * (h / (jf + 1.0)));
            self.w += p.p * (h / (jf + 1.0));
        }
        add_compensated(&mut self.dx, &mut self.cx, v0 * h);
    }

    /// The step's increment and its rounding.
    fn finish(self) -> (Increment, Rounding) {
        let inc = Increment {
            pos_m: self.dx,
            vel_m_s: self.dv,
            dissipated_j: self.w,
        };
        let rounding = Rounding {
            pos_m: self.cx,
            vel_m_s: self.cv,
        };
        (inc, rounding)
    }
}

/// The first sub-step: its length, its predicted b, and whether the length came from the
/// control. Cold: the whole step as a guess, predicted zero. Warm: the control's next length
/// from the last step, and the last polynomial carried on to it.
fn warm_start(warm: Option<&Warm>, dt_s: f64, t: &Tables) -> (f64, [F3; 7], bool) {
    match warm.filter(|w| !w.is_cold()) {
        None => (dt_s, [F3::default(); 7], false),
        Some(last) => {
            let h = last.next_s.min(dt_s);
            let poly = Poly {
                a0: last.a0,
                b: last.b,
                g: [F3::default(); 7],
            };
            (h, poly.predicted(1.0, h / last.h_s, t), true)
        }
    }
}

/// Whether the control rejects a sub-step of length `h` whose error asks for `ratio` times
/// it. A sub-step with no accepted one before it in this step was a guess (dt itself): it
/// must be about as short as the control asks, not merely within 4× of it. A sub-step at
/// the shortest allowed length is always kept.
fn rejected(ratio: f64, started: bool, h: f64, dt_s: f64) -> bool {
    let least = if started { SAFETY } else { COLD_START };
    ratio < least && h > MIN_FRACTION * dt_s
}

/// REBOUND's predictor: the polynomial carried on to the next sub-step `q` times as long,
/// plus how far the last prediction missed when it came from a sub-step of this step.
fn predict_next(poly: &Poly, last: &[F3; 7], q: f64, carried: bool, t: &Tables) -> [F3; 7] {
    let missed: [F3; 7] = std::array::from_fn(|k| poly.b[k].sub(last[k]));
    let mut predicted = poly.predicted(1.0, q, t);
    if carried {
        for (p, m) in predicted.iter_mut().zip(missed) {
            *p = p.add(m);
        }
    }
    predicted
}

/// A non-finite state, handed back for the caller to report.
fn non_finite() -> (Increment, Rounding) {
    let nan = Increment {
        pos_m: DVec2::NAN,
        vel_m_s: DVec2::NAN,
        dissipated_j: f64::NAN,
    };
    (nan, Rounding::default())
}

/// The predictor–corrector sweeps of one sub-step starting at `base + x0[0] + x0[1]`: returns
/// the force at the last node.
fn sweep(
    poly: &mut Poly,
    (base_m, x0, v0): (DVec2, [DVec2; 2], DVec2),
    h: f64,
    rates: &impl Rates,
    t: &Tables,
) -> F3 {
    let mut f = [poly.a0; 8];
    let mut last_change = f64::INFINITY;
    for sweep in 0..MAX_SWEEPS {
        let mut change_b6 = 0.0;
        for n in 1..8 {
            let (vn, xn, _) = poly.at(NODES[n], h, v0);
            f[n] = F3::of(rates.rate_near(base_m, [x0[0], x0[1] + xn], v0 + vn));
            // The divided difference g_{n−1} over nodes 0..n.
            let mut g = f[n].sub(f[0]).scale(1.0 / NODES[n]);
            for (g_before, node) in poly.g[..n - 1].iter().zip(&NODES[1..n]) {
                g = g.sub(*g_before).scale(1.0 / (NODES[n] - node));
            }
            let delta = g.sub(poly.g[n - 1]);
            poly.g[n - 1] = g;
            for j in 0..n {
                poly.b[j] = poly.b[j].add(delta.scale(t.c[n - 1][j + 1]));
            }
            if n == 7 {
                change_b6 = delta.max_abs();
            }
        }
        let scale = f[7].max_abs();
        let change = if scale > 0.0 { change_b6 / scale } else { 0.0 };
        if !change.is_finite() || change < CONVERGED || (sweep > 1 && change >= last_change) {
            break;
        }
        last_change = change;
    }
    f[7]
}

#[cfg(test)]
#[path = "ias15_tests.rs"]
mod tests;
