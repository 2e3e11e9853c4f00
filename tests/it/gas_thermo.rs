//! A force-free gas of hard discs is a gas: its compressibility factor Z = P·A/(N·kT),
//! measured from the collision virial and, independently, from the momentum the walls
//! receive, follows the hard-disc equation of state. Equal discs at bulk η ≈ 0.3 and 0.5
//! match Kolafa & Rottner (2006) within [`Z_TOLERANCE`], the two measurements agree within
//! [`AGREE_SIGMAS`] of their joint error, and a dilute gas (η ≈ 0.01) gives Henderson's Z,
//! about 1.02 and not 1, within [`DILUTE_TOLERANCE`]: even a dilute gas of discs has its
//! excluded area. The speeds relax from the uniform draw to the 2D Maxwell–Boltzmann law
//! (each disc with its own mass): a Kolmogorov–Smirnov test rejects the law at t = 0 and
//! accepts it after equilibration, and Boltzmann's H falls, never rises beyond [`H_NOISE`],
//! and levels off at the Gaussian's −ln 2π − 1. A run too short to equilibrate says so instead of reading a Z, and an area
//! fraction that only equal discs reach is refused for unequal ones.

use crate::common;
use discs::simulate::{Frame, Observer};
use discs::thermo::{boltzmann_h, ks_distance, Reading};

/// Relative tolerance of Z against Kolafa & Rottner at η = 0.3 and 0.5.
const Z_TOLERANCE: f64 = 0.01;
/// Relative tolerance of a dilute gas's Z against Henderson's.
const DILUTE_TOLERANCE: f64 = 0.005;
/// The virial and the walls must agree within this many joint standard errors.
const AGREE_SIGMAS: f64 = 3.0;
/// Kolmogorov–Smirnov's critical √N·D at the 5% level.
const KS_CRITICAL: f64 = 1.36;
/// How far H, averaged over each [`H_BLOCK_S`], may rise above its lowest block so far: the
/// noise of a 30-bin histogram of 4000 speeds, averaged over a block's frames.
const H_NOISE: f64 = 0.01;
/// The blocks H is averaged over, in seconds.
const H_BLOCK_S: f64 = 0.5;

/// The reading of `n` equal discs covering `eta` of the `gas` box for `duration_s`.
fn equal_gas(n: usize, eta: f64, duration_s: f64) -> Reading {
    discs::lab::equal_gas(n, eta, duration_s).unwrap_or_else(|why| panic!("η = {eta}: {why}"))
}

fn agree(r: &Reading) {
    let joint = r.z_virial.1.hypot(r.z_wall.1);
    assert!(
        (r.z_virial.0 - r.z_wall.0).abs() <= AGREE_SIGMAS * joint,
        "virial Z {:.4} ± {:.4} and wall Z {:.4} ± {:.4} disagree by more than {AGREE_SIGMAS} σ",
        r.z_virial.0,
        r.z_virial.1,
        r.z_wall.0,
        r.z_wall.1
    );
}

#[test]
fn equal_discs_follow_the_hard_disc_equation_of_state() {
    for eta in [0.3, 0.5] {
        let r = equal_gas(10_000, eta, 10.0);
        println!("η = {eta}: {}", r.line());
        let kr = r.kolafa_rottner().expect("in Kolafa–Rottner's range");
        for (name, z) in [("virial", r.z_virial.0), ("wall", r.z_wall.0)] {
            assert!(
                (z / kr - 1.0).abs() <= Z_TOLERANCE,
                "η = {eta}: {name} Z = {z:.4}, Kolafa–Rottner {kr:.4} at bulk η = {:.4}",
                r.eta_bulk
            );
        }
        agree(&r);
        assert!(r.equal_discs);
    }
}

#[test]
fn a_dilute_gas_has_its_excluded_area() {
    let r = equal_gas(4_000, 0.01, 60.0);
    println!("η = 0.01: {}", r.line());
    let h = r.henderson();
    assert!(h > 1.015, "Henderson's Z at η = {:.4} is {h}", r.eta_bulk);
    assert!(
        (r.z_virial.0 / h - 1.0).abs() <= DILUTE_TOLERANCE,
        "virial Z = {:.5}, Henderson {h:.5}",
        r.z_virial.0
    );
    assert!(
        (r.z_wall.0 / h - 1.0).abs() <= DILUTE_TOLERANCE,
        "wall Z = {:.5}, Henderson {h:.5}",
        r.z_wall.0
    );
    agree(&r);
}

#[test]
fn a_run_too_short_to_equilibrate_says_so() {
    let mut scene = common::scene("gas", |p| p.duration_s = 0.1);
    scene.simulate(&mut ()).expect("the gas runs");
    let why = scene.runs[0]
        .world
        .thermo_reading()
        .expect("a force-free gas is metered")
        .expect_err("0.1 s is too short for a Z");
    assert!(why.starts_with("no Z: "), "{why}");
    // A scene under gravity has no meter at all.
    let mut pile = common::scene("collisions", |p| p.duration_s = 0.01);
    pile.simulate(&mut ()).expect("the pile runs");
    assert!(pile.runs[0].world.thermo_reading().is_none());
}

#[test]
fn only_equal_discs_pack_above_0_45() {
    let entry = discs::scenes::find("gas").expect("gas");
    let mut p = (entry.defaults)();
    p.area_fraction = Some(0.5);
    let err = entry
        .build(p.clone())
        .map(|_| ())
        .expect_err("unequal discs at 0.5");
    let text = err.to_string();
    assert!(
        text.contains("--area-fraction")
            && text.contains("0.45")
            && text.contains("--radius-ratio 1"),
        "{text}"
    );
    p.radius_ratio = 1.0;
    p.area_fraction = Some(0.7);
    assert!(entry.build(p).is_ok(), "equal discs at 0.7 are placed");
}

/// Boltzmann's H of every logged frame.
struct HWatch(Vec<(f64, f64)>);

impl Observer for HWatch {
    fn frame(&mut self, f: &Frame<'_>) -> anyhow::Result<()> {
        let d = &f.world.discs;
        let kt = f.energy.kinetic_j / d.len() as f64;
        let h = boltzmann_h(&d.vel_m_s, &d.mass_kg, kt);
        self.0.push((f.world.time_s(), h));
        Ok(())
    }
}

#[test]
fn the_speeds_relax_to_maxwell_boltzmann() {
    let mut scene = common::scene("gas", |p| {
        p.n_discs = 4000;
        p.radius_ratio = 1.0;
        p.area_fraction = Some(0.3);
        p.duration_s = 10.0;
    });
    let ks = |scene: &discs::scenes::Scene| {
        let d = &scene.runs[0].world.discs;
        let kt = scene.runs[0].world.energy().kinetic_j / d.len() as f64;
        ks_distance(&d.vel_m_s, &d.mass_kg, kt) * (d.len() as f64).sqrt()
    };
    let start = ks(&scene);
    assert!(
        start > KS_CRITICAL,
        "the uniform draw passes for Maxwell–Boltzmann: √N·D = {start:.2}"
    );
    let mut watch = HWatch(Vec::new());
    scene.simulate(&mut watch).expect("an elastic gas runs");
    let end = ks(&scene);
    println!("√N·D: {start:.2} at t = 0, {end:.2} at t = 10 s");
    assert!(
        end < KS_CRITICAL,
        "after equilibration the speeds fail Maxwell–Boltzmann: √N·D = {end:.3}"
    );
    let mut blocks: Vec<(f64, usize)> = Vec::new();
    for &(t, h) in &watch.0 {
        let k = (t / H_BLOCK_S) as usize;
        if blocks.len() <= k {
            blocks.resize(k + 1, (0.0, 0));
        }
        blocks[k].0 += h;
        blocks[k].1 += 1;
    }
    let means: Vec<f64> = blocks
        .iter()
        .filter(|b| b.1 > 0)
        .map(|&(sum, n)| sum / n as f64)
        .collect();
    let (first, last) = (watch.0[0].1, means[means.len() - 1]);
    let mut lowest = means[0];
    let mut worst_rise = 0.0_f64;
    for &h in &means {
        worst_rise = worst_rise.max(h - lowest);
        lowest = lowest.min(h);
    }
    let shown: Vec<String> = means.iter().map(|h| format!("{h:.4}")).collect();
    println!(
        "H: {first:.4} at t = 0; per {H_BLOCK_S} s: {}; largest rise {worst_rise:.4}",
        shown.join(" ")
    );
    assert!(
        last < first - 5.0 * H_NOISE,
        "H did not fall: {first:.4} to {last:.4}"
    );
    assert!(
        worst_rise <= H_NOISE,
        "H rose by {worst_rise:.4} above its lowest value"
    );
    assert!(
        (last - discs::thermo::GAUSSIAN_H).abs() <= 3.0 * H_NOISE,
        "H levels off at {last:.4}, not at the Gaussian's {:.4}",
        discs::thermo::GAUSSIAN_H
    );
}
