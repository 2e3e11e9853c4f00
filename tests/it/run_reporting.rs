//! What a run tells its user, through the real binary: `discs compare` puts every integrator
//! of one scene in one recording, each under its own entity path with its own drift curve;
//! every run ends with one summary line (steps, simulated time, wall time, disc-steps per
//! second, final drift, output path) that `--quiet` silences; and a viewer that cannot be
//! started or reached is reported in one line with a non-zero exit, never a panic. `compare`
//! works for every scene, and every example runs and writes a readable recording. A run that
//! would take over a minute (counting the contacts of an inelastic pile's collapse) or write over
//! 100 MB is announced first, with its estimate, and no default scene is.
//! A run whose energy ends more than 10% from its start says so on its summary line, with
//! advice, and still exits 0; a run within 10% says nothing of it.

use crate::common;

use discs::rrd;

#[test]
fn compare_records_each_integrator_under_its_own_path() {
    let dir = common::scratch("run-compare");
    let out = common::discs(
        &dir,
        &[
            "compare",
            "orbit",
            "--integrators",
            "euler,verlet,rk4",
            "--steps",
            "100",
        ],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let c = rrd::read(&dir.join("compare-orbit.rrd"))
        .expect("compare-orbit.rrd saved in the current folder");
    for integrator in ["euler", "verlet", "rk4"] {
        for path in [
            format!("/world/{integrator}/discs"),
            format!("/drift/{integrator}"),
        ] {
            assert!(
                c.components.contains_key(&path),
                "no {path}; entities {:?}",
                c.components.keys().collect::<Vec<_>>()
            );
        }
    }
    assert!(
        c.blueprint_chunks > 0,
        "the comparison has no default layout"
    );
}

#[test]
fn compare_over_a_viscosity_sweep_labels_runs_by_integrator_and_viscosity() {
    let dir = common::scratch("run-compare-drag");
    let out = common::discs(
        &dir,
        &[
            "compare",
            "drag",
            "--integrators",
            "rk4,exp-leapfrog",
            "--viscosity",
            "1,5",
            "--steps",
            "50",
        ],
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let c = rrd::read(&dir.join("compare-drag.rrd")).expect("saved");
    for run in [
        "rk4/mu_1",
        "rk4/mu_5",
        "exp-leapfrog/mu_1",
        "exp-leapfrog/mu_5",
    ] {
        assert!(
            c.components.contains_key(&format!("/drift/{run}")),
            "no drift curve for {run}"
        );
    }
}

#[test]
fn a_run_ends_with_one_summary_line_that_quiet_silences() {
    let dir = common::scratch("run-summary");
    let out = common::discs(&dir, &["bounce", "--steps", "300"]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(
        stdout.trim_end().lines().count(),
        1,
        "expected one summary line, got {stdout:?}"
    );
    for part in [
        "300 steps",
        "s simulated in",
        "disc-steps/s",
        "final drift",
        "rerun bounce.rrd",
    ] {
        assert!(
            stdout.contains(part),
            "the summary lacks {part:?}: {stdout:?}"
        );
    }
    let quiet = common::discs(
        &dir,
        &["bounce", "--steps", "300", "--quiet", "--save", "q.rrd"],
    );
    assert!(
        quiet.status.success() && quiet.stdout.is_empty(),
        "--quiet printed {:?}",
        String::from_utf8_lossy(&quiet.stdout)
    );
    assert!(
        dir.join("q.rrd").exists(),
        "--quiet must still save the recording"
    );
}

#[test]
fn an_unreachable_or_missing_viewer_is_one_line_and_a_non_zero_exit() {
    let dir = common::scratch("run-viewer");
    // Port 1 on loopback: nothing listens there.
    let connect = common::discs(
        &dir,
        &[
            "bounce",
            "--steps",
            "10",
            "--connect",
            "rerun+http://127.0.0.1:1/proxy",
        ],
    );
    let stderr = String::from_utf8_lossy(&connect.stderr);
    assert_eq!(
        connect.status.code(),
        Some(1),
        "--connect to nothing: {stderr}"
    );
    assert_eq!(
        stderr.trim_end().lines().count(),
        1,
        "--connect: one line expected, got {stderr:?}"
    );
    assert!(
        stderr.contains("--connect") && !stderr.contains("panicked"),
        "{stderr}"
    );
    // An empty PATH: no `rerun` executable can be found to spawn.
    let spawn = std::process::Command::new(env!("CARGO_BIN_EXE_discs"))
        .args(["bounce", "--steps", "10", "--spawn"])
        .current_dir(&dir)
        .env("PATH", dir.join("no-such-folder"))
        .output()
        .expect("run discs");
    let stderr = String::from_utf8_lossy(&spawn.stderr);
    assert_eq!(
        spawn.status.code(),
        Some(1),
        "--spawn without a viewer: {stderr}"
    );
    assert_eq!(
        stderr.trim_end().lines().count(),
        1,
        "--spawn: one line expected, got {stderr:?}"
    );
    assert!(
        stderr.contains("pip install rerun-sdk"),
        "--spawn should say how to install a viewer: {stderr}"
    );
    assert!(
        common::files_in(&dir).is_empty(),
        "no recording should be written: {:?}",
        common::files_in(&dir)
    );
}

#[test]
fn compare_works_for_every_scene() {
    let dir = common::scratch("run-compare-all");
    for entry in discs::scenes::SCENES {
        let out = common::discs(
            &dir,
            &[
                "compare",
                entry.name,
                "--integrators",
                "verlet,rk4",
                "--steps",
                "20",
                "--quiet",
            ],
        );
        assert!(
            out.status.success(),
            "compare {}: {}",
            entry.name,
            String::from_utf8_lossy(&out.stderr)
        );
        let c = rrd::read(&dir.join(format!("compare-{}.rrd", entry.name))).expect("saved");
        assert!(
            c.components.keys().any(|k| k.starts_with("/world/rk4")),
            "compare {}: no rk4 run",
            entry.name
        );
    }
}

#[test]
fn every_example_runs_and_writes_its_recording() {
    // `cargo test` builds the examples next to the binary.
    let examples = std::path::Path::new(env!("CARGO_BIN_EXE_discs"))
        .parent()
        .expect("target folder")
        .join("examples");
    let dir = common::scratch("run-examples");
    let names = [
        "quickstart",
        "taylor_series",
        "bouncing_ball",
        "task1_bounce",
        "task2_random_discs",
        "task3_drag",
        "task4_collisions",
        "task5_orbit",
    ];
    // `cargo test --test it` alone builds no example: one older than the library it links
    // would test old code, so say how to build them instead of running it.
    let library = examples.with_file_name("libdiscs.rlib");
    let modified = |p: &std::path::Path| std::fs::metadata(p).and_then(|m| m.modified()).ok();
    for name in names {
        let binary = examples.join(name);
        let (built, lib) = (modified(&binary), modified(&library));
        assert!(
            built.is_some() && built >= lib,
            "example {name} is missing or older than the library ({}); `cargo test --release` \
             builds the examples, or `cargo build --release --examples`",
            binary.display()
        );
        let out = std::process::Command::new(&binary)
            .current_dir(&dir)
            .output()
            .unwrap_or_else(|e| panic!("run example {name}: {e}"));
        assert!(
            out.status.success(),
            "example {name} failed: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        rrd::read(&dir.join(format!("{name}.rrd")))
            .unwrap_or_else(|e| panic!("example {name}: {e:#}"));
    }
}

#[test]
fn a_long_run_is_announced_with_its_estimate_before_it_starts() {
    // 2·10⁹ steps of one disc, one frame in 10 steps: minutes of work and gigabytes of file.
    let dir = common::scratch("run-reporting-estimate");
    let first = first_stderr_line(
        &dir,
        &[
            "bounce",
            "--steps",
            "2000000000",
            "--log-every",
            "10",
            "--save",
            "big.rrd",
        ],
    );
    assert!(
        first.starts_with("warning: this run will take about") && first.contains("--log-every"),
        "expected the estimate with the flag that shrinks the file, got {first:?}"
    );
    // And an ordinary run says nothing of the kind.
    let out = common::discs(&dir, &["bounce", "--steps", "100", "--save", "small.rrd"]);
    assert!(
        !String::from_utf8_lossy(&out.stderr).contains("this run will take"),
        "a short run must not be announced"
    );
}

/// How long a run may take to say its first line on stderr.
const FIRST_LINE_WITHIN: std::time::Duration = std::time::Duration::from_secs(30);

/// The first line a run writes on stderr within [`FIRST_LINE_WITHIN`] (empty if none), after
/// which it is stopped.
fn first_stderr_line(dir: &std::path::Path, args: &[&str]) -> String {
    use std::io::BufRead as _;
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_discs"))
        .args(args)
        .current_dir(dir)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("start discs");
    let stderr = child.stderr.take().expect("stderr");
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let mut first = String::new();
        let _ = std::io::BufReader::new(stderr).read_line(&mut first);
        let _ = tx.send(first);
    });
    let first = rx.recv_timeout(FIRST_LINE_WITHIN).unwrap_or_default();
    let _ = child.kill();
    let _ = child.wait();
    first
}

/// The longest run, in seconds, and the largest recording, in bytes, that may start unannounced.
const UNANNOUNCED: (f64, f64) = (60.0, 1e8);

#[test]
fn a_collapsing_pile_is_announced_by_its_contacts_and_no_default_scene_is() {
    // 10⁵ discs at e = 0.5 for 1 s: 10⁸ disc-steps, seconds at the rate of a sleeping pile,
    // but the first tenth of a collapse of some 7·10⁸ contacts, which takes minutes.
    let dir = common::scratch("run-reporting-collapse");
    let args = [
        "collisions",
        "--restitution",
        "0.5",
        "--n",
        "100000",
        "--duration",
        "1",
        "--save",
        "pile.rrd",
    ];
    let first = first_stderr_line(&dir, &args);
    assert!(
        first.starts_with("warning: this run will take about") && first.contains(" min "),
        "expected the collapse announced in minutes, got {first:?}"
    );
    for entry in discs::scenes::SCENES {
        let scene = entry.build((entry.defaults)()).expect("the defaults build");
        let e = scene.estimate();
        assert!(
            e.seconds <= UNANNOUNCED.0 && e.bytes <= UNANNOUNCED.1,
            "default {} would be announced: {:.0} s, {:.0} bytes",
            entry.name,
            e.seconds,
            e.bytes
        );
    }
}

#[test]
fn a_run_that_drifts_past_ten_percent_says_so_and_still_exits_zero() {
    let dir = common::scratch("run-drift-warning");
    // The lecture's Euler at dt = 1 s: the energy grows five-fold in 10 steps.
    let out = common::discs(&dir, &["ball", "--integrator", "euler", "--dt", "1"]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(
        out.status.code(),
        Some(0),
        "a blow-up shown is not a failure"
    );
    let lines: Vec<&str> = stdout.lines().collect();
    assert_eq!(lines.len(), 1, "one summary line: {stdout}");
    assert!(
        lines[0].contains("final drift +5.145e0")
            && lines[0].contains("warning: euler ended +515%"),
        "the summary line must say how far the energy moved: {stdout}"
    );
    assert!(
        lines[0].contains("--dt") && lines[0].contains("verlet"),
        "and what to do about it: {stdout}"
    );
    // The default lecture ball drifts 9.8%: within the bound, nothing is said.
    let out = common::discs(&dir, &["ball"]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success()
            && stdout.contains("final drift +9.793e-2")
            && !stdout.contains("warning"),
        "a run within 10% carries no warning: {stdout}"
    );
}
