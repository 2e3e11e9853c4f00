//! Sleeping discs: a settled inelastic pile at rest costs next to nothing, and needs no push.
//!
//! Under a force with e < 1 a pile comes to rest, and with the rest speed
//! ([`ContactLaw::rest_speed_m_s`]) its discs would hop on each other for ever, each
//! hop an event. Instead, at the end of a step, an awake disc falls asleep when
//! - it has stayed put: it moved at most v_sleep·dt over the step (its mean speed over the
//!   step is at most the sleep speed, [`ContactLaw::sleep_speed_m_s`]), and it is no faster
//!   than the wake speed at the step's start and end, so a disc rattling in a cage of
//!   sleeping discs counts as still while one in flight does not; a rough disc's rim also
//!   turns no faster than the sleep speed ([`crate::contact::friction`]);
//! - it overlaps no disc by more than the contact stage's
//!   [`super::events::OVERLAP_TOLERANCE`], and was not woken in the step;
//! - it is *supported*: the force on it at rest (gravity and the central pull) is held by its
//!   contacts with walls, sleeping discs and other discs falling asleep in the same step. A
//!   contact is a wall or disc within [`SUPPORT_GAP_PER_HOP`] hop heights v_sleep²/(2a) of
//!   touching, and the force must lie in the cone of the contact normals, as for a
//!   frictionless disc at rest: one normal straight against it, or two on either side of it
//!   less than half a turn apart. The discs that are still are trimmed of each one so held
//!   by neither, until all that remain are: a cluster whose discs hold each other up (an
//!   arch) falls asleep together, while a disc at the top of its flight touches nothing and
//!   stays awake.
//!
//! Its kinetic energy, with its rotation's, then goes into E_diss, so the ledger stays exact,
//! and its velocity and angular velocity are set to zero. A sleeping disc does not move and is not integrated, and the broadphase skips
//! its pairs with other sleeping discs. To an awake disc it is an obstacle of infinite mass,
//! struck with the contact's own rebound rule, or settled on
//! ([`ContactLaw::settle`]: a slow, barely sliding disc that the walls and sleepers it
//! touches hold up is held at rest at the impact, its bounce series on a support at rest in
//! one event), until an awake disc strikes it with a normal speed above the wake speed
//! ([`ContactLaw::wake_speed_m_s`], [`WAKE_PER_SLEEP`] times the sleep speed). It then wakes at that moment, the contact is resolved between two free
//! discs, and the sleeping discs in contact with it out to [`WAKE_DEPTH`] contacts wake with
//! it, at rest. At the end of the step a sleeping disc wakes too when an awake disc overlaps
//! it, or when the discs it rested on have woken and it is no longer supported, and so on up
//! the pile: waking too many is safe, too few is not.
//!
//! Elastic piles never sleep: with e = 1 there is nothing to lose, and the default sleep
//! speed is the rest speed, which is 0 for them. A pile that sleeps follows up to
//! [`MAX_EVENTS_WHEN_SLEEPING`] events per disc and step, so that its collapse leaves no
//! overlap that would keep its discs awake.

pub use super::settings::MAX_EVENTS_WHEN_SLEEPING;
use super::settings::OVERLAP_TOLERANCE;
use super::stats::ContactStats;
use crate::contact::collide::dynamics::{Dynamics, StepStart};
use crate::contact::law::ContactLaw;
pub use crate::contact::law::WAKE_PER_SLEEP;
use crate::dynamics::store::Discs;
use crate::energy::kinetic_j;
use glam::DVec2;

/// A wall or a sleeping disc supports a disc within this many hop heights v_sleep²/(2a) of
/// touching: a disc hopping at the sleep speed rises one hop height.
pub const SUPPORT_GAP_PER_HOP: f64 = 2.0;

/// …and within at most this fraction of the disc's radius, where the force is so weak that
/// the hop height is large.
pub const MAX_SUPPORT_GAP_PER_RADIUS: f64 = 0.01;

/// A disc struck awake wakes the sleeping discs in contact with it, and theirs, out to this
/// many contacts: the discs it rests on and those it supports, which the blow reaches first.
/// Discs farther away wake when a woken disc strikes them, or when they lose their support.
pub const WAKE_DEPTH: usize = 2;

/// The least skin of the neighbour list in a pile that sleeps, as a multiple of R_max, in
/// place of [`super::SKIN_PER_RADIUS`]: a dense pile lists about twice the pairs per disc of
/// the hot elastic one, and every event tests them all again. 1.5 ran the 2,000- and
/// 10,000-disc piles (e = 0.5) 11% and 19% faster than 3 (`discs bench --pile`). Which
/// pairs are listed changes no result below [`crate::pipeline::world::REORDER_ABOVE`] discs.
pub const SKIN_PER_RADIUS_WHEN_SLEEPING: f64 = 1.5;

/// One support straight against the force holds a disc when its normal is within this cosine
/// of the force's direction (a disc on the floor under gravity: exactly 1).
const STRAIGHT_AGAINST: f64 = 1.0 - 1e-9;

/// What the sleep pass keeps: which discs were woken in the current step, which fell asleep
/// at the end of the last one, and which touch which. It owns no setting: the sleep and wake
/// speeds come from the world's [`ContactLaw`] with each call that needs them.
#[derive(Clone, Debug, Default, serde::Serialize, serde::Deserialize)]
pub(crate) struct SleepState {
    /// Per disc, whether it was asleep at the start of the step and has been woken in it.
    woken: Vec<bool>,
    /// The discs woken in the current step, in order.
    woken_list: Vec<u32>,
    /// The discs a blow woke with the struck disc in the contact just resolved, whose
    /// partners the event loop tests next.
    pub(super) woken_network: Vec<usize>,
    /// The discs that fell asleep at the end of the last step.
    fell_asleep: Vec<u32>,
    /// Which discs touch which.
    touching: Touching,
}

impl SleepState {
    /// Whether disc `k` is asleep at this moment of the step: asleep at its start and not
    /// woken since.
    #[inline]
    pub(super) fn asleep_now(&self, k: usize, d: &Discs) -> bool {
        d.is_asleep(k) && !self.woken.get(k).copied().unwrap_or(false)
    }

    /// Clear the last step's woken discs, for a step of `n` discs.
    pub(super) fn reset_woken(&mut self, n: usize) {
        for &k in &self.woken_list {
            self.woken[k as usize] = false;
        }
        self.woken_list.clear();
        self.woken.resize(n, false);
    }

    /// Mark disc `k` woken in this step (it must be asleep now), counting it in `stats`.
    pub(super) fn mark_woken(&mut self, k: usize, stats: &mut ContactStats) {
        self.woken[k] = true;
        self.woken_list.push(k as u32);
        stats.woken += 1;
    }

    /// Forget which discs touch which, after the discs were renumbered.
    pub(super) fn forget_touching(&mut self) {
        self.touching.built_for = 0;
    }

    /// A sleeping disc of `discs` struck at `approach` along the contact normal: above the
    /// wake speed it wakes now, with its contact network (left in
    /// [`SleepState::woken_network`], all counted in the stage's stats); slower, it is an
    /// obstacle of infinite mass, returned.
    pub(super) fn wake_or_obstacle(
        &mut self,
        (law, stats): (&ContactLaw, &mut ContactStats),
        discs: [usize; 2],
        approach: f64,
        d: &Discs,
        dynamics: &impl Dynamics,
    ) -> Option<usize> {
        let k = discs.into_iter().find(|&k| self.asleep_now(k, d))?;
        if approach <= law.wake_speed_m_s {
            return Some(k);
        }
        let network = self.wake_network(k, d, dynamics, law.sleep_speed_m_s);
        self.mark_woken(k, stats);
        for &w in &network {
            self.mark_woken(w, stats);
        }
        self.woken_network = network;
        None
    }

    /// The sleeping discs a blow to the sleeping disc `struck` wakes with it: those in
    /// contact with it, and theirs, out to [`WAKE_DEPTH`] contacts, in the order found.
    /// `struck` itself is not listed. None is marked woken here.
    pub(super) fn wake_network(
        &mut self,
        struck: usize,
        d: &Discs,
        dynamics: &impl Dynamics,
        sleep_speed_m_s: f64,
    ) -> Vec<usize> {
        self.place_if_renumbered(d, dynamics);
        let mut found = vec![struck];
        let mut layer = vec![struck];
        for _ in 0..WAKE_DEPTH {
            let mut next = Vec::new();
            for &a in &layer {
                let gap_m = support_gap_m((a, d.pos_m[a]), d, dynamics, sleep_speed_m_s);
                for b in self.touching.near(a, d) {
                    if self.asleep_now(b, d) && !found.contains(&b) && gap(a, b, d) <= gap_m {
                        found.push(b);
                        next.push(b);
                    }
                }
            }
            layer = next;
        }
        found.remove(0);
        found
    }

    /// Whether disc `k` is supported: the force on it at rest is held by walls and by the
    /// discs in contact for which `holds_up` is true (see the module docs). Always with no
    /// force on it.
    fn supported(
        &self,
        k: usize,
        d: &Discs,
        dynamics: &impl Dynamics,
        sleep_speed_m_s: f64,
        holds_up: impl Fn(usize) -> bool,
    ) -> bool {
        self.supported_at((k, d.pos_m[k]), d, dynamics, sleep_speed_m_s, holds_up)
    }

    /// Whether disc `k` at `p` is supported (see [`SleepState::supported`]).
    fn supported_at(
        &self,
        (k, p): (usize, DVec2),
        d: &Discs,
        dynamics: &impl Dynamics,
        sleep_speed_m_s: f64,
        holds_up: impl Fn(usize) -> bool,
    ) -> bool {
        let body = d.body(k);
        let Some(against) = (-dynamics.rest_acceleration_m_s2(p, body)).try_normalize() else {
            return true;
        };
        let gap_m = support_gap_m((k, p), d, dynamics, sleep_speed_m_s);
        let rect = dynamics.box_m();
        let r = body.radius_m;
        let mut normals: Vec<DVec2> = Vec::new();
        for (clearance, normal) in [
            (p.x - r, DVec2::X),
            (rect.width_m - p.x - r, DVec2::NEG_X),
            (p.y - r, DVec2::Y),
            (rect.height_m - p.y - r, DVec2::NEG_Y),
        ] {
            if clearance <= gap_m {
                normals.push(normal);
            }
        }
        for b in self.touching.near_at(k, p) {
            if holds_up(b) && gap_from((p, r), b, d) <= gap_m {
                if let Some(n) = (p - d.pos_m[b]).try_normalize() {
                    normals.push(n);
                }
            }
        }
        holds(against, &normals)
    }

    /// Place the discs in [`Touching`] again if they were renumbered since it was built, for
    /// the event stage's questions in the middle of a step. Sleeping discs stay where the last
    /// build saw them, and only sleepers are asked about.
    fn place_if_renumbered(&mut self, d: &Discs, dynamics: &impl Dynamics) {
        if self.touching.built_for != d.len() {
            self.touching.build(d, dynamics.box_m());
        }
    }

    /// Whether disc `k`, at `p` in the middle of a step, rests on supports at rest there: the
    /// walls and the discs asleep now hold the force on it (see [`SleepState::supported`]).
    /// The event stage asks it of a disc that strikes a sleeping one, to settle it
    /// ([`ContactLaw::settles`]).
    pub(super) fn rests_on_sleepers(
        &mut self,
        (k, p): (usize, DVec2),
        law: &ContactLaw,
        d: &Discs,
        dynamics: &impl Dynamics,
    ) -> bool {
        self.place_if_renumbered(d, dynamics);
        self.supported_at((k, p), d, dynamics, law.sleep_speed_m_s, |b| {
            self.asleep_now(b, d)
        })
    }

    /// The end of a step's sleeping: the discs woken in it are awake from now on; a sleeping
    /// disc left unsupported by them wakes, and so on; then every awake disc that was slow
    /// over the whole step (`start_v` at its start, `d` at its end) and is supported falls
    /// asleep, by the sleep rule of `rule`, counted in `stats`. Returns the kinetic energy the
    /// discs that fell asleep had, which goes into E_diss; [`SleepState::fell_asleep`] lists
    /// them.
    pub(super) fn settle(
        &mut self,
        (rule, stats): (&ContactLaw, &mut ContactStats),
        start: &StepStart<'_>,
        d: &mut Discs,
        dynamics: &impl Dynamics,
    ) -> f64 {
        self.fell_asleep.clear();
        if !rule.sleeps() && self.woken_list.is_empty() && !d.asleep.contains(&true) {
            return 0.0;
        }
        if self.woken_list.is_empty() && !d.asleep.contains(&false) {
            // Every disc asleep and none woken: no disc moved, so none overlaps, loses its
            // support or falls asleep, and the touching discs need not be found.
            return 0.0;
        }
        self.touching.build(d, dynamics.box_m());
        self.wake_the_unsupported(rule, stats, d, dynamics);
        if !rule.sleeps() {
            return 0.0;
        }
        self.fall_asleep(rule, stats, start, d, dynamics)
    }

    /// The discs woken in the step are awake from now on; a sleeping disc that an awake one
    /// overlaps wakes, and so does one left unsupported, up the pile, each counted in
    /// `stats`.
    fn wake_the_unsupported(
        &mut self,
        rule: &ContactLaw,
        stats: &mut ContactStats,
        d: &mut Discs,
        dynamics: &impl Dynamics,
    ) {
        let v_sleep = rule.sleep_speed_m_s;
        let mut woken = std::mem::take(&mut self.woken_list);
        for &k in &woken {
            d.asleep[k as usize] = false;
            self.woken[k as usize] = false;
        }
        // A sleeping disc that an awake one overlaps wakes, so the two part by velocity as
        // free discs do (an immovable disc would trap it).
        for a in 0..d.len() {
            if d.asleep[a] {
                continue;
            }
            let trapped: Vec<usize> = self
                .touching
                .near(a, d)
                .filter(|&b| d.asleep[b] && overlaps(a, b, d))
                .collect();
            for b in trapped {
                d.asleep[b] = false;
                stats.woken_unsupported += 1;
                woken.push(b as u32);
            }
        }
        // Sleeping discs that lost their support wake, at rest, up the pile.
        let mut work = woken;
        while let Some(a) = work.pop() {
            let lost: Vec<usize> = self
                .touching
                .near(a as usize, d)
                .filter(|&b| {
                    d.asleep[b] && !self.supported(b, d, dynamics, v_sleep, |c| d.asleep[c])
                })
                .collect();
            for b in lost {
                if d.asleep[b] {
                    d.asleep[b] = false;
                    stats.woken_unsupported += 1;
                    work.push(b as u32);
                }
            }
        }
        self.woken.fill(false);
    }

    /// Every awake disc that was slow over the whole step (`start` at its start, `d` at its
    /// end) and is held up falls asleep, counted in `stats`. Returns the kinetic energy they
    /// had.
    fn fall_asleep(
        &mut self,
        rule: &ContactLaw,
        stats: &mut ContactStats,
        start: &StepStart<'_>,
        d: &mut Discs,
        dynamics: &impl Dynamics,
    ) -> f64 {
        let v_sleep = rule.sleep_speed_m_s;
        // The slow discs, less each that the walls, the sleeping discs and the other slow ones
        // do not hold up, until every one left is held: a cluster whose discs hold each other
        // up (an arch) falls asleep at once.
        let (v_max, v_wake) = (v_sleep, rule.wake_speed_m_s);
        let moved_max_m = v_max * dynamics.dt_s();
        let slow: Vec<usize> = (0..d.len())
            .filter(|&k| {
                !d.asleep[k]
                    && (d.pos_m[k] - start.pos_m[k]).length() <= moved_max_m
                    && start.vel_m_s[k].length() <= v_wake
                    && d.vel_m_s[k].length() <= v_wake
                    && (d.spin_of(k).angular_velocity_rad_s * d.radius_m[k]).abs() <= v_max
                    && !self.touching.near(k, d).any(|b| overlaps(k, b, d))
            })
            .collect();
        let mut falling_mark = vec![false; d.len()];
        for &k in &slow {
            falling_mark[k] = true;
        }
        let mut work = slow.clone();
        while let Some(k) = work.pop() {
            if !falling_mark[k] {
                continue;
            }
            let held = self.supported(k, d, dynamics, v_sleep, |b| d.asleep[b] || falling_mark[b]);
            if !held {
                falling_mark[k] = false;
                work.extend(self.touching.near(k, d).filter(|&b| falling_mark[b]));
            }
        }
        let falling: Vec<usize> = slow.into_iter().filter(|&k| falling_mark[k]).collect();
        let mut kinetic_j_total = 0.0;
        for k in falling {
            kinetic_j_total += kinetic_j(d.mass_kg[k], d.vel_m_s[k]);
            d.vel_m_s[k] = DVec2::ZERO;
            if let Some(spin) = d.spin.get_mut(k) {
                kinetic_j_total += crate::contact::friction::rotational_j(
                    d.mass_kg[k],
                    d.radius_m[k],
                    spin.angular_velocity_rad_s,
                );
                spin.angular_velocity_rad_s = 0.0;
            }
            d.asleep[k] = true;
            self.fell_asleep.push(k as u32);
        }
        stats.fell_asleep += self.fell_asleep.len() as u64;
        kinetic_j_total
    }

    /// The discs that fell asleep at the end of the last step ([`SleepState::settle`]).
    #[must_use]
    pub fn fell_asleep(&self) -> &[u32] {
        &self.fell_asleep
    }
}

/// How close to touching a support must be for disc `k`: [`SUPPORT_GAP_PER_HOP`] hop
/// heights at the sleep speed under the force at rest there, at most
/// [`MAX_SUPPORT_GAP_PER_RADIUS`] of its radius.
fn support_gap_m(
    (k, p): (usize, DVec2),
    d: &Discs,
    dynamics: &impl Dynamics,
    sleep_speed_m_s: f64,
) -> f64 {
    let a = dynamics.rest_acceleration_m_s2(p, d.body(k)).length();
    let cap = MAX_SUPPORT_GAP_PER_RADIUS * d.radius_m[k];
    if a > 0.0 {
        (SUPPORT_GAP_PER_HOP * sleep_speed_m_s.powi(2) / (2.0 * a)).min(cap)
    } else {
        cap
    }
}

/// Where every disc was when the sleep pass last looked, in a uniform grid: which discs a
/// disc touches, found from the positions alone, so that whether a disc sleeps never depends
/// on how the neighbour list was kept. Sleeping discs do not move, so between two builds their
/// entries stay right; an awake disc's may not, and the event stage asks only about sleepers.
#[derive(Clone, Debug, Default, serde::Serialize, serde::Deserialize)]
pub(crate) struct Touching {
    /// The cell side, in metres: at least 2·R_max·(1 + [`MAX_SUPPORT_GAP_PER_RADIUS`]), so a
    /// disc's touching discs lie in the 3 × 3 cells around its own.
    cell_m: f64,
    /// Cells across.
    cols: usize,
    /// Cells up.
    rows: usize,
    /// Where each cell's discs start in `index` (one more entry than cells).
    start: Vec<u32>,
    /// The discs, cell by cell.
    index: Vec<u32>,
    /// For how many discs it was built; 0 when it must be built again (the discs were
    /// renumbered).
    pub(crate) built_for: usize,
}

impl Touching {
    /// Put every disc of `d` in the grid over `rect`, at its position now.
    fn build(&mut self, d: &Discs, rect: crate::contact::walls::Rect) {
        let n = d.len();
        let r_max = d.radius_m.iter().copied().fold(0.0, f64::max);
        // At most about 2N cells, whatever the box: a large box only makes the cells wider.
        let by_area = (rect.width_m * rect.height_m / (2.0 * n.max(1) as f64)).sqrt();
        self.cell_m = (2.0 * r_max * (1.0 + MAX_SUPPORT_GAP_PER_RADIUS))
            .max(by_area)
            .max(f64::MIN_POSITIVE);
        self.cols = ((rect.width_m / self.cell_m).ceil() as usize).max(1);
        self.rows = ((rect.height_m / self.cell_m).ceil() as usize).max(1);
        let cells = self.cols * self.rows;
        self.start.clear();
        self.start.resize(cells + 1, 0);
        let cell: Vec<usize> = d.pos_m.iter().map(|&p| self.cell_of(p)).collect();
        for &c in &cell {
            self.start[c + 1] += 1;
        }
        for c in 0..cells {
            self.start[c + 1] += self.start[c];
        }
        let mut fill: Vec<u32> = self.start[..cells].to_vec();
        self.index.clear();
        self.index.resize(n, 0);
        for (k, &c) in cell.iter().enumerate() {
            self.index[fill[c] as usize] = k as u32;
            fill[c] += 1;
        }
        self.built_for = n;
    }

    /// The cell of position `p_m`, clamped to the grid.
    fn cell_of(&self, p_m: DVec2) -> usize {
        let (cx, cy) = self.col_row(p_m);
        cy * self.cols + cx
    }

    /// The column and row of position `p_m`, clamped to the grid.
    fn col_row(&self, p_m: DVec2) -> (usize, usize) {
        let along =
            |x: f64, cells: usize| ((x / self.cell_m).floor().max(0.0) as usize).min(cells - 1);
        (along(p_m.x, self.cols), along(p_m.y, self.rows))
    }

    /// Every disc other than `k` in the 3 × 3 cells around disc `k`'s: a superset of the discs
    /// within [`MAX_SUPPORT_GAP_PER_RADIUS`] of its radius of touching it.
    fn near<'a>(&'a self, k: usize, d: &Discs) -> impl Iterator<Item = usize> + 'a {
        self.near_at(k, d.pos_m[k])
    }

    /// Every disc other than `k` in the 3 × 3 cells around position `p_m`.
    fn near_at(&self, k: usize, p_m: DVec2) -> impl Iterator<Item = usize> + '_ {
        let (cx, cy) = self.col_row(p_m);
        let (x0, x1) = (cx.saturating_sub(1), (cx + 1).min(self.cols - 1));
        let (y0, y1) = (cy.saturating_sub(1), (cy + 1).min(self.rows - 1));
        (y0..=y1)
            .flat_map(move |y| {
                let (a, b) = (
                    self.start[y * self.cols + x0] as usize,
                    self.start[y * self.cols + x1 + 1] as usize,
                );
                self.index[a..b].iter().map(|&j| j as usize)
            })
            .filter(move |&j| j != k)
    }
}

/// Whether discs `a` and `b` overlap by more than the contact stage's
/// [`OVERLAP_TOLERANCE`] of the smaller radius: a sleeping disc never does.
fn overlaps(a: usize, b: usize, d: &Discs) -> bool {
    -gap(a, b, d) > OVERLAP_TOLERANCE * d.radius_m[a].min(d.radius_m[b])
}

/// The gap between discs `a` and `b`, in metres (negative when they overlap).
fn gap(a: usize, b: usize, d: &Discs) -> f64 {
    gap_from((d.pos_m[a], d.radius_m[a]), b, d)
}

/// The gap between a disc of radius `r` at `p` and disc `b`, in metres.
fn gap_from((p, r): (DVec2, f64), b: usize, d: &Discs) -> f64 {
    (d.pos_m[b] - p).length() - (r + d.radius_m[b])
}

/// Whether contacts with these unit normals (each pointing from the support into the disc)
/// can hold a force pointing against `against`: `against` lies in their cone, which in the
/// plane means one normal along it, or two on either side of it less than half a turn apart.
fn holds(against: DVec2, normals: &[DVec2]) -> bool {
    if normals.iter().any(|n| n.dot(against) >= STRAIGHT_AGAINST) {
        return true;
    }
    normals.iter().any(|a| {
        a.perp_dot(against) > 0.0
            && normals
                .iter()
                .any(|b| against.perp_dot(*b) > 0.0 && a.perp_dot(*b) > 0.0)
    })
}

#[cfg(test)]
mod tests {
    //! The support test holds a disc at rest exactly when its contact normals can balance the
    //! force on it (a frictionless disc in the plane).
    use super::holds;
    use glam::DVec2;

    fn at(deg: f64) -> DVec2 {
        let (s, c) = deg.to_radians().sin_cos();
        DVec2::new(c, s)
    }

    #[test]
    fn contacts_hold_a_disc_only_when_the_force_lies_in_their_cone() {
        let up = DVec2::Y; // against gravity
        assert!(holds(up, &[DVec2::Y]), "the floor alone holds a disc");
        assert!(holds(up, &[at(60.0), at(120.0)]), "two discs below hold it");
        assert!(
            holds(up, &[DVec2::X, at(120.0)]),
            "a side wall and a disc below on the other side hold it"
        );
        assert!(!holds(up, &[]), "nothing holds a disc in mid-air");
        assert!(
            !holds(up, &[at(60.0)]),
            "one disc below to the side lets it roll off"
        );
        assert!(
            !holds(up, &[at(30.0), at(70.0)]),
            "two discs on the same side let it roll off"
        );
        assert!(
            !holds(up, &[DVec2::X, DVec2::NEG_X]),
            "two side walls do not hold it up"
        );
        assert!(
            !holds(up, &[at(-30.0), at(210.0)]),
            "discs above it do not hold it up"
        );
    }
}
