//! The event loop's queue: a step's contacts and wall bounces, popped earliest first in
//! exactly [`Event`]'s order, as a bounded priority queue (Paul, J. Comput. Phys. 221:615,
//! 2007; DynamO's `BoundedPQ`). Every event of a step falls in [0, dt], so the step is cut
//! into buckets of equal length: only the current bucket is a heap, and a later bucket is a
//! plain list until its turn comes. A collapsing pile queues about eight events for each one
//! it resolves, most of them left stale by an earlier contact of one of their discs; in one
//! heap of the whole step each of them cost a sift through a heap too large for the cache.
//!
//! The order is the one heap's: an event's bucket never decreases with its time (in
//! `f64::total_cmp`'s order, which [`Event`]'s order is), so every event in a later bucket
//! comes after every event in the current one, and the current heap's first is the first of
//! all.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

/// A queued event: time, the disc (or pair), and the generations of the segments it was found
/// on. Made by [`Event::wall`] or [`Event::pair`] and read by [`Event::other`]; the partner is
/// stored as a `u32` (a wall as `u32::MAX`, which sorts after every disc) so that the heap's
/// entries stay 24 bytes.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub(super) struct Event {
    pub(super) t_s: f64,
    pub(super) i: u32,
    pub(super) j: u32,
    pub(super) gen_i: u32,
    pub(super) gen_j: u32,
}

/// What disc `i` meets in an [`Event`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Other {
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
    pub(super) fn wall(t_s: f64, i: usize, gen_i: u32) -> Event {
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
    pub(super) fn pair(t_s: f64, (i, gen_i): (usize, u32), (j, gen_j): (usize, u32)) -> Event {
        Event {
            t_s,
            i: i as u32,
            j: j as u32,
            gen_i,
            gen_j,
        }
    }

    /// What disc `i` meets.
    pub(super) fn other(&self) -> Other {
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

/// Buckets of a step per disc: about a bucket for every few events resolved in a collapse.
pub(super) const DISCS_PER_BUCKET: usize = 8;

/// At most this many buckets in a step. Each push writes to the end of its bucket's list, and
/// the ends of many more lists than this are scattered over more memory than the fastest
/// caches hold: above N = 8,192 a bucket has more than 8 discs.
const MAX_BUCKETS: usize = 1 << 10;

/// The queue of one step ([`EventQueue::reset`] starts one), reused from step to step.
#[derive(Clone, Debug, Default, serde::Serialize, serde::Deserialize)]
pub(crate) struct EventQueue {
    /// Buckets per second of the step.
    per_s: f64,
    /// The current bucket's events, as a heap: every event earlier than the later buckets.
    current: BinaryHeap<Event>,
    /// The current bucket's index.
    cur: usize,
    /// Every bucket's events not yet in `current`, in no order.
    later: Vec<Vec<Event>>,
}

impl EventQueue {
    /// An empty queue for a step of `dt_s` seconds cut into `buckets` buckets (at least one),
    /// keeping the lists' room.
    pub(super) fn reset(&mut self, dt_s: f64, buckets: usize) {
        let buckets = buckets.clamp(1, MAX_BUCKETS);
        self.per_s = buckets as f64 / dt_s;
        self.current.clear();
        self.cur = 0;
        for list in &mut self.later {
            list.clear();
        }
        self.later.resize_with(buckets, Vec::new);
    }

    /// The bucket of an event at `t_s`: never before the current one, the first for a
    /// negative time and the last for one past the step or a NaN, which
    /// `f64::total_cmp` sorts the same ways.
    fn bucket(&self, t_s: f64) -> usize {
        let last = self.later.len().saturating_sub(1);
        let b = if t_s.is_nan() {
            if t_s.is_sign_negative() {
                0
            } else {
                last
            }
        } else {
            // Saturating: 0 below 0, usize::MAX for +∞.
            ((t_s * self.per_s) as usize).min(last)
        };
        b.max(self.cur)
    }

    /// Queue `ev`.
    pub(super) fn push(&mut self, ev: Event) {
        let b = self.bucket(ev.t_s);
        if b == self.cur {
            self.current.push(ev);
        } else {
            self.later[b].push(ev);
        }
    }

    /// The first event queued, by [`Event`]'s order, taken out.
    pub(super) fn pop(&mut self) -> Option<Event> {
        loop {
            if let Some(ev) = self.current.pop() {
                return Some(ev);
            }
            let next = (self.cur + 1..self.later.len()).find(|&b| !self.later[b].is_empty())?;
            self.cur = next;
            // Copied into the empty heap's room, so that each list keeps only the room its
            // own bucket needed.
            let mut events = std::mem::take(&mut self.current).into_vec();
            events.extend_from_slice(&self.later[next]);
            self.later[next].clear();
            self.current = BinaryHeap::from(events);
        }
    }
}

#[cfg(test)]
mod tests {
    //! The bucketed queue pops every event in the order one heap of the whole step pops it,
    //! with events pushed while it is popped: at and after the one just popped, and after one
    //! outside the step (before 0, past dt, ±∞, ±NaN) anywhere inside it.
    use super::{Event, EventQueue};
    use std::collections::BinaryHeap;

    #[test]
    fn the_buckets_pop_in_one_heaps_order() {
        let dt_s = 1e-3;
        let mut state = 0x2545_f491_4f6c_dd1d_u64;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        for buckets in [1, 7, 64] {
            let mut queue = EventQueue::default();
            queue.reset(dt_s, buckets);
            let mut heap = BinaryHeap::new();
            let mut pushed = 0;
            let event = |t_s: f64, r: u64| Event {
                t_s,
                i: (r % 5) as u32,
                j: if r.is_multiple_of(7) {
                    Event::WALL
                } else {
                    5 + (r % 3) as u32
                },
                gen_i: (r % 11) as u32,
                gen_j: 0,
            };
            for special in [-1.0, 2.0 * dt_s, f64::INFINITY, f64::NAN, -f64::NAN, 0.0] {
                let ev = event(special, next());
                queue.push(ev);
                heap.push(ev);
            }
            let mut now_s = 0.0;
            loop {
                let (a, b) = (queue.pop(), heap.pop());
                assert_eq!(
                    a.map(|e| (e.t_s.to_bits(), e.i, e.j)),
                    b.map(|e| (e.t_s.to_bits(), e.i, e.j)),
                    "{buckets} buckets: the queue and the heap part after {pushed} events"
                );
                let Some(ev) = a else { break };
                let in_step = ev.t_s.is_finite() && ev.t_s >= 0.0 && ev.t_s <= dt_s;
                if in_step {
                    now_s = ev.t_s;
                }
                // Each pop queues up to three events at or after it, as a contact does, and
                // sometimes one at exactly its time; one outside the step queues two back
                // anywhere inside it, before it.
                if pushed < 5_000 || !in_step {
                    let more = if in_step { next() % 4 } else { 2 };
                    for _ in 0..more {
                        let r = next();
                        let t_s = if !in_step {
                            // Anywhere in the step, even before the last event in it.
                            dt_s * (r % 1000) as f64 / 1000.0
                        } else if r.is_multiple_of(13) {
                            now_s
                        } else {
                            now_s + (dt_s - now_s) * (r % 1000) as f64 / 1000.0
                        };
                        let ev = event(t_s, next());
                        queue.push(ev);
                        heap.push(ev);
                        pushed += 1;
                    }
                }
            }
            assert!(pushed > 1_000, "only {pushed} events pushed");
        }
    }
}
