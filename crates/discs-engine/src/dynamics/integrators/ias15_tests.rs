//! IAS15's tables: the Newton basis over the Gauss–Radau nodes is monic and vanishes at
//! its nodes, and the polynomial's two forms (the b and g coefficients) are one polynomial.

use super::*;

#[test]
fn the_newton_basis_is_monic_and_vanishes_at_its_nodes() {
    let t = tables();
    for (k, row) in t.c.iter().enumerate() {
        assert_eq!(row[k + 1], 1.0, "τ(τ−h₁)…(τ−h_{k}) must be monic");
        for (m, node) in NODES.iter().enumerate().take(k + 1) {
            let value: f64 = (1..8).map(|j| row[j] * node.powi(j as i32)).sum();
            assert!(
                value.abs() < 1e-15,
                "basis {k} at node {m} is {value:e}, not 0"
            );
        }
    }
}

#[test]
fn b_and_g_describe_the_same_polynomial() {
    let t = tables();
    let mut p = Poly::default();
    for (k, b) in p.b.iter_mut().enumerate() {
        b.a = DVec2::new(k as f64 + 0.5, -(k as f64) * 0.25);
    }
    p.set_g_from_b(t);
    for tau in [0.1_f64, 0.37, 0.9] {
        let mono: DVec2 = (0..7).map(|j| p.b[j].a * tau.powi(j as i32 + 1)).sum();
        let newton: DVec2 = (0..7)
            .map(|k| p.g[k].a * (1..8).map(|j| t.c[k][j] * tau.powi(j as i32)).sum::<f64>())
            .sum();
        assert!(
            (mono - newton).length() < 1e-12,
            "at τ = {tau}: monomial {mono}, Newton {newton}"
        );
    }
}
