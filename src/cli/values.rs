//! The value parsers of the flags that are not scene parameters: restitutions, whole numbers
//! in a range, and names from a closed set.

use discs::integrators::Integrator;
use discs::param::Param;
use discs::scenes::{self};
use discs::walls::WallModel;

/// A parser for a restitution, in `--restitution`'s range.
pub(super) fn restitution(text: &str) -> Result<f64, String> {
    let spec = Param::Restitution.spec();
    let range = spec.kind.describe(spec.unit).unwrap_or_default();
    match (text.parse::<f64>(), spec.kind) {
        (Ok(v), discs::param::Kind::Real(bounds)) if bounds.holds(v) => Ok(v),
        _ => Err(format!("must be a number {range}")),
    }
}

/// A parser for a whole number in [lo, hi], whose error states the range.
pub(super) fn whole(
    lo: u64,
    hi: u64,
) -> impl Fn(&str) -> Result<u64, String> + Clone + Send + Sync + 'static {
    move |text: &str| match text.parse::<i128>() {
        Ok(v) if (i128::from(lo)..=i128::from(hi)).contains(&v) => Ok(v as u64),
        _ => Err(format!("must be {}", scenes::whole_range(lo, hi))),
    }
}

/// The parser of a name from a closed set: `values` gives the names, aliases and help, and
/// each one clap accepts is parsed by the type's own `FromStr`.
pub(super) fn listed<T>(
    values: impl IntoIterator<Item = clap::builder::PossibleValue>,
) -> impl clap::builder::TypedValueParser<Value = T>
where
    T: std::str::FromStr + Clone + Send + Sync + 'static,
    T::Err: std::fmt::Debug,
{
    use clap::builder::TypedValueParser;
    clap::builder::PossibleValuesParser::new(values)
        .map(|name| name.parse::<T>().expect("a listed name parses"))
}

/// The parser of an integrator's name: the names, aliases and help come from the engine's
/// table ([`Integrator::ALL`]).
pub(super) fn integrators() -> impl clap::builder::TypedValueParser<Value = Integrator> {
    listed(Integrator::ALL.map(|i| {
        clap::builder::PossibleValue::new(i.name())
            .aliases(i.aliases().iter().copied())
            .help(i.summary())
    }))
}

/// The parser of `--walls`: the names and help come from the engine's [`WallModel::ALL`].
pub(super) fn wall_models() -> impl clap::builder::TypedValueParser<Value = WallModel> {
    listed(WallModel::ALL.map(|m| clap::builder::PossibleValue::new(m.name()).help(m.summary())))
}
