//! Scene files: every file in `scenes/` parses, builds, runs and records, and its physics is
//! the closed form it states (Newton's cradle passes the motion down the line, the light disc
//! of the stacked drop rises to the height momentum exchange predicts, the orbit has
//! eccentricity 0.6 and its Kepler period, the break keeps its energy ledger). A built-in
//! scene written with `--print-scene`, or with every disc listed by `--print-discs`, and run
//! back reproduces the built-in scene bit for bit.
//! A broken file is rejected in one line naming the file, the line and the field, with exit 2,
//! and no recording is written; over 300 random files, mangled or not, every file is either
//! built and run or rejected naming one of its lines, and none panics. A group option set in
//! a file (`radius_ratio`) draws the same discs as its flag on the built-in scene, and a
//! radius ratio of 1 makes equal discs that cover exactly the asked area fraction. A TOML
//! syntax error names the field on its line, and says what a value of that field looks like.
//! A disc's vector takes exactly its length: a longer or shorter array (`[2,1, 3,0]`, decimal
//! commas) is rejected quoting every value written, never cut short to run as `[2, 1]`.

use crate::common;

use discs::param::Param;
use discs::scenes::file::{GroupFlags, SceneFile, Source};
use discs::scenes::{self, Scene, SceneParams, Value};
use discs::simulate::{simulate, Frame, Observer, Schedule};
use discs::world::World;
use glam::DVec2;
use std::path::{Path, PathBuf};

/// Velocities after the cradle's impact, m/s: exact exchange up to round-off.
const CRADLE_TOL_M_S: f64 = 1e-9;
/// The stacked drop's apex height against the closed form, in metres: contacts are located
/// on the exact parabolas, so only round-off remains.
const APEX_TOL_M: f64 = 1e-9;
/// The orbit's eccentricity from its measured pericentre and apocentre (sampled every step
/// of 1 ms; the 1 mm softening shifts it by about 1e-6).
const ECCENTRICITY_TOL: f64 = 1e-3;
/// The orbit's period from its apocentre passages, relative.
const PERIOD_TOL: f64 = 1e-3;
/// |E_kin + E_pot + E_diss − E0| / E0 over the billiard break (inelastic contacts and drag).
const LEDGER_TOL: f64 = 1e-9;

fn scenes_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes")
}

fn ready_files() -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(scenes_dir())
        .expect("scenes/ exists")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    files
}

fn source(path: &Path) -> Source {
    Source {
        file: path.display().to_string(),
        text: std::fs::read_to_string(path).expect("read the scene file"),
    }
}

/// The scene a file builds with no flags.
fn load(path: &Path) -> Scene {
    let src = source(path);
    src.scene("scene")
        .unwrap_or_else(|e| panic!("{} is rejected: {e}", path.display()))
}

/// The scene file `name` in `scenes/`, with `edit` applied to its parameters as flags would.
fn ready(name: &str, edit: impl FnOnce(&mut SceneParams)) -> Scene {
    let src = source(&scenes_dir().join(name));
    let file = src.parse().expect("parses");
    let mut p = file.params(&src).expect("its parameters");
    edit(&mut p);
    file.build(&src, "scene", p, &GroupFlags::default(), |_| true)
        .expect("builds")
}

fn run_for(world: &mut World, steps: u64, observer: &mut impl Observer) {
    simulate(
        "test",
        world,
        Schedule {
            steps,
            log_every: 1,
        },
        observer,
    )
    .expect("no blow-up");
}

#[test]
fn every_ready_file_runs_and_records() {
    let files = ready_files();
    for name in [
        "newtons-cradle.toml",
        "billiard-break.toml",
        "two-drops.toml",
        "orbit-e06.toml",
    ] {
        assert!(
            files.iter().any(|f| f.ends_with(name)),
            "scenes/{name} is missing; found {files:?}"
        );
    }
    let dir = common::scratch("scene-files-run");
    for file in &files {
        let scene = load(file);
        assert!(!scene.runs.is_empty() && scene.runs.iter().all(|r| !r.world.discs.is_empty()));
        let out = dir.join("out.rrd");
        let _ = std::fs::remove_file(&out);
        let args = [
            "run",
            file.to_str().expect("utf-8 path"),
            "--steps",
            "100",
            "--log-every",
            "10",
            "--quiet",
            "--save",
            out.to_str().expect("utf-8 path"),
        ];
        let run = common::discs(&dir, &args);
        assert!(
            run.status.success(),
            "discs {args:?}: {}",
            String::from_utf8_lossy(&run.stderr)
        );
        let c = discs::rrd::read(&out).expect("a valid recording");
        for r in &scene.runs {
            let entity = format!("/world/{}/discs", r.label);
            assert_eq!(
                c.rows.get(&entity).copied(),
                Some(11),
                "{}: {entity} should have 11 frames; entities {:?}",
                file.display(),
                c.rows.keys().collect::<Vec<_>>()
            );
        }
    }
}

/// Disc `id`'s velocity.
fn velocity(world: &World, id: u32) -> DVec2 {
    let d = &world.discs;
    d.vel_m_s[d.slot_of(id).expect("disc exists")]
}

#[test]
fn the_cradle_passes_the_motion_down_the_line() {
    let mut scene = load(&scenes_dir().join("newtons-cradle.toml"));
    let world = &mut scene.runs[0].world;
    assert_eq!(world.discs.label_by_id, ["1", "2", "3", "4", "5"]);
    // Disc 1 reaches disc 2 at 0.5 s; disc 5 reaches the wall at 5.75 s.
    run_for(world, 2000, &mut ());
    for id in 0..5 {
        let expected = if id == 4 { 1.0 } else { 0.0 };
        let v = velocity(world, id);
        assert!(
            (v.x - expected).abs() < CRADLE_TOL_M_S && v.y.abs() < CRADLE_TOL_M_S,
            "disc {} moves at {v} m/s after the impact, expected ({expected}, 0)",
            id + 1
        );
    }
}

/// The stacked drop in closed form: the apex height of the light disc for restitution `e`
/// (floor and contact alike), from the file's heights, radii and masses.
fn stacked_apex_m(e: f64, g: f64) -> f64 {
    let (y1, r1, m1) = (0.8_f64, 0.3, 1.0);
    let (y2, r2, m2) = (1.251_f64, 0.15, 0.1);
    let gap_m = y2 - y1 - r1 - r2;
    let v = (2.0 * g * (y1 - r1)).sqrt();
    // Both fall alike until the heavy disc meets the floor; it leaves at e·v, and the gap
    // closes at (1 + e)·v, their accelerations being equal.
    let tau = gap_m / ((1.0 + e) * v);
    let u1 = e * v - g * tau;
    let u2 = -v - g * tau;
    let y2_contact = y2 - (y1 - r1) - v * tau - 0.5 * g * tau * tau;
    let u2_after = u2 + (1.0 + e) * m1 / (m1 + m2) * (u1 - u2);
    y2_contact + u2_after * u2_after / (2.0 * g)
}

#[test]
fn the_light_disc_of_the_stacked_drop_rises_to_the_closed_form() {
    for e in [1.0, 0.5] {
        let mut scene = ready("two-drops.toml", |p| p.restitution = e);
        let g = scene.params.gravity_m_s2;
        let world = &mut scene.runs[0].world;
        // 0.6 s: past the contact at 0.32 s, before the light disc's apex.
        run_for(world, 600, &mut ());
        let d = &world.discs;
        let light = d.slot_of(1).expect("the light disc");
        let v = d.vel_m_s[light];
        assert!(
            v.y > 0.0,
            "e = {e}: the light disc should be rising, v = {v}"
        );
        let apex_m = d.pos_m[light].y + v.y * v.y / (2.0 * g);
        let expected = stacked_apex_m(e, g);
        assert!(
            (apex_m - expected).abs() < APEX_TOL_M,
            "e = {e}: apex {apex_m} m, closed form {expected} m, off by {:.2e} m",
            apex_m - expected
        );
    }
}

/// The orbit's pericentre and apocentre distances and the times of its apocentre passages.
#[derive(Default)]
struct Orbit {
    centre_m: DVec2,
    r_min_m: f64,
    r_max_m: f64,
    last: Option<(f64, f64)>,
    rising: bool,
    apocentres_s: Vec<f64>,
}

impl Observer for Orbit {
    fn frame(&mut self, frame: &Frame<'_>) -> anyhow::Result<()> {
        let w = frame.world;
        let r = (w.discs.pos_m[0] - self.centre_m).length();
        self.r_min_m = self.r_min_m.min(r);
        self.r_max_m = self.r_max_m.max(r);
        let t = w.time_s();
        if let Some((_, r_last)) = self.last {
            let rising = r > r_last;
            if self.rising && !rising {
                self.apocentres_s.push(t);
            }
            self.rising = rising;
        }
        self.last = Some((t, r));
        Ok(())
    }
}

#[test]
fn the_orbit_file_has_eccentricity_0_6_and_the_kepler_period() {
    let mut scene = load(&scenes_dir().join("orbit-e06.toml"));
    let steps = scene.schedule().steps;
    let k = scene.params.central_strength_m3_s2;
    let centre_m = 0.5 * DVec2::new(scene.params.width_m, scene.params.height_m);
    let mut orbit = Orbit {
        centre_m,
        r_min_m: f64::INFINITY,
        ..Orbit::default()
    };
    run_for(&mut scene.runs[0].world, steps, &mut orbit);
    let e = (orbit.r_max_m - orbit.r_min_m) / (orbit.r_max_m + orbit.r_min_m);
    assert!(
        (e - 0.6).abs() < ECCENTRICITY_TOL,
        "eccentricity {e} (r from {} to {} m), expected 0.6",
        orbit.r_min_m,
        orbit.r_max_m
    );
    let a = 0.5 * (orbit.r_min_m + orbit.r_max_m);
    let kepler_s = std::f64::consts::TAU * (a * a * a / k).sqrt();
    let passes = &orbit.apocentres_s;
    assert!(passes.len() >= 4, "apocentre passages {passes:?}");
    let period_s = (passes[passes.len() - 1] - passes[0]) / (passes.len() - 1) as f64;
    assert!(
        ((period_s - kepler_s) / kepler_s).abs() < PERIOD_TOL,
        "period {period_s} s, Kepler's 2π√(a³/k) = {kepler_s} s"
    );
}

#[test]
fn the_billiard_break_keeps_its_ledger_and_scatters_the_rack() {
    let mut scene = load(&scenes_dir().join("billiard-break.toml"));
    let schedule = scene.schedule();
    let run = &mut scene.runs[0];
    let summary = simulate(&run.label, &mut run.world, schedule, &mut ()).expect("no blow-up");
    assert!(
        summary.max_abs_drift < LEDGER_TOL,
        "the break's ledger drifts by up to {:.2e} of E0",
        summary.max_abs_drift
    );
    let e = summary.final_energy;
    assert!(
        e.dissipated_j > 0.5 * summary.initial_energy.kinetic_j,
        "contacts and drag should take most of the cue's energy over 8 s; E_diss {} J of {} J",
        e.dissipated_j,
        summary.initial_energy.kinetic_j
    );
    let moved = (1..16)
        .filter(|&id| velocity(&run.world, id).length() > 0.0)
        .count();
    assert!(moved >= 10, "only {moved} of 15 racked balls moved");
}

/// `Debug` prints every f64 in full, so equal strings mean bit-identical worlds (and
/// distinguish −0 from +0, which `==` does not).
fn fingerprint(scene: &Scene) -> String {
    format!("{:?}", scene.runs)
}

/// Where two fingerprints first differ, with some context, or `None` when they are equal.
fn first_difference(a: &str, b: &str) -> Option<String> {
    let at = a.bytes().zip(b.bytes()).position(|(x, y)| x != y);
    let at = match at {
        Some(at) => at,
        None if a.len() == b.len() => return None,
        None => a.len().min(b.len()),
    };
    let from = a.floor_char_boundary(at.saturating_sub(120));
    let to = |s: &str| s.floor_char_boundary((at + 80).min(s.len()));
    Some(format!(
        "at byte {at}:\n  built-in: …{}\n  file:     …{}",
        &a[from..to(a)],
        &b[from..to(b)]
    ))
}

fn round_trip(name: &str, edit: impl FnOnce(&mut SceneParams)) -> (Scene, Scene, String) {
    let entry = scenes::find(name).expect("a built-in scene");
    let mut params = (entry.defaults)();
    edit(&mut params);
    let builtin = entry.build(params.clone()).expect("builds");
    let text = SceneFile::of_builtin(entry, &params)
        .and_then(|f| f.to_toml("test"))
        .expect("prints");
    let src = Source {
        file: "printed.toml".to_owned(),
        text: text.clone(),
    };
    let from_file = src
        .scene("printed")
        .unwrap_or_else(|e| panic!("{name}: the printed scene is rejected: {e}\n{text}"));
    (builtin, from_file, text)
}

#[test]
fn every_builtin_scene_printed_and_read_back_is_the_same_scene_bit_for_bit() {
    for entry in scenes::SCENES {
        let (builtin, from_file, text) = round_trip(entry.name, |_| {});
        let differs = first_difference(&fingerprint(&builtin), &fingerprint(&from_file));
        assert!(
            differs.is_none(),
            "{}: the printed file builds other worlds, {}\n{text}",
            entry.name,
            differs.unwrap_or_default()
        );
        assert_eq!(builtin.name, from_file.name);
        assert_eq!(builtin.phase, from_file.phase);
        assert_eq!(builtin.schedule(), from_file.schedule(), "{}", entry.name);
    }
    // Flags before printing are kept too, and the runs stay identical to the last step.
    let (mut builtin, mut from_file, _) = round_trip("collisions", |p| {
        p.n_discs = 120;
        p.seed = 7;
        p.restitution = 0.8;
        p.duration_s = 0.3;
    });
    let (a, b) = (builtin.simulate(&mut ()), from_file.simulate(&mut ()));
    assert_eq!(format!("{a:?}"), format!("{b:?}"), "the summaries differ");
    // After the run, the discs (the worlds also hold the contact stage's wall-clock timings).
    let discs = |s: &Scene| {
        format!(
            "{:?}",
            s.runs.iter().map(|r| &r.world.discs).collect::<Vec<_>>()
        )
    };
    let differs = first_difference(&discs(&builtin), &discs(&from_file));
    assert!(
        differs.is_none(),
        "after the run, {}",
        differs.unwrap_or_default()
    );
}

#[test]
fn the_round_trip_check_would_catch_a_value_printed_short() {
    // Guard against the check above passing vacuously: a file whose numbers are printed to
    // six digits (as `{:.6}` would) must build another world.
    let (builtin, _, text) = round_trip("bounce", |_| {});
    let short = text.replace("3.3333333333333335", "3.333333");
    assert_ne!(
        short, text,
        "the printed bounce should hold y = H/3 in full"
    );
    let src = Source {
        file: "short.toml".to_owned(),
        text: short,
    };
    let rounded = src.scene("short").expect("still a valid file");
    assert!(first_difference(&fingerprint(&builtin), &fingerprint(&rounded)).is_some());
}

#[test]
fn print_scene_piped_into_run_reproduces_the_builtin_run() {
    let dir = common::scratch("scene-files-pipe");
    // (`--print-discs` lists every disc drawn from the groups: the same discs, so the same
    // run, for a program that reads only `[[disc]]` entries.)
    let sleeping_pile = &["--restitution", "0.5", "--n", "300", "--steps", "1500"][..];
    for (scene, extra, print) in [
        ("bounce", &[][..], "--print-scene"),
        ("discs", &["--steps", "3000"][..], "--print-scene"),
        ("collisions", sleeping_pile, "--print-discs"),
    ] {
        let direct = common::discs(
            &dir,
            &[&[scene, "--save", "direct.rrd"][..], extra].concat(),
        );
        let printed = common::discs(&dir, &[&[scene, print][..], extra].concat());
        assert!(printed.status.success());
        assert!(
            !dir.join(format!("{scene}.rrd")).exists(),
            "{print} must not run the scene"
        );
        if print == "--print-discs" {
            let text = String::from_utf8_lossy(&printed.stdout);
            assert!(
                text.matches("[[disc]]").count() == 300 && !text.contains("[[random]]"),
                "--print-discs should list the 300 discs and no group"
            );
        }
        let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_discs"))
            .args(["run", "-", "--save", "piped.rrd"])
            .current_dir(&dir)
            .stdin(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .stdout(std::process::Stdio::piped())
            .spawn()
            .expect("run discs");
        use std::io::Write as _;
        child
            .stdin
            .take()
            .expect("stdin")
            .write_all(&printed.stdout)
            .expect("pipe the file");
        let piped = child.wait_with_output().expect("discs run -");
        let summary = |out: &std::process::Output| {
            let text = String::from_utf8_lossy(&out.stderr).to_string()
                + &String::from_utf8_lossy(&out.stdout);
            // The summary without its wall time and file name.
            let line = text.lines().last().unwrap_or_default().to_owned();
            let steps = line.split(" in ").next().unwrap_or_default().to_owned();
            let drift = line
                .split("final drift ")
                .nth(1)
                .and_then(|s| s.split(';').next())
                .unwrap_or_default()
                .to_owned();
            (steps, drift)
        };
        assert!(
            piped.status.success(),
            "{}",
            String::from_utf8_lossy(&piped.stderr)
        );
        assert_eq!(summary(&direct), summary(&piped), "{scene} {print}");
        assert!(!summary(&direct).1.is_empty(), "{scene}: no summary line");
    }
}

/// (file text, the line the error must name, what it must name there)
const BROKEN: &[(&str, usize, &str)] = &[
    (
        "[run]\ndt_s = 0\n[[disc]]\nposition_m = [5, 5]\n",
        2,
        "run.dt_s",
    ),
    ("[run]\ndtt = 0.1\n", 2, "dtt"),
    ("colour = 1\n", 1, "colour"),
    (
        "[run]\nintegrator = \"leapfrog\"\n[[disc]]\nposition_m = [5, 5]\n",
        2,
        "run.integrator",
    ),
    ("[box]\nwidth_m = \"wide\"\n", 2, "box.width_m"),
    (
        "[box]\nwidth_m = 10\nrestitution = 1.5\n[[disc]]\nposition_m = [5, 5]\n",
        3,
        "box.restitution",
    ),
    ("[box]\nwalls = \"sticky\"\n", 2, "box.walls"),
    (
        "[forces]\nviscosities_pa_s = [1, -2]\n[[disc]]\nposition_m = [5, 5]\n",
        2,
        "forces.viscosities_pa_s",
    ),
    (
        "[[disc]]\nposition_m = [5, 5]\n\n[[disc]]\nposition_m = [11, 5]\n",
        5,
        "disc[1].position_m",
    ),
    (
        "[[disc]]\nposition_m = [5, 5]\nmass_kg = -1\n",
        3,
        "disc[0].mass_kg",
    ),
    (
        "[[disc]]\nposition_m = [5, 5]\nradius_m = 6\n",
        3,
        "disc[0].radius_m",
    ),
    (
        "[[disc]]\nposition_m = [5, 5]\ncolor_rgb = [255, 0, 300]\n",
        3,
        "disc[0].color_rgb",
    ),
    ("[[disc]]\nvelocity_m_s = [1, 0]\n", 1, "disc"),
    ("[[disc]]\nposition_m = [5, 5, 5]\n", 2, "disc[0].position_m"),
    ("[[random]]\nn = 0\n", 2, "random[0].n"),
    (
        "[[random]]\nn = 10\nlayout = \"spiral\"\n",
        3,
        "random[0].layout",
    ),
    ("[[random]]\nn = 100000\nradius_m = 0.5\n", 2, "random[0].n"),
    (
        "[[random]]\nn = 10\narea_fraction = 0.9\n",
        3,
        "random[0].area_fraction",
    ),
    (
        "[box]\ncollide = true\n[[disc]]\nposition_m = [5, 5]\n[[disc]]\nposition_m = [5.3, 5]\n",
        5,
        "disc[1]",
    ),
    (
        "[run]\nsteps = 10\nduration_s = 1\n[[disc]]\nposition_m = [5, 5]\n",
        2,
        "run.steps",
    ),
    (
        "[run]\ntolerance = 1e-6\n[[disc]]\nposition_m = [5, 5]\n",
        2,
        "run.tolerance",
    ),
    ("[run]\n", 1, "disc"),
    (
        "[[random]]\nn = 10\nregion_m = [0, 0, 20, 5]\n",
        3,
        "random[0].region_m",
    ),
    (
        "[[random]]\nn = 10\nlayout = \"orbits\"\nregion_m = [0, 0, 5, 5]\n",
        4,
        "random[0].region_m",
    ),
    (
        "[[random]]\nn = 500\nradius_m = 0.2\nregion_m = [0, 0, 2, 2]\n",
        2,
        "random[0].n",
    ),
    ("[run\ndt_s = 1\n", 1, "bad.toml:1"),
    // Two groups each within the limit, together over it.
    (
        "[[random]]\nn = 6000000\narea_fraction = 0.01\n[[random]]\nn = 6000000\narea_fraction = 0.01\n",
        1,
        "random: the scene holds 12000000 discs",
    ),
];

#[test]
fn each_broken_file_is_rejected_in_one_line_naming_its_line_and_field() {
    let dir = common::scratch("scene-files-broken");
    std::fs::write(dir.join("bad.rrd"), b"keep me").expect("write");
    for (text, line, field) in BROKEN {
        std::fs::write(dir.join("bad.toml"), text).expect("write the file");
        let out = common::discs(&dir, &["run", "bad.toml", "--save", "bad.rrd"]);
        let stderr = common::rejected(&out, &format!("{text:?}"));
        let place = format!("bad.toml:{line}: ");
        assert!(
            stderr.contains(&place) && stderr.contains(field),
            "{text:?}: expected {place}… {field}, got {stderr}"
        );
        assert_eq!(
            std::fs::read(dir.join("bad.rrd")).expect("still there"),
            b"keep me",
            "{text:?}: the existing recording was touched"
        );
    }
}

/// (a disc field as written, what the error must quote): each array of the wrong length.
const WRONG_LENGTH: &[(&str, &str)] = &[
    ("position_m = [2,1, 3,0]", "got 4 ([2, 1, 3, 0])"),
    ("position_m = [4,0, 2,0]", "got 4 ([4, 0, 2, 0])"),
    ("position_m = [4.0]", "got 1 ([4])"),
    (
        "position_m = [4.0, 2.0]\nvelocity_m_s = [4.0, 2.0, 7.0]",
        "got 3 ([4, 2, 7])",
    ),
    (
        "position_m = [4.0, 2.0]\ncolor_rgb = [255,200,0,9]",
        "got 4 ([255, 200, 0, 9])",
    ),
];

#[test]
fn a_vector_takes_exactly_its_length_and_the_error_quotes_it() {
    let dir = common::scratch("scene-files-lengths");
    for (fields, quoted) in WRONG_LENGTH {
        let text = format!("[[disc]]\n{fields}\n");
        std::fs::write(dir.join("bad.toml"), &text).expect("write the file");
        let out = common::discs(&dir, &["run", "bad.toml", "--save", "bad.rrd"]);
        let stderr = common::rejected(&out, &format!("{text:?}"));
        let field = fields.lines().last().and_then(|l| l.split(' ').next());
        let field = format!("disc[0].{}", field.expect("a field"));
        assert!(
            stderr.contains(&field) && stderr.contains("exactly") && stderr.contains(quoted),
            "{text:?}: expected {field}: … exactly … {quoted}, got {stderr}"
        );
        assert!(
            !dir.join("bad.rrd").exists(),
            "{text:?}: a recording was written"
        );
    }
}

#[test]
fn a_groups_radius_error_names_its_region_not_the_box() {
    let dir = common::scratch("scene-files-region");
    let text = "[[random]]\nn = 5\nradius_m = 0.8\nregion_m = [0, 0, 6, 1]\n";
    std::fs::write(dir.join("bad.toml"), text).expect("write the file");
    let out = common::discs(&dir, &["run", "bad.toml", "--save", "bad.rrd"]);
    let stderr = common::rejected(&out, text);
    assert!(
        stderr.contains("random[0].radius_m") && stderr.contains("the 6 × 1 m region"),
        "expected the group's 6 × 1 m region, got {stderr}"
    );
}

#[test]
fn flags_override_the_file_and_their_errors_name_the_flag() {
    let dir = common::scratch("scene-files-flags");
    let file = scenes_dir().join("two-drops.toml");
    let file = file.to_str().expect("utf-8 path");
    let out = common::discs(&dir, &["run", file, "--dt", "0", "--quiet"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(common::BAD_INPUT), "{stderr}");
    assert!(stderr.starts_with("error: --dt: "), "{stderr}");
    let out = common::discs(&dir, &["run", file, "--n", "5", "--quiet"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(common::BAD_INPUT), "{stderr}");
    assert!(
        stderr.contains("--n") && stderr.contains("[[random]]"),
        "{stderr}"
    );
    let out = common::discs(&dir, &["run", file, "--dt", "0.01,0.005", "--quiet"]);
    let stderr = common::rejected(&out, "--dt with two values");
    assert!(stderr.contains("--dt: takes one value"), "{stderr}");
    // A flag that changes the scene: the printed merge holds it.
    let out = common::discs(
        &dir,
        &["run", file, "--restitution", "0.5", "--print-scene"],
    );
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("restitution = 0.5"), "{text}");
}

/// Random scene files checked by [`random_files_build_or_name_a_line_and_never_panic`].
const RANDOM_FILES: u64 = 300;

/// A TOML number that is usually sensible and sometimes not: zero, negative, NaN or
/// infinite one time in ten.
fn wild_number(rng: &mut rand_pcg::Pcg64, lo: f64, hi: f64) -> String {
    use rand::Rng;
    match rng.random_range(0..40) {
        0 => "0".to_owned(),
        1 => format!("{}", -rng.random_range(lo..hi)),
        2 => "nan".to_owned(),
        3 => "-inf".to_owned(),
        _ => format!("{:?}", rng.random_range(lo..hi)),
    }
}

fn random_file(case: u64) -> String {
    use rand::{Rng, SeedableRng};
    let mut rng = rand_pcg::Pcg64::seed_from_u64(case);
    let mut t = String::new();
    let maybe = |rng: &mut rand_pcg::Pcg64, t: &mut String, key: &str, value: String| {
        if rng.random_bool(0.6) {
            t.push_str(&format!("{key} = {value}\n"));
        }
    };
    t.push_str("[run]\n");
    let integrator =
        ["verlet", "rk4", "ias15", "euler", "dopri5", "blanes-moan6"][rng.random_range(0..6)];
    maybe(&mut rng, &mut t, "integrator", format!("\"{integrator}\""));
    let dt = wild_number(&mut rng, 1e-4, 0.05);
    maybe(&mut rng, &mut t, "dt_s", dt);
    t.push_str("steps = 50\n");
    t.push_str("[box]\n");
    for key in ["width_m", "height_m"] {
        let v = wild_number(&mut rng, 9.5, 20.0);
        maybe(&mut rng, &mut t, key, v);
    }
    let e = wild_number(&mut rng, 0.0, 1.05);
    maybe(&mut rng, &mut t, "restitution", e);
    let collide = rng.random_bool(0.5);
    maybe(&mut rng, &mut t, "collide", collide.to_string());
    t.push_str("[forces]\n");
    let g = wild_number(&mut rng, 0.0, 50.0);
    maybe(&mut rng, &mut t, "gravity_m_s2", g);
    let mu = wild_number(&mut rng, 0.0, 5.0);
    maybe(&mut rng, &mut t, "viscosities_pa_s", format!("[{mu}]"));
    let k = wild_number(&mut rng, 0.0, 100.0);
    maybe(&mut rng, &mut t, "central_strength_m3_s2", k);
    for _ in 0..rng.random_range(0..4) {
        t.push_str("[[disc]]\n");
        let (x, y) = (
            wild_number(&mut rng, 0.0, 12.0),
            wild_number(&mut rng, 0.0, 12.0),
        );
        t.push_str(&format!("position_m = [{x}, {y}]\n"));
        let (vx, vy) = (
            wild_number(&mut rng, -5.0, 5.0),
            wild_number(&mut rng, -5.0, 5.0),
        );
        maybe(&mut rng, &mut t, "velocity_m_s", format!("[{vx}, {vy}]"));
        let r = wild_number(&mut rng, 0.01, 0.4);
        maybe(&mut rng, &mut t, "radius_m", r);
        let m = wild_number(&mut rng, 0.01, 10.0);
        maybe(&mut rng, &mut t, "mass_kg", m);
    }
    for _ in 0..rng.random_range(0..3) {
        t.push_str("[[random]]\n");
        let layout = [
            "scatter", "lanes", "orbits", "scatter", "lanes", "orbits", "spiral",
        ][rng.random_range(0..7)];
        maybe(&mut rng, &mut t, "layout", format!("\"{layout}\""));
        t.push_str(&format!("n = {}\n", rng.random_range(0..60)));
        let r = wild_number(&mut rng, 0.01, 1.0);
        maybe(&mut rng, &mut t, "radius_m", r);
        let phi = wild_number(&mut rng, 0.0, 0.5);
        maybe(&mut rng, &mut t, "area_fraction", phi);
        if rng.random_bool(0.3) {
            let (x0, y0) = (
                wild_number(&mut rng, 0.0, 5.0),
                wild_number(&mut rng, 0.0, 5.0),
            );
            let (x1, y1) = (
                wild_number(&mut rng, 5.0, 12.0),
                wild_number(&mut rng, 5.0, 12.0),
            );
            t.push_str(&format!("region_m = [{x0}, {y0}, {x1}, {y1}]\n"));
        }
    }
    if rng.random_bool(0.15) {
        // Mangle one byte: a parse error somewhere, or a changed value.
        let mut bytes = t.into_bytes();
        let at = rng.random_range(0..bytes.len());
        bytes[at] = b"=[]\"x#\n5."[rng.random_range(0..9)];
        t = String::from_utf8(bytes).expect("ASCII");
    }
    t
}

#[test]
fn random_files_build_or_name_a_line_and_never_panic() {
    let (mut built, mut rejected) = (0, 0);
    for case in 0..RANDOM_FILES {
        let text = random_file(case);
        let lines = text.lines().count().max(1);
        let src = Source {
            file: "random.toml".to_owned(),
            text: text.clone(),
        };
        let outcome = std::panic::catch_unwind(|| {
            src.scene("random").map(|mut scene| {
                scene
                    .simulate(&mut ())
                    .map(|_| ())
                    .map_err(|e| e.to_string())
            })
        });
        match outcome {
            Err(_) => panic!("case {case} panicked on:\n{text}"),
            Ok(Ok(_)) => built += 1,
            Ok(Err(e)) => {
                rejected += 1;
                let message = e.to_string();
                let line: Option<usize> = message
                    .strip_prefix("random.toml:")
                    .and_then(|rest| rest.split(':').next())
                    .and_then(|n| n.parse().ok());
                assert!(
                    line.is_some_and(|l| (1..=lines).contains(&l)) && !message.contains('\n'),
                    "case {case}: the error should name a line of the file's {lines}: {message}\n{text}"
                );
            }
        }
    }
    // Both outcomes must occur, or the generator tests nothing.
    assert!(
        built >= 20 && rejected >= 20,
        "{built} built and {rejected} rejected of {RANDOM_FILES}: the generator is lopsided"
    );
}

/// Built-in scene `entry` at its defaults, printed as a scene file `g.toml` and edited.
fn printed(entry: &scenes::SceneEntry, edit: impl FnOnce(String) -> String) -> Source {
    let text = SceneFile::of_builtin(entry, &(entry.defaults)())
        .and_then(|f| f.to_toml("test"))
        .expect("prints");
    Source {
        file: "g.toml".to_owned(),
        text: edit(text),
    }
}

#[test]
fn group_flags_on_a_printed_file_build_what_the_same_flags_build_on_the_scene() {
    // `discs gas --print-scene > g.toml; discs run g.toml --n 300 --seed 9 --area-fraction 0.3`
    // against `discs gas --n 300 --seed 9 --area-fraction 0.3`, through the library.
    let entry = scenes::find("gas").expect("gas");
    let src = printed(entry, |text| text);
    let file = src.parse().expect("parses");
    let mut params = file.params(&src).expect("parameters");
    params.gravity_m_s2 = 2.0; // a scene flag too: --gravity 2
    let flags = GroupFlags {
        values: vec![
            (Param::N, Value::Whole(300)),
            (Param::Seed, Value::Whole(9)),
            (Param::AreaFraction, Value::Real(0.3)),
        ],
    };
    let given =
        |p: Param| [Param::N, Param::Seed, Param::AreaFraction, Param::Gravity].contains(&p);
    let from_file = file
        .build(&src, "g", params, &flags, given)
        .expect("builds");
    let mut p = (entry.defaults)();
    p.n_discs = 300;
    p.seed = 9;
    p.area_fraction = Some(0.3);
    p.gravity_m_s2 = 2.0;
    let builtin = entry.build(p).expect("builds");
    let differs = first_difference(&fingerprint(&builtin), &fingerprint(&from_file));
    assert!(differs.is_none(), "{}", differs.unwrap_or_default());
    // And the flags did change the scene (300 discs, not the file's 1000).
    assert_eq!(from_file.runs[0].world.discs.len(), 300);
}

#[test]
fn groups_in_regions_share_a_box_without_overlapping() {
    let mut scene = load(&scenes_dir().join("two-gases.toml"));
    let d = &scene.runs[0].world.discs;
    assert_eq!(d.len(), 600);
    for id in 0..600u32 {
        let k = d.slot_of(id).expect("disc");
        let (x, r) = (d.pos_m[k].x, d.radius_m[k]);
        // Group 0 (ids 0..300) in the left half, group 1 in the right, each whole disc.
        let (lo, hi, color) = if id < 300 {
            (0.0, 5.0, [230, 70, 50])
        } else {
            (5.0, 10.0, [60, 120, 230])
        };
        assert!(
            x - r >= lo && x + r <= hi,
            "disc {id} at x = {x} m (radius {r} m) leaves its region [{lo}, {hi}] m"
        );
        assert_eq!(d.color_rgb[k], color, "disc {id}'s colour");
    }
    // The same two groups without regions overlap, and with collide = true that is an error.
    let text = std::fs::read_to_string(scenes_dir().join("two-gases.toml"))
        .expect("read")
        .lines()
        .filter(|l| !l.starts_with("region_m"))
        .collect::<Vec<_>>()
        .join("\n");
    let clash = Source {
        file: "clash.toml".to_owned(),
        text,
    };
    let e = clash
        .scene("clash")
        .expect_err("two whole-box groups overlap");
    assert!(e.to_string().contains("overlaps"), "{e}");
    // Elastic and force-free: the mixing keeps its energy to round-off.
    let summary = scene.simulate(&mut ()).expect("runs");
    assert!(
        summary[0].max_abs_drift < 1e-12,
        "the mixing gas drifts by {:.2e}",
        summary[0].max_abs_drift
    );
}

/// Relative error allowed in the area the discs cover: round-off of the sum.
const AREA_FRACTION_TOL: f64 = 1e-12;

#[test]
fn a_radius_ratio_of_one_makes_equal_discs_covering_the_area_fraction_exactly() {
    let entry = scenes::find("gas").expect("gas");
    for ratio in [1.0, 0.8, 0.5] {
        let mut p = (entry.defaults)();
        p.radius_ratio = ratio;
        p.area_fraction = Some(0.2);
        let scene = entry.build(p).expect("builds");
        let d = &scene.runs[0].world.discs;
        let r_max = scene.params.radius_m;
        let (lo, hi) = d
            .radius_m
            .iter()
            .fold((f64::MAX, 0.0_f64), |(lo, hi), &r| (lo.min(r), hi.max(r)));
        assert!(
            lo >= ratio * r_max && hi <= r_max,
            "ratio {ratio}: radii in [{lo}, {hi}], outside [{}, {r_max}]",
            ratio * r_max
        );
        if ratio == 1.0 {
            assert_eq!(lo, hi, "ratio 1: every radius alike");
            let covered: f64 = d
                .radius_m
                .iter()
                .map(|r| std::f64::consts::PI * r * r)
                .sum();
            let phi = covered / (scene.params.width_m * scene.params.height_m);
            assert!(
                (phi / 0.2 - 1.0).abs() < AREA_FRACTION_TOL,
                "ratio 1 covers {phi}, not exactly 0.2"
            );
        }
    }
}

#[test]
fn a_group_s_radius_ratio_draws_what_the_flag_draws_on_the_scene() {
    let entry = scenes::find("gas").expect("gas");
    let src = printed(entry, |text| {
        text.replace("radius_ratio = 0.5", "radius_ratio = 0.75")
    });
    assert!(src.text.contains("radius_ratio = 0.75"), "{}", src.text);
    let from_file = src.scene("g").expect("builds");
    let mut p = (entry.defaults)();
    p.radius_ratio = 0.75;
    let builtin = entry.build(p).expect("builds");
    let differs = first_difference(&fingerprint(&builtin), &fingerprint(&from_file));
    assert!(differs.is_none(), "{}", differs.unwrap_or_default());
    let default = entry.build_default().expect("builds");
    assert!(
        first_difference(&fingerprint(&default), &fingerprint(&from_file)).is_some(),
        "a radius ratio of 0.75 drew the default discs: the option was ignored"
    );
}

#[test]
fn a_syntax_error_names_its_field_and_what_its_value_looks_like() {
    let dir = common::scratch("scene-files-syntax");
    for (text, place, hint) in [
        (
            "[[disc]]\nposition_m = [1, 1]\nradius_m = 0,25\n",
            "bad.toml:3: disc[0].radius_m: ",
            "radius_m takes a number, such as 0.25 (with a decimal point, not a comma)",
        ),
        (
            "[box]\ncollide = flase\n[[disc]]\nposition_m = [1, 1]\n",
            "bad.toml:2: box.collide: ",
            "collide takes true or false",
        ),
        (
            "[[random]]\nn = 10\n[[random]]\nlayout = scatter\n",
            "bad.toml:4: random[1].layout: ",
            "layout takes \"scatter\", \"lanes\" or \"orbits\"",
        ),
    ] {
        std::fs::write(dir.join("bad.toml"), text).expect("write the file");
        let out = common::discs(&dir, &["run", "bad.toml", "--save", "bad.rrd"]);
        let stderr = common::rejected(&out, &format!("{text:?}"));
        assert!(
            stderr.contains(place) && stderr.contains(hint),
            "{text:?}: expected {place}… {hint}, got {stderr}"
        );
    }
}
