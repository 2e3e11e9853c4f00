//! A gas's speed histogram as a 2D chart with its own labelled grid: the measured densities
//! as an orange step outline (`thermo/speeds/<run>/measured`), and the 2D Maxwell–Boltzmann
//! law as a grey curve over it (`…/maxwell_boltzmann`), evaluated at [`CURVE_POINTS`]
//! speeds, not per bin. A bar chart cannot draw a curve: the law showed only as grey
//! slivers above the bars.

use crate::thermo::{maxwell_cdf, SpeedBins, SPEED_BINS};
use rerun::RecordingStream;

/// The chart's width in the view's units: about the view's own aspect, under Z.
pub const WIDTH: f64 = 400.0;
/// The chart's height in the view's units.
pub const HEIGHT: f64 = 100.0;
/// The chart's top over the law's peak: room for the measured bins that overshoot it.
pub const HEADROOM: f64 = 1.3;
/// The speeds the law's curve is evaluated at, across the bins.
pub const CURVE_POINTS: usize = 150;
/// The grid's grey.
const GRID_RGB: [u8; 3] = [90, 90, 90];
/// The labels' grey.
const LABEL_RGB: [u8; 3] = [200, 200, 200];
/// The measured outline's orange.
const MEASURED_RGB: [u8; 3] = [230, 159, 0];
/// The law's grey.
const LAW_RGB: [u8; 3] = super::style::NEUTRAL_RGB;

/// The chart's scale: the speeds from 0 to `x_max_m_s` across, the densities from 0 to
/// `y_max_s_m` up.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpeedChart {
    x_max_m_s: f64,
    y_max_s_m: f64,
}

impl SpeedChart {
    /// The chart over `bins`, its top [`HEADROOM`] over the law's peak `law_peak_s_m`.
    #[must_use]
    pub fn new(bins: SpeedBins, law_peak_s_m: f64) -> Self {
        Self {
            x_max_m_s: bins.width_m_s * SPEED_BINS as f64,
            y_max_s_m: HEADROOM * law_peak_s_m.max(f64::MIN_POSITIVE),
        }
    }

    /// Where (speed, density) lands in the view (y down).
    fn place(self, v_m_s: f64, density_s_m: f64) -> [f32; 2] {
        [
            (v_m_s / self.x_max_m_s * WIDTH) as f32,
            ((1.0 - density_s_m / self.y_max_s_m) * HEIGHT) as f32,
        ]
    }

    /// The measured densities `values`, one per bin of `bins`, as a step outline from the
    /// axis up and back down.
    #[must_use]
    pub fn steps(self, bins: SpeedBins, values: &[f64]) -> Vec<[f32; 2]> {
        let w = bins.width_m_s;
        let mut outline = vec![self.place(0.0, 0.0)];
        for (k, &v) in values.iter().enumerate() {
            outline.push(self.place(k as f64 * w, v));
            outline.push(self.place((k + 1) as f64 * w, v));
        }
        outline.push(self.place(values.len() as f64 * w, 0.0));
        outline
    }

    /// The law's density at [`CURVE_POINTS`] speeds across the chart, as the derivative of
    /// its distribution over a step of a thousandth of the range, averaged over `masses_kg`
    /// at `kt_j`.
    #[must_use]
    pub fn law_curve(self, masses_kg: &[f64], kt_j: f64) -> Vec<[f32; 2]> {
        let h = 1e-3 * self.x_max_m_s;
        (0..=CURVE_POINTS)
            .map(|k| {
                let v = self.x_max_m_s * k as f64 / CURVE_POINTS as f64;
                let lo = (v - 0.5 * h).max(0.0);
                let hi = v + 0.5 * h;
                let density = (maxwell_cdf(hi, masses_kg, kt_j) - maxwell_cdf(lo, masses_kg, kt_j))
                    / (hi - lo);
                self.place(v, density)
            })
            .collect()
    }

    /// Log the grid under `root` (its lines and their labels, speeds below with their unit
    /// and densities to the left), at the stream's current time: a cooling gas's
    /// chart rescales as kT falls.
    ///
    /// # Errors
    /// When the stream rejects the data.
    pub fn log_grid(self, rec: &RecordingStream, root: &str) -> anyhow::Result<()> {
        let mut lines = Vec::new();
        let mut at = Vec::new();
        let mut labels = Vec::new();
        let x_step = nice_step(self.x_max_m_s);
        let y_step = nice_step(self.y_max_s_m);
        let below = 0.07 * self.y_max_s_m;
        for k in 0..=((self.x_max_m_s / x_step).floor() as usize) {
            let v = k as f64 * x_step;
            lines.push(vec![self.place(v, 0.0), self.place(v, self.y_max_s_m)]);
            at.push(self.place(v, -below));
            labels.push(tick(v));
        }
        // The unit right of the last speed, level with the speeds.
        at.push(self.place(1.06 * self.x_max_m_s, -below));
        labels.push("m/s".to_owned());
        // The densities from the first line up: 0 is the speeds' own.
        lines.push(vec![self.place(0.0, 0.0), self.place(self.x_max_m_s, 0.0)]);
        for k in 1..=((self.y_max_s_m / y_step).floor() as usize) {
            let d = k as f64 * y_step;
            lines.push(vec![self.place(0.0, d), self.place(self.x_max_m_s, d)]);
            at.push(self.place(-0.04 * self.x_max_m_s, d));
            labels.push(tick(d));
        }
        let rgb = |[r, g, b]: [u8; 3]| rerun::Color::from_rgb(r, g, b);
        rec.log(
            format!("{root}/grid"),
            &rerun::LineStrips2D::new(lines)
                .with_colors([rgb(GRID_RGB)])
                .with_radii([0.15]),
        )?;
        rec.log(
            format!("{root}/grid/labels"),
            &rerun::Points2D::new(at)
                .with_labels(labels)
                .with_colors([rgb(LABEL_RGB)])
                .with_radii([0.0]),
        )?;
        Ok(())
    }
}

/// The measured outline's line, orange.
#[must_use]
pub fn measured_strip(points: Vec<[f32; 2]>) -> rerun::LineStrips2D {
    strip(points, MEASURED_RGB, 0.5)
}

/// The law's curve, grey and a little thicker than the outline.
#[must_use]
pub fn law_strip(points: Vec<[f32; 2]>) -> rerun::LineStrips2D {
    strip(points, LAW_RGB, 0.7)
}

/// One line through `points`, in `rgb`, `radius` view units thick.
fn strip(points: Vec<[f32; 2]>, [r, g, b]: [u8; 3], radius: f32) -> rerun::LineStrips2D {
    rerun::LineStrips2D::new([points])
        .with_colors([rerun::Color::from_rgb(r, g, b)])
        .with_radii([radius])
}

/// A grid step of 1, 2 or 5 times a power of ten giving 3 to 6 lines over `span`.
fn nice_step(span: f64) -> f64 {
    let raw = span / 5.0;
    let decade = 10f64.powf(raw.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * decade)
        .find(|&s| s >= raw)
        .unwrap_or(10.0 * decade)
}

/// `0.5`, `2`, `0.02`: a tick's label, without trailing zeros.
fn tick(v: f64) -> String {
    crate::table::plain(v, 3)
}

#[cfg(test)]
mod tests {
    //! The chart's law: its curve is the Maxwell–Boltzmann density, which integrates to the
    //! fraction of discs within the chart's speeds.
    use super::*;

    /// How closely the trapezoid sum of the drawn curve matches the distribution's mass
    /// within the chart: the curve's 150 points resolve it to this.
    const CURVE_MASS_TOLERANCE: f64 = 1e-3;

    #[test]
    fn the_law_curve_carries_the_distributions_mass() {
        let masses = [1.0, 2.0, 0.5];
        let kt_j = 0.7;
        let bins = SpeedBins::new(&masses, kt_j);
        let law = bins.law(&masses, kt_j);
        let chart = SpeedChart::new(bins, law.iter().copied().fold(0.0, f64::max));
        let curve = chart.law_curve(&masses, kt_j);
        // Back from view units to (speed, density), then the trapezoid rule.
        let to_data = |[x, y]: [f32; 2]| {
            (
                f64::from(x) / WIDTH * chart.x_max_m_s,
                (1.0 - f64::from(y) / HEIGHT) * chart.y_max_s_m,
            )
        };
        let mass: f64 = curve
            .windows(2)
            .map(|w| {
                let ((x0, y0), (x1, y1)) = (to_data(w[0]), to_data(w[1]));
                0.5 * (y0 + y1) * (x1 - x0)
            })
            .sum();
        let expected = maxwell_cdf(chart.x_max_m_s, &masses, kt_j);
        assert!(
            (mass - expected).abs() < CURVE_MASS_TOLERANCE,
            "the curve's mass {mass} against the law's {expected} within the chart"
        );
    }

    #[test]
    fn grid_steps_are_round() {
        assert_eq!(nice_step(1.0), 0.2);
        assert_eq!(nice_step(4.5), 1.0);
        assert_eq!(nice_step(0.07), 0.02);
        assert_eq!(tick(0.5), "0.5");
        assert_eq!(tick(2.0), "2");
    }
}
