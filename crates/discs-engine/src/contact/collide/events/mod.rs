//! Contacts resolved event by event inside the step, in time order, on the scene's own motion.
//!
//! After the integrator has taken every disc through the step, each candidate pair from the
//! neighbour list is given its first contact time on the discs' real trajectories
//! (`Trajectories::contact_time` in `timing.rs`). A disc that may meet a wall in the step is followed
//! explicitly: its path is cut into free *segments* (the integrator's own sub-steps, no walls)
//! at each wall bounce, and the bounces are events too, located by bisection as
//! [`crate::contact::walls`] does. Between events every path is free flight, so under uniform gravity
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
//! rounding carry and losses, so a pair looked at closer for nothing changes no result,
//! unless the TC rule gave a bounce of its path another restitution than the integrate
//! stage's: it then ends on the path its contacts were tested against. The
//! rest speed and the TC rule ([`crate::contact::law::ELASTIC_AFTER_EVENTS`], [`crate::contact::collide::recent`]) keep an
//! inelastic pile from collapsing; see [`crate::contact::collide`].

mod context;
mod overlaps;
mod queue;
mod segments;
mod state;
mod timing;

pub use context::Resolution;
use context::{start_state, Ctx};
use queue::{Event, EventQueue, Other, DISCS_PER_BUCKET};
use segments::{Segment, SegmentStart, Tally};
pub(super) use state::EventState;
use timing::Trajectories;
pub use timing::GAP_SAMPLES;

use super::detect::{self, Detection, Near, PathBound, Paths};
pub use super::dynamics::{Dynamics, FreePath, StepStart, WallHit};
use super::impulses::{self, Impact};
use super::settings::{ContactSettings, CONTACT_SLOP};
pub use super::settings::{MAX_EVENTS_PER_DISC_STEP, OVERLAP_TOLERANCE, PUSH_TOLERANCE};
use super::sleep::SleepState;
use super::stats::ContactStats;
use super::swept::{Candidate, Contact};
use crate::contact::friction::rotational_j;
use crate::contact::law::ContactLaw;
use crate::dynamics::integrators::DiscState;
use crate::dynamics::store::Discs;
use crate::dynamics::store::Spin;
use crate::energy::{kinetic_j, kinetic_loss_j};
use glam::DVec2;

/// The parts of the contact stage that one step's event loop works on: the law it applies,
/// what it counts, detection's tables (the cheap rejection, the partners), the sleepers, and
/// its own state.
pub(super) struct Stage<'a> {
    /// The world's contact law.
    pub(super) law: &'a ContactLaw,
    /// The limits on the stage's work.
    pub(super) settings: &'a ContactSettings,
    /// What the stage counts.
    pub(super) stats: &'a mut ContactStats,
    /// Detection's pairs and per-disc tables.
    pub(super) detection: &'a mut Detection,
    /// The sleepers.
    pub(super) sleep: &'a mut SleepState,
    /// The event loop's own state.
    pub(super) state: &'a mut EventState,
}

impl Stage<'_> {
    /// Find and resolve the contacts of one step, event by event in time order. `start` is
    /// the state at the start of the step, `d` holds the integrator's end states and is
    /// updated to the end states after every contact. Returns what the stage did to the energy
    /// ledger; [`EventState::cut_discs`] lists the discs whose end state it changed.
    pub(super) fn resolve_events(
        &mut self,
        start: &StepStart<'_>,
        d: &mut Discs,
        dynamics: &impl Dynamics,
    ) -> Resolution {
        let started = std::time::Instant::now();
        let rect = dynamics.box_m();
        let dt_s = dynamics.dt_s();
        let paths = Paths::Curved {
            start_v: start.vel_m_s,
            dt_s,
            stray_limit: self.settings.stray_search_limit,
        };
        self.stats.searched_paths += self.detection.detect_curved(start.pos_m, paths, d, rect);
        let detected = std::time::Instant::now();
        self.stats.broadphase += detected - started;
        let cx = Ctx {
            start,
            dynamics,
            dt_s,
        };
        let mut res = Resolution::default();
        let found = std::mem::take(&mut self.detection.candidates);
        self.state.recent.begin_step(d.len());
        self.run_events(&found, &cx, d, &mut res);
        self.state.recent.end_step(dt_s);
        self.state
            .finish_segments(&cx, d, &mut res, &mut self.stats.events_per_disc_step);
        self.stats.contacts = self.state.events_log.len();
        self.stats.total_contacts += self.state.events_log.len() as u64;
        let pairs = overlaps::Pairs {
            found: &found,
            resolved: &self.state.events_log,
        };
        res.correction_j += overlaps::correct_overlaps(pairs, self.stats, self.sleep, d, dynamics);
        self.detection.candidates = found;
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
        let mut queue = std::mem::take(&mut self.state.queue);
        queue.reset(cx.dt_s, d.len() / DISCS_PER_BUCKET);
        for k in found {
            for disc in [k.i, k.j] {
                if self.detection.kinked[disc] && !self.state.segments.is_cut(disc) {
                    self.follow(disc, cx, d, &mut queue);
                }
            }
            self.queue_pair((k.i, k.j), 0.0, cx, d, &mut queue);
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
        self.state.queue = queue;
    }

    /// Clear the per-step tables of the event loop (the extra partners and strays are
    /// cleared by the detection that starts the step, which may add some).
    fn reset_segments(&mut self, n: usize) {
        self.state.reset(n);
        self.sleep.reset_woken(n);
    }

    fn generation(&self, i: usize) -> u32 {
        self.state.segments.generation(i)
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
        self.detection.neighbours.index_partners();
        let start = std::mem::take(&mut self.detection.neighbours.partner_start);
        let partner = std::mem::take(&mut self.detection.neighbours.partner);
        for &b in &partner[start[a] as usize..start[a + 1] as usize] {
            self.retest_pair((a, b as usize), t_s, cx, d, queue);
        }
        self.detection.neighbours.partner_start = start;
        self.detection.neighbours.partner = partner;
        self.retest_extra_partners(a, t_s, cx, d, queue);
    }

    /// Queue the first contact after `t_s` of `a` with each of its extra partners: the pairs
    /// the list does not hold, found when a path of either disc left its reach. Entries added
    /// while this runs are not visited; [`Stage::follow`], the only place that adds them
    /// here, queues its own.
    fn retest_extra_partners<D: Dynamics>(
        &mut self,
        a: usize,
        t_s: f64,
        cx: &Ctx<'_, '_, D>,
        d: &mut Discs,
        queue: &mut EventQueue,
    ) {
        let mut e = self.detection.extra.first(a);
        while let Some((b, next)) = self.detection.extra.entry(e) {
            self.retest_pair((a, b as usize), t_s, cx, d, queue);
            e = next;
        }
    }

    /// Queue the first contact of `a` and `b` after `t_s`, following `b` first if it may
    /// have met a wall.
    fn retest_pair<D: Dynamics>(
        &mut self,
        (a, b): (usize, usize),
        t_s: f64,
        cx: &Ctx<'_, '_, D>,
        d: &mut Discs,
        queue: &mut EventQueue,
    ) {
        if self.detection.kinked[b] && !self.state.segments.is_cut(b) {
            self.follow(b, cx, d, queue);
        }
        self.queue_pair((a.min(b), a.max(b)), t_s, cx, d, queue);
    }

    /// Start following disc `k` explicitly from the start of the step: its first free segment
    /// and, if it meets a wall in the step, that bounce as an event. Whether the disc then
    /// keeps this path is decided at the end of the step ([`EventState::finish_segments`]).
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
            self.detection.kinked[k] = false;
            return;
        };
        let tally = Tally {
            followed: true,
            ..Tally::default()
        };
        let from = SegmentStart {
            t_s: 0.0,
            state,
            spin: cx.start.spin_of(k),
            hit: Some(hit),
            tally,
            held: false,
        };
        self.set_segment(k, from, cx, d, queue);
        // No event follows to re-test k's partners, so queue any extra partner its path found.
        self.retest_extra_partners(k, 0.0, cx, d, queue);
    }

    /// Disc `k`'s segment: as stored once followed, else free from the step's start.
    fn segment<D: Dynamics>(&self, k: usize, cx: &Ctx<'_, '_, D>) -> Segment {
        let start = cx.start;
        self.state.segments.get(k).copied().unwrap_or(Segment {
            t_s: 0.0,
            end_s: cx.dt_s,
            state: start_state(start, k),
            spin: start.spin_of(k),
            hit: None,
            tally: Tally::default(),
            given_up: false,
            held: false,
        })
    }

    /// A read-only view of where every disc goes in the step, for contact times
    /// ([`timing`]).
    fn paths<'s, D: Dynamics>(
        &'s self,
        cx: &'s Ctx<'_, '_, D>,
        d: &'s Discs,
    ) -> Trajectories<'s, D> {
        Trajectories {
            cx: Ctx {
                start: cx.start,
                dynamics: cx.dynamics,
                dt_s: cx.dt_s,
            },
            segments: &self.state.segments,
            near: &self.detection.near,
            sleep: self.sleep,
            d,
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
            spin,
            hit,
            tally,
            held,
        } = from;
        let body = d.body(k);
        let given_up =
            !held && tally.bounces + tally.contacts >= self.settings.max_events(self.law);
        // The free path's end, when finding that it meets no wall computed it already.
        let (hit, free_end) = match hit {
            // Held: it stays where it is, at rest.
            _ if held => (None, Some(state)),
            _ if given_up => (None, None),
            Some(h) => (Some(h), None),
            None => match cx.dynamics.free_path(state, cx.dt_s - t_s, body) {
                Some(FreePath::Wall(h)) => (Some(h), None),
                Some(FreePath::End(end)) => (None, Some(end)),
                None => (None, Some(state)),
            },
        };
        let seg = Segment {
            t_s,
            end_s: Segment::ends_at(t_s, hit, cx.dt_s),
            state,
            spin,
            hit,
            tally,
            given_up,
            held,
        };
        let generation = self.state.segments.set(k, seg);
        if let Some(h) = hit {
            queue.push(Event::wall(t_s + h.at_s, k, generation));
        }
        // The free path to the segment's end bounds where it can meet another disc.
        let end_s = seg.end_s;
        let end =
            free_end.unwrap_or_else(|| cx.dynamics.free(state, end_s - t_s, body).unwrap_or(state));
        let moved = (end.pos_m - state.pos_m).length();
        let curve_m = detect::curve_m(end.vel_m_s - state.vel_m_s, end_s - t_s);
        self.detection.near[k] = Near {
            end_m: end.pos_m,
            reach_m: (d.radius_m[k] + moved + curve_m) * (1.0 + CONTACT_SLOP),
        };
        self.detection.kinked[k] = false;
        let path = PathBound {
            from_m: state.pos_m,
            to_m: end.pos_m,
            curve_m,
        };
        if self.detection.check_in_reach(k, path, d) {
            self.stats.strayed_paths += 1;
        }
    }

    /// Find the first contact of discs `i < j` after `t_min` on their current segments and
    /// queue it. Inlined where it is called: most pairs end at the cheap rejection, which is
    /// then a few instructions in the caller's loop rather than a call.
    #[inline(always)]
    fn queue_pair<D: Dynamics>(
        &self,
        (i, j): (usize, usize),
        t_min: f64,
        cx: &Ctx<'_, '_, D>,
        d: &Discs,
        queue: &mut EventQueue,
    ) {
        if self.detection.near[i].may_meet(self.detection.near[j]) {
            self.queue_contact((i, j), t_min, cx, d, queue);
        }
    }

    /// [`Stage::queue_pair`] past the cheap rejection.
    #[inline(never)]
    fn queue_contact<D: Dynamics>(
        &self,
        (i, j): (usize, usize),
        t_min: f64,
        cx: &Ctx<'_, '_, D>,
        d: &Discs,
        queue: &mut EventQueue,
    ) {
        if let Some(t_s) = self.paths(cx, d).contact_time(i, j, t_min) {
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
        let paths = self.paths(cx, d);
        let (Some(a), Some(b)) = (paths.state_at(i, t), paths.state_at(j, t)) else {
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
        let stage = (self.law, &mut *self.stats);
        let obstacle = self
            .sleep
            .wake_or_obstacle(stage, [i, j], approach, d, cx.dynamics)
            .or_else(|| [i, j].into_iter().find(|&k| self.state.segments.held(k)));
        let (si, sj) = (self.segment(i, cx), self.segment(j, cx));
        let tc = (self.law.tc, cx.dt_s);
        let (weighed, mut recent) = self.state.recent.weigh_contact([i, j], t, tc);
        let mut events = si.events().max(sj.events());
        if let Some(h) = obstacle.filter(|&h| (h == i && si.held) || (h == j && sj.held)) {
            // Struck while held: the striker's own events decide, as they would against a
            // sleeping disc, not the held disc's burst.
            let (striker, seg) = if h == i { (j, sj) } else { (i, si) };
            recent = self
                .state
                .recent
                .weigh(striker, t, tc)
                .map_or(0.0, |w| w.weight);
            events = seg.events();
        }
        let event = self
            .law
            .tc
            .event_weight(self.law.tc.elastic(events, recent));
        self.state
            .recent
            .record_contact([i, j], (weighed, event), obstacle);
        let e = self.law.restitution_after(events, recent);
        let rebound = (e * approach).max(self.rest_speed_at([(i, a.pos_m), (j, b.pos_m)], cx, d));
        let settled = obstacle
            .filter(|&h| self.law.settles() && self.sleep.asleep_now(h, d))
            .map(|h| if h == i { (j, b, sj) } else { (i, a, si) })
            .filter(|&(s, state, seg)| self.settles((s, state, seg.spin_at(t)), n, cx, d))
            .map(|(s, _, _)| s);
        let contact = Impact {
            discs: [(i, a), (j, b)],
            normal: n,
            speeds_m_s: (approach, rebound),
            obstacle,
            spins: [si.spin_at(t), sj.spin_at(t)],
            friction: self.law.friction,
        };
        let outcome = impulses::impact(contact, d);
        // (A disc that settled does not rebound, elastic or at the rest speed.)
        let rebounds = settled.is_none();
        self.stats.tc_elastic_contacts += u64::from(rebounds && e > self.law.restitution);
        self.stats.rest_speed_contacts += u64::from(rebounds && rebound > e * approach);
        self.stats.sleeper_contacts += u64::from(obstacle.is_some());
        self.stats.settled_contacts += u64::from(settled.is_some());
        if obstacle.is_none() {
            // (A sleeping obstacle takes its impulse as a wall does.)
            self.stats.momentum_change_kg_m_s += outcome.momentum_kg_m_s;
        }
        res.loss_j += outcome.loss_j;
        res.loss_j += self.cut_after_contact(outcome, (t, obstacle, settled), cx, d, queue);
        self.state.events_log.push(Contact {
            i,
            j,
            normal: n,
            at: t / cx.dt_s,
        });
        true
    }

    /// Both discs of a contact at `t_s` (but a sleeping or held `obstacle`) go on from their
    /// states `after` it on new segments, and so does every disc the contact woke, at rest
    /// where it slept. A disc whose contact this is its hold rule's last event of the step
    /// ([`crate::contact::law::ContactLaw::hold_after`]), or the disc `settled` on the
    /// obstacle ([`Stage::settles`]), is held at rest there instead; returns the kinetic
    /// energy the held discs had, which goes into E_diss.
    fn cut_after_contact<D: Dynamics>(
        &mut self,
        outcome: impulses::Impacted,
        (t, obstacle, settled): (f64, Option<usize>, Option<usize>),
        cx: &Ctx<'_, '_, D>,
        d: &Discs,
        queue: &mut EventQueue,
    ) -> f64 {
        let mut held_j = 0.0;
        for ((k, mut state), mut spin) in outcome.after.into_iter().zip(outcome.spins_after) {
            if obstacle == Some(k) {
                continue;
            }
            let seg = self.segment(k, cx);
            let tally = Tally {
                contacts: seg.tally.contacts + 1,
                ..seg.tally
            };
            let held = self.hold((k, &tally, settled == Some(k)), (&mut state, &mut spin), d);
            held_j += held.unwrap_or(0.0);
            let from = SegmentStart {
                t_s: t,
                state,
                spin,
                hit: None,
                tally,
                held: held.is_some(),
            };
            self.set_segment(k, from, cx, d, queue);
        }
        for w in self.sleep.woken_network.clone() {
            // Woken at rest where it sleeps, to move on under the force from now on.
            let from = SegmentStart {
                t_s: t,
                state: start_state(cx.start, w),
                spin: cx.start.spin_of(w),
                hit: None,
                tally: Tally {
                    woken: true,
                    ..Tally::default()
                },
                held: false,
            };
            self.set_segment(w, from, cx, d, queue);
        }
        held_j
    }

    /// Disc `k` leaving an event in `state` and `spin`, with `tally` its events in the step
    /// so far: held at rest when this is its hold rule's last event of the step
    /// ([`crate::contact::law::ContactLaw::hold_after`]), or when it `settled`, its velocity
    /// and angular velocity set to zero. Returns the kinetic energy it had, translational and
    /// rotational, when held.
    fn hold(
        &self,
        (k, tally, settled): (usize, &Tally, bool),
        (state, spin): (&mut DiscState, &mut Spin),
        d: &Discs,
    ) -> Option<f64> {
        let busy = self
            .law
            .hold_after()
            .is_some_and(|hold_after| tally.contacts + tally.bounces >= hold_after);
        if !busy && !settled {
            return None;
        }
        let body = d.body(k);
        let kinetic = kinetic_j(body.mass_kg, state.vel_m_s)
            + rotational_j(body.mass_kg, body.radius_m, spin.angular_velocity_rad_s);
        state.vel_m_s = DVec2::ZERO;
        spin.angular_velocity_rad_s = 0.0;
        Some(kinetic)
    }

    /// Whether disc `s`, in `state` and `spin` as it strikes a sleeping disc along the unit
    /// normal `n`, settles there ([`crate::contact::law::ContactLaw::settle`]): it slides and
    /// turns no faster than the sleep speed, so that all it has is its bounce, and the walls
    /// and sleeping discs hold it up where it struck. Its bounces on a support at rest, each
    /// e times the last, would then end in a finite time with it at rest there, having lost
    /// exactly the kinetic energy it struck with; the settle is that series in one event.
    /// (It is struck no faster than the wake speed, or its obstacle would have woken.)
    fn settles<D: Dynamics>(
        &mut self,
        (s, state, spin): (usize, DiscState, Spin),
        n: DVec2,
        cx: &Ctx<'_, '_, D>,
        d: &Discs,
    ) -> bool {
        let v_sleep = self.law.sleep_speed_m_s;
        let v = state.vel_m_s;
        let sliding = v - v.dot(n) * n;
        sliding.length() <= v_sleep
            && (spin.angular_velocity_rad_s * d.radius_m[s]).abs() <= v_sleep
            && self
                .sleep
                .rests_on_sleepers((s, state.pos_m), self.law, d, cx.dynamics)
    }

    /// The rest speed of a contact of these discs at these positions, under the central pull
    /// there ([`ContactLaw::rest_speed_under_pull`]).
    fn rest_speed_at<D: Dynamics>(
        &self,
        discs: [(usize, DVec2); 2],
        cx: &Ctx<'_, '_, D>,
        d: &Discs,
    ) -> f64 {
        let pull = |(k, pos_m): (usize, DVec2)| cx.dynamics.pull_m_s2(pos_m, d.body(k));
        self.law
            .rest_speed_under_pull(|| pull(discs[0]).max(pull(discs[1])), cx.dt_s)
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
        let seg = self.segment(k, cx);
        let Some(hit) = seg.hit else {
            return false;
        };
        let body = d.body(k);
        let weighed = self.state.recent.weigh(k, t_s, (self.law.tc, cx.dt_s));
        let recent = weighed.map_or(0.0, |w| w.weight);
        let e = self.law.restitution_after(seg.events(), recent);
        let mut spin = seg.spin_at(t_s);
        let (vel_m_s, spin_loss_j) = cx.dynamics.bounce(
            &hit,
            body,
            self.law.rebound_with(e),
            &mut spin.angular_velocity_rad_s,
        );
        if hit.at_s == 0.0 && vel_m_s == hit.contact.vel_m_s {
            // No progress possible (resting exactly on a wall, no rest speed): finish the step
            // with the walls' own fallback.
            self.state.segments.give_up(k, cx.dt_s);
            return false;
        }
        if let Some(w) = weighed {
            let event = self
                .law
                .tc
                .event_weight(self.law.tc.elastic(seg.events(), recent));
            self.state.recent.record(k, w, event);
        }
        self.stats.wall_bounces += 1;
        let bounce_loss_j =
            kinetic_loss_j(body.mass_kg, hit.contact.vel_m_s, vel_m_s) + spin_loss_j;
        let mut state = DiscState {
            vel_m_s,
            ..hit.contact
        };
        let mut tally = Tally {
            bounces: seg.tally.bounces + 1,
            bounce_loss_j: seg.tally.bounce_loss_j + bounce_loss_j,
            tc_bounce: seg.tally.tc_bounce || e != self.law.restitution,
            ..seg.tally
        };
        // (A disc held at a bounce books what it had with its bounces' losses.)
        let held = self.hold((k, &tally, false), (&mut state, &mut spin), d);
        tally.bounce_loss_j += held.unwrap_or(0.0);
        let from = SegmentStart {
            t_s,
            state,
            spin,
            hit: None,
            tally,
            held: held.is_some(),
        };
        self.set_segment(k, from, cx, d, queue);
        true
    }
}
