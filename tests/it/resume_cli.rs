//! `discs resume` goes on from a recording's checkpoint as the run that was never stopped:
//! - a run of 1 s resumed `--until 2.5` ends in the bits of a run of 2.5 s (their last
//!   checkpoints are the same bytes), and their summary lines agree but for the wall time;
//! - a run stopped by SIGINT and resumed ends in the uninterrupted run's bits;
//! - a truncated recording (cut where it keeps some checkpoints and loses the last) resumes
//!   from its last complete checkpoint, says so, and still ends in the uninterrupted run's
//!   bits;
//! - a `discs compare` recording resumes every integrator's run, each to its own bits;
//! - `discs inspect` lists a run's checkpoints; `--at T` starts from the one at or before T,
//!   and a changed `--dt` is said on the summary line, which then does not claim the
//!   recorded run;
//! - bad input: a file that is not a recording, one without a checkpoint, one whose
//!   checkpoint is of another format, a flag that changes the state's shape, and `--save`
//!   onto the file itself each get one line naming the file or flag and exit 2, and the file
//!   is left as it was.

use crate::common;

use discs::rrd::read_saved;
use std::path::Path;

/// The pile every case resumes: settling, so its checkpoints hold sleepers.
const PILE: [&str; 6] = [
    "collisions",
    "--n",
    "300",
    "--restitution",
    "0.5",
    "--quiet",
];

fn run_ok(dir: &Path, args: &[&str]) -> String {
    let out = common::discs(dir, args);
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(out.status.success(), "discs {args:?} failed: {stderr}");
    String::from_utf8_lossy(&out.stdout).into_owned() + &stderr
}

fn pile(dir: &Path, more: &[&str]) -> String {
    let mut args: Vec<&str> = PILE.to_vec();
    args.extend_from_slice(more);
    run_ok(dir, &args)
}

/// The last checkpoint of the recording's one run: its step and bytes.
fn last_checkpoint(path: &Path) -> (u64, Vec<u8>) {
    let saved = read_saved(path).expect("a recording");
    let list = saved
        .checkpoints
        .get("verlet")
        .expect("run verlet's checkpoints");
    let last = list.last().expect("at least one");
    (last.step, last.bytes.clone())
}

/// A summary line without what depends on the wall clock or the file's name.
fn timeless(line: &str) -> String {
    let first = line.lines().next().unwrap_or_default();
    let head = first.split(" simulated in ").next().unwrap_or_default();
    let tail = first
        .split("disc-steps/s)")
        .nth(1)
        .and_then(|t| t.split("; saved").next())
        .unwrap_or_default();
    format!("{head}{tail}")
}

#[test]
fn a_resumed_run_ends_in_the_bits_and_summary_of_the_run_never_stopped() {
    let dir = common::scratch("resume-continues");
    let whole = run_ok(
        &dir,
        &[&PILE[..5], &["--duration", "2.5", "--save", "whole.rrd"]].concat(),
    );
    pile(&dir, &["--duration", "1", "--save", "part.rrd"]);
    let resumed = run_ok(&dir, &["resume", "part.rrd", "--until", "2.5"]);
    assert!(
        resumed.contains("resumed from part.rrd") && !resumed.contains("branch"),
        "the summary says where the run resumed from: {resumed}"
    );
    let (step, bytes) = last_checkpoint(&dir.join("whole.rrd"));
    let (resumed_step, resumed_bytes) = last_checkpoint(&dir.join("part-resumed.rrd"));
    assert_eq!((resumed_step, step), (2500, 2500), "both end at step 2,500");
    assert!(
        bytes == resumed_bytes,
        "the resumed run's last checkpoint ({} bytes) differs from the uninterrupted run's ({} bytes)",
        resumed_bytes.len(),
        bytes.len()
    );
    assert_eq!(
        timeless(&resumed),
        timeless(&whole),
        "the summary lines differ but for the wall time:\n{resumed}\n{whole}"
    );
}

#[test]
fn a_run_stopped_by_sigint_resumes_to_the_uninterrupted_bits() {
    let dir = common::scratch("resume-sigint");
    let big = |save: &'static str| -> Vec<&'static str> {
        let mut args = PILE.to_vec();
        args[2] = "1500";
        args.extend(["--duration", "3", "--save", save]);
        args
    };
    run_ok(&dir, &big("whole.rrd"));
    let args = big("run.rrd");
    let child = std::process::Command::new(env!("CARGO_BIN_EXE_discs"))
        .args(&args)
        .current_dir(&dir)
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("start discs");
    common::wait_until_recording(&dir, 200_000);
    // SAFETY: sending a signal to our own child process.
    assert_eq!(unsafe { libc::kill(child.id() as i32, libc::SIGINT) }, 0);
    let out = child.wait_with_output().expect("wait for discs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(130), "{stderr}");
    assert!(
        stderr.contains("discs resume run.rrd"),
        "the stop says how to go on: {stderr}"
    );
    let (stopped_at, _) = last_checkpoint(&dir.join("run.rrd"));
    assert!(
        stopped_at > 0 && stopped_at < 3000,
        "the stop's checkpoint is at step {stopped_at}, inside the run"
    );
    let resumed = run_ok(&dir, &["resume", "run.rrd"]);
    assert!(
        resumed.contains(&format!("at step {stopped_at}")),
        "it says where it resumes: {resumed}"
    );
    let (_, whole) = last_checkpoint(&dir.join("whole.rrd"));
    let (step, bytes) = last_checkpoint(&dir.join("run-resumed.rrd"));
    assert_eq!(step, 3000, "the resumed run goes on to the scene's end");
    assert!(
        whole == bytes,
        "stopped at step {stopped_at} and resumed, the run ends in other bits than the run never stopped"
    );
}

#[test]
fn a_truncated_recording_resumes_from_its_last_complete_checkpoint() {
    let dir = common::scratch("resume-truncated");
    pile(
        &dir,
        &[
            "--duration",
            "2",
            "--checkpoint-every",
            "0.25",
            "--save",
            "whole.rrd",
        ],
    );
    let bytes = std::fs::read(dir.join("whole.rrd")).expect("read");
    let saved = read_saved(&dir.join("whole.rrd")).expect("a recording");
    assert_eq!(
        saved.checkpoints["verlet"].len(),
        8,
        "one every 0.25 s, the last at the end"
    );
    // Where the checkpoints fall in the file depends on how the writer batched its chunks,
    // so the cut is searched for: the longest tenth-of-the-file cut that keeps at least one
    // checkpoint and loses the last.
    let cut = (1..10)
        .rev()
        .map(|tenths| bytes.len() * tenths / 10)
        .find(|&cut| {
            std::fs::write(dir.join("cut.rrd"), &bytes[..cut]).expect("write");
            let kept = read_saved(&dir.join("cut.rrd"))
                .ok()
                .and_then(|s| s.checkpoints.get("verlet").map(Vec::len))
                .unwrap_or(0);
            (1..8).contains(&kept)
        })
        .expect("a cut that keeps some checkpoints and loses the last");
    std::fs::write(dir.join("cut.rrd"), &bytes[..cut]).expect("write");
    let out = run_ok(&dir, &["resume", "cut.rrd", "--until", "2"]);
    assert!(
        out.contains("truncated") && out.contains("last complete checkpoint"),
        "a truncated file says so: {out}"
    );
    let (cut_step, _) = last_checkpoint(&dir.join("cut.rrd"));
    assert!(
        cut_step < 2000,
        "the cut kept only checkpoints before the end (last at {cut_step})"
    );
    let (_, whole) = last_checkpoint(&dir.join("whole.rrd"));
    let (_, resumed) = last_checkpoint(&dir.join("cut-resumed.rrd"));
    assert!(
        whole == resumed,
        "resumed from step {cut_step} of the truncated file, the run ends in other bits"
    );
}

#[test]
fn a_comparison_resumes_each_integrators_run_to_its_own_bits() {
    let dir = common::scratch("resume-compare");
    let cmp = |duration: &str, save: &str| {
        let args = [
            "compare",
            "orbit",
            "--integrators",
            "verlet,rk4,ias15",
            "--duration",
            duration,
            "--save",
            save,
            "--quiet",
        ];
        run_ok(&dir, &args);
    };
    cmp("2", "whole.rrd");
    cmp("1", "part.rrd");
    let out = run_ok(&dir, &["resume", "part.rrd", "--until", "2"]);
    assert!(
        out.contains("`discs compare` recording"),
        "it says what it resumes: {out}"
    );
    let whole = read_saved(&dir.join("whole.rrd")).expect("a recording");
    let resumed = read_saved(&dir.join("part-resumed.rrd")).expect("a recording");
    assert_eq!(
        resumed.runs,
        ["verlet", "rk4", "ias15"],
        "the runs in the comparison's order"
    );
    for run in &whole.runs {
        let last =
            |s: &discs::rrd::Saved| s.checkpoints[run].last().map(|c| (c.step, c.bytes.clone()));
        assert!(
            last(&whole) == last(&resumed),
            "{run}: the resumed comparison ends in other bits than the one never stopped"
        );
    }
}

#[test]
fn at_starts_from_the_checkpoint_before_and_a_changed_dt_is_a_branch() {
    let dir = common::scratch("resume-at");
    pile(
        &dir,
        &[
            "--duration",
            "2",
            "--checkpoint-every",
            "0.5",
            "--save",
            "run.rrd",
        ],
    );
    let listed = run_ok(&dir, &["inspect", "run.rrd"]);
    assert!(
        listed.contains("checkpoints of verlet: step 500, 1000, 1500, 2000;"),
        "inspect lists one checkpoint every 0.5 s and the last at the end: {listed}"
    );
    let same = run_ok(
        &dir,
        &[
            "resume", "run.rrd", "--at", "1.2", "--until", "2", "--save", "same.rrd",
        ],
    );
    assert!(
        same.contains("at step 1000 "),
        "--at 1.2 takes the checkpoint at 1 s: {same}"
    );
    let (_, whole) = last_checkpoint(&dir.join("run.rrd"));
    let (_, again) = last_checkpoint(&dir.join("same.rrd"));
    assert!(
        whole == again,
        "resumed at 1 s without a change, the run ends in its own bits"
    );
    let branch = run_ok(
        &dir,
        &[
            "resume",
            "run.rrd",
            "--at",
            "1.2",
            "--dt",
            "0.0005",
            "--save",
            "branch.rrd",
        ],
    );
    assert!(
        branch.contains("--dt 0.0005 s (was 0.001 s)")
            && branch.contains("branch, not the recorded run"),
        "the summary names the change: {branch}"
    );
    let (step, branched) = last_checkpoint(&dir.join("branch.rrd"));
    assert_eq!(step, 1000 + 2000, "1 s more at dt = 0.5 ms from step 1000");
    assert!(branched != whole, "a branch at another dt ends elsewhere");
}

#[test]
fn files_it_cannot_resume_and_flags_it_cannot_take_get_one_line_and_exit_2() {
    let dir = common::scratch("resume-bad");
    pile(&dir, &["--duration", "0.2", "--save", "run.rrd"]);
    std::fs::write(dir.join("text.rrd"), "not a recording\n").expect("write");
    let scene_file = String::from_utf8(
        common::discs(&dir, &["collisions", "--n", "300", "--print-scene"]).stdout,
    )
    .expect("utf-8");
    other_format_recording(&dir.join("other.rrd"), &scene_file);
    no_checkpoint_recording(&dir.join("bare.rrd"), &scene_file);
    let before = std::fs::read(dir.join("run.rrd")).expect("read");
    let cases: [(&[&str], &str); 7] = [
        (&["resume", "text.rrd"], "not an .rrd recording"),
        (&["resume", "missing.rrd"], "missing.rrd"),
        (&["resume", "bare.rrd"], "no checkpoint"),
        (&["resume", "other.rrd"], "another build"),
        (
            &["resume", "run.rrd", "--n", "50", "--duration", "1"],
            "--n",
        ),
        (
            &["resume", "run.rrd", "--save", "run.rrd", "--duration", "1"],
            "--save",
        ),
        (&["resume", "run.rrd"], "--duration"),
    ];
    for (args, named) in cases {
        let out = common::discs(&dir, args);
        let line = common::rejected(&out, &format!("discs {args:?}"));
        assert!(
            line.contains(named),
            "discs {args:?}: the line must name {named}: {line}"
        );
    }
    assert_eq!(
        std::fs::read(dir.join("run.rrd")).expect("read"),
        before,
        "a rejected resume leaves its recording as it was"
    );
    assert!(
        !dir.join("run-resumed.rrd").exists(),
        "a rejected resume writes nothing"
    );
}

/// A recording with the scene file and a checkpoint that says it is of another format.
fn other_format_recording(path: &Path, scene_file: &str) {
    let mut bytes = discs::world::checkpoint::MAGIC.to_vec();
    bytes.extend_from_slice(&(discs::world::checkpoint::CHECKPOINT_FORMAT + 1).to_le_bytes());
    bytes.extend_from_slice(&[0; 64]);
    write_recording(path, scene_file, Some(bytes));
}

/// A recording with the scene file and no checkpoint, as a build before checkpoints wrote.
fn no_checkpoint_recording(path: &Path, scene_file: &str) {
    write_recording(path, scene_file, None);
}

fn write_recording(path: &Path, scene_file: &str, checkpoint: Option<Vec<u8>>) {
    use discs::record::Entities;
    let rec = rerun::RecordingStreamBuilder::new("discs")
        .save(path)
        .expect("open a recording");
    rec.log_static(
        Entities::CHECKPOINT,
        &rerun::AnyValues::default()
            .with_component::<rerun::components::Text>(Entities::SCENE_FILE, [scene_file]),
    )
    .expect("log");
    if let Some(bytes) = checkpoint {
        rec.set_time_sequence("step", 0);
        rec.set_duration_secs("sim_time", 0.0);
        rec.log(
            Entities::checkpoint("verlet"),
            &rerun::AnyValues::default()
                .with_component::<rerun::components::Blob>(Entities::CHECKPOINT_BYTES, [bytes]),
        )
        .expect("log");
    }
    rec.flush_blocking().expect("flush");
}
