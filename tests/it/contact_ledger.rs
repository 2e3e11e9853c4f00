//! Contacts under gravity keep the energy ledger: with e = 1 the `collisions` scene's drift
//! stays at round-off over its whole default run (N = 200, Verlet, dt 1 ms, 10 s) with no
//! overlap push and no overlap deeper than 1e-9 of a radius; two discs dropped onto each other
//! collide at the closed-form time; and with e = 0.8 and e = 0, asleep or awake, the pile's drift and its
//! correction series stay below 1e-9 of E0 over the whole default run, with no push: every
//! joule an inelastic contact takes is in E_diss at that contact.

use crate::common;

/// The goal for the elastic pile's |final drift| (Verlet is exact under constant gravity, so
/// anything above round-off would be the contact stage's).
const ELASTIC_DRIFT: f64 = 1e-10;
/// Deepest overlap allowed after any step with e = 1, as a fraction of the smaller radius.
const ELASTIC_OVERLAP: f64 = 1e-9;
/// The goal for the inelastic piles' |drift| and correction series (e = 0.8 and 0), relative to
/// |E0|: measured below 1e-14.
const INELASTIC_DRIFT: f64 = 1e-9;
/// The deepest overlap an inelastic pile may leave to the next step, as a fraction of the
/// smaller radius: measured 4.1e-3 at e = 0 and 1.7e-4 at e = 0.8.
const INELASTIC_OVERLAP: f64 = 1e-2;

#[test]
fn the_elastic_pile_under_gravity_keeps_its_energy_to_round_off() {
    let mut scene = common::scene("collisions", |p| p.log_every = Some(1));
    assert!(scene.params.gravity_m_s2 > 0.0 && scene.params.restitution == 1.0);
    let mut watch = common::OverlapWatch::default();
    let summaries = scene.simulate(&mut watch).expect("no blow-up");
    let c = scene.runs[0].world.collisions.as_ref().expect("collides");
    assert!(
        c.stats.total_contacts > 10_000,
        "only {} contacts: the test proves nothing",
        c.stats.total_contacts
    );
    let drift = summaries[0].final_drift;
    assert!(
        drift.abs() <= ELASTIC_DRIFT,
        "final drift {drift:e} (goal {ELASTIC_DRIFT:e}) over {} contacts",
        c.stats.total_contacts
    );
    assert!(
        watch.deepest <= ELASTIC_OVERLAP,
        "an overlap of {:e} of a radius (goal {ELASTIC_OVERLAP:e})",
        watch.deepest
    );
    assert_eq!(
        c.stats.overlap_pushes, 0,
        "every contact must be resolved at its moment"
    );
}

#[test]
fn two_discs_dropped_onto_each_other_collide_at_the_closed_form_time() {
    // Disc A at rest on nothing (it falls), disc B below it falling faster: under uniform
    // gravity their separation closes linearly, so they touch at t = gap / closing speed.
    use discs::forces::Body;
    use discs::store::Discs;
    use glam::DVec2;
    let body = Body {
        mass_kg: 1.0,
        radius_m: 0.1,
    };
    let (gap_m, closing_m_s) = (0.31, 2.0);
    for e in [1.0, 0.5] {
        let mut discs = Discs::default();
        discs.push(DVec2::new(5.0, 5.0), DVec2::ZERO, body, [255, 0, 0]);
        discs.push(
            DVec2::new(5.0, 5.0 + 2.0 * body.radius_m + gap_m),
            DVec2::new(0.0, -closing_m_s),
            body,
            [0, 0, 255],
        );
        let dt_s = 0.01;
        let mut w = common::colliding_under_gravity(discs, (10.0, 100.0), dt_s, e);
        let contact_s = gap_m / closing_m_s; // 0.155 s: mid-step, not on a boundary
        let steps = 20;
        let e0 = w.energy();
        for _ in 0..steps {
            w.step().expect("finite");
        }
        // After the impact the relative velocity along the line is −e times the closing one,
        // and the centre of mass falls freely.
        let t = steps as f64 * dt_s;
        let rel_v = (w.discs.vel_m_s[1] - w.discs.vel_m_s[0]).y;
        assert!(
            (rel_v - e * closing_m_s).abs() < 1e-12,
            "e = {e}: relative velocity {rel_v} after the impact, expected {}",
            e * closing_m_s
        );
        // Relative position: the gap closes until contact_s, then opens at e·closing.
        let sep = (w.discs.pos_m[1] - w.discs.pos_m[0]).y - 2.0 * body.radius_m;
        let expected = e * closing_m_s * (t - contact_s);
        assert!(
            (sep - expected).abs() < 1e-12,
            "e = {e}: gap {sep} m at t = {t} s, expected {expected} m (contact at {contact_s} s)"
        );
        // The ledger: the kinetic energy the impact took is in E_diss exactly.
        let lost_j = 0.5 * 0.5 * closing_m_s * closing_m_s * (1.0 - e * e);
        let e1 = w.energy();
        assert!(
            (e1.dissipated_j - lost_j).abs() < 1e-12 && e1.drift_from(&e0).abs() < 1e-14,
            "e = {e}: dissipated {} J (expected {lost_j} J), drift {:e}",
            e1.dissipated_j,
            e1.drift_from(&e0)
        );
    }
}

#[test]
fn inelastic_piles_keep_the_ledger_exact_with_no_push() {
    // The whole default run (N = 200, Verlet, dt 1 ms, 10 s): the discs fall, collide, lose
    // most of their energy and settle into a pile, asleep (the default) or hopping (sleeping
    // off). Every joule lost is in E_diss at its contact, so the drift stays at round-off.
    for (e, sleep_speed_m_s) in [(0.8, None), (0.0, None), (0.8, Some(0.0)), (0.0, Some(0.0))] {
        let mut scene = common::scene("collisions", |p| {
            p.restitution = e;
            p.log_every = Some(100);
            p.sleep_speed_m_s = sleep_speed_m_s;
        });
        let e = format!("{e} (sleep speed {sleep_speed_m_s:?})");
        let mut watch = common::OverlapWatch::default();
        let summaries = scene.simulate(&mut watch).expect("no blow-up");
        let w = &scene.runs[0].world;
        let c = w.collisions.as_ref().expect("collides");
        let lost = w.energy().dissipated_j / w.energy().total_j();
        assert!(
            lost > 0.1,
            "e = {e}: only {lost:e} of the energy was dissipated: the test proves nothing"
        );
        let drift = summaries[0].final_drift;
        assert!(
            drift.abs() <= INELASTIC_DRIFT && summaries[0].max_abs_drift <= INELASTIC_DRIFT,
            "e = {e}: final drift {drift:e}, largest {:e} (goal {INELASTIC_DRIFT:e}) over {} \
             contacts",
            summaries[0].max_abs_drift,
            c.stats.total_contacts
        );
        assert!(
            watch.correction.abs() <= INELASTIC_DRIFT,
            "e = {e}: correction series at {:e} (goal {INELASTIC_DRIFT:e})",
            watch.correction
        );
        assert_eq!(
            c.stats.overlap_pushes, 0,
            "e = {e}: no contact may be left to a push"
        );
        // Overlaps left to the next step are documented for e < 1 (`docs/physics.md`, Limits).
        println!(
            "e = {e}: {} overlaps left, the deepest {:e} of a radius",
            c.stats.overlaps_left, c.stats.deepest_overlap
        );
        assert!(
            c.stats.deepest_overlap <= INELASTIC_OVERLAP,
            "e = {e}: an overlap of {:e} of a radius was left (goal {INELASTIC_OVERLAP:e})",
            c.stats.deepest_overlap
        );
    }
}

#[test]
fn without_the_tc_rule_an_inelastic_pile_collapses_into_pushes() {
    // The guard for the test above: the same e = 0 pile with the TC rule off takes ever more
    // impulses at one instant where a falling cluster meets the floor, runs out of events and
    // must push. So the pile above does exercise inelastic collapse. (Awake: a pile that
    // sleeps follows more events per disc and step, and at this size never runs out.)
    let mut scene = common::scene("collisions", |p| {
        p.restitution = 0.0;
        p.duration_s = 1.5;
        p.log_every = Some(100);
        p.sleep_speed_m_s = Some(0.0);
    });
    scene.runs[0].world.law.tc = discs::law::TcRule::Off;
    let mut watch = common::OverlapWatch::default();
    scene.simulate(&mut watch).expect("no blow-up");
    let c = scene.runs[0].world.collisions.as_ref().expect("collides");
    assert!(
        c.stats.overlap_pushes > 0 && watch.correction.abs() > INELASTIC_DRIFT,
        "without the TC rule: {} pushes, correction {:e}",
        c.stats.overlap_pushes,
        watch.correction
    );
}

/// The long elastic pile's |drift| bound over 10⁵ steps.
const LONG_PILE_DRIFT: f64 = 1e-9;

#[test]
fn a_long_elastic_pile_keeps_its_energy_over_a_hundred_thousand_steps() {
    let mut scene = common::scene("collisions", |p| {
        p.duration_s = 100.0; // 10⁵ steps of 1 ms
        p.log_every = Some(1000);
    });
    assert_eq!(scene.params.steps(), 100_000);
    let mut watch = common::OverlapWatch::default();
    let summaries = scene.simulate(&mut watch).expect("no blow-up");
    let worst = summaries[0].max_abs_drift;
    let c = scene.runs[0].world.collisions.as_ref().expect("collides");
    assert!(
        worst <= LONG_PILE_DRIFT,
        "largest |drift| {worst:e} over 10⁵ steps and {} contacts (goal {LONG_PILE_DRIFT:e})",
        c.stats.total_contacts
    );
    assert_eq!(
        c.stats.overlap_pushes, 0,
        "no contact may be left to a push"
    );
}

#[test]
fn a_vertical_newtons_cradle_under_gravity_passes_the_blow_down_and_keeps_its_energy() {
    // A column of five equal discs touching in mid-air, all falling, struck from above by a
    // sixth moving 2 m/s faster: the impact runs down the chain within one step, and the
    // bottom disc leaves with the striker's relative speed while the rest fall on together.
    // (A column resting on the floor is resting contact, which the contact model does not
    // resolve exactly yet; see `docs/physics.md`.)
    use discs::forces::Body;
    use discs::store::Discs;
    use glam::DVec2;
    let body = Body {
        mass_kg: 1.0,
        radius_m: 0.1,
    };
    let (strike_m_s, base_m) = (2.0, 1.0);
    let mut discs = Discs::default();
    for k in 0..5 {
        let y = base_m + body.radius_m * 2.0 * f64::from(k);
        discs.push(DVec2::new(1.0, y), DVec2::ZERO, body, [255, 255, 255]);
    }
    let top_y = base_m + 0.8 + 2.0 * body.radius_m + 0.0505;
    discs.push(
        DVec2::new(1.0, top_y),
        DVec2::new(0.0, -strike_m_s),
        body,
        [255, 0, 0],
    );
    let mut w = common::colliding_under_gravity(discs, (2.0, 5.0), 1e-3, 1.0);
    let e0 = w.energy();
    let mut worst: f64 = 0.0;
    for _ in 0..200 {
        w.step().expect("finite");
        worst = worst.max(w.energy().drift_from(&e0).abs());
    }
    let c = w.collisions.as_ref().expect("collides");
    assert!(
        c.stats.total_contacts >= 5,
        "only {} contacts: the blow never ran down the chain",
        c.stats.total_contacts
    );
    assert!(
        worst <= LONG_PILE_DRIFT,
        "largest |drift| {worst:e} over {} contacts (goal {LONG_PILE_DRIFT:e})",
        c.stats.total_contacts
    );
    assert_eq!(
        c.stats.overlap_pushes, 0,
        "no contact may be left to a push"
    );
    // Relative to the free fall every disc shares, the bottom disc carries the blow.
    let v: Vec<f64> = w.discs.vel_m_s.iter().map(|v| v.y).collect();
    let rel: Vec<f64> = v.iter().map(|vy| vy - v[1]).collect();
    assert!(
        (rel[0] + strike_m_s).abs() < 1e-9 && rel[1..].iter().all(|r| r.abs() < 1e-9),
        "velocities relative to the column: {rel:?}; expected the bottom disc at -{strike_m_s}"
    );
}
