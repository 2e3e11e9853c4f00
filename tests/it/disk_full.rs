//! A full disk: when the recording cannot be written completely, the run fails with exit code 1
//! and one line saying so, the existing output file is left byte for byte as it was, and no
//! temporary file is left behind. A long run stops within about a second of the first failed
//! write ([`discs::record::WRITE_CHECK_EVERY`]) rather than computing frames it cannot save.
//!
//! The disk is "filled" by a file-size limit (`RLIMIT_FSIZE`) on the child process, with
//! `SIGXFSZ` ignored, so a write past the limit fails the way a write to a full disk does.

use crate::common;

use std::os::unix::process::CommandExt as _;
use std::process::Output;

/// The largest file the child may write, in bytes: far less than either run below records.
const FILE_LIMIT_BYTES: u64 = 200 * 1024;
/// What the existing output file holds before the run.
const EXISTING: &[u8] = b"an earlier recording";

fn run_on_full_disk(name: &str, duration_s: &str) -> (Output, std::path::PathBuf) {
    let dir = common::scratch(name);
    std::fs::write(dir.join("out.rrd"), EXISTING).expect("write the existing file");
    let mut command = std::process::Command::new(env!("CARGO_BIN_EXE_discs"));
    command
        .args([
            "gas",
            "--n",
            "2000",
            "--duration",
            duration_s,
            // Under the 100 MB at which a run is announced, and still far above the limit.
            "--log-every",
            "100",
            "--save",
            "out.rrd",
        ])
        .current_dir(&dir);
    // SAFETY: only async-signal-safe calls (signal, setrlimit) between fork and exec.
    unsafe {
        command.pre_exec(|| {
            libc::signal(libc::SIGXFSZ, libc::SIG_IGN);
            let limit = libc::rlimit {
                rlim_cur: FILE_LIMIT_BYTES,
                rlim_max: FILE_LIMIT_BYTES,
            };
            if libc::setrlimit(libc::RLIMIT_FSIZE, &limit) != 0 {
                return Err(std::io::Error::last_os_error());
            }
            Ok(())
        });
    }
    (command.output().expect("run discs"), dir)
}

fn assert_failed_cleanly(output: &Output, dir: &std::path::Path) -> String {
    let stderr = String::from_utf8_lossy(&output.stderr).into_owned();
    assert_eq!(
        output.status.code(),
        Some(1),
        "a recording that cannot be written must fail the run; stderr: {stderr}"
    );
    assert!(
        stderr.contains("could not write the recording") && stderr.contains("left as it was"),
        "the error must say the file could not be written and what became of it: {stderr}"
    );
    assert_eq!(
        stderr.trim().lines().count(),
        1,
        "the error must be one line: {stderr}"
    );
    let kept = std::fs::read(dir.join("out.rrd")).expect("the existing file is still there");
    assert_eq!(
        kept,
        EXISTING,
        "the existing file was changed: it now holds {} bytes",
        kept.len()
    );
    assert_eq!(
        common::files_in(dir),
        ["out.rrd"],
        "the incomplete temporary file must be removed"
    );
    stderr
}

#[test]
fn a_short_run_that_cannot_be_written_fails_and_keeps_the_old_file() {
    // About 0.3 s of work: the end-of-run check finds the file has no footer.
    let (output, dir) = run_on_full_disk("disk-full-short", "3");
    assert_failed_cleanly(&output, &dir);
}

#[test]
fn a_long_run_stops_soon_after_the_disk_fills() {
    // 10⁵ steps requested, about 10 s of work: the periodic check must stop it long before.
    let requested_steps = 100_000_u64;
    let (output, dir) = run_on_full_disk("disk-full-long", "100");
    let stderr = assert_failed_cleanly(&output, &dir);
    let stopped_at: u64 = stderr
        .split("stopped by step ")
        .nth(1)
        .and_then(|rest| rest.split_whitespace().next())
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("the error must name the step it stopped by: {stderr}"));
    assert!(
        stopped_at < requested_steps / 2,
        "the run went on to step {stopped_at} of {requested_steps} after the disk filled"
    );
}
