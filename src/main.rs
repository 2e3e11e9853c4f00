//! The `discs` command: parse, dispatch, and print the error once with its exit code.
//!
//! This is the only place that prints errors and picks exit codes: 0 on success, 2 for bad
//! input (nothing is run and no file is written), 1 when a run fails after it started, and
//! 128 + the signal when a run is interrupted.

/// `println!` that ignores a closed stdout (`discs accuracy | head` must not panic).
macro_rules! say {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stdout(), $($arg)*);
    }};
}

/// `eprintln!` that ignores a closed stderr (`discs bench 2>&1 | head` must not panic).
macro_rules! tell {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stderr(), $($arg)*);
    }};
}

mod cli;
mod commands;

use commands::Failure;
use std::process::ExitCode;

fn main() -> ExitCode {
    discs::interrupt::install();
    let failure = match cli::parse(std::env::args_os()) {
        Ok(action) => match commands::dispatch(action) {
            Ok(()) => return ExitCode::SUCCESS,
            Err(failure) => failure,
        },
        Err(cli::CliError::Shown(help)) => {
            let _ = help.print();
            let asked =
                help.kind() != clap::error::ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand;
            return ExitCode::from(if asked { 0 } else { 2 });
        }
        Err(cli::CliError::Usage(line)) => {
            tell!("{line}");
            return ExitCode::from(2);
        }
        Err(cli::CliError::Input(e)) => Failure::Input(e),
    };
    match failure {
        Failure::Input(e) => {
            tell!("error: {e}");
            ExitCode::from(2)
        }
        Failure::Run(e) => {
            tell!("error: {e:#}");
            if let Some(i) = e.downcast_ref::<discs::interrupt::Interrupted>() {
                ExitCode::from(i.exit_code())
            } else if let Some(gone) = e.downcast_ref::<discs::output::ReaderGone>() {
                ExitCode::from(gone.exit_code())
            } else {
                ExitCode::FAILURE
            }
        }
    }
}
