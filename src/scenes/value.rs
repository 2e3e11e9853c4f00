//! A scene parameter's value, of its parameter's kind, as the parameter table reads, checks
//! and shows it.

use crate::error::InputError;
use crate::integrators::Integrator;
use crate::param::{whole_range, Kind, Param};
use crate::walls::WallModel;

/// A parameter's value, of the parameter's [`Kind`].
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// [`Kind::Real`].
    Real(f64),
    /// [`Kind::Reals`].
    Reals(Vec<f64>),
    /// [`Kind::Whole`].
    Whole(u64),
    /// [`Kind::Switch`].
    Switch(bool),
    /// `--integrator`'s [`Kind::Name`].
    Integrator(Integrator),
    /// `--walls`' [`Kind::Name`].
    Walls(WallModel),
}

impl std::fmt::Display for Value {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Value::Real(v) => write!(f, "{v}"),
            Value::Reals(list) => {
                let list: Vec<String> = list.iter().map(f64::to_string).collect();
                write!(f, "{}", list.join(","))
            }
            Value::Whole(v) => write!(f, "{v}"),
            Value::Switch(b) => write!(f, "{b}"),
            Value::Integrator(i) => f.write_str(i.name()),
            Value::Walls(w) => f.write_str(w.name()),
        }
    }
}

impl Value {
    /// The value named `name` for a [`Kind::Name`] parameter.
    ///
    /// # Errors
    /// An unknown name, with the allowed ones.
    pub fn named(param: Param, name: &str) -> Result<Value, String> {
        match param {
            Param::Integrator => name.parse().map(Value::Integrator),
            Param::Walls => name.parse().map(Value::Walls),
            _ => Err(format!("{param} takes no name")),
        }
    }

    /// Check the value against `param`'s range in the table.
    ///
    /// # Errors
    /// The value out of range, naming the range and the unit.
    pub fn check(&self, param: Param) -> Result<(), InputError> {
        let spec = param.spec();
        let real = |bounds: crate::param::Bounds, v: f64| {
            if bounds.holds(v) {
                Ok(())
            } else {
                Err(InputError::param(
                    param,
                    format!(
                        "must be a finite number {}, got {v}",
                        bounds.describe(spec.unit)
                    ),
                ))
            }
        };
        match (spec.kind, self) {
            (Kind::Real(bounds), &Value::Real(v)) => real(bounds, v),
            (Kind::Reals { each, max_len }, Value::Reals(list)) => {
                if list.len() > max_len {
                    return Err(InputError::param(
                        param,
                        format!("takes at most {max_len} values, got {}", list.len()),
                    ));
                }
                list.iter().try_for_each(|&v| real(each, v))
            }
            (Kind::Whole { lo, hi }, &Value::Whole(v)) => {
                if (lo..=hi).contains(&v) {
                    Ok(())
                } else {
                    Err(InputError::param(
                        param,
                        format!("must be {}, got {v}", whole_range(lo, hi)),
                    ))
                }
            }
            _ => Ok(()),
        }
    }
}
