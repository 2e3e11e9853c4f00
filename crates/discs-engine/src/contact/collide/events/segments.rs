//! Each disc's free segments through the current step, and what its events have done so far.

use crate::contact::collide::dynamics::WallHit;
use crate::dynamics::integrators::DiscState;
use crate::dynamics::store::Spin;

/// A free segment of one disc's path through the current step. What a contact time reads of
/// it (its start, its state then, its end, whether it gave up and whether it is held) comes
/// first and fills one cache line, on which a segment starts.
#[derive(Clone, Copy, Debug, serde::Serialize, serde::Deserialize)]
#[repr(C, align(64))]
pub(super) struct Segment {
    /// When it starts, seconds into the step.
    pub(super) t_s: f64,
    /// The state then.
    pub(super) state: DiscState,
    /// When it ends, seconds into the step: at its wall contact, or at the end of the step.
    pub(super) end_s: f64,
    /// Past [`crate::contact::collide::settings::ContactSettings::max_events_per_disc_step`] (or resting exactly on a wall): the rest of the step
    /// is taken with the walls' own bounces, and no longer tested for contacts.
    pub(super) given_up: bool,
    /// Held at rest for the rest of the step, where it stands from `t_s`
    /// ([`crate::contact::law::TcRule::Held`]): its state does not change, and the
    /// others strike it as an obstacle.
    pub(super) held: bool,
    /// The disc's spin then (zero while no disc turns).
    pub(super) spin: Spin,
    /// Its first wall contact before the end of the step, if any (an event).
    pub(super) hit: Option<WallHit>,
    /// What this disc's events have done so far in the step.
    pub(super) tally: Tally,
}

/// Where a new segment of a disc starts: its time in the step, its state, its wall contact
/// when already known, and its tally so far.
#[derive(Clone, Copy, Debug)]
pub(super) struct SegmentStart {
    pub(super) t_s: f64,
    pub(super) state: DiscState,
    pub(super) spin: Spin,
    pub(super) hit: Option<WallHit>,
    pub(super) tally: Tally,
    /// Whether the disc is held at rest from `t_s` ([`Segment::held`]); its state is at rest.
    pub(super) held: bool,
}

/// What one disc's events have done within the step, carried from segment to segment.
#[derive(Clone, Copy, Debug, Default, serde::Serialize, serde::Deserialize)]
pub(super) struct Tally {
    /// Wall bounces this disc has had as events in this step.
    pub(super) bounces: u32,
    /// Contacts with other discs it has had in this step.
    pub(super) contacts: u32,
    /// Kinetic energy its bounces as events have taken, joules.
    pub(super) bounce_loss_j: f64,
    /// Whether it is followed from the start of the step ([`super::Stage::follow`]), its
    /// integrate stage's wall bounces replaced by events.
    pub(super) followed: bool,
    /// Whether it was asleep at the start of the step and woken at rest by a blow to a
    /// disc in contact with it: its path from then on replaces the integrate stage's, which
    /// left it where it slept.
    pub(super) woken: bool,
    /// Whether the TC rule gave one of its bounces as events a restitution other than the
    /// law's, which the integrate stage's own bounce has: its path then is not the
    /// integrate stage's even without a contact, and the step ends it on its own. Not in a
    /// checkpoint, which is taken between steps, when no tally is live.
    #[serde(skip)]
    pub(super) tc_bounce: bool,
}

/// Each disc's cut segment in the current step. The pair tests ask for a disc's segment
/// several times per candidate pair, and the event loop checks the generations of both discs
/// of every event it pops, most of them stale. So a disc's generation is a 4-byte slot of its
/// own (0 while it is not cut), which at N = 10⁵ keeps those checks in a 400 kB table, and its
/// segment is stored at its own index: a large world keeps its discs in the grid's cell order
/// ([`crate::pipeline::world::REORDER_EVERY`]), so the segments of neighbours lie near each
/// other in memory.
#[derive(Clone, Debug, Default, serde::Serialize, serde::Deserialize)]
pub(crate) struct Segments {
    /// Per disc: its segment's generation, bumped each time the segment is cut, so that
    /// queued events that predate it are dropped; 0 while it is not cut in the current step.
    pub(super) generation: Vec<u32>,
    /// The discs cut in the current step, in the order they were first cut.
    pub(super) cut: Vec<u32>,
    /// Per disc: its segment, valid only while the disc is cut.
    pub(super) by_disc: Vec<Segment>,
}

impl Segments {
    /// Disc `k`'s segment, if it has been cut in the current step.
    #[inline]
    pub(super) fn get(&self, k: usize) -> Option<&Segment> {
        self.is_cut(k).then(|| &self.by_disc[k])
    }

    /// Disc `k`'s segment, if it has been cut in the current step, gives up on events for
    /// the rest of a step of `dt_s` (resting exactly on a wall, with no progress possible):
    /// no wall contact ahead, an end at the step's, and a new generation, so that the events
    /// queued on it are dropped.
    pub(super) fn give_up(&mut self, k: usize, dt_s: f64) {
        if !self.is_cut(k) {
            return;
        }
        let seg = &mut self.by_disc[k];
        seg.given_up = true;
        seg.hit = None;
        seg.end_s = Segment::ends_at(seg.t_s, None, dt_s);
        self.bump(k);
    }

    /// Whether disc `k` has been cut in the current step.
    #[inline]
    pub(super) fn is_cut(&self, k: usize) -> bool {
        self.generation[k] != 0
    }

    /// Whether disc `k` is held at rest for the rest of the step ([`Segment::held`]).
    #[inline]
    pub(super) fn held(&self, k: usize) -> bool {
        self.get(k).is_some_and(|seg| seg.held)
    }

    /// The generation of disc `k`'s segment: 0 while it is not cut.
    #[inline]
    pub(super) fn generation(&self, k: usize) -> u32 {
        self.generation[k]
    }

    /// Make `seg` disc `k`'s segment; returns its generation.
    pub(super) fn set(&mut self, k: usize, seg: Segment) -> u32 {
        if !self.is_cut(k) {
            self.cut.push(k as u32);
        }
        self.by_disc[k] = seg;
        self.bump(k)
    }

    /// A new generation for disc `k`'s segment, so that the events queued on it are dropped;
    /// returns it.
    fn bump(&mut self, k: usize) -> u32 {
        self.generation[k] += 1;
        self.generation[k]
    }

    /// Uncut every disc cut in the last step, for a step of `n` discs.
    pub(super) fn reset(&mut self, n: usize) {
        crate::dynamics::store::unmark(&mut self.generation, &mut self.cut, 0, n);
        self.by_disc.resize(n, Segment::UNSET);
    }

    /// How many discs have been cut in the current step.
    pub(super) fn len(&self) -> usize {
        self.cut.len()
    }

    /// The `s`-th disc cut in the current step, in the order they were first cut, and its
    /// segment.
    pub(super) fn nth(&self, s: usize) -> (usize, &Segment) {
        let k = self.cut[s] as usize;
        (k, &self.by_disc[k])
    }
}

impl Segment {
    /// What an uncut disc's place holds: never read ([`Segments::get`] reads a disc's
    /// segment only once it is cut).
    const UNSET: Segment = Segment {
        t_s: 0.0,
        end_s: 0.0,
        state: DiscState {
            pos_m: glam::DVec2::ZERO,
            vel_m_s: glam::DVec2::ZERO,
            dissipated_j: 0.0,
        },
        spin: Spin {
            angle_rad: 0.0,
            angular_velocity_rad_s: 0.0,
        },
        hit: None,
        tally: Tally {
            bounces: 0,
            contacts: 0,
            bounce_loss_j: 0.0,
            followed: false,
            woken: false,
            tc_bounce: false,
        },
        given_up: false,
        held: false,
    };

    /// Contacts and wall bounces of this disc so far in the step.
    pub(super) fn events(&self) -> u32 {
        self.tally.contacts + self.tally.bounces
    }

    /// The disc's spin `t_s` seconds into the step, on this segment.
    pub(super) fn spin_at(&self, t_s: f64) -> Spin {
        self.spin.turned(t_s - self.t_s)
    }

    /// When a segment from `t_s` with this wall contact ends in a step of `dt_s`: at its
    /// wall contact, or at the end of the step.
    pub(super) fn ends_at(t_s: f64, hit: Option<WallHit>, dt_s: f64) -> f64 {
        hit.map_or(dt_s, |h| t_s + h.at_s)
    }
}
