//! The lab's outputs: Markdown tables for the terminal and `docs/accuracy.md`, CSV files, the
//! work-precision plot (PNG) and a Rerun recording of the same curves.

use super::limits::Measured;
use super::problems::Problem;
use super::{Report, LECTURE_BOUNCES, LONG_ORBITS, RESTITUTIONS};
use crate::integrators::Integrator;
use crate::stability::{self, Limit};
use crate::table::Table;
use anyhow::Context as _;
use plotters::coord::cartesian::Cartesian2d;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::fmt::Write as _;
use std::path::Path;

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

fn opt(v: Option<f64>) -> String {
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
    let orbits: Vec<String> = super::GROWTH_ORBITS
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
        row.extend(super::GROWTH_ORBITS.iter().map(|&n| {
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

/// One colour per integrator, in [`crate::integrators::Integrator::ALL`]'s order.
const PALETTE: [RGBColor; 10] = [
    RGBColor(230, 85, 60),
    RGBColor(240, 170, 40),
    RGBColor(120, 190, 70),
    RGBColor(60, 140, 230),
    RGBColor(150, 90, 220),
    RGBColor(40, 180, 170),
    RGBColor(90, 90, 90),
    RGBColor(210, 60, 160),
    RGBColor(0, 0, 0),
    RGBColor(150, 100, 40),
];

/// Draw the work-precision plot: state error against force evaluations, one panel per
/// problem, one curve per integrator (over dt, or over tolerance for dopri5), log-log; and a
/// last panel with the largest Kepler energy error over each run against the same cost.
///
/// # Errors
/// When the PNG cannot be written.
pub fn plot(report: &Report, path: &Path) -> anyhow::Result<()> {
    static FONT: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");
    let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
    let root = BitMapBackend::new(path, (2400, 640)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| anyhow::anyhow!("{e}"))?;
    let panels = root.split_evenly((1, Problem::ALL.len() + 1));
    for (panel, problem) in panels.iter().zip(Problem::ALL) {
        plot_problem(report, problem, panel, Metric::State)?;
    }
    plot_problem(
        report,
        Problem::Kepler,
        &panels[Problem::ALL.len()],
        Metric::MaxEnergy,
    )?;
    root.present()
        .with_context(|| format!("cannot write {}", path.display()))?;
    Ok(())
}

/// What a work-precision panel plots against force evaluations.
#[derive(Clone, Copy)]
enum Metric {
    /// The relative error of (x, v) at the end time.
    State,
    /// The largest |ΔE/E| over the run.
    MaxEnergy,
}

impl Metric {
    fn of(self, s: &super::dt_sweep::Sample) -> f64 {
        match self {
            Metric::State => s.state_error(),
            Metric::MaxEnergy => s.max_energy_error,
        }
    }
}

/// One problem's work-precision panel: `metric` against force evaluations, one curve and
/// marker shape per integrator, log-log.
fn plot_problem<DB: DrawingBackend>(
    report: &Report,
    problem: Problem,
    panel: &DrawingArea<DB, plotters::coord::Shift>,
    metric: Metric,
) -> anyhow::Result<()>
where
    DB::ErrorType: 'static,
{
    let curves: Vec<_> = report
        .convergence
        .iter()
        .filter(|c| c.problem == problem)
        .collect();
    let points = |c: &super::Convergence| -> Vec<(f64, f64)> {
        c.samples
            .iter()
            .filter(|s| metric.of(s).is_finite())
            .map(|s| (s.force_evaluations.max(1) as f64, metric.of(s).max(1e-16)))
            .collect()
    };
    let all: Vec<(f64, f64)> = curves.iter().flat_map(|c| points(c)).collect();
    let x_max = all.iter().map(|p| p.0).fold(10.0, f64::max) * 2.0;
    let y_max = all.iter().map(|p| p.1).fold(1e-15, f64::max).min(1e3) * 5.0;
    let mut chart = ChartBuilder::on(panel)
        .caption(
            match metric {
                Metric::State => format!("{} (t = {:.3} s)", problem.name(), problem.end_time_s()),
                Metric::MaxEnergy => format!("{}: largest energy error", problem.name()),
            },
            ("sans-serif", 26),
        )
        .margin(16)
        .x_label_area_size(50)
        .y_label_area_size(80)
        .build_cartesian_2d((1f64..x_max).log_scale(), (1e-16f64..y_max).log_scale())
        .map_err(|e| anyhow::anyhow!("{e}"))?;
    chart
        .configure_mesh()
        .x_desc("force evaluations")
        .y_desc(match metric {
            Metric::State => "relative error of (x, v) at the end time",
            Metric::MaxEnergy => "largest |ΔE/E| over the run",
        })
        .x_label_formatter(&|x| format!("{x:.0e}"))
        .y_label_formatter(&|y| format!("{y:.0e}"))
        .label_style(("sans-serif", 16))
        .draw()
        .map_err(|e| anyhow::anyhow!("{e}"))?;
    for (k, c) in curves.iter().enumerate() {
        let color = PALETTE[k % PALETTE.len()];
        let pts = points(c);
        chart
            .draw_series(LineSeries::new(pts.clone(), color.stroke_width(2)))
            .map_err(|e| anyhow::anyhow!("{e}"))?
            .label(c.integrator.name())
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(3))
            });
        // Alternate marker shapes: several methods share exactly the same errors (midpoint
        // and Verlet under constant or linear forces, the two Euler methods on the ball).
        let style = color.filled();
        let drawn = match k % 3 {
            0 => chart.draw_series(pts.into_iter().map(|p| Circle::new(p, 4, style))),
            1 => chart.draw_series(pts.into_iter().map(|p| TriangleMarker::new(p, 6, style))),
            _ => chart.draw_series(
                pts.into_iter()
                    .map(|p| Cross::new(p, 6, color.stroke_width(2))),
            ),
        };
        drawn.map_err(|e| anyhow::anyhow!("{e}"))?;
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 16))
        .position(SeriesLabelPosition::LowerLeft)
        .draw()
        .map_err(|e| anyhow::anyhow!("{e}"))?;
    Ok(())
}

/// Draw the growth study: the largest |ΔE/E| within each orbit of
/// [`super::GROWTH_ORBITS`] against the orbit, one curve per integrator labelled with its
/// fitted exponent, log-log.
///
/// # Errors
/// When the PNG cannot be written.
pub fn plot_growth(report: &Report, path: &Path) -> anyhow::Result<()> {
    static FONT: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");
    let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
    let root = BitMapBackend::new(path, (1000, 700)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| anyhow::anyhow!("{e}"))?;
    let last = super::GROWTH_ORBITS[super::GROWTH_ORBITS.len() - 1] as f64;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "Kepler energy error over 10,000 orbits (e = 0.6, 1000 steps per orbit)",
            ("sans-serif", 24),
        )
        .margin(16)
        .x_label_area_size(50)
        .y_label_area_size(80)
        .build_cartesian_2d(
            (0.7f64..last * 1.5).log_scale(),
            (1e-30f64..1e3).log_scale(),
        )
        .map_err(|e| anyhow::anyhow!("{e}"))?;
    chart
        .configure_mesh()
        .x_desc("orbit")
        .y_desc("largest |ΔE/E| within the orbit")
        .x_label_formatter(&|x| format!("{x:.0e}"))
        .y_label_formatter(&|y| format!("{y:.0e}"))
        .label_style(("sans-serif", 16))
        .draw()
        .map_err(|e| anyhow::anyhow!("{e}"))?;
    for (k, r) in report.long_runs.iter().enumerate() {
        let color = PALETTE[k % PALETTE.len()];
        let pts: Vec<(f64, f64)> = r
            .growth
            .iter()
            .filter(|(_, e)| e.is_finite())
            .map(|&(n, e)| (n as f64, e.clamp(1e-16, 1e3)))
            .collect();
        let label = format!("{} (p = {})", r.integrator, opt(r.growth_exponent));
        chart
            .draw_series(LineSeries::new(pts.clone(), color.stroke_width(2)))
            .map_err(|e| anyhow::anyhow!("{e}"))?
            .label(label)
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(3))
            });
        chart
            .draw_series(pts.into_iter().map(|p| Circle::new(p, 4, color.filled())))
            .map_err(|e| anyhow::anyhow!("{e}"))?;
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 15))
        // Below the curves: the errors end above 1e-16, and the axis goes on to 1e-30.
        .position(SeriesLabelPosition::LowerRight)
        .draw()
        .map_err(|e| anyhow::anyhow!("{e}"))?;
    root.present()
        .with_context(|| format!("cannot write {}", path.display()))?;
    Ok(())
}

/// Draw the equation of state: above, Z against the bulk area fraction η, the virial's and
/// the walls' readings as points beside Henderson's and Kolafa–Rottner's curves; below, each
/// reading's departure from Kolafa–Rottner in percent, with its standard error as a bar.
///
/// # Errors
/// When the PNG cannot be written.
pub fn plot_eos(report: &Report, path: &Path) -> anyhow::Result<()> {
    static FONT: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");
    let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
    let err = |e: DrawingAreaErrorKind<_>| anyhow::anyhow!("{e}");
    let root = BitMapBackend::new(path, (1000, 800)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let (top, bottom) = root.split_vertically(520);
    let readings: Vec<&crate::thermo::Reading> = report
        .eos
        .iter()
        .filter_map(|p| p.reading.as_ref().ok())
        .collect();
    let eta_max = 0.65;
    let green = RGBColor(0, 158, 115);
    eos_curves(&top, &readings, eta_max)?;
    eos_departures(&bottom, &readings, (eta_max, green))?;
    root.present()
        .with_context(|| format!("cannot write {}", path.display()))?;
    Ok(())
}

/// The upper chart's axes for η up to `eta_max` and Z up to `z_max`, captioned and meshed.
fn eos_chart<DB: DrawingBackend>(
    top: &DrawingArea<DB, Shift>,
    eta_max: f64,
    z_max: f64,
) -> anyhow::Result<ChartContext<'_, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>>
where
    DB::ErrorType: 'static,
{
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| anyhow::anyhow!("{e}");
    let mut chart = ChartBuilder::on(top)
        .caption(
            format!(
                "Hard-disc equation of state: {} equal discs, {} s per area fraction",
                super::EOS_DISCS,
                super::EOS_DURATION_S
            ),
            ("sans-serif", 24),
        )
        .margin(16)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(0.0f64..eta_max, 0.8f64..z_max)
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("bulk area fraction η")
        .y_desc("Z = PA/(NkT)")
        .label_style(("sans-serif", 16))
        .draw()
        .map_err(err)?;
    Ok(chart)
}

/// The upper chart of [`plot_eos`]: Z against η from the virial and the walls, beside
/// Henderson's and Kolafa–Rottner's curves, up to `eta_max`.
fn eos_curves<DB: DrawingBackend>(
    top: &DrawingArea<DB, Shift>,
    readings: &[&crate::thermo::Reading],
    eta_max: f64,
) -> anyhow::Result<()>
where
    DB::ErrorType: 'static,
{
    use crate::thermo::{henderson_z, kolafa_rottner_z, KOLAFA_ROTTNER_MAX_ETA};
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| anyhow::anyhow!("{e}");
    let z_max = readings
        .iter()
        .map(|r| r.z_virial.0.max(r.z_wall.0))
        .fold(henderson_z(KOLAFA_ROTTNER_MAX_ETA), f64::max)
        * 1.05;
    let mut chart = eos_chart(top, eta_max, z_max)?;
    let curve = |f: &dyn Fn(f64) -> Option<f64>, to: f64| -> Vec<(f64, f64)> {
        (0..=200)
            .map(|k| to * f64::from(k) / 200.0)
            .filter_map(|eta| f(eta).map(|z| (eta, z)))
            .take_while(|&(_, z)| z <= z_max)
            .collect()
    };
    let (grey, blue, orange, green) = (
        RGBColor(120, 120, 120),
        RGBColor(0, 114, 178),
        RGBColor(230, 159, 0),
        RGBColor(0, 158, 115),
    );
    chart
        .draw_series(LineSeries::new(
            curve(&|eta| Some(henderson_z(eta)), eta_max),
            grey.stroke_width(2),
        ))
        .map_err(err)?
        .label("Henderson (1975)")
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], grey.stroke_width(3)));
    chart
        .draw_series(LineSeries::new(
            curve(&kolafa_rottner_z, KOLAFA_ROTTNER_MAX_ETA),
            green.stroke_width(2),
        ))
        .map_err(err)?
        .label("Kolafa & Rottner (2006)")
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], green.stroke_width(3)));
    let virial: Vec<(f64, f64)> = readings
        .iter()
        .map(|r| (r.eta_bulk, r.z_virial.0))
        .collect();
    let wall: Vec<(f64, f64)> = readings.iter().map(|r| (r.eta_bulk, r.z_wall.0)).collect();
    chart
        .draw_series(virial.iter().map(|&p| Circle::new(p, 6, blue.filled())))
        .map_err(err)?
        .label("virial")
        .legend(move |(x, y)| Circle::new((x + 10, y), 6, blue.filled()));
    chart
        .draw_series(
            wall.iter()
                .map(|&p| TriangleMarker::new(p, 7, orange.filled())),
        )
        .map_err(err)?
        .label("walls")
        .legend(move |(x, y)| TriangleMarker::new((x + 10, y), 7, orange.filled()));
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 15))
        .position(SeriesLabelPosition::UpperLeft)
        .draw()
        .map_err(err)?;
    Ok(())
}

/// The lower chart of [`plot_eos`]: each reading's departure from Kolafa–Rottner in
/// percent, with its standard error as a bar, against the zero line in `green`.
fn eos_departures<DB: DrawingBackend>(
    bottom: &DrawingArea<DB, Shift>,
    readings: &[&crate::thermo::Reading],
    (eta_max, green): (f64, RGBColor),
) -> anyhow::Result<()>
where
    DB::ErrorType: 'static,
{
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| anyhow::anyhow!("{e}");
    let (blue, orange) = (RGBColor(0, 114, 178), RGBColor(230, 159, 0));
    // Below: each reading against Kolafa–Rottner, in percent, ± its standard error.
    let departures = |pick: fn(&crate::thermo::Reading) -> (f64, f64)| -> Vec<(f64, f64, f64)> {
        readings
            .iter()
            .filter_map(|r| {
                let kr = r.kolafa_rottner()?;
                let (z, se) = pick(r);
                Some((r.eta_bulk, 100.0 * (z / kr - 1.0), 100.0 * se / kr))
            })
            .collect()
    };
    let (dv, dw) = (departures(|r| r.z_virial), departures(|r| r.z_wall));
    let spread = dv
        .iter()
        .chain(&dw)
        .map(|&(_, d, se)| d.abs() + se)
        .fold(0.5, f64::max)
        * 1.2;
    let mut chart = ChartBuilder::on(bottom)
        .margin(16)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(0.0f64..eta_max, -spread..spread)
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc("bulk area fraction η")
        .y_desc("Z / Z_Kolafa–Rottner − 1 (%)")
        .label_style(("sans-serif", 16))
        .draw()
        .map_err(err)?;
    chart
        .draw_series(LineSeries::new(
            vec![(0.0, 0.0), (eta_max, 0.0)],
            green.stroke_width(2),
        ))
        .map_err(err)?;
    // The walls' points sit a little right of the virial's, so both bars show.
    let nudge = 0.004;
    for (points, color, dx) in [(&dv, blue, -nudge), (&dw, orange, nudge)] {
        chart
            .draw_series(points.iter().map(|&(eta, d, se)| {
                PathElement::new(
                    vec![(eta + dx, d - se), (eta + dx, d + se)],
                    color.stroke_width(2),
                )
            }))
            .map_err(err)?;
        chart
            .draw_series(
                points
                    .iter()
                    .map(|&(eta, d, _)| Circle::new((eta + dx, d), 4, color.filled())),
            )
            .map_err(err)?;
    }
    Ok(())
}

/// Units of x per decade of force evaluations in the recording's work-precision curves (y is
/// one unit per decade of error): evaluations span about 6 decades and errors 16, so the
/// curves are drawn about as wide as they are tall.
pub const WORK_PRECISION_X_PER_DECADE: f64 = 2.5;

/// The viewer layout of `accuracy.rrd`: the work-precision curves of each problem on the
/// left, one 2D view per problem, and the lab's tables on the right, the side panels
/// collapsed. (The scenes' layout shows the box and energy plots, which the lab does not log.)
#[must_use]
pub fn blueprint() -> rerun::blueprint::Blueprint {
    use rerun::blueprint::components::PanelState;
    use rerun::blueprint::{
        Blueprint, BlueprintPanel, ContainerLike, Horizontal, SelectionPanel, Spatial2DView,
        TextDocumentView, TimePanel, Vertical,
    };
    let curves: Vec<ContainerLike> = Problem::ALL
        .iter()
        .map(|p| {
            Spatial2DView::new(format!(
                "{}: log₁₀ state error (up: more exact) against 2.5·log₁₀ force evaluations",
                p.name()
            ))
            .with_origin(format!("/work_precision/{}", p.name()))
            .into()
        })
        .collect();
    Blueprint::new(
        Horizontal::new([
            Vertical::new(curves).into(),
            TextDocumentView::new("Tables")
                .with_origin("/tables")
                .into(),
        ])
        .with_column_shares([0.6, 0.4]),
    )
    .with_blueprint_panel(BlueprintPanel::new().with_state(PanelState::Collapsed))
    .with_selection_panel(SelectionPanel::new().with_state(PanelState::Collapsed))
    .with_time_panel(TimePanel::new().with_state(PanelState::Collapsed))
}

/// Log the same curves to a recording: per problem and integrator, log₁₀ of the state and
/// energy errors on a `force_evaluations` timeline, and the work-precision curve as a 2D line strip
/// (x = [`WORK_PRECISION_X_PER_DECADE`]·log₁₀ force evaluations, y = log₁₀ error; the 2D view is y-down, so lower error is
/// higher on screen).
///
/// # Errors
/// When the stream rejects the data.
pub fn record(report: &Report, rec: &rerun::RecordingStream) -> anyhow::Result<()> {
    rec.set_log_time_enabled(false);
    for c in &report.convergence {
        let base = format!("{}/{}", c.problem.name(), c.integrator);
        let mut strip = Vec::new();
        for s in c
            .samples
            .iter()
            .filter(|s| s.state_error().is_finite() && s.state_error() > 0.0)
        {
            rec.set_time_sequence("force_evaluations", s.force_evaluations as i64);
            rec.log(
                format!("error/{base}/log10_state"),
                &rerun::Scalars::single(s.state_error().log10()),
            )?;
            if s.energy_error > 0.0 && s.energy_error.is_finite() {
                rec.log(
                    format!("error/{base}/log10_energy"),
                    &rerun::Scalars::single(s.energy_error.log10()),
                )?;
            }
            let x =
                (WORK_PRECISION_X_PER_DECADE * (s.force_evaluations.max(1) as f64).log10()) as f32;
            strip.push([x, s.state_error().log10() as f32]);
        }
        rec.log_static(
            format!("work_precision/{base}"),
            &rerun::LineStrips2D::new([strip]).with_labels([c.integrator.name()]),
        )?;
    }
    rec.log_static(
        "tables",
        &rerun::TextDocument::from_markdown(format!(
            "{}\n\n{}\n\n{}",
            convergence_table(report).markdown(),
            stability_table(report).markdown(),
            long_run_table(report).markdown()
        )),
    )?;
    Ok(())
}
