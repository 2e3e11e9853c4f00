//! Contacts resolved event by event inside the step, in time order, on the scene's own motion.
//!
//! After the integrator has taken every disc through the step, each candidate pair from the
//! neighbour list is given its first contact time on the discs' real trajectories
//! (`Collisions::contact_time`). A disc that may meet a wall in the step is followed
//! explicitly: its path is cut into free *segments* (the integrator's own sub-steps, no walls)
//! at each wall bounce, and the bounces are events too, located by bisection as
//! [`crate::walls`] does. Between events every path is free flight, so under uniform gravity
//! (or no force) the relative motion of two discs is a straight line and the contact time is
//! the exact root of a quadratic; under drag or the central pull the gap is sampled and the
//! touch bisected. The earliest event is resolved at its own moment: the impulse (or the
//! bounce) changes the velocities there, the segments are cut and continue from the new state,
//! every listed neighbour is tested again, and the next event in time is taken, until none is
//! left in the step (as event-driven molecular dynamics does; DynamO, Bannerman, Sargant and
//! Lue 2011). The events wait in a bounded priority queue over the step (`events/queue.rs`), which
//! pops them in the order one heap would.
//!
//! Positions therefore never need pushing: discs touch at the contact time and leave it on
//! the integrator's trajectory. The kinetic energy an impulse changes is counted into E_diss
//! at the contact time, and the wall losses of a disc that had a contact are counted again for
//! the path it keeps, so E_kin + E_pot + E_diss holds to the integrator's order. A disc that
//! was followed for a wall bounce but met no other disc keeps the integrate stage's state,
//! rounding carry and losses, so a pair looked at closer for nothing changes no result. The
//! rest speed and the TC rule ([`ELASTIC_AFTER_EVENTS`], [`crate::collide::recent`]) keep an
//! inelastic pile from collapsing; see [`crate::collide`].

mod overlaps;
mod queue;
mod segments;
mod timing;

pub(crate) use queue::EventQueue;
use queue::DISCS_PER_BUCKET;
pub(super) use segments::Segments;
use segments::{Segment, SegmentStart, Tally};

pub use super::settings::{ELASTIC_AFTER_EVENTS, MAX_EVENTS_PER_DISC_STEP};
use super::{Candidate, Collisions, Contact, CONTACT_SLOP};
use crate::energy::{kinetic_j, kinetic_loss_j};
use crate::forces::Body;
use crate::integrators::DiscState;
use crate::store::Discs;
use crate::walls::Rect;
use glam::DVec2;
use std::cmp::Ordering;

/// Times at which the gap of a pair on curved relative motion (drag, the central pull) is
/// sampled within a segment window, to find the first touch that follows a moment apart.
pub const GAP_SAMPLES: u32 = 8;

/// Bisection iterations for a contact time on curved relative motion: 2⁻⁵⁰ ≈ 8.9e-16 of the
/// window.
const BISECTIONS: u32 = 50;

/// An overlap deeper than this fraction of the smaller radius at the end of a step is counted
/// ([`super::ContactStats::overlaps_left`]) and left to the next step's contact to part, by velocity.
pub const OVERLAP_TOLERANCE: f64 = 1e-9;

/// An overlap deeper than this fraction of the smaller radius at the end of a step would be
/// visible, and is pushed apart; the potential energy the push changes is logged as a
/// correction ([`Resolution::correction_j`]), never as dissipation.
pub const PUSH_TOLERANCE: f64 = 1e-2;

/// A disc's first contact with a wall within a sub-step.
#[derive(Clone, Copy, Debug)]
pub struct WallHit {
    /// The sub-step length at which the disc is still inside (or on) the box.
    pub at_s: f64,
    /// The state there.
    pub contact: DiscState,
    /// The position a hair later, outside: which wall was crossed.
    pub outside_m: DVec2,
}

/// Where a free sub-step goes ([`Dynamics::free_path`]).
#[derive(Clone, Copy, Debug)]
pub enum FreePath {
    /// It meets a wall first, there.
    Wall(WallHit),
    /// It meets none, and ends in this state ([`Dynamics::free`] over the whole sub-step).
    End(DiscState),
}

/// How each disc moves under the scene's forces and walls, for the contact stage.
pub trait Dynamics {
    /// `s` advanced by `h_s` ≥ 0 seconds with the scene's integrator, ignoring the walls;
    /// `None` when the result is not finite.
    fn free(&self, s: DiscState, h_s: f64, body: Body) -> Option<DiscState>;
    /// The first wall contact within the free sub-step of `h_s` from `s`, or, when it meets
    /// none, the sub-step's end state; `None` when that end is not finite.
    fn free_path(&self, s: DiscState, h_s: f64, body: Body) -> Option<FreePath>;
    /// The velocity after bouncing off the wall of `hit`: with the walls' restitution, or with
    /// e = 1 when `elastic`, and never slower than the rest speed.
    fn bounce(&self, hit: &WallHit, body: Body, elastic: bool) -> DVec2;
    /// `s` advanced by `h_s` with the walls' own located bounces ([`crate::walls::Walls::advance`]):
    /// the state and the kinetic energy inelastic bounces took.
    fn advance(&self, s: DiscState, h_s: f64, body: Body) -> Option<(DiscState, f64)>;
    /// Whether two free discs move linearly relative to each other: true under uniform
    /// gravity or no force, false with drag or the central pull.
    fn uniform(&self) -> bool;
    /// The acceleration of a disc at rest at `pos_m` (gravity and the central pull), in m/s²:
    /// what its supports must hold for it to sleep ([`crate::collide::sleep`]).
    fn rest_acceleration_m_s2(&self, pos_m: DVec2, body: Body) -> DVec2;
    /// The disc's potential energy at `pos_m`, in joules.
    fn potential_j(&self, pos_m: DVec2, body: Body) -> f64;
    /// |a| of the position-dependent force (the central pull) at `pos_m`, in m/s²: what
    /// presses a pile together there beyond uniform gravity, which the scene's rest speed
    /// already holds.
    fn pull_m_s2(&self, pos_m: DVec2, body: Body) -> f64;
    /// The step length in seconds.
    fn dt_s(&self) -> f64;
    /// The box, (W, H) in metres.
    fn box_m(&self) -> Rect;
}

/// What the contact stage did to the energy ledger in one step.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Resolution {
    /// Kinetic energy removed by inelastic impacts and wall bounces, joules: goes into
    /// E_diss (it replaces the integrate stage's wall losses of the discs followed here).
    pub loss_j: f64,
    /// Potential energy changed by end-of-step overlap pushes and wall clamps, joules: not
    /// counted into E_diss, so the drift shows it.
    pub correction_j: f64,
}

/// A queued event: time, the disc (or pair), and the generations of the segments it was found
/// on. Made by [`Event::wall`] or [`Event::pair`] and read by [`Event::other`]; the partner is
/// stored as a `u32` (a wall as `u32::MAX`, which sorts after every disc) so that the heap's
/// entries stay 24 bytes.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Event {
    t_s: f64,
    i: u32,
    j: u32,
    gen_i: u32,
    gen_j: u32,
}

/// What disc `i` meets in an [`Event`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Other {
    /// A wall.
    Wall,
    /// Disc `j`, on its segment of this generation.
    Disc {
        /// The disc.
        j: usize,
        /// The generation of its segment when the event was found.
        generation: u32,
    },
}

impl Event {
    /// How a wall is stored in `j`.
    const WALL: u32 = u32::MAX;

    /// Disc `i`'s bounce off a wall at `t_s`, on its segment of generation `gen_i`.
    fn wall(t_s: f64, i: usize, gen_i: u32) -> Event {
        Event {
            t_s,
            i: i as u32,
            j: Self::WALL,
            gen_i,
            gen_j: 0,
        }
    }

    /// The contact of discs `i < j` at `t_s`, on their segments of generations `gen_i` and
    /// `gen_j`.
    fn pair(t_s: f64, (i, gen_i): (usize, u32), (j, gen_j): (usize, u32)) -> Event {
        Event {
            t_s,
            i: i as u32,
            j: j as u32,
            gen_i,
            gen_j,
        }
    }

    /// What disc `i` meets.
    fn other(&self) -> Other {
        if self.j == Self::WALL {
            Other::Wall
        } else {
            Other::Disc {
                j: self.j as usize,
                generation: self.gen_j,
            }
        }
    }
}

impl Eq for Event {}

impl Ord for Event {
    /// Earliest first in a max-heap; ties broken by the discs, so the order is deterministic.
    fn cmp(&self, other: &Self) -> Ordering {
        other
            .t_s
            .total_cmp(&self.t_s)
            .then_with(|| other.i.cmp(&self.i))
            .then_with(|| other.j.cmp(&self.j))
    }
}

impl PartialOrd for Event {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

/// The step's start state of every disc.
pub struct StepStart<'a> {
    /// Positions at the start of the step.
    pub pos_m: &'a [DVec2],
    /// Velocities at the start of the step.
    pub vel_m_s: &'a [DVec2],
    /// Dissipated energies at the start of the step.
    pub dissipated_j: &'a [f64],
}

/// Everything one step's event loop reads.
struct Ctx<'a, 'b, D: Dynamics> {
    start: &'a StepStart<'b>,
    dynamics: &'a D,
    dt_s: f64,
}

impl Collisions {
    /// Find and resolve the contacts of one step, event by event in time order. `start` is
    /// the state at the start of the step, `d` holds the integrator's end states and is
    /// updated to the end states after every contact. Returns what the stage did to the energy
    /// ledger; [`Collisions::cut_discs`] lists the discs whose end state it changed.
    pub fn resolve_events(
        &mut self,
        start: &StepStart<'_>,
        d: &mut Discs,
        dynamics: &impl Dynamics,
    ) -> Resolution {
        let started = std::time::Instant::now();
        let rect = dynamics.box_m();
        let dt_s = dynamics.dt_s();
        let paths = super::Paths::Curved {
            start_v: start.vel_m_s,
            dt_s,
        };
        self.detect_curved(start.pos_m, paths, d, rect);
        let detected = std::time::Instant::now();
        self.stats.broadphase += detected - started;
        let cx = Ctx {
            start,
            dynamics,
            dt_s,
        };
        let mut res = Resolution::default();
        let found = std::mem::take(&mut self.candidates);
        self.recent.begin_step(d.len());
        self.run_events(&found, &cx, d, &mut res);
        self.recent.end_step(dt_s);
        self.finish_segments(&cx, d, &mut res);
        self.stats.contacts = self.events_log.len();
        self.stats.total_contacts += self.events_log.len() as u64;
        res.correction_j += self.correct_overlaps(&found, d, dynamics);
        self.candidates = found;
        self.stats.response += detected.elapsed();
        res
    }

    /// The stage: every contact and wall bounce of the step, from the pairs `found` and the
    /// partners of every disc an event changes (listed, and extra for the discs whose paths
    /// left the list's reach), in time order.
    fn run_events<D: Dynamics>(
        &mut self,
        found: &[Candidate],
        cx: &Ctx<'_, '_, D>,
        d: &mut Discs,
        res: &mut Resolution,
    ) {
        self.reset_segments(d.len());
        let mut queue = std::mem::take(&mut self.queue);
        queue.reset(cx.dt_s, d.len() / DISCS_PER_BUCKET);
        for k in found {
            for disc in [k.i, k.j] {
                if self.kinked[disc] && !self.segments.is_cut(disc) {
                    self.follow(disc, cx, d, &mut queue);
                }
            }
            self.queue_pair(k.i, k.j, 0.0, cx, d, &mut queue);
        }
        while let Some(ev) = queue.pop() {
            let i = ev.i as usize;
            if self.generation(i) != ev.gen_i {
                continue;
            }
            let resolved = match ev.other() {
                Other::Wall => self.resolve_wall(i, ev.t_s, cx, d, &mut queue),
                Other::Disc { j, generation } => {
                    if self.generation(j) != generation {
                        continue;
                    }
                    self.resolve_pair(ev, cx, d, res, &mut queue)
                }
            };
            if !resolved {
                continue;
            }
            let discs: &[usize] = match ev.other() {
                Other::Wall => &[i],
                Other::Disc { j, .. } => &[i, j],
            };
            for &a in discs {
                if !self.sleep.asleep_now(a, d) {
                    self.retest_partners(a, ev.t_s, cx, d, &mut queue);
                }
            }
            for a in std::mem::take(&mut self.sleep.woken_network) {
                self.retest_partners(a, ev.t_s, cx, d, &mut queue);
            }
        }
        self.queue = queue;
    }

    /// The discs whose end state the last [`Collisions::resolve_events`] changed.
    #[must_use]
    pub fn cut_discs(&self) -> &[u32] {
        &self.changed
    }

    /// Clear the per-step tables of the event loop (the extra partners and strays are
    /// cleared by the detection that starts the step, which may add some).
    fn reset_segments(&mut self, n: usize) {
        self.segments.reset(n);
        self.events_log.clear();
        self.sleep.reset_woken(n);
    }

    /// Drop the last step's extra partners and strays, for a step of `n` discs.
    pub(super) fn reset_extra_partners(&mut self, n: usize) {
        self.extra.reset(n);
        self.strays.clear();
    }

    fn generation(&self, i: usize) -> u32 {
        self.segments.get(i).map_or(0, |s| s.generation)
    }

    fn retest_partners<D: Dynamics>(
        &mut self,
        a: usize,
        t_s: f64,
        cx: &Ctx<'_, '_, D>,
        d: &mut Discs,
        queue: &mut EventQueue,
    ) {
        // The by-disc index is lent out of the list for the loop (following a disc and
        // queueing a pair never read it), so a's partners are read in place, not copied.
        self.neighbours.index_partners();
        let start = std::mem::take(&mut self.neighbours.partner_start);
        let partner = std::mem::take(&mut self.neighbours.partner);
        for &b in &partner[start[a] as usize..start[a + 1] as usize] {
            self.retest_pair(a, b as usize, t_s, cx, d, queue);
        }
        self.neighbours.partner_start = start;
        self.neighbours.partner = partner;
        self.retest_extra_partners(a, t_s, cx, d, queue);
    }

    /// Queue the first contact after `t_s` of `a` with each of its extra partners: the pairs
    /// the list does not hold, found when a path of either disc left its reach. Entries added
    /// while this runs are not visited; [`Collisions::follow`], the only place that adds them
    /// here, queues its own.
    fn retest_extra_partners<D: Dynamics>(
        &mut self,
        a: usize,
        t_s: f64,
        cx: &Ctx<'_, '_, D>,
        d: &mut Discs,
        queue: &mut EventQueue,
    ) {
        let mut e = self.extra.first(a);
        while let Some((b, next)) = self.extra.entry(e) {
            self.retest_pair(a, b as usize, t_s, cx, d, queue);
            e = next;
        }
    }

    /// Queue the first contact of `a` and `b` after `t_s`, following `b` first if it may
    /// have met a wall.
    fn retest_pair<D: Dynamics>(
        &mut self,
        a: usize,
        b: usize,
        t_s: f64,
        cx: &Ctx<'_, '_, D>,
        d: &mut Discs,
        queue: &mut EventQueue,
    ) {
        if self.kinked[b] && !self.segments.is_cut(b) {
            self.follow(b, cx, d, queue);
        }
        self.queue_pair(a.min(b), a.max(b), t_s, cx, d, queue);
    }

    /// Start following disc `k` explicitly from the start of the step: its first free segment
    /// and, if it meets a wall in the step, that bounce as an event. Whether the disc then
    /// keeps this path is decided at the end of the step ([`Collisions::finish_segments`]).
    fn follow<D: Dynamics>(
        &mut self,
        k: usize,
        cx: &Ctx<'_, '_, D>,
        d: &mut Discs,
        queue: &mut EventQueue,
    ) {
        let state = start_state(cx.start, k);
        let body = d.body(k);
        let Some(FreePath::Wall(hit)) = cx.dynamics.free_path(state, cx.dt_s, body) else {
            // No wall in the step: its end state stands and its path is free already; say so,
            // so the next pair that reaches this disc does not look again.
            self.kinked[k] = false;
            return;
        };
        let tally = Tally {
            followed: true,
            ..Tally::default()
        };
        let from = SegmentStart {
            t_s: 0.0,
            state,
            hit: Some(hit),
            tally,
        };
        self.set_segment(k, from, cx, d, queue);
        // No event follows to re-test k's partners, so queue any extra partner its path found.
        self.retest_extra_partners(k, 0.0, cx, d, queue);
    }

    /// Disc `k`'s segment: as stored once followed, else free from the step's start.
    fn segment(&self, k: usize, start: &StepStart<'_>) -> Segment {
        self.segments.get(k).copied().unwrap_or(Segment {
            t_s: 0.0,
            state: start_state(start, k),
            hit: None,
            tally: Tally::default(),
            generation: 0,
            given_up: false,
        })
    }

    /// Disc `k`'s state at `t_s` within its current segment.
    fn state_at<D: Dynamics>(
        &self,
        k: usize,
        t_s: f64,
        cx: &Ctx<'_, '_, D>,
        d: &Discs,
    ) -> Option<DiscState> {
        // (Read in place: this runs several times per candidate pair, and a whole segment is
        // far larger than the two fields needed.)
        let (seg_t_s, seg_state) = match self.segments.get(k) {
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

    /// When disc `k`'s current segment starts and ends, seconds into the step; `None` once it
    /// has given up on contacts ([`Segment::given_up`]).
    fn span(&self, k: usize, dt_s: f64) -> Option<(f64, f64)> {
        match self.segments.get(k) {
            None => Some((0.0, dt_s)),
            Some(seg) if seg.given_up => None,
            Some(seg) => Some((seg.t_s, seg.end_s(dt_s))),
        }
    }

    /// Replace disc `k`'s segment by a free one from `state` at `t_s`, queue its wall contact
    /// (given as `hit`, or found here), and update what the cheap rejection reads of it.
    fn set_segment<D: Dynamics>(
        &mut self,
        k: usize,
        from: SegmentStart,
        cx: &Ctx<'_, '_, D>,
        d: &Discs,
        queue: &mut EventQueue,
    ) {
        let SegmentStart {
            t_s,
            state,
            hit,
            tally,
        } = from;
        let body = d.body(k);
        let given_up = tally.bounces + tally.contacts >= self.settings.max_events_per_disc_step;
        // The free path's end, when finding that it meets no wall computed it already.
        let (hit, free_end) = match hit {
            _ if given_up => (None, None),
            Some(h) => (Some(h), None),
            None => match cx.dynamics.free_path(state, cx.dt_s - t_s, body) {
                Some(FreePath::Wall(h)) => (Some(h), None),
                Some(FreePath::End(end)) => (None, Some(end)),
                None => (None, Some(state)),
            },
        };
        let generation = self.generation(k) + 1;
        let seg = Segment {
            t_s,
            state,
            hit,
            tally,
            generation,
            given_up,
        };
        self.segments.set(k, seg);
        if let Some(h) = hit {
            queue.push(Event::wall(t_s + h.at_s, k, generation));
        }
        // The free path to the segment's end bounds where it can meet another disc.
        let end_s = seg.end_s(cx.dt_s);
        let end =
            free_end.unwrap_or_else(|| cx.dynamics.free(state, end_s - t_s, body).unwrap_or(state));
        let moved = (end.pos_m - state.pos_m).length();
        let curve_m = super::curve_m(end.vel_m_s - state.vel_m_s, end_s - t_s);
        self.near[k] = super::Near {
            end_m: end.pos_m,
            reach_m: (d.radius_m[k] + moved + curve_m) * (1.0 + CONTACT_SLOP),
        };
        self.kinked[k] = false;
        self.check_in_reach(k, state.pos_m, end.pos_m, curve_m, d);
    }

    /// Find the first contact of discs `i < j` after `t_min` on their current segments and
    /// queue it. Inlined where it is called: most pairs end at the cheap rejection, which is
    /// then a few instructions in the caller's loop rather than a call.
    #[inline(always)]
    fn queue_pair<D: Dynamics>(
        &self,
        i: usize,
        j: usize,
        t_min: f64,
        cx: &Ctx<'_, '_, D>,
        d: &Discs,
        queue: &mut EventQueue,
    ) {
        if self.near[i].may_meet(self.near[j]) {
            self.queue_contact(i, j, t_min, cx, d, queue);
        }
    }

    /// [`Collisions::queue_pair`] past the cheap rejection.
    #[inline(never)]
    fn queue_contact<D: Dynamics>(
        &self,
        i: usize,
        j: usize,
        t_min: f64,
        cx: &Ctx<'_, '_, D>,
        d: &Discs,
        queue: &mut EventQueue,
    ) {
        if let Some(t_s) = self.contact_time(i, j, t_min, cx, d) {
            let (gen_i, gen_j) = (self.generation(i), self.generation(j));
            queue.push(Event::pair(t_s, (i, gen_i), (j, gen_j)));
        }
    }

    /// Resolve one queued contact: both discs to its moment, the impulse, and their segments
    /// cut there. False when the pair was no longer approaching (a graze), so nothing changed.
    fn resolve_pair<D: Dynamics>(
        &mut self,
        ev: Event,
        cx: &Ctx<'_, '_, D>,
        d: &Discs,
        res: &mut Resolution,
        queue: &mut EventQueue,
    ) -> bool {
        let Other::Disc { j, .. } = ev.other() else {
            return false;
        };
        let (i, t) = (ev.i as usize, ev.t_s);
        let (Some(mut a), Some(mut b)) = (self.state_at(i, t, cx, d), self.state_at(j, t, cx, d))
        else {
            return false;
        };
        let Some(n) = (b.pos_m - a.pos_m).try_normalize() else {
            return false;
        };
        let vn = (b.vel_m_s - a.vel_m_s).dot(n);
        // Not approaching, or approaching only by the round-off of the two velocities (a pair
        // left exactly at rest against each other by an e = 0 contact).
        let round_off = 4.0 * f64::EPSILON * (a.vel_m_s.length() + b.vel_m_s.length());
        if vn >= -round_off {
            return false;
        }
        let approach = -vn;
        // A sleeping disc struck above the wake speed wakes now, with its contact network;
        // struck slower, it is an obstacle of infinite mass.
        let sleeper = [i, j].into_iter().find(|&k| self.sleep.asleep_now(k, d));
        let mut obstacle = None;
        if let Some(k) = sleeper {
            if approach > self.settings.wake_speed_m_s {
                let v_sleep = self.settings.sleep_speed_m_s;
                let network = self.sleep.wake_network(k, d, cx.dynamics, v_sleep);
                self.sleep.mark_woken(k, &mut self.stats);
                for &w in &network {
                    self.sleep.mark_woken(w, &mut self.stats);
                }
                self.sleep.woken_network = network;
            } else {
                obstacle = Some(k);
            }
        }
        let weight = |k: usize| {
            if obstacle == Some(k) {
                0.0
            } else {
                1.0 / d.mass_kg[k]
            }
        };
        let (wi, wj) = (weight(i), weight(j));
        let (si, sj) = (self.segment(i, cx.start), self.segment(j, cx.start));
        let recent = self.recent_events([i, j], t, obstacle, cx);
        let e = self
            .settings
            .restitution_after(si.events().max(sj.events()), recent);
        let rebound = (e * approach).max(self.rest_speed_at(a.pos_m, b.pos_m, i, j, cx, d));
        let impulse = (approach + rebound) / (wi + wj);
        let before = kinetic_j(d.mass_kg[i], a.vel_m_s) + kinetic_j(d.mass_kg[j], b.vel_m_s);
        let (vi, vj) = (a.vel_m_s, b.vel_m_s);
        a.vel_m_s -= n * (impulse * wi);
        b.vel_m_s += n * (impulse * wj);
        if obstacle.is_none() {
            // (A sleeping obstacle takes its impulse as a wall does.)
            self.stats.momentum_change_kg_m_s +=
                (a.vel_m_s - vi) * d.mass_kg[i] + (b.vel_m_s - vj) * d.mass_kg[j];
        }
        res.loss_j +=
            before - (kinetic_j(d.mass_kg[i], a.vel_m_s) + kinetic_j(d.mass_kg[j], b.vel_m_s));
        for (k, state) in [(i, a), (j, b)] {
            if obstacle == Some(k) {
                continue;
            }
            let seg = self.segment(k, cx.start);
            let from = SegmentStart {
                t_s: t,
                state,
                hit: None,
                tally: Tally {
                    contacts: seg.tally.contacts + 1,
                    ..seg.tally
                },
            };
            self.set_segment(k, from, cx, d, queue);
        }
        for w in self.sleep.woken_network.clone() {
            // Woken at rest where it sleeps, to move on under the force from now on.
            let from = SegmentStart {
                t_s: t,
                state: start_state(cx.start, w),
                hit: None,
                tally: Tally {
                    woken: true,
                    ..Tally::default()
                },
            };
            self.set_segment(w, from, cx, d, queue);
        }
        self.events_log.push(Contact {
            i,
            j,
            normal: n,
            at: t / cx.dt_s,
        });
        true
    }

    /// The weight of the busier disc's recent events in the contact of `discs` at `t_s` into
    /// the step, and this contact counted into each disc's that is not a sleeping
    /// `obstacle`; 0, with nothing counted, unless the TC rule weighs recent events.
    fn recent_events<D: Dynamics>(
        &mut self,
        discs: [usize; 2],
        t_s: f64,
        obstacle: Option<usize>,
        cx: &Ctx<'_, '_, D>,
    ) -> f64 {
        let Some(window_s) = self.settings.tc.window_s(cx.dt_s) else {
            return 0.0;
        };
        let now_s = self.recent.now_s(t_s);
        let weights = discs.map(|k| self.recent.weight(k, now_s, window_s));
        for (k, weight) in discs.into_iter().zip(weights) {
            if obstacle != Some(k) {
                self.recent.record(k, now_s, weight);
            }
        }
        weights[0].max(weights[1])
    }

    /// The rest speed of a contact at these positions: [`crate::collide::ContactSettings::rest_speed_m_s`], raised
    /// where the central pull that presses the pair together is stronger than the scene's
    /// characteristic one (near the centre) to
    /// [`super::REST_SPEED_PER_G_DT`]·|a|·dt for the larger |a| of the two discs. 0 when the
    /// rest speed is off.
    fn rest_speed_at<D: Dynamics>(
        &self,
        pos_i_m: DVec2,
        pos_j_m: DVec2,
        i: usize,
        j: usize,
        cx: &Ctx<'_, '_, D>,
        d: &Discs,
    ) -> f64 {
        if self.settings.rest_speed_m_s == 0.0 {
            return 0.0;
        }
        let pull_m_s2 = cx
            .dynamics
            .pull_m_s2(pos_i_m, d.body(i))
            .max(cx.dynamics.pull_m_s2(pos_j_m, d.body(j)));
        self.settings
            .rest_speed_m_s
            .max(super::REST_SPEED_PER_G_DT * pull_m_s2 * cx.dt_s)
    }

    /// Resolve a queued wall bounce of disc `k` at `t_s`.
    fn resolve_wall<D: Dynamics>(
        &mut self,
        k: usize,
        t_s: f64,
        cx: &Ctx<'_, '_, D>,
        d: &Discs,
        queue: &mut EventQueue,
    ) -> bool {
        let seg = self.segment(k, cx.start);
        let Some(hit) = seg.hit else {
            return false;
        };
        let body = d.body(k);
        let now_s = self.recent.now_s(t_s);
        let window_s = self.settings.tc.window_s(cx.dt_s);
        let recent = window_s.map_or(0.0, |w| self.recent.weight(k, now_s, w));
        let elastic = self.settings.tc.elastic(seg.events(), recent);
        let vel_m_s = cx.dynamics.bounce(&hit, body, elastic);
        if hit.at_s == 0.0 && vel_m_s == hit.contact.vel_m_s {
            // No progress possible (resting exactly on a wall, no rest speed): finish the step
            // with the walls' own fallback.
            if let Some(s) = self.segments.get_mut(k) {
                s.given_up = true;
                s.hit = None;
                s.generation += 1;
            }
            return false;
        }
        if window_s.is_some() {
            self.recent.record(k, now_s, recent);
        }
        let bounce_loss_j = kinetic_loss_j(body.mass_kg, hit.contact.vel_m_s, vel_m_s);
        let state = DiscState {
            vel_m_s,
            ..hit.contact
        };
        let from = SegmentStart {
            t_s,
            state,
            hit: None,
            tally: Tally {
                bounces: seg.tally.bounces + 1,
                bounce_loss_j: seg.tally.bounce_loss_j + bounce_loss_j,
                ..seg.tally
            },
        };
        self.set_segment(k, from, cx, d, queue);
        true
    }

    /// The end state of every disc cut in the step that had a contact: its last segment taken
    /// to the end of the step, and its bounces' losses counted, in place of the integrate
    /// stage's (taken back for a followed disc). A disc followed for its wall bounces that met
    /// no other disc keeps the integrate stage's end state, carry and losses, exactly as if
    /// no pair had asked for a closer look (which pairs ask depends on how the neighbour list
    /// was kept).
    fn finish_segments<D: Dynamics>(
        &mut self,
        cx: &Ctx<'_, '_, D>,
        d: &mut Discs,
        res: &mut Resolution,
    ) {
        self.changed.clear();
        for idx in 0..self.segments.len() {
            let (k, &seg) = self.segments.nth(idx);
            self.stats.events_per_disc_step.add(seg.events());
            if seg.tally.contacts == 0 && !seg.tally.woken {
                continue;
            }
            let body = d.body(k);
            let mut loss_j = seg.tally.bounce_loss_j;
            if seg.tally.followed {
                let start = start_state(cx.start, k);
                loss_j -= cx
                    .dynamics
                    .advance(start, cx.dt_s, body)
                    .map_or(0.0, |(_, l)| l);
            }
            let h_s = cx.dt_s - seg.t_s;
            let end = if seg.given_up || seg.hit.is_some() {
                // Left with a bounce still ahead (the event limit) or given up: the walls'
                // own located bounces take it to the end.
                cx.dynamics.advance(seg.state, h_s, body).map(|(s, loss)| {
                    loss_j += loss;
                    s
                })
            } else {
                cx.dynamics.free(seg.state, h_s, body)
            };
            res.loss_j += loss_j;
            if let Some(end) = end {
                d.pos_m[k] = end.pos_m;
                d.vel_m_s[k] = end.vel_m_s;
                d.dissipated_j[k] = end.dissipated_j;
            }
            self.changed.push(k as u32);
        }
    }
}

/// Disc `k`'s state at the start of the step.
fn start_state(start: &StepStart<'_>, k: usize) -> DiscState {
    DiscState {
        pos_m: start.pos_m[k],
        vel_m_s: start.vel_m_s[k],
        dissipated_j: start.dissipated_j[k],
    }
}
