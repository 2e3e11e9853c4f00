//! Interruption: SIGINT or SIGTERM during a run stops it at a step boundary. The recording is
//! closed properly (the stream is dropped, so the file has its footer) and moved into place,
//! holding every frame logged before the signal, and the exit code is 130 for SIGINT and 143
//! for SIGTERM. Exiting without dropping the stream was seen to keep 1 KB of 31 KB logged.
//! Work with no step boundary (the accuracy lab) stops at once on a signal, with the same exit
//! code, and leaves none of its files behind, not even its recording's temporary file.
//! Ctrl-C always works: a run that cannot finish within 2 s of the signal (a FIFO nobody
//! opens, a reader that stopped reading, a viewer address that accepts and never answers)
//! ends within 3 s with the signal's exit code and one line saying what was left unfinished,
//! and a second signal ends it at once. A run killed with SIGKILL leaves its temporary file;
//! the next run to the same path removes it, in one line, and never touches the temporary
//! file of a writer that still runs.

use crate::common;

use std::time::{Duration, Instant};

/// Steps per logged frame in the runs below.
const LOG_EVERY: u64 = 10;

fn interrupt(signal: i32, expected_code: i32) {
    let dir = common::scratch(&format!("interrupt-{signal}"));
    let every = LOG_EVERY.to_string();
    let child = std::process::Command::new(env!("CARGO_BIN_EXE_discs"))
        .args([
            "gas",
            "--n",
            "2000",
            "--duration",
            "100000",
            "--log-every",
            &every,
            "--save",
            "run.rrd",
        ])
        .current_dir(&dir)
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("start discs");
    common::wait_until_recording(&dir, 100_000);
    // SAFETY: sending a signal to our own child process.
    let sent = unsafe { libc::kill(child.id() as i32, signal) };
    assert_eq!(sent, 0, "could not signal the child");
    let out = child.wait_with_output().expect("wait for discs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(
        out.status.code(),
        Some(expected_code),
        "signal {signal}: {stderr}"
    );
    let step: u64 = stderr
        .split("after step ")
        .nth(1)
        .and_then(|rest| rest.split(|c: char| !c.is_ascii_digit()).next())
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("the error should name the last step: {stderr:?}"));
    assert_eq!(
        common::files_in(&dir),
        ["run.rrd"],
        "the recording must be moved into place"
    );
    let c =
        discs::rrd::read(&dir.join("run.rrd")).expect("an interrupted recording is still readable");
    let rows = c.rows.get("/world/verlet/discs").copied().unwrap_or(0) as u64;
    assert_eq!(
        rows,
        step / LOG_EVERY + 1,
        "signal {signal}: {rows} frames recorded for {step} steps"
    );
}

#[test]
fn sigint_stops_at_a_step_keeps_every_frame_and_exits_130() {
    interrupt(libc::SIGINT, 130);
}

#[test]
fn sigterm_stops_at_a_step_keeps_every_frame_and_exits_143() {
    interrupt(libc::SIGTERM, 143);
}

/// How long the accuracy lab may take to stop after SIGTERM (it takes about 36 s in all).
const LAB_STOPS_WITHIN: Duration = Duration::from_secs(5);

#[test]
fn sigterm_stops_the_accuracy_lab_at_once_and_leaves_no_file() {
    let dir = common::scratch("interrupt-lab");
    let child = std::process::Command::new(env!("CARGO_BIN_EXE_discs"))
        .args(["accuracy", "--out", "lab"])
        .current_dir(&dir)
        .stderr(std::process::Stdio::piped())
        .stdout(std::process::Stdio::null())
        .spawn()
        .expect("start discs");
    // Wait until the lab is under way: its folder holds the recording's temporary file.
    let started = Instant::now();
    let lab = dir.join("lab");
    while !lab.is_dir() || common::files_in(&lab).is_empty() {
        assert!(
            started.elapsed() < Duration::from_secs(30),
            "the lab never started"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    // SAFETY: sending a signal to our own child process.
    let sent = unsafe { libc::kill(child.id() as i32, libc::SIGTERM) };
    assert_eq!(sent, 0, "could not signal the child");
    let signalled = Instant::now();
    let out = child.wait_with_output().expect("wait for discs");
    let took = signalled.elapsed();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        took <= LAB_STOPS_WITHIN,
        "the lab took {took:?} to stop after SIGTERM (allowed {LAB_STOPS_WITHIN:?}): {stderr}"
    );
    assert_eq!(out.status.code(), Some(143), "exit status: {stderr}");
    assert!(
        stderr.contains("interrupted by SIGTERM"),
        "the error should name the signal: {stderr:?}"
    );
    assert_eq!(
        common::files_in(&lab),
        Vec::<String>::new(),
        "the lab must leave no file behind"
    );
}

/// How long a run may take to end after a signal it cannot finish on: the 2 s of
/// `discs::interrupt::FINISH_WITHIN` and a margin for a loaded machine.
const ENDS_WITHIN: Duration = Duration::from_secs(3);

/// Signal `child` with `signals` (the first after `wait`, each next 0.2 s later), and return
/// its output and how long it took to end after the first.
fn signal_and_wait(
    child: std::process::Child,
    wait: Duration,
    signals: &[i32],
) -> (std::process::Output, Duration) {
    std::thread::sleep(wait);
    let sent_at = Instant::now();
    for (k, &signal) in signals.iter().enumerate() {
        if k > 0 {
            std::thread::sleep(Duration::from_millis(200));
        }
        // SAFETY: sending a signal to our own child process.
        assert_eq!(
            unsafe { libc::kill(child.id() as i32, signal) },
            0,
            "signal"
        );
    }
    let out = child.wait_with_output().expect("wait for discs");
    (out, sent_at.elapsed())
}

#[test]
fn ctrl_c_ends_a_run_whose_fifo_nobody_opens() {
    let dir = common::scratch("interrupt-fifo");
    let fifo = dir.join("p.rrd");
    let path = std::ffi::CString::new(fifo.to_str().expect("utf-8")).expect("path");
    // SAFETY: a valid NUL-terminated path.
    assert_eq!(unsafe { libc::mkfifo(path.as_ptr(), 0o644) }, 0, "mkfifo");
    for (signals, within) in [
        (&[libc::SIGINT][..], ENDS_WITHIN),
        // A second signal ends it at once, without the 2 s.
        (
            &[libc::SIGINT, libc::SIGINT][..],
            Duration::from_millis(1500),
        ),
    ] {
        let child = std::process::Command::new(env!("CARGO_BIN_EXE_discs"))
            .args(["bounce", "--save", "p.rrd"])
            .current_dir(&dir)
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .expect("start discs");
        let (out, took) = signal_and_wait(child, Duration::from_millis(500), signals);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(130), "{stderr}");
        assert!(
            took < within,
            "{} signal(s): ended {took:?} after the first, not within {within:?}",
            signals.len()
        );
        assert!(
            stderr.contains("the reader of") && stderr.contains("never opened it"),
            "one line saying what was left unfinished: {stderr}"
        );
        assert!(fifo.exists(), "the FIFO is left as it was");
    }
}

#[test]
fn ctrl_c_ends_a_run_whose_stdout_reader_stopped_reading() {
    // `discs gas --n 20000 --stdout | sleep 25`: the pipe fills, and the run blocks in a write.
    let dir = common::scratch("interrupt-stalled-reader");
    let (read_end, write_end) = std::io::pipe().expect("a pipe");
    let child = std::process::Command::new(env!("CARGO_BIN_EXE_discs"))
        .args(["gas", "--n", "20000", "--stdout"])
        .current_dir(&dir)
        .stdout(write_end)
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("start discs");
    // The reader is held open and never read, so the pipe fills within the first frames.
    let (out, took) = signal_and_wait(child, Duration::from_secs(2), &[libc::SIGTERM]);
    drop(read_end);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(143), "{stderr}");
    assert!(took < ENDS_WITHIN, "ended {took:?} after the signal");
    assert!(
        stderr.contains("standard output was left unfinished"),
        "one line saying what was left unfinished: {stderr}"
    );
}

#[test]
fn ctrl_c_ends_a_run_whose_viewer_accepts_and_never_answers() {
    let dir = common::scratch("interrupt-silent-viewer");
    let listener = std::net::TcpListener::bind("127.0.0.1:0").expect("a loopback port");
    let port = listener.local_addr().expect("its address").port();
    // Accept every connection and hold it open without a byte in answer.
    std::thread::spawn(move || {
        let mut held = Vec::new();
        for stream in listener.incoming().flatten() {
            held.push(stream);
        }
    });
    let url = format!("rerun+http://127.0.0.1:{port}/proxy");
    let child = std::process::Command::new(env!("CARGO_BIN_EXE_discs"))
        .args(["bounce", "--connect", &url])
        .current_dir(&dir)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("start discs");
    let (out, took) = signal_and_wait(child, Duration::from_secs(2), &[libc::SIGINT]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(130), "{stderr}");
    assert!(
        took < ENDS_WITHIN,
        "ended {took:?} after the signal: {stderr}"
    );
}

#[test]
fn a_killed_run_s_temporary_file_is_removed_by_the_next_run_and_a_live_one_is_kept() {
    let dir = common::scratch("interrupt-leftovers");
    let mut killed = std::process::Command::new(env!("CARGO_BIN_EXE_discs"))
        .args([
            "gas",
            "--duration",
            "100000",
            "--save",
            "run.rrd",
            "--quiet",
        ])
        .current_dir(&dir)
        .stderr(std::process::Stdio::null())
        .spawn()
        .expect("start discs");
    let leftover = format!(".run.rrd.{}.partial", killed.id());
    let started = Instant::now();
    while !dir.join(&leftover).exists() {
        assert!(
            started.elapsed() < Duration::from_secs(30),
            "no temporary file"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    killed.kill().expect("SIGKILL");
    killed.wait().expect("reaped");
    // A writer that still runs: any live process, owning a temporary file by its PID.
    let mut live = std::process::Command::new("sleep")
        .arg("30")
        .spawn()
        .expect("start sleep");
    let live_file = format!(".run.rrd.{}.partial", live.id());
    std::fs::write(dir.join(&live_file), b"still being written").expect("write");
    let out = common::discs(&dir, &["bounce", "--save", "run.rrd"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    let _ = live.kill();
    let _ = live.wait();
    assert!(out.status.success(), "{stderr}");
    assert!(
        !dir.join(&leftover).exists(),
        "the killed run's {leftover} is still there"
    );
    assert!(
        stderr.lines().filter(|l| l.contains("removed")).count() == 1 && stderr.contains(&leftover),
        "one line saying what was removed: {stderr}"
    );
    assert_eq!(
        std::fs::read(dir.join(&live_file)).expect("the live writer's file is kept"),
        b"still being written"
    );
}
