//! `drag`: task 3. N identical discs (default 3) start at rest in a row near the top of the
//! box and fall under gravity and Stokes drag. The scene runs once per viscosity (default
//! 1, 3 and 10 Pa·s); all runs share one recording, each in its own vertical lane and
//! colour, so the falls can be compared side by side and the speed curves overlay, each
//! approaching its terminal speed m·g/(6πμR): 5.2, 1.7 and 0.52 m/s for the default 1 kg
//! discs of radius 0.1 m. The relaxation times τ = m/(6πμR), 0.53, 0.18 and 0.053 s, are all
//! short enough that every run reaches its terminal speed within the box's 10 m (the fastest,
//! at 1 Pa·s, is at 95% of it after 3τ and 5.7 m), so the plot shows the lecture's story: faster in thinner fluids,
//! each levelling off at its own limit.

use super::lane::Lane;
use super::params::SceneParams;
use super::random;
use crate::error::InputError;
use crate::forces::Body;
use crate::integrators::Integrator;
use crate::param::Param;
use crate::store::Discs;
use glam::DVec2;

pub(super) fn defaults() -> SceneParams {
    SceneParams {
        integrator: Integrator::Rk4,
        n_discs: 3,
        radius_m: 0.1,
        gravity_m_s2: 9.81,
        viscosities_pa_s: vec![1.0, 3.0, 10.0],
        ..SceneParams::default()
    }
}

pub(super) fn discs(p: &SceneParams, lane: Lane) -> Result<Discs, InputError> {
    let n = p.n_discs;
    let lane_m = p.width_m / lane.count as f64;
    let spacing_m = lane_m / n as f64;
    if spacing_m < 2.0 * p.radius_m {
        return Err(InputError::param(
            Param::N,
            format!(
                "{n} discs of radius {} m do not fit side by side in a {lane_m} m wide lane ({} m box, {} runs); at most {}",
                p.radius_m,
                p.width_m,
                lane.count,
                (lane_m / (2.0 * p.radius_m)).floor()
            ),
        ));
    }
    let body = Body {
        mass_kg: p.mass_kg,
        radius_m: p.radius_m,
    };
    let top_m = p.height_m - p.radius_m;
    let color = random::hsv_to_rgb(lane.index as f64 / lane.count as f64, 0.7, 0.95);
    let mut discs = Discs::default();
    for i in 0..n {
        let x_m = lane.index as f64 * lane_m + (i as f64 + 0.5) * spacing_m;
        discs.push(DVec2::new(x_m, top_m), DVec2::ZERO, body, color);
    }
    Ok(discs)
}
