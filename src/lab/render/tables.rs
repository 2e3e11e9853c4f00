//! The lab's tables, for the terminal and `docs/accuracy.md`, and its CSV files.

use crate::integrators::Integrator;
use crate::lab::limits::Measured;
use crate::lab::problems::Problem;
use crate::lab::{Report, LECTURE_BOUNCES, LONG_ORBITS, RESTITUTIONS};
use crate::stability::{self, Limit};
use crate::table::Table;
use std::fmt::Write as _;

/// The theoretical order on a problem: Yoshida drops under drag; Dopri5 follows its tolerance.
fn theory_order(problem: Problem, integrator: Integrator) -> String {
    if !integrator.is_fixed_step() {
        return "adaptive".to_owned();
    }
    match problem {
        Problem::DragFall if integrator.is_exact_for_linear_drag() => "exact".to_owned(),
        // Conjugate to Verlet by a half kick, whose O(h) shifts cancel over a closed orbit.
        Problem::Kepler if integrator == Integrator::SemiImplicitEuler => {
            "1 (2 at whole periods)".to_owned()
        }
        _ => integrator.order().to_string(),
    }
}

fn measured(m: Measured) -> String {
    match m {
        Measured::Below(z) => format!("{z:.4}"),
        Measured::Never => "unstable at any dt".to_owned(),
        Measured::Unlimited => "none found up to 6".to_owned(),
    }
}

fn theory_limit(l: Limit) -> String {
    match l {
        Limit::Below(z) => format!("{z:.4}"),
        Limit::Never => "unstable at any dt".to_owned(),
        Limit::None => "none".to_owned(),
    }
}

pub(super) fn opt(v: Option<f64>) -> String {
    v.map_or("–".to_owned(), |o| format!("{o:.2}"))
}

/// The convergence table: one row per problem and integrator.
#[must_use]
pub fn convergence_table(report: &Report) -> Table {
    let mut t = Table::new(&[
        "problem",
        "integrator",
        "theory order",
        "fitted order",
        "state error at finest dt",
        "energy error at finest dt: at the end",
        "largest over the run",
        "force evaluations per step",
        "ns per disc-step",
    ]);
    for c in &report.convergence {
        let finest = c.samples.last().expect("a sweep has samples");
        t.push(vec![
            c.problem.name().to_owned(),
            c.integrator.to_string(),
            theory_order(c.problem, c.integrator),
            opt(c.order),
            format!("{:.2e}", finest.state_error()),
            format!("{:.2e}", finest.energy_error),
            format!("{:.2e}", finest.max_energy_error),
            format!(
                "{:.1}",
                finest.force_evaluations as f64 / finest.steps as f64
            ),
            format!("{:.0}", finest.ns_per_disc_step),
        ]);
    }
    t
}

/// The stability table: measured and theoretical limits.
#[must_use]
pub fn stability_table(report: &Report) -> Table {
    let mut t = Table::new(&[
        "integrator",
        "drag: largest stable dt/τ, measured",
        "theory",
        "orbit: largest stable ω·dt, measured",
        "theory",
    ]);
    for s in &report.stability {
        t.push(vec![
            s.integrator.to_string(),
            measured(s.drag),
            theory_limit(stability::drag_limit(s.integrator)),
            measured(s.orbit),
            theory_limit(stability::orbit_limit(s.integrator)),
        ]);
    }
    t
}

/// The growth study: the largest |ΔE/E| within orbit 1, 10, …, 10,000 of the Kepler ellipse,
/// and the fitted growth exponent.
#[must_use]
pub fn growth_table(report: &Report) -> Table {
    let orbits: Vec<String> = crate::lab::GROWTH_ORBITS
        .iter()
        .map(|n| format!("orbit {n}"))
        .collect();
    let mut columns = vec![
        "integrator".to_owned(),
        format!("max |ΔE/E| within {}", orbits[0]),
    ];
    columns.extend(orbits[1..].iter().cloned());
    columns.push("growth exponent".to_owned());
    let mut t = Table::new(&columns);
    for r in &report.long_runs {
        let mut row = vec![r.integrator.to_string()];
        row.extend(crate::lab::GROWTH_ORBITS.iter().map(|&n| {
            r.growth
                .iter()
                .find(|(m, _)| *m == n)
                .map_or("blew up".to_owned(), |(_, e)| format!("{e:.2e}"))
        }));
        row.push(opt(r.growth_exponent));
        t.push(row);
    }
    t
}

/// The many-disc problem: final drift, contacts per step and disc-steps/s per integrator and
/// dt on the `collisions` scene.
#[must_use]
pub fn many_discs_table(report: &Report) -> Table {
    let mut t = Table::new(&[
        "integrator",
        "dt (s)",
        "final drift",
        "contacts per step",
        "disc-steps/s",
    ]);
    for m in &report.many_discs {
        t.push(vec![
            m.integrator.to_string(),
            m.dt_s.to_string(),
            format!("{:+.2e}", m.final_drift),
            format!("{:.2}", m.contacts_per_step),
            format!("{:.2e}", m.disc_steps_per_s),
        ]);
    }
    t
}

/// The equation of state: Z from the virial and the walls, with their standard errors, and
/// the hard-disc references, per area fraction.
#[must_use]
pub fn eos_table(report: &Report) -> Table {
    let mut t = Table::new(&[
        "eta",
        "eta_bulk",
        "Z_virial",
        "stderr_virial",
        "Z_wall",
        "stderr_wall",
        "Z_henderson",
        "Z_kolafa_rottner",
        "collisions_per_disc",
    ]);
    for p in &report.eos {
        let row = match &p.reading {
            Ok(r) => vec![
                p.eta.to_string(),
                format!("{:.4}", r.eta_bulk),
                format!("{:.4}", r.z_virial.0),
                format!("{:.4}", r.z_virial.1),
                format!("{:.4}", r.z_wall.0),
                format!("{:.4}", r.z_wall.1),
                format!("{:.4}", r.henderson()),
                r.kolafa_rottner()
                    .map_or("–".to_owned(), |z| format!("{z:.4}")),
                format!("{:.0}", r.collisions_per_disc),
            ],
            Err(why) => {
                let mut row = vec![p.eta.to_string(), why.clone()];
                row.resize(9, "–".to_owned());
                row
            }
        };
        t.push(row);
    }
    t
}

/// The growth study as CSV: `integrator,orbits,energy_error`.
#[must_use]
pub fn growth_csv(report: &Report) -> String {
    let mut csv = String::from("integrator,orbits,energy_error\n");
    for r in &report.long_runs {
        for (n, e) in &r.growth {
            let _ = writeln!(csv, "{},{n},{e:e}", r.integrator);
        }
    }
    csv
}

/// The long-run table: Kepler energy over 100 orbits and the bounce checks.
#[must_use]
pub fn long_run_table(report: &Report) -> Table {
    let restitutions: Vec<String> = RESTITUTIONS.iter().map(f64::to_string).collect();
    let mut t = Table::new(&[
        "integrator".to_owned(),
        "Kepler energy error, max over orbit 10".to_owned(),
        format!("over orbit {LONG_ORBITS}"),
        "verdict".to_owned(),
        "e = 1: worst height error (bounces)".to_owned(),
        format!(
            "e = {}: worst error of h'/h against e²",
            restitutions.join(", ")
        ),
        format!("lecture walls: energy change after {LECTURE_BOUNCES} bounces"),
    ]);
    for r in &report.long_runs {
        let at = |k: usize| {
            r.kepler_energy
                .get(k)
                .map_or("blew up".to_owned(), |e| format!("{e:.2e}"))
        };
        let ratios: Vec<String> = r
            .restitution_ratio_error
            .iter()
            .map(|e| format!("{e:.0e}"))
            .collect();
        t.push(vec![
            r.integrator.to_string(),
            at(9),
            at(LONG_ORBITS as usize - 1),
            if r.energy_grows { "grows" } else { "bounded" }.to_owned(),
            format!(
                "{:.1e} ({} bounces)",
                r.elastic_height_error, r.elastic_bounces
            ),
            ratios.join(", "),
            format!("{:+.2e}", r.lecture_energy_change),
        ]);
    }
    t
}

/// Every sample as CSV.
#[must_use]
pub fn samples_csv(report: &Report) -> String {
    let mut csv = String::from(
        "problem,integrator,steps,dt_s,tolerance,position_error,velocity_error,energy_error,max_energy_error,angular_momentum_error,force_evaluations,ns_per_disc_step\n",
    );
    for s in report.convergence.iter().flat_map(|c| &c.samples) {
        let l = s
            .angular_momentum_error
            .map_or(String::new(), |l| format!("{l:e}"));
        let tol = s.tolerance.map_or(String::new(), |t| format!("{t:e}"));
        let _ = writeln!(
            csv,
            "{},{},{},{:e},{tol},{:e},{:e},{:e},{:e},{l},{},{:.1}",
            s.problem.name(),
            s.integrator,
            s.steps,
            s.dt_s,
            s.position_error,
            s.velocity_error,
            s.energy_error,
            s.max_energy_error,
            s.force_evaluations,
            s.ns_per_disc_step
        );
    }
    csv
}
