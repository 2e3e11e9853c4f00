//! The contact law, one for walls and discs alike and decided once: what a disc–disc contact
//! or a wall bounce keeps of the normal speed (restitution e and the rest speed), its
//! friction ([`crate::contact::friction`]), the TC rule that makes a busy disc's contacts
//! elastic, and when discs fall asleep and wake.
//! [`crate::pipeline::world::World::law`] holds it; the walls' bounces, the contact stage's
//! impulses and its sleep pass all read it there.

use crate::contact::friction::Friction;

/// The rest speed is this many times g·dt under gravity with e < 1 (see [`crate::contact::collide`]).
pub const REST_SPEED_PER_G_DT: f64 = 4.0;

/// The threshold of [`TcRule::Lossy`] (`lossy` by name, the default rule before the hold):
/// a disc whose recent lossy events weigh this many has its further contacts and bounces made
/// elastic, so that it keeps losing energy at about one event a step however often it is
/// struck.
pub const ELASTIC_AFTER_EVENTS: u32 = 2;

/// The TC rules' window τ, in steps ([`TcRule::Held`], [`TcRule::Lossy`] and
/// [`TcRule::Window`]). A window of one step keeps more of the collapse's bursts; with
/// [`WAKE_PER_SLEEP`] this one keeps the settled pile within the fidelity bounds of
/// `discs bench --fidelity` (docs/physics.md).
pub const TC_WINDOW_STEPS: f64 = 2.0;

/// The threshold of the window rule ([`TcRule::Window`], `window` by name, and the default
/// [`TcRule::Held`] on it): a disc whose recent events, lossy or elastic, weigh this many
/// turns elastic, at about 3 events a step. Chosen with `discs bench --pile` and
/// `discs bench --fidelity` (docs/physics.md).
pub const WINDOW_ELASTIC_AFTER_EVENTS: u32 = 6;

/// The default rule's hold ([`TcRule::Held`]): a disc's events in one step after which it is
/// held at rest for the rest of the step, the bound "Piles at every size" sets on the 99th
/// percentile of events per disc-step. Chosen with `discs bench --pile` and
/// `discs bench --fidelity` (docs/physics.md).
pub const HOLD_AFTER_EVENTS: u32 = 16;

/// The events per step of the rule the sliding window replaced ([`TcRule::PerStep`]), kept
/// so that `discs bench --model per-step` measures the model before it.
pub const PER_STEP_ELASTIC_AFTER_EVENTS: u32 = 8;

/// The TC rule against inelastic collapse (Luding and McNamara's TC model): which contacts
/// and wall bounces are made elastic because their discs have been busy. A cluster pressed
/// into a wall or the floor with e < 1 would otherwise take ever more impulses at one
/// instant, each returning only the rest speed; elastic, the push passes through it as
/// through Newton's cradle. The elastic contacts lose nothing, so the ledger stays exact.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum TcRule {
    /// No contact is made elastic.
    Off,
    /// A disc's contacts and bounces after `events` events within the current step are
    /// elastic; the count starts again each step. The rule before [`TcRule::Window`]: a disc
    /// caught in a collapse takes its full share of inelastic events again every step.
    PerStep {
        /// Events per step before the rule applies.
        events: u32,
    },
    /// A disc's contacts and bounces are elastic once its recent events, each weighed
    /// e^(−age/τ), weigh at least `events` ([`crate::contact::collide::recent`]); for a contact, the
    /// busier disc decides. The window slides across steps. Alone, a disc of a deep pile,
    /// struck ever more often, turns all its contacts elastic and rattles on until its
    /// neighbours sleep; the default holds such a disc ([`TcRule::Held`]).
    Window {
        /// The weight at which the rule applies.
        events: u32,
        /// τ, in steps (> 0).
        window_steps: f64,
    },
    /// [`TcRule::Window`] with the events the rule made elastic weighing less: each lossy
    /// contact or bounce counts 1 into a disc's recent events, each elastic one
    /// `elastic_weight`. At 0 only the lossy events count, so that a disc caught in a dense
    /// pile keeps losing energy at about `events` / `window_steps` events a step however
    /// often it is struck, where the window turns all of a busy disc's contacts elastic.
    /// At weight 1 it is [`TcRule::Window`]. `lossy` by name, with [`ELASTIC_AFTER_EVENTS`],
    /// [`TC_WINDOW_STEPS`] and weight 0: the default before the hold.
    Lossy {
        /// The weight at which the rule applies.
        events: u32,
        /// τ, in steps (> 0).
        window_steps: f64,
        /// What an elastic event weighs, in [0, 1).
        elastic_weight: f64,
    },
    /// A weighed rule ([`TcRule::Lossy`], or at `elastic_weight` 1 [`TcRule::Window`]) with
    /// DynamO's remedy for a burst ("the particle will just keep having an event, we sleep it
    /// instead"): a disc whose contact or wall bounce is its `hold_after`-th event of the
    /// step is held at rest where that event leaves it for the rest of the step, its kinetic
    /// energy booked into E_diss, and struck by the others as a sleeping disc is, an
    /// obstacle of infinite mass. It moves on from rest at the next step. No disc then has
    /// more than `hold_after` events in a step. The weighed rule's name followed by
    /// `+hold:H`. The default is the window rule with [`WINDOW_ELASTIC_AFTER_EVENTS`],
    /// [`TC_WINDOW_STEPS`] and [`HOLD_AFTER_EVENTS`], `window+hold:16`.
    Held {
        /// The weight at which the TC rule applies.
        events: u32,
        /// τ, in steps (> 0).
        window_steps: f64,
        /// What an elastic event weighs, in [0, 1]: 1 holds on the window rule.
        elastic_weight: f64,
        /// The events in a step after which a disc is held, ≥ 1.
        hold_after: u32,
    },
}

impl Default for TcRule {
    /// [`TcRule::Held`] on the window rule: [`WINDOW_ELASTIC_AFTER_EVENTS`],
    /// [`TC_WINDOW_STEPS`], every event weighing 1, and [`HOLD_AFTER_EVENTS`].
    fn default() -> Self {
        TcRule::ALL[0].1
    }
}

impl TcRule {
    /// Every rule, by the name `discs bench --model` takes; the first is the default.
    pub const ALL: [(&'static str, TcRule); 5] = [
        (
            "window+hold:16",
            TcRule::Held {
                events: WINDOW_ELASTIC_AFTER_EVENTS,
                window_steps: TC_WINDOW_STEPS,
                elastic_weight: 1.0,
                hold_after: HOLD_AFTER_EVENTS,
            },
        ),
        (
            "lossy",
            TcRule::Lossy {
                events: ELASTIC_AFTER_EVENTS,
                window_steps: TC_WINDOW_STEPS,
                elastic_weight: 0.0,
            },
        ),
        (
            "window",
            TcRule::Window {
                events: WINDOW_ELASTIC_AFTER_EVENTS,
                window_steps: TC_WINDOW_STEPS,
            },
        ),
        (
            "per-step",
            TcRule::PerStep {
                events: PER_STEP_ELASTIC_AFTER_EVENTS,
            },
        ),
        ("off", TcRule::Off),
    ];

    /// The rule's name: its name in [`TcRule::ALL`], or for other parameters
    /// `lossy:EVENTS:STEPS[:ELASTIC_WEIGHT]`, `window:EVENTS:STEPS` or `per-step:EVENTS`, as
    /// [`TcRule::named`] reads them; a lossy or window rule with a hold ends in `+hold:H`.
    #[must_use]
    pub fn name(&self) -> String {
        if let Some((name, _)) = TcRule::ALL.iter().find(|(_, r)| r == self) {
            return (*name).to_owned();
        }
        match *self {
            TcRule::Held {
                events,
                window_steps,
                elastic_weight,
                hold_after,
            } => {
                let weighed = if elastic_weight == 1.0 {
                    TcRule::Window {
                        events,
                        window_steps,
                    }
                } else {
                    TcRule::Lossy {
                        events,
                        window_steps,
                        elastic_weight,
                    }
                };
                format!("{}+hold:{hold_after}", weighed.name())
            }
            TcRule::Window {
                events,
                window_steps,
            } => format!("window:{events}:{window_steps}"),
            TcRule::Lossy {
                events,
                window_steps,
                elastic_weight: 0.0,
            } => format!("lossy:{events}:{window_steps}"),
            TcRule::Lossy {
                events,
                window_steps,
                elastic_weight,
            } => format!("lossy:{events}:{window_steps}:{elastic_weight}"),
            TcRule::PerStep { events } => format!("per-step:{events}"),
            TcRule::Off => "off".to_owned(),
        }
    }

    /// The rule named `name`: a name in [`TcRule::ALL`], or `window:EVENTS:STEPS` or
    /// `lossy:EVENTS:STEPS[:ELASTIC_WEIGHT]` (a whole threshold ≥ 1, a window > 0 steps and a
    /// weight in [0, 1), 0 by default) or `per-step:EVENTS` (≥ 1) for other parameters; a
    /// lossy or window rule's name followed by `+hold:H` (H ≥ 1) is [`TcRule::Held`].
    #[must_use]
    pub fn named(name: &str) -> Option<TcRule> {
        if let Some((weighed, hold)) = name.split_once("+hold:") {
            let hold_after = hold.parse().ok().filter(|&n: &u32| n >= 1)?;
            let (events, window_steps, elastic_weight) = match TcRule::named(weighed)? {
                TcRule::Lossy {
                    events,
                    window_steps,
                    elastic_weight,
                } => (events, window_steps, elastic_weight),
                TcRule::Window {
                    events,
                    window_steps,
                } => (events, window_steps, 1.0),
                TcRule::Held { .. } | TcRule::PerStep { .. } | TcRule::Off => return None,
            };
            return Some(TcRule::Held {
                events,
                window_steps,
                elastic_weight,
                hold_after,
            });
        }
        if let Some(&(_, r)) = TcRule::ALL.iter().find(|(n, _)| *n == name) {
            return Some(r);
        }
        let mut parts = name.split(':');
        let threshold = |events: &str| events.parse().ok().filter(|&n: &u32| n >= 1);
        let window = |steps: &str| {
            steps
                .parse()
                .ok()
                .filter(|&w: &f64| w > 0.0 && w.is_finite())
        };
        let rule = match (parts.next(), parts.next(), parts.next()) {
            (Some("window"), Some(events), Some(steps)) => TcRule::Window {
                events: threshold(events)?,
                window_steps: window(steps)?,
            },
            (Some("lossy"), Some(events), Some(steps)) => TcRule::Lossy {
                events: threshold(events)?,
                window_steps: window(steps)?,
                elastic_weight: match parts.next() {
                    None => 0.0,
                    Some(w) => w.parse().ok().filter(|w: &f64| (0.0..1.0).contains(w))?,
                },
            },
            (Some("per-step"), Some(events), None) => TcRule::PerStep {
                events: events.parse().ok().filter(|&n: &u32| n >= 1)?,
            },
            _ => return None,
        };
        parts.next().is_none().then_some(rule)
    }

    /// Whether a contact or bounce is elastic for a disc that has had `events_in_step`
    /// events so far in the step and whose recent events weigh `recent` (0 unless the rule
    /// weighs recent events; [`TcRule::window_s`]).
    #[must_use]
    pub fn elastic(&self, events_in_step: u32, recent: f64) -> bool {
        match *self {
            TcRule::Off => false,
            TcRule::PerStep { events } => events_in_step >= events,
            TcRule::Window { events, .. }
            | TcRule::Lossy { events, .. }
            | TcRule::Held { events, .. } => recent >= f64::from(events),
        }
    }

    /// What a disc's event weighs in its recent events, when the rule made it `elastic`
    /// ([`TcRule::elastic`]): 1, but an elastic one's `elastic_weight` under
    /// [`TcRule::Lossy`] (and no event is weighed under [`TcRule::Off`] and
    /// [`TcRule::PerStep`]).
    #[must_use]
    pub fn event_weight(&self, elastic: bool) -> f64 {
        match *self {
            TcRule::Lossy { elastic_weight, .. } | TcRule::Held { elastic_weight, .. }
                if elastic =>
            {
                elastic_weight
            }
            TcRule::Lossy { .. }
            | TcRule::Held { .. }
            | TcRule::Window { .. }
            | TcRule::Off
            | TcRule::PerStep { .. } => 1.0,
        }
    }

    /// The window τ in seconds for steps of `dt_s`, when the rule weighs recent events.
    #[must_use]
    pub fn window_s(&self, dt_s: f64) -> Option<f64> {
        match *self {
            TcRule::Window { window_steps, .. }
            | TcRule::Lossy { window_steps, .. }
            | TcRule::Held { window_steps, .. } => Some(window_steps * dt_s),
            TcRule::Off | TcRule::PerStep { .. } => None,
        }
    }

    /// The events in a step after which a disc is held at rest for the rest of the step
    /// ([`TcRule::Held`]); `None` under every other rule.
    #[must_use]
    pub fn hold_after(&self) -> Option<u32> {
        match *self {
            TcRule::Held { hold_after, .. } => Some(hold_after),
            TcRule::Off | TcRule::PerStep { .. } | TcRule::Window { .. } | TcRule::Lossy { .. } => {
                None
            }
        }
    }
}

/// The wake speed is this many times the sleep speed: a disc hopping on a sleeping one at
/// the rest speed leaves it asleep, a blow about a metre a second fast (under gravity at the
/// default dt) wakes it. A settling pile whose sleepers the falling discs' blows keep waking
/// pays for every one of them again: 8 costs the 2,000- and 10⁴-disc
/// e = 0.5 piles about 17% and 10% more contacts (`discs bench --pile --model
/// window,window+wake:8`); 32 packs the 10⁴-disc pile past the fidelity bounds
/// (docs/physics.md).
pub const WAKE_PER_SLEEP: f64 = 24.0;

/// The wake speed, in sleep speeds, of the model that "Piles at every size" was measured
/// against ([`CollapseModel::FILED`]).
pub const FILED_WAKE_PER_SLEEP: f64 = 8.0;

/// A model of the inelastic collapse, as `discs bench --pile` and `--fidelity` compare them:
/// the TC rule, whether a disc settles on sleeping discs, and the wake speed in sleep speeds.
/// [`CollapseModel::apply`] gives a law its model; a scene's law has
/// [`CollapseModel::default`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CollapseModel {
    /// The TC rule.
    pub tc: TcRule,
    /// Whether a disc settles on the sleeping discs it strikes ([`ContactLaw::settle`]).
    pub settle: bool,
    /// The wake speed over the sleep speed, > 0.
    pub wake_per_sleep: f64,
}

impl Default for CollapseModel {
    /// The default [`TcRule`], settling on, and [`WAKE_PER_SLEEP`].
    fn default() -> Self {
        CollapseModel {
            tc: TcRule::default(),
            settle: true,
            wake_per_sleep: WAKE_PER_SLEEP,
        }
    }
}

impl CollapseModel {
    /// The model the collapse's fidelity bounds are held to: the TC rule per step
    /// ([`TcRule::PerStep`] at [`PER_STEP_ELASTIC_AFTER_EVENTS`]) with
    /// [`FILED_WAKE_PER_SLEEP`], `per-step+wake:8` by name.
    pub const FILED: CollapseModel = CollapseModel {
        tc: TcRule::PerStep {
            events: PER_STEP_ELASTIC_AFTER_EVENTS,
        },
        settle: false,
        wake_per_sleep: FILED_WAKE_PER_SLEEP,
    };

    /// The model's name: its TC rule's ([`TcRule::name`]), then `+settle` when discs settle
    /// on sleeping ones, then `+wake:W` unless the wake speed is [`WAKE_PER_SLEEP`] sleep
    /// speeds.
    #[must_use]
    pub fn name(&self) -> String {
        let settle = if self.settle { "+settle" } else { "" };
        if self.wake_per_sleep == WAKE_PER_SLEEP {
            format!("{}{settle}", self.tc.name())
        } else {
            format!("{}{settle}+wake:{}", self.tc.name(), self.wake_per_sleep)
        }
    }

    /// The model named `name`: a TC rule's name ([`TcRule::named`]), optionally followed by
    /// `+settle` (settling on; off without it) and then by `+wake:W` with W > 0 sleep speeds
    /// ([`WAKE_PER_SLEEP`] without it).
    #[must_use]
    pub fn named(name: &str) -> Option<CollapseModel> {
        let (rest, wake) = match name.split_once("+wake:") {
            Some((rest, wake)) => (
                rest,
                wake.parse()
                    .ok()
                    .filter(|&w: &f64| w > 0.0 && w.is_finite())?,
            ),
            None => (name, WAKE_PER_SLEEP),
        };
        let (tc, settle) = match rest.strip_suffix("+settle") {
            Some(tc) => (tc, true),
            None => (rest, false),
        };
        Some(CollapseModel {
            tc: TcRule::named(tc)?,
            settle,
            wake_per_sleep: wake,
        })
    }

    /// Give `law` this model: its TC rule, its settling, and its wake speed this model's
    /// factor times its sleep speed.
    pub fn apply(&self, law: &mut ContactLaw) {
        law.tc = self.tc;
        law.settle = self.settle;
        law.wake_speed_m_s = self.wake_per_sleep * law.sleep_speed_m_s;
    }
}

/// The contact law of a world ([`crate::pipeline::world::World::law`]): every rule that decides
/// a contact's or a wall bounce's outcome reads it here, [`ContactLaw::restitution_after`] for
/// the rebound and [`ContactLaw::sleeps`] for whether discs may fall asleep.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ContactLaw {
    /// Restitution e of disc–disc contacts and wall bounces, in [0, 1]: the fraction of the
    /// normal speed kept. Default 1 (elastic); CLI `--restitution`.
    pub restitution: f64,
    /// Rest speed v_rest in m/s, ≥ 0: no contact or exact wall bounce rebounds slower than
    /// v_rest, so a disc settling on a support keeps hopping instead of coming to an exact,
    /// degenerate rest (see [`crate::contact::collide`]); the kinetic energy this changes, gain
    /// or loss, is counted in E_diss. Default 0 (off); scenes set [`REST_SPEED_PER_G_DT`]·a·dt
    /// under a force with e < 1.
    pub rest_speed_m_s: f64,
    /// The TC rule against inelastic collapse. Default [`TcRule::Lossy`] with
    /// [`ELASTIC_AFTER_EVENTS`] and [`TC_WINDOW_STEPS`].
    pub tc: TcRule,
    /// Sleep speed v_sleep in m/s, ≥ 0: with e < 1, a supported disc whose mean speed over a
    /// whole step is below it falls asleep ([`crate::contact::collide::sleep`]). Default 0,
    /// which turns sleeping off; scenes set the rest speed unless `--sleep-speed` says
    /// otherwise ([`ContactLaw::with_sleep`]).
    pub sleep_speed_m_s: f64,
    /// Wake speed in m/s: a sleeping disc struck faster than this along the contact normal
    /// wakes. Default 0; [`ContactLaw::with_sleep`] sets [`WAKE_PER_SLEEP`] times the sleep
    /// speed.
    pub wake_speed_m_s: f64,
    /// Whether a disc settles on the sleeping discs it strikes, where discs sleep
    /// ([`ContactLaw::settles`]): struck no faster than the wake speed, barely moving along
    /// it, and resting there on walls and sleeping discs, the striker comes to rest at the
    /// impact. A disc bouncing on a support at rest with e < 1 would come to rest on it
    /// after a series of ever smaller bounces, losing exactly the kinetic energy it struck
    /// with; the settle is that series in one event, and books that energy into E_diss.
    /// Default true.
    pub settle: bool,
    /// The tangential part of every contact and wall bounce: Coulomb's μ and the tangential
    /// restitution β₀ ([`crate::contact::friction`]). Default smooth.
    pub friction: Friction,
}

impl Default for ContactLaw {
    fn default() -> Self {
        ContactLaw {
            restitution: 1.0,
            rest_speed_m_s: 0.0,
            tc: TcRule::default(),
            sleep_speed_m_s: 0.0,
            wake_speed_m_s: 0.0,
            settle: true,
            friction: Friction::SMOOTH,
        }
    }
}

impl ContactLaw {
    /// The defaults with restitution `e`.
    #[must_use]
    pub fn with_restitution(restitution: f64) -> Self {
        ContactLaw {
            restitution,
            ..ContactLaw::default()
        }
    }

    /// This law with the rest speed `rest_speed_m_s`.
    #[must_use]
    pub fn with_rest_speed(self, rest_speed_m_s: f64) -> Self {
        ContactLaw {
            rest_speed_m_s,
            ..self
        }
    }

    /// This law with sleeping at `sleep_speed_m_s` (0: off), as scenes set it: the wake speed
    /// [`WAKE_PER_SLEEP`] times it.
    #[must_use]
    pub fn with_sleep(self, sleep_speed_m_s: f64) -> Self {
        ContactLaw {
            sleep_speed_m_s,
            wake_speed_m_s: WAKE_PER_SLEEP * sleep_speed_m_s,
            ..self
        }
    }

    /// Whether discs may fall asleep: a sleep speed above zero and e < 1.
    #[must_use]
    pub fn sleeps(&self) -> bool {
        self.sleep_speed_m_s > 0.0 && self.restitution < 1.0
    }

    /// Whether a disc that strikes a sleeping disc may settle on it ([`ContactLaw::settle`]):
    /// settling on, where discs sleep ([`ContactLaw::sleeps`]) under a force (a rest speed).
    #[must_use]
    pub fn settles(&self) -> bool {
        self.settle && self.sleeps() && self.rest_speed_m_s > 0.0
    }

    /// The events in a step after which a disc is held at rest for the rest of it: its TC
    /// rule's hold ([`TcRule::hold_after`]), where the rules against inelastic collapse
    /// apply, e < 1 with a rest speed (a pile under a force). `None` elsewhere, so that an
    /// elastic run, or one with no force, is never held.
    #[must_use]
    pub fn hold_after(&self) -> Option<u32> {
        (self.restitution < 1.0 && self.rest_speed_m_s > 0.0)
            .then(|| self.tc.hold_after())
            .flatten()
    }

    /// The restitution of a contact or a wall bounce whose (busier) disc has had
    /// `events_in_step` events in the step and has recent events weighing `recent`: 1 under
    /// the TC rule, e otherwise.
    #[must_use]
    pub fn restitution_after(&self, events_in_step: u32, recent: f64) -> f64 {
        if self.tc.elastic(events_in_step, recent) {
            1.0
        } else {
            self.restitution
        }
    }

    /// What a wall bounce keeps under this law: its restitution and rest speed.
    #[must_use]
    pub fn rebound(&self) -> Rebound {
        self.rebound_with(self.restitution)
    }

    /// What a wall bounce that the TC rule has given restitution `restitution`
    /// ([`ContactLaw::restitution_after`]) keeps: that e and this law's rest speed.
    #[must_use]
    pub fn rebound_with(&self, restitution: f64) -> Rebound {
        Rebound {
            restitution,
            rest_speed_m_s: self.rest_speed_m_s,
            friction: self.friction,
        }
    }

    /// The rest speed of a contact pressed together by a central pull of `pull_m_s2` (read
    /// only when the rest speed is on): [`ContactLaw::rest_speed_m_s`], raised where the
    /// pull is stronger than the scene's characteristic one (near the centre) to
    /// [`REST_SPEED_PER_G_DT`]·|a|·dt. 0 when the rest speed is off.
    #[must_use]
    pub fn rest_speed_under_pull(&self, pull_m_s2: impl Fn() -> f64, dt_s: f64) -> f64 {
        if self.rest_speed_m_s == 0.0 {
            return 0.0;
        }
        self.rest_speed_m_s
            .max(REST_SPEED_PER_G_DT * pull_m_s2() * dt_s)
    }
}

/// What one wall bounce keeps of the normal speed: each reversed component leaves at e·|v|, or
/// at the rest speed if that is faster ([`ContactLaw::rebound`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rebound {
    /// Restitution e in [0, 1].
    pub restitution: f64,
    /// Rest speed in m/s, ≥ 0 (0: off).
    pub rest_speed_m_s: f64,
    /// The bounce's tangential part.
    pub friction: Friction,
}

#[cfg(test)]
mod tests {
    //! The law decides once: the TC rule's elastic contacts and bounces get e = 1 and the
    //! others the law's e, a bounce keeps the law's rest speed, and only an inelastic law with
    //! a sleep speed sleeps.
    use super::*;

    #[test]
    fn the_tc_rule_makes_busy_contacts_and_bounces_elastic_and_no_others() {
        let law = ContactLaw::with_restitution(0.5).with_rest_speed(0.04);
        let busy = f64::from(WINDOW_ELASTIC_AFTER_EVENTS);
        assert_eq!(law.restitution_after(0, busy), 1.0, "a busy disc's contact");
        assert_eq!(
            law.restitution_after(0, busy - 0.5),
            0.5,
            "a quiet disc's contact"
        );
        let bounce = law.rebound_with(law.restitution_after(0, busy));
        assert_eq!(
            (bounce.restitution, bounce.rest_speed_m_s),
            (1.0, 0.04),
            "a busy disc's bounce: elastic, with the law's rest speed"
        );
        assert_eq!(law.rebound(), law.rebound_with(0.5), "the law's own bounce");
        let off = ContactLaw {
            tc: TcRule::Off,
            ..law
        };
        assert_eq!(off.restitution_after(1000, 1e9), 0.5, "no TC rule");
    }

    #[test]
    fn a_collapse_model_is_named_by_its_tc_rule_its_settling_and_a_wake_speed_apart_from_todays() {
        let filed = CollapseModel::named("per-step+wake:8").expect("a model");
        assert_eq!(filed, CollapseModel::FILED, "the filed model by name");
        assert_eq!(CollapseModel::FILED.name(), "per-step+wake:8");
        assert_eq!(
            CollapseModel::named("window+hold:16+settle"),
            Some(CollapseModel::default())
        );
        assert_eq!(
            CollapseModel::named("window:6:2+hold:16+settle"),
            Some(CollapseModel::default()),
            "today's rule by its parameters"
        );
        assert_eq!(CollapseModel::default().name(), "window+hold:16+settle");
        let unsettled = CollapseModel::named("window+hold:16").expect("a model");
        assert_eq!(
            unsettled,
            CollapseModel {
                settle: false,
                ..CollapseModel::default()
            },
            "no settling without +settle"
        );
        assert_eq!(unsettled.name(), "window+hold:16");
        assert_eq!(
            CollapseModel::named("per-step+settle+wake:8").map(|m| m.name()),
            Some("per-step+settle+wake:8".to_owned()),
            "settling before the wake speed"
        );
        for bad in [
            "window+settle+settle",
            "window+wake:8+settle",
            "window+wake:0",
            "window+wake:-1",
            "window+wake:",
            "nope+wake:8",
            "window+wake:inf",
        ] {
            assert_eq!(CollapseModel::named(bad), None, "{bad}");
        }
        let mut law = ContactLaw::with_restitution(0.5).with_sleep(0.04);
        filed.apply(&mut law);
        assert_eq!(
            (law.tc, law.settle, law.wake_speed_m_s),
            (filed.tc, false, 8.0 * 0.04),
            "the filed model applied"
        );
    }

    #[test]
    fn the_lossy_rule_weighs_elastic_events_at_its_own_weight_and_names_round_trip() {
        let lossy = TcRule::named("lossy:6:2").expect("a rule");
        assert_eq!(
            lossy,
            TcRule::Lossy {
                events: 6,
                window_steps: 2.0,
                elastic_weight: 0.0
            }
        );
        let mixed = TcRule::named("lossy:6:2:0.5").expect("a rule");
        for rule in [
            lossy,
            mixed,
            TcRule::default(),
            TcRule::ALL[1].1,
            TcRule::Off,
        ] {
            assert_eq!(TcRule::named(&rule.name()), Some(rule), "{}", rule.name());
        }
        assert_eq!(
            (lossy.event_weight(true), lossy.event_weight(false)),
            (0.0, 1.0),
            "lossy: only the lossy events count"
        );
        assert_eq!(mixed.event_weight(true), 0.5, "an elastic event at half");
        let window = TcRule::named("window").expect("the rule before");
        assert_eq!(
            (window.event_weight(true), window.event_weight(false)),
            (1.0, 1.0),
            "the window counts every event"
        );
        assert_eq!(lossy.window_s(1e-3), Some(2e-3));
        let held = TcRule::named("lossy:6:2+hold:16").expect("a rule");
        assert_eq!(
            (held.hold_after(), lossy.hold_after(), window.hold_after()),
            (Some(16), None, None),
            "only the hold rule holds"
        );
        let window_held = TcRule::named("window+hold:16").expect("a rule");
        assert_eq!(
            (
                window_held.elastic(0, 6.0),
                window_held.elastic(0, 5.9),
                window_held.event_weight(true),
                window_held.event_weight(false),
                window_held.window_s(1e-3),
            ),
            (true, false, 1.0, 1.0, Some(2e-3)),
            "the window's hold is the window's TC rule, every event weighing 1"
        );
        assert_eq!(
            (
                held.window_s(1e-3),
                held.elastic(0, 6.0),
                held.event_weight(true)
            ),
            (Some(2e-3), true, 0.0),
            "the hold rule is its lossy rule's TC rule"
        );
        for rule in [
            held,
            window_held,
            TcRule::named("lossy+hold:8").expect("a rule"),
            TcRule::named("window:4:1+hold:8").expect("a rule"),
        ] {
            assert_eq!(TcRule::named(&rule.name()), Some(rule), "{}", rule.name());
        }
        assert_eq!(
            CollapseModel::named("lossy+hold:16+wake:8").map(|m| m.name()),
            Some("lossy+hold:16+wake:8".to_owned())
        );
        assert!(lossy.elastic(0, 6.0) && !lossy.elastic(0, 5.9));
        for bad in [
            "lossy:6",
            "lossy:0:2",
            "lossy:6:0",
            "lossy:6:2:1",
            "lossy:6:2:-0.1",
            "lossy:6:2:0.5:1",
            "lossy+hold:0",
            "lossy+hold:",
            "per-step+hold:16",
            "off+hold:16",
            "lossy+hold:16+hold:16",
        ] {
            assert_eq!(TcRule::named(bad), None, "{bad}");
        }
    }

    #[test]
    fn only_an_inelastic_law_with_a_rest_speed_holds() {
        let pile = ContactLaw::with_restitution(0.5).with_rest_speed(0.04);
        assert_eq!(
            pile.hold_after(),
            Some(HOLD_AFTER_EVENTS),
            "an e = 0.5 pile"
        );
        assert_eq!(
            ContactLaw::with_restitution(1.0)
                .with_rest_speed(0.04)
                .hold_after(),
            None,
            "e = 1"
        );
        assert_eq!(
            ContactLaw::with_restitution(0.5).hold_after(),
            None,
            "no rest speed: no force"
        );
        let lossy = ContactLaw {
            tc: TcRule::named("lossy").expect("a rule"),
            ..pile
        };
        assert_eq!(lossy.hold_after(), None, "a rule without a hold");
    }

    #[test]
    fn only_an_inelastic_law_with_a_sleep_speed_sleeps() {
        let v = 0.04;
        let law = ContactLaw::with_restitution(0.5).with_sleep(v);
        assert!(law.sleeps(), "e = 0.5 with a sleep speed");
        assert_eq!(law.wake_speed_m_s, WAKE_PER_SLEEP * v, "the wake speed");
        assert!(
            !ContactLaw::with_restitution(1.0).with_sleep(v).sleeps(),
            "e = 1"
        );
        assert!(
            !ContactLaw::with_restitution(0.5).sleeps(),
            "no sleep speed"
        );
    }
}
