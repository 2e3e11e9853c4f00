//! The broadphase: a uniform grid built by counting sort, O(N) per step.
//!
//! Positions, start positions and radii are copied into cell order when the grid is built, so
//! the pair tests read contiguous memory rather than jumping through the disc arrays. Pairs
//! are enumerated in bands of cell rows, in parallel; each band's contacts are kept in band
//! order, so the result does not depend on the number of threads.

use super::{swept_contact, Contact};
use glam::DVec2;
use rayon::prelude::*;

/// The most cells along one side; coarser cells only cost more pair tests.
const MAX_CELLS_PER_SIDE: f64 = 65_536.0;
/// Fewer discs than this are bucketed and paired on one thread: below it, handing work to
/// the thread pool costs more than it saves (measured by `discs bench`).
const PARALLEL_BELOW: usize = 16_384;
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
    /// Per sorted slot: the disc index, its end and start positions and its radius.
    index: Vec<u32>,
    end_m: Vec<DVec2>,
    start_m: Vec<DVec2>,
    radius_m: Vec<f64>,
    /// The largest radius, for the cheap rejection bound.
    r_max_m: f64,
}

impl Grid {
    /// Rebuild for discs at `end_m` (starting the step at `start_m`, radii `radius_m`) in a
    /// `width × height` box with cells at least `min_cell_m` wide.
    pub fn build(
        &mut self,
        end_m: &[DVec2],
        start_m: &[DVec2],
        radius_m: &[f64],
        (width_m, height_m): (f64, f64),
        min_cell_m: f64,
    ) {
        let side = width_m.max(height_m);
        self.r_max_m = radius_m.iter().copied().fold(0.0, f64::max);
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
        if end_m.len() > PARALLEL_BELOW {
            end_m
                .par_iter()
                .map(|p| cell(*p))
                .collect_into_vec(&mut self.cell_of);
        } else {
            self.cell_of.extend(end_m.iter().map(|p| cell(*p)));
        }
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
        let n = end_m.len();
        self.index.resize(n, 0);
        self.end_m.resize(n, DVec2::ZERO);
        self.start_m.resize(n, DVec2::ZERO);
        self.radius_m.resize(n, 0.0);
        for (i, &c) in self.cell_of.iter().enumerate() {
            let slot = self.fill[c as usize] as usize;
            self.fill[c as usize] += 1;
            self.index[slot] = i as u32;
            self.end_m[slot] = end_m[i];
            self.start_m[slot] = start_m[i];
            self.radius_m[slot] = radius_m[i];
        }
    }

    /// Test one pair of sorted slots. `bound` is the farthest end-of-step separation at which
    /// the pair can have touched during the step.
    #[inline]
    fn test(&self, a: usize, b: usize, bound: f64) -> Option<Contact> {
        let d1 = self.end_m[b] - self.end_m[a];
        // Cheap rejection: too far apart at the end to have touched during the step.
        if d1.length_squared() > bound * bound {
            return None;
        }
        let reach = self.radius_m[a] + self.radius_m[b];
        let d0 = self.start_m[b] - self.start_m[a];
        // The test is symmetric; orient the contact from the lower disc index only on a hit.
        swept_contact(d0, d1, reach).map(|(normal, at)| {
            let (ia, ib) = (self.index[a] as usize, self.index[b] as usize);
            if ia < ib {
                Contact {
                    i: ia,
                    j: ib,
                    normal,
                    at,
                }
            } else {
                Contact {
                    i: ib,
                    j: ia,
                    normal: -normal,
                    at,
                }
            }
        })
    }

    /// Contacts of the cell rows `rows`: each pair of the 3×3 neighbourhood once. Cells are
    /// row-major, so "this cell and the one to its right" and "the three cells above" are each
    /// one contiguous range of slots.
    fn band(&self, rows: std::ops::Range<usize>, max_move_m: f64, out: &mut Vec<Contact>) {
        let bound = 2.0 * self.r_max_m * (1.0 + super::CONTACT_SLOP) + 2.0 * max_move_m;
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
                        out.extend(self.test(a, b, bound));
                    }
                }
                if cy + 1 < self.rows {
                    let row = (cy + 1) * self.cols;
                    let first = s[row + cx.saturating_sub(1)] as usize;
                    let last = s[row + (cx + 1).min(self.cols - 1) + 1] as usize;
                    for a in lo..hi {
                        for b in first..last {
                            out.extend(self.test(a, b, bound));
                        }
                    }
                }
            }
        }
    }

    /// Every contact, in a fixed order (by band, then cell, then slot). `max_move_m` is the
    /// largest displacement of any disc in the step.
    pub fn contacts(&self, max_move_m: f64, out: &mut Vec<Contact>) {
        out.clear();
        let bands = self.rows.div_ceil(ROWS_PER_BAND);
        let band_rows = |b: usize| b * ROWS_PER_BAND..((b + 1) * ROWS_PER_BAND).min(self.rows);
        if bands <= 1 || self.index.len() <= PARALLEL_BELOW {
            self.band(0..self.rows, max_move_m, out);
            return;
        }
        let found: Vec<Vec<Contact>> = (0..bands)
            .into_par_iter()
            .map(|b| {
                let mut v = Vec::new();
                self.band(band_rows(b), max_move_m, &mut v);
                v
            })
            .collect();
        for v in found {
            out.extend(v);
        }
    }

    /// The disc index of every sorted slot: the discs in cell order.
    #[must_use]
    pub fn order(&self) -> &[u32] {
        &self.index
    }

    /// Bytes held, for the benchmark's memory report.
    #[must_use]
    pub fn bytes(&self) -> usize {
        4 * (self.start.capacity()
            + self.fill.capacity()
            + self.cell_of.capacity()
            + self.index.capacity())
            + 16 * (self.end_m.capacity() + self.start_m.capacity())
            + 8 * self.radius_m.capacity()
    }
}
