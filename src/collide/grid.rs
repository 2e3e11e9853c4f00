//! The broadphase's uniform grid, built by counting sort in O(N): it lists every pair of discs
//! within a cutoff of touching, for the neighbour list ([`super::Neighbours`]).
//!
//! Positions and radii are copied into cell order when the grid is built, so the pair tests
//! read contiguous memory rather than jumping through the disc arrays. Pairs are enumerated in
//! bands of cell rows, in parallel; each band's pairs are kept in band order, so the result
//! does not depend on the number of threads.

use crate::parallel::{self, CHUNK};
use glam::DVec2;

/// The most cells along one side; coarser cells only cost more pair tests.
const MAX_CELLS_PER_SIDE: f64 = 65_536.0;
/// Cell rows per parallel band.
const ROWS_PER_BAND: usize = 16;

/// Discs bucketed into square cells of side `cell_m`, in row-major cell order.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Grid {
    cell_m: f64,
    cols: usize,
    rows: usize,
    /// `start[c]..start[c + 1]` are the sorted slots of cell c.
    start: Vec<u32>,
    fill: Vec<u32>,
    cell_of: Vec<u32>,
    /// The sorted slot of each disc: the inverse of `index`.
    slot_of: Vec<u32>,
    /// Per sorted slot: the disc index, and its position and radius.
    index: Vec<u32>,
    slot: Vec<Slot>,
}

/// What a pair test reads of one disc, kept together so it is one load.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Slot {
    pos_m: DVec2,
    radius_m: f64,
}

impl Grid {
    /// Rebuild for discs at `pos_m` with radii `radius_m` in a `width × height` box, with
    /// cells at least `min_cell_m` wide.
    pub fn build(
        &mut self,
        pos_m: &[DVec2],
        radius_m: &[f64],
        (width_m, height_m): (f64, f64),
        min_cell_m: f64,
    ) {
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
        self.slot_of.resize(n, 0);
        self.slot.resize(n, Slot::default());
        for (i, &c) in self.cell_of.iter().enumerate() {
            let s = self.fill[c as usize] as usize;
            self.fill[c as usize] += 1;
            self.index[s] = i as u32;
            self.slot_of[i] = s as u32;
            self.slot[s] = Slot {
                pos_m: pos_m[i],
                radius_m: radius_m[i],
            };
        }
    }

    /// Keep the pair of sorted slots a and b when their gap is at most `skin_m`.
    #[inline]
    fn keep(&self, a: usize, b: usize, skin_m: f64, out: &mut Vec<[u32; 2]>) {
        let (sa, sb) = (self.slot[a], self.slot[b]);
        let cutoff = (sa.radius_m + sb.radius_m) * (1.0 + super::CONTACT_SLOP) + skin_m;
        if (sb.pos_m - sa.pos_m).length_squared() <= cutoff * cutoff {
            let (i, j) = (self.index[a], self.index[b]);
            out.push([i.min(j), i.max(j)]);
        }
    }

    /// The pairs of the cell rows `rows`: each pair of the 3×3 neighbourhood once. Cells are
    /// row-major, so "this cell and the one to its right" and "the three cells above" are each
    /// one contiguous range of slots.
    fn band(&self, rows: std::ops::Range<usize>, skin_m: f64, out: &mut Vec<[u32; 2]>) {
        let s = &self.start;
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
                    for b in a + 1..right_end {
                        self.keep(a, b, skin_m, out);
                    }
                }
                if cy + 1 < self.rows {
                    let row = (cy + 1) * self.cols;
                    let first = s[row + cx.saturating_sub(1)] as usize;
                    let last = s[row + (cx + 1).min(self.cols - 1) + 1] as usize;
                    for a in lo..hi {
                        for b in first..last {
                            self.keep(a, b, skin_m, out);
                        }
                    }
                }
            }
        }
    }

    /// Every pair (lower disc index first) whose gap |x_j − x_i| − (R_i + R_j)(1 + slop) is at
    /// most `skin_m`, in a fixed order (by band, then cell, then slot). The cells must be at
    /// least 2·R_max·(1 + slop) + `skin_m` wide for none to be missed.
    pub fn pairs_within(&self, skin_m: f64, out: &mut Vec<[u32; 2]>) {
        out.clear();
        let bands = self.rows.div_ceil(ROWS_PER_BAND);
        let band_rows = |b: usize| b * ROWS_PER_BAND..((b + 1) * ROWS_PER_BAND).min(self.rows);
        let found = parallel::map_ordered(self.index.len(), 0..bands, |b| {
            let mut v = Vec::new();
            self.band(band_rows(b), skin_m, &mut v);
            v
        });
        for v in found {
            out.extend(v);
        }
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
        if self.cell_of.len() == new_index.len() {
            let mut cell_of = vec![0; self.cell_of.len()];
            let mut slot_of = vec![0; self.slot_of.len()];
            for (old, (&c, &s)) in self.cell_of.iter().zip(&self.slot_of).enumerate() {
                cell_of[new_index[old] as usize] = c;
                slot_of[new_index[old] as usize] = s;
            }
            self.cell_of = cell_of;
            self.slot_of = slot_of;
        }
    }

    /// Every disc j ≠ `i` whose gap to disc `i`, at the positions the grid was built from, is
    /// at most `skin_m`: exactly `i`'s partners in [`Grid::pairs_within`] with the same skin.
    pub fn neighbours_of(&self, i: usize, skin_m: f64, out: &mut Vec<u32>) {
        out.clear();
        let Some(&c) = self.cell_of.get(i) else {
            return;
        };
        let (cx, cy) = (c as usize % self.cols, c as usize / self.cols);
        let me = self.slot_of[i] as usize;
        let (pi, ri) = (self.slot[me].pos_m, self.slot[me].radius_m);
        for y in cy.saturating_sub(1)..=(cy + 1).min(self.rows - 1) {
            let row = y * self.cols;
            let first = self.start[row + cx.saturating_sub(1)] as usize;
            let last = self.start[row + (cx + 1).min(self.cols - 1) + 1] as usize;
            for b in first..last {
                let j = self.index[b];
                if j as usize == i {
                    continue;
                }
                let sb = self.slot[b];
                let cutoff = (ri + sb.radius_m) * (1.0 + super::CONTACT_SLOP) + skin_m;
                if (sb.pos_m - pi).length_squared() <= cutoff * cutoff {
                    out.push(j);
                }
            }
        }
    }

    /// Bytes held, for the benchmark's memory report.
    #[must_use]
    pub fn bytes(&self) -> usize {
        4 * (self.start.capacity()
            + self.fill.capacity()
            + self.cell_of.capacity()
            + self.index.capacity()
            + self.slot_of.capacity())
            + std::mem::size_of::<Slot>() * self.slot.capacity()
    }
}
