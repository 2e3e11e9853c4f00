//! Helpers shared by the integration tests: building scenes from the table, one-disc worlds,
//! discs colliding under gravity, running the real `discs` binary, and reading what a
//! recording holds.

use discs::forces::{Body, ForceSet};
use discs::integrators::Integrator;
use discs::scenes::{self, Scene, SceneParams};
use discs::simulate::{simulate, Schedule};
use discs::world::World;
use glam::DVec2;
use std::path::PathBuf;
use std::process::Output;

/// `discs` under gravity (9.81 m/s²) in a `width_m × height_m` box with elastic walls located
/// in time, stepped by Verlet at `dt_s`, colliding with restitution `restitution`.
pub fn colliding_under_gravity(
    discs: discs::store::Discs,
    (width_m, height_m): (f64, f64),
    dt_s: f64,
    restitution: f64,
) -> World {
    let forces = ForceSet {
        gravity: Some(discs::forces::Gravity { g_m_s2: 9.81 }),
        ..ForceSet::default()
    };
    let walls = discs::walls::Walls {
        width_m,
        height_m,
        model: discs::walls::WallModel::Exact,
    };
    let mut w = World::new(discs, forces, walls, Integrator::Verlet, dt_s);
    w.law = discs::law::ContactLaw::with_restitution(restitution);
    w.collisions = Some(discs::collide::Collisions::new());
    w
}

/// Build scene `name` from the table with its defaults changed by `edit`.
pub fn scene(name: &str, edit: impl FnOnce(&mut SceneParams)) -> Scene {
    let entry = scenes::find(name).unwrap_or_else(|| panic!("no scene named {name}"));
    let mut params = (entry.defaults)();
    edit(&mut params);
    entry
        .build(params)
        .unwrap_or_else(|e| panic!("scene {name} rejected its parameters: {e}"))
}

/// Side of the box [`lone_disc`] puts its disc in, in metres: large enough that the tests'
/// discs never reach a wall, small enough that coordinates keep round-off near 1e-12 m.
pub const LONE_BOX_M: f64 = 1.0e4;

/// A world with one disc in a [`LONE_BOX_M`]-sided box that it never reaches the walls of.
pub fn lone_disc(
    forces: ForceSet,
    integrator: Integrator,
    dt_s: f64,
    pos_m: DVec2,
    vel_m_s: DVec2,
    body: Body,
) -> World {
    World::one_disc(
        forces,
        (integrator, dt_s),
        LONE_BOX_M,
        (pos_m, vel_m_s),
        body,
    )
}

/// Run [`lone_disc`] for `t_s` seconds and return the final world.
pub fn lone_disc_after(
    forces: ForceSet,
    integrator: Integrator,
    dt_s: f64,
    t_s: f64,
    pos_m: DVec2,
    vel_m_s: DVec2,
    body: Body,
) -> World {
    let mut world = lone_disc(forces, integrator, dt_s, pos_m, vel_m_s, body);
    let steps = (t_s / dt_s).round() as u64;
    let schedule = Schedule {
        steps,
        log_every: steps,
    };
    simulate("lone", &mut world, schedule, &mut ()).expect("no blow-up");
    world
}

/// A fresh, empty folder for one test.
pub fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("create scratch folder");
    dir
}

/// Run the `discs` binary with `args` in folder `cwd`.
pub fn discs(cwd: &std::path::Path, args: &[&str]) -> Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_discs"))
        .args(args)
        .current_dir(cwd)
        .output()
        .expect("run the discs binary")
}

/// Wait until the run writing into `dir` is under way: its temporary recording has grown past
/// `bytes`. Panics after a minute.
pub fn wait_until_recording(dir: &std::path::Path, bytes: u64) {
    let started = std::time::Instant::now();
    let growing = || {
        files_in(dir).iter().any(|f| {
            f.ends_with(".partial") && std::fs::metadata(dir.join(f)).map_or(0, |m| m.len()) > bytes
        })
    };
    while !growing() {
        assert!(
            started.elapsed() < std::time::Duration::from_secs(60),
            "the run never started recording"
        );
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
}

/// Exit code for rejected input.
pub const BAD_INPUT: i32 = 2;

/// Check that `out` is a rejection: exit [`BAD_INPUT`], one line on stderr and no panic.
/// Returns that line; `what` names the case in the messages.
pub fn rejected(out: &Output, what: &str) -> String {
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    assert_eq!(
        out.status.code(),
        Some(BAD_INPUT),
        "{what}: exit {:?}, stderr {stderr}",
        out.status.code()
    );
    assert_eq!(
        stderr.trim_end().lines().count(),
        1,
        "{what}: expected one line, got {stderr:?}"
    );
    assert!(!stderr.contains("panicked"), "{what} panicked: {stderr}");
    stderr
}

/// Files in `dir`, sorted by name.
pub fn files_in(dir: &std::path::Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .expect("read folder")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

/// The measured order of convergence from errors at dt and dt/2.
pub fn observed_order(error_dt: f64, error_half_dt: f64) -> f64 {
    (error_dt / error_half_dt).log2()
}

/// The accuracy lab's sweep of `integrator` on `problem`, with its fitted order asserted
/// within `tolerance` of `theory`; the failure message prints the order and every error.
pub fn assert_fitted_order(
    problem: discs::lab::problems::Problem,
    integrator: Integrator,
    theory: f64,
    tolerance: f64,
) -> discs::lab::Convergence {
    let c = discs::lab::convergence(problem, integrator);
    let errors = sweep_errors(&c);
    let order = c.order.unwrap_or_else(|| {
        panic!(
            "{integrator} on {}: no order could be fitted; errors {errors:?}",
            problem.name()
        )
    });
    assert!(
        (order - theory).abs() <= tolerance,
        "{integrator} on {}: fitted order {order:.3}, theory {theory} ± {tolerance}; errors {errors:?}",
        problem.name()
    );
    c
}

/// The state errors of a sweep, for failure messages.
pub fn sweep_errors(c: &discs::lab::Convergence) -> Vec<String> {
    c.samples
        .iter()
        .map(|s| format!("{:.2e}", s.state_error()))
        .collect()
}

/// Check that the recording `c` logged every one of `components` (such as
/// `Points2D:positions`) to `entity`, naming what it holds when not.
pub fn has(c: &discs::rrd::Contents, entity: &str, components: &[&str]) {
    let logged = c.components.get(entity).unwrap_or_else(|| {
        panic!(
            "no entity {entity}; entities: {:?}",
            c.components.keys().collect::<Vec<_>>()
        )
    });
    for component in components {
        assert!(
            logged.contains(*component),
            "{entity} lacks {component}; it has {logged:?}"
        );
    }
}

/// Watches a run's frames: the deepest overlap of any pair (as a fraction of the smaller
/// radius), the last and the largest |drift|, the last correction, and the frames seen.
#[derive(Default)]
pub struct OverlapWatch {
    pub deepest: f64,
    pub drift: f64,
    pub max_drift: f64,
    pub correction: f64,
    pub frames: u64,
}

impl discs::simulate::Observer for OverlapWatch {
    fn frame(&mut self, f: &discs::simulate::Frame<'_>) -> anyhow::Result<()> {
        let d = &f.world.discs;
        for i in 0..d.len() {
            for j in i + 1..d.len() {
                let depth = d.radius_m[i] + d.radius_m[j] - (d.pos_m[j] - d.pos_m[i]).length();
                self.deepest = self.deepest.max(depth / d.radius_m[i].min(d.radius_m[j]));
            }
        }
        self.drift = f.drift;
        self.max_drift = self.max_drift.max(f.drift.abs());
        self.correction = f.correction;
        self.frames += 1;
        Ok(())
    }
}
