//! The lab's plots as PNG files: the work-precision panels, the energy growth and the
//! equation of state.

use super::tables::opt;
use crate::lab::problems::Problem;
use crate::lab::Report;
use anyhow::Context as _;
use plotters::coord::cartesian::Cartesian2d;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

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
    static FONT: &[u8] = include_bytes!("../../../assets/fonts/DejaVuSans.ttf");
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
    fn of(self, s: &crate::lab::dt_sweep::Sample) -> f64 {
        match self {
            Metric::State => s.state_error(),
            Metric::MaxEnergy => s.max_energy_error,
        }
    }

    /// A panel's caption for `problem`.
    fn caption(self, problem: Problem) -> String {
        match self {
            Metric::State => format!("{} (t = {:.3} s)", problem.name(), problem.end_time_s()),
            Metric::MaxEnergy => format!("{}: largest energy error", problem.name()),
        }
    }

    /// The y axis's description.
    fn description(self) -> &'static str {
        match self {
            Metric::State => "relative error of (x, v) at the end time",
            Metric::MaxEnergy => "largest |ΔE/E| over the run",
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
    let points = |c: &crate::lab::Convergence| -> Vec<(f64, f64)> {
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
        .caption(metric.caption(problem), ("sans-serif", 26))
        .margin(16)
        .x_label_area_size(50)
        .y_label_area_size(80)
        .build_cartesian_2d((1f64..x_max).log_scale(), (1e-16f64..y_max).log_scale())
        .map_err(|e| anyhow::anyhow!("{e}"))?;
    chart
        .configure_mesh()
        .x_desc("force evaluations")
        .y_desc(metric.description())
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
/// [`crate::lab::GROWTH_ORBITS`] against the orbit, one curve per integrator labelled with its
/// fitted exponent, log-log.
///
/// # Errors
/// When the PNG cannot be written.
pub fn plot_growth(report: &Report, path: &Path) -> anyhow::Result<()> {
    static FONT: &[u8] = include_bytes!("../../../assets/fonts/DejaVuSans.ttf");
    let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, FONT);
    let root = BitMapBackend::new(path, (1000, 700)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| anyhow::anyhow!("{e}"))?;
    let last = crate::lab::GROWTH_ORBITS[crate::lab::GROWTH_ORBITS.len() - 1] as f64;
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
    static FONT: &[u8] = include_bytes!("../../../assets/fonts/DejaVuSans.ttf");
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
                crate::lab::EOS_DISCS,
                crate::lab::EOS_DURATION_S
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
