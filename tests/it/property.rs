//! A property over random scene configurations: whatever the parameters, a scene is either
//! rejected with one line naming a flag, or runs to completion with a finite state, or stops
//! with a reported blow-up. It never panics and never hands a non-finite frame to the
//! recording. 300 configurations through the library, 40 through the real binary (whose exit
//! code must be 0, 1 or 2). The cases come from a seeded generator, so a failure is
//! reproducible from the case number it prints.

use crate::common;

use discs::integrators::Integrator;
use discs::scenes::{SceneParams, SCENES};
use discs::simulate::{Frame, Observer};
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;

const LIBRARY_CASES: u64 = 300;
const BINARY_CASES: u64 = 40;

/// A value that is usually sensible and sometimes not: log-uniform over `lo..hi`, or (one
/// time in eight) zero, negative, NaN or infinite.
fn wild(rng: &mut Pcg64, lo: f64, hi: f64) -> f64 {
    match rng.random_range(0..16) {
        0 => 0.0,
        1 => -rng.random_range(lo..hi),
        2 if rng.random_bool(0.5) => f64::NAN,
        2 => f64::INFINITY,
        _ => (rng.random_range(lo.ln()..hi.ln())).exp(),
    }
}

fn random_case(case: u64) -> (&'static str, SceneParams) {
    let mut rng = Pcg64::seed_from_u64(case);
    let entry = &SCENES[rng.random_range(0..SCENES.len())];
    let mut p = (entry.defaults)();
    p.integrator = Integrator::ALL[rng.random_range(0..Integrator::ALL.len())];
    p.dt_s = wild(&mut rng, 1e-5, 0.5);
    p.duration_s = 200.0 * p.dt_s.abs().max(1e-6);
    if entry.fixed_discs.is_none() {
        p.n_discs = rng.random_range(0..300);
    }
    p.gravity_m_s2 = wild(&mut rng, 0.1, 1e3);
    p.restitution = rng.random_range(-0.2..1.2);
    p.radius_m = wild(&mut rng, 1e-3, 3.0);
    p.speed_m_s = wild(&mut rng, 0.1, 1e4);
    p.mass_kg = wild(&mut rng, 1e-6, 1e6);
    if rng.random_bool(0.3) {
        p.viscosities_pa_s = vec![wild(&mut rng, 1e-3, 1e3)];
    }
    if rng.random_bool(0.2) {
        p.collide = true;
    }
    p.area_fraction = p.area_fraction.map(|_| rng.random_range(-0.1..0.6));
    p.log_every = Some(1);
    (entry.name, p)
}

#[derive(Default)]
struct Finite {
    bad_frame: Option<u64>,
}

impl Observer for Finite {
    fn frame(&mut self, f: &Frame<'_>) -> anyhow::Result<()> {
        let d = &f.world.discs;
        let finite = d.pos_m.iter().chain(&d.vel_m_s).all(|v| v.is_finite())
            && f.energy.total_j().is_finite();
        if !finite && self.bad_frame.is_none() {
            self.bad_frame = Some(f.world.steps_taken);
        }
        Ok(())
    }
}

#[test]
fn any_configuration_is_rejected_clearly_or_runs_finite() {
    let (mut rejected, mut ran, mut blew_up) = (0, 0, 0);
    for case in 0..LIBRARY_CASES {
        let (name, params) = random_case(case);
        let entry = discs::scenes::find(name).expect("a table scene");
        match entry.build(params.clone()) {
            Err(e) => {
                let line = e.to_string();
                assert!(
                    e.param_named().is_some() && line.starts_with("--") && !line.contains('\n'),
                    "case {case} ({name}): unclear rejection {line:?}"
                );
                rejected += 1;
            }
            Ok(mut scene) => {
                let mut watch = Finite::default();
                match scene.simulate(&mut watch) {
                    Ok(_) => ran += 1,
                    Err(e) => {
                        assert!(
                            e.downcast_ref::<discs::world::BlowUp>().is_some(),
                            "case {case} ({name}): {e:#}"
                        );
                        blew_up += 1;
                    }
                }
                assert!(watch.bad_frame.is_none(), "case {case} ({name}): a non-finite frame at step {:?} reached the observer; {params:?}", watch.bad_frame);
            }
        }
    }
    assert!(
        rejected > 20 && ran > 20 && blew_up > 0,
        "the generator should produce all three: {rejected} rejected, {ran} ran, {blew_up} blew up"
    );
}

#[test]
fn the_binary_never_panics_on_random_flags() {
    let dir = common::scratch("property-binary");
    for case in 0..BINARY_CASES {
        let (name, p) = random_case(1_000 + case);
        let args: Vec<String> = [
            name.to_owned(),
            "--dt".into(),
            p.dt_s.to_string(),
            "--steps".into(),
            "50".into(),
            "--radius".into(),
            p.radius_m.to_string(),
            "--speed".into(),
            p.speed_m_s.to_string(),
            "--gravity".into(),
            p.gravity_m_s2.to_string(),
            "--restitution".into(),
            p.restitution.to_string(),
            "--integrator".into(),
            p.integrator.name().into(),
            "--save".into(),
            "case.rrd".into(),
            "--quiet".into(),
        ]
        .into();
        let refs: Vec<&str> = args.iter().map(String::as_str).collect();
        let out = common::discs(&dir, &refs);
        let stderr = String::from_utf8_lossy(&out.stderr);
        let code = out.status.code();
        assert!(
            matches!(code, Some(0..=2)),
            "case {case}: discs {args:?} exited {code:?}: {stderr}"
        );
        assert!(
            !stderr.contains("panicked"),
            "case {case}: discs {args:?} panicked: {stderr}"
        );
        if code != Some(0) {
            let errors = stderr.lines().filter(|l| l.starts_with("error")).count();
            assert_eq!(
                errors, 1,
                "case {case}: discs {args:?}: expected one error line, got {stderr:?}"
            );
        }
    }
}
