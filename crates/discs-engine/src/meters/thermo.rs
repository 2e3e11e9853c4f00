//! The gas as a gas: the temperature, the pressure measured two independent ways and the
//! compressibility factor Z = P·A/(N·kT) of a force-free colliding run, against the hard-disc
//! equation of state.
//!
//! **Where it is measured.** Hard walls layer the discs near them, so the density next to a
//! wall is not the bulk's. The meter reads the bulk: the discs whose centres lie inside the
//! box inset by [`INSET_PER_DIAMETER`] of the largest diameters, which it counts every
//! [`SAMPLE_EVERY`] steps, and the contacts whose midpoint lies there.
//!
//! **Two pressures.** They share nothing but the temperature and the bulk density:
//! - *the collision virial*, P = ρ·kT + (1/(2τ·A_in))·Σ r_ij·Δp_i over the contacts of the
//!   inner region in a window τ. For a contact along the normal n, r_ij = −(R_i + R_j)·n and
//!   Δp_i = −J·n, so each impulse J adds (R_i + R_j)·J. Then Z = 1 + Σ/(2τ·N_in·kT);
//! - *the walls*: the momentum they receive per unit time and per unit length of wall that a
//!   disc's centre can reach, L − 2R. The normal pressure on a flat hard wall equals the
//!   bulk's.
//!
//! In 2D, E_kin = N·kT. The window opens once the discs have had
//! [`EQUILIBRATION_COLLISIONS_PER_DISC`] collisions each (from the uniform start), and the
//! error is the standard error of block means ([`MAX_BLOCKS`] blocks at most, each a whole
//! number of samples, merged pairwise as the run grows).
//!
//! **References** (for equal discs, at the measured bulk area fraction η):
//! - Henderson (1975), Mol. Phys. 30, 971: Z = (1 + η²/8)/(1 − η)²;
//! - Kolafa & Rottner (2006), Mol. Phys. 104, 3435: their fitted equation of state's values at
//!   η = 0.2 … 0.6 ([`KOLAFA_ROTTNER`]), read between them as a quadratic in η of their ratio
//!   to Henderson's (which is 1 to within 0.04% below η = 0.3).

use glam::DVec2;

/// The inner region's inset from each wall, in largest diameters.
pub const INSET_PER_DIAMETER: f64 = 5.0;
/// Steps between samples of the bulk count and the kinetic energy.
pub const SAMPLE_EVERY: u64 = 10;
/// Collisions per disc before the window opens: the speeds relax from the uniform draw.
pub const EQUILIBRATION_COLLISIONS_PER_DISC: f64 = 10.0;
/// Fewest collisions per disc in the window for a reading of Z.
pub const MIN_WINDOW_COLLISIONS_PER_DISC: f64 = 5.0;
/// Most blocks of the error estimate; fewest for a reading is [`MIN_BLOCKS`].
pub const MAX_BLOCKS: usize = 64;
/// See [`MAX_BLOCKS`].
pub const MIN_BLOCKS: usize = 8;

/// Kolafa & Rottner's (2006) hard-disc compressibility factor, as (η, Z).
pub const KOLAFA_ROTTNER: [(f64, f64); 5] = [
    (0.2, 1.57037),
    (0.3, 2.06326),
    (0.4, 2.82933),
    (0.5, 4.10636),
    (0.6, 6.45535),
];

/// Henderson's hard-disc compressibility factor at area fraction `eta`.
#[must_use]
pub fn henderson_z(eta: f64) -> f64 {
    (1.0 + eta * eta / 8.0) / ((1.0 - eta) * (1.0 - eta))
}

/// The largest area fraction [`kolafa_rottner_z`] answers for: their last point, 0.6, and a
/// hundredth beyond it on the same quadratic, since a gas asked for 0.6 has a bulk a little
/// denser.
pub const KOLAFA_ROTTNER_MAX_ETA: f64 = 0.61;

/// Kolafa & Rottner's compressibility factor at `eta` in [0, [`KOLAFA_ROTTNER_MAX_ETA`]]:
/// Henderson's times their ratio to it, a quadratic through the three nearest of (0, 1) and
/// [`KOLAFA_ROTTNER`]'s points; `None` outside that range.
#[must_use]
pub fn kolafa_rottner_z(eta: f64) -> Option<f64> {
    if !(0.0..=KOLAFA_ROTTNER_MAX_ETA).contains(&eta) {
        return None;
    }
    let mut nodes = vec![(0.0, 1.0)];
    nodes.extend(KOLAFA_ROTTNER.iter().map(|&(e, z)| (e, z / henderson_z(e))));
    // The three nodes around eta.
    let k = nodes
        .iter()
        .position(|&(e, _)| e >= eta)
        .unwrap_or(nodes.len() - 1)
        .clamp(1, nodes.len() - 2);
    let three = &nodes[k - 1..=k + 1];
    let ratio: f64 = (0..3)
        .map(|a| {
            let (ea, ra) = three[a];
            (0..3)
                .filter(|&b| b != a)
                .map(|b| (eta - three[b].0) / (ea - three[b].0))
                .product::<f64>()
                * ra
        })
        .sum();
    Some(henderson_z(eta) * ratio)
}

/// An axis-aligned region of the box: the meter's bulk.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Region {
    /// The lower corner, in m.
    pub lo_m: DVec2,
    /// The upper corner, in m.
    pub hi_m: DVec2,
}

impl Region {
    /// Whether `p` lies in the region (its edges included).
    #[must_use]
    pub fn contains(&self, p: DVec2) -> bool {
        p.cmpge(self.lo_m).all() && p.cmple(self.hi_m).all()
    }

    /// Its area, in m² (0 when empty).
    #[must_use]
    pub fn area_m2(&self) -> f64 {
        let side = (self.hi_m - self.lo_m).max(DVec2::ZERO);
        side.x * side.y
    }
}

/// Sums over one block of samples.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
struct Block {
    /// Time covered, in seconds.
    time_s: f64,
    /// Σ (R_i + R_j)·J over the inner region's contacts, in J·s.
    virial_j_s: f64,
    /// Σ |Δp|/(L − 2R) over the wall bounces, in N·s/m.
    wall_n_s_per_m: f64,
    /// Σ over samples of the discs in the inner region.
    inner_discs: f64,
    /// Σ over samples of kT = E_kin/N, in J.
    kt_j: f64,
    /// Samples.
    samples: u64,
}

impl Block {
    fn add(&mut self, o: &Block) {
        self.time_s += o.time_s;
        self.virial_j_s += o.virial_j_s;
        self.wall_n_s_per_m += o.wall_n_s_per_m;
        self.inner_discs += o.inner_discs;
        self.kt_j += o.kt_j;
        self.samples += o.samples;
    }

    /// Z from the virial and from the walls, with the bulk's discs and kT, over this block.
    fn z(&self, inner_area_m2: f64) -> Option<(f64, f64)> {
        if self.samples == 0 || self.time_s <= 0.0 {
            return None;
        }
        let n_in = self.inner_discs / self.samples as f64;
        let kt = self.kt_j / self.samples as f64;
        if n_in <= 0.0 || kt <= 0.0 {
            return None;
        }
        let z_virial = 1.0 + self.virial_j_s / (2.0 * self.time_s * n_in * kt);
        let p_wall = self.wall_n_s_per_m / (4.0 * self.time_s);
        let z_wall = p_wall * inner_area_m2 / (n_in * kt);
        Some((z_virial, z_wall))
    }
}

/// The thermodynamics meter of one force-free colliding world (see the module's notes).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Meter {
    /// The inner region, the bulk.
    inner: Region,
    /// Contacts before the window opens.
    open_after_contacts: u64,
    /// Whether the window is open.
    open: bool,
    /// Contacts in the window.
    window_contacts: u64,
    /// Samples per block; doubles when the blocks are merged.
    samples_per_block: u64,
    blocks: Vec<Block>,
    current: Block,
    /// What the contact stage and the walls gave since the last sample.
    pending: Block,
    discs: usize,
    /// Whether every disc has the same radius.
    equal_discs: bool,
    /// Mean squared radius, for the area fraction, in m².
    mean_r2_m2: f64,
}

/// What a meter read over its window.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reading {
    /// Z from the collision virial, and its standard error.
    pub z_virial: (f64, f64),
    /// Z from the walls' momentum, and its standard error.
    pub z_wall: (f64, f64),
    /// kT = E_kin/N over the window, in J.
    pub kt_j: f64,
    /// The bulk area fraction, from the inner region's mean count.
    pub eta_bulk: f64,
    /// Whether every disc has the same radius (the references are for equal discs).
    pub equal_discs: bool,
    /// Collisions per disc in the window.
    pub collisions_per_disc: f64,
}

impl Reading {
    /// Henderson's Z at the bulk area fraction.
    #[must_use]
    pub fn henderson(&self) -> f64 {
        henderson_z(self.eta_bulk)
    }

    /// Kolafa & Rottner's Z at the bulk area fraction, when within their range.
    #[must_use]
    pub fn kolafa_rottner(&self) -> Option<f64> {
        kolafa_rottner_z(self.eta_bulk)
    }

    /// The summary line's part: `Z = 2.063 ± 0.004, walls 2.061 ± 0.005 (hard discs at bulk
    /// η = 0.300: Kolafa–Rottner 2.0633, Henderson 2.0638)`.
    #[must_use]
    pub fn line(&self) -> String {
        let kr = self
            .kolafa_rottner()
            .map_or(String::new(), |z| format!("Kolafa–Rottner {z:.4}, "));
        format!(
            "Z = {}, walls {} (hard discs at bulk η = {:.3}: {kr}Henderson {:.4}{})",
            plus_minus(self.z_virial),
            plus_minus(self.z_wall),
            self.eta_bulk,
            self.henderson(),
            if self.equal_discs {
                ""
            } else {
                "; the references are for equal discs"
            }
        )
    }
}

/// `value ± error`, both to the error's second significant digit, and to at least 3
/// decimals: `2.0761 ± 0.0012`, `1.02031 ± 0.00030`.
fn plus_minus((value, error): (f64, f64)) -> String {
    let decimals = if error > 0.0 && error.is_finite() {
        (1.0 - error.log10().floor()).clamp(3.0, 8.0) as usize
    } else {
        3
    };
    format!("{value:.decimals$} ± {error:.decimals$}")
}

/// What one force-free step did, as the meter reads it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepReport {
    /// The step just taken (its number, from 1).
    pub step: u64,
    /// Its length in seconds.
    pub dt_s: f64,
    /// The collision virial of its contacts in the inner region, Σ (R_i + R_j)·J, in J·s.
    pub virial_inner_j_s: f64,
    /// The walls' impulse per accessible length over the step, in N·s/m.
    pub wall_n_s_per_m: f64,
    /// The world's contacts so far.
    pub contacts_so_far: u64,
}

impl Meter {
    /// A meter for a `w`×`h` box whose discs have these radii.
    #[must_use]
    pub fn new(width_m: f64, height_m: f64, radius_m: &[f64]) -> Self {
        let r_max = radius_m.iter().copied().fold(0.0, f64::max);
        let r_min = radius_m.iter().copied().fold(f64::INFINITY, f64::min);
        let inset = INSET_PER_DIAMETER * 2.0 * r_max;
        let n = radius_m.len();
        Self {
            inner: Region {
                lo_m: DVec2::splat(inset),
                hi_m: DVec2::new(width_m - inset, height_m - inset),
            },
            open_after_contacts: (EQUILIBRATION_COLLISIONS_PER_DISC * n as f64 / 2.0).ceil() as u64,
            open: false,
            window_contacts: 0,
            samples_per_block: 1,
            blocks: Vec::new(),
            current: Block::default(),
            pending: Block::default(),
            discs: n,
            equal_discs: r_max == r_min,
            mean_r2_m2: radius_m.iter().map(|r| r * r).sum::<f64>() / n.max(1) as f64,
        }
    }

    /// The inner region, the bulk: where the discs are counted and the contacts' virial
    /// summed (by the contact stage, [`crate::contact::collide::FreeStep::virial_region`]).
    #[must_use]
    pub fn inner_region(&self) -> Region {
        self.inner
    }

    /// Observe one force-free step: take its contribution, and when the meter wants a sample
    /// at this step, `sample` it (the discs in the inner region and the mean kinetic energy
    /// per disc, kT, which `sample` is asked for only then).
    pub fn observe(&mut self, report: &StepReport, sample: impl FnOnce(Region) -> (usize, f64)) {
        self.step(
            report.dt_s,
            report.virial_inner_j_s,
            report.wall_n_s_per_m,
            report.contacts_so_far,
        );
        if self.wants_sample(report.step) {
            let (inner_discs, kt_j) = sample(self.inner);
            self.sample(inner_discs, kt_j);
        }
    }

    /// One step's contribution: its length, the virial of its inner contacts, the walls'
    /// impulse per accessible length, and the world's contacts so far.
    fn step(&mut self, dt_s: f64, virial_j_s: f64, wall_n_s_per_m: f64, contacts_so_far: u64) {
        if !self.open {
            if contacts_so_far < self.open_after_contacts {
                return;
            }
            self.open = true;
            self.window_contacts = contacts_so_far;
            return; // the window opens at the next step
        }
        self.pending.time_s += dt_s;
        self.pending.virial_j_s += virial_j_s;
        self.pending.wall_n_s_per_m += wall_n_s_per_m;
    }

    /// Whether the meter wants a sample at this step (every [`SAMPLE_EVERY`] steps of an
    /// open window).
    #[must_use]
    fn wants_sample(&self, step: u64) -> bool {
        self.open && step.is_multiple_of(SAMPLE_EVERY)
    }

    /// A sample: the discs in the inner region and kT, closing the pending sums into the
    /// current block.
    fn sample(&mut self, inner_discs: usize, kt_j: f64) {
        self.pending.inner_discs = inner_discs as f64;
        self.pending.kt_j = kt_j;
        self.pending.samples = 1;
        self.current.add(&self.pending);
        self.pending = Block::default();
        if self.current.samples >= self.samples_per_block {
            self.blocks.push(std::mem::take(&mut self.current));
            if self.blocks.len() == MAX_BLOCKS {
                self.blocks = self
                    .blocks
                    .chunks(2)
                    .map(|pair| {
                        let mut b = pair[0];
                        if let Some(o) = pair.get(1) {
                            b.add(o);
                        }
                        b
                    })
                    .collect();
                self.samples_per_block *= 2;
            }
        }
    }

    /// What the window read, once it holds [`MIN_WINDOW_COLLISIONS_PER_DISC`] collisions per
    /// disc in [`MIN_BLOCKS`] blocks or more; otherwise why not.
    ///
    /// # Errors
    /// The reason there is no reading, as a phrase for the summary line.
    pub fn reading(&self, contacts_so_far: u64) -> Result<Reading, String> {
        if !self.open {
            return Err(format!(
                "no Z: the discs had {:.1} collisions each, fewer than the {EQUILIBRATION_COLLISIONS_PER_DISC} of equilibration",
                2.0 * contacts_so_far as f64 / self.discs.max(1) as f64
            ));
        }
        let per_disc =
            2.0 * (contacts_so_far - self.window_contacts) as f64 / self.discs.max(1) as f64;
        if per_disc < MIN_WINDOW_COLLISIONS_PER_DISC || self.blocks.len() < MIN_BLOCKS {
            return Err(format!(
                "no Z: after equilibration the discs had {per_disc:.1} collisions each in {} blocks; it takes {MIN_WINDOW_COLLISIONS_PER_DISC} in {MIN_BLOCKS}",
                self.blocks.len()
            ));
        }
        let area = self.inner.area_m2();
        let mut all = Block::default();
        for b in &self.blocks {
            all.add(b);
        }
        let (z_virial, z_wall) = all.z(area).ok_or("no Z: the inner region is empty")?;
        let per_block: Vec<(f64, f64)> = self.blocks.iter().filter_map(|b| b.z(area)).collect();
        let error = |pick: fn(&(f64, f64)) -> f64, mean: f64| {
            let k = per_block.len() as f64;
            (per_block
                .iter()
                .map(|b| (pick(b) - mean).powi(2))
                .sum::<f64>()
                / (k * (k - 1.0)))
                .sqrt()
        };
        let n_in = all.inner_discs / all.samples as f64;
        Ok(Reading {
            z_virial: (z_virial, error(|b| b.0, z_virial)),
            z_wall: (z_wall, error(|b| b.1, z_wall)),
            kt_j: all.kt_j / all.samples as f64,
            eta_bulk: n_in * std::f64::consts::PI * self.mean_r2_m2 / area,
            equal_discs: self.equal_discs,
            collisions_per_disc: per_disc,
        })
    }
}

/// Bins of the speed histogram.
pub const SPEED_BINS: usize = 30;
/// The histogram reaches this many thermal speeds √(kT/m̄), m̄ the mean mass.
pub const SPEED_RANGE_THERMAL: f64 = 4.5;

/// The 2D Maxwell–Boltzmann (Rayleigh) distribution of speeds for discs of masses `mass_kg`
/// at temperature `kt_j`, each disc with its own mass: F(v) = 1 − mean exp(−m·v²/(2kT)).
#[must_use]
pub fn maxwell_cdf(speed_m_s: f64, mass_kg: &[f64], kt_j: f64) -> f64 {
    let n = mass_kg.len().max(1) as f64;
    1.0 - mass_kg
        .iter()
        .map(|&m| (-m * speed_m_s * speed_m_s / (2.0 * kt_j)).exp())
        .sum::<f64>()
        / n
}

/// The Kolmogorov–Smirnov distance between the discs' speeds and [`maxwell_cdf`] at
/// `kt_j`: the largest gap between the empirical and the expected distribution. Speeds drawn
/// from the law give √N·D below 1.36 in 95% of draws.
#[must_use]
pub fn ks_distance(vel_m_s: &[DVec2], mass_kg: &[f64], kt_j: f64) -> f64 {
    let mut speeds: Vec<f64> = vel_m_s.iter().map(|v| v.length()).collect();
    speeds.sort_by(f64::total_cmp);
    let n = speeds.len() as f64;
    speeds
        .iter()
        .enumerate()
        .map(|(k, &v)| {
            let f = maxwell_cdf(v, mass_kg, kt_j);
            (f - k as f64 / n).abs().max((f - (k + 1) as f64 / n).abs())
        })
        .fold(0.0, f64::max)
}

/// The bins of a speed histogram: [`SPEED_BINS`] bins from 0 to [`SPEED_RANGE_THERMAL`]
/// thermal speeds √(kT/m̄), m̄ the discs' mean mass. The measured speeds and the
/// Maxwell–Boltzmann law are densities (per m/s) over the same bins.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpeedBins {
    /// The bins' width, in m/s.
    pub width_m_s: f64,
}

impl SpeedBins {
    /// The bins for discs of masses `mass_kg` at temperature `kt_j`.
    #[must_use]
    pub fn new(mass_kg: &[f64], kt_j: f64) -> Self {
        let mean_mass = mass_kg.iter().sum::<f64>() / mass_kg.len().max(1) as f64;
        Self {
            width_m_s: SPEED_RANGE_THERMAL * (kt_j / mean_mass).sqrt() / SPEED_BINS as f64,
        }
    }

    /// The bins' centres, in m/s.
    #[must_use]
    pub fn centres_m_s(&self) -> Vec<f64> {
        (0..SPEED_BINS)
            .map(|k| (k as f64 + 0.5) * self.width_m_s)
            .collect()
    }

    /// The measured densities of the speeds of `vel_m_s` (fraction of discs per m/s).
    #[must_use]
    pub fn measured(&self, vel_m_s: &[DVec2]) -> Vec<f64> {
        densities(
            vel_m_s.iter().map(|v| v.length()),
            vel_m_s.len(),
            self.width_m_s,
            SPEED_BINS,
        )
    }

    /// The Maxwell–Boltzmann densities at `kt_j` ([`maxwell_cdf`]), averaged over the masses
    /// `law_mass_kg` (all of the discs', or an even sample of them).
    #[must_use]
    pub fn law(&self, law_mass_kg: &[f64], kt_j: f64) -> Vec<f64> {
        let w = self.width_m_s;
        (0..SPEED_BINS)
            .map(|k| {
                let (lo, hi) = (k as f64 * w, (k + 1) as f64 * w);
                (maxwell_cdf(hi, law_mass_kg, kt_j) - maxwell_cdf(lo, law_mass_kg, kt_j)) / w
            })
            .collect()
    }
}

/// The densities of `n` values over `bins` bins of `width` from 0: each bin's count over
/// n·width. Values below 0 or past the last bin count in none.
pub(crate) fn densities(
    values: impl Iterator<Item = f64>,
    n: usize,
    width: f64,
    bins: usize,
) -> Vec<f64> {
    let mut counts = vec![0.0; bins];
    for x in values {
        if let (true, Some(c)) = (x >= 0.0, counts.get_mut((x / width) as usize)) {
            *c += 1.0;
        }
    }
    let scale = 1.0 / (n.max(1) as f64 * width);
    counts.iter().map(|c| c * scale).collect()
}

/// Boltzmann's H of the 2D Gaussian with ⟨u²⟩ = 2, the equilibrium: −ln 2π − 1.
pub const GAUSSIAN_H: f64 = -2.837_877_066_409_345_5;

/// Boltzmann's H = ∫ f ln f d²u of the discs' velocities, each scaled by its own thermal
/// speed, u = v·√(m/kT), so that discs of every mass share one equilibrium: the 2D Gaussian,
/// which has the least H of all distributions with ⟨u²⟩ = 2 (as E_kin = N·kT makes it). The
/// density in the plane is the speed histogram's over 2πu ([`SPEED_BINS`] bins up to
/// [`SPEED_RANGE_THERMAL`]), assuming isotropy. It falls from the uniform start to the
/// Gaussian's [`GAUSSIAN_H`], less the histogram's bias.
#[must_use]
pub fn boltzmann_h(vel_m_s: &[DVec2], mass_kg: &[f64], kt_j: f64) -> f64 {
    let width = SPEED_RANGE_THERMAL / SPEED_BINS as f64;
    let scaled = vel_m_s
        .iter()
        .zip(mass_kg)
        .map(|(v, &m)| v.length() * (m / kt_j).sqrt());
    densities(scaled, vel_m_s.len(), width, SPEED_BINS)
        .iter()
        .enumerate()
        .filter(|(_, &g)| g > 0.0)
        .map(|(k, &g)| {
            let u = (k as f64 + 0.5) * width;
            g * (g / (std::f64::consts::TAU * u)).ln() * width
        })
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_gaussian_h_is_minus_ln_two_pi_minus_one() {
        assert!((GAUSSIAN_H - (-std::f64::consts::TAU.ln() - 1.0)).abs() < 1e-15);
    }

    #[test]
    fn errors_keep_two_significant_digits() {
        assert_eq!(plus_minus((2.0761, 0.0012)), "2.0761 ± 0.0012");
        assert_eq!(plus_minus((1.020_312, 0.000_3)), "1.02031 ± 0.00030");
        assert_eq!(plus_minus((4.1, 0.028)), "4.100 ± 0.028");
    }

    #[test]
    fn the_references_are_the_published_values() {
        // Henderson's own formula at a dilute gas; Kolafa–Rottner through their points, and
        // close to Henderson where the two agree (η ≤ 0.3: within 0.04%).
        let dilute = henderson_z(0.01);
        assert!(
            (dilute - 1.020_316_8).abs() < 1e-7,
            "Henderson at η = 0.01: {dilute}"
        );
        for (eta, z) in KOLAFA_ROTTNER {
            let kr = kolafa_rottner_z(eta).expect("in range");
            assert!((kr - z).abs() < 1e-9, "η = {eta}: {kr} against {z}");
        }
        for eta in [0.05, 0.15, 0.25] {
            let (kr, h) = (kolafa_rottner_z(eta).expect("in range"), henderson_z(eta));
            assert!(
                (kr / h - 1.0).abs() < 4e-4,
                "η = {eta}: {kr} against Henderson {h}"
            );
        }
        // Their MD value at ρσ² = 0.40 (η = 0.1π), read between the fit's points.
        let kr = kolafa_rottner_z(0.1 * std::f64::consts::PI).expect("in range");
        assert!((kr / 2.151_439_3 - 1.0).abs() < 2e-4, "η = 0.314: {kr}");
        assert_eq!(kolafa_rottner_z(0.65), None);
        assert!(kolafa_rottner_z(0.605).is_some_and(|z| z > 6.45535));
    }
}
