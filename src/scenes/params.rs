//! The parameters every scene is built from, with their meanings, units and checks.

use crate::error::InputError;
use crate::integrators::Integrator;
use crate::walls::WallModel;

/// Largest number of steps one run may take.
pub const MAX_STEPS: u64 = 10_000_000_000;
/// Largest number of discs.
pub const MAX_DISCS: usize = 10_000_000;
/// Largest box side in metres.
pub const MAX_BOX_SIDE_M: f64 = 1.0e6;
/// The densest `--area-fraction` the jittered-lattice placement can reach with radii in
/// [R/2, R]: π/4 · 7/12 ≈ 0.458.
pub const MAX_AREA_FRACTION: f64 = 0.45;
/// Most entries in a `--viscosity` list.
pub const MAX_VISCOSITIES: usize = 16;
/// Above this many discs no velocity arrows are recorded: they would hide the discs and double
/// the recording.
pub const MAX_ARROW_DISCS: usize = 10_000;
/// Bytes of `.rrd` per disc per recorded frame, measured on `gas`: 17 with velocity arrows
/// (N = 1000), 8.2 without (N = 20,000).
pub const BYTES_PER_DISC_FRAME: [f64; 2] = [17.0, 8.2];
/// Estimated bytes of `.rrd` per disc per frame of a run of `n_discs` discs: with velocity
/// arrows up to [`MAX_ARROW_DISCS`], without above.
#[must_use]
pub fn bytes_per_disc_frame(n_discs: usize) -> f64 {
    BYTES_PER_DISC_FRAME[usize::from(n_discs > MAX_ARROW_DISCS)]
}

/// Frames kept in a recording's phase-space trail (`phase/<run>`): older points are dropped,
/// so a frame logs at most this many (at the default 10 ms per frame, the last 4 s).
pub const PHASE_TRAIL_POINTS: usize = 400;

/// Bytes of `.rrd` one frame's phase-space trail takes per run, at most: two f32 per point.
pub const PHASE_TRAIL_BYTES: f64 = PHASE_TRAIL_POINTS as f64 * 8.0;

/// The default log interval grows so that a recording stays below about this many bytes
/// (`gas --n 100000` then writes about 250 MB instead of 800 MB). `--log-every` overrides it.
pub const DEFAULT_RECORDING_BYTES: f64 = 2.5e8;

/// Scene parameters. Each scene has its own defaults ([`crate::scenes::SceneEntry::defaults`]);
/// the CLI overrides them flag by flag, then [`SceneParams::validate`] checks every value.
#[derive(Clone, Debug, PartialEq)]
pub struct SceneParams {
    /// Integration method. Default: `euler` for `ball` (the lecture's loop), `rk4` for `drag`,
    /// `verlet` elsewhere. [`Integrator::Dopri5`] carries its `--tolerance` (default 1e-9,
    /// allowed [1e-15, 1]).
    pub integrator: Integrator,
    /// Time step in seconds, finite and > 0. Default 0.01 s for `ball`, 0.001 s elsewhere.
    pub dt_s: f64,
    /// Simulated time in seconds, finite and > 0; the run takes ⌈duration/dt⌉ steps.
    /// Default 10 s (20 s for `bounce`, `discs` and `orbit`).
    pub duration_s: f64,
    /// Number of discs, ≥ 1 (per viscosity in `drag`). Default 1 for `ball` and `bounce`
    /// (which allow only 1), 100 for `discs`, 3 for `drag`, 20 for `orbit`.
    pub n_discs: usize,
    /// Seed of the random initial conditions (PCG-64). Default 1.
    pub seed: u64,
    /// Stokes-drag viscosities μ in Pa·s, each finite and ≥ 0. One run per entry, all in one
    /// recording; an empty list means no drag and a single run. Default `[1, 3, 10]` for
    /// `drag`, empty elsewhere.
    pub viscosities_pa_s: Vec<f64>,
    /// Gravity g in m/s² pointing down, finite and ≥ 0 (0 means no gravity).
    /// Default 9.81 for `ball` and `drag`, 0 elsewhere.
    pub gravity_m_s2: f64,
    /// Wall restitution e in [0, 1]. Default 1.
    pub restitution: f64,
    /// Box width W in metres, in (0, 10⁶]. Default 10.
    pub width_m: f64,
    /// Box height H in metres, in (0, 10⁶]. Default 10.
    pub height_m: f64,
    /// Disc radius R in metres, > 0 with 2R < min(W, H). Random scenes draw radii uniformly
    /// from [R/2, R]. Default 0.25 m (0.2 m for `discs` and `orbit`, 0.1 m for `drag`).
    pub radius_m: f64,
    /// Disc mass in kilograms, finite and > 0. Random scenes give a disc of radius r the mass
    /// mass·(r/R)²·u with u uniform in [0.5, 1.5]. Default 1 kg.
    pub mass_kg: f64,
    /// Initial speed in m/s, finite and ≥ 0: `bounce` launches at this speed, random scenes
    /// draw speeds uniformly from [0, speed], `ball` throws downward at it. Default 0 for
    /// `ball`, `drag` and `orbit`, 4 for `bounce`, 2 for `discs`.
    pub speed_m_s: f64,
    /// Central-pull strength k in m³/s², finite and ≥ 0 (0 means no central pull). Default 50
    /// for `orbit`, 0 elsewhere.
    pub central_strength_m3_s2: f64,
    /// Softening length ε of the central pull in metres, finite and > 0. Default 0.25 m, which
    /// keeps the closest approaches of the `orbit` scene resolved at dt = 0.001 s.
    pub softening_m: f64,
    /// How wall bounces are handled: located exactly in time (default) or the lecture's flip
    /// at the end of the step.
    pub walls: WallModel,
    /// Whether discs collide with each other (restitution [`SceneParams::restitution`]).
    /// Default true for `gas` and `collisions`, false elsewhere; `--collide` turns it on.
    pub collide: bool,
    /// When set, random scenes choose the largest radius R so that the discs cover this
    /// fraction of the box (radii uniform in [R/2, R], so `E[r²] = 7R²/12`), overriding
    /// `radius_m`; in (0, 0.45], the densest a jittered lattice can place. Default 0.15 for
    /// `gas` and 0.25 for `collisions`, unset elsewhere.
    pub area_fraction: Option<f64>,
    /// Record a runaway instead of stopping at it (`--allow-blowup`). Default false.
    pub allow_blowup: bool,
    /// Log one frame in this many steps, ≥ 1. `None` (the default) logs one frame per 10 ms of
    /// simulated time: max(1, round(0.01 s / dt)).
    pub log_every: Option<u64>,
}

impl Default for SceneParams {
    fn default() -> Self {
        SceneParams {
            integrator: Integrator::Verlet,
            dt_s: 1.0e-3,
            duration_s: 10.0,
            n_discs: 1,
            seed: 1,
            viscosities_pa_s: Vec::new(),
            gravity_m_s2: 0.0,
            restitution: 1.0,
            width_m: 10.0,
            height_m: 10.0,
            radius_m: 0.25,
            mass_kg: 1.0,
            speed_m_s: 0.0,
            central_strength_m3_s2: 0.0,
            softening_m: 0.25,
            walls: WallModel::Exact,
            collide: false,
            area_fraction: None,
            allow_blowup: false,
            log_every: None,
        }
    }
}

/// Check that `value` is finite and in the range from `lo` (excluded when `lo_open`) to `hi`;
/// `hi = f64::MAX` means no upper bound.
fn finite_in(
    flag: &'static str,
    value: f64,
    lo: f64,
    hi: f64,
    lo_open: bool,
    unit: &str,
) -> Result<(), InputError> {
    let above_lo = if lo_open { value > lo } else { value >= lo };
    if value.is_finite() && above_lo && value <= hi {
        return Ok(());
    }
    let range = match (hi == f64::MAX, lo_open) {
        (true, true) => format!("> {lo}{unit}"),
        (true, false) => format!("≥ {lo}{unit}"),
        (false, true) => format!("in ({lo}, {hi}]{unit}"),
        (false, false) => format!("in [{lo}, {hi}]{unit}"),
    };
    Err(InputError::new(
        flag,
        format!("must be a finite number {range}, got {value}"),
    ))
}

/// Scene parameters that passed [`SceneParams::check`]. Read-only: to change one, take the
/// parameters out with [`CheckedParams::into_inner`] and check them again.
#[derive(Clone, Debug, PartialEq)]
pub struct CheckedParams(SceneParams);

impl std::ops::Deref for CheckedParams {
    type Target = SceneParams;
    fn deref(&self) -> &SceneParams {
        &self.0
    }
}

impl CheckedParams {
    /// The plain parameters, to edit and [`SceneParams::check`] again.
    #[must_use]
    pub fn into_inner(self) -> SceneParams {
        self.0
    }
}

/// One parameter as the command line names it, and its value with its unit: one row of the
/// `--help` defaults footer and of a recording's `parameters` document.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Setting {
    /// The flag, such as `--dt`.
    pub flag: &'static str,
    /// The value as shown, such as `0.001 s`.
    pub value: String,
}

impl CheckedParams {
    /// Every parameter, with the radius that `--area-fraction` resolved to.
    #[must_use]
    pub fn settings(&self) -> Vec<Setting> {
        let radius = match self.area_fraction {
            Some(_) => format!("{} m (from --area-fraction)", self.radius_m),
            None => format!("{} m", self.radius_m),
        };
        self.0.settings_with(radius)
    }
}

impl SceneParams {
    /// Every parameter, in `--help` order. Unchecked, so a radius that `--area-fraction` will
    /// set is shown as such.
    #[must_use]
    pub fn settings(&self) -> Vec<Setting> {
        let radius = match self.area_fraction {
            Some(_) => "set by --area-fraction".to_owned(),
            None => format!("{} m", self.radius_m),
        };
        self.settings_with(radius)
    }

    fn settings_with(&self, radius: String) -> Vec<Setting> {
        let on_off = |b: bool| if b { "on" } else { "off" }.to_owned();
        let viscosities = if self.viscosities_pa_s.is_empty() {
            "none".to_owned()
        } else {
            let list: Vec<String> = self.viscosities_pa_s.iter().map(f64::to_string).collect();
            format!("{} Pa·s", list.join(","))
        };
        let mut rows = vec![("--integrator", self.integrator.name().to_owned())];
        if let Some(tolerance) = self.integrator.tolerance() {
            rows.push(("--tolerance", tolerance.to_string()));
        }
        rows.extend([
            ("--walls", self.walls.name().to_owned()),
            ("--dt", format!("{} s", self.dt_s)),
            (
                "--duration",
                format!("{} s ({} steps)", self.duration_s, self.steps()),
            ),
            ("--n", self.n_discs.to_string()),
            ("--seed", self.seed.to_string()),
            ("--viscosity", viscosities),
            ("--gravity", format!("{} m/s²", self.gravity_m_s2)),
            ("--restitution", self.restitution.to_string()),
            ("--collide", on_off(self.collide)),
            ("--width", format!("{} m", self.width_m)),
            ("--height", format!("{} m", self.height_m)),
            ("--radius", radius),
            (
                "--area-fraction",
                self.area_fraction
                    .map_or("off".to_owned(), |phi| phi.to_string()),
            ),
            ("--mass", format!("{} kg", self.mass_kg)),
            ("--speed", format!("{} m/s", self.speed_m_s)),
            (
                "--central-strength",
                format!("{} m³/s²", self.central_strength_m3_s2),
            ),
            ("--softening", format!("{} m", self.softening_m)),
            ("--log-every", format!("{} steps", self.log_every())),
            ("--allow-blowup", on_off(self.allow_blowup)),
        ]);
        rows.into_iter()
            .map(|(flag, value)| Setting { flag, value })
            .collect()
    }

    /// Check every value ([`SceneParams::validate`]) and resolve `--area-fraction` into the
    /// radius it implies, then check again.
    ///
    /// # Errors
    /// The first parameter out of range, named by its flag.
    pub fn check(mut self) -> Result<CheckedParams, InputError> {
        self.validate()?;
        if let Some(phi) = self.area_fraction {
            self.radius_m = self.radius_for_area_fraction(phi);
            self.validate()?;
        }
        Ok(CheckedParams(self))
    }

    /// The largest radius that makes `n_discs` discs cover `area_fraction` of the box.
    #[must_use]
    pub fn radius_for_area_fraction(&self, area_fraction: f64) -> f64 {
        let box_m2 = self.width_m * self.height_m;
        (area_fraction * box_m2 / (self.n_discs as f64 * std::f64::consts::PI * 7.0 / 12.0)).sqrt()
    }

    /// Number of steps, ⌈duration/dt⌉ (a duration that is a whole number of steps gives
    /// exactly that number, despite round-off).
    #[must_use]
    pub fn steps(&self) -> u64 {
        (self.duration_s / self.dt_s * (1.0 - 1e-12))
            .ceil()
            .max(0.0) as u64
    }

    /// The resolved `log_every`: as given, or one frame per 10 ms of simulated time, fewer
    /// when that would record more than [`DEFAULT_RECORDING_BYTES`].
    #[must_use]
    pub fn log_every(&self) -> u64 {
        self.log_every.unwrap_or_else(|| {
            let per_10_ms = ((0.01 / self.dt_s).round() as u64).max(1);
            let frame_bytes = self.frame_bytes();
            let max_frames = (DEFAULT_RECORDING_BYTES / frame_bytes).max(2.0);
            let by_size = (self.steps() as f64 / max_frames).ceil() as u64;
            per_10_ms.max(by_size)
        })
    }

    /// Runs in the scene: one per viscosity, or one.
    #[must_use]
    pub fn runs(&self) -> usize {
        self.viscosities_pa_s.len().max(1)
    }

    /// Estimated bytes of one recorded frame of every run ([`BYTES_PER_DISC_FRAME`], and
    /// [`PHASE_TRAIL_BYTES`] for each run's phase-space trail).
    #[must_use]
    pub fn frame_bytes(&self) -> f64 {
        (self.n_discs * self.runs()) as f64 * bytes_per_disc_frame(self.n_discs)
            + self.runs() as f64 * PHASE_TRAIL_BYTES
    }

    /// Check every value against its documented range. Scene-specific checks (do the discs
    /// fit?) happen when the scene is built.
    ///
    /// # Errors
    /// The first parameter out of range, named by its flag.
    pub fn validate(&self) -> Result<(), InputError> {
        self.validate_schedule()?;
        self.validate_counts()?;
        finite_in("--gravity", self.gravity_m_s2, 0.0, 1.0e9, false, " m/s²")?;
        finite_in("--restitution", self.restitution, 0.0, 1.0, false, "")?;
        self.validate_box_and_discs()?;
        self.validate_pull()?;
        if let Some(phi) = self.area_fraction {
            finite_in("--area-fraction", phi, 0.0, MAX_AREA_FRACTION, true, "")?;
        }
        if let Some(tolerance) = self.integrator.tolerance() {
            finite_in("--tolerance", tolerance, 1e-15, 1.0, false, "")?;
        }
        Ok(())
    }

    /// dt, the duration, the number of steps they give, and the log interval.
    fn validate_schedule(&self) -> Result<(), InputError> {
        finite_in("--dt", self.dt_s, 0.0, f64::MAX, true, " s")?;
        finite_in("--duration", self.duration_s, 0.0, f64::MAX, true, " s")?;
        if self.dt_s > self.duration_s {
            return Err(InputError::new(
                "--dt",
                format!(
                    "must not exceed the duration ({} s), got {} s",
                    self.duration_s, self.dt_s
                ),
            ));
        }
        let steps = self.duration_s / self.dt_s;
        if steps > MAX_STEPS as f64 {
            return Err(InputError::new(
                "--duration",
                format!(
                    "gives {steps:.3e} steps at dt = {} s; at most {MAX_STEPS} are allowed",
                    self.dt_s
                ),
            ));
        }
        if self.log_every == Some(0) {
            return Err(InputError::new("--log-every", "must be ≥ 1, got 0"));
        }
        Ok(())
    }

    /// The number of discs and of viscosities, and each viscosity.
    fn validate_counts(&self) -> Result<(), InputError> {
        if !(1..=MAX_DISCS).contains(&self.n_discs) {
            return Err(InputError::new(
                "--n",
                format!("must be in [1, {MAX_DISCS}], got {}", self.n_discs),
            ));
        }
        if self.viscosities_pa_s.len() > MAX_VISCOSITIES {
            return Err(InputError::new(
                "--viscosity",
                format!(
                    "takes at most {MAX_VISCOSITIES} values, got {}",
                    self.viscosities_pa_s.len()
                ),
            ));
        }
        for &mu in &self.viscosities_pa_s {
            finite_in("--viscosity", mu, 0.0, 1.0e9, false, " Pa·s")?;
        }
        Ok(())
    }

    /// The box, and a disc that fits in it.
    fn validate_box_and_discs(&self) -> Result<(), InputError> {
        finite_in("--width", self.width_m, 0.0, MAX_BOX_SIDE_M, true, " m")?;
        finite_in("--height", self.height_m, 0.0, MAX_BOX_SIDE_M, true, " m")?;
        let max_radius_m = 0.5 * self.width_m.min(self.height_m);
        if !(self.radius_m.is_finite() && self.radius_m > 0.0 && self.radius_m < max_radius_m) {
            return Err(InputError::new(
                "--radius",
                format!(
                    "must be in (0, {max_radius_m}) m so a disc fits in the {} × {} m box, got {}",
                    self.width_m, self.height_m, self.radius_m
                ),
            ));
        }
        finite_in("--mass", self.mass_kg, 0.0, 1.0e30, true, " kg")?;
        finite_in("--speed", self.speed_m_s, 0.0, 1.0e30, false, " m/s")
    }

    /// The central pull's strength and softening.
    fn validate_pull(&self) -> Result<(), InputError> {
        finite_in(
            "--central-strength",
            self.central_strength_m3_s2,
            0.0,
            1.0e30,
            false,
            " m³/s²",
        )?;
        finite_in(
            "--softening",
            self.softening_m,
            0.0,
            MAX_BOX_SIDE_M,
            true,
            " m",
        )
    }
}
