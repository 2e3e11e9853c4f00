//! When a pair's next contact happens: the exact root on straight relative motion, and the
//! sampled and bisected touch on curved motion (drag, the central pull).

use super::context::{start_state, Ctx};
use super::segments::Segments;
use crate::contact::collide::dynamics::Dynamics;
use crate::contact::collide::settings::CONTACT_SLOP;
use crate::contact::collide::sleep::SleepState;
use crate::contact::collide::swept::Near;
use crate::dynamics::integrators::DiscState;
use crate::dynamics::store::Discs;
use glam::DVec2;

/// Times at which the gap of a pair on curved relative motion (drag, the central pull) is
/// sampled within a segment window, to find the first touch that follows a moment apart.
pub const GAP_SAMPLES: u32 = 8;

/// Bisection iterations for a contact time on curved relative motion: 2⁻⁵⁰ ≈ 8.9e-16 of the
/// window.
const BISECTIONS: u32 = 50;

/// Where every disc goes in the current step, as the event loop has cut the paths so far: what
/// a contact time reads, and nothing it may change.
pub(super) struct Trajectories<'t, D: Dynamics> {
    /// The step's start, its forces and its length.
    pub(super) cx: Ctx<'t, 't, D>,
    /// The discs cut so far, and their current segments.
    pub(super) segments: &'t Segments,
    /// Each disc's reach for the cheap rejection, and its current segment's end.
    pub(super) near: &'t [Near],
    /// The sleepers.
    pub(super) sleep: &'t SleepState,
    /// The discs, with the integrate stage's end states.
    pub(super) d: &'t Discs,
}

impl<D: Dynamics> Trajectories<'_, D> {
    /// Disc `k`'s state at `t_s` within its current segment.
    pub(super) fn state_at(&self, k: usize, t_s: f64) -> Option<DiscState> {
        let (cx, d) = (&self.cx, self.d);
        // (Read in place: this runs several times per candidate pair, and a whole segment is
        // far larger than the two fields needed.)
        let (seg_t_s, seg_state) = match self.segments.get(k) {
            // Held: it stays where it is, at rest.
            Some(seg) if seg.held => return Some(seg.state),
            Some(seg) => (seg.t_s, seg.state),
            // Asleep: it stays where it is, at rest.
            None if self.sleep.asleep_now(k, d) => return Some(start_state(cx.start, k)),
            None if t_s >= cx.dt_s => {
                // Never followed: its end state is the integrate stage's (compensated) one.
                return Some(DiscState {
                    pos_m: d.pos_m[k],
                    vel_m_s: d.vel_m_s[k],
                    dissipated_j: d.dissipated_j[k],
                });
            }
            None => (0.0, start_state(cx.start, k)),
        };
        if t_s <= seg_t_s {
            return Some(seg_state);
        }
        cx.dynamics.free(seg_state, t_s - seg_t_s, d.body(k))
    }

    /// Whether disc `k` stays where it is for the rest of the step: asleep, or held
    /// ([`super::segments::Segment::held`]).
    pub(super) fn at_rest(&self, k: usize) -> bool {
        self.sleep.asleep_now(k, self.d) || self.segments.held(k)
    }

    /// When disc `k`'s current segment starts and ends, seconds into the step; `None` once it
    /// has given up on contacts ([`super::segments::Segment::given_up`]).
    fn span(&self, k: usize) -> Option<(f64, f64)> {
        let dt_s = self.cx.dt_s;
        match self.segments.get(k) {
            None => Some((0.0, dt_s)),
            Some(seg) if seg.given_up => None,
            Some(seg) => Some((seg.t_s, seg.end_s)),
        }
    }

    /// The first time in [t0, t1] at which discs i and j touch while approaching: t0 is the
    /// later of `t_min` and the two segments' starts, t1 the earlier of their ends. A contact
    /// after t1 is found when the segment that ends there is replaced. Inlined into
    /// [`super::Stage::queue_contact`], its one caller in the event loop's inner loop: left
    /// to the compiler, whether it is depends on how the crate's code falls into codegen
    /// units.
    #[inline]
    pub(super) fn contact_time(&self, i: usize, j: usize, t_min: f64) -> Option<f64> {
        let (cx, d) = (&self.cx, self.d);
        let ((start_i, end_i), (start_j, end_j)) = (self.span(i)?, self.span(j)?);
        let t0 = t_min.max(start_i).max(start_j);
        let t1 = end_i.min(end_j);
        if t0 >= t1 {
            return None;
        }
        let (a0, b0) = (self.state_at(i, t0)?, self.state_at(j, t0)?);
        let reach = d.radius_m[i] + d.radius_m[j];
        let d0 = b0.pos_m - a0.pos_m;
        let approaching = |sep: DVec2, rel_v: DVec2| sep.dot(rel_v) < 0.0;
        let touch = reach * (1.0 + CONTACT_SLOP);
        let touching = d0.length_squared() <= touch * touch;
        if touching && approaching(d0, b0.vel_m_s - a0.vel_m_s) {
            // Touching and closing: a contact now (it leaves at least the rest speed, or
            // elastic under the TC rule, so a touching cluster takes finitely many).
            return Some(t0);
        }
        let (asleep_i, asleep_j) = (self.at_rest(i), self.at_rest(j));
        if asleep_i && asleep_j {
            return None; // neither moves
        }
        if cx.dynamics.uniform() && asleep_i != asleep_j {
            // A sleeping (or held) disc does not fall with the other: the awake one's path
            // relative to it is the integrator's parabola.
            let (awake, sleeper) = if asleep_i { (j, i) } else { (i, j) };
            return self.parabola_contact_time(awake, sleeper, t0, t1);
        }
        if cx.dynamics.uniform() {
            if touching {
                return None; // parting on a straight line: they do not meet again
            }
            // Where each disc is at t1. At its segment's end that is the position the cheap
            // rejection holds, computed from the same state over the same time when the
            // segment was set, so it is not computed again: most pairs end at dt together.
            let pos_at_t1 = |k: usize, end_k: f64| {
                if t1 == end_k {
                    Some(self.near[k].end_m)
                } else {
                    self.state_at(k, t1).map(|s| s.pos_m)
                }
            };
            let d1 = pos_at_t1(j, end_j)? - pos_at_t1(i, end_i)?;
            // Exact: the relative motion is the straight line from d0 to d1.
            let (_, frac) = crate::contact::collide::swept::swept_contact(d0, d1, reach)?;
            if frac >= 1.0 {
                // Touching only at t1, within the slop: a contact if approaching.
                let (a1, b1) = (self.state_at(i, t1)?, self.state_at(j, t1)?);
                return approaching(d1, b1.vel_m_s - a1.vel_m_s).then_some(t1);
            }
            return Some(t0 + frac * (t1 - t0));
        }
        self.curved_contact_time(i, j, t0, t1)
    }

    /// [`Trajectories::contact_time`] of an awake disc and a sleeping one under uniform gravity
    /// (or no force), apart or parting at `t0`: the awake disc's free path over [t0, t1] is
    /// a polynomial of degree at most 2 in time for every integrator (each stage is, under a
    /// constant acceleration), so it is fitted through its states at t0, the middle and t1,
    /// and the gap along the fit is sampled and bisected as [`Trajectories::curved_contact_time`]
    /// does along the path itself, at three integrator calls instead of one per sample.
    fn parabola_contact_time(&self, awake: usize, sleeper: usize, t0: f64, t1: f64) -> Option<f64> {
        let d = self.d;
        let reach = d.radius_m[awake] + d.radius_m[sleeper];
        let q = self.state_at(sleeper, t0)?.pos_m;
        let h = t1 - t0;
        let at = |t: f64| self.state_at(awake, t).map(|s| s.pos_m - q);
        let (p0, pm, p1) = (at(t0)?, at(t0 + 0.5 * h)?, at(t1)?);
        // p(τ) = p0 + b·τ + c·τ² through the three points.
        let b = (4.0 * pm - 3.0 * p0 - p1) / h;
        let c = 2.0 * (p1 - 2.0 * pm + p0) / (h * h);
        if p0.length() <= reach {
            // Overlapping and parting: on a curved path the pair can turn back.
            return self.turning_time(awake.min(sleeper), awake.max(sleeper), t0, t1);
        }
        let touching = |t: f64| {
            let tau = t - t0;
            let sep = p0 + b * tau + c * (tau * tau);
            if !sep.is_finite() {
                Sample::NonFinite
            } else if sep.length() <= reach {
                Sample::Hit
            } else {
                Sample::Before
            }
        };
        bracket_first(t0, t1, touching).map(|(apart, _)| apart)
    }

    /// [`Trajectories::contact_time`] on curved relative motion (drag, the central pull): the
    /// gap is sampled at [`GAP_SAMPLES`] times in (t0, t1], and the first touch after a sample
    /// where the pair is apart is bracketed by bisection.
    pub(super) fn curved_contact_time(&self, i: usize, j: usize, t0: f64, t1: f64) -> Option<f64> {
        let d = self.d;
        let reach = d.radius_m[i] + d.radius_m[j];
        let gap_at = |t: f64| -> Option<f64> {
            let (a, b) = (self.state_at(i, t)?, self.state_at(j, t)?);
            Some((b.pos_m - a.pos_m).length() - reach)
        };
        if gap_at(t0)? <= 0.0 {
            // Overlapping at t0 and parting (the touching-and-closing case is an event at t0
            // already): on a curved path the pair can turn back while still overlapping.
            return self.turning_time(i, j, t0, t1);
        }
        // The last moment apart before the first touch.
        let touching = |t: f64| match gap_at(t) {
            None => Sample::NonFinite,
            Some(gap_m) if gap_m <= 0.0 => Sample::Hit,
            Some(_) => Sample::Before,
        };
        bracket_first(t0, t1, touching).map(|(apart, _)| apart)
    }

    /// For a pair overlapping and parting at `t0` on curved relative motion: the first time
    /// in (t0, t1] at which it closes again while still overlapping, bracketed by bisection on
    /// the closing speed at [`GAP_SAMPLES`] samples. A contact there keeps an overlap left by
    /// an earlier step from deepening.
    pub(super) fn turning_time(&self, i: usize, j: usize, t0: f64, t1: f64) -> Option<f64> {
        let d = self.d;
        let reach = d.radius_m[i] + d.radius_m[j];
        // A hit when overlapping and closing at t; apart when the pair has come apart (a
        // later touch is then an ordinary contact, found once the segments are cut).
        let closing_at = |t: f64| {
            let Some(a) = self.state_at(i, t) else {
                return Sample::NonFinite;
            };
            let Some(b) = self.state_at(j, t) else {
                return Sample::NonFinite;
            };
            let sep = b.pos_m - a.pos_m;
            if sep.length() > reach {
                Sample::Apart
            } else if sep.dot(b.vel_m_s - a.vel_m_s) < 0.0 {
                Sample::Hit
            } else {
                Sample::Before
            }
        };
        bracket_first(t0, t1, closing_at).map(|(_, closing)| closing)
    }
}

/// What [`bracket_first`] finds at one sampled time.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Sample {
    /// The condition holds: the end of the bracket.
    Hit,
    /// Not yet: the start of the bracket moves past it.
    Before,
    /// The pair came apart: give up the search (counted as not yet while bisecting).
    Apart,
    /// A state that is not finite: give up.
    NonFinite,
}

/// The first moment in (t0, t1] at which `hit` holds, as a bracket (before, at) narrowed by
/// [`BISECTIONS`] bisections: `hit` is sampled at [`GAP_SAMPLES`] times first. `None` when no
/// sample hits, or when a sample finds the pair apart or a state that is not finite.
fn bracket_first(t0: f64, t1: f64, hit: impl Fn(f64) -> Sample) -> Option<(f64, f64)> {
    let mut lo = t0;
    let mut hi = None;
    for k in 1..=GAP_SAMPLES {
        let t = t0 + (t1 - t0) * f64::from(k) / f64::from(GAP_SAMPLES);
        match hit(t) {
            Sample::NonFinite | Sample::Apart => return None,
            Sample::Hit => {
                hi = Some(t);
                break;
            }
            Sample::Before => lo = t,
        }
    }
    let mut hi = hi?;
    for _ in 0..BISECTIONS {
        let mid = 0.5 * (lo + hi);
        match hit(mid) {
            Sample::NonFinite => return None,
            Sample::Hit => hi = mid,
            Sample::Before | Sample::Apart => lo = mid,
        }
    }
    Some((lo, hi))
}
