//! The neighbour list and its upkeep: the candidate pairs of the last build, the skins that
//! say how long they hold, the by-disc index of partners, and, under forces, the extra
//! partners of a disc whose path left the list's reach within a step.

use super::grid;
use super::settings::{SKIN_PER_MOVE, SKIN_PER_OWN_MOVE, SKIN_PER_RADIUS};
use crate::contact::walls::Rect;
use glam::DVec2;

/// How long a built list holds.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub(super) enum Skins {
    /// While every disc is within `skin_m / 2` of its anchor: without forces.
    #[default]
    Shared,
    /// While each disc k is within `own[k] / 2` of its anchor: under forces, each disc its
    /// own skin from its own move ([`SKIN_PER_OWN_MOVE`]), indexed by disc.
    Own(Vec<f64>),
}

/// The neighbour list: candidate pairs, and where the discs were when it was built.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Neighbours {
    /// Pairs of disc indices (lower first) within `skin_m` of touching at `anchor_m`.
    pub(super) pairs: Vec<[u32; 2]>,
    /// Disc positions when the list was built.
    pub(super) anchor_m: Vec<DVec2>,
    /// The common skin: every disc's with [`Skins::Shared`], the least with [`Skins::Own`].
    pub(super) skin_m: f64,
    /// How long the list holds.
    pub(super) skins: Skins,
    /// The box the list was built in.
    pub(super) box_m: Option<Rect>,
    /// Lists built so far: one per step would mean the skin buys nothing.
    pub builds: u64,
    /// Under forces, the least skin as a multiple of R_max; `None` for [`SKIN_PER_RADIUS`]
    /// (a pile that sleeps sets [`super::sleep::SKIN_PER_RADIUS_WHEN_SLEEPING`]).
    pub(super) skin_per_radius: Option<f64>,
    pub(super) grid: grid::Grid,
    /// The list by disc, built from `pairs` when first asked for after a change
    /// ([`Neighbours::partners`]): disc i's partners are `partner[partner_start[i]..
    /// partner_start[i + 1]]`, in list order. Empty when stale, and in a checkpoint, which
    /// builds it again from `pairs`.
    #[serde(skip)]
    pub(super) partner_start: Vec<u32>,
    #[serde(skip)]
    pub(super) partner: Vec<u32>,
}

impl Neighbours {
    /// List the pairs within the skin of touching at `anchor_m`, the start of a step in which
    /// no disc moves more than `moved_m`. With `own_moves`, the (start, end) positions of the
    /// step, each disc gets its own skin from its own move ([`SKIN_PER_OWN_MOVE`]).
    pub(super) fn rebuild(
        &mut self,
        anchor_m: &[DVec2],
        radius_m: &[f64],
        box_m: Rect,
        moved_m: f64,
        own_moves: Option<(&[DVec2], &[DVec2])>,
    ) {
        let r_max = radius_m.iter().copied().fold(0.0, f64::max);
        let mut own = match std::mem::take(&mut self.skins) {
            Skins::Own(own) => own,
            Skins::Shared => Vec::new(),
        };
        own.clear();
        let mut listed_own = Vec::new();
        if let Some((start_m, end_m)) = own_moves {
            self.skin_m = self.skin_per_radius.unwrap_or(SKIN_PER_RADIUS) * r_max;
            own.extend(
                start_m
                    .iter()
                    .zip(end_m)
                    .map(|(a, b)| self.skin_m.max(SKIN_PER_OWN_MOVE * (*b - *a).length())),
            );
            listed_own.extend(own.iter().map(|&s| listed(s)));
            self.skins = Skins::Own(own);
        } else {
            self.skin_m = (SKIN_PER_RADIUS * r_max).max(SKIN_PER_MOVE * moved_m);
        }
        let listed_skin_m = self.listed_skin_m();
        let skins = if own_moves.is_some() {
            grid::Skins::Own(listed_skin_m, &listed_own)
        } else {
            grid::Skins::Shared(listed_skin_m)
        };
        self.grid.build(anchor_m, radius_m, box_m, skins);
        self.grid.pairs_within(&mut self.pairs);
        self.anchor_m.clear();
        self.anchor_m.extend_from_slice(anchor_m);
        self.box_m = Some(box_m);
        self.builds += 1;
        self.partner_start.clear();
    }

    /// The skin the pairs are listed with: a hair wider than the validity test, so rounding
    /// never drops a pair.
    pub(super) fn listed_skin_m(&self) -> f64 {
        listed(self.skin_m)
    }

    /// Disc `k`'s skin as the last build listed its pairs with it (the grid's).
    pub(super) fn listed_skin_of(&self, k: usize) -> f64 {
        listed(self.skin_of(k))
    }

    /// Half the skin disc `k` may stray from its anchor before the list must be rebuilt.
    #[must_use]
    pub fn half_skin_m(&self, k: usize) -> f64 {
        Self::half_skin(self.skin_of(k))
    }

    /// Disc `k`'s skin: its own, or the common one.
    fn skin_of(&self, k: usize) -> f64 {
        match &self.skins {
            Skins::Own(own) => own.get(k).copied().unwrap_or(self.skin_m),
            Skins::Shared => self.skin_m,
        }
    }

    /// Each disc's own skin, by disc, when the list has them.
    #[must_use]
    pub(super) fn own_skins(&self) -> Option<&[f64]> {
        match &self.skins {
            Skins::Own(own) => Some(own),
            Skins::Shared => None,
        }
    }

    /// How far a disc with this skin may stray from its anchor: half of it.
    pub(super) fn half_skin(skin_m: f64) -> f64 {
        0.5 * skin_m
    }

    /// Discs of the last build whose own skin is wider than the common one.
    #[must_use]
    pub fn wide_discs(&self) -> usize {
        self.grid.wide_len()
    }

    /// Pairs in the list now.
    #[must_use]
    pub fn len(&self) -> usize {
        self.pairs.len()
    }

    /// Whether the list is empty.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.pairs.is_empty()
    }

    /// Every disc listed with disc `i`, in list order: exactly i's partners in the pairs.
    /// The by-disc index is built on the first call after the list changed, in O(pairs), so
    /// a step without contacts pays nothing for it.
    pub fn partners(&mut self, i: usize) -> &[u32] {
        self.index_partners();
        let (lo, hi) = (self.partner_start[i], self.partner_start[i + 1]);
        &self.partner[lo as usize..hi as usize]
    }

    /// Build the by-disc index of the pairs ([`Neighbours::partners`]) unless it is current.
    pub(super) fn index_partners(&mut self) {
        let n = self.grid.order().len();
        if self.partner_start.len() != n + 1 {
            self.index_by_disc(n);
        }
    }

    /// Build the by-disc index of the pairs for `n` discs (counting sort).
    fn index_by_disc(&mut self, n: usize) {
        let start = &mut self.partner_start;
        start.clear();
        start.resize(n + 1, 0);
        for &[i, j] in &self.pairs {
            start[i as usize + 1] += 1;
            start[j as usize + 1] += 1;
        }
        for k in 0..n {
            start[k + 1] += start[k];
        }
        let mut fill = start[..n].to_vec();
        self.partner.clear();
        self.partner.resize(2 * self.pairs.len(), 0);
        for &[i, j] in &self.pairs {
            self.partner[fill[i as usize] as usize] = j;
            fill[i as usize] += 1;
            self.partner[fill[j as usize] as usize] = i;
            fill[j as usize] += 1;
        }
    }
}

/// A skin as the pairs are listed with it: a hair wider than the validity test, so rounding
/// never drops a pair.
pub(super) fn listed(skin_m: f64) -> f64 {
    skin_m * (1.0 + 1e-9) + f64::MIN_POSITIVE
}

/// Pairs the neighbour list does not hold that the current step must test: each disc whose
/// path left the list's reach, with every disc it may meet there
/// ([`super::detect::Detection::check_in_reach`]). Kept by disc as linked lists in flat arrays, newest
/// first, so a step without strays pays nothing and the lists clear in the time they took to
/// fill.
#[derive(Clone, Debug, Default, serde::Serialize, serde::Deserialize)]
pub(super) struct ExtraPartners {
    /// Per disc: its newest entry in `link`, or [`ExtraPartners::END`].
    head: Vec<u32>,
    /// Entries: the partner, and the disc's next (older) entry.
    link: Vec<(u32, u32)>,
    /// The discs with entries in the current step.
    touched: Vec<u32>,
}

impl ExtraPartners {
    /// The end of a disc's list.
    const END: u32 = u32::MAX;

    /// Drop every entry, for a step of `n` discs.
    pub(super) fn reset(&mut self, n: usize) {
        crate::dynamics::store::unmark(&mut self.head, &mut self.touched, Self::END, n);
        self.link.clear();
    }

    /// Disc `k`'s newest entry, to walk its list with [`ExtraPartners::entry`].
    pub(super) fn first(&self, k: usize) -> u32 {
        self.head[k]
    }

    /// Entry `e`: the partner and the next entry; `None` at the end of the list.
    pub(super) fn entry(&self, e: u32) -> Option<(u32, u32)> {
        self.link.get(e as usize).copied()
    }

    /// Pair `a` and `b` both ways, unless they are paired already.
    pub(super) fn add(&mut self, a: u32, b: u32) {
        let mut e = self.head[a as usize];
        while let Some((p, next)) = self.entry(e) {
            if p == b {
                return;
            }
            e = next;
        }
        for (x, y) in [(a, b), (b, a)] {
            let head = &mut self.head[x as usize];
            if *head == Self::END {
                self.touched.push(x);
            }
            self.link.push((y, *head));
            *head = (self.link.len() - 1) as u32;
        }
    }
}
