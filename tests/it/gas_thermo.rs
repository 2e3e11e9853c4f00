//! A force-free gas of hard discs is a gas: its compressibility factor Z = P·A/(N·kT),
//! measured from the collision virial and, independently, from the momentum the walls
//! receive, follows the hard-disc equation of state. Equal discs at bulk η ≈ 0.3 and 0.5
//! match Kolafa & Rottner (2006) within [`Z_TOLERANCE`], the two measurements agree within
//! [`AGREE_SIGMAS`] of their joint error, and a dilute gas (η ≈ 0.01) gives Henderson's Z,
//! about 1.02 and not 1, within [`DILUTE_TOLERANCE`]: even a dilute gas of discs has its
//! excluded area. A run too short to equilibrate says so instead of reading a Z, and an area
//! fraction that only equal discs reach is refused for unequal ones.

use crate::common;
use discs::thermo::Reading;

/// Relative tolerance of Z against Kolafa & Rottner at η = 0.3 and 0.5.
const Z_TOLERANCE: f64 = 0.01;
/// Relative tolerance of a dilute gas's Z against Henderson's.
const DILUTE_TOLERANCE: f64 = 0.005;
/// The virial and the walls must agree within this many joint standard errors.
const AGREE_SIGMAS: f64 = 3.0;

/// The reading of `n` equal discs covering `eta` of the `gas` box for `duration_s`.
fn equal_gas(n: usize, eta: f64, duration_s: f64) -> Reading {
    let mut scene = common::scene("gas", |p| {
        p.n_discs = n;
        p.radius_ratio = 1.0;
        p.area_fraction = Some(eta);
        p.duration_s = duration_s;
    });
    scene.simulate(&mut ()).expect("an elastic gas runs");
    let reading = scene.runs[0]
        .world
        .thermo_reading()
        .expect("a force-free gas is metered");
    reading.unwrap_or_else(|why| panic!("η = {eta}: {why}"))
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
