//! The accuracy lab's recording: `accuracy.rrd`, read back with rerun's own decoder, shows
//! every point of the lab's convergence table. For each problem and integrator it holds one
//! row of log₁₀ state error per time step whose state error is finite and positive, and one
//! row of log₁₀ energy error per time step whose energy error is, on the `force_evaluations`
//! timeline; a static work-precision curve with the integrator's label; the tables as a static
//! text document; and a default layout. The counts come from the `accuracy.csv` written by
//! the same run, so the recording and the table cannot drift apart unnoticed.

use crate::common;

use discs::rrd::{self, Contents};
use std::collections::BTreeMap;

/// The integrators the test runs the lab with (the whole lab takes about a minute).
const INTEGRATORS: &str = "euler,verlet";
/// Problems of the convergence sweep: each must appear for each integrator.
const PROBLEMS: [&str; 3] = ["ball", "drag-fall", "kepler"];
/// Rows of log₁₀ state error the recording must hold in all, at least: 2 integrators × 3
/// problems × about 13 time steps each. Fewer would mean the sweep shrank and the test
/// proves little.
const MIN_STATE_ROWS: usize = 60;

/// Per (problem, integrator): the time steps of `accuracy.csv` with a finite, positive state
/// error (the larger of position and velocity error) and with a finite, positive energy error.
fn table_counts(csv: &str) -> BTreeMap<(String, String), (usize, usize)> {
    let mut lines = csv.lines();
    let head: Vec<&str> = lines.next().expect("a header").split(',').collect();
    let column = |name: &str| {
        head.iter()
            .position(|h| *h == name)
            .unwrap_or_else(|| panic!("accuracy.csv has no column {name}: {head:?}"))
    };
    let (problem, integrator) = (column("problem"), column("integrator"));
    let (position, velocity, energy) = (
        column("position_error"),
        column("velocity_error"),
        column("energy_error"),
    );
    let shown = |x: f64| x.is_finite() && x > 0.0;
    let mut counts = BTreeMap::new();
    for line in lines {
        let cells: Vec<&str> = line.split(',').collect();
        let number = |k: usize| cells[k].parse::<f64>().unwrap_or(f64::NAN);
        let entry = counts
            .entry((cells[problem].to_string(), cells[integrator].to_string()))
            .or_insert((0, 0));
        if shown(number(position).max(number(velocity))) {
            entry.0 += 1;
        }
        if shown(number(energy)) {
            entry.1 += 1;
        }
    }
    counts
}

fn rows(c: &Contents, entity: &str) -> usize {
    c.rows.get(entity).copied().unwrap_or(0)
}

fn has_static(c: &Contents, entity: &str, components: &[&str]) {
    common::has(c, entity, components);
    assert!(
        c.static_entities.contains(entity),
        "{entity} must be static"
    );
}

#[test]
fn accuracy_rrd_shows_every_point_of_the_convergence_table() {
    let dir = common::scratch("lab-recording");
    let out = common::discs(
        &dir,
        &["accuracy", "--integrators", INTEGRATORS, "--out", "."],
    );
    assert!(
        out.status.success(),
        "discs accuracy failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let csv = std::fs::read_to_string(dir.join("accuracy.csv")).expect("accuracy.csv");
    let counts = table_counts(&csv);
    let c = rrd::read(&dir.join("accuracy.rrd")).expect("accuracy.rrd decodes");
    assert!(
        c.timelines.contains("force_evaluations"),
        "no force_evaluations timeline: {:?}",
        c.timelines
    );
    let mut state_rows = 0;
    for problem in PROBLEMS {
        for integrator in INTEGRATORS.split(',') {
            let key = (problem.to_string(), integrator.to_string());
            let (state, energy) = counts
                .get(&key)
                .copied()
                .unwrap_or_else(|| panic!("accuracy.csv has no rows for {key:?}"));
            let base = format!("/error/{problem}/{integrator}");
            assert_eq!(
                rows(&c, &format!("{base}/log10_state")),
                state,
                "{base}/log10_state: rows, against the table's time steps with a state error"
            );
            assert_eq!(
                rows(&c, &format!("{base}/log10_energy")),
                energy,
                "{base}/log10_energy: rows, against the table's time steps with an energy error"
            );
            state_rows += state;
            has_static(
                &c,
                &format!("/work_precision/{problem}/{integrator}"),
                &["LineStrips2D:strips", "LineStrips2D:labels"],
            );
        }
    }
    assert!(
        state_rows >= MIN_STATE_ROWS,
        "only {state_rows} state-error rows in all; the test would prove little"
    );
    has_static(&c, "/tables", &["TextDocument:text"]);
    assert!(
        c.blueprint_chunks > 0,
        "accuracy.rrd sends no default layout"
    );
}
