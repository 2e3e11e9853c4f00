//! `drag`: task 3. N identical discs (default 3) start at rest in a row near the top of the
//! box and fall under gravity and Stokes drag. The scene runs once per viscosity (default
//! 0.1, 1 and 10 Pa·s); all runs share one recording, so their speed curves overlay and each
//! approaches its terminal speed m·g/(6πμR).

use super::SceneParams;
use crate::error::InputError;
use crate::forces::Body;
use crate::integrators::Integrator;
use crate::world::Discs;
use glam::DVec2;

pub(super) fn defaults() -> SceneParams {
    SceneParams {
        integrator: Integrator::Rk4,
        n_discs: 3,
        radius_m: 0.1,
        gravity_m_s2: 9.81,
        viscosities_pa_s: vec![0.1, 1.0, 10.0],
        ..SceneParams::default()
    }
}

pub(super) fn discs(p: &SceneParams) -> Result<Discs, InputError> {
    let n = p.n_discs;
    let spacing_m = p.width_m / n as f64;
    if spacing_m < 2.0 * p.radius_m {
        return Err(InputError::new(
            "--n",
            format!(
                "{n} discs of radius {} m do not fit side by side in a {} m wide box (at most {})",
                p.radius_m,
                p.width_m,
                (p.width_m / (2.0 * p.radius_m)).floor()
            ),
        ));
    }
    let body = Body {
        mass_kg: p.mass_kg,
        radius_m: p.radius_m,
    };
    let top_m = p.height_m - p.radius_m;
    let mut discs = Discs::default();
    for i in 0..n {
        let x_m = (i as f64 + 0.5) * spacing_m;
        let shade = (200.0 * i as f64 / n.max(2) as f64) as u8;
        discs.push(
            DVec2::new(x_m, top_m),
            DVec2::ZERO,
            body,
            [40 + shade / 2, 120 + shade / 3, 230],
        );
    }
    Ok(discs)
}
