//! `accuracy.md`, the accuracy guide, written by `discs accuracy --out DIR` from the run it
//! reports: its prose, its tables (without the machine's timings, [`Table::untimed`]) and
//! the figures its prose quotes. The committed `docs/accuracy.md` is what
//! `discs accuracy --out docs` writes, byte for byte on any machine.

use super::problems::Problem;
use super::render;
use super::Report;
use crate::integrators::Integrator;
use crate::table::Table;

/// The CSV file each of [`tables`] is written to (every column, timings included), in the
/// guide's order; a reader of the committed files finds them by these names.
pub const TABLE_FILES: [&str; 6] = [
    "accuracy_table.csv",
    "stability.csv",
    "long_runs.csv",
    "energy_growth_table.csv",
    "collisions.csv",
    "eos.csv",
];

/// The lab's tables, each with its file of [`TABLE_FILES`], in the guide's order.
#[must_use]
pub fn tables(report: &Report) -> [(&'static str, Table); 6] {
    let [accuracy, stability, long_runs, growth, collisions, eos] = TABLE_FILES;
    [
        (accuracy, render::convergence_table(report)),
        (stability, render::stability_table(report)),
        (long_runs, render::long_run_table(report)),
        (growth, render::growth_table(report)),
        (collisions, render::many_discs_table(report)),
        (eos, render::eos_table(report)),
    ]
}

/// The fitted order of `integrator` on `problem`, as the table prints it.
fn fitted(report: &Report, problem: Problem, integrator: Integrator) -> String {
    report
        .convergence
        .iter()
        .find(|c| c.problem == problem && c.integrator.name() == integrator.name())
        .and_then(|c| c.order)
        .map_or("–".to_owned(), |o| format!("{o:.2}"))
}

/// The largest distance of a fitted order from its integer theory order, over the fixed-step
/// methods that are not exact on their problem; semi-implicit Euler on Kepler is held to 2,
/// its order at whole periods.
fn worst_order_miss(report: &Report) -> Option<f64> {
    report
        .convergence
        .iter()
        .filter(|c| c.integrator.is_fixed_step())
        .filter(|c| !(c.problem == Problem::DragFall && c.integrator.is_exact_for_linear_drag()))
        .filter_map(|c| {
            let theory =
                if c.problem == Problem::Kepler && c.integrator == Integrator::SemiImplicitEuler {
                    2.0
                } else {
                    f64::from(c.integrator.order())
                };
            c.order.map(|o| (o - theory).abs())
        })
        .reduce(f64::max)
}

/// The relative energy change of `integrator`'s ball after the lecture's bounces, as a
/// percentage.
fn lecture_gain_percent(report: &Report, integrator: Integrator) -> String {
    report
        .long_runs
        .iter()
        .find(|r| r.integrator == integrator)
        .map_or("–".to_owned(), |r| {
            format!("{:+.0}%", 100.0 * r.lecture_energy_change)
        })
}

/// The headline rows of the guide, which the README quotes: the worst fitted order, the
/// largest energy error of `blanes-moan6` over the growth study's orbits, and Verlet's drift
/// on the many-disc problem at dt = 1 ms.
fn headline(report: &Report, miss: &str) -> String {
    let by = "`discs accuracy`, docs/accuracy.md";
    let mut rows = vec![crate::table::row(&[
        "convergence order of the fixed-step methods, three reference problems".to_owned(),
        format!("within ±{miss} of theory"),
        by.to_owned(),
    ])];
    if let Some(r) = report
        .long_runs
        .iter()
        .find(|r| r.integrator == Integrator::BlanesMoan6)
    {
        let worst = r.growth.iter().map(|&(_, e)| e).fold(0.0, f64::max);
        rows.push(crate::table::row(&[
            format!(
                "largest Kepler energy error over {} orbits, `blanes-moan6`",
                r.growth.last().map_or(0, |&(n, _)| n)
            ),
            format!("{worst:.2e}"),
            by.to_owned(),
        ]));
    }
    if let Some(m) = report
        .many_discs
        .iter()
        .find(|m| m.integrator == Integrator::Verlet && m.dt_s == 1e-3)
    {
        rows.push(crate::table::row(&[
            "drift of 200 colliding discs under gravity (e = 1), 2 s of Verlet at dt = 1 ms"
                .to_owned(),
            format!("{:+.2e}", m.final_drift),
            by.to_owned(),
        ]));
    }
    let worst_eos = report
        .eos
        .iter()
        .filter_map(|p| {
            let r = p.reading.as_ref().ok()?;
            Some((r.z_virial.0 / r.kolafa_rottner()? - 1.0).abs())
        })
        .reduce(f64::max);
    if let Some(worst) = worst_eos {
        rows.push(crate::table::row(&[
            "Z of a hard-disc gas from its collision virial, equal discs at η = 0.1 … 0.6"
                .to_owned(),
            format!("within {:.1}% of Kolafa–Rottner", 100.0 * worst),
            by.to_owned(),
        ]));
    }
    crate::gendoc::headline(&rows)
}

/// What the guide `docs/accuracy.md` quotes, each figure and table rendered.
struct Figures {
    convergence: String,
    stability: String,
    long_runs: String,
    growth: String,
    collisions: String,
    eos: String,
    miss: String,
    headline: String,
    sie: String,
    sie_drag: String,
    y4: String,
    bm4: String,
    bm6: String,
    lecture_rk4: String,
    eos_discs: usize,
    eos_duration: f64,
}

/// The guide `docs/accuracy.md` for `report`, a section at a time.
#[must_use]
pub fn markdown(report: &Report) -> String {
    let [convergence, stability, long_runs, growth, collisions, eos] =
        tables(report).map(|(_, t)| t.untimed().markdown());
    let miss = worst_order_miss(report).map_or("–".to_owned(), |m| format!("{m:.2}"));
    let kepler = |i| fitted(report, Problem::Kepler, i);
    let f = Figures {
        headline: headline(report, &miss),
        convergence,
        stability,
        long_runs,
        growth,
        collisions,
        eos,
        miss,
        sie: kepler(Integrator::SemiImplicitEuler),
        sie_drag: fitted(report, Problem::DragFall, Integrator::SemiImplicitEuler),
        y4: kepler(Integrator::Yoshida4),
        bm4: kepler(Integrator::BlanesMoan4),
        bm6: kepler(Integrator::BlanesMoan6),
        lecture_rk4: lecture_gain_percent(report, Integrator::Rk4),
        eos_discs: super::EOS_DISCS,
        eos_duration: super::EOS_DURATION_S,
    };
    [
        section_intro(&f),
        section_problems(&f),
        section_stability(&f),
        section_long_runs(&f),
        section_energy_growth(&f),
        section_many_discs(&f),
        section_equation_of_state(&f),
    ]
    .concat()
}

/// The guide's intro section.
fn section_intro(f: &Figures) -> String {
    let Figures { headline, .. } = f;
    format!(
        r#"# Accuracy

The accuracy lab, `discs accuracy`; the [README](../README.md) is the front page. This file is
written by the lab itself: `discs accuracy --out DIR` writes `DIR/accuracy.md` beside its CSVs
and plots, and this copy is what `discs accuracy --out docs` writes.

```sh
cargo run --release -- accuracy --out lab      # tables, CSVs, plots and accuracy.rrd into lab/
```

It prints its tables and how long it took. Its tables here hold no timings, so that the same
source writes this file byte for byte on any machine; the CSVs keep them (`ns_per_disc_step`
in `accuracy.csv`, `ns per disc-step` in `accuracy_table.csv`, `disc-steps/s` in
`collisions.csv`). A test checks that each table here says what its CSV says.

In short:

{headline}"#
    )
}

/// The guide's problems section.
fn section_problems(f: &Figures) -> String {
    let Figures {
        convergence,
        miss,
        sie,
        sie_drag,
        y4,
        bm4,
        bm6,
        ..
    } = f;
    format!(
        r#"
## The reference problems

The lab runs every integrator on three problems with known answers:
- **drag-fall**: gravity plus Stokes drag, τ = 0.5 s, for 4τ, against the closed form;
- **kepler**: an ellipse of eccentricity 0.6 (a = 1 m, k = 1 m³/s²), one period 2π s,
  which must close on its start point with its energy and angular momentum;
- **ball**: the bouncing ball with e = 1 for 10 s, an exactly periodic parabola.

Each fixed-step method is swept over more than three decades of dt. `dopri5` and `ias15` are
swept over tolerances 1e-2 … 1e-13 instead, since for them dt is only the frame interval.
Every run records, at the end time:
- the error of the whole state, max(|Δx|/L, |Δv|/V);
- the relative energy error, at the end and the largest over the run;
- the force evaluations used;
- the measured ns per disc-step (in the CSVs).

The convergence order is a least-squares fit of log error against log dt over the three finest
samples of the asymptotic run: the samples with errors from 1e-2 down to 1e-12, up to where
halving dt no longer divides the error by 1.5 (its round-off floor). An order is a statement
about dt → 0, so it is read where dt is smallest: on the e = 0.6 ellipse, 32 steps an orbit do
not resolve the pericentre. Three is the fewest a slope needs with a check on its straightness,
as Roache's observed order uses the three finest grids.

The lab writes `accuracy.csv` (every sample, with its energy error at the end and the largest
over the run), `accuracy_table.csv`, `stability.csv`, `long_runs.csv`, `energy_growth.csv` (with
`energy_growth_table.csv` and the plot `energy_growth.png`), `collisions.csv` (the many-disc
problem), the plot `accuracy.png`, `accuracy.rrd` (the same curves, for the viewer) and this
guide.

![Work-precision: error against force evaluations for every integrator](accuracy.png)

*Lower and further left is better. The last panel is the largest Kepler energy error over each
run, which a symplectic method's end-time value understates. On drag-fall, `exp-leapfrog` (and
the compositions of it that `yoshida4` and the Blanes–Moan methods take under drag) is exact at
every dt, the flat line at round-off. On the ball, every method of order ≥ 2 is exact between
bounces, and the bounces are located exactly, so only the two Euler methods show an error.*

{convergence}
Reading the table:
- Every fitted order is within ±{miss} of theory.
- Semi-implicit Euler measures order {sie} on Kepler at whole periods. That is not an error: it
  is conjugate to Verlet by a half kick, and that kick's O(dt) shift cancels over a closed
  orbit. On the non-periodic drag fall it measures its true order, {sie_drag}.
- Explicit Euler gets no fitted order on Kepler when even its finest dt leaves the error above
  1e-2, outside the asymptotic window.
- On Kepler, `yoshida4`, `blanes-moan4` and `blanes-moan6` fit {y4}, {bm4} and {bm6}, and their
  error at the finest dt stays at the reference's floor (`tests/it/optimized_symplectic.rs`
  checks both, and the orders with drag and the pull against a tight reference).
- Force evaluations per step are the cost to compare; the time per disc-step of a one-disc run
  is mostly per-step overhead.
"#
    )
}

/// The guide's stability section.
fn section_stability(f: &Figures) -> String {
    let Figures { stability, .. } = f;
    format!(
        r#"
## Stability limits

Measured by bisection on dt and compared with theory (derivations in `crates/discs-engine/src/dynamics/stability.rs`):

{stability}
Under drag, `yoshida4` and the Blanes–Moan methods compose exact drag flows, so no dt/τ is
unstable. On the orbit, the Blanes–Moan methods are stable up to about π, with narrow unstable
bands beyond it; the lab also scans the one-step map's spectral radius on a fine grid, since a
band can be narrower than the growth scan's step.
"#
    )
}

/// The guide's long runs section.
fn section_long_runs(f: &Figures) -> String {
    let Figures {
        long_runs,
        lecture_rk4,
        ..
    } = f;
    format!(
        r#"
## Long runs and bounces

The Kepler energy error is the largest value within an orbit, compared between orbit 10 and
orbit 100 (1000 steps per orbit); "grows" marks more than 10% growth. The bounce columns use
dt = 1 ms and a ball dropped from 1 m:

{long_runs}
The symplectic methods stay bounded, and explicit Euler is flagged. Every method of order ≥ 2
keeps the drop height over 1000 elastic bounces and gives e² per inelastic bounce, to
round-off. The lecture's end-of-step flip, kept as `--walls lecture`, changes the energy by
{lecture_rk4} in 100 bounces even with RK4.
"#
    )
}

/// The guide's energy growth section.
fn section_energy_growth(f: &Figures) -> String {
    let Figures { growth, .. } = f;
    format!(
        r#"
## Energy growth

Over 10,000 Kepler orbits (e = 0.6, 1000 steps per orbit; `dopri5` at its default tolerance;
`ias15` at its default ε with 4 frames per orbit, since each frame costs it a cold start), the
largest |ΔE/E| within each orbit shown, with the exponent p of a least-squares fit
|ΔE/E| ∝ orbits^p (`energy_growth.csv` holds every point, columns
`integrator,orbits,energy_error`):

{growth}
![Energy growth: the largest energy error within orbit 1 to 10,000 for every integrator](energy_growth.png)

p ≈ 0 is a bounded error (the symplectic methods), p ≈ 1 linear growth (`dopri5`'s error per
orbit adds up; RK4 and midpoint are near it). Where a method's truncation error is below
round-off (`blanes-moan6`, `ias15`), its error is a few units of the last bit and its exponent
is the noise of round-off; `tests/it/ias15.rs` holds IAS15 to its bounds over 100 to 10,000
orbits.

The convergence table's energy errors are given both at the end time and as the largest over
the run: a symplectic method's energy error returns near zero at each pericentre, so its value
at the end time understates it.
"#
    )
}

/// The guide's many discs section.
fn section_many_discs(f: &Figures) -> String {
    let Figures { collisions, .. } = f;
    format!(
        r#"
## Many discs

Task 4: the `collisions` scene (N = 200, e = 1, gravity) for its first 2 s at dt = 4, 2, 1 and
0.5 ms, per integrator, with the final drift and the contacts per step (`collisions.csv` adds
the disc-steps/s of each run, a run of a tenth of a second or less):

{collisions}
Since the contacts are exact, the drift is the integrator's own: explicit and semi-implicit
Euler drift at first order, and every method exact under constant gravity stays at round-off.
A smaller dt costs more steps but fewer contacts per step.
"#
    )
}

/// The guide's equation of state section.
fn section_equation_of_state(f: &Figures) -> String {
    let Figures {
        eos,
        eos_discs,
        eos_duration,
        ..
    } = f;
    format!(
        r#"
## The equation of state

A force-free gas of {eos_discs} equal discs (`discs gas --n {eos_discs} --radius-ratio 1
--area-fraction η --duration {eos_duration}`) at each area fraction, read by the gas's meter
(`crates/discs-engine/src/meters/thermo.rs`, [the physics](physics.md)): the compressibility factor Z = P·A/(N·kT) from
the collision virial and from the walls' momentum, each with its standard error, in the bulk
(the box inset by five diameters from the walls), at the bulk's own area fraction, beside
Henderson's (1 + η²/8)/(1 − η)² and Kolafa & Rottner's values (2006) at that η:

{eos}
![The equation of state: Z against η from the virial and the walls, beside Henderson's and Kolafa–Rottner's curves, and each reading's departure from Kolafa–Rottner](eos.png)

The virial reads Z to a fraction of a percent; the walls see fewer impulses and carry the
larger error. Henderson's formula lies above Kolafa–Rottner's from η ≈ 0.4 on.
"#
    )
}
