//! The TC rule's memory: how busy each disc has been lately, carried from step to step.
//!
//! Luding and McNamara's TC model (Granular Matter 1:113, 1998) makes a collision elastic
//! when the particle's previous one was less than a time t_c ago. Here a disc's *recent
//! events* are its contacts and wall bounces, each weighed e^(−age/τ) with τ =
//! [`crate::contact::law::TC_WINDOW_STEPS`] steps, and a contact is elastic once either disc's weight has
//! reached [`crate::contact::law::ELASTIC_AFTER_EVENTS`] ([`TcRule::Window`]): t_c counted in
//! events over a sliding window of time. The window slides across step boundaries. A rule that counted
//! events per step and forgot them at each step's start let a disc caught in a collapse take
//! its full share of inelastic events again every step, and the collapse of an e = 0.5 pile
//! cost up to hundreds of events per disc in a step.

use crate::contact::law::TcRule;

/// A disc's recent events as the TC rule weighs them: when, and how much.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Weighed {
    /// The moment, on the stage's clock.
    pub(crate) now_s: f64,
    /// Their weight then.
    pub(crate) weight: f64,
}

/// Per disc, the weight of its recent events and the time of its last one; and the stage's
/// clock, so that an age can be told across steps.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub(crate) struct RecentEvents {
    /// Per disc: its events' weight just after its last event.
    weight: Vec<f64>,
    /// Per disc: the time of its last event, in seconds since the stage's first step began
    /// (−∞ before its first).
    last_s: Vec<f64>,
    /// The start of the current step, in seconds since the stage's first step began: the sum
    /// of the steps' lengths so far.
    step_start_s: f64,
}

impl RecentEvents {
    /// Make room for `n` discs, before a step; a new disc has had no event.
    pub(crate) fn begin_step(&mut self, n: usize) {
        self.weight.resize(n, 0.0);
        self.last_s.resize(n, f64::NEG_INFINITY);
    }

    /// The end of a step of `dt_s` seconds.
    pub(crate) fn end_step(&mut self, dt_s: f64) {
        self.step_start_s += dt_s;
    }

    /// The time `t_s` seconds into the current step, on the stage's clock.
    pub(crate) fn now_s(&self, t_s: f64) -> f64 {
        self.step_start_s + t_s
    }

    /// Disc `k`'s recent events at `now_s` (on the stage's clock), each weighed
    /// e^(−age/`window_s`).
    pub(crate) fn weight(&self, k: usize, now_s: f64, window_s: f64) -> f64 {
        let age_s = now_s - self.last_s[k];
        if age_s == f64::INFINITY {
            return 0.0;
        }
        self.weight[k] * (-age_s / window_s).exp()
    }

    /// The TC rule's reading of disc `k`'s recent events at `t_s` into the step, under the
    /// rule `tc` with steps of `dt_s`: when they are weighed and their weight; `None` unless
    /// the rule weighs recent events.
    pub(crate) fn weigh(&self, k: usize, t_s: f64, (tc, dt_s): (TcRule, f64)) -> Option<Weighed> {
        let window_s = tc.window_s(dt_s)?;
        let now_s = self.now_s(t_s);
        Some(Weighed {
            now_s,
            weight: self.weight(k, now_s, window_s),
        })
    }

    /// The weight of the busier disc's recent events in the contact of `discs` at `t_s` into
    /// the step, and this contact counted into each disc's that is not a sleeping
    /// `obstacle`; 0, with nothing counted, unless the rule weighs recent events.
    pub(crate) fn weigh_contact(
        &mut self,
        discs: [usize; 2],
        t_s: f64,
        obstacle: Option<usize>,
        tc: (TcRule, f64),
    ) -> f64 {
        let weighed = discs.map(|k| self.weigh(k, t_s, tc));
        for (k, w) in discs.into_iter().zip(weighed) {
            if let (Some(w), true) = (w, obstacle != Some(k)) {
                self.record(k, w.now_s, w.weight);
            }
        }
        let weight = |w: Option<Weighed>| w.map_or(0.0, |w| w.weight);
        weight(weighed[0]).max(weight(weighed[1]))
    }

    /// Count an event of disc `k` at `now_s`, whose recent events weighed `weight` just
    /// before it.
    pub(crate) fn record(&mut self, k: usize, now_s: f64, weight: f64) {
        self.weight[k] = weight + 1.0;
        self.last_s[k] = now_s;
    }

    /// Follow a renumbering of the discs: disc `order[k]` is now disc k.
    pub(crate) fn renumber(&mut self, order: &[u32]) {
        if self.weight.len() == order.len() {
            self.weight = order.iter().map(|&old| self.weight[old as usize]).collect();
            self.last_s = order.iter().map(|&old| self.last_s[old as usize]).collect();
        }
    }

    /// Bytes held.
    pub(crate) fn bytes(&self) -> usize {
        8 * (self.weight.capacity() + self.last_s.capacity())
    }
}

#[cfg(test)]
mod tests {
    //! A disc's recent events decay as e^(−age/τ), across step boundaries, and a renumbering
    //! carries them with the disc.
    use super::RecentEvents;

    /// Round-off allowed on a weight.
    const WEIGHT_TOLERANCE: f64 = 1e-12;

    #[test]
    fn recent_events_decay_with_their_age_across_steps() {
        let (dt_s, window_s) = (1e-3, 2e-3);
        let mut r = RecentEvents::default();
        r.begin_step(2);
        assert_eq!(r.weight(0, r.now_s(0.0), window_s), 0.0, "no event yet");
        let t0 = r.now_s(0.5 * dt_s);
        r.record(0, t0, r.weight(0, t0, window_s));
        r.end_step(dt_s);
        r.begin_step(2);
        // One event 1.5 ms ago: weight e^(−0.75).
        let now = r.now_s(dt_s);
        let w = r.weight(0, now, window_s);
        let want = (-0.75_f64).exp();
        assert!(
            (w - want).abs() <= WEIGHT_TOLERANCE,
            "weight {w} after 1.5 ms, want {want}"
        );
        r.record(0, now, w);
        let w2 = r.weight(0, now, window_s);
        assert!(
            (w2 - (want + 1.0)).abs() <= WEIGHT_TOLERANCE,
            "two events weigh {w2}, want {}",
            want + 1.0
        );
        r.renumber(&[1, 0]);
        assert_eq!(r.weight(0, now, window_s), 0.0, "disc 1 is now disc 0");
        assert!(
            (r.weight(1, now, window_s) - w2).abs() <= WEIGHT_TOLERANCE,
            "the busy disc carried its weight to its new index"
        );
    }
}
