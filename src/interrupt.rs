//! SIGINT and SIGTERM: remembered, so the run can stop at a step boundary and keep its file.
//!
//! The handler only stores the signal number in an atomic, which is async-signal-safe; the
//! simulation loop polls it between steps (see [`crate::simulate::Observer::stop_signal`]).

use std::sync::atomic::{AtomicI32, Ordering};

static RECEIVED: AtomicI32 = AtomicI32::new(0);

extern "C" fn remember(signal: libc::c_int) {
    RECEIVED.store(signal, Ordering::SeqCst);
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
            for path in &cleanup {
                let _ = std::fs::remove_file(path);
            }
            eprintln!("error: interrupted by {}", signal_name(signal));
            std::process::exit(128 + signal);
        }
        std::thread::sleep(std::time::Duration::from_millis(WATCH_EVERY_MS));
    });
}

/// How often [`exit_on_signal`]'s thread looks for a signal, in milliseconds.
const WATCH_EVERY_MS: u64 = 20;

/// A run stopped by a signal at a step boundary.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Interrupted {
    /// The signal number.
    pub signal: i32,
    /// The last step completed.
    pub step: u64,
}

impl Interrupted {
    /// The conventional exit code, 128 + signal: 130 for SIGINT, 143 for SIGTERM.
    #[must_use]
    pub fn exit_code(&self) -> u8 {
        (128 + self.signal).clamp(0, 255) as u8
    }

    fn name(&self) -> &'static str {
        signal_name(self.signal)
    }
}

impl std::fmt::Display for Interrupted {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "interrupted by {} after step {}", self.name(), self.step)
    }
}

impl std::error::Error for Interrupted {}

fn signal_name(signal: i32) -> &'static str {
    match signal {
        libc::SIGINT => "SIGINT",
        libc::SIGTERM => "SIGTERM",
        _ => "a signal",
    }
}
