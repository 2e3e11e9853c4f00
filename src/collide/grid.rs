//! The broadphase: a uniform grid built by counting sort, O(N) per step.

use glam::DVec2;

/// Discs bucketed into square cells of side `cell_m`, in row-major cell order.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Grid {
    cell_m: f64,
    cols: usize,
    rows: usize,
    /// `start[c]..start[c + 1]` indexes `order` for cell c.
    start: Vec<u32>,
    /// Disc indices sorted by cell.
    order: Vec<u32>,
    cell_of: Vec<u32>,
}

/// The most cells along one side; coarser cells only cost more pair tests.
const MAX_CELLS_PER_SIDE: f64 = 65_536.0;

impl Grid {
    /// Rebuild for `pos_m` in a `width × height` box with cells at least `min_cell_m` wide.
    pub fn build(&mut self, pos_m: &[DVec2], width_m: f64, height_m: f64, min_cell_m: f64) {
        let side = width_m.max(height_m);
        self.cell_m = min_cell_m
            .max(side / MAX_CELLS_PER_SIDE)
            .max(f64::MIN_POSITIVE);
        self.cols = ((width_m / self.cell_m).floor() as usize).max(1);
        self.rows = ((height_m / self.cell_m).floor() as usize).max(1);
        let cells = self.cols * self.rows;
        self.start.clear();
        self.start.resize(cells + 1, 0);
        let mut cell_of = std::mem::take(&mut self.cell_of);
        cell_of.clear();
        cell_of.extend(pos_m.iter().map(|p| self.cell(*p) as u32));
        self.cell_of = cell_of;
        for &c in &self.cell_of {
            self.start[c as usize + 1] += 1;
        }
        for c in 0..cells {
            self.start[c + 1] += self.start[c];
        }
        self.order.clear();
        self.order.resize(pos_m.len(), 0);
        let mut fill = self.start.clone();
        for (i, &c) in self.cell_of.iter().enumerate() {
            self.order[fill[c as usize] as usize] = i as u32;
            fill[c as usize] += 1;
        }
    }

    fn cell(&self, p: DVec2) -> usize {
        let cx = ((p.x / self.cell_m) as usize).min(self.cols - 1);
        let cy = ((p.y / self.cell_m) as usize).min(self.rows - 1);
        cy * self.cols + cx
    }

    fn members(&self, c: usize) -> &[u32] {
        &self.order[self.start[c] as usize..self.start[c + 1] as usize]
    }

    /// Call `visit(i, j)` once for every pair of discs in the same or adjacent cells (the
    /// 3×3 neighbourhood), in a fixed order: by cell, then by position within the cell.
    pub fn for_each_pair(&self, mut visit: impl FnMut(usize, usize)) {
        // Each pair once: the same cell, then the four "forward" neighbours.
        const FORWARD: [(isize, isize); 4] = [(1, 0), (-1, 1), (0, 1), (1, 1)];
        for cy in 0..self.rows {
            for cx in 0..self.cols {
                let here = self.members(cy * self.cols + cx);
                for (k, &i) in here.iter().enumerate() {
                    for &j in &here[k + 1..] {
                        visit(i as usize, j as usize);
                    }
                }
                for (dx, dy) in FORWARD {
                    let (nx, ny) = (cx as isize + dx, cy as isize + dy);
                    if nx < 0 || nx >= self.cols as isize || ny >= self.rows as isize {
                        continue;
                    }
                    let there = self.members(ny as usize * self.cols + nx as usize);
                    for &i in here {
                        for &j in there {
                            visit(i as usize, j as usize);
                        }
                    }
                }
            }
        }
    }

    /// Bytes held, for the benchmark's memory report.
    #[must_use]
    pub fn bytes(&self) -> usize {
        4 * (self.start.capacity() + self.order.capacity() + self.cell_of.capacity())
    }
}
