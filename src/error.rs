//! The error for input that fails validation: names the flag (or the scene file, line and
//! field), the value and the allowed range.

use std::borrow::Cow;
use std::fmt;

/// A rejected flag or parameter. Displays as one line, `--flag: message`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct InputError {
    /// The flag, for example `--dt`, or where in a scene file the value is, for example
    /// `cradle.toml:7: run.dt_s`.
    pub flag: Cow<'static, str>,
    /// What is wrong and what is allowed.
    pub message: String,
}

impl InputError {
    /// An error for `flag`.
    #[must_use]
    pub fn new(flag: &'static str, message: impl Into<String>) -> Self {
        InputError {
            flag: Cow::Borrowed(flag),
            message: message.into(),
        }
    }

    /// An error for a value read from a file: `place` names the file, the line and the field.
    #[must_use]
    pub fn at(place: String, message: impl Into<String>) -> Self {
        InputError {
            flag: Cow::Owned(place),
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
