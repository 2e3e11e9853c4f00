//! Disc–disc collisions (the lecture's task 4): a contact stage after every step.
//!
//! **Detection.** A swept test under linear relative motion between the start and end of the
//! step: a pair is in contact when its centres come within R₁ + R₂ at any time in the step
//! (so a fast disc cannot pass through another inside one step), or are within
//! [`CONTACT_SLOP`] of touching at its end (so resting and chained contacts, as in Newton's
//! cradle, transmit impulses). Candidates come from a neighbour list with a skin (as in
//! LAMMPS or GROMACS): a uniform [`grid::Grid`] lists every pair within `skin` of touching,
//! and the list serves every step until some disc has moved more than skin/2 from where it
//! was when the list was built. Until then no pair that can touch is missing from it, since
//! two discs each within skin/2 of their listed positions have closed a gap of at most skin.
//! A step then costs O(N) for a uniform gas, and the grid is built only every few steps
//! ([`Neighbours`]). Under forces a disc that leaves that reach need not cost a build: while
//! at most [`ContactSettings::stray_search_limit`] of the discs have left it in a step, the list is
//! kept, and each such disc's partners along its path are found in the last build's grid
//! (`Detection::find_extra_partners`, `detect.rs`), as they are for a disc that a contact knocks out of
//! it. Which pairs are tested never changes a result, only its cost. The tests
//! (`broadphase_tests`) prove it against a brute-force search of every pair: the list finds
//! exactly the same pairs, step after step.
//!
//! **Response** ([`events`]): contacts are resolved one by one in time order, each at its own
//! moment on the integrator's trajectories, with an impulse along the contact normal n,
//! J = (v_in + v_out)/(1/m₁ + 1/m₂) for the approach speed v_in = −v_rel·n and the rebound
//! speed v_out = max(e·v_in, v_rest). The impulse is equal and opposite, so momentum is
//! conserved to round-off. The kinetic energy it changes, ½μ(v_in² − v_out²) with μ the
//! reduced mass, goes into E_diss at the contact time: a loss for a fast inelastic contact, a
//! small gain for one slower than v_rest. So E_kin + E_pot + E_diss is conserved by the
//! contact stage exactly, and the drift is the integrator's alone. Rough discs take a
//! tangential impulse after the normal one ([`crate::contact::friction`]), and that
//! impact's change of E_kin, rotation included, is booked the same way.
//!
//! **Resting contact and inelastic collapse.** An e < 1 pile under gravity would take
//! infinitely many contacts in finite time, each one slower, and a cluster pressed into the
//! floor would take ever more impulses at one instant. Two rules end that, both from DynamO:
//! - *A rest speed*, as in `ElasticV`: no contact or wall bounce returns slower than v_rest
//!   ([`ContactLaw::rest_speed_m_s`]), so discs never come to an exact, degenerate rest and a
//!   settled pile stays a hopping one, its gaps open. Scenes set v_rest to
//!   [`crate::contact::law::REST_SPEED_PER_G_DT`]·a·dt under a force with e < 1 (a settled disc hops by about
//!   8·g·dt² every few steps), and 0 otherwise.
//! - *The TC rule*: once a disc's recent events, each weighed e^(−age/τ) over a window of
//!   [`crate::contact::law::TC_WINDOW_STEPS`] steps, reach [`crate::contact::law::WINDOW_ELASTIC_AFTER_EVENTS`], its further contacts
//!   and bounces are elastic until they thin out ([`crate::contact::law::TcRule::Window`],
//!   [`recent`]), so a blow passes through a touching cluster as through Newton's cradle, in a
//!   few events; and a disc that has had [`crate::contact::law::HOLD_AFTER_EVENTS`] events in
//!   a step is held at rest for the rest of it, its kinetic energy counted into E_diss
//!   ([`crate::contact::law::TcRule::Held`]).
//!
//! A pile that has come to rest then *sleeps* ([`sleep`]): a still, supported disc stops
//! moving and costs nothing per step, its last kinetic energy counted into E_diss, until a
//! blow wakes it. A disc that strikes a sleeping one slowly and rests there settles at the
//! impact, its whole bounce series in one event ([`ContactLaw::settle`]).
//!
//! **Limits.** Detection assumes the chord between the start and end of a segment bounds it,
//! which holds exactly for linear relative motion and to O(a·dt²) otherwise. A disc is
//! followed for at most [`ContactSettings::max_events_per_disc_step`] events per step (a jammed
//! crystal can ask for more); it then finishes the step on its own path, and a pair that ends
//! the step overlapping is counted ([`ContactStats::overlaps_left`]) and parted by velocity at
//! the next step's contact. Positions are never moved, unless an overlap is deeper than
//! [`events::PUSH_TOLERANCE`] of a radius; such a push's ΔE_pot is logged as a correction,
//! never counted as dissipation.

#[cfg(test)]
mod broadphase_tests;
mod detect;
mod dynamics;
pub mod events;
pub mod grid;
mod impulses;
mod neighbours;
pub mod recent;
mod settings;
pub mod sleep;
mod stats;
mod swept;

use detect::Detection;
pub use dynamics::{Dynamics, FreePath, StepStart, WallHit};
pub use events::Resolution;
pub use impulses::{FreeStep, FREE_FLIGHT_SWEEPS};
pub use neighbours::Neighbours;
pub use settings::{
    ContactSettings, CONTACT_SLOP, SKIN_PER_MOVE, SKIN_PER_OWN_MOVE, SKIN_PER_RADIUS,
    STRAY_SEARCH_LIMIT,
};
pub use stats::{ContactStats, EventCounts};
use swept::Near;
pub use swept::{contact, swept_contact, Candidate, Contact, Reason};

use crate::contact::law::ContactLaw;
use crate::dynamics::store::Discs;

/// The contact stage, split by owner: its settings, what it counts, and the state each of
/// its stages keeps from step to step (detection with the neighbour list, the event loop,
/// sleeping).
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct Collisions {
    /// The limits on the stage's work (the law it applies is the world's).
    pub settings: ContactSettings,
    /// What the contact stage has counted and timed.
    pub stats: ContactStats,
    /// Which pairs may touch: the neighbour list and the room of its per-step tables
    /// ([`detect`]).
    detection: Detection,
    /// What the event loop keeps ([`events`]).
    events: events::EventState,
    /// What the sleep pass keeps ([`sleep`]).
    sleep: sleep::SleepState,
}

impl PartialEq for Collisions {
    /// Settings, counters and the neighbour list; scratch space is not compared.
    fn eq(&self, other: &Self) -> bool {
        self.settings == other.settings
            && self.stats.total_contacts == other.stats.total_contacts
            && self.stats.momentum_change_kg_m_s == other.stats.momentum_change_kg_m_s
            && self.detection.neighbours == other.detection.neighbours
    }
}

impl Default for Collisions {
    fn default() -> Self {
        Collisions::new()
    }
}

impl Collisions {
    /// Collisions with the default settings. The law they apply is the world's
    /// ([`crate::pipeline::world::World::law`]).
    #[must_use]
    pub fn new() -> Self {
        Collisions::with_settings(ContactSettings::default())
    }

    /// Collisions with these settings.
    #[must_use]
    pub fn with_settings(settings: ContactSettings) -> Self {
        Collisions {
            settings,
            stats: ContactStats::default(),
            detection: Detection::default(),
            events: events::EventState::default(),
            sleep: sleep::SleepState::default(),
        }
    }

    /// The neighbour list's least skin under `law`: [`sleep::SKIN_PER_RADIUS_WHEN_SLEEPING`]
    /// when its discs may sleep, the list's default otherwise. Every detection asks here.
    fn follow(&mut self, law: &ContactLaw) {
        self.detection.neighbours.skin_per_radius =
            law.sleeps().then_some(sleep::SKIN_PER_RADIUS_WHEN_SLEEPING);
    }

    /// The end of a step's sleeping ([`sleep`]): the discs woken in it are awake from now
    /// on, a sleeping disc left unsupported by them wakes, and every awake disc that was slow
    /// over the whole step (`start` at its start, `d` at its end) and is supported falls
    /// asleep. Returns the kinetic energy the discs that fell asleep had, which goes into
    /// E_diss; [`Collisions::fell_asleep`] lists them.
    pub fn settle(
        &mut self,
        law: &ContactLaw,
        start: &StepStart<'_>,
        d: &mut Discs,
        dynamics: &impl Dynamics,
    ) -> f64 {
        let stage = (law, &mut self.stats);
        self.sleep.settle(stage, start, d, dynamics)
    }

    /// The discs that fell asleep at the end of the last step ([`Collisions::settle`]).
    #[must_use]
    pub fn fell_asleep(&self) -> &[u32] {
        self.sleep.fell_asleep()
    }

    /// Find and resolve the contacts of one step in a world without forces, where every disc
    /// moves on a straight line: impulses over the step's contacts in the list's order
    /// ([`FREE_FLIGHT_SWEEPS`] sweeps, so chains settle), crossed pairs put back to their
    /// moment of contact; `step` gives the positions at its start, the box and its length.
    /// Returns the kinetic energy lost (0 for e = 1, up to round-off). Worlds with forces use
    /// [`Collisions::resolve_events`].
    pub fn resolve(&mut self, law: &ContactLaw, step: &FreeStep<'_>, d: &mut Discs) -> f64 {
        self.follow(law);
        let started = std::time::Instant::now();
        self.detection.detect(step.start_m, d, step.rect);
        let detected = std::time::Instant::now();
        self.stats.broadphase += detected - started;
        let found = self.detection.found.as_slice();
        self.stats.contacts = found.len();
        self.stats.total_contacts += found.len() as u64;
        let contacts = (found, law.restitution, law.friction);
        let loss_j = impulses::respond(contacts, step, &mut self.stats, d);
        self.stats.response += detected.elapsed();
        loss_j
    }

    /// Find and resolve the contacts of one step under forces, event by event in time order
    /// ([`events`]). `start` is the state at the start of the step, `d` holds the
    /// integrator's end states and is updated to the end states after every contact. Returns
    /// what the stage did to the energy ledger; [`Collisions::cut_discs`] lists the discs
    /// whose end state it changed.
    pub fn resolve_events(
        &mut self,
        law: &ContactLaw,
        start: &StepStart<'_>,
        d: &mut Discs,
        dynamics: &impl Dynamics,
    ) -> Resolution {
        self.follow(law);
        let mut stage = events::Stage {
            law,
            settings: &self.settings,
            stats: &mut self.stats,
            detection: &mut self.detection,
            sleep: &mut self.sleep,
            state: &mut self.events,
        };
        stage.resolve_events(start, d, dynamics)
    }

    /// The discs whose end state the last [`Collisions::resolve_events`] changed.
    #[must_use]
    pub fn cut_discs(&self) -> &[u32] {
        self.events.cut_discs()
    }

    /// The disc indices in the grid's cell order, as of the last grid built.
    #[must_use]
    pub fn cell_order(&self) -> &[u32] {
        self.detection.neighbours.grid.order()
    }

    /// The neighbour list.
    #[must_use]
    pub fn neighbours(&self) -> &Neighbours {
        &self.detection.neighbours
    }

    /// Follow a renumbering of the discs: disc `order[k]` is now disc k (see
    /// [`Discs::permute`]), so the list, its anchors and the cell order stay right.
    pub fn renumber(&mut self, order: &[u32]) {
        let nb = &mut self.detection.neighbours;
        let mut new_index = vec![0_u32; order.len()];
        for (k, &old) in order.iter().enumerate() {
            new_index[old as usize] = k as u32;
        }
        for p in &mut nb.pairs {
            let (i, j) = (new_index[p[0] as usize], new_index[p[1] as usize]);
            *p = [i.min(j), i.max(j)];
        }
        if nb.anchor_m.len() == order.len() {
            nb.anchor_m = order.iter().map(|&old| nb.anchor_m[old as usize]).collect();
        }
        if let neighbours::Skins::Own(own) = &mut nb.skins {
            if own.len() == order.len() {
                *own = order.iter().map(|&old| own[old as usize]).collect();
            }
        }
        nb.grid.renumber(&new_index);
        nb.partner_start.clear();
        self.sleep.forget_touching();
        self.events.recent.renumber(order);
    }

    /// Bytes of scratch space held.
    #[must_use]
    pub fn bytes(&self) -> usize {
        let (det, nb) = (&self.detection, &self.detection.neighbours);
        nb.grid.bytes()
            + 8 * nb.pairs.capacity()
            + 4 * (nb.partner_start.capacity() + nb.partner.capacity())
            + 16 * nb.anchor_m.capacity()
            + 8 * match &nb.skins {
                neighbours::Skins::Own(own) => own.capacity(),
                neighbours::Skins::Shared => 0,
            }
            + std::mem::size_of::<Near>() * det.near.capacity()
            + det.found.capacity() * std::mem::size_of::<Contact>()
            + det.candidates.capacity() * std::mem::size_of::<Candidate>()
            + self.events.recent.bytes()
    }
}

/// How the contact stage resolves a step's contacts, fixed by whether any force acts: the
/// one place the stage's mode is decided ([`crate::pipeline::world::World::contact_mode`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ContactMode {
    /// No force: every path is straight, and the step's contacts are resolved as impulses
    /// ([`Collisions::resolve`]).
    Impulses,
    /// Under a force: contacts are events in time order on the integrator's trajectories
    /// ([`Collisions::resolve_events`]).
    Events,
}

impl ContactMode {
    /// The mode for a world with `forces`.
    #[must_use]
    pub fn of(forces: &crate::dynamics::forces::ForceSet) -> ContactMode {
        if forces.is_empty() {
            ContactMode::Impulses
        } else {
            ContactMode::Events
        }
    }
}

#[cfg(test)]
mod tests {
    //! The branch-free swept test decides exactly as the swept test with the normal does.
    use super::swept::swept_meets;
    use super::{swept_contact, CONTACT_SLOP};
    use glam::DVec2;
    use rand::{Rng, SeedableRng};

    #[test]
    fn swept_meets_decides_as_swept_contact() {
        let mut rng = rand_pcg::Pcg64::seed_from_u64(11);
        let reach = 1.0;
        let edge = reach * (1.0 + CONTACT_SLOP);
        // Separations on the touching distance, inside it, outside, and zero; and random ones.
        let special = [
            DVec2::ZERO,
            DVec2::new(edge, 0.0),
            DVec2::new(reach, 0.0),
            DVec2::new(0.0, -edge * (1.0 + 1e-15)),
            DVec2::new(0.6, 0.8),
            DVec2::new(3.0, 0.0),
            DVec2::new(-3.0, 1.0),
        ];
        let (mut met, mut total) = (0, 0);
        for _ in 0..200_000 {
            let mut pick = || {
                if rng.random_bool(0.2) {
                    special[rng.random_range(0..special.len())]
                } else {
                    DVec2::new(rng.random_range(-3.0..3.0), rng.random_range(-3.0..3.0))
                }
            };
            let (d0, d1) = (pick(), pick());
            let want = swept_contact(d0, d1, reach).is_some();
            assert_eq!(swept_meets(d0, d1, reach), want, "d0 {d0}, d1 {d1}");
            met += usize::from(want);
            total += 1;
        }
        // Not passing vacuously: both outcomes occur often.
        assert!(
            met > total / 10 && met < total * 9 / 10,
            "{met} of {total} pairs met"
        );
    }
}
