//! Detection: which pairs may touch in a step. Each disc's reach for the cheap rejection,
//! the neighbour list kept or built again, the discs whose paths left the list's reach and
//! their extra partners, and the swept test of every pair (see [`crate::contact::collide`]).

use super::neighbours::{ExtraPartners, Neighbours};
use super::settings::CONTACT_SLOP;
pub(super) use super::swept::Near;
use super::swept::{test_pairs, PairTest};
use super::swept::{Candidate, Contact};
use crate::contact::walls::Rect;
use crate::dynamics::store::Discs;
use crate::parallel::{self, CHUNK};
use glam::DVec2;

/// What detection keeps from step to step: the neighbour list, and the room of its per-step
/// tables. The contact stage's response reads what it found.
#[derive(Clone, Debug, Default, serde::Serialize, serde::Deserialize)]
pub(super) struct Detection {
    /// The neighbour list and its grid.
    pub(super) neighbours: Neighbours,
    /// What the cheap rejection reads of each disc (set for every disc as each step's
    /// detection starts: not in a checkpoint).
    #[serde(skip)]
    pub(super) near: Vec<Near>,
    /// Without forces: the step's contacts from the swept test, with the normals and times
    /// the impulses use (found afresh every step: not in a checkpoint).
    #[serde(skip)]
    pub(super) found: Vec<Contact>,
    /// Under forces: the pairs the event stage looks at closer, which finds each pair's own
    /// contact time and normal (found afresh every step: not in a checkpoint).
    #[serde(skip)]
    pub(super) candidates: Vec<Candidate>,
    /// Per disc, whether it may have met a wall in the step (worlds with forces only; marked
    /// afresh every step: not in a checkpoint).
    #[serde(skip)]
    pub(super) kinked: Vec<bool>,
    /// The discs whose path in the current step left the region the list vouches for, in the
    /// order they left it (a disc once per path that left it).
    strays: Vec<u32>,
    /// The pairs the current step tests that the list does not hold.
    pub(super) extra: ExtraPartners,
}

/// A disc's path through part of a step: from `from_m` to `to_m`, bowing out from that chord
/// by at most `curve_m`.
#[derive(Clone, Copy, Debug)]
pub(super) struct PathBound {
    /// Where the path starts.
    pub(super) from_m: DVec2,
    /// Where it ends.
    pub(super) to_m: DVec2,
    /// How far it may bow out from its chord ([`curve_m`]).
    pub(super) curve_m: f64,
}

/// How the discs moved in the step, as the broadphase sees it: the contact stage's mode.
#[derive(Clone, Copy, Debug)]
pub(super) enum Paths<'a> {
    /// Straight lines, without forces: each path is its chord.
    Straight,
    /// Curved under forces: the step's start velocities and its length bound how far each
    /// path bows out from its chord.
    Curved {
        /// Velocities at the start of the step.
        start_v: &'a [DVec2],
        /// The step's length, in seconds.
        dt_s: f64,
        /// The most discs, as a fraction of all, whose partners are searched for in the
        /// grid when their paths leave the list's reach
        /// ([`super::ContactSettings::stray_search_limit`]); more, and the list is built again.
        stray_limit: f64,
    },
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

/// The per-disc pass of detection over every disc, from `start_m` on `paths` to `d`'s
/// positions: each disc's reach for the cheap rejection into `near_all`, and the largest
/// displacement, the largest distance from the list's anchor (one skin for all) and the discs
/// whose paths left the list's reach (own skins), against `reach`.
fn scan(
    near_all: &mut Vec<Near>,
    (start_m, paths): (&[DVec2], Paths<'_>),
    d: &Discs,
    reach: Option<Reach<'_>>,
) -> Scanned {
    let n = d.len();
    near_all.resize(n, Near::default());
    let parts = parallel::map_ordered(n, near_all.chunks_mut(CHUNK).enumerate(), |(c, near)| {
        let r = c * CHUNK..c * CHUNK + near.len();
        let first = r.start;
        let (start_k, end_k) = (&start_m[r.clone()], &d.pos_m[r.clone()]);
        let radius_k = &d.radius_m[r.clone()];
        let anchor_k = reach.map(|reach| reach.part(r.clone()));
        match paths {
            // Straight paths (the force-free gas): nothing to add, and no branch.
            Paths::Straight => {
                scan_chunk(first, (start_k, end_k, radius_k), anchor_k, |_| 0.0, near)
            }
            Paths::Curved { start_v, dt_s, .. } => {
                let (v0, v1) = (&start_v[r.clone()], &d.vel_m_s[r]);
                let curve = |k: usize| curve_m(v1[k] - v0[k], dt_s);
                scan_chunk(first, (start_k, end_k, radius_k), anchor_k, curve, near)
            }
        }
    });
    parts.into_iter().fold(Scanned::default(), Scanned::merge)
}

/// What the per-disc pass of detection found, over some discs or all of them.
#[derive(Clone, Debug, Default, PartialEq)]
struct Scanned {
    /// The largest displacement in the step, in metres.
    moved_m: f64,
    /// The largest distance from the list's anchor (one skin for all), in metres.
    drift_m: f64,
    /// The discs whose paths left the list's reach (own skins), in disc order.
    strays: Vec<u32>,
}

impl Scanned {
    /// This pass and the next chunk's, in disc order.
    fn merge(mut self, next: Scanned) -> Scanned {
        self.strays.extend(next.strays);
        Scanned {
            moved_m: self.moved_m.max(next.moved_m),
            drift_m: self.drift_m.max(next.drift_m),
            strays: self.strays,
        }
    }
}

/// Per-chunk results of the per-disc pass over the discs from `first`: largest displacement
/// in the step, largest distance from the list's anchor (one skin for all), and (own skins)
/// the discs whose paths left the list's reach, by the test of [`Detection::check_in_reach`].
fn scan_chunk(
    first: usize,
    (start_m, end_m, radius_m): (&[DVec2], &[DVec2], &[f64]),
    reach: Option<Reach<'_>>,
    curve_m: impl Fn(usize) -> f64,
    near: &mut [Near],
) -> Scanned {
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
    Scanned {
        moved_m: moved2.sqrt(),
        drift_m: drift2.sqrt(),
        strays,
    }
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

impl Detection {
    /// The step's pairs on straight paths (no force), from `start_m` to `d`'s positions in
    /// the box `rect`: its contacts, into [`Detection::found`].
    pub(super) fn detect(&mut self, start_m: &[DVec2], d: &Discs, rect: Rect) {
        self.detect_curved(start_m, Paths::Straight, d, rect);
    }

    /// [`Detection::detect`], with the reach of each disc widened for the curvature of its
    /// path when the paths are curved; then the pairs go into [`Detection::candidates`].
    /// Returns how many strayed paths had their partners searched for in the grid.
    pub(super) fn detect_curved(
        &mut self,
        start_m: &[DVec2],
        paths: Paths<'_>,
        d: &Discs,
        rect: Rect,
    ) -> u64 {
        let n = d.len();
        let nb = &mut self.neighbours;
        let anchored = nb.anchor_m.len() == n && nb.box_m == Some(rect);
        let reach = anchored.then(|| match nb.own_skins() {
            None => Reach::Shared(&nb.anchor_m),
            Some(own) => Reach::Own(&nb.anchor_m, own),
        });
        let Scanned {
            moved_m,
            drift_m,
            strays,
        } = scan(&mut self.near, (start_m, paths), d, reach);
        self.kinked.clear();
        if let Paths::Curved { dt_s, .. } = paths {
            self.mark_kinked(d, rect, dt_s);
        }
        let nb = &mut self.neighbours;
        let own_skins = nb.own_skins().is_some();
        let strayed = if own_skins {
            !strays.is_empty()
        } else {
            2.0 * drift_m > nb.skin_m
        };
        if let Paths::Curved {
            start_v,
            dt_s,
            stray_limit,
        } = paths
        {
            self.reset_extra_partners(n);
            // The scan collects strays only against own skins, which every list built under
            // forces has; a list built without forces (a world given forces since) is built
            // again.
            let limit = (stray_limit * n as f64).ceil();
            if anchored && strayed && own_skins && strays.len() as f64 <= limit {
                self.search_strays(&strays, (start_m, start_v, dt_s), d);
                self.test_listed(start_m, d, paths);
                self.test_extra_pairs(start_m, d);
                return strays.len() as u64;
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
        0
    }

    /// The strayed discs' partners along their paths of this step (from `start_m` with
    /// velocities `start_v`, over `dt_s`, to `d`'s positions), found in the last build's grid
    /// as extra partners for the step.
    fn search_strays(
        &mut self,
        strays: &[u32],
        (start_m, start_v, dt_s): (&[DVec2], &[DVec2], f64),
        d: &Discs,
    ) {
        for &k in strays {
            let k = k as usize;
            let path = PathBound {
                from_m: start_m[k],
                to_m: d.pos_m[k],
                curve_m: curve_m(d.vel_m_s[k] - start_v[k], dt_s),
            };
            self.find_extra_partners(k, path, d);
        }
    }

    /// Which discs may have met a wall in a step of `dt_s` in the box `rect`: their paths are
    /// not the swept test's chords.
    fn mark_kinked(&mut self, d: &Discs, rect: Rect, dt_s: f64) {
        let Rect { width_m, height_m } = rect;
        let near = &self.near;
        self.kinked.extend((0..d.len()).map(|k| {
            if d.is_asleep(k) {
                return false; // it stays where it is
            }
            let margin = near[k].reach_m + d.vel_m_s[k].length() * dt_s;
            let p = near[k].end_m;
            p.x < margin || p.y < margin || p.x > width_m - margin || p.y > height_m - margin
        }));
    }

    /// The swept test of every pair of extra partners ([`Detection::extra_pairs`]), after
    /// the listed ones: what the list would have found with these discs listed.
    fn test_extra_pairs(&mut self, start_m: &[DVec2], d: &Discs) {
        let pairs = self.extra_pairs();
        let mut out = std::mem::take(&mut self.candidates);
        test_pairs(&pairs, (&self.near, &self.kinked), start_m, d, &mut out);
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
                test_pairs(chunk, (near, kinked), start_m, d, &mut v);
                v
            });
        out.clear();
        for v in parts {
            out.extend(v);
        }
    }
}

impl Detection {
    /// Whether disc `k`'s new segment, bounded by `path`, leaves the region the list vouches
    /// for; if so its partners along it that the list does not hold are found
    /// ([`Detection::find_extra_partners`]).
    pub(super) fn check_in_reach(&mut self, k: usize, path: PathBound, d: &Discs) -> bool {
        let leaves = self.leaves_reach(k, path);
        if leaves {
            self.find_extra_partners(k, path, d);
        }
        leaves
    }

    /// Whether disc `k`'s path leaves the region the list vouches for: within half its skin
    /// of its anchor.
    fn leaves_reach(&self, k: usize, path: PathBound) -> bool {
        let nb = &self.neighbours;
        nb.anchor_m.get(k).is_some_and(|&anchor_m| {
            farthest_m(anchor_m, path.from_m, path.to_m, path.curve_m) > nb.half_skin_m(k)
        })
    }

    /// For disc `k`'s path that leaves the list's reach ([`Detection::leaves_reach`]): find
    /// the discs it may meet that the list does not pair with it, and keep them as extra
    /// partners for the rest of the step.
    ///
    /// A disc b that stays within half its skin of its anchor can touch the path only if
    /// its anchor is within R_k + R_b (+ slop) + skin_b/2 of the path, which lies within
    /// half the chord plus the curve term of the chord's midpoint: the grid of the last build,
    /// which holds every anchor, gives those discs. A disc that has strayed too is paired with
    /// k when the bounds of their current paths meet; a later stray path of either is
    /// searched again.
    fn find_extra_partners(&mut self, k: usize, path: PathBound, d: &Discs) {
        let PathBound {
            from_m,
            to_m,
            curve_m,
        } = path;
        let nb = &self.neighbours;
        let anchor_m = nb.anchor_m[k];
        let radius_m = d.radius_m[k];
        let skin_k_m = nb.listed_skin_of(k);
        let is_listed = |pos_m: DVec2, r_m: f64, skin_m: f64| {
            super::grid::within_skins((anchor_m, radius_m, skin_k_m), (pos_m, r_m, skin_m))
        };
        let extra = &mut self.extra;
        nb.grid.for_each_in_reach_of_path(
            0.5 * (from_m + to_m),
            0.5 * (to_m - from_m).length() + curve_m,
            radius_m,
            |j, pos_m, r_m, skin_m| j as usize == k || is_listed(pos_m, r_m, skin_m),
            |j| extra.add(k as u32, j),
        );
        let near_k = self.near[k];
        for &b in &self.strays {
            let b = b as usize;
            if b == k || is_listed(nb.anchor_m[b], d.radius_m[b], nb.listed_skin_of(b)) {
                continue;
            }
            if near_k.may_meet(self.near[b]) {
                extra.add(k as u32, b as u32);
            }
        }
        self.strays.push(k as u32);
    }

    /// Drop the last step's extra partners and strays, for a step of `n` discs.
    fn reset_extra_partners(&mut self, n: usize) {
        self.extra.reset(n);
        self.strays.clear();
    }

    /// Every pair of the current step's extra partners, each once as (lower, higher), in
    /// the order the strays left the list's reach.
    fn extra_pairs(&self) -> Vec<[u32; 2]> {
        let mut pairs = Vec::new();
        for &k in &self.strays {
            let mut e = self.extra.first(k as usize);
            while let Some((b, next)) = self.extra.entry(e) {
                pairs.push([k.min(b), k.max(b)]);
                e = next;
            }
        }
        pairs.sort_unstable();
        pairs.dedup();
        pairs
    }
}
