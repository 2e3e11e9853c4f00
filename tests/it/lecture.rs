//! `discs lecture` tells the lecture with the runs' own numbers: its recording holds the
//! four chapters, each with its text, reads back complete and stays under
//! [`MAX_RECORDING_BYTES`]; a Taylor polynomial with more terms is closer to f one unit from
//! π (the degree-1 error checked against its closed form, |f(x) + e^(−π)·(x − π)|); the
//! lecture's loop gains energy over ten bounces while the event-exact bounce keeps it within
//! [`EXACT_BOUNCE_TOLERANCE`]; and every figure a text quotes is the figure of an
//! independent run of the same scene.

use crate::common;
use discs::integrators::Integrator;
use discs::lecture::{self, figure, Facts, CHAPTERS};
use std::f64::consts::PI;

/// The largest recording a class should have to load.
const MAX_RECORDING_BYTES: u64 = 50_000_000;
/// How far the event-exact bounce may move its energy over ten bounces.
const EXACT_BOUNCE_TOLERANCE: f64 = 1e-12;

fn facts() -> Facts {
    lecture::run(&rerun::RecordingStream::disabled()).expect("the lecture runs")
}

#[test]
fn the_recording_holds_four_chapters_with_their_texts() {
    let dir = common::scratch("lecture");
    let run = common::discs(&dir, &["lecture"]);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let said = String::from_utf8_lossy(&run.stdout);
    assert!(said.contains("MB, written in"), "{said}");
    let path = dir.join("lecture.rrd");
    let c = discs::rrd::read(&path).expect("a complete recording");
    for (root, _, _) in CHAPTERS {
        common::has(&c, &format!("/{root}/text"), &["TextDocument:text"]);
    }
    assert!(c.blueprint_chunks > 0, "no layout");
    let bytes = std::fs::metadata(&path).expect("saved").len();
    assert!(bytes <= MAX_RECORDING_BYTES, "{bytes} bytes");
    let bad = common::discs(&dir, &["lecture", "--chapter", "5"]);
    assert_eq!(bad.status.code(), Some(2));
    common::rejected(&bad, "--chapter");
}

#[test]
fn more_terms_are_closer_and_the_lecture_loop_gains_energy() {
    let f = facts();
    for (k, errors) in f.taylor_errors.iter().enumerate() {
        assert!(
            errors[2] < errors[1] && errors[1] < errors[0],
            "π {} 1: errors of 1, 2, 5 terms {errors:?}",
            if k == 0 { "−" } else { "+" }
        );
    }
    for (k, x) in [PI - 1.0, PI + 1.0].into_iter().enumerate() {
        let closed = (lecture::f(x) + (-PI).exp() * (x - PI)).abs();
        assert!(
            (f.taylor_errors[k][0] / closed - 1.0).abs() < 1e-12,
            "degree 1 at {x}: {} against {closed}",
            f.taylor_errors[k][0]
        );
    }
    assert!(
        f.lecture_gain > EXACT_BOUNCE_TOLERANCE && f.lecture_gain > f.exact_drift,
        "the lecture loop changed its energy by {:e}, the event bounce by {:e}",
        f.lecture_gain,
        f.exact_drift
    );
    assert!(
        f.exact_drift <= EXACT_BOUNCE_TOLERANCE,
        "the event bounce moved its energy by {:e}",
        f.exact_drift
    );
}

#[test]
fn every_quoted_figure_is_an_independent_runs() {
    let f = facts();
    let texts: Vec<String> = (0..CHAPTERS.len()).map(|k| lecture::text(k, &f)).collect();
    for errors in f.taylor_errors {
        for e in errors {
            assert!(
                texts[0].contains(&figure(e)),
                "chapter 1 lacks {}",
                figure(e)
            );
        }
    }
    assert!(texts[1].contains(&figure(f.lecture_gain)));
    assert!(texts[1].contains(&figure(f.exact_drift)));
    // Chapter 3, run again on its own.
    let methods = [Integrator::Midpoint, Integrator::Rk4, Integrator::Verlet];
    for (scene, figures) in &f.better {
        let entry = discs::scenes::find(scene).expect("a scene");
        let mut params = (entry.defaults)();
        params.log_every = lecture::log_every(params.duration_s, params.dt_s);
        let mut again = discs::scenes::compare(entry, &params, &methods, &[]).expect("valid");
        let summaries = again.simulate(&mut ()).expect("runs");
        for ((r, s), quoted) in again.runs.iter().zip(&summaries).zip(figures) {
            assert_eq!(r.label, quoted.label);
            assert_eq!(s.max_abs_drift, quoted.largest_drift, "{scene} {}", r.label);
            assert_eq!(r.world.force_evaluations, quoted.force_evaluations);
            let cell = figure(s.max_abs_drift);
            assert!(
                texts[2].contains(&cell),
                "chapter 3 lacks {scene} {}: {cell}",
                r.label
            );
        }
    }
    // Chapter 4, each task's final drift, from its own run.
    for ((task, figures), (_, scene, restitution)) in f.tasks.iter().zip(lecture::TASKS) {
        let mut again = common::scene(scene, |p| {
            if let Some(e) = restitution {
                p.restitution = e;
            }
            p.duration_s = p.duration_s.min(10.0);
            p.log_every = lecture::log_every(p.duration_s, p.dt_s);
        });
        let summaries = again.simulate(&mut ()).expect("runs");
        for ((s, r), quoted) in summaries.iter().zip(&again.runs).zip(figures) {
            assert_eq!(s.final_drift, quoted.final_drift, "{task} {}", quoted.label);
            let asleep = (r.world.discs.sleeping(), r.world.discs.len());
            assert_eq!(asleep, quoted.asleep, "{task} {}", quoted.label);
            if asleep.0 > 0 {
                let said = format!("{} of {} discs asleep", asleep.0, asleep.1);
                assert!(texts[3].contains(&said), "chapter 4 lacks {task}: {said}");
            }
            let cell = format!("{} {}", quoted.label, figure(s.final_drift));
            assert!(texts[3].contains(&cell), "chapter 4 lacks {task}: {cell}");
        }
    }
}
