//! The broadphase: the neighbour list must find exactly the pairs the brute-force O(N²) search
//! finds, on random configurations with slow and fast discs and mixed radii, both when it is
//! new and step after step while it is reused, rebuilt and renumbered, with one skin for all
//! discs (the force-free gas) and with each disc's own (worlds under forces), so that its
//! speed costs no contact. Under forces a step in which a few discs left the list's reach keeps
//! the list and finds those discs' partners in the grid, and must still find every pair; a
//! list built without forces is built again once the world has them.

use super::detect::Paths;
use super::{contact, Collisions, Reason};
use crate::contact::walls::Rect;
use crate::dynamics::forces::Body;
use crate::dynamics::store::Discs;
use glam::DVec2;
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;

/// Every contact among all pairs, O(N²): the reference the grid is tested against.
#[must_use]
fn brute_force_pairs(start_m: &[DVec2], d: &Discs) -> Vec<(usize, usize)> {
    let n = d.len();
    (0..n)
        .flat_map(|i| (i + 1..n).map(move |j| (i, j)))
        .filter(|&(i, j)| contact(i, j, start_m, d).is_some())
        .collect()
}

/// Every contact a new neighbour list finds, as (lower, higher) index pairs in the list's order.
#[must_use]
fn grid_pairs(start_m: &[DVec2], d: &Discs, rect: Rect) -> Vec<(usize, usize)> {
    listed_pairs(&mut Collisions::new(), start_m, d, rect)
}

/// The contacts the neighbour list finds in one step of `c` from `start_m` to `d`'s
/// positions, as (lower, higher) index pairs in the list's order. The list is kept in `c`, so
/// calling this step after step exercises its reuse exactly as a run does.
#[must_use]
fn listed_pairs(
    c: &mut Collisions,
    start_m: &[DVec2],
    d: &Discs,
    rect: Rect,
) -> Vec<(usize, usize)> {
    c.detection.detect(start_m, d, rect);
    c.detection.found.iter().map(|k| (k.i, k.j)).collect()
}

/// `listed_pairs` with the detection worlds under forces use: each disc's path widened
/// for its change of velocity from `start_v`, and each disc listed with its own skin
/// ([`SKIN_PER_OWN_MOVE`]). Only swept contacts are returned, not the pairs passed on for a
/// closer look because a disc may have met a wall.
#[must_use]
fn listed_pairs_under_forces(
    c: &mut Collisions,
    start_m: &[DVec2],
    start_v: &[DVec2],
    dt_s: f64,
    d: &Discs,
    rect: Rect,
) -> Vec<(usize, usize)> {
    let stray_limit = c.settings.stray_search_limit;
    let paths = Paths::Curved {
        start_v,
        dt_s,
        stray_limit,
    };
    c.stats.searched_paths += c.detection.detect_curved(start_m, paths, d, rect);
    c.detection
        .candidates
        .iter()
        .filter(|k| k.reason == Reason::Swept)
        .map(|k| (k.i, k.j))
        .collect()
}

fn random_configuration(seed: u64, n: usize, max_move_m: f64) -> (Vec<DVec2>, Discs) {
    let mut rng = Pcg64::seed_from_u64(seed);
    let mut discs = Discs::default();
    let mut start = Vec::new();
    for _ in 0..n {
        let r = rng.random_range(0.02..0.2);
        let p = DVec2::new(rng.random_range(r..10.0 - r), rng.random_range(r..10.0 - r));
        let step =
            DVec2::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0)) * max_move_m;
        let end = (p + step).clamp(DVec2::splat(r), DVec2::splat(10.0 - r));
        start.push(p);
        discs.push(
            end,
            DVec2::ZERO,
            Body {
                mass_kg: 1.0,
                radius_m: r,
            },
            [0, 0, 0],
        );
    }
    (start, discs)
}

#[test]
fn grid_and_brute_force_find_the_same_pairs() {
    let mut total = 0;
    for seed in 0..40 {
        for (n, max_move_m) in [(50, 0.0), (300, 0.01), (300, 0.5), (1000, 0.05), (200, 3.0)] {
            let (start, discs) = random_configuration(seed, n, max_move_m);
            let mut grid = grid_pairs(&start, &discs, BOX);
            grid.sort_unstable();
            let brute = brute_force_pairs(&start, &discs);
            assert_eq!(
                grid,
                brute,
                "seed {seed}, {n} discs moving up to {max_move_m} m: grid {} pairs, brute force {}",
                grid.len(),
                brute.len()
            );
            total += brute.len();
        }
    }
    assert!(
        total > 10_000,
        "the configurations produced only {total} contacts; the test would prove little"
    );
}

/// Steps of the moving-discs test below, and its time step in seconds.
/// The box of every test here, 10 × 10 m.
const BOX: Rect = Rect::new(10.0, 10.0);

const LIST_STEPS: usize = 400;
const LIST_DT_S: f64 = 0.01;

/// Which detection a list test runs.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Skin {
    /// One skin for every disc: the force-free gas.
    Shared,
    /// Each disc its own skin: worlds under forces.
    Own,
}

/// What one run of [`list_stays_exact`] exercised.
struct ListRun {
    builds: u64,
    widest: usize,
    searched_paths: u64,
}

#[test]
fn the_neighbour_list_stays_exact_step_after_step() {
    let run = list_stays_exact(Skin::Shared, 0.0);
    assert_reused_and_rebuilt(Skin::Shared, &run);
    assert_eq!(
        run.widest, 0,
        "one skin for all, yet {} discs were wide",
        run.widest
    );
}

#[test]
fn the_neighbour_list_with_own_skins_stays_exact_step_after_step() {
    // Built again whenever a disc strays: the bursts must make some discs wide (listed by a
    // scan of their own), or the test would not exercise that path.
    let run = list_stays_exact(Skin::Own, 0.0);
    assert_reused_and_rebuilt(Skin::Own, &run);
    assert!(
        run.widest > 0,
        "no disc had a skin wider than the common one"
    );
    assert_eq!(
        run.searched_paths, 0,
        "a limit of 0 searched {} paths",
        run.searched_paths
    );
}

/// Discs bursting out of the list's reach that may be searched for. With a limit of every
/// disc, no stray ever makes the list be built again, so every pair a stray makes outside its
/// old neighbourhood must come from the grid search, step after step. With the default limit
/// the bursts build the list again, which makes the bursting discs wide, and the few discs
/// that stray between builds are searched for among them too.
#[test]
fn strays_found_in_the_grid_keep_the_list_exact() {
    let never = list_stays_exact(Skin::Own, 1.0);
    assert!(
        never.searched_paths >= MIN_SEARCHED_PATHS,
        "only {} paths were searched in the grid; the test would prove little",
        never.searched_paths
    );
    assert_eq!(
        never.builds, 1,
        "the list was built {} times, not once",
        never.builds
    );
    let default = list_stays_exact(Skin::Own, super::STRAY_SEARCH_LIMIT);
    assert_reused_and_rebuilt(Skin::Own, &default);
    assert!(
        default.widest > 0,
        "no disc had a skin wider than the common one"
    );
    assert!(
        default.searched_paths >= MIN_SEARCHED_PATHS,
        "with the default limit only {} paths were searched in the grid",
        default.searched_paths
    );
}

/// Paths the search test must see found in the grid: the 5 bursting discs, for many steps.
const MIN_SEARCHED_PATHS: u64 = 100;

fn assert_reused_and_rebuilt(skin: Skin, run: &ListRun) {
    let builds = run.builds;
    assert!(
        builds >= 8 && builds <= LIST_STEPS as u64 / 3,
        "{skin:?} skins: the list was built {builds} times in {LIST_STEPS} steps: the test must see it both reused and rebuilt"
    );
}

/// Run the list for [`LIST_STEPS`] against brute force, with `stray_search_limit` (own skins
/// only) the fraction of discs that may stray without building the list again.
fn list_stays_exact(skin: Skin, stray_search_limit: f64) -> ListRun {
    // Discs fly freely (no response: they pass through each other, which is harmless here),
    // bounce off the walls, get random kicks, and are renumbered now and then. Every step the
    // reused list must find exactly the brute-force pairs.
    let mut rng = Pcg64::seed_from_u64(7);
    let (_, mut d) = random_configuration(3, 400, 0.0);
    for v in &mut d.vel_m_s {
        *v = DVec2::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0));
    }
    let mut c = Collisions::new();
    c.settings.stray_search_limit = stray_search_limit;
    let mut total = 0;
    let mut widest = 0;
    for step in 0..LIST_STEPS {
        let start = d.pos_m.clone();
        let start_v = d.vel_m_s.clone();
        // Bursts of speed for a few discs (0.3 m per step, more than the radii): the list must
        // notice and rebuild, then serve again once they slow down.
        let burst_m_s = match step % 50 {
            25 => Some(30.0),
            35 => Some(0.5),
            _ => None,
        };
        if let Some(speed) = burst_m_s {
            // By identity, since renumbering moves discs around in storage.
            for k in (0..d.len()).filter(|&k| d.id[k] % 80 == 0) {
                d.vel_m_s[k] = d.vel_m_s[k].normalize_or(DVec2::X) * speed;
            }
        }
        for k in 0..d.len() {
            let r = d.radius_m[k];
            let mut p = d.pos_m[k] + d.vel_m_s[k] * LIST_DT_S;
            for axis in 0..2 {
                if p[axis] < r || p[axis] > 10.0 - r {
                    d.vel_m_s[k][axis] = -d.vel_m_s[k][axis];
                    p[axis] = p[axis].clamp(r, 10.0 - r);
                }
            }
            d.pos_m[k] = p;
        }
        let mut listed = match skin {
            Skin::Shared => listed_pairs(&mut c, &start, &d, BOX),
            Skin::Own => listed_pairs_under_forces(&mut c, &start, &start_v, LIST_DT_S, &d, BOX),
        };
        widest = widest.max(c.neighbours().wide_discs());
        listed.sort_unstable();
        let brute = brute_force_pairs(&start, &d);
        assert_eq!(
            listed,
            brute,
            "{skin:?} skins, step {step}: the list found {} pairs, brute force {}",
            listed.len(),
            brute.len()
        );
        total += brute.len();
        if step % 60 == 59 {
            // Renumber into cell order, as large worlds do.
            let order = c.cell_order().to_vec();
            d.permute(&order);
            c.renumber(&order);
        }
    }
    assert!(
        total > 2000,
        "only {total} contacts over the run; the test would prove little"
    );
    ListRun {
        builds: c.neighbours().builds,
        widest,
        searched_paths: c.stats.searched_paths,
    }
}

/// A disc knocked out of the list's reach toward a wide disc (one listed with a skin wider than
/// the common one) that the list does not pair it with must still find it: the grid search
/// looks for wide discs as far as the widest of them reaches, not only as far as the common
/// skin does. Here the stray moves up along x = 5 to y = 5.19 m, and the wide disc sits at
/// y = 5.26 m, in the cell row above any the stray's own reach touches (the cells are 0.25 m).
#[test]
fn a_stray_finds_a_wide_disc_it_was_not_listed_with() {
    const DT_S: f64 = 0.01;
    const RADIUS_M: f64 = 0.05;
    let body = Body {
        mass_kg: 1.0,
        radius_m: RADIUS_M,
    };
    let mut d = Discs::default();
    let (stray, wide) = (0, 1);
    d.push(DVec2::new(5.0, 4.26), DVec2::ZERO, body, [0, 0, 0]);
    d.push(
        DVec2::new(5.15, 5.26),
        DVec2::new(10.0, 0.0),
        body,
        [0, 0, 0],
    );
    let mut c = Collisions::new();
    // Step 1 builds the list: the wide disc moves 0.1 m, so its own skin is 0.8 m, and the
    // two are 1 m apart, farther than their mean skin: not listed.
    let start = vec![DVec2::new(5.0, 4.26), DVec2::new(5.05, 5.26)];
    let start_v = d.vel_m_s.clone();
    let listed = listed_pairs_under_forces(&mut c, &start, &start_v, DT_S, &d, BOX);
    assert!(listed.is_empty(), "step 1 found {listed:?}");
    assert!(
        c.neighbours().wide_discs() == 1,
        "{} wide discs, not 1: the test needs the second disc wide",
        c.neighbours().wide_discs()
    );
    // Step 2: the stray jumps 0.93 m up, out of its half skin (0.075 m), to touch the wide
    // disc, which has moved back to where it was listed.
    let start = d.pos_m.clone();
    d.pos_m[stray] = DVec2::new(5.0, 5.19);
    d.vel_m_s[stray] = DVec2::new(0.0, 93.0);
    d.pos_m[wide] = DVec2::new(5.05, 5.26);
    d.vel_m_s[wide] = DVec2::new(-10.0, 0.0);
    let start_v = d.vel_m_s.clone();
    let listed = listed_pairs_under_forces(&mut c, &start, &start_v, DT_S, &d, BOX);
    let brute = brute_force_pairs(&start, &d);
    assert_eq!(
        brute,
        vec![(stray, wide)],
        "the scene no longer makes the contact"
    );
    assert_eq!(
        listed, brute,
        "the list with the grid search missed the contact"
    );
    assert_eq!(
        (c.neighbours().builds, c.stats.searched_paths),
        (1, 1),
        "(builds, searched paths): the list must be kept and the stray searched for"
    );
}

/// A list built without forces (one skin for every disc) has no own skins to measure a
/// stray against, so a world given forces since must build its list again, not keep it and
/// search for strays. Here disc 0 jumps 0.92 m, out of the shared skin's reach, to touch
/// disc 1, which the force-free list did not pair it with.
#[test]
fn a_list_built_without_forces_is_built_again_under_forces() {
    const DT_S: f64 = 0.01;
    let body = Body {
        mass_kg: 1.0,
        radius_m: 0.05,
    };
    let mut d = Discs::default();
    d.push(DVec2::new(5.0, 4.0), DVec2::ZERO, body, [0, 0, 0]);
    d.push(DVec2::new(5.0, 5.0), DVec2::ZERO, body, [0, 0, 0]);
    let mut c = Collisions::new();
    let start = d.pos_m.clone();
    let listed = listed_pairs(&mut c, &start, &d, BOX);
    assert!(listed.is_empty(), "the force-free step found {listed:?}");
    assert_eq!(
        c.neighbours().builds,
        1,
        "the force-free step must build the list"
    );
    // Under forces: the jump, at a constant velocity so that the path is its chord.
    d.pos_m[0] = DVec2::new(5.0, 4.92);
    d.vel_m_s[0] = DVec2::new(0.0, 92.0);
    let start_v = d.vel_m_s.clone();
    let listed = listed_pairs_under_forces(&mut c, &start, &start_v, DT_S, &d, BOX);
    let brute = brute_force_pairs(&start, &d);
    assert_eq!(brute, vec![(0, 1)], "the scene no longer makes the contact");
    assert_eq!(listed, brute, "the kept force-free list missed the contact");
    assert_eq!(
        (c.neighbours().builds, c.stats.searched_paths),
        (2, 0),
        "(builds, searched paths): the list must be built again under forces"
    );
}
