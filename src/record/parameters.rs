//! The parameters document logged into every recording, and what each run cost.

use crate::param::Param;
use crate::scenes::Scene;

/// What one run cost: measured by the caller's clock around the run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunCost {
    /// Force evaluations the integrator made.
    pub force_evaluations: u64,
    /// Disc-steps per second of wall-clock time.
    pub disc_steps_per_s: f64,
}

impl RunCost {
    /// The cost of `run`, which took `wall_s` seconds.
    #[must_use]
    pub fn of(run: &crate::scenes::Run, wall_s: f64) -> Self {
        let w = &run.world;
        RunCost {
            force_evaluations: w.force_evaluations,
            disc_steps_per_s: w.discs.len() as f64 * w.steps_taken as f64 / wall_s.max(1e-9),
        }
    }
}

/// The scene's parameters as Markdown, logged into every recording: one row per flag (from
/// [`crate::scenes::CheckedParams::settings`], the listing `--help` shows too), then one row
/// per run with its own integrator, dt, viscosity and discs, and, once the runs are done
/// (`results`), each run's final drift and measured cost. Settings that differ between runs
/// (the integrators of `discs compare`) appear only in the runs table.
#[must_use]
pub fn parameters_markdown(scene: &Scene, results: Option<&[(f64, RunCost)]>) -> String {
    let mixed = scene
        .runs
        .windows(2)
        .any(|w| w[0].world.integrator != w[1].world.integrator);
    let mut md = format!(
        "| parameter | value |\n|---|---|\n| scene | {} |\n",
        scene.name
    );
    for s in scene.params.settings() {
        if mixed && matches!(s.param, Param::Integrator | Param::Tolerance) {
            continue;
        }
        md.push_str(&format!("| {} | {} |\n", s.param, s.value));
    }
    let mut columns = vec!["run", "integrator", "dt", "viscosity", "discs"];
    if results.is_some() {
        columns.extend(["final drift", "force evaluations", "disc-steps/s"]);
    }
    md.push('\n');
    md.push_str(&markdown_head(&columns));
    for (k, run) in scene.runs.iter().enumerate() {
        let w = &run.world;
        let integrator = match w.integrator {
            crate::integrators::Integrator::Dopri5 { tolerance } => {
                format!("dopri5 (tolerance {tolerance})")
            }
            crate::integrators::Integrator::Ias15 { epsilon } => {
                format!("ias15 (ε {epsilon})")
            }
            other => other.name().to_owned(),
        };
        let viscosity = w
            .forces
            .drag
            .map_or("none".to_owned(), |d| format!("{} Pa·s", d.viscosity_pa_s));
        md.push_str(&format!(
            "| {} | {integrator} | {} s | {viscosity} | {} |",
            run.label,
            w.dt_s,
            w.discs.len()
        ));
        if let Some((drift, cost)) = results.and_then(|r| r.get(k)) {
            md.push_str(&format!(
                " {drift:+.3e} | {} | {:.2e} |",
                cost.force_evaluations, cost.disc_steps_per_s
            ));
        }
        md.push('\n');
    }
    md
}

/// A Markdown table's header row and separator line, for `columns`.
#[must_use]
pub fn markdown_head(columns: &[&str]) -> String {
    format!(
        "| {} |\n|{}\n",
        columns.join(" | "),
        "---|".repeat(columns.len())
    )
}
