//! Scene files: a scene described in TOML, run with `discs run FILE.toml` (or `-` for
//! standard input), and written out from any built-in scene with `discs <scene>
//! --print-scene`.
//!
//! The schema is the scene table's own: `[run]`, `[box]` and `[forces]` hold exactly the
//! [`SceneParams`] that the built-in scenes and their flags set, under names with units, and
//! the discs are `[[disc]]` entries (one disc each, given explicitly) and `[[random]]` groups
//! (the generators of the built-in random scenes, [`Layout`]). Every field may be left out;
//! its default is [`SceneParams::default`]'s (the first line of each field's doc below).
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

use super::{build_runs, random, CheckedParams, Layout, Phase, Scene, SceneEntry, SceneParams};
use crate::error::InputError;
use crate::forces::Body;
use crate::integrators::Integrator;
use crate::walls::WallModel;
use crate::world::Discs;
use glam::DVec2;
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;

/// A whole scene file.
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
    /// The integrator and the schedule.
    #[serde(default)]
    pub run: RunTable,
    /// The box, its walls and the contacts.
    #[serde(default, rename = "box")]
    pub box_: BoxTable,
    /// The forces.
    #[serde(default)]
    pub forces: ForcesTable,
    /// Discs given one by one, placed first in the scene's disc order.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub disc: Vec<DiscTable>,
    /// Random groups, placed after the explicit discs, in order.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub random: Vec<RandomTable>,
}

/// `[run]`: the integrator and the schedule.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunTable {
    /// Any `--integrator` name or alias. Default `verlet`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub integrator: Option<String>,
    /// dopri5's local error tolerance or ias15's ε, in [1e-15, 1]; only with those two.
    /// Default 1e-9.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tolerance: Option<f64>,
    /// Time step in seconds, > 0. Default 0.001.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dt_s: Option<f64>,
    /// Simulated time in seconds, > 0 and ≥ dt. Default 10.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub duration_s: Option<f64>,
    /// Number of steps instead of `duration_s`, in [1, 10¹⁰]; the duration is steps·dt_s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub steps: Option<u64>,
    /// Log one frame in this many steps, ≥ 1. Default: one frame per 10 ms of simulated time.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub log_every: Option<u64>,
    /// Keep recording when the energy runs away. Default false.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub allow_blowup: Option<bool>,
}

/// `[box]`: the box, its walls and the contacts.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BoxTable {
    /// Box width in metres, in (0, 10⁶]. Default 10.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub width_m: Option<f64>,
    /// Box height in metres, in (0, 10⁶]. Default 10.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub height_m: Option<f64>,
    /// Wall bounces: `exact` (located in time) or `lecture` (flipped at the step's end).
    /// Default `exact`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub walls: Option<WallModel>,
    /// Restitution e of wall bounces and of disc contacts, in [0, 1]. Default 1.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub restitution: Option<f64>,
    /// Whether discs collide with each other. Default false.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub collide: Option<bool>,
}

/// `[forces]`: each is off when its strength is 0.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ForcesTable {
    /// Gravity in m/s², pointing down, in [0, 10⁹]. Default 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gravity_m_s2: Option<f64>,
    /// Stokes-drag viscosities in Pa·s, each in [0, 10⁹], at most 16: one run per value, all
    /// in one recording. Default: none (one run, no drag).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub viscosities_pa_s: Option<Vec<f64>>,
    /// Strength k of the pull toward the box centre in m³/s², ≥ 0. Default 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub central_strength_m3_s2: Option<f64>,
    /// Softening length of the central pull in metres, > 0. Default 0.25.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub softening_m: Option<f64>,
}

/// `[[disc]]`: one disc.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DiscTable {
    /// Its centre `[x, y]` in metres, y up from the floor; the whole disc must lie inside the
    /// box. Required.
    pub position_m: [f64; 2],
    /// Its velocity `[v_x, v_y]` in m/s, finite. Default at rest.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub velocity_m_s: Option<[f64; 2]>,
    /// Its mass in kilograms, in (0, 10³⁰]. Default 1.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mass_kg: Option<f64>,
    /// Its radius in metres, > 0 and less than half the box's shorter side. Default 0.25.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub radius_m: Option<f64>,
    /// Its colour `[r, g, b]`, sRGB bytes 0–255. Default: a hue spread over the listed discs.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub color_rgb: Option<[u8; 3]>,
    /// A label the viewer shows beside it. Default none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub label: Option<String>,
}

/// `[[random]]`: a group of discs drawn by one of the built-in random scenes' generators,
/// with those scenes' options. A group fills the whole box unless it names a region, so with
/// `collide = true` two groups (or a group and a listed disc) may overlap, which is an error.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RandomTable {
    /// The generator: `scatter` (the `discs`, `gas` and `collisions` scenes), `lanes`
    /// (`drag`) or `orbits` (`orbit`). Default `scatter`.
    #[serde(default)]
    pub layout: RandomLayout,
    /// Number of discs, in [1, 10⁷]. Required.
    pub n: u64,
    /// Seed of the group's random draws, in [0, 2⁶³ − 1]. Default 1 plus the group's index.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seed: Option<u64>,
    /// Largest radius R in metres: radii are uniform in [R/2, R]. Default 0.25.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub radius_m: Option<f64>,
    /// Mass of a disc of radius R in kilograms. Default 1.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mass_kg: Option<f64>,
    /// Largest initial speed in m/s (`scatter`; `lanes` and `orbits` ignore it). Default 0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub speed_m_s: Option<f64>,
    /// Fraction of the box (or of the region) the group covers, in (0, 0.45]; sets R from `n`
    /// and overrides `radius_m`. Default: unset.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub area_fraction: Option<f64>,
    /// `[x0, y0, x1, y1]` in metres: the part of the box the group fills, with
    /// 0 ≤ x0 < x1 ≤ W and 0 ≤ y0 < y1 ≤ H (`scatter` only), so that groups can share a box
    /// without overlapping. Default: the whole box.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub region_m: Option<[f64; 4]>,
    /// One colour `[r, g, b]` (sRGB bytes) for every disc of the group. Default: a random hue
    /// per disc, as in the built-in scenes.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub color_rgb: Option<[u8; 3]>,
}

/// The generators a `[[random]]` group may name: the random ones of [`Layout`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum RandomLayout {
    /// [`Layout::Scatter`].
    #[default]
    Scatter,
    /// [`Layout::Lanes`].
    Lanes,
    /// [`Layout::Orbits`].
    Orbits,
}

impl RandomLayout {
    /// The layout it names.
    #[must_use]
    pub fn layout(self) -> Layout {
        match self {
            RandomLayout::Scatter => Layout::Scatter,
            RandomLayout::Lanes => Layout::Lanes,
            RandomLayout::Orbits => Layout::Orbits,
        }
    }
}

/// Command-line values for the options of a `[[random]]` group (`--n`, `--seed`, `--radius`,
/// `--mass`, `--speed`, `--area-fraction`): when given, each replaces that option in every
/// group (group k then draws from seed `--seed` + k).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct GroupFlags {
    /// `--n`.
    pub n: Option<u64>,
    /// `--seed`.
    pub seed: Option<u64>,
    /// `--radius`.
    pub radius_m: Option<f64>,
    /// `--mass`.
    pub mass_kg: Option<f64>,
    /// `--speed`.
    pub speed_m_s: Option<f64>,
    /// `--area-fraction`.
    pub area_fraction: Option<f64>,
}

impl GroupFlags {
    /// Group `k` (`g`) with the given flags in place of its options: the one rule that both
    /// building a file scene and printing it with the flags follow. `--seed` gives group k the
    /// seed + k; `--radius` without `--area-fraction` drops the group's area fraction.
    fn applied(&self, k: usize, g: &RandomTable) -> RandomTable {
        let mut g = g.clone();
        set(&mut g.n, self.n.as_ref());
        if let Some(seed) = self.seed {
            g.seed = Some(seed.wrapping_add(k as u64));
        }
        if self.radius_m.is_some() {
            g.radius_m = self.radius_m;
            g.area_fraction = None;
        }
        if self.area_fraction.is_some() {
            g.area_fraction = self.area_fraction;
        }
        if self.mass_kg.is_some() {
            g.mass_kg = self.mass_kg;
        }
        if self.speed_m_s.is_some() {
            g.speed_m_s = self.speed_m_s;
        }
        g
    }

    /// The first flag given, for the error when the file has no group to apply it to.
    fn first_given(&self) -> Option<&'static str> {
        [
            (self.n.is_some(), "--n"),
            (self.seed.is_some(), "--seed"),
            (self.radius_m.is_some(), "--radius"),
            (self.mass_kg.is_some(), "--mass"),
            (self.speed_m_s.is_some(), "--speed"),
            (self.area_fraction.is_some(), "--area-fraction"),
        ]
        .into_iter()
        .find_map(|(given, flag)| given.then_some(flag))
    }
}

/// Where the scene-level parameters live in a file: each [`SceneParams`] flag and its key.
const SCENE_KEYS: &[(&str, &str)] = &[
    ("--integrator", "run.integrator"),
    ("--tolerance", "run.tolerance"),
    ("--dt", "run.dt_s"),
    ("--duration", "run.duration_s"),
    ("--log-every", "run.log_every"),
    ("--walls", "box.walls"),
    ("--width", "box.width_m"),
    ("--height", "box.height_m"),
    ("--restitution", "box.restitution"),
    ("--gravity", "forces.gravity_m_s2"),
    ("--viscosity", "forces.viscosities_pa_s"),
    ("--central-strength", "forces.central_strength_m3_s2"),
    ("--softening", "forces.softening_m"),
];

/// Where a group's options live in its `[[random]]` table: each flag and its key.
const GROUP_KEYS: &[(&str, &str)] = &[
    ("--n", "n"),
    ("--seed", "seed"),
    ("--radius", "radius_m"),
    ("--mass", "mass_kg"),
    ("--speed", "speed_m_s"),
    ("--area-fraction", "area_fraction"),
];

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
        let line = key_offset(&self.text, key).map_or(1, |offset| line_of(&self.text, offset));
        InputError::at(format!("{}:{line}: {key}", self.file), message)
    }

    /// The scene the file builds with no flags, named `default_name` unless it names itself.
    ///
    /// # Errors
    /// As [`Source::parse`], [`SceneFile::params`] and [`SceneFile::build`].
    pub fn scene(&self, default_name: &str) -> Result<Scene, InputError> {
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
            let line = line_of(&self.text, offset);
            let message = e.message().trim().replace('\n', "; ");
            let place = match key_at(&self.text, offset) {
                Some(key) => format!("{}:{line}: {key}", self.file),
                None => format!("{}:{line}", self.file),
            };
            InputError::at(place, message)
        })
    }
}

/// The 1-based line of byte `offset`.
fn line_of(text: &str, offset: usize) -> usize {
    text.as_bytes()[..offset.min(text.len())]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
        + 1
}

/// One step of a key path: a field, or an index into an array of tables.
fn segments(key: &str) -> Vec<(&str, Option<usize>)> {
    key.split('.')
        .map(|part| match part.split_once('[') {
            Some((name, rest)) => (name, rest.trim_end_matches(']').parse().ok()),
            None => (part, None),
        })
        .collect()
}

/// The byte offset of `key` in the document: of the key itself, or of the deepest part of
/// its path that the document has.
fn key_offset(text: &str, key: &str) -> Option<usize> {
    let doc = toml::de::DeTable::parse(text).ok()?;
    let mut table = doc.get_ref();
    let mut found = None;
    for (name, index) in segments(key) {
        let Some((k, v)) = table.iter().find(|(k, _)| k.get_ref() == name) else {
            break;
        };
        found = Some(k.span().start);
        let mut value = v;
        if let (Some(i), toml::de::DeValue::Array(items)) = (index, v.get_ref()) {
            let Some(item) = items.get(i) else { break };
            found = Some(item.span().start);
            value = item;
        }
        match value.get_ref() {
            toml::de::DeValue::Table(t) => table = t,
            _ => break,
        }
    }
    found
}

/// The key path (`run.dt_s`, `disc[1].radius_m`) whose key or value holds byte `offset`:
/// the deepest one, searching every table (a table's own span may cover only its header).
fn key_at(text: &str, offset: usize) -> Option<String> {
    fn holds(span: std::ops::Range<usize>, offset: usize) -> bool {
        span.contains(&offset) || span.start == offset
    }
    fn walk(table: &toml::de::DeTable<'_>, offset: usize, prefix: &str) -> Option<String> {
        for (k, v) in table {
            let path = if prefix.is_empty() {
                k.get_ref().to_string()
            } else {
                format!("{prefix}.{}", k.get_ref())
            };
            let inner = match v.get_ref() {
                toml::de::DeValue::Table(t) => walk(t, offset, &path),
                toml::de::DeValue::Array(items) => {
                    items
                        .iter()
                        .enumerate()
                        .find_map(|(i, item)| match item.get_ref() {
                            toml::de::DeValue::Table(t) => {
                                let indexed = format!("{path}[{i}]");
                                walk(t, offset, &indexed)
                                    .or_else(|| holds(item.span(), offset).then_some(indexed))
                            }
                            _ => None,
                        })
                }
                _ => None,
            };
            if inner.is_some() {
                return inner;
            }
            if holds(k.span(), offset) || holds(v.span(), offset) {
                return Some(path);
            }
        }
        None
    }
    let doc = toml::de::DeTable::parse(text).ok()?;
    walk(doc.get_ref(), offset, "")
}

fn set<T: Clone>(field: &mut T, value: Option<&T>) {
    if let Some(v) = value {
        field.clone_from(v);
    }
}

impl SceneFile {
    /// The scene-level parameters the file sets, over [`SceneParams::default`]. The disc
    /// options (`n_discs`, `seed`, `radius_m`, …) are left at their defaults: the discs come
    /// from [`SceneFile::build`].
    ///
    /// # Errors
    /// An unknown integrator name, `tolerance` for an integrator without one, or both
    /// `duration_s` and `steps`.
    pub fn params(&self, source: &Source) -> Result<SceneParams, InputError> {
        let mut p = SceneParams::default();
        let run = &self.run;
        if let Some(name) = &run.integrator {
            p.integrator = name
                .parse::<Integrator>()
                .map_err(|e| source.error_at("run.integrator", e))?;
        }
        if let Some(tolerance) = run.tolerance {
            if p.integrator.tolerance().is_none() {
                return Err(source.error_at(
                    "run.tolerance",
                    format!(
                        "applies only to integrator dopri5 or ias15, not {}",
                        p.integrator
                    ),
                ));
            }
            p.integrator = p.integrator.with_tolerance(tolerance);
        }
        set(&mut p.dt_s, run.dt_s.as_ref());
        set(&mut p.duration_s, run.duration_s.as_ref());
        if let Some(steps) = run.steps {
            if run.duration_s.is_some() {
                return Err(
                    source.error_at("run.steps", "give either steps or duration_s, not both")
                );
            }
            if !(1..=super::MAX_STEPS).contains(&steps) {
                return Err(source.error_at(
                    "run.steps",
                    format!(
                        "must be a whole number in [1, {}], got {steps}",
                        super::MAX_STEPS
                    ),
                ));
            }
            p.duration_s = steps as f64 * p.dt_s;
        }
        if run.log_every.is_some() {
            p.log_every = run.log_every;
        }
        set(&mut p.allow_blowup, run.allow_blowup.as_ref());
        let b = &self.box_;
        set(&mut p.width_m, b.width_m.as_ref());
        set(&mut p.height_m, b.height_m.as_ref());
        set(&mut p.walls, b.walls.as_ref());
        set(&mut p.restitution, b.restitution.as_ref());
        set(&mut p.collide, b.collide.as_ref());
        let f = &self.forces;
        set(&mut p.gravity_m_s2, f.gravity_m_s2.as_ref());
        set(&mut p.viscosities_pa_s, f.viscosities_pa_s.as_ref());
        set(
            &mut p.central_strength_m3_s2,
            f.central_strength_m3_s2.as_ref(),
        );
        set(&mut p.softening_m, f.softening_m.as_ref());
        Ok(p)
    }

    /// Build the scene from `params` (the file's [`SceneFile::params`], with the command
    /// line's flags applied) and its discs, with `flags` replacing the groups' options.
    /// `given(flag)` tells whether a flag came from the command line: an error in a value the
    /// flag set names the flag, any other names the file's line.
    ///
    /// # Errors
    /// The first value out of range, a disc outside the box, discs that overlap with
    /// collisions on, or group flags with no `[[random]]` group to apply to.
    pub fn build(
        &self,
        source: &Source,
        default_name: &str,
        params: SceneParams,
        flags: &GroupFlags,
        given: impl Fn(&str) -> bool,
    ) -> Result<Scene, InputError> {
        let scene_error = |e: InputError| -> InputError {
            match SCENE_KEYS.iter().find(|(flag, _)| *flag == e.flag) {
                Some((flag, key)) if !given(flag) => {
                    let key = if *key == "run.duration_s" && self.run.steps.is_some() {
                        "run.steps"
                    } else {
                        key
                    };
                    source.error_at(key, e.message)
                }
                _ => e,
            }
        };
        // The scene-level values alone, with a disc that surely fits.
        let mut neutral = params.clone();
        neutral.n_discs = 1;
        neutral.area_fraction = None;
        neutral.mass_kg = 1.0;
        neutral.speed_m_s = 0.0;
        if neutral.width_m.is_finite() && neutral.height_m.is_finite() {
            neutral.radius_m = 0.25 * neutral.width_m.min(neutral.height_m).abs();
        }
        neutral.check().map_err(scene_error)?;

        if self.disc.is_empty() && self.random.is_empty() {
            return Err(source.error_at(
                "disc",
                "the file lists no discs; add a [[disc]] entry or a [[random]] group",
            ));
        }
        if self.random.is_empty() {
            if let Some(flag) = flags.first_given() {
                return Err(InputError::new(
                    flag,
                    format!(
                        "applies to the [[random]] groups of a scene file, and {} has none; edit its [[disc]] entries instead",
                        source.file
                    ),
                ));
            }
        }
        let groups = self.group_params(source, &params, flags, &given)?;
        self.check_listed_discs(source, &params)?;
        let listed = self.listed_discs();
        let total: usize = self.disc.len() + groups.iter().map(|g| g.n_discs).sum::<usize>();
        if !(1..=super::MAX_DISCS).contains(&total) {
            // The whole scene's count is checked as `--n` below, which this file may not use.
            let key = if groups.is_empty() { "disc" } else { "random" };
            return Err(source.error_at(
                key,
                format!(
                    "the scene holds {total} discs in all ({} [[disc]] entries and {} in [[random]] groups); it may hold 1 to {}",
                    self.disc.len(),
                    total - self.disc.len(),
                    super::MAX_DISCS
                ),
            ));
        }
        let mut whole = params;
        whole.n_discs = total;
        whole.radius_m = self
            .disc
            .iter()
            .map(|d| d.radius_m.unwrap_or(DEFAULT_RADIUS_M))
            .chain(groups.iter().map(|g| g.radius_m))
            .fold(0.0, f64::max);
        whole.area_fraction = None;
        let whole = whole.check().map_err(scene_error)?;
        let runs = build_runs(&whole, |_, lane| {
            let mut discs = listed.clone();
            let mut origin: Vec<Origin> = (0..discs.len()).map(Origin::Listed).collect();
            for (k, g) in groups.iter().enumerate() {
                let mut part = g.layout.discs(g, lane).map_err(|e| {
                    let key = GROUP_KEYS
                        .iter()
                        .find(|(flag, _)| *flag == e.flag)
                        .map_or("layout", |(_, key)| key);
                    source.error_at(&format!("random[{k}].{key}"), e.message)
                })?;
                if g.origin_m != DVec2::ZERO {
                    for p in &mut part.pos_m {
                        *p += g.origin_m;
                    }
                }
                if let Some(color) = g.color_rgb {
                    part.color_rgb.fill(color);
                }
                append(&mut discs, &part);
                origin.extend((0..part.len()).map(|i| Origin::Group(k, i)));
            }
            if whole.collide {
                if let Some((a, b, gap_m)) = first_overlap(&discs) {
                    return Err(source.error_at(
                        &origin[b].key(),
                        format!(
                            "{}overlaps {} by {:.3e} m; with collide = true the discs must start apart: move them, or use smaller radii or fewer random discs",
                            match origin[b] {
                                Origin::Listed(_) => String::new(),
                                Origin::Group(_, i) => format!("its disc {i} "),
                            },
                            origin[a].name(),
                            -gap_m
                        ),
                    ));
                }
            }
            Ok(discs)
        })?;
        let phase = self.phase.unwrap_or(
            if whole.central_strength_m3_s2 > 0.0 && whole.gravity_m_s2 == 0.0 {
                Phase::Radial
            } else {
                Phase::Vertical
            },
        );
        Ok(Scene {
            name: self.name.clone().unwrap_or_else(|| default_name.to_owned()),
            phase,
            params: whole,
            runs,
            tiled: false,
        })
    }

    /// Each `[[random]]` group's full parameters: the scene's, with the group's options and
    /// then the flags, checked.
    fn group_params(
        &self,
        source: &Source,
        params: &SceneParams,
        flags: &GroupFlags,
        given: &impl Fn(&str) -> bool,
    ) -> Result<Vec<GroupParams>, InputError> {
        self.random
            .iter()
            .enumerate()
            .map(|(k, g)| {
                let g = &flags.applied(k, g);
                let mut p = params.clone();
                p.n_discs = usize::try_from(g.n).unwrap_or(usize::MAX);
                p.seed = g.seed.unwrap_or(1 + k as u64);
                p.radius_m = g.radius_m.unwrap_or(DEFAULT_RADIUS_M);
                p.mass_kg = g.mass_kg.unwrap_or(1.0);
                p.speed_m_s = g.speed_m_s.unwrap_or(0.0);
                p.area_fraction = g.area_fraction;
                let origin_m = match g.region_m {
                    None => DVec2::ZERO,
                    Some(region) => {
                        let at = |message: String| {
                            source.error_at(&format!("random[{k}].region_m"), message)
                        };
                        if g.layout != RandomLayout::Scatter {
                            return Err(at(
                                "applies to layout = \"scatter\" only (orbits and lanes are placed by the box)"
                                    .to_owned(),
                            ));
                        }
                        let [x0, y0, x1, y1] = region;
                        let within = |lo: f64, hi: f64, side: f64| {
                            lo.is_finite() && hi.is_finite() && 0.0 <= lo && lo < hi && hi <= side
                        };
                        if !(within(x0, x1, p.width_m) && within(y0, y1, p.height_m)) {
                            return Err(at(format!(
                                "must be [x0, y0, x1, y1] with 0 ≤ x0 < x1 ≤ {} m and 0 ≤ y0 < y1 ≤ {} m (the box), got {region:?}",
                                p.width_m, p.height_m
                            )));
                        }
                        // The group's own box: the region, placed at its corner afterwards.
                        p.width_m = x1 - x0;
                        p.height_m = y1 - y0;
                        DVec2::new(x0, y0)
                    }
                };
                let checked = p.check().map_err(|e| {
                    match GROUP_KEYS.iter().find(|(flag, _)| *flag == e.flag) {
                        Some((flag, key)) if !given(flag) => {
                            source.error_at(&format!("random[{k}].{key}"), e.message)
                        }
                        _ => e,
                    }
                })?;
                Ok(GroupParams {
                    layout: g.layout.layout(),
                    params: checked,
                    origin_m,
                    color_rgb: g.color_rgb,
                })
            })
            .collect()
    }

    /// Each listed disc inside the box, with a finite velocity, mass and radius in range.
    fn check_listed_discs(&self, source: &Source, p: &SceneParams) -> Result<(), InputError> {
        let max_radius_m = 0.5 * p.width_m.min(p.height_m);
        for (k, d) in self.disc.iter().enumerate() {
            let at = |field: &str, message: String| {
                source.error_at(&format!("disc[{k}].{field}"), message)
            };
            let r = d.radius_m.unwrap_or(DEFAULT_RADIUS_M);
            if !(r.is_finite() && r > 0.0 && r < max_radius_m) {
                return Err(at(
                    "radius_m",
                    format!("must be in (0, {max_radius_m}) m so the disc fits in the {} × {} m box, got {r}", p.width_m, p.height_m),
                ));
            }
            let m = d.mass_kg.unwrap_or(1.0);
            if !(m.is_finite() && m > 0.0 && m <= 1.0e30) {
                return Err(at(
                    "mass_kg",
                    format!("must be a finite number in (0, 1e30] kg, got {m}"),
                ));
            }
            let [x, y] = d.position_m;
            let inside = |c: f64, side: f64| c.is_finite() && c >= r && c <= side - r;
            if !(inside(x, p.width_m) && inside(y, p.height_m)) {
                return Err(at(
                    "position_m",
                    format!(
                        "must keep the disc of radius {r} m inside the {} × {} m box: x in [{r}, {}] m and y in [{r}, {}] m, got [{x}, {y}]",
                        p.width_m,
                        p.height_m,
                        p.width_m - r,
                        p.height_m - r
                    ),
                ));
            }
            let [vx, vy] = d.velocity_m_s.unwrap_or([0.0, 0.0]);
            if !(vx.is_finite() && vy.is_finite() && vx.abs() <= 1.0e30 && vy.abs() <= 1.0e30) {
                return Err(at(
                    "velocity_m_s",
                    format!(
                        "must be finite, each component in [-1e30, 1e30] m/s, got [{vx}, {vy}]"
                    ),
                ));
            }
        }
        Ok(())
    }

    /// The listed discs, in order, with their labels.
    fn listed_discs(&self) -> Discs {
        let mut discs = Discs::default();
        let n = self.disc.len();
        for (k, d) in self.disc.iter().enumerate() {
            let color = d
                .color_rgb
                .unwrap_or_else(|| random::hsv_to_rgb(k as f64 / n as f64, 0.75, 0.95));
            discs.push(
                DVec2::from(d.position_m),
                DVec2::from(d.velocity_m_s.unwrap_or([0.0, 0.0])),
                Body {
                    mass_kg: d.mass_kg.unwrap_or(1.0),
                    radius_m: d.radius_m.unwrap_or(DEFAULT_RADIUS_M),
                },
                color,
            );
        }
        if self.disc.iter().any(|d| d.label.is_some()) {
            discs.label_by_id = self
                .disc
                .iter()
                .map(|d| d.label.clone().unwrap_or_default())
                .collect();
        }
        discs
    }

    /// The file that reproduces built-in scene `entry` with parameters `params` (its defaults
    /// with the command line's flags applied, unchecked) bit for bit: the one-disc scenes as
    /// a `[[disc]]`, the random ones as a `[[random]]` group.
    ///
    /// # Errors
    /// The parameters' own errors, as [`SceneEntry::build`] gives them.
    pub fn of_builtin(entry: &SceneEntry, params: &SceneParams) -> Result<SceneFile, InputError> {
        let scene = entry.build(params.clone())?;
        let p = params;
        let mut file = SceneFile {
            name: Some(entry.name.to_owned()),
            phase: Some(entry.phase),
            ..SceneFile::default()
        };
        file.set_tables(p);
        match entry.layout {
            Layout::Ball | Layout::Bounce => {
                let d = &scene.runs[0].world.discs;
                file.disc = (0..d.len())
                    .map(|i| DiscTable {
                        position_m: d.pos_m[i].to_array(),
                        velocity_m_s: Some(d.vel_m_s[i].to_array()),
                        mass_kg: Some(d.mass_kg[i]),
                        radius_m: Some(d.radius_m[i]),
                        color_rgb: Some(d.color_rgb[i]),
                        label: None,
                    })
                    .collect();
            }
            layout => {
                let layout = match layout {
                    Layout::Lanes => RandomLayout::Lanes,
                    Layout::Orbits => RandomLayout::Orbits,
                    _ => RandomLayout::Scatter,
                };
                file.random = vec![RandomTable {
                    layout,
                    n: p.n_discs as u64,
                    seed: Some(p.seed),
                    radius_m: p.area_fraction.is_none().then_some(p.radius_m),
                    mass_kg: Some(p.mass_kg),
                    speed_m_s: Some(p.speed_m_s),
                    area_fraction: p.area_fraction,
                    region_m: None,
                    color_rgb: None,
                }];
            }
        }
        Ok(file)
    }

    /// Its `[run]`, `[box]` and `[forces]` tables set to every value of `p`.
    fn set_tables(&mut self, p: &SceneParams) {
        self.run = RunTable {
            integrator: Some(p.integrator.name().to_owned()),
            tolerance: p.integrator.tolerance(),
            dt_s: Some(p.dt_s),
            duration_s: Some(p.duration_s),
            steps: None,
            log_every: p.log_every,
            allow_blowup: Some(p.allow_blowup),
        };
        self.box_ = BoxTable {
            width_m: Some(p.width_m),
            height_m: Some(p.height_m),
            walls: Some(p.walls),
            restitution: Some(p.restitution),
            collide: Some(p.collide),
        };
        self.forces = ForcesTable {
            gravity_m_s2: Some(p.gravity_m_s2),
            viscosities_pa_s: Some(p.viscosities_pa_s.clone()),
            central_strength_m3_s2: Some(p.central_strength_m3_s2),
            softening_m: Some(p.softening_m),
        };
    }

    /// This file with the command line applied: `params` (the file's [`SceneFile::params`]
    /// with the flags applied) in its tables, and `flags` in its groups, so that it builds
    /// the scene `discs run` with those flags builds.
    #[must_use]
    pub fn with_flags(&self, params: &SceneParams, flags: &GroupFlags) -> SceneFile {
        let mut file = self.clone();
        file.set_tables(params);
        file.random = (self.random.iter().enumerate())
            .map(|(k, g)| flags.applied(k, g))
            .collect();
        file
    }

    /// The file as TOML, with a header saying where it came from and how to run it.
    ///
    /// # Errors
    /// A seed above 2⁶³ − 1, which TOML's integers cannot hold.
    pub fn to_toml(&self, origin: &str) -> Result<String, InputError> {
        if self
            .random
            .iter()
            .any(|g| g.seed.is_some_and(|s| s > i64::MAX as u64))
        {
            return Err(InputError::new(
                "--seed",
                format!(
                    "a scene file holds seeds up to {} (TOML integers are signed 64-bit)",
                    i64::MAX
                ),
            ));
        }
        let body = toml::to_string(self).map_err(|e| {
            InputError::new("--print-scene", format!("cannot write the scene: {e}"))
        })?;
        let mut out = String::new();
        let _ = writeln!(out, "# A discs scene file, written by `{origin}`.");
        let _ = writeln!(
            out,
            "# Run it with `discs run FILE.toml`; every field is described in the README's \"Scene files\"."
        );
        out.push('\n');
        out.push_str(&body);
        Ok(out)
    }
}

/// A listed disc's radius when the file gives none, in metres.
pub const DEFAULT_RADIUS_M: f64 = 0.25;

/// A group's generator and its checked parameters.
struct GroupParams {
    layout: Layout,
    params: CheckedParams,
    /// Where its region's corner sits in the box (zero without a region).
    origin_m: DVec2,
    /// The group's one colour, if it sets one.
    color_rgb: Option<[u8; 3]>,
}

impl std::ops::Deref for GroupParams {
    type Target = SceneParams;
    fn deref(&self) -> &SceneParams {
        &self.params
    }
}

/// Where a disc of a file scene came from, for the overlap error.
#[derive(Clone, Copy)]
enum Origin {
    Listed(usize),
    Group(usize, usize),
}

impl Origin {
    fn key(self) -> String {
        match self {
            Origin::Listed(k) => format!("disc[{k}]"),
            Origin::Group(k, _) => format!("random[{k}]"),
        }
    }
    fn name(self) -> String {
        match self {
            Origin::Listed(k) => format!("disc[{k}]"),
            Origin::Group(k, i) => format!("disc {i} of random[{k}]"),
        }
    }
}

/// Append `part`'s discs to `discs`, renumbering their identities.
fn append(discs: &mut Discs, part: &Discs) {
    for i in 0..part.len() {
        discs.push(
            part.pos_m[i],
            part.vel_m_s[i],
            part.body(i),
            part.color_rgb[i],
        );
    }
    if !discs.label_by_id.is_empty() {
        discs.label_by_id.resize(discs.len(), String::new());
    }
}

/// The first pair of overlapping discs (a < b in storage order) and their gap, which is
/// negative: a sweep over x, O(n log n) plus the pairs whose x-extents overlap. Touching
/// discs (gap 0, a Newton's cradle) do not overlap.
fn first_overlap(d: &Discs) -> Option<(usize, usize, f64)> {
    let mut order: Vec<usize> = (0..d.len()).collect();
    order.sort_by(|&a, &b| {
        (d.pos_m[a].x - d.radius_m[a]).total_cmp(&(d.pos_m[b].x - d.radius_m[b]))
    });
    let mut worst: Option<(usize, usize, f64)> = None;
    for (k, &a) in order.iter().enumerate() {
        let right_m = d.pos_m[a].x + d.radius_m[a];
        for &b in &order[k + 1..] {
            if d.pos_m[b].x - d.radius_m[b] >= right_m {
                break;
            }
            let gap_m = d.pos_m[a].distance(d.pos_m[b]) - d.radius_m[a] - d.radius_m[b];
            if gap_m < 0.0 && worst.is_none_or(|(x, y, _)| (a.min(b), a.max(b)) < (x, y)) {
                worst = Some((a.min(b), a.max(b), gap_m));
            }
        }
    }
    worst
}
