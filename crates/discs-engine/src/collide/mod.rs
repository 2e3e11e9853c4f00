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
//! (`Collisions::find_extra_partners`), as they are for a disc that a contact knocks out of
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
//! contact stage exactly, and the drift is the integrator's alone.
//!
//! **Resting contact and inelastic collapse.** An e < 1 pile under gravity would take
//! infinitely many contacts in finite time, each one slower, and a cluster pressed into the
//! floor would take ever more impulses at one instant. Two rules end that, both from DynamO:
//! - *A rest speed*, as in `ElasticV`: no contact or wall bounce returns slower than v_rest
//!   ([`ContactSettings::rest_speed_m_s`]), so discs never come to an exact, degenerate rest and a
//!   settled pile stays a hopping one, its gaps open. Scenes set v_rest to
//!   [`REST_SPEED_PER_G_DT`]·a·dt under a force with e < 1 (a settled disc hops by about
//!   8·g·dt² every few steps), and 0 otherwise.
//! - *The TC rule*: once a disc's recent events, each weighed e^(−age/τ) over a window of
//!   [`TC_WINDOW_STEPS`] steps, reach [`events::ELASTIC_AFTER_EVENTS`], its further contacts
//!   and bounces are elastic until they thin out ([`TcRule::Window`],
//!   [`recent`]), so a blow passes through a touching cluster as through Newton's cradle, in a
//!   few events.
//!
//! A pile that has come to rest then *sleeps* ([`sleep`]): a still, supported disc stops
//! moving and costs nothing per step, its last kinetic energy counted into E_diss, until a
//! blow wakes it.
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
pub mod events;
pub mod grid;
mod impulses;
mod neighbours;
pub mod recent;
mod settings;
pub mod sleep;
mod stats;
mod swept;

pub use events::{Dynamics, FreePath, Resolution, StepStart, WallHit};
pub use impulses::{FreeStep, FREE_FLIGHT_SWEEPS};
pub use neighbours::Neighbours;
pub use settings::{ContactSettings, TcRule, STRAY_SEARCH_LIMIT, TC_WINDOW_STEPS};
pub use stats::{ContactStats, EventCounts};
pub use swept::{contact, swept_contact, Candidate, Contact, Reason};
use swept::{test_pairs, PairTest};

use crate::parallel::{self, CHUNK};
use crate::store::Discs;
use crate::walls::Rect;
use glam::DVec2;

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

/// What the cheap rejection of a pair reads of one disc, kept together so it is one load.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Near {
    /// Position at the end of the step, or, once the contact stage has cut the disc's path,
    /// at the end of its current segment: exactly the position the segment's state reaches
    /// there, which the exact contact times read instead of computing it again.
    end_m: DVec2,
    /// (radius + distance moved in the step)·(1 + [`CONTACT_SLOP`]): two discs whose end
    /// positions are farther apart than the sum of their reaches cannot have touched.
    reach_m: f64,
}

impl Near {
    /// The cheap rejection: false when the two discs' end positions are farther apart than
    /// the sum of their reaches, so they cannot have touched.
    #[inline]
    fn may_meet(self, other: Near) -> bool {
        let bound = self.reach_m + other.reach_m;
        (other.end_m - self.end_m).length_squared() <= bound * bound
    }
}

/// The rest speed is this many times g·dt under gravity with e < 1 (see the module docs).
pub const REST_SPEED_PER_G_DT: f64 = 4.0;

/// Settings and scratch space of the contact stage.
#[derive(Clone, Debug)]
pub struct Collisions {
    /// The contact law and the limits on the stage's work.
    pub settings: ContactSettings,
    /// What the contact stage has counted and timed.
    pub stats: ContactStats,
    /// The neighbour list and its grid.
    pub neighbours: Neighbours,
    near: Vec<Near>,
    /// Without forces: the step's contacts from the swept test, with the normals and times
    /// the impulses use.
    found: Vec<Contact>,
    /// Under forces: the pairs the event stage looks at closer, which finds each pair's own
    /// contact time and normal.
    candidates: Vec<Candidate>,
    /// The discs cut in the current step, and their segments.
    segments: events::Segments,
    /// The discs whose end state the current step's contact stage changed.
    changed: Vec<u32>,
    /// The discs whose path in the current step left the region the list vouches for, in the
    /// order they left it (a disc once per path that left it).
    strays: Vec<u32>,
    /// The pairs the current step tests that the list does not hold.
    extra: neighbours::ExtraPartners,
    /// The contacts resolved in the current step.
    events_log: Vec<Contact>,
    /// Per disc, whether it may have met a wall in the step (worlds with forces only).
    kinked: Vec<bool>,
    /// What the sleep pass keeps ([`sleep`]).
    sleep: sleep::SleepState,
    /// What the TC rule remembers of each disc's recent events, from step to step
    /// ([`recent`]).
    recent: recent::RecentEvents,
    /// The event loop's queue, kept for its room from step to step.
    queue: events::EventQueue,
}

impl PartialEq for Collisions {
    /// Settings, counters and the neighbour list; scratch space is not compared.
    fn eq(&self, other: &Self) -> bool {
        self.settings == other.settings
            && self.stats.total_contacts == other.stats.total_contacts
            && self.stats.momentum_change_kg_m_s == other.stats.momentum_change_kg_m_s
            && self.neighbours == other.neighbours
    }
}

impl Collisions {
    /// Collisions with restitution `e` and the other settings at their defaults.
    #[must_use]
    pub fn new(restitution: f64) -> Self {
        Collisions::with_settings(ContactSettings::with_restitution(restitution))
    }

    /// Collisions with these settings.
    #[must_use]
    pub fn with_settings(settings: ContactSettings) -> Self {
        Collisions {
            settings,
            stats: ContactStats::default(),
            neighbours: Neighbours::default(),
            near: Vec::new(),
            found: Vec::new(),
            candidates: Vec::new(),
            segments: events::Segments::default(),
            changed: Vec::new(),
            strays: Vec::new(),
            extra: neighbours::ExtraPartners::default(),
            events_log: Vec::new(),
            kinked: Vec::new(),
            sleep: sleep::SleepState::default(),
            recent: recent::RecentEvents::default(),
            queue: events::EventQueue::default(),
        }
    }

    /// These collisions with sleeping at `sleep_speed_m_s` (0: off), as scenes set it
    /// ([`ContactSettings::with_sleep`]), and, when discs may then sleep, the neighbour list's
    /// least skin [`sleep::SKIN_PER_RADIUS_WHEN_SLEEPING`].
    #[must_use]
    pub fn with_sleep(mut self, sleep_speed_m_s: f64) -> Self {
        self.settings = self.settings.with_sleep(sleep_speed_m_s);
        if self.sleeps() {
            self.neighbours.skin_per_radius = Some(sleep::SKIN_PER_RADIUS_WHEN_SLEEPING);
        }
        self
    }

    /// Whether discs may fall asleep ([`ContactSettings::sleeps`]).
    #[must_use]
    pub fn sleeps(&self) -> bool {
        self.settings.sleeps()
    }

    /// The end of a step's sleeping ([`sleep`]): the discs woken in it are awake from now
    /// on, a sleeping disc left unsupported by them wakes, and every awake disc that was slow
    /// over the whole step (`start` at its start, `d` at its end) and is supported falls
    /// asleep. Returns the kinetic energy the discs that fell asleep had, which goes into
    /// E_diss; [`Collisions::fell_asleep`] lists them.
    pub fn settle(
        &mut self,
        start: &StepStart<'_>,
        d: &mut Discs,
        dynamics: &impl Dynamics,
    ) -> f64 {
        let stage = (&self.settings, &mut self.stats);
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
    pub fn resolve(&mut self, step: &FreeStep<'_>, d: &mut Discs) -> f64 {
        let started = std::time::Instant::now();
        self.detect(step.start_m, d, step.rect);
        let detected = std::time::Instant::now();
        self.stats.broadphase += detected - started;
        self.stats.contacts = self.found.len();
        self.stats.total_contacts += self.found.len() as u64;
        let contacts = (self.found.as_slice(), self.settings.restitution);
        let loss_j = impulses::respond(contacts, step, &mut self.stats, d);
        self.stats.response += detected.elapsed();
        loss_j
    }

    /// The disc indices in the grid's cell order, as of the last grid built.
    #[must_use]
    pub fn cell_order(&self) -> &[u32] {
        self.neighbours.grid.order()
    }

    /// Follow a renumbering of the discs: disc `order[k]` is now disc k (see
    /// [`Discs::permute`]), so the list, its anchors and the cell order stay right.
    pub fn renumber(&mut self, order: &[u32]) {
        let nb = &mut self.neighbours;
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
        self.recent.renumber(order);
    }

    /// Bytes of scratch space held.
    #[must_use]
    pub fn bytes(&self) -> usize {
        let nb = &self.neighbours;
        nb.grid.bytes()
            + 8 * nb.pairs.capacity()
            + 4 * (nb.partner_start.capacity() + nb.partner.capacity())
            + 16 * nb.anchor_m.capacity()
            + 8 * match &nb.skins {
                neighbours::Skins::Own(own) => own.capacity(),
                neighbours::Skins::Shared => 0,
            }
            + std::mem::size_of::<Near>() * self.near.capacity()
            + self.found.capacity() * std::mem::size_of::<Contact>()
            + self.candidates.capacity() * std::mem::size_of::<Candidate>()
            + self.recent.bytes()
    }
}

/// How the contact stage resolves a step's contacts, fixed by whether any force acts: the
/// one place the stage's mode is decided ([`crate::world::World::contact_mode`]).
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
    pub fn of(forces: &crate::forces::ForceSet) -> ContactMode {
        if forces.is_empty() {
            ContactMode::Impulses
        } else {
            ContactMode::Events
        }
    }
}

/// How the discs moved in the step, as the broadphase sees it: the contact stage's mode.
#[derive(Clone, Copy, Debug)]
enum Paths<'a> {
    /// Straight lines, without forces: each path is its chord.
    Straight,
    /// Curved under forces: the step's start velocities and its length bound how far each
    /// path bows out from its chord.
    Curved {
        /// Velocities at the start of the step.
        start_v: &'a [DVec2],
        /// The step's length, in seconds.
        dt_s: f64,
    },
}

#[cfg(test)]
/// Every contact among all pairs, O(N²): the reference the grid is tested against.
#[must_use]
pub fn brute_force_pairs(start_m: &[DVec2], d: &Discs) -> Vec<(usize, usize)> {
    let n = d.len();
    (0..n)
        .flat_map(|i| (i + 1..n).map(move |j| (i, j)))
        .filter(|&(i, j)| contact(i, j, start_m, d).is_some())
        .collect()
}

#[cfg(test)]
/// Every contact a new neighbour list finds, as (lower, higher) index pairs in the list's order.
#[must_use]
pub fn grid_pairs(start_m: &[DVec2], d: &Discs, rect: Rect) -> Vec<(usize, usize)> {
    listed_pairs(&mut Collisions::new(1.0), start_m, d, rect)
}

#[cfg(test)]
/// The contacts the neighbour list finds in one step of `c` from `start_m` to `d`'s
/// positions, as (lower, higher) index pairs in the list's order. The list is kept in `c`, so
/// calling this step after step exercises its reuse exactly as a run does.
#[must_use]
pub fn listed_pairs(
    c: &mut Collisions,
    start_m: &[DVec2],
    d: &Discs,
    rect: Rect,
) -> Vec<(usize, usize)> {
    c.detect(start_m, d, rect);
    c.found.iter().map(|k| (k.i, k.j)).collect()
}

#[cfg(test)]
/// `listed_pairs` with the detection worlds under forces use: each disc's path widened
/// for its change of velocity from `start_v`, and each disc listed with its own skin
/// ([`SKIN_PER_OWN_MOVE`]). Only swept contacts are returned, not the pairs passed on for a
/// closer look because a disc may have met a wall.
#[must_use]
pub fn listed_pairs_under_forces(
    c: &mut Collisions,
    start_m: &[DVec2],
    start_v: &[DVec2],
    dt_s: f64,
    d: &Discs,
    rect: Rect,
) -> Vec<(usize, usize)> {
    c.detect_curved(start_m, Paths::Curved { start_v, dt_s }, d, rect);
    c.candidates
        .iter()
        .filter(|k| k.reason == Reason::Swept)
        .map(|k| (k.i, k.j))
        .collect()
}

/// What the per-disc scan holds each disc against: the list's anchors, with one skin for all
/// or each disc's own.
#[derive(Clone, Copy, Debug)]
enum Reach<'a> {
    /// The anchors; every disc has the list's common skin.
    Shared(&'a [DVec2]),
    /// The anchors and each disc's own skin.
    Own(&'a [DVec2], &'a [f64]),
}

impl<'a> Reach<'a> {
    /// The discs of `range`.
    fn part(self, range: std::ops::Range<usize>) -> Reach<'a> {
        match self {
            Reach::Shared(a) => Reach::Shared(&a[range]),
            Reach::Own(a, own) => Reach::Own(&a[range.clone()], &own[range]),
        }
    }
}

/// Per-chunk results of the per-disc pass over the discs from `first`: largest displacement
/// in the step, largest distance from the list's anchor (one skin for all), and (own skins)
/// the discs whose paths left the list's reach, by the test of [`Collisions::leaves_reach`].
fn scan_chunk(
    first: usize,
    start_m: &[DVec2],
    end_m: &[DVec2],
    radius_m: &[f64],
    reach: Option<Reach<'_>>,
    curve_m: impl Fn(usize) -> f64,
    near: &mut [Near],
) -> (f64, f64, Vec<u32>) {
    let (mut moved2, mut drift2) = (0.0_f64, 0.0_f64);
    let mut strays = Vec::new();
    for k in 0..near.len() {
        let m2 = (end_m[k] - start_m[k]).length_squared();
        moved2 = moved2.max(m2);
        let curve = curve_m(k);
        near[k] = Near {
            end_m: end_m[k],
            reach_m: (radius_m[k] + m2.sqrt() + curve) * (1.0 + CONTACT_SLOP),
        };
        match reach {
            Some(Reach::Shared(a)) => {
                drift2 = drift2
                    .max((end_m[k] - a[k]).length_squared())
                    .max((start_m[k] - a[k]).length_squared());
            }
            // Own skins (worlds under forces): each disc against its own half skin. A curved
            // path, or one bent by a wall bounce, strays from its chord by at most its curve
            // term, so that is added to the farther end.
            Some(Reach::Own(a, own)) => {
                let far = farthest_m(a[k], end_m[k], start_m[k], curve);
                if far > Neighbours::half_skin(own[k]) {
                    strays.push((first + k) as u32);
                }
            }
            None => {}
        }
    }
    (moved2.sqrt(), drift2.sqrt(), strays)
}

/// A path whose velocity changes by Δv over a step of h strays from its chord by at most
/// |Δv|·h/8 under constant acceleration; the reach of the cheap rejection adds twice that.
const BULGE_PER_DV_DT: f64 = 0.25;

/// The curve term of a path whose velocity changes by `dv_m_s` over `h_s`:
/// [`BULGE_PER_DV_DT`]·|Δv|·h, what detection adds to its chord.
pub(super) fn curve_m(dv_m_s: DVec2, h_s: f64) -> f64 {
    dv_m_s.length() * (BULGE_PER_DV_DT * h_s)
}

/// How far from `anchor_m` a path from `a_m` to `b_m`, bowing out from that chord by at most
/// `curve_m`, can reach: the farther end plus the curve term.
pub(super) fn farthest_m(anchor_m: DVec2, a_m: DVec2, b_m: DVec2, curve_m: f64) -> f64 {
    (a_m - anchor_m).length().max((b_m - anchor_m).length()) + curve_m
}

impl Collisions {
    fn detect(&mut self, start_m: &[DVec2], d: &Discs, rect: Rect) {
        self.detect_curved(start_m, Paths::Straight, d, rect);
    }

    /// [`Collisions::detect`], with the reach of each disc widened for the curvature of its
    /// path when the paths are curved.
    fn detect_curved(&mut self, start_m: &[DVec2], paths: Paths<'_>, d: &Discs, rect: Rect) {
        let Rect { width_m, height_m } = rect;
        let n = d.len();
        let nb = &mut self.neighbours;
        let anchored = nb.anchor_m.len() == n && nb.box_m == Some(rect);
        let reach = anchored.then(|| match nb.own_skins() {
            None => Reach::Shared(&nb.anchor_m),
            Some(own) => Reach::Own(&nb.anchor_m, own),
        });
        self.near.resize(n, Near::default());
        let parts =
            parallel::map_ordered(n, self.near.chunks_mut(CHUNK).enumerate(), |(c, near)| {
                let r = c * CHUNK..c * CHUNK + near.len();
                let first = r.start;
                let (start_k, end_k) = (&start_m[r.clone()], &d.pos_m[r.clone()]);
                let radius_k = &d.radius_m[r.clone()];
                let anchor_k = reach.map(|reach| reach.part(r.clone()));
                match paths {
                    // Straight paths (the force-free gas): nothing to add, and no branch.
                    Paths::Straight => {
                        scan_chunk(first, start_k, end_k, radius_k, anchor_k, |_| 0.0, near)
                    }
                    Paths::Curved { start_v, dt_s } => {
                        let (v0, v1) = (&start_v[r.clone()], &d.vel_m_s[r]);
                        let curve = |k: usize| curve_m(v1[k] - v0[k], dt_s);
                        scan_chunk(first, start_k, end_k, radius_k, anchor_k, curve, near)
                    }
                }
            });
        let mut strays = Vec::new();
        let (moved_m, drift_m) =
            parts
                .into_iter()
                .fold((0.0_f64, 0.0_f64), |(m, r), (pm, pr, ps)| {
                    strays.extend(ps);
                    (m.max(pm), r.max(pr))
                });
        self.kinked.clear();
        if let Paths::Curved { dt_s, .. } = paths {
            // Which discs may have met a wall: their paths are not the swept test's chords.
            let near = &self.near;
            self.kinked.extend((0..n).map(|k| {
                if d.is_asleep(k) {
                    return false; // it stays where it is
                }
                let margin = near[k].reach_m + d.vel_m_s[k].length() * dt_s;
                let p = near[k].end_m;
                p.x < margin || p.y < margin || p.x > width_m - margin || p.y > height_m - margin
            }));
        }
        let nb = &mut self.neighbours;
        let own_skins = nb.own_skins().is_some();
        let strayed = if own_skins {
            !strays.is_empty()
        } else {
            2.0 * drift_m > nb.skin_m
        };
        if let Paths::Curved { start_v, dt_s } = paths {
            self.reset_extra_partners(n);
            // The scan collects strays only against own skins, which every list built under
            // forces has; a list built without forces (a world given forces since) is built
            // again.
            if anchored
                && strayed
                && own_skins
                && self.search_strays(&strays, start_m, start_v, dt_s, d)
            {
                self.test_listed(start_m, d, paths);
                self.test_extra_pairs(start_m, d);
                return;
            }
        }
        if !anchored || strayed {
            // Under forces (curved paths) each disc gets its own skin.
            let own_moves = match paths {
                Paths::Straight => None,
                Paths::Curved { .. } => Some((start_m, &d.pos_m[..])),
            };
            self.neighbours
                .rebuild(start_m, &d.radius_m, rect, moved_m, own_moves);
        }
        self.test_listed(start_m, d, paths);
    }

    /// `strays`, the discs whose paths in this step (from `start_m` with velocities
    /// `start_v`, over `dt_s`, to `d`'s positions) left the list's reach (as the scan found
    /// them, in disc order), when they are few enough ([`ContactSettings::stray_search_limit`]):
    /// their partners along those paths are found in the last build's grid as extra partners
    /// for the step. False, with nothing found, when they are too many and the list must be
    /// built again.
    fn search_strays(
        &mut self,
        strays: &[u32],
        start_m: &[DVec2],
        start_v: &[DVec2],
        dt_s: f64,
        d: &Discs,
    ) -> bool {
        let limit = (self.settings.stray_search_limit * d.len() as f64).ceil();
        if strays.len() as f64 > limit {
            return false;
        }
        for &k in strays {
            let k = k as usize;
            self.stats.searched_paths += 1;
            let curve = curve_m(d.vel_m_s[k] - start_v[k], dt_s);
            self.find_extra_partners(k, start_m[k], d.pos_m[k], curve, d);
        }
        true
    }

    /// The swept test of every pair of extra partners ([`Collisions::extra_pairs`]), after
    /// the listed ones: what the list would have found with these discs listed.
    fn test_extra_pairs(&mut self, start_m: &[DVec2], d: &Discs) {
        let pairs = self.extra_pairs();
        let mut out = std::mem::take(&mut self.candidates);
        test_pairs(&pairs, &self.near, &self.kinked, start_m, d, &mut out);
        self.candidates = out;
    }

    /// The swept test of every listed pair, in list order: contacts for straight paths,
    /// candidates for curved ones.
    fn test_listed(&mut self, start_m: &[DVec2], d: &Discs, paths: Paths<'_>) {
        match paths {
            Paths::Straight => {
                let mut out = std::mem::take(&mut self.found);
                self.test_listed_into(start_m, d, &mut out);
                self.found = out;
            }
            Paths::Curved { .. } => {
                let mut out = std::mem::take(&mut self.candidates);
                self.test_listed_into(start_m, d, &mut out);
                self.candidates = out;
            }
        }
    }

    /// The swept test of every listed pair onto `out`, in list order (parallel chunks,
    /// concatenated in order, for large lists).
    fn test_listed_into<T: PairTest>(&self, start_m: &[DVec2], d: &Discs, out: &mut Vec<T>) {
        let (near, kinked) = (&self.near[..], &self.kinked[..]);
        let parts =
            parallel::map_ordered(near.len(), self.neighbours.pairs.chunks(CHUNK), |chunk| {
                let mut v = Vec::new();
                test_pairs(chunk, near, kinked, start_m, d, &mut v);
                v
            });
        out.clear();
        for v in parts {
            out.extend(v);
        }
    }
}

/// Set `slot[k]` back to `empty` for every disc k in `marked`, empty `marked`, and size `slot`
/// for `n` discs: clearing a per-disc table in the time its few entries took to fill.
fn unmark(slot: &mut Vec<u32>, marked: &mut Vec<u32>, empty: u32, n: usize) {
    for &k in marked.iter() {
        slot[k as usize] = empty;
    }
    marked.clear();
    slot.resize(n, empty);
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
