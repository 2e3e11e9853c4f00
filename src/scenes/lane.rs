//! Where a run's discs go when a sweep draws several runs in one box.

/// Where a run's discs go when a sweep draws several runs in one box: run `index` of `count`
/// may use the vertical strip `[index, index + 1] · W/count`. Scenes whose discs roam the
/// whole box ignore it and overlay their runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Lane {
    /// This run's position in the sweep, from 0.
    pub index: usize,
    /// Runs in the sweep, ≥ 1.
    pub count: usize,
}
