//! The lab's outputs: Markdown tables for the terminal and `docs/accuracy.md` and CSV files
//! (`tables.rs`), the work-precision, growth and EOS plots as PNG (`plots.rs`), and here a Rerun
//! recording of the same curves.

mod plots;
mod tables;

pub use plots::{plot, plot_eos, plot_growth};
pub use tables::{
    convergence_table, eos_table, growth_csv, growth_table, long_run_table, many_discs_table,
    samples_csv, stability_table,
};

use super::problems::Problem;
use super::Report;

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
