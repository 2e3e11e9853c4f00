//! Where each run's box goes in the box view: the grid of a tiled recording's boxes, the
//! order they are named in, and the view's bounds around them.

use super::entities::Entities;
use crate::scenes::Scene;

/// With more runs than this, the runs are a sweep's grid, and the boxes list them in the
/// runs' own order rather than by name ([`tile_ranks`]).
pub const MAX_NAMED_ORDER_RUNS: usize = 6;

/// The box view's margin around the walls, as a fraction of the larger extent: room for the
/// velocity arrows of discs at the walls, and for the names above the boxes.
pub const BOX_MARGIN: f64 = 0.14;

/// What the box view shows: [x_min, x_max, y_min, y_max] in the view's coordinates, the box
/// (or, in a tiled recording, the grid of boxes) plus [`BOX_MARGIN`].
#[must_use]
pub fn box_bounds_m(scene: &Scene) -> [f64; 4] {
    let Some(walls) = scene.runs.first().map(|r| r.world.walls) else {
        return [0.0, 1.0, 0.0, 1.0];
    };
    let (w, h) = (walls.width_m as f32, walls.height_m as f32);
    let n = if scene.tiled { scene.runs.len() } else { 1 };
    let grid = Grid::of(scene);
    let (mut x1, mut y1) = (w, h);
    for k in 0..n {
        let [x, y] = grid.offset_m(k, w, h);
        (x1, y1) = (x1.max(x + w), y1.max(y + h));
    }
    let m = BOX_MARGIN * f64::from(x1.max(y1));
    [-m, f64::from(x1) + m, -m, f64::from(y1) + m]
}

/// Each run's place in the grid of a tiled recording. With at most [`MAX_NAMED_ORDER_RUNS`]
/// runs, its rank when the runs are sorted as the viewer sorts their entity paths
/// (naturally: `midpoint` before `rk4` before `semi-implicit-euler`), so that the boxes and
/// the viewer's entity tree list the runs in one order; with more, the runs' own order (a
/// sweep's dt as given).
#[must_use]
pub fn tile_ranks(scene: &Scene) -> Vec<usize> {
    let path = |k: usize| rerun::EntityPath::from(Entities::run(&scene.runs[k].label));
    let mut order: Vec<usize> = (0..scene.runs.len()).collect();
    if scene.runs.len() <= MAX_NAMED_ORDER_RUNS {
        order.sort_by_key(|&k| path(k));
    }
    let mut ranks = vec![0; order.len()];
    for (rank, &k) in order.iter().enumerate() {
        ranks[k] = rank;
    }
    ranks
}

/// Where run `k` of `n` is drawn in a tiled recording ([`Scene::tiled`]): a grid of W×H
/// boxes ([`Grid::square`]), in the view's y-down coordinates.
#[must_use]
pub fn tile_offset_m(k: usize, n: usize, w: f32, h: f32) -> [f32; 2] {
    Grid::square(n).offset_m(k, w, h)
}

/// Whether `scene`'s runs sweep dt (`discs compare --dt A,B,…`): not all run at the first's.
pub(super) fn sweeps_dt(scene: &Scene) -> bool {
    scene
        .runs
        .first()
        .is_some_and(|first| scene.runs.iter().any(|r| r.world.dt_s != first.world.dt_s))
}

/// The grid of a tiled recording's boxes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grid {
    /// Boxes per row.
    pub columns: usize,
    /// For a dt sweep, the runs of each integrator: a column each, one row per dt, the
    /// column named once above its top box and its boxes not. `None`: a row-major grid, each
    /// box named above it.
    pub per_column: Option<usize>,
}

/// The gap between two boxes, as a fraction of the larger side.
const TILE_GAP: f32 = 0.05;
/// The gap between two rows whose boxes are each named, as a fraction of the larger side:
/// room for the names of the lower row.
const NAMED_ROW_GAP: f32 = 0.18;

impl Grid {
    /// ⌈√n⌉ columns, row-major, each box named above it; up to three boxes in one row, so
    /// that no name sits between two rows of small boxes.
    #[must_use]
    pub fn square(n: usize) -> Self {
        Grid {
            columns: if n <= 3 {
                n.max(1)
            } else {
                (n as f64).sqrt().ceil() as usize
            },
            per_column: None,
        }
    }

    /// The grid of `scene`'s boxes: a dt sweep's one column per integrator and one row per
    /// dt, so that only the top row is named and no name runs into another; else
    /// [`Grid::square`].
    #[must_use]
    pub fn of(scene: &Scene) -> Self {
        let n = scene.runs.len();
        let Some(first) = scene.runs.first() else {
            return Self::square(n);
        };
        let per = scene
            .runs
            .iter()
            .take_while(|r| r.world.integrator == first.world.integrator)
            .count();
        if sweeps_dt(scene) && per > 1 && n.is_multiple_of(per) {
            Grid {
                columns: n / per,
                per_column: Some(per),
            }
        } else {
            Self::square(n)
        }
    }

    /// Whether box `k` carries a name: every box, or a sweep's top row.
    #[must_use]
    pub fn named(self, k: usize) -> bool {
        self.per_column.is_none_or(|per| k.is_multiple_of(per))
    }

    /// Where box `k` goes, for W×H boxes, in the view's y-down coordinates.
    #[must_use]
    pub fn offset_m(self, k: usize, w: f32, h: f32) -> [f32; 2] {
        let side = w.max(h);
        let (column, row, row_gap) = match self.per_column {
            Some(per) => (k / per, k % per, TILE_GAP),
            None => (k % self.columns, k / self.columns, NAMED_ROW_GAP),
        };
        [
            column as f32 * (w + TILE_GAP * side),
            row as f32 * (h + row_gap * side),
        ]
    }
}
