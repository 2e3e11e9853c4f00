//! A gas that loses energy cools as kinetic theory says, and an elastic gas under gravity
//! settles into the barometric law. A force-free gas of equal discs with e = 0.9 follows
//! Haff's law T(t) = T₀/(1 + t/t₀)²: 1/√T rises linearly in time within
//! [`HAFF_LINEAR_TOLERANCE`], at the rate the Enskog collision rate at the start predicts,
//! (1 − e²)·ω/(4·√T), within [`HAFF_ENSKOG_TOLERANCE`], a rate that tells e = 0.9 from
//! [`HAFF_OTHER_RESTITUTION`]. A dilute elastic gas under gravity has its discs' heights,
//! averaged over time, on the isothermal barometric law at its granular temperature: their
//! mean height within [`MEAN_HEIGHT_TOLERANCE`] and every bin within
//! [`PROFILE_TOLERANCE`] of the law's peak.

use crate::common;
use discs::granular::{granular_temperature_j, haff_slope, HeightBins, HEIGHT_BINS};
use discs::simulate::{Frame, Observer};

/// How far the granular temperature may stray from the straight-line fit of 1/√T, relative.
const HAFF_LINEAR_TOLERANCE: f64 = 0.02;
/// How far the fitted rise of 1/√T may stray from the Enskog prediction, relative: the
/// cooling state's velocities are not quite Maxwell–Boltzmann, and the walls layer the
/// discs near them.
const HAFF_ENSKOG_TOLERANCE: f64 = 0.03;
/// A restitution whose predicted rise the measured one must be told apart from.
const HAFF_OTHER_RESTITUTION: f64 = 0.85;
/// The collisions per disc before the fit window opens: the uniform start relaxes first.
const HAFF_RELAXATION_COLLISIONS: f64 = 3.0;
/// The fit window closes when T has fallen to this fraction of its value at the window's
/// start: beyond, a gas this size starts to cluster.
const HAFF_END_FRACTION: f64 = 0.25;
/// Relative tolerance of the time-averaged mean height against the barometric law's.
const MEAN_HEIGHT_TOLERANCE: f64 = 0.03;
/// Largest gap of a time-averaged height bin from the law, relative to the law's peak.
const PROFILE_TOLERANCE: f64 = 0.06;

/// Simulated time, granular temperature and contacts so far, every frame.
struct Cooling(Vec<(f64, f64, u64)>);

impl Observer for Cooling {
    fn frame(&mut self, f: &Frame<'_>) -> anyhow::Result<()> {
        let d = &f.world.discs;
        let contacts = f
            .world
            .collisions
            .as_ref()
            .map_or(0, |c| c.stats.total_contacts);
        self.0.push((
            f.world.time_s(),
            granular_temperature_j(&d.vel_m_s, &d.mass_kg),
            contacts,
        ));
        Ok(())
    }
}

#[test]
fn an_inelastic_gas_cools_by_haffs_law() {
    let (n, eta, e) = (4000, 0.1, 0.9);
    let mut scene = common::scene("gas", |p| {
        p.n_discs = n;
        p.radius_ratio = 1.0;
        p.area_fraction = Some(eta);
        p.restitution = e;
        p.duration_s = 12.0;
        p.log_every = Some(20);
    });
    let world = &mut scene.runs[0].world;
    // Haff's law is for equal discs: equal radii (radius ratio 1) and equal masses.
    let mass_kg = world.discs.mass_kg[0];
    world.discs.mass_kg.iter_mut().for_each(|m| *m = mass_kg);
    let diameter_m = 2.0 * world.discs.radius_m[0];
    let (w, h) = (world.walls.width_m, world.walls.height_m);
    let n_per_m2 = n as f64 / (w * h);
    let eta_box = n_per_m2 * std::f64::consts::PI * diameter_m * diameter_m / 4.0;
    let mut cooling = Cooling(Vec::new());
    scene.simulate(&mut cooling).expect("an inelastic gas runs");
    let start = cooling
        .0
        .iter()
        .position(|&(_, _, c)| c as f64 >= HAFF_RELAXATION_COLLISIONS * n as f64 / 2.0)
        .expect("the gas relaxes");
    let t_start = cooling.0[start].1;
    let window: Vec<(f64, f64)> = cooling.0[start..]
        .iter()
        .take_while(|&&(_, t, _)| t >= HAFF_END_FRACTION * t_start)
        .map(|&(s, t, _)| (s, 1.0 / t.sqrt()))
        .collect();
    assert!(
        cooling.0.last().expect("frames").1 < HAFF_END_FRACTION * t_start,
        "the gas did not cool to {HAFF_END_FRACTION} of {t_start:.4} J"
    );
    let (a, b) = discs::fit::line(&window).expect("a cooling window");
    let worst = window
        .iter()
        .map(|&(s, y)| ((a + b * s) / y).powi(-2) - 1.0)
        .fold(0.0_f64, |m, r| m.max(r.abs()));
    let predicted = haff_slope(n_per_m2, diameter_m, mass_kg, eta_box, e);
    let other = haff_slope(
        n_per_m2,
        diameter_m,
        mass_kg,
        eta_box,
        HAFF_OTHER_RESTITUTION,
    );
    let t0_s = a / b;
    println!(
        "Haff: window {:.2}…{:.2} s, T {t_start:.4} → {:.4} J; d(1/√T)/dt fitted {b:.5}, \
         Enskog {predicted:.5} (e = {HAFF_OTHER_RESTITUTION}: {other:.5}); t₀ = {t0_s:.3} s \
         (extrapolated to T₀ = {:.4} J); largest gap from the fit {worst:.4}",
        window[0].0,
        window[window.len() - 1].0,
        window[window.len() - 1].1.powi(-2),
        a.powi(-2)
    );
    assert!(
        worst <= HAFF_LINEAR_TOLERANCE,
        "T strays {worst:.4} from Haff's law's fit"
    );
    assert!(
        (b / predicted - 1.0).abs() <= HAFF_ENSKOG_TOLERANCE,
        "d(1/√T)/dt = {b:.5}, Enskog predicts {predicted:.5}"
    );
    assert!(
        (b / other - 1.0).abs() > HAFF_ENSKOG_TOLERANCE,
        "d(1/√T)/dt = {b:.5} cannot tell e = {e} from {HAFF_OTHER_RESTITUTION} ({other:.5})"
    );
}

/// The heights' histogram summed over frames after equilibration, and the granular
/// temperatures summed alike.
struct Heights {
    after_s: f64,
    bins: HeightBins,
    sum: Vec<f64>,
    t_sum_j: f64,
    frames: usize,
}

impl Observer for Heights {
    fn frame(&mut self, f: &Frame<'_>) -> anyhow::Result<()> {
        if f.world.time_s() < self.after_s {
            return Ok(());
        }
        let d = &f.world.discs;
        for (s, m) in self.sum.iter_mut().zip(self.bins.measured(&d.pos_m)) {
            *s += m;
        }
        self.t_sum_j += granular_temperature_j(&d.vel_m_s, &d.mass_kg);
        self.frames += 1;
        Ok(())
    }
}

#[test]
fn a_dilute_gas_under_gravity_is_barometric() {
    let mut scene = common::scene("collisions", |p| {
        p.n_discs = 1000;
        p.radius_ratio = 1.0;
        p.area_fraction = Some(0.005);
        p.speed_m_s = 10.0;
        p.duration_s = 40.0;
        p.log_every = Some(100);
    });
    let world = &scene.runs[0].world;
    assert!(world.is_granular());
    let bins = HeightBins::new(world.walls.height_m);
    let mut heights = Heights {
        after_s: 10.0,
        bins,
        sum: vec![0.0; HEIGHT_BINS],
        t_sum_j: 0.0,
        frames: 0,
    };
    scene
        .simulate(&mut heights)
        .expect("a gas under gravity runs");
    let d = &scene.runs[0].world.discs;
    let frames = heights.frames as f64;
    let measured: Vec<f64> = heights.sum.iter().map(|s| s / frames).collect();
    let t_j = heights.t_sum_j / frames;
    let law = bins
        .law(&d.mass_kg, &d.radius_m, 9.81, t_j)
        .expect("a warm gas");
    let mean = |density: &[f64]| -> f64 {
        density
            .iter()
            .zip(bins.centres_m())
            .map(|(d, y)| d * bins.width_m * y)
            .sum()
    };
    let (mean_measured, mean_law) = (mean(&measured), mean(&law));
    let peak = law.iter().copied().fold(0.0, f64::max);
    let worst = measured
        .iter()
        .zip(&law)
        .map(|(m, l)| (m - l).abs() / peak)
        .fold(0.0, f64::max);
    println!(
        "barometric: T_g {t_j:.3} J over {frames} frames; mean height {mean_measured:.4} m, \
         law {mean_law:.4} m; largest gap {worst:.4} of the peak"
    );
    assert!(
        (mean_measured / mean_law - 1.0).abs() <= MEAN_HEIGHT_TOLERANCE,
        "mean height {mean_measured:.4} m, the barometric law's {mean_law:.4} m"
    );
    assert!(
        worst <= PROFILE_TOLERANCE,
        "a height bin is {worst:.4} of the peak from the barometric law"
    );
}
