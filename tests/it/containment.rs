//! The lecture's task 1: a disc never sticks out past a wall. After every step,
//! R ≤ x ≤ W − R and R ≤ y ≤ H − R must hold for every disc, at any speed and any dt: here
//! up to 10⁷ m/s (10⁶ box widths per second), steps up to 1 s, inelastic walls, strong
//! gravity and discs nearly as large as the box, with every integrator.

use crate::common;

use discs::integrators::Integrator;
use discs::scenes::SceneParams;
use discs::simulate::{Frame, Observer};

/// Checks every reported frame and remembers the worst violation.
#[derive(Default)]
struct Containment {
    frames: u64,
    violation: Option<String>,
}

impl Observer for Containment {
    fn frame(&mut self, f: &Frame<'_>) -> anyhow::Result<()> {
        self.frames += 1;
        let d = &f.world.discs;
        for i in 0..d.len() {
            if self.violation.is_none() && !f.world.walls.contains(d.pos_m[i], d.radius_m[i]) {
                self.violation = Some(format!(
                    "disc {i} (R = {} m) at {:?} m after step {}",
                    d.radius_m[i], d.pos_m[i], f.world.steps_taken
                ));
            }
        }
        Ok(())
    }
}

fn assert_contained(scene: &str, what: &str, edit: impl Fn(&mut SceneParams)) {
    for integrator in Integrator::ALL {
        let mut s = common::scene(scene, |p| {
            edit(p);
            p.integrator = integrator;
            p.log_every = Some(1);
        });
        let steps = s.params.steps();
        let mut check = Containment::default();
        s.simulate(&mut check).expect("no blow-up");
        assert_eq!(
            check.frames,
            (steps + 1) * s.runs.len() as u64,
            "every step must be checked"
        );
        assert!(
            check.violation.is_none(),
            "{scene}, {what}, {integrator}: {}",
            check.violation.unwrap()
        );
    }
}

#[test]
fn discs_at_a_million_box_widths_per_second_stay_inside() {
    assert_contained("discs", "10⁷ m/s, dt 1 ms", |p| {
        p.n_discs = 10;
        p.speed_m_s = 1e7;
        p.duration_s = 0.05;
    });
}

#[test]
fn huge_steps_stay_inside() {
    assert_contained("discs", "dt 1 s, 40 m/s", |p| {
        p.n_discs = 50;
        p.speed_m_s = 40.0;
        p.dt_s = 1.0;
        p.duration_s = 200.0;
    });
}

#[test]
fn inelastic_walls_under_strong_gravity_stay_inside() {
    assert_contained("discs", "g = 1000 m/s², e = 0.3, dt 10 ms", |p| {
        p.gravity_m_s2 = 1000.0;
        p.restitution = 0.3;
        p.speed_m_s = 100.0;
        p.dt_s = 0.01;
        p.duration_s = 5.0;
    });
}

#[test]
fn a_disc_almost_as_large_as_the_box_stays_inside() {
    assert_contained("bounce", "R = 4.99 m in a 10 m box, 10⁴ m/s", |p| {
        p.radius_m = 4.99;
        p.speed_m_s = 1e4;
        p.duration_s = 1.0;
    });
}

#[test]
fn long_runs_of_the_shipped_scenes_stay_inside() {
    for scene in ["ball", "bounce", "discs", "drag", "orbit"] {
        assert_contained(scene, "default parameters, 10 s", |p| p.duration_s = 10.0);
    }
}
