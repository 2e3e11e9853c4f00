//! Scene files: a scene described in TOML, run with `discs run FILE.toml` (or `-` for
//! standard input), and written out from any built-in scene with `discs <scene>
//! --print-scene`.
//!
//! The schema is the parameter table's own ([`crate::param::PARAMS`]): `[run]`, `[box]` and
//! `[forces]` hold exactly the [`SceneParams`] that the built-in scenes and their flags set,
//! under the keys the table gives, and the discs are `[[disc]]` entries (one disc each, given
//! explicitly) and `[[random]]` groups (the generators of the built-in random scenes,
//! [`Layout`], with the table's group options). Every field may be left out; its default is
//! [`SceneParams::default`]'s.
//!
//! The module's parts: this file holds the schema and reads it; `spans` finds the line of a
//! key; `build` makes the scene; `print` writes a scene back out as a file.
//!
//! ```toml
//! name = "cradle"            # the recording's and summary's name [default: the file's name]
//! phase = "horizontal"       # the phase view: vertical, horizontal or radial [default: vertical]
//!
//! [run]
//! integrator = "verlet"      # any `--integrator` name [default: verlet]
//! dt_s = 0.001               # > 0 [default: 0.001]
//! duration_s = 10.0          # > 0, or `steps = N` instead [default: 10]
//!
//! [box]
//! width_m = 10.0             # (0, 10⁶] [default: 10]
//! height_m = 10.0            # (0, 10⁶] [default: 10]
//! restitution = 1.0          # e of wall bounces and disc contacts, [0, 1] [default: 1]
//! collide = true             # discs collide with each other [default: false]
//!
//! [forces]
//! gravity_m_s2 = 9.81        # ≥ 0, pointing down [default: 0]
//!
//! [[disc]]
//! position_m = [2.0, 5.0]    # the centre; the disc must lie inside the box
//! velocity_m_s = [1.0, 0.0]  # [default: at rest]
//! radius_m = 0.25            # [default: 0.25]
//! ```
//!
//! A bad file is rejected before anything runs, in one line naming the file, the line, the
//! field and the allowed range (`cradle.toml:9: run.dt_s: must be a finite number > 0 s, got
//! 0`); unknown fields are errors. Flags given on the command line override the file.

mod build;
mod print;
mod spans;

use super::{Layout, Phase, SceneParams, Value};
use crate::error::InputError;
use crate::param::{FileKey, Kind, Param, Section};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// A whole scene file, as TOML holds it: the scene-level tables and the groups are read
/// against the parameter table by [`SceneFile::params`] and [`SceneFile::groups`].
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneFile {
    /// The scene's name in the summary line and the recording, and its default recording
    /// `<name>.rrd`. Default: the file's name without `.toml` (`scene` for standard input).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// What the recording's phase-space view plots for disc 0. Default: `radial` under a
    /// central pull without gravity, `vertical` otherwise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub phase: Option<Phase>,
    /// `[run]`: the integrator and the schedule ([`Section::Run`]'s parameters).
    #[serde(default)]
    pub run: toml::Table,
    /// `[box]`: the box, its walls and the contacts ([`Section::Box`]'s parameters).
    #[serde(default, rename = "box")]
    pub box_: toml::Table,
    /// `[forces]`: each is off when its strength is 0 ([`Section::Forces`]'s parameters).
    #[serde(default)]
    pub forces: toml::Table,
    /// Discs given one by one, placed first in the scene's disc order.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub disc: Vec<DiscTable>,
    /// Random groups, placed after the explicit discs, in order: each a [`RandomGroup`].
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub random: Vec<toml::Table>,
}

/// A listed disc's radius when the file gives none, in metres.
pub const DEFAULT_RADIUS_M: f64 = 0.25;

/// `[[disc]]`: one disc.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DiscTable {
    /// Its centre `[x, y]` in metres, y up from the floor; the whole disc must lie inside the
    /// box. Required.
    #[serde(deserialize_with = "exactly")]
    pub position_m: [f64; 2],
    /// Its velocity `[v_x, v_y]` in m/s, finite. Default at rest.
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        deserialize_with = "exactly_if_given"
    )]
    pub velocity_m_s: Option<[f64; 2]>,
    /// Its mass in kilograms, in (0, 10³⁰]. Default 1.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mass_kg: Option<f64>,
    /// Its radius in metres, > 0 and less than half the box's shorter side. Default 0.25.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub radius_m: Option<f64>,
    /// Its colour `[r, g, b]`, sRGB bytes 0–255. Default: a hue spread over the listed discs.
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        deserialize_with = "exactly_if_given"
    )]
    pub color_rgb: Option<[u8; 3]>,
    /// A label the viewer shows beside it. Default none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub label: Option<String>,
}

/// A vector field of exactly `N` values. Serde's own arrays take the first `N` values of a
/// longer array and drop the rest without a word (the TOML reader does not check for
/// trailing ones), so `[2,1, 3,0]`, decimal commas, would run as `[2, 1]`: here any other
/// length is an error that quotes what was written.
fn exactly<'de, D, T, const N: usize>(d: D) -> Result<[T; N], D::Error>
where
    D: serde::Deserializer<'de>,
    T: Deserialize<'de> + std::fmt::Display,
{
    let values = Vec::<T>::deserialize(d)?;
    if values.len() != N {
        let written: Vec<String> = values.iter().map(ToString::to_string).collect();
        return Err(serde::de::Error::custom(format!(
            "must hold exactly {N} values, got {} ([{}])",
            values.len(),
            written.join(", ")
        )));
    }
    Ok(values
        .try_into()
        .unwrap_or_else(|_| unreachable!("the length was checked")))
}

/// [`exactly`] for a field that may be left out.
fn exactly_if_given<'de, D, T, const N: usize>(d: D) -> Result<Option<[T; N]>, D::Error>
where
    D: serde::Deserializer<'de>,
    T: Deserialize<'de> + std::fmt::Display,
{
    exactly(d).map(Some)
}

/// `[[random]]`: a group of discs drawn by one of the built-in random scenes' generators,
/// with those scenes' options (the parameter table's group options: `n`, which is required,
/// `seed`, `radius_m`, …). A group fills the whole box unless it names a region, so with
/// `collide = true` two groups (or a group and a listed disc) may overlap, which is an error.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RandomGroup {
    /// The generator (`layout`). Default `scatter`.
    pub layout: RandomLayout,
    /// The options it sets, by parameter. An option left out takes [`SceneParams::default`]'s
    /// value, except the seed, which is 1 plus the group's index.
    pub options: BTreeMap<Param, Value>,
    /// `region_m = [x0, y0, x1, y1]` in metres: the part of the box the group fills, with
    /// 0 ≤ x0 < x1 ≤ W and 0 ≤ y0 < y1 ≤ H (`scatter` only), so that groups can share a box
    /// without overlapping. Default: the whole box.
    pub region_m: Option<[f64; 4]>,
    /// `color_rgb`: one colour `[r, g, b]` (sRGB bytes) for every disc of the group. Default:
    /// a random hue per disc, as in the built-in scenes.
    pub color_rgb: Option<[u8; 3]>,
}

/// The generators a `[[random]]` group may name: the random ones of [`Layout`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum RandomLayout {
    /// [`Layout::Scatter`]: the `discs`, `gas` and `collisions` scenes.
    #[default]
    Scatter,
    /// [`Layout::Lanes`]: `drag`.
    Lanes,
    /// [`Layout::Orbits`]: `orbit`.
    Orbits,
}

impl RandomLayout {
    /// Every generator, in the order errors list them.
    pub const ALL: [RandomLayout; 3] = [
        RandomLayout::Scatter,
        RandomLayout::Lanes,
        RandomLayout::Orbits,
    ];

    /// The layout it names.
    #[must_use]
    pub fn layout(self) -> Layout {
        match self {
            RandomLayout::Scatter => Layout::Scatter,
            RandomLayout::Lanes => Layout::Lanes,
            RandomLayout::Orbits => Layout::Orbits,
        }
    }

    /// Its name in a scene file.
    #[must_use]
    pub fn name(self) -> &'static str {
        self.layout().random_name().expect("a random layout")
    }
}

/// The group options the command line gave (`--n`, `--seed`, `--radius`, …: the parameter
/// table's [`FileKey::Group`] parameters): when given, each replaces that option in every
/// group (group k then draws from seed `--seed` + k).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct GroupFlags {
    /// The given options, in table order.
    pub values: Vec<(Param, Value)>,
}

impl GroupFlags {
    /// The given values of group parameters among `given`.
    #[must_use]
    pub fn of(given: &[(Param, Value)]) -> GroupFlags {
        GroupFlags {
            values: given
                .iter()
                .filter(|(p, _)| matches!(p.spec().key, FileKey::Group(_)))
                .cloned()
                .collect(),
        }
    }

    /// Group `k` (`g`) with the given flags in place of its options: the one rule that both
    /// building a file scene and printing it with the flags follow. `--seed` gives group k the
    /// seed + k; `--radius` without `--area-fraction` drops the group's area fraction.
    fn applied(&self, k: usize, g: &RandomGroup) -> RandomGroup {
        let mut g = g.clone();
        for (param, value) in &self.values {
            let value = match (param, value) {
                (Param::Seed, &Value::Whole(seed)) => Value::Whole(seed.wrapping_add(k as u64)),
                _ => value.clone(),
            };
            if *param == Param::Radius {
                g.options.remove(&Param::AreaFraction);
            }
            g.options.insert(*param, value);
        }
        g
    }

    /// The first flag given, for the error when the file has no group to apply it to.
    fn first_given(&self) -> Option<Param> {
        self.values.first().map(|(p, _)| *p)
    }
}

/// A scene file's text and the name errors call it by.
#[derive(Clone, Debug)]
pub struct Source {
    /// The path as given (`-` is shown as `<stdin>`).
    pub file: String,
    /// Its contents.
    pub text: String,
}

impl Source {
    /// An error at `key` (`run.dt_s`, `disc[2].position_m`): `file:line: key: message`, with
    /// the line of the key, or of the nearest enclosing table that the file has.
    #[must_use]
    pub fn error_at(&self, key: &str, message: impl Into<String>) -> InputError {
        let line = spans::key_offset(&self.text, key)
            .map_or(1, |offset| spans::line_of(&self.text, offset));
        InputError::at(format!("{}:{line}: {key}", self.file), message)
    }

    /// The scene the file builds with no flags, named `default_name` unless it names itself.
    ///
    /// # Errors
    /// As [`Source::parse`], [`SceneFile::params`] and [`SceneFile::build`].
    pub fn scene(&self, default_name: &str) -> Result<super::Scene, InputError> {
        let file = self.parse()?;
        let params = file.params(self)?;
        file.build(self, default_name, params, &GroupFlags::default(), |_| {
            false
        })
    }

    /// Parse the text into a [`SceneFile`].
    ///
    /// # Errors
    /// Malformed TOML, an unknown field, or a value of the wrong type: one line with the file,
    /// the line and the field.
    pub fn parse(&self) -> Result<SceneFile, InputError> {
        toml::from_str(&self.text).map_err(|e| {
            let offset = e.span().map_or(0, |s| s.start);
            let line = spans::line_of(&self.text, offset);
            let mut message = e.message().trim().replace('\n', "; ");
            let key =
                spans::key_at(&self.text, offset).or_else(|| spans::key_on_line(&self.text, line));
            let place = match &key {
                Some(key) => format!("{}:{line}: {key}", self.file),
                None => format!("{}:{line}", self.file),
            };
            if let Some(hint) = key.as_deref().and_then(value_hint) {
                message.push_str(&format!("; {hint}"));
            }
            InputError::at(place, message)
        })
    }
}

/// What a value of the field at `key` (`box.collide`, `disc[0].radius_m`) looks like, for an
/// error in a file too broken to parse: `collide takes true or false`.
fn value_hint(key: &str) -> Option<String> {
    let (table, field) = key.rsplit_once('.').unwrap_or(("", key));
    let table = table.split('[').next().unwrap_or_default();
    let param = Section::ALL
        .into_iter()
        .find(|s| s.name() == table)
        .and_then(|s| Param::in_section(s, field))
        .or_else(|| {
            (table == "random")
                .then(|| Param::in_group(field))
                .flatten()
        });
    let looks = match (param.map(|p| p.spec().kind), table, field) {
        (Some(Kind::Real(_)), ..) => "a number, such as 0.25 (with a decimal point, not a comma)",
        (Some(Kind::Reals { .. }), ..) => "an array of numbers, such as [1, 3, 10]",
        (Some(Kind::Whole { .. }), ..) => "a whole number, such as 100",
        (Some(Kind::Switch), ..) => "true or false",
        (Some(Kind::Name), ..) => "a name in quotes, such as \"verlet\" or \"exact\"",
        (None, "disc", "position_m") => {
            "an array [x, y], such as [1.0, 2.5] (decimal points, not commas)"
        }
        (None, "disc", "velocity_m_s") => {
            "an array [v_x, v_y], such as [1.0, -2.5] (decimal points, not commas)"
        }
        (None, "disc", "mass_kg" | "radius_m") => {
            "a number, such as 0.25 (with a decimal point, not a comma)"
        }
        (None, "disc" | "random", "color_rgb") => "an array [r, g, b], such as [255, 128, 0]",
        (None, "disc", "label") | (None, "", "name") => "text in quotes, such as \"cue\"",
        (None, "", "phase") => "\"vertical\", \"horizontal\" or \"radial\"",
        (None, "random", "layout") => "\"scatter\", \"lanes\" or \"orbits\"",
        (None, "random", "region_m") => "an array [x0, y0, x1, y1], such as [0, 0, 5, 10]",
        _ => return None,
    };
    Some(format!("{field} takes {looks}"))
}

/// `raw`, a scene file's value for `param`, read as the parameter's [`Kind`] says.
///
/// # Errors
/// A value of another type, or an unknown name, saying what a value of the field looks like.
pub fn read_value(param: Param, raw: &toml::Value) -> Result<Value, String> {
    let unit = param.spec().unit.trim();
    let got = || format!("got {} {raw}", raw.type_str());
    match param.spec().kind {
        Kind::Real(_) => as_number(raw).map(Value::Real).ok_or_else(|| {
            let unit = if unit.is_empty() {
                String::new()
            } else {
                format!(" in {unit}")
            };
            format!("must be a number{unit}, such as 1.5, {}", got())
        }),
        Kind::Reals { .. } => match raw {
            toml::Value::Array(items) => items
                .iter()
                .map(as_number)
                .collect::<Option<Vec<f64>>>()
                .map(Value::Reals)
                .ok_or_else(|| {
                    format!("must be an array of numbers, such as [1, 3, 10], {}", got())
                }),
            _ => Err(format!(
                "must be an array of numbers, such as [1, 3, 10], {}",
                got()
            )),
        },
        Kind::Whole { lo, hi } => match raw {
            toml::Value::Integer(i) if *i >= 0 => Ok(Value::Whole(*i as u64)),
            _ => Err(format!("must be {}, {}", super::whole_range(lo, hi), got())),
        },
        Kind::Switch => match raw {
            toml::Value::Boolean(b) => Ok(Value::Switch(*b)),
            _ => Err(format!("must be true or false, {}", got())),
        },
        Kind::Name => match raw {
            toml::Value::String(name) => Value::named(param, name),
            _ => Err(format!(
                "must be a name in quotes, such as \"exact\", {}",
                got()
            )),
        },
    }
}

impl SceneFile {
    /// The table of `section`.
    #[must_use]
    pub fn section(&self, section: Section) -> &toml::Table {
        match section {
            Section::Run => &self.run,
            Section::Box => &self.box_,
            Section::Forces => &self.forces,
        }
    }

    fn section_mut(&mut self, section: Section) -> &mut toml::Table {
        match section {
            Section::Run => &mut self.run,
            Section::Box => &mut self.box_,
            Section::Forces => &mut self.forces,
        }
    }

    /// The scene-level parameters the file sets, over [`SceneParams::default`]. The group
    /// options (`n_discs`, `seed`, `radius_m`, …) are left at their defaults: the discs come
    /// from [`SceneFile::build`].
    ///
    /// # Errors
    /// An unknown field, a value of the wrong type, an unknown integrator name, `tolerance`
    /// for an integrator without one, `steps` out of range, or both `duration_s` and `steps`.
    pub fn params(&self, source: &Source) -> Result<SceneParams, InputError> {
        let mut p = SceneParams::default();
        for section in Section::ALL {
            let table = self.section(section);
            let name = section.name();
            if let Some(key) = table
                .keys()
                .find(|k| Param::in_section(section, k).is_none())
            {
                let known: Vec<String> = Param::of_section(section)
                    .map(|p| format!("`{}`", file_key(p)))
                    .collect();
                return Err(source.error_at(
                    &format!("{name}.{key}"),
                    format!(
                        "unknown field `{key}`, expected one of {}",
                        known.join(", ")
                    ),
                ));
            }
            for param in Param::of_section(section) {
                let key = file_key(param);
                let Some(raw) = table.get(key) else { continue };
                let at = |message: String| source.error_at(&format!("{name}.{key}"), message);
                if param == Param::Steps && table.contains_key(file_key(Param::Duration)) {
                    return Err(at(format!(
                        "give either {key} or {}, not both",
                        file_key(Param::Duration)
                    )));
                }
                let value = read_value(param, raw).map_err(at)?;
                if param == Param::Steps {
                    // Not kept (it sets the duration), so checked here.
                    value.check(param).map_err(|e| at(e.message))?;
                }
                p.set(param, Some(value)).map_err(|e| at(e.message))?;
            }
        }
        Ok(p)
    }

    /// The `[[random]]` groups, read against the parameter table.
    ///
    /// # Errors
    /// An unknown field, a value of the wrong type, an unknown layout, or a group without `n`.
    pub fn groups(&self, source: &Source) -> Result<Vec<RandomGroup>, InputError> {
        (self.random.iter().enumerate())
            .map(|(k, table)| read_group(source, k, table))
            .collect()
    }
}

/// `param`'s key in a scene file: `dt_s` in `[run]`, `radius_m` in a group.
#[must_use]
pub fn file_key(param: Param) -> &'static str {
    match param.spec().key {
        FileKey::Scene(_, key) | FileKey::Group(key) => key,
    }
}

/// Group `k` of a scene file, read from its table.
fn read_group(source: &Source, k: usize, table: &toml::Table) -> Result<RandomGroup, InputError> {
    let at = |key: &str, message: String| source.error_at(&format!("random[{k}].{key}"), message);
    let mut g = RandomGroup::default();
    for (key, raw) in table {
        match key.as_str() {
            "layout" => {
                let names: Vec<String> = RandomLayout::ALL
                    .iter()
                    .map(|l| format!("`{}`", l.name()))
                    .collect();
                g.layout = RandomLayout::ALL
                    .into_iter()
                    .find(|l| raw.as_str() == Some(l.name()))
                    .ok_or_else(|| {
                        at(
                            key,
                            format!("must be one of {}, got {raw}", names.join(", ")),
                        )
                    })?;
            }
            "region_m" => {
                g.region_m = Some(numbers::<4>(raw).ok_or_else(|| {
                    at(
                        key,
                        format!("must be [x0, y0, x1, y1] in metres, got {raw}"),
                    )
                })?);
            }
            "color_rgb" => {
                let rgb = numbers::<3>(raw).filter(|c| {
                    c.iter()
                        .all(|&x| x.fract() == 0.0 && (0.0..=255.0).contains(&x))
                });
                g.color_rgb = Some(rgb.map(|c| c.map(|x| x as u8)).ok_or_else(|| {
                    at(
                        key,
                        format!("must be [r, g, b], each a whole number in [0, 255], got {raw}"),
                    )
                })?);
            }
            key => {
                let Some(param) = Param::in_group(key) else {
                    let known: Vec<String> = ["layout"]
                        .into_iter()
                        .chain(Param::of_group().map(file_key))
                        .chain(["region_m", "color_rgb"])
                        .map(|k| format!("`{k}`"))
                        .collect();
                    return Err(at(
                        key,
                        format!(
                            "unknown field `{key}`, expected one of {}",
                            known.join(", ")
                        ),
                    ));
                };
                let value = read_value(param, raw).map_err(|m| at(key, m))?;
                g.options.insert(param, value);
            }
        }
    }
    if !g.options.contains_key(&Param::N) {
        return Err(source.error_at(
            &format!("random[{k}]"),
            format!("missing field `{}`", file_key(Param::N)),
        ));
    }
    Ok(g)
}

/// A TOML number as a real: a float, or an integer (`width_m = 3`).
fn as_number(v: &toml::Value) -> Option<f64> {
    match v {
        toml::Value::Float(x) => Some(*x),
        toml::Value::Integer(i) => Some(*i as f64),
        _ => None,
    }
}

/// `raw` as an array of exactly `N` numbers.
fn numbers<const N: usize>(raw: &toml::Value) -> Option<[f64; N]> {
    let items = raw.as_array()?;
    let values: Vec<f64> = items.iter().map(as_number).collect::<Option<_>>()?;
    values.try_into().ok()
}
