//! No result moves unless a change means it to: the fingerprint of every scene, of the
//! parallel gas, of the contact stage's piles and of every integrator
//! ([`discs::fingerprint::lines`]) is bit for bit the one committed in
//! `tests/golden/fingerprint.txt`. A change meant to move results re-blesses it with
//! `DISCS_BLESS=1 cargo test --release --test it golden`, and its commit says why.

use std::path::PathBuf;

fn golden_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/golden/fingerprint.txt")
}

/// The runs whose lines differ between `golden` and `now`, by label, with both lines; a
/// run present in only one of them too.
fn moved(golden: &str, now: &[String]) -> Vec<String> {
    let label = |line: &str| line.split(':').next().unwrap_or_default().to_owned();
    let old: Vec<&str> = golden.lines().collect();
    let mut out = Vec::new();
    for line in now {
        match old.iter().find(|o| label(o) == label(line)) {
            Some(o) if *o == line => {}
            Some(o) => out.push(format!("{}:\n  golden {o}\n  now    {line}", label(line))),
            None => out.push(format!("{}: new run\n  now    {line}", label(line))),
        }
    }
    for o in &old {
        if !now.iter().any(|l| label(l) == label(o)) {
            out.push(format!("{}: gone\n  golden {o}", label(o)));
        }
    }
    out
}

#[test]
fn every_fingerprint_is_the_committed_one() {
    let now = discs::fingerprint::lines().expect("the shipped scenes run");
    let path = golden_path();
    if std::env::var_os("DISCS_BLESS").is_some_and(|v| v == "1") {
        std::fs::write(&path, now.join("\n") + "\n").expect("write the golden file");
        return;
    }
    let golden = std::fs::read_to_string(&path).expect("tests/golden/fingerprint.txt reads");
    let moved = moved(&golden, &now);
    assert!(
        moved.is_empty(),
        "{} run(s) moved from tests/golden/fingerprint.txt; if the change means to move them, \
         rerun with DISCS_BLESS=1 and say why in the commit:\n{}",
        moved.len(),
        moved.join("\n")
    );
}

#[test]
fn the_comparison_names_a_run_that_moved() {
    // One bit of one run's state hash changed: the comparison must name that run alone.
    let golden = "ball/euler: steps 300 state 00ff\nbounce/verlet: steps 3000 state 0abc\n";
    let now = vec![
        "ball/euler: steps 300 state 00ff".to_owned(),
        "bounce/verlet: steps 3000 state 0abd".to_owned(),
    ];
    let found = moved(golden, &now);
    assert_eq!(found.len(), 1, "{found:?}");
    assert!(found[0].starts_with("bounce/verlet:"), "{found:?}");
    assert!(moved(golden, &now[..1]).iter().any(|m| m.contains("gone")));
}
