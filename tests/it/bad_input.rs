//! Bad input: every flag is checked before anything runs. A bad value exits with code 2 and
//! one line on stderr that names the flag and the allowed range; no file is written, and an
//! existing file at the output path is left untouched.

use crate::common;

use common::BAD_INPUT;

/// (scene and flags, the flag the error must name)
const CASES: &[(&[&str], &str)] = &[
    (&["bounce", "--dt", "0"], "--dt"),
    (&["bounce", "--dt", "-0.1"], "--dt"),
    (&["bounce", "--dt", "nan"], "--dt"),
    (&["bounce", "--dt", "inf"], "--dt"),
    (&["bounce", "--dt", "abc"], "--dt"),
    (&["bounce", "--dt", "30"], "--dt"),
    (&["bounce", "--duration", "-1"], "--duration"),
    (&["bounce", "--steps", "0"], "--steps"),
    (&["discs", "--n", "0"], "--n"),
    (&["discs", "--n", "-5"], "--n"),
    (&["discs", "--n", "100000"], "--n"),
    (&["ball", "--n", "3"], "--n"),
    (&["drag", "--n", "1000"], "--n"),
    (&["bounce", "--radius", "0"], "--radius"),
    (&["bounce", "--radius", "-1"], "--radius"),
    (&["bounce", "--radius", "5"], "--radius"),
    (&["discs", "--mass", "0"], "--mass"),
    (&["drag", "--viscosity", "-1"], "--viscosity"),
    (&["drag", "--viscosity", "1,-2"], "--viscosity"),
    (&["bounce", "--restitution", "1.5"], "--restitution"),
    (&["bounce", "--gravity", "-9.81"], "--gravity"),
    (&["bounce", "--width", "0"], "--width"),
    (&["orbit", "--softening", "0"], "--softening"),
    (&["bounce", "--log-every", "0"], "--log-every"),
    (&["gas", "--radius-ratio", "0"], "--radius-ratio"),
    (&["gas", "--radius-ratio", "1.5"], "--radius-ratio"),
    (&["gas", "--radius-ratio", "nan"], "--radius-ratio"),
    (&["bounce", "--integrator", "leapfrog"], "--integrator"),
    (&["bounce", "--save", "missing-folder/out.rrd"], "--save"),
    (&["bounce", "--save", "."], "--save"),
    (&["pinball"], "pinball"),
    (&["bench", "--vs-rapier", "no-such-harness"], "--vs-rapier"),
    (&["bench", "--restitution", "0.5"], "--restitution"),
    (&["bench", "--seeds", "1"], "--seeds"),
    (&["bench", "--rapier-limit", "60"], "--rapier-limit"),
    (&["bench", "--rapier-limit", "0"], "--rapier-limit"),
    (&["bench", "--rapier-limit", "inf"], "--rapier-limit"),
    (&["bench", "--fidelity", "--seeds", "x"], "--seeds"),
    (&["bench", "--fidelity", "--pile"], "--fidelity"),
    (&["bench", "--model", "window"], "--model"),
    (&["bench", "--pile", "--model", "nope"], "--model"),
    (&["bench", "--pile", "--model", "window+wake:0"], "--model"),
    (
        &["bench", "--pile", "--model", "per-step+hold:16"],
        "--model",
    ),
    (&["bench", "--pile", "--model", "lossy+hold:0"], "--model"),
];

#[test]
fn each_bad_value_is_rejected_with_one_line_naming_the_flag() {
    let dir = common::scratch("bad-input");
    for (args, flag) in CASES {
        let out = common::discs(&dir, args);
        let stderr = common::rejected(&out, &format!("discs {args:?}"));
        assert!(
            stderr.contains(flag),
            "discs {args:?}: the error must name {flag}: {stderr:?}"
        );
        assert!(
            common::files_in(&dir).is_empty(),
            "discs {args:?} wrote {:?}",
            common::files_in(&dir)
        );
    }
}

#[test]
fn range_errors_state_the_allowed_range() {
    let dir = common::scratch("bad-input-range");
    for (args, expected) in [
        (&["bounce", "--dt", "-1"][..], "> 0 s"),
        (&["bounce", "--restitution", "2"][..], "[0, 1]"),
        (&["gas", "--radius-ratio", "0"][..], "(0, 1]"),
        (&["discs", "--n", "0"][..], "[1,"),
        (&["bounce", "--integrator", "x"][..], "rk4"),
        (&["pinball"][..], "bounce"),
    ] {
        let stderr = String::from_utf8_lossy(&common::discs(&dir, args).stderr).into_owned();
        assert!(
            stderr.contains(expected),
            "discs {args:?}: expected the range {expected:?} in {stderr:?}"
        );
    }
}

#[test]
fn a_rejected_run_leaves_an_existing_recording_untouched() {
    let dir = common::scratch("bad-input-keep");
    let keep = dir.join("keep.rrd");
    std::fs::write(&keep, b"precious").expect("write");
    for args in [
        &["bounce", "--dt", "0", "--save", "keep.rrd"][..],
        &["discs", "--n", "999999", "--save", "keep.rrd"][..],
    ] {
        let out = common::discs(&dir, args);
        assert_eq!(out.status.code(), Some(BAD_INPUT), "discs {args:?}");
        assert_eq!(
            std::fs::read(&keep).expect("still there"),
            b"precious",
            "discs {args:?} clobbered keep.rrd"
        );
        assert_eq!(
            common::files_in(&dir),
            ["keep.rrd"],
            "discs {args:?} left files behind"
        );
    }
}

#[test]
fn a_closed_stderr_is_not_a_panic() {
    // stderr is a pipe whose reader has gone, as in `discs … 2>&1 | head`: writing the error
    // line fails, and the exit code must still be the one for bad input, not a panic's 101.
    let mut fds = [0; 2];
    // SAFETY: a valid two-element array for pipe(2) to fill.
    assert_eq!(unsafe { libc::pipe(fds.as_mut_ptr()) }, 0, "pipe");
    // SAFETY: both descriptors were just opened by pipe(2) and are owned here.
    let (read_end, write_end) = unsafe {
        use std::os::fd::FromRawFd as _;
        (
            std::os::fd::OwnedFd::from_raw_fd(fds[0]),
            std::os::fd::OwnedFd::from_raw_fd(fds[1]),
        )
    };
    drop(read_end);
    let dir = common::scratch("bad-input-closed-stderr");
    let status = std::process::Command::new(env!("CARGO_BIN_EXE_discs"))
        .args(["bounce", "--dt", "0"])
        .current_dir(&dir)
        .stderr(std::process::Stdio::from(write_end))
        .status()
        .expect("run discs");
    assert_eq!(
        status.code(),
        Some(BAD_INPUT),
        "with stderr closed, discs exited {:?} (101 is a panic)",
        status.code()
    );
}

#[test]
fn inspect_refuses_a_missing_file_or_one_that_is_not_a_recording() {
    let dir = common::scratch("bad-input-inspect");
    std::fs::write(dir.join("README.md"), "# discs\n\nA text file.\n").expect("write text");
    for (file, says) in [
        ("README.md", "not an .rrd recording"),
        ("missing.rrd", "no such file"),
    ] {
        let out = common::discs(&dir, &["inspect", file]);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(
            out.status.code(),
            Some(BAD_INPUT),
            "inspect {file}: {stderr}"
        );
        assert!(
            stderr.lines().count() == 1 && stderr.contains(file) && stderr.contains(says),
            "inspect {file}: one line naming the file and saying {says:?}: {stderr}"
        );
    }
}
