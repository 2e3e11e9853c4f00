//! A bit-level fingerprint of the scenes' final states, for checking that a change moves no
//! result: the golden test (`tests/it/golden.rs`) holds it to `tests/golden/fingerprint.txt`,
//! and `cargo run --release --example fingerprint` prints it.
//!
//! For each scene of the table at its defaults (durations shortened to keep it quick), for
//! a `gas` large enough to run in parallel and one just below that, for a dense inelastic
//! gas, for the contact stage's piles at each restitution and force, for a 10⁴-disc pile
//! stored in cell order, and for every integrator on `orbit`, one line per run: the final
//! energies and a hash of every position, velocity and dissipated-energy bit, disc by disc
//! in identity order. (The energies are summed in storage order, so a change of storage
//! order alone can move them at round-off and not the hash.)

use crate::scenes::Scene;

/// FNV-1a over 64-bit words.
fn hash(words: impl IntoIterator<Item = u64>) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for w in words {
        for b in w.to_le_bytes() {
            h ^= u64::from(b);
            h = h.wrapping_mul(0x0100_0000_01b3);
        }
    }
    h
}

/// One line per run of `scene` (labelled `label`), after running it: its steps, drift,
/// energies, contacts, force evaluations and the hash of its final state.
///
/// # Errors
/// A run's own error.
pub fn of_scene(label: &str, scene: &mut Scene, out: &mut Vec<String>) -> anyhow::Result<()> {
    let summaries = scene.simulate(&mut ())?;
    for (run, s) in scene.runs.iter().zip(&summaries) {
        let d = &run.world.discs;
        let by_id = |v: &[glam::DVec2]| -> Vec<u64> {
            d.by_id(v.iter().copied())
                .iter()
                .flat_map(|p| [p.x.to_bits(), p.y.to_bits()])
                .collect()
        };
        let state = hash(
            by_id(&d.pos_m)
                .into_iter()
                .chain(by_id(&d.vel_m_s))
                .chain(d.by_id(d.dissipated_j.iter().map(|e| e.to_bits()))),
        );
        let e = run.world.energy();
        let contacts = run
            .world
            .collisions
            .as_ref()
            .map_or(0, |c| c.stats.total_contacts);
        out.push(format!(
            "{label}/{}: steps {} drift {:e} max {:e} E {:e} {:e} {:e} contacts {contacts} evals {} state {state:016x}",
            run.label,
            s.steps,
            s.final_drift,
            s.max_abs_drift,
            e.kinetic_j,
            e.potential_j,
            e.dissipated_j,
            run.world.force_evaluations,
        ));
    }
    Ok(())
}

/// The fingerprint of every case, one line per run, in a fixed order.
///
/// # Errors
/// A scene's own error (none for the shipped scenes).
pub fn lines() -> anyhow::Result<Vec<String>> {
    let mut out = Vec::new();
    for entry in crate::scenes::SCENES {
        let mut p = (entry.defaults)();
        p.duration_s = p.duration_s.min(3.0);
        let mut scene = entry.build(p)?;
        of_scene(entry.name, &mut scene, &mut out)?;
    }
    // Above the parallel threshold, with collisions, reorderings and list rebuilds.
    let gas = crate::scenes::find("gas").expect("gas is in the table");
    let mut p = (gas.defaults)();
    p.n_discs = 40_000;
    p.duration_s = 40.0 * p.dt_s;
    of_scene("gas-40000", &mut gas.build(p)?, &mut out)?;
    // Below the parallel threshold: a force-free world there keeps creation order.
    let mut p = (gas.defaults)();
    p.n_discs = 10_000;
    p.duration_s = 200.0 * p.dt_s;
    of_scene("gas-10000", &mut gas.build(p)?, &mut out)?;
    // A dense inelastic gas with no force, cooling: its contacts are impulses at the law's
    // e, which no model of a pile's collapse (the TC rule, the hold) reaches.
    let mut p = (gas.defaults)();
    p.restitution = 0.5;
    p.n_discs = 2_000;
    p.area_fraction = Some(0.45);
    p.duration_s = 1_000.0 * p.dt_s;
    of_scene("gas-e0.5", &mut gas.build(p)?, &mut out)?;
    // The contact stage under each force and restitution: inelastic piles, drag (curved
    // relative motion) and the central pull; each with its discs sleeping (the default) and
    // awake (`-awake`: sleeping off, the contact stage as it is without sleep).
    let collisions = crate::scenes::find("collisions").expect("collisions is in the table");
    let cases = [
        ("collisions-e0.8", 0.8, 0.0, 0.0),
        ("collisions-e0", 0.0, 0.0, 0.0),
        ("collisions-drag", 0.5, 1.0, 0.0),
        ("collisions-central", 0.5, 0.0, 50.0),
    ];
    let awake = cases.map(|(label, e, mu, k)| (format!("{label}-awake"), e, mu, k, Some(0.0)));
    for (label, restitution, viscosity_pa_s, central_m3_s2, sleep_speed_m_s) in cases
        .map(|(label, e, mu, k)| (label.to_owned(), e, mu, k, None))
        .into_iter()
        .chain(awake)
    {
        let mut p = (collisions.defaults)();
        p.sleep_speed_m_s = sleep_speed_m_s;
        p.duration_s = 1.0;
        p.restitution = restitution;
        p.viscosities_pa_s = if viscosity_pa_s > 0.0 {
            vec![viscosity_pa_s]
        } else {
            Vec::new()
        };
        p.central_strength_m3_s2 = central_m3_s2;
        of_scene(&label, &mut collisions.build(p)?, &mut out)?;
    }
    // A pile that settles and sleeps.
    let mut p = (collisions.defaults)();
    p.n_discs = 600;
    p.restitution = 0.5;
    p.duration_s = 3.0;
    of_scene(
        "collisions-e0.5-settled",
        &mut collisions.build(p)?,
        &mut out,
    )?;
    // A pile of 10⁴ discs, where the neighbour list is rebuilt every few steps and the
    // contact stage resolves over a thousand contacts per step.
    let mut p = (collisions.defaults)();
    p.n_discs = 10_000;
    p.duration_s = 2.0;
    of_scene("collisions-10000", &mut collisions.build(p)?, &mut out)?;
    // Every integrator on the orbit scene.
    let orbit = crate::scenes::find("orbit").expect("orbit is in the table");
    let mut p = (orbit.defaults)();
    p.duration_s = 2.0;
    let mut all = crate::scenes::compare(orbit, &p, &crate::integrators::Integrator::ALL, &[])?;
    of_scene("compare-orbit", &mut all, &mut out)?;
    Ok(out)
}
