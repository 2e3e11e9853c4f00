//! A dt sweep measures each integrator's order on the user's own scene: the slope of its
//! largest |drift| against dt is the method's global order, within [`ORDER_TOLERANCE`], for
//! Euler, semi-implicit Euler, midpoint, RK4 and Verlet on `orbit` while the drift stays
//! small (the first two seconds: one pericentre passage). Euler's energy error at the sweep's
//! coarse steps is over [`EULER_LINEAR_DRIFT`], past the regime where it is proportional to
//! dt, so Euler's order is read on a finer sweep. Midpoint's energy error is of order 2 on
//! eccentric orbits but of order 3 on near-circular ones, where its leading dt² term
//! vanishes (per step on an oscillator, |1 + iωh − ω²h²/2|² = 1 + ω⁴h⁴/4): the scene's 20
//! discs read 2.06, and 200 discs of the same scene, more of them near-circular, 2.49. The recording of a sweep holds the
//! work-precision charts, with one point per dt for every integrator; a single-dt comparison
//! holds none, and lays its boxes out in the entity tree's order. Both hide every plot's
//! legend, which would cover the curves. Every recording's linear drift plot carries its least range, ±1e-12.

use crate::common;
use discs::integrators::Integrator;
use discs::rrd;
use discs::sweep::{families, points};

/// How far an observed order may stray from the method's.
const ORDER_TOLERANCE: f64 = 0.3;
/// A relative energy error above this is no longer proportional to dt for Euler.
const EULER_LINEAR_DRIFT: f64 = 0.05;
/// The sweep of the issue, and the finer one Euler needs.
const SWEEP_DTS_S: [f64; 3] = [0.002, 0.001, 0.0005];
const EULER_DTS_S: [f64; 3] = [1e-4, 5e-5, 2.5e-5];
/// The simulated time of both: one pericentre passage.
const SWEEP_DURATION_S: f64 = 2.0;

fn orders(integrators: &[Integrator], dts_s: &[f64]) -> Vec<(Integrator, Option<f64>, f64)> {
    let entry = discs::scenes::find("orbit").expect("the orbit scene");
    let mut params = (entry.defaults)();
    params.duration_s = SWEEP_DURATION_S;
    let mut scene =
        discs::scenes::compare(entry, &params, integrators, dts_s).expect("a valid sweep");
    let summaries = scene.simulate(&mut ()).expect("the sweep runs");
    families(&points(&scene, &summaries))
        .iter()
        .map(|f| {
            println!("{}", f.line());
            let worst = f.points.iter().map(|p| p.largest_drift).fold(0.0, f64::max);
            (f.integrator, f.order(), worst)
        })
        .collect()
}

#[test]
fn a_sweep_observes_each_methods_order() {
    let lecture = [
        Integrator::Euler,
        Integrator::SemiImplicitEuler,
        Integrator::Midpoint,
        Integrator::Rk4,
        Integrator::Verlet,
    ];
    for (integrator, order, worst) in orders(&lecture, &SWEEP_DTS_S) {
        if integrator == Integrator::Euler {
            assert!(
                worst > EULER_LINEAR_DRIFT,
                "Euler's drift {worst:.2e} is small enough to read its order on the coarse sweep"
            );
            continue;
        }
        let order = order.unwrap_or_else(|| panic!("{integrator} has no order"));
        let theory = f64::from(integrator.order());
        assert!(
            (order - theory).abs() <= ORDER_TOLERANCE,
            "{integrator}: observed order {order:.2}, theory {theory}"
        );
    }
    let euler = orders(&[Integrator::Euler], &EULER_DTS_S);
    let (_, order, _) = euler[0];
    let order = order.expect("Euler has an order");
    assert!(
        (order - 1.0).abs() <= ORDER_TOLERANCE,
        "Euler: observed order {order:.2} on the fine sweep, theory 1"
    );
}

#[test]
fn a_sweep_records_its_work_precision_and_a_single_dt_does_not() {
    let dir = common::scratch("sweep-recording");
    let dts = SWEEP_DTS_S.map(|d| d.to_string()).join(",");
    let run = common::discs(
        &dir,
        &[
            "compare",
            "orbit",
            "--dt",
            &dts,
            "--duration",
            "0.5",
            "--quiet",
        ],
    );
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let c = rrd::read(&dir.join("compare-orbit.rrd")).expect("saved");
    for integrator in Integrator::LECTURE {
        for chart in ["dt", "cost"] {
            let key = format!("/sweep/{chart}/{integrator}/final/runs:Points2D:positions");
            assert_eq!(
                c.static_instances.get(&key).copied(),
                Some(SWEEP_DTS_S.len() as u64),
                "{key}: {:?}",
                c.static_instances.get(&key)
            );
        }
    }
    let legends = c
        .blueprint_components
        .keys()
        .filter(|k| k.ends_with("/PlotLegend"))
        .count();
    // Energy, log drift, drift, speed and momentum: every plot of the orbit's recording.
    assert_eq!(
        legends,
        5,
        "hidden legends: {:?}",
        c.blueprint_components.keys()
    );

    let single = common::scratch("sweep-single-dt");
    let run = common::discs(
        &single,
        &["compare", "orbit", "--duration", "0.5", "--quiet"],
    );
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let c = rrd::read(&single.join("compare-orbit.rrd")).expect("saved");
    let swept: Vec<&String> = c
        .components
        .keys()
        .filter(|k| k.starts_with("/sweep"))
        .collect();
    assert!(swept.is_empty(), "a single dt logged {swept:?}");
    let legends = c
        .blueprint_components
        .keys()
        .filter(|k| k.ends_with("/PlotLegend"))
        .count();
    assert_eq!(legends, 5, "five runs hide every plot's legend too");
    common::has(&c, "/drift/least_range/upper", &["Scalars:scalars"]);
    common::has(&c, "/drift/least_range/lower", &["Scalars:scalars"]);
}

#[test]
fn the_boxes_follow_the_entity_trees_order() {
    let entry = discs::scenes::find("orbit").expect("the orbit scene");
    let scene = discs::scenes::compare(entry, &(entry.defaults)(), &Integrator::LECTURE, &[])
        .expect("a comparison");
    let mut by_rank: Vec<(usize, &str)> = discs::record::tile_ranks(&scene)
        .into_iter()
        .zip(scene.runs.iter().map(|r| r.label.as_str()))
        .collect();
    by_rank.sort_unstable();
    let labels: Vec<&str> = by_rank.iter().map(|&(_, l)| l).collect();
    assert_eq!(
        labels,
        ["euler", "midpoint", "rk4", "semi-implicit-euler", "verlet"],
        "the boxes' order"
    );
}
