//! The error for input that fails validation: names the flag, the value and the allowed range.

use std::fmt;

/// A rejected flag or parameter. Displays as one line, `--flag: message`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct InputError {
    /// The flag, for example `--dt`.
    pub flag: &'static str,
    /// What is wrong and what is allowed.
    pub message: String,
}

impl InputError {
    /// An error for `flag`.
    #[must_use]
    pub fn new(flag: &'static str, message: impl Into<String>) -> Self {
        InputError {
            flag,
            message: message.into(),
        }
    }
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.flag, self.message)
    }
}

impl std::error::Error for InputError {}
