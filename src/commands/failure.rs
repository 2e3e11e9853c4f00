//! Why a command failed, and the exit code that says so.

use discs::error::InputError;

/// Why a command failed.
pub enum Failure {
    /// Bad input, found before anything ran or was written: exit code 2.
    Input(InputError),
    /// The run started and then failed: exit code 1 (128 + signal when interrupted).
    Run(anyhow::Error),
}

impl From<InputError> for Failure {
    fn from(e: InputError) -> Self {
        Failure::Input(e)
    }
}

impl From<anyhow::Error> for Failure {
    fn from(e: anyhow::Error) -> Self {
        Failure::Run(e)
    }
}
