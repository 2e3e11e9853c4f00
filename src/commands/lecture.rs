//! `discs lecture`: the lecture in one recording ([`discs::lecture`]).

use super::failure::Failure;
use discs::output::Output;
use std::time::Instant;

/// Run the lecture's chapters into `output`, showing only `chapter` when given (1-based), and
/// say how large the recording is and how long it took.
///
/// # Errors
/// [`Failure::Run`] when a run fails or the recording cannot be written.
pub fn lecture(output: Output, chapter: Option<usize>) -> Result<(), Failure> {
    discs::interrupt::exit_on_signal(
        output
            .temporary_file()
            .map(std::path::Path::to_path_buf)
            .into_iter()
            .collect(),
    );
    let started = Instant::now();
    let recorded = output.record(discs::lecture::layout(chapter), |rec| {
        rec.set_log_time_enabled(false);
        discs::lecture::run(&rec)
    })?;
    let bytes = recorded
        .saved
        .as_ref()
        .and_then(|p| std::fs::metadata(p).ok())
        .map_or(0, |m| m.len());
    say!(
        "lecture: {} chapters, {:.1} MB, written in {:.1} s; {}",
        discs::lecture::CHAPTERS.len(),
        bytes as f64 / 1e6,
        started.elapsed().as_secs_f64(),
        recorded.place
    );
    Ok(())
}
