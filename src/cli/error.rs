//! Why the command line was refused, in one line.

use discs::error::InputError;
use discs::scenes::{self};

/// A command line that was rejected.
pub enum CliError {
    /// Help or version was asked for (exit 0), or nothing was given (exit 2): clap prints it.
    Shown(clap::Error),
    /// Malformed: unknown flag or scene, unparsable number. One line, with clap's tips.
    Usage(String),
    /// Well-formed but out of range.
    Input(InputError),
}

impl From<InputError> for CliError {
    fn from(e: InputError) -> Self {
        CliError::Input(e)
    }
}

impl From<clap::Error> for CliError {
    fn from(e: clap::Error) -> Self {
        use clap::error::ErrorKind;
        match e.kind() {
            ErrorKind::DisplayHelp
            | ErrorKind::DisplayVersion
            | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => CliError::Shown(e),
            kind => {
                let hint = match kind {
                    ErrorKind::InvalidSubcommand => {
                        format!(" (scenes: {}; see `discs list`)", scenes::scene_names())
                    }
                    _ => " (see --help)".to_owned(),
                };
                CliError::Usage(format!("{}{hint}", one_line(&e.render().to_string())))
            }
        }
    }
}

/// Clap's error as one line: its first line, with what follows it up to the usage (the
/// missing arguments, the possible values, "a similar argument exists") folded in.
fn one_line(rendered: &str) -> String {
    let mut line = String::new();
    for part in rendered.lines().map(str::trim) {
        if part.starts_with("Usage:") || part.starts_with("For more information") {
            break;
        }
        if part.is_empty() {
            continue;
        }
        if !line.is_empty() {
            line.push_str(if line.ends_with(':') { " " } else { "; " });
        }
        line.push_str(part);
    }
    if line.is_empty() {
        "invalid command line".to_owned()
    } else {
        line
    }
}
