//! The TC rule's memory: how busy each disc has been lately, carried from step to step.
//!
//! Luding and McNamara's TC model (Granular Matter 1:113, 1998) makes a collision elastic
//! when the particle's previous one was less than a time t_c ago. Here a disc's *recent
//! events* are its contacts and wall bounces, each weighed e^(−age/τ) with τ =
//! [`crate::contact::law::TC_WINDOW_STEPS`] steps, and a contact is elastic once either disc's weight has
//! reached the rule's threshold ([`crate::contact::law::WINDOW_ELASTIC_AFTER_EVENTS`] by
//! default): t_c counted in events over a sliding window of time. The window slides across
//! step boundaries. Under the window rule ([`TcRule::Window`], and the default
//! [`TcRule::Held`] on it) every event counts; under [`TcRule::Lossy`] only the lossy ones,
//! so a disc struck ever more often still loses energy at about one event a step. A rule that counted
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

    /// The TC rule's reading of both discs of a contact at `t_s` into the step
    /// ([`RecentEvents::weigh`]), and the busier one's weight (0 unless the rule weighs recent
    /// events).
    pub(crate) fn weigh_contact(
        &self,
        discs: [usize; 2],
        t_s: f64,
        tc: (TcRule, f64),
    ) -> ([Option<Weighed>; 2], f64) {
        let weighed = discs.map(|k| self.weigh(k, t_s, tc));
        let weight = |w: Option<Weighed>| w.map_or(0.0, |w| w.weight);
        (weighed, weight(weighed[0]).max(weight(weighed[1])))
    }

    /// Count a contact of `discs` that weighs `event` ([`crate::contact::law::TcRule::event_weight`]),
    /// weighed as `weighed` ([`RecentEvents::weigh_contact`]), into each disc's recent events
    /// but a sleeping `obstacle`'s.
    pub(crate) fn record_contact(
        &mut self,
        discs: [usize; 2],
        (weighed, event): ([Option<Weighed>; 2], f64),
        obstacle: Option<usize>,
    ) {
        for (k, w) in discs.into_iter().zip(weighed) {
            if let (Some(w), true) = (w, obstacle != Some(k)) {
                self.record(k, w, event);
            }
        }
    }

    /// Count an event of disc `k` that weighs `event`, at the moment its recent events were
    /// `weighed`; an event that weighs nothing leaves them as they were.
    pub(crate) fn record(&mut self, k: usize, weighed: Weighed, event: f64) {
        if event == 0.0 {
            return;
        }
        self.weight[k] = weighed.weight + event;
        self.last_s[k] = weighed.now_s;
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
        let at = |now_s: f64, weight: f64| super::Weighed { now_s, weight };
        r.record(0, at(t0, r.weight(0, t0, window_s)), 1.0);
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
        r.record(0, at(now, w), 1.0);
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
