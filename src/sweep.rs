//! The sweep at a glance: in `discs compare` over several time steps, each integrator's
//! final and largest |drift| against dt and against its cost (force evaluations), and its
//! observed order on the scene.
//!
//! The observed order is the least-squares slope of log₁₀ of the largest |drift| over the
//! run against log₁₀ dt, over the dt values whose drift stands above round-off
//! ([`ROUND_OFF`]). The largest |drift| is the one to fit: a symplectic method's energy error
//! oscillates, so its final value may sit near a zero crossing and scatter the slope. A
//! method exact on the scene (Verlet under constant gravity, any method in a force-free
//! gas) has no order to observe, and says so.

use crate::integrators::Integrator;

/// A relative drift at or below this is round-off: it carries no order.
pub const ROUND_OFF: f64 = 1e-13;

/// One run of a sweep.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Point {
    /// Its integrator.
    pub integrator: Integrator,
    /// Its time step, in s.
    pub dt_s: f64,
    /// Its relative drift at the last step.
    pub final_drift: f64,
    /// Its largest |relative drift| over the reported frames.
    pub largest_drift: f64,
    /// The force evaluations it took.
    pub force_evaluations: u64,
}

/// One integrator's runs in a sweep, from the largest dt to the smallest.
#[derive(Clone, Debug, PartialEq)]
pub struct Family {
    /// The integrator.
    pub integrator: Integrator,
    /// Its runs, by decreasing dt.
    pub points: Vec<Point>,
}

impl Family {
    /// The observed order: the slope of log₁₀ largest |drift| against log₁₀ dt over the
    /// points above [`ROUND_OFF`]; `None` with fewer than two of them.
    #[must_use]
    pub fn order(&self) -> Option<f64> {
        let xy: Vec<(f64, f64)> = self
            .points
            .iter()
            .filter(|p| p.largest_drift.is_finite() && p.largest_drift > ROUND_OFF)
            .map(|p| (p.dt_s.log10(), p.largest_drift.log10()))
            .collect();
        crate::fit::line(&xy).map(|(_, b)| b)
    }

    /// `verlet: order 2.00 (largest |drift| 3.6e-6 → 9.0e-7 → 2.2e-7)`, or `… at round-off`
    /// for a method exact on the scene.
    #[must_use]
    pub fn line(&self) -> String {
        let drifts: Vec<String> = self
            .points
            .iter()
            .map(|p| format!("{:.1e}", p.largest_drift))
            .collect();
        let order = self.order().map_or_else(
            || "no order: at round-off".to_owned(),
            |o| format!("order {o:.2}"),
        );
        format!(
            "{}: {order} (largest |drift| {} for dt {})",
            self.integrator,
            drifts.join(" → "),
            self.points
                .iter()
                .map(|p| p.dt_s.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        )
    }
}

/// Each run's integrator, dt, drift and cost, in run order.
#[must_use]
pub fn points(
    scene: &crate::scenes::Scene,
    summaries: &[crate::simulate::RunSummary],
) -> Vec<Point> {
    scene
        .runs
        .iter()
        .zip(summaries)
        .map(|(r, s)| Point {
            integrator: r.world.integrator,
            dt_s: r.world.dt_s,
            final_drift: s.final_drift,
            largest_drift: s.max_abs_drift,
            force_evaluations: r.world.force_evaluations,
        })
        .collect()
}

/// The families of `points`, in the order their integrators first appear, when the points
/// hold more than one dt; none otherwise, since a single dt has no trade to show.
#[must_use]
pub fn families(points: &[Point]) -> Vec<Family> {
    let mut dts: Vec<f64> = points.iter().map(|p| p.dt_s).collect();
    dts.sort_by(f64::total_cmp);
    dts.dedup();
    if dts.len() < 2 {
        return Vec::new();
    }
    let mut out: Vec<Family> = Vec::new();
    for p in points {
        match out.iter_mut().find(|f| f.integrator == p.integrator) {
            Some(f) => f.points.push(*p),
            None => out.push(Family {
                integrator: p.integrator,
                points: vec![*p],
            }),
        }
    }
    for f in &mut out {
        f.points.sort_by(|a, b| b.dt_s.total_cmp(&a.dt_s));
    }
    out
}

#[cfg(test)]
mod tests {
    //! The observed order is the slope of the drift against dt, and round-off has none.
    use super::*;

    fn point(dt_s: f64, largest_drift: f64) -> Point {
        Point {
            integrator: Integrator::Verlet,
            dt_s,
            final_drift: largest_drift,
            largest_drift,
            force_evaluations: (1.0 / dt_s) as u64,
        }
    }

    #[test]
    fn the_order_is_the_slope_and_round_off_has_none() {
        let f = &families(&[
            point(0.002, 4e-6),
            point(0.001, 1e-6),
            point(0.0005, 2.5e-7),
        ])[0];
        let order = f.order().expect("an order");
        assert!((order - 2.0).abs() < 1e-12, "order {order}");
        assert!(f.line().starts_with("verlet: order 2.00"), "{}", f.line());
        let exact = &families(&[point(0.002, 1e-16), point(0.001, 3e-16)])[0];
        assert_eq!(exact.order(), None);
        assert!(exact.line().contains("round-off"), "{}", exact.line());
        assert!(families(&[point(0.001, 1e-6)]).is_empty());
    }
}
