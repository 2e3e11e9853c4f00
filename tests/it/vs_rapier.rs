//! The side-by-side with rapier (`discs bench --vs-rapier BIN`) runs both engines on the
//! same discs: the harness is handed a scene file listing every disc of the pile, this side
//! runs that same file, and a harness that ran another number of discs is refused. Checked
//! with a stand-in harness (a shell script) that counts the discs of the file it is given,
//! so that no test builds rapier; the scene file and the recording leave no trace. With
//! `--duration S` both sides run only the pile's first S seconds, into a section of its own
//! whose rapier figure for the whole run is marked as an extrapolation; with `--rapier-limit`
//! a harness that stops short sets the steps both sides run, and the row says it stopped.

use crate::common;
use std::path::Path;
use std::process::{Command, Output};

/// Discs in the piles these tests run: the whole default 10 s takes about a second.
const N: usize = 200;

/// A stand-in harness in `dir` that reports `discs_reported` discs (a shell expression run on
/// the scene file `$1`), 2 s of steps, every body asleep and half its energy lost.
fn stand_in(dir: &Path, discs_reported: &str) -> std::path::PathBuf {
    stand_in_taking(dir, discs_reported, "10000")
}

/// [`stand_in`] reporting `steps` steps taken (a shell expression, which may read the wall
/// limit `$2`).
fn stand_in_taking(dir: &Path, discs_reported: &str, steps: &str) -> std::path::PathBuf {
    let path = dir.join("harness.sh");
    let script = format!(
        "#!/bin/sh\nn={discs_reported}\nsteps={steps}\necho \"rapier2d-f64 0.36: a stand-in, $n discs\"\necho \"discs-vs-rapier n=$n steps=$steps wall_s=2 asleep=$n start_j=100 end_j=50\"\n"
    );
    std::fs::write(&path, script).expect("write the stand-in");
    use std::os::unix::fs::PermissionsExt as _;
    std::fs::set_permissions(&path, std::fs::Permissions::from_mode(0o755)).expect("chmod");
    path
}

/// `discs bench --vs-rapier harness --sizes N --out out` in `dir`, its temporary files in
/// `dir/tmp`.
fn bench(dir: &Path, harness: &Path) -> Output {
    bench_with(dir, harness, &[])
}

/// [`bench`] with `more` flags.
fn bench_with(dir: &Path, harness: &Path, more: &[&str]) -> Output {
    let tmp = dir.join("tmp");
    std::fs::create_dir_all(&tmp).expect("tmp");
    Command::new(env!("CARGO_BIN_EXE_discs"))
        .args(["bench", "--vs-rapier"])
        .arg(harness)
        .args(["--sizes", &N.to_string(), "--out", "out"])
        .args(more)
        .env("TMPDIR", &tmp)
        .current_dir(dir)
        .output()
        .expect("run discs")
}

/// The cells of the e = 0.5 row of a section's table, the first cell empty (before the
/// first `|`).
fn e_half_row(block: &str) -> Vec<&str> {
    block
        .lines()
        .find(|l| l.starts_with("| 0.5 |"))
        .unwrap_or_else(|| panic!("no e = 0.5 row in {block}"))
        .split('|')
        .map(str::trim)
        .collect()
}

/// The cells of the e = 0.5 row of the first-seconds section of `dir/out/performance.md`,
/// whose command must name `flags`.
fn first_seconds_row(dir: &Path, flags: &str) -> Vec<String> {
    let doc = std::fs::read_to_string(dir.join("out/performance.md")).expect("performance.md");
    let block = discs::gendoc::block(&doc, "bench-vs-rapier-first").expect("its section");
    assert!(block.contains(flags), "the command names {flags}: {block}");
    e_half_row(block).into_iter().map(str::to_owned).collect()
}

#[test]
fn both_sides_run_the_same_discs_and_the_table_says_so() {
    let dir = common::scratch("vs-rapier");
    let harness = stand_in(&dir, r#"$(grep -c '^\[\[disc\]\]' "$1")"#);
    let out = bench(&dir, &harness);
    assert!(
        out.status.success(),
        "bench --vs-rapier failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let doc = std::fs::read_to_string(dir.join("out/performance.md")).expect("performance.md");
    let block = discs::gendoc::block(&doc, "bench-vs-rapier").expect("its section");
    let row = e_half_row(block);
    // | e | N | steps | rapier: wall, rate, asleep, ΔE | discs: wall, rate, asleep, ΔE, drift, pushes | ratio |
    assert_eq!(&row[1..4], ["0.5", &N.to_string(), "10000"], "row {row:?}");
    assert_eq!(row[4], "2.00", "the harness's own wall time: {row:?}");
    assert_eq!(
        row[6],
        N.to_string(),
        "the stand-in counted the file's discs: {row:?}"
    );
    assert_eq!(
        row[7], "-5.000e-1",
        "rapier's E_kin + E_pot change: {row:?}"
    );
    assert_eq!(
        row[10],
        N.to_string(),
        "this side's pile sleeps whole: {row:?}"
    );
    let drift: f64 = row[12].parse().expect("drift");
    assert!(
        drift.abs() < 1e-12,
        "this side's drift is round-off: {drift:e}"
    );
    assert_eq!(row[13], "+0.0e0", "and no push: {row:?}");
    assert!(
        common::files_in(&dir.join("tmp")).is_empty(),
        "left behind: {:?}",
        common::files_in(&dir.join("tmp"))
    );
}

#[test]
fn a_harness_that_ran_other_discs_is_refused() {
    let dir = common::scratch("vs-rapier-other");
    let harness = stand_in(&dir, "7");
    let out = bench(&dir, &harness);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "7 discs against {N} must fail");
    assert!(
        stderr.contains("--vs-rapier") && stderr.contains(&format!("not the {N}")),
        "one line naming the flag and the count: {stderr}"
    );
    assert!(
        !dir.join("out/performance.md").exists(),
        "nothing written for a refused comparison"
    );
    assert!(common::files_in(&dir.join("tmp")).is_empty());
}

#[test]
fn the_first_second_is_run_on_both_sides_and_the_whole_run_is_marked_extrapolated() {
    let dir = common::scratch("vs-rapier-first");
    // The stand-in counts the discs only of a file that runs for 1 s.
    let harness = stand_in(
        &dir,
        r#"$(grep -q '^duration_s = 1.0$' "$1" && grep -c '^\[\[disc\]\]' "$1")"#,
    );
    let out = bench_with(&dir, &harness, &["--duration", "1"]);
    assert!(
        out.status.success(),
        "bench --vs-rapier --duration 1 failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let doc = std::fs::read_to_string(dir.join("out/performance.md")).expect("performance.md");
    assert!(
        discs::gendoc::block(&doc, "bench-vs-rapier")
            .is_some_and(|b| b.starts_with("Not measured yet")),
        "the whole-run section is left as it was"
    );
    let row = first_seconds_row(&dir, "--duration 1");
    // | e | N | simulated | steps | rapier: wall, rate, memory | discs: wall, rate, drift | ratio | extrapolated |
    assert_eq!(
        &row[1..5],
        ["0.5", &N.to_string(), "1", "1000"],
        "one simulated second, 1,000 steps here: {row:?}"
    );
    assert_eq!(row[5], "2.00", "the harness's own wall time: {row:?}");
    assert_eq!(
        row[7], "not reported",
        "the stand-in gives no peak memory: {row:?}"
    );
    assert_eq!(
        row[12], "about 20, extrapolated",
        "rapier's 2 s for 1 s of 10, marked as an extrapolation: {row:?}"
    );
    assert!(common::files_in(&dir.join("tmp")).is_empty());
    let refused = common::discs(&dir, &["bench", "--pile", "--duration", "1"]);
    let stderr = String::from_utf8_lossy(&refused.stderr);
    assert_eq!(refused.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("--duration") && stderr.contains("--vs-rapier"),
        "one line naming the flag: {stderr}"
    );
}

#[test]
fn a_harness_stopped_at_its_wall_limit_sets_the_steps_both_sides_run() {
    let dir = common::scratch("vs-rapier-limit");
    // The stand-in takes 300 of the 1,000 steps when given the wall limit of 5 s, all of them
    // without it.
    let harness = stand_in_taking(
        &dir,
        r#"$(grep -c '^\[\[disc\]\]' "$1")"#,
        r#"$([ "$2" = 5 ] && echo 300 || echo 1000)"#,
    );
    let out = bench_with(&dir, &harness, &["--duration", "1", "--rapier-limit", "5"]);
    assert!(
        out.status.success(),
        "bench --vs-rapier --duration 1 --rapier-limit 5 failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let row = first_seconds_row(&dir, "--duration 1 --rapier-limit 5");
    assert_eq!(
        &row[1..5],
        ["0.5", &N.to_string(), "0.3", "300"],
        "this side ran the 300 steps the harness took, 0.3 s: {row:?}"
    );
    assert!(
        row[5].starts_with("2.00, stopped at its wall limit"),
        "the row says the harness stopped: {row:?}"
    );
    assert_eq!(
        row[12], "about 67, extrapolated",
        "rapier's 2 s for 0.3 s of 10, extrapolated: {row:?}"
    );
    assert!(common::files_in(&dir.join("tmp")).is_empty());

    let dir = common::scratch("vs-rapier-limit-none");
    let harness = stand_in_taking(&dir, r#"$(grep -c '^\[\[disc\]\]' "$1")"#, "0");
    let out = bench_with(&dir, &harness, &["--duration", "1", "--rapier-limit", "5"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success(),
        "a harness that took no step must fail"
    );
    assert!(
        stderr.contains("--rapier-limit") && stderr.contains("no step"),
        "one line naming the flag: {stderr}"
    );
    assert!(
        !dir.join("out/performance.md").exists(),
        "nothing written for a refused comparison"
    );
    assert!(common::files_in(&dir.join("tmp")).is_empty());
}
