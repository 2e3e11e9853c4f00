//! The contact stage's storage: a scene without collisions builds no grid at all, and keeping a
//! large world's discs in cell order never changes which disc is which: the ids stay a
//! permutation and each keeps its mass, radius and colour (under forces from 4,097 discs; a
//! force-free gas, whose contacts are taken in storage order, only from 16,385).

use crate::common;

#[test]
fn a_scene_without_collisions_builds_no_grid() {
    let s = common::scene("discs", |_| {});
    assert!(
        s.runs.iter().all(|r| r.world.collisions.is_none()),
        "discs without --collide must carry no collision stage"
    );
    let g = common::scene("gas", |_| {});
    assert!(
        g.runs.iter().all(|r| r.world.collisions.is_some()),
        "gas must collide"
    );
}

#[test]
fn cell_order_storage_keeps_every_discs_identity() {
    // Worlds under forces above REORDER_ABOVE discs (and every world with collisions above
    // PARALLEL_ABOVE) permute their storage into cell order every REORDER_EVERY steps.
    // Identity must survive: the ids stay a permutation, each id keeps its mass, radius and
    // colour, and the recorder's identity-order view matches the storage.
    let n = discs::world::REORDER_ABOVE + 1000;
    assert!(
        n <= discs::parallel::PARALLEL_ABOVE,
        "{n} discs would be reordered by the parallel rule; the force rule is not tested"
    );
    let steps = 3 * discs::world::REORDER_EVERY;
    let mut scene = common::scene("collisions", |p| {
        p.n_discs = n;
        p.duration_s = steps as f64 * p.dt_s;
    });
    assert!(
        scene.runs[0].world.keeps_cell_order(),
        "a {n}-disc pile keeps creation order"
    );
    let before = scene.runs[0].world.discs.clone();
    scene.simulate(&mut ()).expect("no blow-up");
    let after = &scene.runs[0].world.discs;
    assert_ne!(
        after.id, before.id,
        "the storage was never reordered; the test proves nothing"
    );
    let mut ids: Vec<u32> = after.id.clone();
    ids.sort_unstable();
    assert!(
        ids.iter().enumerate().all(|(k, &id)| id as usize == k),
        "ids are no longer a permutation"
    );
    for (slot, &id) in after.id.iter().enumerate() {
        let id = id as usize;
        assert_eq!(
            after.mass_kg[slot], before.mass_kg[id],
            "disc {id} changed mass"
        );
        assert_eq!(
            after.radius_m[slot], before.radius_m[id],
            "disc {id} changed radius"
        );
        assert_eq!(
            after.color_rgb[slot], before.color_rgb[id],
            "disc {id} changed colour"
        );
    }
    let masses_by_id = after.by_id(after.mass_kg.iter().copied());
    assert_eq!(
        masses_by_id, before.mass_kg,
        "by_id does not restore identity order"
    );
    // A force-free gas of the same size, whose contacts are taken in storage order, keeps
    // creation order below the parallel threshold.
    let mut gas = common::scene("gas", |p| {
        p.n_discs = n;
        p.duration_s = steps as f64 * p.dt_s;
    });
    let before = gas.runs[0].world.discs.id.clone();
    gas.simulate(&mut ()).expect("no blow-up");
    assert!(
        !gas.runs[0].world.keeps_cell_order(),
        "a {n}-disc gas keeps cell order"
    );
    assert_eq!(
        gas.runs[0].world.discs.id, before,
        "a {n}-disc gas was reordered"
    );
}
