//! SIGINT and SIGTERM: remembered, so the run can stop at a step boundary and keep its file,
//! and a watchdog ([`watch_run`]) that ends the process when finishing cannot complete.
//!
//! The handler only stores the signal number and counts the signals, in atomics, which is
//! async-signal-safe; the simulation loop polls it between steps (see
//! [`crate::simulate::Observer::stop_signal`]).

use discs_engine::pipeline::simulate::signal_name;
pub use discs_engine::pipeline::simulate::Interrupted;
use std::sync::atomic::{AtomicI32, AtomicU32, AtomicU8, Ordering};
use std::time::{Duration, Instant};

static RECEIVED: AtomicI32 = AtomicI32::new(0);
static COUNT: AtomicU32 = AtomicU32::new(0);
static STAGE: AtomicU8 = AtomicU8::new(Stage::Opening as u8);

extern "C" fn remember(signal: libc::c_int) {
    RECEIVED.store(signal, Ordering::SeqCst);
    COUNT.fetch_add(1, Ordering::SeqCst);
}

/// After the first signal, a run may take this long to stop at a step and finish its
/// recording; past it, or at a second signal, [`watch_run`] ends the process.
pub const FINISH_WITHIN: Duration = Duration::from_secs(2);

/// Where a run is, for the line [`watch_run`] prints when it must abandon it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub enum Stage {
    /// Opening the destination (a FIFO's `open` waits for its reader).
    Opening = 0,
    /// Recording: the destination is open.
    Recording = 1,
}

/// Tell the watchdog where the run is.
pub fn set_stage(stage: Stage) {
    STAGE.store(stage as u8, Ordering::SeqCst);
}

/// For a run that stops at a step boundary on the first signal: watch from a thread of its
/// own, and when the run has not ended [`FINISH_WITHIN`] after the first signal (a blocked
/// open of a FIFO nobody reads, a full pipe whose reader stalls, a viewer that does not
/// answer), or when a second signal arrives, remove `cleanup` (the recording's temporary
/// file), say in one line what was left unfinished with `destination` (as "p.rrd" or
/// "standard output"), and exit at once with 128 + signal.
pub fn watch_run(destination: String, cleanup: Option<std::path::PathBuf>) {
    std::thread::spawn(move || {
        let mut first: Option<Instant> = None;
        loop {
            if let Some(signal) = received() {
                let since = *first.get_or_insert_with(Instant::now);
                let again = COUNT.load(Ordering::SeqCst) >= 2;
                if again || since.elapsed() >= FINISH_WITHIN {
                    let why = if again {
                        "a second signal".to_owned()
                    } else {
                        format!("finishing took over {} s", FINISH_WITHIN.as_secs())
                    };
                    let what = if STAGE.load(Ordering::SeqCst) == Stage::Opening as u8 {
                        format!("the reader of {destination} never opened it; nothing was written")
                    } else {
                        format!("{destination} was left unfinished (its reader stopped reading, or the viewer does not answer); the recording is incomplete")
                    };
                    let line = format!("interrupted by {} and {why}: {what}", signal_name(signal));
                    abandon(signal, cleanup.as_slice(), &line);
                }
            }
            std::thread::sleep(Duration::from_millis(WATCH_EVERY_MS));
        }
    });
}

/// Install the handler for SIGINT and SIGTERM.
pub fn install() {
    let handler = remember as extern "C" fn(libc::c_int) as libc::sighandler_t;
    // SAFETY: `remember` only performs an atomic store, which is async-signal-safe, and
    // `signal` is called with valid signal numbers and a valid handler.
    unsafe {
        libc::signal(libc::SIGINT, handler);
        libc::signal(libc::SIGTERM, handler);
    }
}

/// The signal received so far, if any (`libc::SIGINT` = 2, `libc::SIGTERM` = 15).
#[must_use]
pub fn received() -> Option<i32> {
    match RECEIVED.load(Ordering::SeqCst) {
        0 => None,
        signal => Some(signal),
    }
}

/// For work with no step boundary to stop at (the accuracy lab, the benchmarks): watch for
/// SIGINT or SIGTERM from a thread of its own and, once one arrives, remove the `cleanup`
/// files (a recording's temporary file), say so in one line, and exit with 128 + signal.
/// Without it the handler [`install`] sets would swallow the signal until the work ended.
pub fn exit_on_signal(cleanup: Vec<std::path::PathBuf>) {
    std::thread::spawn(move || loop {
        if let Some(signal) = received() {
            let line = format!("interrupted by {}", signal_name(signal));
            abandon(signal, &cleanup, &line);
        }
        std::thread::sleep(std::time::Duration::from_millis(WATCH_EVERY_MS));
    });
}

/// Remove the `cleanup` files, print `line` as the error, and exit at once with
/// 128 + `signal`: what both watchers do when they give the work up.
fn abandon(signal: i32, cleanup: &[std::path::PathBuf], line: &str) -> ! {
    for path in cleanup {
        let _ = std::fs::remove_file(path);
    }
    eprintln!("error: {line}");
    std::process::exit(128 + signal);
}

/// How often the watchers' threads look for a signal, in milliseconds.
const WATCH_EVERY_MS: u64 = 20;
