//! Contacts under drag and the central pull do not spoil the integrator's order: with e = 0.5,
//! the `collisions` pile's largest |energy drift| over the run (E_kin + E_pot + E_diss against
//! E0; the final value can pass through zero) falls by at least 2^(p − 0.3) per halving of dt
//! over a sweep of three dt (4× in all), and by at least 2 at each halving, p = 2 for velocity
//! Verlet, both with Stokes drag (`--viscosity 1`) and with the central pull
//! (`--central-strength 50`). A contact stage that pushed discs, or located contacts to a
//! fixed tolerance, would leave a floor that does not shrink with dt: a rate near 0 at the
//! finer halving.
//! On the accuracy lab's many-disc problem (e = 1), explicit Euler's drift is first order and
//! Verlet's stays at round-off.

use crate::common;

/// Verlet's order.
const VERLET_ORDER: f64 = 2.0;
/// How far below the order the rate over the whole sweep may fall (the pile's contacts
/// reorder as dt changes, so the drift is not exactly a power of dt).
const ORDER_SLACK: f64 = 0.3;
/// The least rate of any one halving: the reordering moves a single halving's rate by up to
/// half an order either way (1.5 and 2.9 in turn for the central pull with gravity), while a
/// floor in the drift brings it near 0.
const LEAST_HALVING_RATE: f64 = 1.0;
/// Simulated seconds per run: long enough for the pile to form and take thousands of contacts.
const DURATION_S: f64 = 2.0;
/// A run whose pile formed took at least this many contacts, at every dt of the sweep (the
/// fewest, 4,585, at 2 ms under drag).
const PILE_CONTACTS: u64 = 3_000;

/// The largest |drift| over the run of the e = 0.5 pile with `force` at each dt in turn, with its contacts.
fn drifts(force: impl Fn(&mut discs::scenes::SceneParams), dts_s: &[f64]) -> Vec<(f64, u64)> {
    dts_s
        .iter()
        .map(|&dt_s| {
            let mut scene = common::scene("collisions", |p| {
                p.restitution = 0.5;
                p.dt_s = dt_s;
                p.duration_s = DURATION_S;
                p.log_every = Some(u64::MAX);
                force(p);
            });
            let summaries = scene.simulate(&mut ()).expect("no blow-up");
            let c = scene.runs[0].world.collisions.as_ref().expect("collides");
            (summaries[0].max_abs_drift, c.stats.total_contacts)
        })
        .collect()
}

/// The time steps of a sweep, in seconds.
const DTS_S: [f64; 3] = [2e-3, 1e-3, 5e-4];
/// Finer ones, for the central pull with gravity: at 2 ms the few discs that fall close past
/// the centre dominate the drift, and where they pass changes with dt.
const FINE_DTS_S: [f64; 3] = [1e-3, 5e-4, 2.5e-4];

fn assert_converges(name: &str, dts_s: [f64; 3], force: impl Fn(&mut discs::scenes::SceneParams)) {
    let d = drifts(force, &dts_s);
    assert!(
        d.iter().all(|&(_, contacts)| contacts > PILE_CONTACTS),
        "{name}: contacts {d:?}: the pile never formed, the test proves nothing"
    );
    for k in 1..d.len() {
        let rate = (d[k - 1].0 / d[k].0).log2();
        assert!(
            rate >= LEAST_HALVING_RATE,
            "{name}: largest |drift| {:e} at dt {} s, {:e} at dt {} s: rate {rate:.2}, expected ≥ {LEAST_HALVING_RATE}",
            d[k - 1].0,
            dts_s[k - 1],
            d[k].0,
            dts_s[k],
        );
    }
    let last = d.len() - 1;
    let rate = (d[0].0 / d[last].0).log2() / last as f64;
    assert!(
        rate >= VERLET_ORDER - ORDER_SLACK,
        "{name}: largest |drift| {:e} at dt {} s, {:e} at dt {} s: {rate:.2} per halving, expected ≥ {}",
        d[0].0,
        dts_s[0],
        d[last].0,
        dts_s[last],
        VERLET_ORDER - ORDER_SLACK
    );
}

#[test]
fn the_inelastic_pile_under_drag_converges_at_verlets_order() {
    assert_converges("drag 1 Pa·s", DTS_S, |p| p.viscosities_pa_s = vec![1.0]);
}

#[test]
fn the_inelastic_pile_under_the_central_pull_converges_at_verlets_order() {
    assert_converges("central pull 50 m³/s²", FINE_DTS_S, |p| {
        p.central_strength_m3_s2 = 50.0
    });
}

#[test]
fn the_inelastic_pile_under_the_central_pull_alone_converges_at_verlets_order() {
    // No gravity: the pile forms at the centre, where the pull is hundreds of times the one at
    // the box's edge, so the rest speed must follow the local pull to keep its gaps open.
    assert_converges("central pull 50 m³/s², no gravity", DTS_S, |p| {
        p.central_strength_m3_s2 = 50.0;
        p.gravity_m_s2 = 0.0;
    });
}

/// Verlet's |drift| on the lab's many-disc problem: exact under gravity, so round-off.
const MANY_DISCS_ROUND_OFF: f64 = 1e-12;

#[test]
fn the_labs_many_disc_problem_shows_the_integrators_own_order() {
    // `discs accuracy`'s collisions problem (e = 1, gravity): with the contacts exact, the
    // drift is the integrator's. Explicit Euler's halves with dt (first order); Verlet's,
    // exact under constant gravity, stays at round-off at every dt.
    use discs::integrators::Integrator;
    use discs::lab;
    let euler: Vec<_> = [2e-3, 1e-3]
        .iter()
        .map(|&dt| lab::many_discs(Integrator::Euler, dt))
        .collect();
    let rate = (euler[0].final_drift / euler[1].final_drift).abs().log2();
    assert!(
        (rate - 1.0).abs() <= ORDER_SLACK && euler.iter().all(|m| m.contacts_per_step > 1.0),
        "euler on the many-disc problem: {euler:?}, rate {rate:.2}, expected 1 ± {ORDER_SLACK}"
    );
    for dt_s in lab::MANY_DISCS_DTS_S {
        let m = lab::many_discs(Integrator::Verlet, dt_s);
        assert!(
            m.final_drift.abs() <= MANY_DISCS_ROUND_OFF,
            "verlet at dt {dt_s} s: drift {:e} (goal {MANY_DISCS_ROUND_OFF:e}) with {:.1} contacts per step",
            m.final_drift,
            m.contacts_per_step
        );
    }
}
