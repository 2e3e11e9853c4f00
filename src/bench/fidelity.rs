//! `discs bench --fidelity`: what a settled `collisions` pile looks like, so that a change to
//! the model of its collapse can be held to today's pile. For each size, restitution and seed:
//! the pile's centre-of-mass height, its bulk area fraction, the time until 95% of its discs
//! sleep, and its ledger (drift and pushes), over the scene's whole default run. Given two
//! models of the collapse ([`CollapseModel`]: the TC rule and the wake speed), it runs both on
//! the same piles and sets the second's means against the first's, within the bounds a new
//! model must keep.

use crate::law::CollapseModel;
use crate::scenes;
use crate::simulate::{Frame, Observer};
use crate::table::Table;

/// The block of `physics.md` that `discs bench --fidelity --out DIR` writes.
pub const BLOCK: &str = "fidelity";

/// Steps between the frames that watch how many discs sleep: the time to sleep is known to
/// this many steps (10 ms at the default dt).
pub const WATCH_EVERY: u64 = 10;

/// The share of the discs asleep that counts as a pile at rest.
pub const ASLEEP_SHARE: f64 = 0.95;

/// The bulk is the pile less this many of its largest radii from the walls, the floor and the
/// surface.
pub const BULK_MARGIN_RADII: f64 = 4.0;

/// The pile's surface is where this share of the disc centres lie below.
pub const SURFACE_SHARE: f64 = 0.98;

/// A new model may move the centre of mass's mean height by this fraction of the old one's.
pub const HEIGHT_TOL: f64 = 0.005;
/// …its mean bulk area fraction by this much.
pub const AREA_FRACTION_TOL: f64 = 0.005;
/// …and its mean time until 95% sleep by this fraction.
pub const ASLEEP_AT_TOL: f64 = 0.2;

/// One settled pile.
#[derive(Clone, Debug, PartialEq)]
pub struct FidelityRow {
    /// The model of its collapse: its contacts' TC rule and its wake speed.
    pub model: CollapseModel,
    /// Discs.
    pub n: usize,
    /// Restitution e of its contacts and walls.
    pub restitution: f64,
    /// The seed of its random discs.
    pub seed: u64,
    /// The centre of mass's height at the end, in metres.
    pub com_height_m: f64,
    /// The area fraction of the bulk at the end: the discs whose centres lie in the pile less
    /// [`BULK_MARGIN_RADII`] largest radii from the walls, the floor and the surface, their
    /// area over that region's.
    pub bulk_area_fraction: f64,
    /// The simulated time at which [`ASLEEP_SHARE`] of the discs first slept, in seconds;
    /// `None` if they never did.
    pub asleep_at_s: Option<f64>,
    /// The final relative drift.
    pub final_drift: f64,
    /// The overlap pushes' share of it: the correction ΔE_pot/|E0| at the end.
    pub correction: f64,
}

/// Notes the first frame at which [`ASLEEP_SHARE`] of the discs sleep.
struct SleepWatch {
    asleep_at_s: Option<f64>,
}

impl Observer for SleepWatch {
    fn frame(&mut self, f: &Frame<'_>) -> anyhow::Result<()> {
        let d = &f.world.discs;
        if self.asleep_at_s.is_none() && d.sleeping() as f64 >= ASLEEP_SHARE * d.len() as f64 {
            self.asleep_at_s = Some(f.world.time_s());
        }
        Ok(())
    }
}

/// Run `collisions` with `n` discs, restitution `restitution` and seed `seed` over its whole
/// default run under the collapse model `model`, and measure the pile it leaves.
///
/// # Errors
/// When the scene cannot be built or the run blows up.
pub fn measure(
    n: usize,
    restitution: f64,
    seed: u64,
    model: CollapseModel,
) -> anyhow::Result<FidelityRow> {
    let entry = scenes::find("collisions").expect("collisions is in the table");
    let mut p = (entry.defaults)();
    p.n_discs = n;
    p.restitution = restitution;
    p.seed = seed;
    p.log_every = Some(WATCH_EVERY);
    let mut scene = entry.build(p)?;
    super::set_model(&mut scene, model);
    let mut watch = SleepWatch { asleep_at_s: None };
    let summary = scene.simulate(&mut watch)?.remove(0);
    let world = &scene.runs[0].world;
    let d = &world.discs;
    let mass_kg: f64 = d.mass_kg.iter().sum();
    let com_height_m = d
        .mass_kg
        .iter()
        .zip(&d.pos_m)
        .map(|(m, p)| m * p.y)
        .sum::<f64>()
        / mass_kg;
    Ok(FidelityRow {
        model,
        n,
        restitution,
        seed,
        com_height_m,
        bulk_area_fraction: bulk_area_fraction(world),
        asleep_at_s: watch.asleep_at_s,
        final_drift: summary.final_drift,
        correction: super::correction_share(world, &summary),
    })
}

/// The area fraction of `world`'s pile away from its walls, floor and surface.
fn bulk_area_fraction(world: &crate::world::World) -> f64 {
    let d = &world.discs;
    let margin_m = BULK_MARGIN_RADII * d.radius_m.iter().copied().fold(0.0, f64::max);
    let mut heights: Vec<f64> = d.pos_m.iter().map(|p| p.y).collect();
    heights.sort_by(f64::total_cmp);
    let surface_m = heights
        .get(((SURFACE_SHARE * heights.len() as f64) as usize).min(heights.len().max(1) - 1))
        .copied()
        .unwrap_or(0.0);
    let (x0, x1) = (margin_m, world.walls.width_m - margin_m);
    let (y0, y1) = (margin_m, surface_m - margin_m);
    if x1 <= x0 || y1 <= y0 {
        return f64::NAN;
    }
    let inside: f64 = d
        .pos_m
        .iter()
        .zip(&d.radius_m)
        .filter(|(p, _)| (x0..x1).contains(&p.x) && (y0..y1).contains(&p.y))
        .map(|(_, r)| std::f64::consts::PI * r * r)
        .sum();
    inside / ((x1 - x0) * (y1 - y0))
}

/// The mean of `values` and their spread, largest less smallest.
fn mean_spread(values: &[f64]) -> (f64, f64) {
    let mean = values.iter().sum::<f64>() / values.len().max(1) as f64;
    let lo = values.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    (mean, hi - lo)
}

/// The means and spreads of the rows of one model, size and restitution: (height, area
/// fraction, time until 95% sleep), each (mean, spread).
type Means = [(f64, f64); 3];

/// Per model, size and restitution in `rows`, in their order: the means over the seeds and
/// their spreads.
fn means(rows: &[FidelityRow]) -> Vec<(CollapseModel, usize, f64, usize, Means)> {
    let mut groups: Vec<(CollapseModel, usize, f64)> =
        rows.iter().map(|r| (r.model, r.n, r.restitution)).collect();
    groups.dedup();
    groups
        .into_iter()
        .map(|(model, n, e)| {
            let of: Vec<&FidelityRow> = rows
                .iter()
                .filter(|r| r.model == model && r.n == n && r.restitution == e)
                .collect();
            let pick = |f: &dyn Fn(&FidelityRow) -> f64| {
                mean_spread(&of.iter().map(|r| f(r)).collect::<Vec<_>>())
            };
            let m = [
                pick(&|r| r.com_height_m),
                pick(&|r| r.bulk_area_fraction),
                pick(&|r| r.asleep_at_s.unwrap_or(f64::NAN)),
            ];
            (model, n, e, of.len(), m)
        })
        .collect()
}

/// The fidelity table, Markdown: a row per pile, then per model, size and restitution the
/// mean over its seeds with their spread (largest less smallest).
#[must_use]
pub fn table(rows: &[FidelityRow]) -> String {
    let mut t = Table::new(&[
        "model",
        "N",
        "e",
        "seed",
        "centre of mass height (m)",
        "bulk area fraction",
        "95% asleep at (s)",
        "final drift",
        "of it, pushes",
    ]);
    let at = |s: Option<f64>| s.map_or("never".to_owned(), |s| format!("{s:.2}"));
    for r in rows {
        t.push(vec![
            r.model.name(),
            r.n.to_string(),
            r.restitution.to_string(),
            r.seed.to_string(),
            format!("{:.4}", r.com_height_m),
            format!("{:.4}", r.bulk_area_fraction),
            at(r.asleep_at_s),
            format!("{:+.1e}", r.final_drift),
            format!("{:+.1e}", r.correction),
        ]);
    }
    for (model, n, e, seeds, [(h, dh), (phi, dphi), (t95, dt95)]) in means(rows) {
        t.push(vec![
            model.name(),
            format!("{n}"),
            format!("{e}"),
            format!("mean of {seeds} (spread)"),
            format!("{h:.4} ({dh:.4})"),
            format!("{phi:.4} ({dphi:.4})"),
            format!("{t95:.2} ({dt95:.2})"),
            String::new(),
            String::new(),
        ]);
    }
    t.markdown()
}

/// With piles of exactly two models in `rows`, the second against the first, Markdown: per
/// size and restitution, how far the second's means moved, against the bounds
/// ([`HEIGHT_TOL`], [`AREA_FRACTION_TOL`], [`ASLEEP_AT_TOL`]), and whether every one is kept.
#[must_use]
pub fn comparison(rows: &[FidelityRow]) -> Option<String> {
    let mut models: Vec<CollapseModel> = rows.iter().map(|r| r.model).collect();
    models.dedup();
    let [before, after] = models[..] else {
        return None;
    };
    let m = means(rows);
    let mut t = Table::new(&[
        "N",
        "e",
        &format!(
            "centre of mass height, change (bound ±{}%)",
            100.0 * HEIGHT_TOL
        ),
        &format!("bulk area fraction, change (bound ±{AREA_FRACTION_TOL})"),
        &format!("95% asleep at, change (bound ±{}%)", 100.0 * ASLEEP_AT_TOL),
        "within every bound",
    ]);
    for &(_, n, e, _, old) in m.iter().filter(|g| g.0 == before) {
        let Some(&(_, _, _, _, new)) = m.iter().find(|g| g.0 == after && g.1 == n && g.2 == e)
        else {
            continue;
        };
        let dh = new[0].0 / old[0].0 - 1.0;
        let dphi = new[1].0 - old[1].0;
        let dt = new[2].0 / old[2].0 - 1.0;
        let within =
            dh.abs() <= HEIGHT_TOL && dphi.abs() <= AREA_FRACTION_TOL && dt.abs() <= ASLEEP_AT_TOL;
        t.push(vec![
            format!("{n}"),
            format!("{e}"),
            format!("{:+.2}%", 100.0 * dh),
            format!("{dphi:+.4}"),
            format!("{:+.1}%", 100.0 * dt),
            if within { "yes" } else { "no" }.to_string(),
        ]);
    }
    Some(format!(
        "`{}` against `{}`, mean against mean:\n\n{}",
        after.name(),
        before.name(),
        t.markdown()
    ))
}
