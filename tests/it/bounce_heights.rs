//! Wall bounces exact in time. A ball under gravity is a parabola between bounces; with the
//! moment of impact located inside the step, the integrator's own trajectory is reflected
//! where it meets the floor. So with restitution 1 every bounce must return to the drop
//! height, to 1e-9 relative over 1000 bounces, for every integrator of order ≥ 2; and with
//! e = 0.3, 0.5, 0.8 and 0.95 each apex must be e² times the one before, to 1e-6. The
//! lecture's flip at the end of the step, kept for teaching, must gain more than 10% of the
//! height over 100 bounces, where the exact walls keep the same ball's.

use discs::integrators::Integrator;
use discs::lab::{self, bounce};
use discs::walls::WallModel;

/// Allowed |h_k/h_0 − 1| over 1000 elastic bounces.
const ELASTIC_HEIGHT_REL: f64 = 1e-9;
/// Allowed |h_{k+1}/h_k − e²|.
const RATIO_ABS: f64 = 1e-6;

fn second_order_and_up() -> impl Iterator<Item = Integrator> {
    Integrator::ALL.into_iter().filter(|i| i.order() >= 2)
}

#[test]
fn elastic_bounces_return_to_the_drop_height() {
    for integrator in second_order_and_up() {
        let h = bounce::bounce_heights(integrator, 1.0, lab::BOUNCE_DT_S, 1000, WallModel::Exact);
        assert_eq!(
            h.len(),
            1001,
            "{integrator}: recorded {} bounces of 1000",
            h.len() - 1
        );
        let worst = bounce::worst_height_error(&h);
        assert!(worst < ELASTIC_HEIGHT_REL, "{integrator}: a bounce height is off the drop height by {worst:.2e} relative, allowed {ELASTIC_HEIGHT_REL:e}");
    }
}

#[test]
fn each_inelastic_bounce_keeps_e_squared_of_the_height() {
    for integrator in second_order_and_up() {
        for e in lab::RESTITUTIONS {
            let h = bounce::bounce_heights(integrator, e, lab::BOUNCE_DT_S, 50, WallModel::Exact);
            assert!(
                h.len() >= 4,
                "{integrator}, e = {e}: only {} bounces recorded",
                h.len() - 1
            );
            let worst = bounce::worst_ratio_error(&h, e);
            assert!(worst < RATIO_ABS, "{integrator}, e = {e}: h'/h is off e² = {} by {worst:.2e}, allowed {RATIO_ABS:e}; heights {h:?}", e * e);
        }
    }
}

/// The least relative gain of the apex over 100 bounces with the lecture's flip: the clamp to
/// the wall at the step's end adds potential energy at every bounce (measured +22%).
const LECTURE_FLIP_GAIN: f64 = 0.1;

#[test]
fn the_lectures_end_of_step_flip_gains_energy() {
    let h = bounce::bounce_heights(Integrator::Rk4, 1.0, 1e-3, 100, WallModel::Lecture);
    let change = h.last().unwrap() / h[0] - 1.0;
    assert!(
        change > LECTURE_FLIP_GAIN,
        "100 bounces with the lecture's flip changed the height by {change:+.2e}; it should gain \
         more than {LECTURE_FLIP_GAIN:+e}"
    );
    // The exact walls, on the same ball, keep it: the gain is the flip's.
    let exact = bounce::bounce_heights(Integrator::Rk4, 1.0, 1e-3, 100, WallModel::Exact);
    let kept = exact.last().unwrap() / exact[0] - 1.0;
    assert!(
        kept.abs() < 1e-3 * LECTURE_FLIP_GAIN,
        "the exact walls changed the same ball's height by {kept:+.2e}"
    );
}
