//! The collapse of an inelastic pile costs a few events per disc: over the whole 10 s of a
//! 600-disc `collisions` pile at e = 0.5, the 99th percentile of the events (contacts and
//! wall bounces) a disc has in one step is at most 16, the bound "Piles at every size" sets,
//! with the ledger exact. The guard: the TC rule that counted events per step and forgot them
//! at each step's start, the rule before the sliding window, brings the per-step bursts back
//! and misses that bound.
//!
//! Where those events come from is counted too: in the collapse most contacts are the two
//! rules' against inelastic collapse, the TC rule's elastic ones and those that rebound at
//! the rest speed; with the TC rule off none is elastic, and an elastic pile has neither. And
//! most are between awake discs: the events in which a disc strikes a support at rest (a
//! sleeping disc or a wall), the only ones a closed form for a disc settling on its support
//! could stand for, are a small share of them.
//!
//! The default model's hold (`window+hold:16`, DynamO's "we sleep it instead") caps the cost
//! of a burst: under it no disc has more than 16 events in a step, the ledger stays exact
//! (each held disc's kinetic energy is booked into E_diss) and the pile still settles, and a
//! hold on another TC rule (`lossy+hold:16`) does the same. The guard: the same TC rule
//! without the hold lets some disc of the same pile have more.
//!
//! And the run estimate knows what a collapse costs and when: at N = 2,000 its contacts per
//! disc are the pile's, and the share of them it puts before each moment of the run is the
//! share the pile has resolved by then, within a few percent. A pile whose contacts the
//! estimate spread evenly over the fall time would miss it by almost half of them.

use discs::bench::{measure_pile, PileRow};
use discs::law::{CollapseModel, TcRule, HOLD_AFTER_EVENTS};
use discs::scenes::collapse::{self, COLLAPSE_ROWS};
use discs::simulate::{Frame, Observer};

/// Discs in the pile.
const N: usize = 600;
/// Its restitution.
const E: f64 = 0.5;
/// The 99th percentile of events per disc and step may be at most this.
const P99_EVENTS: u32 = 16;
/// In the e = 0.5 collapse, the TC rule's elastic contacts and those at the rest speed make
/// at least this share of all contacts together, with the rule on or off.
const RULES_SHARE: f64 = 0.75;
/// The ledger's bound.
const DRIFT_TOL: f64 = 1e-9;
/// In the e = 0.5 collapse, contacts against a sleeping disc and wall bounces make at most
/// this share of its events.
const SUPPORT_SHARE: f64 = 0.2;

#[test]
fn the_collapse_costs_a_few_events_per_disc_and_step() {
    let r = measure_pile(N, E, CollapseModel::default()).expect("the pile runs");
    let [median, p99, largest] = r.events_per_disc_step;
    assert!(
        p99 <= P99_EVENTS,
        "events per disc-step: median {median}, 99th percentile {p99} (bound ≤ {P99_EVENTS}), largest {largest}"
    );
    assert_ledger_exact(&r);
}

/// The pile's ledger: its drift within [`DRIFT_TOL`], and no push.
fn assert_ledger_exact(r: &PileRow) {
    assert!(
        r.final_drift.abs() <= DRIFT_TOL && r.correction == 0.0,
        "under {}: drift {:e} (bound {DRIFT_TOL:e}), pushes {:e}",
        r.model.name(),
        r.final_drift,
        r.correction
    );
}

/// The default model's events per disc-step, after which it holds a disc.
const HOLD_AFTER: u32 = HOLD_AFTER_EVENTS;
/// A settled pile has at least this share of its discs asleep at the end of its 10 s.
const SETTLED_ASLEEP: f64 = 0.99;

/// The default model's TC rule with its hold, and the lossy rule with the same hold.
fn held_models() -> [CollapseModel; 2] {
    [
        CollapseModel::default(),
        CollapseModel::named(&format!("lossy+hold:{HOLD_AFTER}")).expect("a model"),
    ]
}

#[test]
fn a_held_disc_has_no_more_events_in_its_step_and_the_ledger_stays_exact() {
    for model in held_models() {
        assert_eq!(model.tc.hold_after(), Some(HOLD_AFTER), "{}", model.name());
        let r = measure_pile(N, E, model).expect("the pile runs");
        let [median, p99, largest] = r.events_per_disc_step;
        assert!(
            largest <= HOLD_AFTER,
            "under {} a disc had {largest} events in one step (median {median}, 99th percentile {p99})",
            model.name()
        );
        assert_ledger_exact(&r);
        assert!(
            r.asleep >= SETTLED_ASLEEP,
            "under {} {:.4} of the discs sleep at the end (at least {SETTLED_ASLEEP})",
            model.name(),
            r.asleep
        );
    }
}

#[test]
fn without_the_hold_some_disc_has_more_events_in_a_step() {
    for name in ["window", "lossy"] {
        let model = CollapseModel::named(name).expect("a model");
        let r = measure_pile(N, E, model).expect("the pile runs");
        let [median, p99, largest] = r.events_per_disc_step;
        assert!(
            largest > HOLD_AFTER,
            "under {name}, with no hold, the most events a disc had in one step is {largest} (median {median}, 99th percentile {p99}), within {HOLD_AFTER}: the test above would not catch a hold that does nothing"
        );
    }
}

#[test]
fn the_per_step_tc_rule_brings_the_bursts_back() {
    let per_step = CollapseModel {
        tc: TcRule::named("per-step").expect("the rule before the window"),
        ..CollapseModel::default()
    };
    let r = measure_pile(N, E, per_step).expect("the pile runs");
    let [median, p99, largest] = r.events_per_disc_step;
    assert!(
        p99 > P99_EVENTS,
        "with the per-step TC rule the 99th percentile of events per disc-step is {p99} (median {median}, largest {largest}), within the goal {P99_EVENTS}: the test above would not catch it"
    );
}

#[test]
fn the_collapses_contacts_are_mostly_the_rules_against_inelastic_collapse() {
    let on = measure_pile(N, E, CollapseModel::default()).expect("the pile runs");
    let (tc, rest) = (on.tc_elastic_share, on.rest_speed_share);
    assert!(
        tc > 0.0 && tc + rest >= RULES_SHARE,
        "TC rule on: {:.1}% of contacts elastic by the rule, {:.1}% at the rest speed (together at least {:.0}%)",
        100.0 * tc,
        100.0 * rest,
        100.0 * RULES_SHARE
    );
    let no_tc = CollapseModel {
        tc: TcRule::Off,
        ..CollapseModel::default()
    };
    let off = measure_pile(N, E, no_tc).expect("the pile runs");
    assert!(
        off.tc_elastic_share == 0.0 && off.rest_speed_share >= RULES_SHARE,
        "TC rule off: {:.1}% elastic by the rule (must be none), {:.1}% at the rest speed",
        100.0 * off.tc_elastic_share,
        100.0 * off.rest_speed_share
    );
    let elastic = measure_pile(N, 1.0, CollapseModel::default()).expect("the pile runs");
    assert!(
        elastic.tc_elastic_share == 0.0 && elastic.rest_speed_share == 0.0,
        "e = 1: {:.1}% elastic by the rule, {:.1}% at the rest speed (both must be none)",
        100.0 * elastic.tc_elastic_share,
        100.0 * elastic.rest_speed_share
    );
}

#[test]
fn the_collapses_events_are_mostly_between_awake_discs() {
    let r = measure_pile(N, E, CollapseModel::default()).expect("the pile runs");
    let against_sleepers = r.sleeper_share * r.contacts_per_step;
    let events = r.contacts_per_step + r.wall_bounces_per_step;
    let support = (against_sleepers + r.wall_bounces_per_step) / events;
    assert!(
        r.sleeper_share > 0.0 && r.wall_bounces_per_step > 0.0 && support <= SUPPORT_SHARE,
        "{:.1}% of the events strike a support at rest ({:.2} contacts against sleepers and {:.2} wall bounces of {:.2} events per step; at most {:.0}%)",
        100.0 * support,
        against_sleepers,
        r.wall_bounces_per_step,
        events,
        100.0 * SUPPORT_SHARE
    );
}

/// The pile whose collapse the estimate is held to: a size it has a row for.
const ESTIMATE_N: usize = 2000;
/// The estimate's contacts per disc against the pile's.
const ESTIMATE_CONTACTS_TOLERANCE: f64 = 0.02;
/// The estimate's share of the collapse resolved by a moment against the pile's.
const ESTIMATE_SHARE_TOLERANCE: f64 = 0.05;
/// The moments checked: every this many steps of the run.
const ESTIMATE_EVERY_STEPS: u64 = 10;

/// The contacts a run has resolved by each of its frames: (simulated seconds, contacts).
struct ContactsByTime(Vec<(f64, u64)>);

impl Observer for ContactsByTime {
    fn frame(&mut self, f: &Frame<'_>) -> anyhow::Result<()> {
        let contacts = f
            .world
            .collisions
            .as_ref()
            .map_or(0, |c| c.stats.total_contacts);
        self.0
            .push((f.world.steps_taken as f64 * f.world.dt_s, contacts));
        Ok(())
    }
}

/// The e = 0.5 `collisions` pile of `n` discs run through its whole 10 s, with its contacts
/// counted every [`ESTIMATE_EVERY_STEPS`] steps.
fn pile_contacts_by_time(n: usize) -> (discs::scenes::Scene, ContactsByTime) {
    let entry = discs::scenes::find("collisions").expect("collisions is in the table");
    let mut p = (entry.defaults)();
    p.n_discs = n;
    p.restitution = E;
    p.log_every = Some(ESTIMATE_EVERY_STEPS);
    let mut scene = entry.build(p).expect("the pile builds");
    let mut seen = ContactsByTime(Vec::new());
    scene.simulate(&mut seen).expect("the pile runs");
    (scene, seen)
}

#[test]
fn the_run_estimate_puts_the_collapses_contacts_where_the_pile_has_them() {
    let (scene, seen) = pile_contacts_by_time(ESTIMATE_N);
    let world = &scene.runs[0].world;
    let n = ESTIMATE_N as f64;
    let fall_s = collapse::fall_s(world);
    assert!(
        (fall_s / collapse::MEASURED_FALL_S - 1.0).abs() < 1e-6,
        "the default box falls in {fall_s} s, the rows' in {} s",
        collapse::MEASURED_FALL_S
    );
    assert!(
        COLLAPSE_ROWS.iter().any(|r| r.n == n),
        "the estimate has no row for N = {n}"
    );
    let total = seen.0.last().expect("frames").1 as f64;
    let off = collapse::contacts_per_disc(n) / (total / n) - 1.0;
    assert!(
        off.abs() <= ESTIMATE_CONTACTS_TOLERANCE,
        "the estimate counts {:.0} contacts per disc, the pile takes {:.0} ({:+.1}%, bound ±{}%)",
        collapse::contacts_per_disc(n),
        total / n,
        100.0 * off,
        100.0 * ESTIMATE_CONTACTS_TOLERANCE
    );
    // The moment where the estimate's share of the collapse is furthest from the pile's.
    let (worst_s, estimated, resolved) = seen
        .0
        .iter()
        .map(|&(t_s, c)| (t_s, collapse::share_by(n, t_s / fall_s), c as f64 / total))
        .fold((0.0, 0.0, 0.0_f64), |w, x| {
            if (x.1 - x.2).abs() > (w.1 - w.2).abs() {
                x
            } else {
                w
            }
        });
    assert!(
        (estimated - resolved).abs() <= ESTIMATE_SHARE_TOLERANCE,
        "by {worst_s:.2} s the estimate puts {:.1}% of the collapse, the pile has resolved {:.1}% (bound ±{:.0} points)",
        100.0 * estimated,
        100.0 * resolved,
        100.0 * ESTIMATE_SHARE_TOLERANCE
    );
}

/// The sizes of the estimate's rows ([`COLLAPSE_ROWS`]).
const ROW_SIZES: [usize; 4] = [1000, 2000, 10_000, 100_000];

/// Prints the estimate's rows as the pile gives them today: at each of [`ROW_SIZES`], the
/// e = 0.5 `collisions` pile's contacts per disc over its whole 10 s and the simulated time by
/// which each share of [`collapse::SHARES`] of them is resolved (99.9% for the last),
/// read every 10 steps. Not a check: the measurement behind [`COLLAPSE_ROWS`], whose seconds
/// per contact come from `discs bench --pile`'s table. Run it with
/// `cargo test --release -p discs --test it -- --ignored --nocapture collapse_rows_as_measured`.
#[test]
#[ignore = "a measurement of several minutes, not a check"]
fn collapse_rows_as_measured() {
    for n in ROW_SIZES {
        let (_, seen) = pile_contacts_by_time(n);
        let total = seen.0.last().expect("frames").1 as f64;
        let times: Vec<String> = collapse::SHARES
            .iter()
            .map(|&share| {
                let share = share.min(0.999);
                let t_s = seen
                    .0
                    .iter()
                    .find(|&&(_, c)| share > 0.0 && c as f64 >= share * total)
                    .map_or(0.0, |&(t_s, _)| t_s);
                format!("{t_s:.2}")
            })
            .collect();
        println!(
            "row({n:e}, {:.1}, _, [{}]),",
            total / n as f64,
            times.join(", ")
        );
    }
}
