//! The parallel policy: one threshold and one ordered chunk map, used by integration, the grid
//! build and the pair scan.
//!
//! Work on a world of more than [`PARALLEL_ABOVE`] discs is split into jobs that rayon runs on
//! every core; smaller worlds run the same jobs inline, where waking the thread pool costs more
//! than it saves (measured by `discs bench`). Either way [`map_ordered`] returns the jobs'
//! results in job order, and callers combine them in that order, so a result is bit-identical
//! whatever the number of threads (`tests/it/threads.rs`).

use rayon::prelude::*;

/// Worlds with more discs than this work in parallel.
pub const PARALLEL_ABOVE: usize = 16_384;

/// Discs (or listed pairs) per job: the unit of parallel work.
pub const CHUNK: usize = 4096;

/// Whether a world of `discs` discs works in parallel.
#[inline]
#[must_use]
pub fn is_parallel(discs: usize) -> bool {
    discs > PARALLEL_ABOVE
}

/// `f` applied to every job, on every core when the world has more than [`PARALLEL_ABOVE`]
/// `discs`, inline otherwise; the results come back in job order either way.
pub fn map_ordered<J, R, F>(discs: usize, jobs: impl IntoIterator<Item = J>, f: F) -> Vec<R>
where
    J: Send,
    R: Send,
    F: Fn(J) -> R + Sync + Send,
{
    if is_parallel(discs) {
        let jobs: Vec<J> = jobs.into_iter().collect();
        jobs.into_par_iter().map(f).collect()
    } else {
        jobs.into_iter().map(f).collect()
    }
}
