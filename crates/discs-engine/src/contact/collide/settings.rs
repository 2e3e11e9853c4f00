//! The contact stage's settings, in one place, each documented with its default (as rapier's
//! `IntegrationParameters`): the contact law (restitution, rest speed, the TC rule), the sleep
//! rule, and the limits on the stage's work.

/// The rest speed is this many times g·dt under gravity with e < 1 (see [`crate::contact::collide`]).
pub const REST_SPEED_PER_G_DT: f64 = 4.0;

/// Pairs within this fraction of R₁ + R₂ of touching count as in contact.
pub const CONTACT_SLOP: f64 = 1e-9;

/// The neighbour list's skin is at least this many times the largest radius R_max. A wider
/// skin lists more pairs and is rebuilt less often. Tuned with `discs bench` on `gas`: 1, 2
/// and 3 gave 1.7, 2.4 and 4.0 steps per build and 0.9, 1.4 and 2.4 listed pairs per disc at
/// N = 10⁵, and 3 was fastest.
pub const SKIN_PER_RADIUS: f64 = 3.0;
/// …and at least this many times the largest displacement in the step that builds it, so
/// the list is good for that step (a disc may stray skin/2 from where it was listed). Must be
/// more than 2. Larger values keep the list longer when discs move more than R_max per step,
/// but list many more pairs (13 per disc at 6, against 3 at 2.5, for `gas` at N = 10⁶).
pub const SKIN_PER_MOVE: f64 = 2.5;
/// Under forces each disc has its own skin: at least [`SKIN_PER_RADIUS`]·R_max, and this many
/// times its own displacement in the step that builds the list, so a fast disc keeps its
/// pairs for about half this many steps while the slow ones keep the common skin. With one
/// skin for all, a settled pile's few fastest discs (a 10⁴-disc pile has discs at 30 m/s,
/// a radius per step) had the list rebuilt every step. Tuned on `discs bench`'s pile rows.
pub const SKIN_PER_OWN_MOVE: f64 = 8.0;

/// Events (contacts and wall bounces) followed per disc in one step, at most, by default
/// ([`crate::contact::collide::ContactSettings::max_events_per_disc_step`]; [`crate::contact::collide::sleep::MAX_EVENTS_WHEN_SLEEPING`]
/// for a pile that sleeps). Past it the disc
/// finishes the step on its own free path, with the walls' own located bounces
/// ([`crate::contact::walls::Walls::advance`]), and its remaining contacts in the step are left: a pair
/// that ends the step overlapping is parted by its contact at the start of the next one, by
/// velocity alone. This bounds the cost of a jammed crystal, where one contact after another
/// falls at the same instant (sequential impulses through a stack converge slowly).
pub const MAX_EVENTS_PER_DISC_STEP: u32 = 64;

/// An overlap deeper than this fraction of the smaller radius at the end of a step is counted
/// ([`crate::contact::collide::ContactStats::overlaps_left`]) and left to the next step's contact to part, by velocity.
pub const OVERLAP_TOLERANCE: f64 = 1e-9;

/// An overlap deeper than this fraction of the smaller radius at the end of a step would be
/// visible, and is pushed apart; the potential energy the push changes is logged as a
/// correction ([`crate::contact::collide::Resolution::correction_j`]), never as dissipation.
pub const PUSH_TOLERANCE: f64 = 1e-2;

/// The default TC rule's threshold ([`TcRule::Window`]): a disc whose recent events weigh
/// this many has its further contacts and bounces made elastic. Chosen with
/// `discs bench --pile` and `discs bench --fidelity` (docs/physics.md).
pub const ELASTIC_AFTER_EVENTS: u32 = 6;

/// The default TC rule's window τ, in steps ([`TcRule::Window`]).
pub const TC_WINDOW_STEPS: f64 = 1.0;

/// The events per step of the rule the sliding window replaced ([`TcRule::PerStep`]), kept
/// so that `discs bench --tc-rule per-step` measures the model before it.
pub const PER_STEP_ELASTIC_AFTER_EVENTS: u32 = 8;

/// The TC rule against inelastic collapse (Luding and McNamara's TC model): which contacts
/// and wall bounces are made elastic because their discs have been busy. A cluster pressed
/// into a wall or the floor with e < 1 would otherwise take ever more impulses at one
/// instant, each returning only the rest speed; elastic, the push passes through it as
/// through Newton's cradle. The elastic contacts lose nothing, so the ledger stays exact.
#[derive(Clone, Copy, Debug, PartialEq)]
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
    /// busier disc decides. The window slides across steps.
    Window {
        /// The weight at which the rule applies.
        events: u32,
        /// τ, in steps (> 0).
        window_steps: f64,
    },
}

impl Default for TcRule {
    /// [`TcRule::Window`] with [`ELASTIC_AFTER_EVENTS`] and [`TC_WINDOW_STEPS`].
    fn default() -> Self {
        TcRule::ALL[0].1
    }
}

impl TcRule {
    /// Every rule, by the name `discs bench --tc-rule` takes.
    pub const ALL: [(&'static str, TcRule); 3] = [
        (
            "window",
            TcRule::Window {
                events: ELASTIC_AFTER_EVENTS,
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
    /// `window:EVENTS:STEPS` or `per-step:EVENTS`, as [`TcRule::named`] reads them.
    #[must_use]
    pub fn name(&self) -> String {
        if let Some((name, _)) = TcRule::ALL.iter().find(|(_, r)| r == self) {
            return (*name).to_owned();
        }
        match *self {
            TcRule::Window {
                events,
                window_steps,
            } => format!("window:{events}:{window_steps}"),
            TcRule::PerStep { events } => format!("per-step:{events}"),
            TcRule::Off => "off".to_owned(),
        }
    }

    /// The rule named `name`: a name in [`TcRule::ALL`], or `window:EVENTS:STEPS` (a whole
    /// threshold ≥ 1 and a window > 0 steps) or `per-step:EVENTS` (≥ 1) for other parameters.
    #[must_use]
    pub fn named(name: &str) -> Option<TcRule> {
        if let Some(&(_, r)) = TcRule::ALL.iter().find(|(n, _)| *n == name) {
            return Some(r);
        }
        let mut parts = name.split(':');
        let rule = match (parts.next(), parts.next(), parts.next()) {
            (Some("window"), Some(events), Some(steps)) => TcRule::Window {
                events: events.parse().ok().filter(|&n: &u32| n >= 1)?,
                window_steps: steps
                    .parse()
                    .ok()
                    .filter(|&w: &f64| w > 0.0 && w.is_finite())?,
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
    /// is [`TcRule::Window`]; [`TcRule::window_s`]).
    #[must_use]
    pub fn elastic(&self, events_in_step: u32, recent: f64) -> bool {
        match *self {
            TcRule::Off => false,
            TcRule::PerStep { events } => events_in_step >= events,
            TcRule::Window { events, .. } => recent >= f64::from(events),
        }
    }

    /// The window τ in seconds for steps of `dt_s`, when the rule weighs recent events.
    #[must_use]
    pub fn window_s(&self, dt_s: f64) -> Option<f64> {
        match *self {
            TcRule::Window { window_steps, .. } => Some(window_steps * dt_s),
            TcRule::Off | TcRule::PerStep { .. } => None,
        }
    }
}

/// The wake speed is this many times the sleep speed: a disc hopping on a sleeping one at
/// the rest speed leaves it asleep, a faster blow wakes it.
pub const WAKE_PER_SLEEP: f64 = 8.0;

/// The events followed per disc in one step in a pile that sleeps
/// ([`super::ContactSettings::max_events_per_disc_step`]): a disc that gives up on its contacts leaves an
/// overlap, and a disc in an overlap never sleeps, so a pile that is to come to rest must
/// resolve the jams of its collapse. With sleeping the cost of those events is paid only
/// while the pile forms (`discs bench --pile`).
pub const MAX_EVENTS_WHEN_SLEEPING: u32 = 1024;

/// The default [`ContactSettings::stray_search_limit`]. Tuned with `discs bench --pile`.
pub const STRAY_SEARCH_LIMIT: f64 = 0.01;

/// How the contact stage resolves contacts and how much work it may do. Every rule that decides
/// a contact's outcome reads it here: [`ContactSettings::restitution_after`] for the rebound,
/// [`ContactSettings::sleeps`] for whether discs may fall asleep.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactSettings {
    /// Restitution e of disc–disc impacts, in [0, 1]. Default 1; CLI `--restitution`.
    pub restitution: f64,
    /// Rest speed v_rest in m/s, ≥ 0: no contact or bounce of the event stage rebounds slower
    /// than v_rest. Default 0; scenes set [`REST_SPEED_PER_G_DT`]·a·dt under a force
    /// with e < 1.
    pub rest_speed_m_s: f64,
    /// Sleep speed v_sleep in m/s, ≥ 0: with e < 1, a supported disc whose mean speed over a
    /// whole step is below it falls asleep ([`super::sleep`]). Default 0, which turns sleeping
    /// off; scenes set the rest speed unless `--sleep-speed` says otherwise
    /// ([`ContactSettings::with_sleep`]).
    pub sleep_speed_m_s: f64,
    /// Wake speed in m/s: a sleeping disc struck faster than this along the contact normal
    /// wakes. Default 0; [`ContactSettings::with_sleep`] sets [`WAKE_PER_SLEEP`] times the
    /// sleep speed.
    pub wake_speed_m_s: f64,
    /// Events (contacts and wall bounces) followed per disc in one step, at most; past it the
    /// disc finishes the step on its own path. Default [`MAX_EVENTS_PER_DISC_STEP`]; a pile
    /// that sleeps follows [`MAX_EVENTS_WHEN_SLEEPING`].
    pub max_events_per_disc_step: u32,
    /// The TC rule against inelastic collapse. Default [`TcRule::Window`] with
    /// [`ELASTIC_AFTER_EVENTS`] and [`TC_WINDOW_STEPS`].
    pub tc: TcRule,
    /// Under forces, a step in which at most this fraction of the discs (rounded up to a
    /// whole disc) left the neighbour list's reach keeps the list, and finds those discs'
    /// partners in the last build's grid; with more, the list is built again. In [0, 1]; 0
    /// builds it whenever any disc has left. Default [`STRAY_SEARCH_LIMIT`].
    pub stray_search_limit: f64,
}

impl Default for ContactSettings {
    fn default() -> Self {
        ContactSettings {
            restitution: 1.0,
            rest_speed_m_s: 0.0,
            sleep_speed_m_s: 0.0,
            wake_speed_m_s: 0.0,
            max_events_per_disc_step: MAX_EVENTS_PER_DISC_STEP,
            tc: TcRule::default(),
            stray_search_limit: STRAY_SEARCH_LIMIT,
        }
    }
}

impl ContactSettings {
    /// The defaults with restitution `e`.
    #[must_use]
    pub fn with_restitution(restitution: f64) -> Self {
        ContactSettings {
            restitution,
            ..ContactSettings::default()
        }
    }

    /// These settings with sleeping at `sleep_speed_m_s` (0: off), as scenes set it: the wake
    /// speed [`WAKE_PER_SLEEP`] times it, and, when discs may then sleep,
    /// [`MAX_EVENTS_WHEN_SLEEPING`] events per disc and step.
    #[must_use]
    pub fn with_sleep(mut self, sleep_speed_m_s: f64) -> Self {
        self.sleep_speed_m_s = sleep_speed_m_s;
        self.wake_speed_m_s = WAKE_PER_SLEEP * sleep_speed_m_s;
        if self.sleeps() {
            self.max_events_per_disc_step = MAX_EVENTS_WHEN_SLEEPING;
        }
        self
    }

    /// Whether discs may fall asleep: a sleep speed above zero and e < 1.
    #[must_use]
    pub fn sleeps(&self) -> bool {
        self.sleep_speed_m_s > 0.0 && self.restitution < 1.0
    }

    /// The restitution of a disc–disc contact whose busier disc has had `events_in_step`
    /// events in the step and has recent events weighing `recent`: 1 under the TC rule, e
    /// otherwise.
    #[must_use]
    pub fn restitution_after(&self, events_in_step: u32, recent: f64) -> f64 {
        if self.tc.elastic(events_in_step, recent) {
            1.0
        } else {
            self.restitution
        }
    }

    /// The rest speed of a contact pressed together by a central pull of `pull_m_s2` (read
    /// only when the rest speed is on): [`ContactSettings::rest_speed_m_s`], raised where the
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
