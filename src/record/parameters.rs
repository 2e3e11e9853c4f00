//! The parameters document logged into every recording, and what each run cost.

use crate::param::Param;
use crate::scenes::Scene;
use crate::table::Table;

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
    let mut settings = Table::new(&["parameter", "value"]);
    settings.push(vec!["scene".to_owned(), scene.name.to_string()]);
    for s in scene.params.settings() {
        if mixed && matches!(s.param, Param::Integrator | Param::Tolerance) {
            continue;
        }
        settings.push(vec![s.param.to_string(), s.value.to_string()]);
    }
    let mut columns = vec!["run", "integrator", "dt", "viscosity", "discs"];
    if results.is_some() {
        columns.extend(["final drift", "force evaluations", "disc-steps/s"]);
    }
    let mut runs = Table::new(&columns);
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
        let mut row = vec![
            run.label.clone(),
            integrator,
            format!("{} s", w.dt_s),
            viscosity,
            w.discs.len().to_string(),
        ];
        if let Some((drift, cost)) = results.and_then(|r| r.get(k)) {
            row.extend([
                format!("{drift:+.3e}"),
                cost.force_evaluations.to_string(),
                format!("{:.2e}", cost.disc_steps_per_s),
            ]);
        }
        runs.push(row);
    }
    format!("{}\n{}", settings.markdown(), runs.markdown())
}
