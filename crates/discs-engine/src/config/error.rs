//! The error for input that fails validation: names the flag (or the scene file, line and
//! field), the value and the allowed range.

use crate::config::param::Param;
use std::fmt;

/// Where a rejected value came from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Place {
    /// A scene parameter, named by its flag ([`Param::flag`]); a scene file's value is
    /// renamed to [`Place::File`] by the file's reader.
    Param(Param),
    /// A flag that is not a scene parameter, such as `--save` or `--out`.
    Flag(&'static str),
    /// Where in a scene file the value is: `cradle.toml:7: run.dt_s`.
    File(String),
}

impl fmt::Display for Place {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Place::Param(p) => f.write_str(p.flag()),
            Place::Flag(flag) => f.write_str(flag),
            Place::File(at) => f.write_str(at),
        }
    }
}

/// A rejected flag or parameter. Displays as one line, `--flag: message`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct InputError {
    /// Where the value came from.
    pub place: Place,
    /// What is wrong and what is allowed.
    pub message: String,
}

impl InputError {
    /// An error in scene parameter `param`.
    #[must_use]
    pub fn param(param: Param, message: impl Into<String>) -> Self {
        InputError {
            place: Place::Param(param),
            message: message.into(),
        }
    }

    /// An error for `flag`, a flag that is not a scene parameter (`--save`, `--out`).
    #[must_use]
    pub fn new(flag: &'static str, message: impl Into<String>) -> Self {
        InputError {
            place: Place::Flag(flag),
            message: message.into(),
        }
    }

    /// An error for a value read from a file: `place` names the file, the line and the field.
    #[must_use]
    pub fn at(place: String, message: impl Into<String>) -> Self {
        InputError {
            place: Place::File(place),
            message: message.into(),
        }
    }

    /// The scene parameter it names, if it names one.
    #[must_use]
    pub fn param_named(&self) -> Option<Param> {
        match self.place {
            Place::Param(p) => Some(p),
            _ => None,
        }
    }
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.place, self.message)
    }
}

impl std::error::Error for InputError {}
