//! What the event loop keeps from step to step, and the end of its step: each disc it cut
//! taken to the end of the step on its last segment.

use super::context::{start_state, Ctx, Resolution};
use super::queue::EventQueue;
use super::segments::Segments;
use crate::contact::collide::dynamics::Dynamics;
use crate::contact::collide::recent::RecentEvents;
use crate::contact::collide::stats::EventCounts;
use crate::contact::collide::swept::Contact;
use crate::dynamics::store::Discs;

/// What the event loop keeps from step to step: the room of its per-step tables, and the TC
/// rule's memory of each disc's recent events.
#[derive(Clone, Debug, Default, serde::Serialize, serde::Deserialize)]
pub(in crate::contact::collide) struct EventState {
    /// The discs cut in the current step, and their segments (uncut as a step starts: not in
    /// a checkpoint).
    #[serde(skip)]
    pub(super) segments: Segments,
    /// The discs whose end state the current step's contact stage changed.
    changed: Vec<u32>,
    /// The contacts resolved in the current step (cleared as a step starts: not in a
    /// checkpoint).
    #[serde(skip)]
    pub(super) events_log: Vec<Contact>,
    /// The event loop's queue, kept for its room from step to step (emptied as a step
    /// starts: not in a checkpoint).
    #[serde(skip)]
    pub(super) queue: EventQueue,
    /// What the TC rule remembers of each disc's recent events, from step to step
    /// ([`crate::contact::collide::recent`]).
    pub(in crate::contact::collide) recent: RecentEvents,
}

impl EventState {
    /// The discs whose end state the last step's event loop changed.
    pub(in crate::contact::collide) fn cut_discs(&self) -> &[u32] {
        &self.changed
    }

    /// Clear the per-step tables, for a step of `n` discs.
    pub(super) fn reset(&mut self, n: usize) {
        self.segments.reset(n);
        self.events_log.clear();
    }

    /// The end state of every disc cut in the step that had a contact: its last segment taken
    /// to the end of the step, and its bounces' losses counted, in place of the integrate
    /// stage's (taken back for a followed disc). A disc followed for its wall bounces that met
    /// no other disc keeps the integrate stage's end state, carry and losses, exactly as if
    /// no pair had asked for a closer look (which pairs ask depends on how the neighbour list
    /// was kept), unless the TC rule made one of those bounces other than the integrate
    /// stage's ([`super::segments::Tally::tc_bounce`]): its contacts were tested against its
    /// own path, so it ends the step there.
    pub(super) fn finish_segments<D: Dynamics>(
        &mut self,
        cx: &Ctx<'_, '_, D>,
        d: &mut Discs,
        res: &mut Resolution,
        counts: &mut EventCounts,
    ) {
        self.changed.clear();
        for idx in 0..self.segments.len() {
            let (k, &seg) = self.segments.nth(idx);
            counts.add(seg.events());
            if seg.tally.contacts == 0 && !seg.tally.woken && !seg.held && !seg.tally.tc_bounce {
                continue;
            }
            let body = d.body(k);
            let mut loss_j = seg.tally.bounce_loss_j;
            let turns = d.turns();
            if seg.tally.followed {
                let start = start_state(cx.start, k);
                let mut spin = cx.start.spin_of(k);
                loss_j -= cx
                    .dynamics
                    .advance(start, turns.then_some(&mut spin), cx.dt_s, body)
                    .map_or(0.0, |(_, l)| l);
            }
            let h_s = cx.dt_s - seg.t_s;
            let mut spin = seg.spin;
            let end = if seg.held {
                // Held at rest: it ends the step where it stands.
                Some(seg.state)
            } else if seg.given_up || seg.hit.is_some() {
                // Left with a bounce still ahead (the event limit) or given up: the walls'
                // own located bounces take it to the end.
                cx.dynamics
                    .advance(seg.state, turns.then_some(&mut spin), h_s, body)
                    .map(|(s, loss)| {
                        loss_j += loss;
                        s
                    })
            } else {
                spin = spin.turned(h_s);
                cx.dynamics.free(seg.state, h_s, body)
            };
            res.loss_j += loss_j;
            if let Some(end) = end {
                d.pos_m[k] = end.pos_m;
                d.vel_m_s[k] = end.vel_m_s;
                d.dissipated_j[k] = end.dissipated_j;
                if turns {
                    d.spin[k] = spin;
                }
            }
            self.changed.push(k as u32);
        }
    }
}
