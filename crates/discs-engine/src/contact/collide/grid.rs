//! The broadphase's uniform grid, built by counting sort in O(N): it lists every pair of discs
//! within a cutoff of touching, for the neighbour list ([`super::Neighbours`]).
//!
//! Positions and radii are copied into cell order when the grid is built, so the pair tests
//! read contiguous memory rather than jumping through the disc arrays. Pairs are enumerated in
//! bands of cell rows, in parallel; each band's pairs are kept in band order, so the result
//! does not depend on the number of threads.
//!
//! Each disc may carry its own skin ([`Skins::Own`]): a pair is listed when its gap is at most
//! the mean of its two skins. The cells are sized for the common skin; the few discs with a
//! wider one are *wide*, left out of the 3×3 bands and given a scan of their own over as many
//! cells as their reach needs.

use crate::contact::walls::Rect;
use crate::parallel::{self, CHUNK};
use glam::DVec2;

/// The most cells along one side; coarser cells only cost more pair tests.
const MAX_CELLS_PER_SIDE: f64 = 65_536.0;
/// Cell rows per parallel band.
const ROWS_PER_BAND: usize = 16;

/// Discs bucketed into square cells of side `cell_m`, in row-major cell order.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Grid {
    cell_m: f64,
    cols: usize,
    rows: usize,
    /// `start[c]..start[c + 1]` are the sorted slots of cell c.
    start: Vec<u32>,
    fill: Vec<u32>,
    cell_of: Vec<u32>,
    /// Per sorted slot: the disc index, and its position and radius.
    index: Vec<u32>,
    slot: Vec<Slot>,
    /// The skin the cells are sized for: every disc's skin is at least this.
    base_skin_m: f64,
    /// The largest radius.
    max_radius_m: f64,
    /// The sorted slots of the discs whose skin is wider than `base_skin_m`, in slot order
    /// (so by cell row first).
    wide: Vec<u32>,
    /// The largest R·(1 + slop) + skin/2 of the wide discs: how far from its position a wide
    /// disc that stays within half its skin of it can reach, past the other disc's radius.
    wide_reach_m: f64,
}

/// The skins of a build: one for every disc, or each disc's own (indexed by disc), each at
/// least the first argument of [`Grid::build`]'s `skins`.
#[derive(Clone, Copy, Debug)]
pub enum Skins<'a> {
    /// Every disc has this skin, in metres.
    Shared(f64),
    /// The common skin, and each disc's own skin (≥ the common one), in metres.
    Own(f64, &'a [f64]),
}

/// What a pair test reads of one disc, kept together so it is one load.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
struct Slot {
    pos_m: DVec2,
    radius_m: f64,
    skin_m: f64,
}

impl Grid {
    /// Rebuild for discs at `pos_m` with radii `radius_m` and skins `skins` in a
    /// `width × height` box, with cells at least 2·R_max·(1 + slop) + the common skin wide.
    pub fn build(
        &mut self,
        pos_m: &[DVec2],
        radius_m: &[f64],
        Rect { width_m, height_m }: Rect,
        skins: Skins<'_>,
    ) {
        let r_max = radius_m.iter().copied().fold(0.0, f64::max);
        let base_skin_m = match skins {
            Skins::Shared(s) | Skins::Own(s, _) => s,
        };
        let min_cell_m =
            (2.0 * r_max * (1.0 + super::settings::CONTACT_SLOP) + base_skin_m) * (1.0 + 1e-9);
        self.base_skin_m = base_skin_m;
        self.max_radius_m = r_max;
        let side = width_m.max(height_m);
        self.cell_m = min_cell_m
            .max(side / MAX_CELLS_PER_SIDE)
            .max(f64::MIN_POSITIVE);
        self.cols = ((width_m / self.cell_m).floor() as usize).max(1);
        self.rows = ((height_m / self.cell_m).floor() as usize).max(1);
        let cells = self.cols * self.rows;
        let (cell_m, cols, rows) = (self.cell_m, self.cols, self.rows);
        let cell = |p: DVec2| {
            let cx = ((p.x / cell_m) as usize).min(cols - 1);
            let cy = ((p.y / cell_m) as usize).min(rows - 1);
            (cy * cols + cx) as u32
        };
        self.cell_of.clear();
        self.cell_of.resize(pos_m.len(), 0);
        parallel::map_ordered(
            pos_m.len(),
            self.cell_of.chunks_mut(CHUNK).zip(pos_m.chunks(CHUNK)),
            |(out, pos)| {
                for (c, p) in out.iter_mut().zip(pos) {
                    *c = cell(*p);
                }
            },
        );
        self.start.clear();
        self.start.resize(cells + 1, 0);
        for &c in &self.cell_of {
            self.start[c as usize + 1] += 1;
        }
        for c in 0..cells {
            self.start[c + 1] += self.start[c];
        }
        self.fill.clear();
        self.fill.extend_from_slice(&self.start[..cells]);
        let n = pos_m.len();
        self.index.resize(n, 0);
        self.slot.resize(n, Slot::default());
        for (i, &c) in self.cell_of.iter().enumerate() {
            let s = self.fill[c as usize] as usize;
            self.fill[c as usize] += 1;
            self.index[s] = i as u32;
            self.slot[s] = Slot {
                pos_m: pos_m[i],
                radius_m: radius_m[i],
                skin_m: match skins {
                    Skins::Shared(skin) => skin,
                    Skins::Own(_, own) => own[i],
                },
            };
        }
        self.wide.clear();
        self.wide_reach_m = 0.0;
        if let Skins::Own(..) = skins {
            for (s, slot) in self.slot.iter().enumerate() {
                if slot.skin_m > base_skin_m {
                    self.wide.push(s as u32);
                    self.wide_reach_m = self.wide_reach_m.max(
                        slot.radius_m * (1.0 + super::settings::CONTACT_SLOP) + 0.5 * slot.skin_m,
                    );
                }
            }
        }
    }

    /// Keep, in order, each pair of sorted slot a with a slot b of `bs` whose gap is at most
    /// the mean of their skins, writing them to `out` from index `kept` on, and return the new
    /// end of the kept pairs (`out` may hold more, past it). With `SKIP_WIDE`, a pair with a
    /// wide disc is left to that disc's own scan.
    ///
    /// Most of a 3×3 neighbourhood is out of reach, and which pairs are is unpredictable, so
    /// the test decides no branch: every pair is written, and only a kept one advances the end.
    #[inline]
    fn keep<const SKIP_WIDE: bool>(
        &self,
        a: usize,
        bs: std::ops::Range<usize>,
        out: &mut Vec<[u32; 2]>,
        mut kept: usize,
    ) -> usize {
        let sa = self.slot[a];
        if SKIP_WIDE && sa.skin_m > self.base_skin_m {
            return kept;
        }
        if out.len() < kept + bs.len() {
            out.resize((kept + bs.len()).max(2 * out.len()), [0, 0]);
        }
        let i = self.index[a];
        for b in bs {
            let sb = self.slot[b];
            let listed = (!SKIP_WIDE || sb.skin_m <= self.base_skin_m)
                & within_skins(
                    (sa.pos_m, sa.radius_m, sa.skin_m),
                    (sb.pos_m, sb.radius_m, sb.skin_m),
                );
            let j = self.index[b];
            out[kept] = [i.min(j), i.max(j)];
            kept += usize::from(listed);
        }
        kept
    }

    /// The pairs of the cell rows `rows`: each pair of the 3×3 neighbourhood once. Cells are
    /// row-major, so "this cell and the one to its right" and "the three cells above" are each
    /// one contiguous range of slots. Appended to `out`.
    fn band<const SKIP_WIDE: bool>(&self, rows: std::ops::Range<usize>, out: &mut Vec<[u32; 2]>) {
        let s = &self.start;
        let mut kept = out.len();
        for cy in rows {
            for cx in 0..self.cols {
                let c = cy * self.cols + cx;
                let (lo, hi) = (s[c] as usize, s[c + 1] as usize);
                if lo == hi {
                    continue;
                }
                let right_end = if cx + 1 < self.cols {
                    s[c + 2]
                } else {
                    s[c + 1]
                } as usize;
                for a in lo..hi {
                    kept = self.keep::<SKIP_WIDE>(a, a + 1..right_end, out, kept);
                }
                if cy + 1 < self.rows {
                    let row = (cy + 1) * self.cols;
                    let first = s[row + cx.saturating_sub(1)] as usize;
                    let last = s[row + (cx + 1).min(self.cols - 1) + 1] as usize;
                    for a in lo..hi {
                        kept = self.keep::<SKIP_WIDE>(a, first..last, out, kept);
                    }
                }
            }
        }
        out.truncate(kept);
    }

    /// Every pair (lower disc index first) whose gap |x_j − x_i| − (R_i + R_j)(1 + slop) is at
    /// most the mean of their skins, in a fixed order: the bands' pairs (by band, then cell,
    /// then slot), then each wide disc's in slot order.
    pub fn pairs_within(&self, out: &mut Vec<[u32; 2]>) {
        out.clear();
        let bands = self.rows.div_ceil(ROWS_PER_BAND);
        let band_rows = |b: usize| b * ROWS_PER_BAND..((b + 1) * ROWS_PER_BAND).min(self.rows);
        let skip_wide = !self.wide.is_empty();
        let found = parallel::map_ordered(self.index.len(), 0..bands, |b| {
            let mut v = Vec::new();
            if skip_wide {
                self.band::<true>(band_rows(b), &mut v);
            } else {
                self.band::<false>(band_rows(b), &mut v);
            }
            v
        });
        for v in found {
            out.extend(v);
        }
        for &a in &self.wide {
            self.wide_pairs(a as usize, out);
        }
    }

    /// The pairs of the wide disc in sorted slot `a`: every cell its reach can touch. A pair
    /// of two wide discs is taken by the scan of the wider one (of the higher disc index when
    /// the skins are equal), so each scan reaches only as far as its own skin needs, not as
    /// far as the widest skin of the build.
    fn wide_pairs(&self, a: usize, out: &mut Vec<[u32; 2]>) {
        let (sa, i) = (self.slot[a], self.index[a]);
        // Every partner's skin is at most this disc's, so their mean is too.
        let reach_m =
            (sa.radius_m + self.max_radius_m) * (1.0 + super::settings::CONTACT_SLOP) + sa.skin_m;
        self.for_each_near(sa.pos_m, reach_m, |j, pos_m, radius_m, skin_m| {
            let wide = skin_m > self.base_skin_m;
            if j == i || (wide && (skin_m, j) > (sa.skin_m, i)) {
                return;
            }
            if within_skins(
                (sa.pos_m, sa.radius_m, sa.skin_m),
                (pos_m, radius_m, skin_m),
            ) {
                out.push([i.min(j), i.max(j)]);
            }
        });
    }

    /// Call `f(j, pos_m, radius_m, skin_m)` for every disc j of the grid in the cells within
    /// `reach_m` of `pos_m` (a superset of the discs within it), with the position, radius and
    /// skin it was built with.
    fn for_each_near(&self, pos_m: DVec2, reach_m: f64, mut f: impl FnMut(u32, DVec2, f64, f64)) {
        if self.index.is_empty() {
            return;
        }
        let span = |p: f64, cells: usize| {
            self.cell_along(p - reach_m, cells)..=self.cell_along(p + reach_m, cells)
        };
        let (xs, ys) = (span(pos_m.x, self.cols), span(pos_m.y, self.rows));
        for y in ys {
            let row = y * self.cols;
            let first = self.start[row + xs.start()] as usize;
            let last = self.start[row + xs.end() + 1] as usize;
            for b in first..last {
                let sb = self.slot[b];
                f(self.index[b], sb.pos_m, sb.radius_m, sb.skin_m);
            }
        }
    }

    /// Every disc j of the grid that may touch a disc of radius `radius_m` on a path that
    /// stays within `extent_m` of `centre_m`, while j itself stays within half its skin of
    /// where the grid has it: every j within extent + (radius + R_j)·(1 + slop) + skin_j/2 of
    /// `centre_m` (a superset of the discs it can meet), except those for which
    /// `listed(j, pos_m, radius_m, skin_m)` holds. Calls `f(j)` for each: first the discs of
    /// the common skin in slot order, then the wide discs in slot order.
    pub fn for_each_in_reach_of_path(
        &self,
        centre_m: DVec2,
        extent_m: f64,
        radius_m: f64,
        mut listed: impl FnMut(u32, DVec2, f64, f64) -> bool,
        mut f: impl FnMut(u32),
    ) {
        let within = |pos_m: DVec2, r_m: f64, skin_m: f64| {
            let reach_m =
                extent_m + (radius_m + r_m) * (1.0 + super::settings::CONTACT_SLOP) + 0.5 * skin_m;
            (pos_m - centre_m).length_squared() <= reach_m * reach_m
        };
        let common_m = extent_m
            + (radius_m + self.max_radius_m) * (1.0 + super::settings::CONTACT_SLOP)
            + 0.5 * self.base_skin_m;
        self.for_each_near(centre_m, common_m, |j, pos_m, r_m, skin_m| {
            if skin_m <= self.base_skin_m
                && within(pos_m, r_m, skin_m)
                && !listed(j, pos_m, r_m, skin_m)
            {
                f(j);
            }
        });
        // Only the wide discs in the cell rows the widest of them could reach from: the wide
        // list is in slot order, so those are one run of it.
        let reach_m =
            (extent_m + radius_m * (1.0 + super::settings::CONTACT_SLOP) + self.wide_reach_m)
                * (1.0 + 1e-9);
        for &s in self.wide_in_rows(centre_m.y - reach_m, centre_m.y + reach_m) {
            let (sb, j) = (self.slot[s as usize], self.index[s as usize]);
            if within(sb.pos_m, sb.radius_m, sb.skin_m)
                && !listed(j, sb.pos_m, sb.radius_m, sb.skin_m)
            {
                f(j);
            }
        }
    }

    /// The cell, of `cells` along one axis, that coordinate `x_m` falls in, clamped to the grid:
    /// the same cell [`Grid::build`] puts a disc at `x_m` in.
    fn cell_along(&self, x_m: f64, cells: usize) -> usize {
        ((x_m / self.cell_m).floor().max(0.0) as usize).min(cells - 1)
    }

    /// The wide discs whose cell rows hold heights from `y0_m` to `y1_m`: a superset of
    /// those positioned between them, in slot order.
    fn wide_in_rows(&self, y0_m: f64, y1_m: f64) -> &[u32] {
        if self.wide.is_empty() {
            return &[];
        }
        let row = |y: f64| self.cell_along(y, self.rows);
        let row_of_slot = |s: u32| row(self.slot[s as usize].pos_m.y);
        let (lo, hi) = (row(y0_m), row(y1_m));
        let first = self.wide.partition_point(|&s| row_of_slot(s) < lo);
        let last = self.wide.partition_point(|&s| row_of_slot(s) <= hi);
        &self.wide[first..last]
    }

    /// How many discs of the build have a skin wider than the common one.
    #[must_use]
    pub fn wide_len(&self) -> usize {
        self.wide.len()
    }

    /// The disc index of every sorted slot: the discs in cell order.
    #[must_use]
    pub fn order(&self) -> &[u32] {
        &self.index
    }

    /// Follow a renumbering of the discs: old disc i is now disc `new_index[i]`.
    pub fn renumber(&mut self, new_index: &[u32]) {
        for i in &mut self.index {
            *i = new_index[*i as usize];
        }
    }

    /// Bytes held, for the benchmark's memory report.
    #[must_use]
    pub fn bytes(&self) -> usize {
        4 * (self.start.capacity()
            + self.fill.capacity()
            + self.cell_of.capacity()
            + self.index.capacity())
            + 4 * self.wide.capacity()
            + std::mem::size_of::<Slot>() * self.slot.capacity()
    }
}

/// Whether two discs, each (position, radius, listed skin), are within the mean of their skins of
/// touching: the listing rule.
#[inline]
#[must_use]
pub fn within_skins(
    (pos_a_m, radius_a_m, skin_a_m): (DVec2, f64, f64),
    (pos_b_m, radius_b_m, skin_b_m): (DVec2, f64, f64),
) -> bool {
    let skin_m = (skin_a_m + skin_b_m) * 0.5;
    let cutoff = (radius_a_m + radius_b_m) * (1.0 + super::settings::CONTACT_SLOP) + skin_m;
    (pos_b_m - pos_a_m).length_squared() <= cutoff * cutoff
}
