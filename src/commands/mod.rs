//! One module per subcommand, each with one entry function, and [`dispatch`] to pick it.

mod accuracy;
mod bench;
mod compare;
mod failure;
mod inspect;
mod lecture;
mod run;

pub use failure::Failure;

use crate::cli::Action;

/// Run the checked action.
///
/// # Errors
/// As each command's entry function.
pub fn dispatch(action: Action) -> Result<(), Failure> {
    match action {
        Action::List => {
            for s in discs::scenes::SCENES {
                say!("{:<10} {}", s.name, s.about);
            }
            Ok(())
        }
        Action::Inspect(path) => inspect::inspect(&path),
        Action::Lecture { output, chapter } => Ok(lecture::lecture(output, chapter)?),
        Action::Bench { sizes, out } => {
            discs::interrupt::exit_on_signal(Vec::new());
            Ok(bench::bench(&sizes, out.as_deref())?)
        }
        Action::BenchLongRuns { out } => {
            discs::interrupt::exit_on_signal(Vec::new());
            Ok(bench::long_runs(out.as_deref())?)
        }
        Action::BenchPile {
            sizes,
            restitutions,
            models,
            out,
        } => {
            discs::interrupt::exit_on_signal(Vec::new());
            Ok(bench::pile(&sizes, &restitutions, &models, out.as_deref())?)
        }
        Action::BenchFidelity {
            sizes,
            restitutions,
            seeds,
            models,
            out,
        } => {
            discs::interrupt::exit_on_signal(Vec::new());
            Ok(bench::fidelity(
                &sizes,
                &restitutions,
                &seeds,
                &models,
                out.as_deref(),
            )?)
        }
        Action::BenchVsRapier {
            bin,
            sizes,
            restitutions,
            span,
            out,
        } => Ok(bench::vs_rapier(
            &bin,
            (&sizes, &restitutions),
            span,
            out.as_deref(),
        )?),
        Action::Accuracy { out, integrators } => accuracy::accuracy(&out, &integrators),
        Action::Run(job) => Ok(run::run(job)?),
        Action::Flags => dispatch(Action::PrintScene(discs::scenes::flags_markdown())),
        Action::PrintScene(text) => {
            use std::io::Write as _;
            let mut out = std::io::stdout().lock();
            match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
                Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(Failure::Run(
                    anyhow::anyhow!("cannot write the scene file to standard output: {e}"),
                )),
                _ => Ok(()),
            }
        }
        Action::Compare(comparison) => compare::compare(*comparison),
    }
}
