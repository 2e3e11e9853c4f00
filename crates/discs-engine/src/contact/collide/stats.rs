//! What the contact stage counts and times as it runs, which the benchmark, the recording and
//! the tests read: it changes no result.

use glam::DVec2;

/// What the contact stage has counted and timed, which the benchmark, the recording and the
/// tests read.
#[derive(Clone, Debug, Default, serde::Serialize, serde::Deserialize)]
pub struct ContactStats {
    /// Contacts resolved in the last step.
    pub contacts: usize,
    /// Contacts resolved over all steps so far.
    pub total_contacts: u64,
    /// Contacts resolved so far that the TC rule made elastic ([`crate::contact::law::TcRule`]):
    /// those the law's e < 1 would have made inelastic, and that did not settle. Where a
    /// pile's contacts come from.
    pub tc_elastic_contacts: u64,
    /// Contacts resolved so far that rebounded at the rest speed, faster than e·v_in would
    /// ([`crate::contact::law::ContactLaw::rest_speed_m_s`]), and did not settle.
    pub rest_speed_contacts: u64,
    /// Contacts resolved so far against a sleeping disc, or one held at rest
    /// ([`crate::contact::law::TcRule::Held`]), an obstacle at rest: with the wall
    /// bounces ([`ContactStats::wall_bounces`]) the events a closed form for a disc settling
    /// on a support at rest could stand for.
    pub sleeper_contacts: u64,
    /// Contacts so far in which a disc settled on a sleeping one, held at rest at the impact
    /// ([`crate::contact::law::ContactLaw::settle`]): of the
    /// [`ContactStats::sleeper_contacts`].
    pub settled_contacts: u64,
    /// Wall bounces the event stage resolved so far, as events.
    pub wall_bounces: u64,
    /// Discs pushed apart at the end of a step so far, for an overlap deeper than
    /// [`super::events::PUSH_TOLERANCE`] of a radius (their energy change is logged as a correction).
    pub overlap_pushes: u64,
    /// Pairs that ended a step overlapping by more than [`super::events::OVERLAP_TOLERANCE`] of the
    /// smaller radius, so far: zero when every contact was resolved at its moment. The next
    /// step's contact parts them, by velocity alone.
    pub overlaps_left: u64,
    /// The deepest of those overlaps, as a fraction of the smaller radius.
    pub deepest_overlap: f64,
    /// Paths set by the contact stage that left the neighbour list's reach, so far: a contact
    /// knocked a disc farther than half its skin from where the list had it, so the list could
    /// no longer vouch for that disc's pairs, and its partners along that path were found in
    /// the grid instead.
    pub strayed_paths: u64,
    /// Paths of the integrate stage that left the neighbour list's reach, so far, whose
    /// partners were found in the grid instead of building the list again
    /// ([`super::ContactSettings::stray_search_limit`]).
    pub searched_paths: u64,
    /// The change of total momentum made by the contact stage, summed over all steps, in
    /// kg·m/s: zero up to round-off, since every impulse is equal and opposite.
    pub momentum_change_kg_m_s: DVec2,
    /// The collision virial of the last force-free step's contacts whose midpoint lies in
    /// [`super::FreeStep::virial_region`], Σ (R_i + R_j)·J, in J·s ([`crate::meters::thermo`]).
    pub virial_inner_j_s: f64,
    /// Discs that fell asleep so far ([`super::sleep`]); a disc that wakes and sleeps again counts
    /// each time.
    pub fell_asleep: u64,
    /// Discs woken so far by a blow: struck above the wake speed, or in the struck disc's
    /// contact network.
    pub woken: u64,
    /// Discs woken so far because the discs they rested on woke.
    pub woken_unsupported: u64,
    /// Under forces, how many events each disc the event stage followed had in each step:
    /// the cost of a pile's collapse, disc by disc.
    pub events_per_disc_step: EventCounts,
    /// Time spent keeping the neighbour list (scans and builds) and testing pairs, so far
    /// (wall clock: not in a checkpoint).
    #[serde(skip)]
    pub broadphase: std::time::Duration,
    /// Time spent on impulses and position corrections, so far (wall clock: not in a
    /// checkpoint).
    #[serde(skip)]
    pub response: std::time::Duration,
}

/// A histogram of the events (contacts and wall bounces) the event stage followed per disc in
/// one step, over every disc-step with at least one: `counts[n]` disc-steps had n events.
/// It reads the run and changes nothing.
#[derive(Clone, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct EventCounts {
    counts: Vec<u64>,
}

impl EventCounts {
    /// Count one disc-step with `events` events (none: not counted).
    pub fn add(&mut self, events: u32) {
        if events == 0 {
            return;
        }
        let n = events as usize;
        if self.counts.len() <= n {
            self.counts.resize(n + 1, 0);
        }
        self.counts[n] += 1;
    }

    /// The disc-steps counted: those with at least one event.
    #[must_use]
    pub fn disc_steps(&self) -> u64 {
        self.counts.iter().sum()
    }

    /// The smallest event count that at least a fraction `q` in (0, 1] of the counted
    /// disc-steps does not exceed (`q` = 0.5: the median), or `None` when none was counted.
    #[must_use]
    pub fn quantile(&self, q: f64) -> Option<u32> {
        let total = self.disc_steps();
        if total == 0 {
            return None;
        }
        let want = (q * total as f64).ceil().max(1.0) as u64;
        let mut seen = 0;
        self.counts
            .iter()
            .position(|&c| {
                seen += c;
                seen >= want
            })
            .map(|n| n as u32)
    }

    /// The most events any disc had in one step, or `None` when none was counted.
    #[must_use]
    pub fn largest(&self) -> Option<u32> {
        self.counts.iter().rposition(|&c| c > 0).map(|n| n as u32)
    }
}

#[cfg(test)]
mod event_counts_tests {
    //! The histogram of events per disc-step gives the quantiles of the counts it was given.
    use super::EventCounts;

    #[test]
    fn quantiles_are_those_of_the_counted_disc_steps() {
        let mut h = EventCounts::default();
        assert_eq!(
            (h.quantile(0.5), h.largest()),
            (None, None),
            "empty: no quantile"
        );
        // 0 is not counted; 1 ×50, 2 ×40, 9 ×9, 100 ×1: 100 disc-steps.
        h.add(0);
        for (events, times) in [(1, 50), (2, 40), (9, 9), (100, 1)] {
            for _ in 0..times {
                h.add(events);
            }
        }
        let got = (
            h.disc_steps(),
            h.quantile(0.5),
            h.quantile(0.51),
            h.quantile(0.99),
            h.quantile(1.0),
            h.largest(),
        );
        assert_eq!(
            got,
            (100, Some(1), Some(2), Some(9), Some(100), Some(100)),
            "disc-steps, median, 51st, 99th, 100th percentile, largest"
        );
    }
}
