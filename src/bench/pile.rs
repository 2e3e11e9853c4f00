//! `discs bench --pile`: the `collisions` pile over its whole default run, its speed, its
//! events per disc and step, and the share of its drift that overlap pushes put there.

use super::doc::split_cell;
use crate::law::CollapseModel;
use crate::scenes::{self, Scene};
use crate::table::Table;
use std::time::Instant;

/// One size of the pile benchmark: `collisions` over its whole default run.
#[derive(Clone, Debug, PartialEq)]
pub struct PileRow {
    /// The model of its collapse: its contacts' TC rule and its wake speed.
    pub model: CollapseModel,
    /// Discs.
    pub n: usize,
    /// The restitution e of its contacts and walls.
    pub restitution: f64,
    /// Steps taken (the whole default run).
    pub steps: u64,
    /// Disc-steps per second over the whole run, all threads.
    pub disc_steps_per_s: f64,
    /// Disc-steps per second over the second half of the run (from 5 s in the default run):
    /// a pile that has settled by then.
    pub second_half_disc_steps_per_s: f64,
    /// Fractions of the step time: integration, broadphase, contact response.
    pub split: [f64; 3],
    /// Contacts resolved per step, averaged over the run.
    pub contacts_per_step: f64,
    /// The share of the run's contacts resolved in its first half: where the cost of an
    /// e < 1 pile lies.
    pub first_half_contacts: f64,
    /// The share of the run's contacts that the TC rule made elastic
    /// ([`crate::collide::ContactStats::tc_elastic_contacts`]).
    pub tc_elastic_share: f64,
    /// The share of the run's contacts that rebounded at the rest speed
    /// ([`crate::collide::ContactStats::rest_speed_contacts`]).
    pub rest_speed_share: f64,
    /// The share of the run's contacts against a sleeping disc
    /// ([`crate::collide::ContactStats::sleeper_contacts`]).
    pub sleeper_share: f64,
    /// The share of the run's contacts in which a disc settled on a sleeping one
    /// ([`crate::collide::ContactStats::settled_contacts`]).
    pub settled_share: f64,
    /// Wall bounces the event stage resolved per step, averaged over the run
    /// ([`crate::collide::ContactStats::wall_bounces`]).
    pub wall_bounces_per_step: f64,
    /// Steps per neighbour-list build.
    pub steps_per_build: f64,
    /// Paths of the integrate stage that left the neighbour list's reach in a step that kept
    /// the list, their partners found in the grid
    /// ([`crate::collide::ContactStats::searched_paths`]).
    pub searched_paths: u64,
    /// Paths the contact stage set that left the neighbour list's reach, because a contact
    /// knocked a disc out of it ([`crate::collide::ContactStats::strayed_paths`]).
    pub strayed_paths: u64,
    /// Pairs in the neighbour list at the end of the run, per disc (each disc has twice this
    /// many listed partners on average, and a contact re-tests both discs' partners).
    pub pairs_per_disc: f64,
    /// Time of the contact stage per contact resolved, in nanoseconds: locating it in time,
    /// the impulse, and testing both discs' neighbours again.
    pub ns_per_contact: f64,
    /// The disc-steps per second the run would reach if integration and the broadphase cost
    /// nothing and only the contact stage remained: 10⁹ / (ns per contact × contacts per
    /// disc-step). A goal above it needs a faster contact stage, not a faster rest.
    pub contact_bound_disc_steps_per_s: f64,
    /// The final relative drift of the run.
    pub final_drift: f64,
    /// The overlap pushes' share of it: the correction ΔE_pot/|E0| at the end.
    pub correction: f64,
    /// The share of the discs asleep at the end.
    pub asleep: f64,
    /// Events (contacts and wall bounces) per disc in one step, over the disc-steps the
    /// event stage followed: the median, the 99th percentile and the largest
    /// ([`crate::collide::ContactStats::events_per_disc_step`]); 0 when it followed none.
    pub events_per_disc_step: [u32; 3],
}

/// Run `collisions` at `n` discs with restitution `restitution` over its whole default run
/// under the collapse model `model`, timing every step: the cost of a pile as it forms and
/// settles, not only of its first steps.
///
/// # Errors
/// When the scene cannot be built or the run blows up.
pub fn measure_pile(n: usize, restitution: f64, model: CollapseModel) -> anyhow::Result<PileRow> {
    let entry = scenes::find("collisions").expect("collisions is in the table");
    let mut p = (entry.defaults)();
    p.n_discs = n;
    p.restitution = restitution;
    // A frame half way, to time the second half apart: a pile that has settled by then.
    let half = (p.steps() / 2).max(1);
    p.log_every = Some(half);
    let mut scene = entry.build(p)?;
    set_model(&mut scene, model);
    let mut half_way = HalfWay {
        step: half,
        at: None,
        contacts: 0,
    };
    let started = Instant::now();
    let summary = scene.simulate(&mut half_way)?.remove(0);
    let wall = started.elapsed();
    let second_half_s = half_way
        .at
        .map_or(f64::NAN, |at| at.elapsed().as_secs_f64());
    let world = &scene.runs[0].world;
    let c = world.collisions.as_ref().expect("collisions collides");
    let integrate = world.timings.integrate.as_secs_f64();
    let (broadphase, response) = (
        c.stats.broadphase.as_secs_f64(),
        c.stats.response.as_secs_f64(),
    );
    let total = (integrate + broadphase + response).max(f64::MIN_POSITIVE);
    let ns_per_contact = 1e9 * response / c.stats.total_contacts.max(1) as f64;
    let contacts_per_step = c.stats.total_contacts as f64 / summary.steps.max(1) as f64;
    Ok(PileRow {
        model,
        n,
        restitution,
        steps: summary.steps,
        disc_steps_per_s: n as f64 * summary.steps as f64 / wall.as_secs_f64(),
        second_half_disc_steps_per_s: n as f64 * (summary.steps - half) as f64 / second_half_s,
        split: [integrate / total, broadphase / total, response / total],
        contacts_per_step,
        first_half_contacts: half_way.contacts as f64 / c.stats.total_contacts.max(1) as f64,
        tc_elastic_share: c.stats.tc_elastic_contacts as f64 / c.stats.total_contacts.max(1) as f64,
        rest_speed_share: c.stats.rest_speed_contacts as f64 / c.stats.total_contacts.max(1) as f64,
        sleeper_share: c.stats.sleeper_contacts as f64 / c.stats.total_contacts.max(1) as f64,
        settled_share: c.stats.settled_contacts as f64 / c.stats.total_contacts.max(1) as f64,
        wall_bounces_per_step: c.stats.wall_bounces as f64 / summary.steps.max(1) as f64,
        steps_per_build: summary.steps as f64 / c.neighbours().builds.max(1) as f64,
        searched_paths: c.stats.searched_paths,
        strayed_paths: c.stats.strayed_paths,
        pairs_per_disc: c.neighbours().len() as f64 / n as f64,
        ns_per_contact,
        contact_bound_disc_steps_per_s: 1e9 / (ns_per_contact * contacts_per_step / n as f64),
        final_drift: summary.final_drift,
        correction: correction_share(world, &summary),
        asleep: world.discs.sleeping() as f64 / n.max(1) as f64,
        events_per_disc_step: {
            let h = &c.stats.events_per_disc_step;
            [h.quantile(0.5), h.quantile(0.99), h.largest()].map(|q| q.unwrap_or(0))
        },
    })
}

/// Give every run of `scene` the collapse model `model`.
pub fn set_model(scene: &mut Scene, model: CollapseModel) {
    for run in &mut scene.runs {
        model.apply(&mut run.world.law);
    }
}

/// The share of a run's drift that the contact stage's overlap pushes put there: the
/// correction ΔE_pot over |E0| at the end of the run `summary` reports on `world`.
#[must_use]
pub fn correction_share(world: &crate::world::World, summary: &crate::simulate::RunSummary) -> f64 {
    let e0 = summary
        .initial_energy
        .total_j()
        .abs()
        .max(f64::MIN_POSITIVE);
    world.correction_j / e0
}

/// Notes the time at which a run passes its frame at `step`, and the contacts resolved by
/// then.
struct HalfWay {
    step: u64,
    at: Option<Instant>,
    contacts: u64,
}

impl crate::simulate::Observer for HalfWay {
    fn frame(&mut self, f: &crate::simulate::Frame<'_>) -> anyhow::Result<()> {
        if f.world.steps_taken == self.step {
            self.at = Some(Instant::now());
            self.contacts = f
                .world
                .collisions
                .as_ref()
                .map_or(0, |c| c.stats.total_contacts);
        }
        Ok(())
    }
}

/// The pile benchmark's table, Markdown.
#[must_use]
pub fn pile_table(rows: &[PileRow]) -> String {
    let mut t = Table::new(&[
        "model",
        "e",
        "N",
        "steps",
        &format!("disc-steps/s ({} threads)", rayon::current_num_threads()),
        "in its second half",
        "ns per disc-step",
        "integrate / broadphase / contacts",
        "contacts per step",
        "of them, in the first half",
        "of them, elastic by the TC rule",
        "of them, at the rest speed",
        "of them, against a sleeping disc",
        "of them, settling on it",
        "wall bounces per step",
        "events per disc-step (median / 99th pct / largest)",
        "steps per list build",
        "paths out of reach (integrate / contacts)",
        "listed pairs per disc",
        "ns per contact",
        "disc-steps/s with only the contact stage",
        "final drift",
        "of it, pushes",
        "asleep at the end",
    ]);
    for r in rows {
        t.push(vec![
            r.model.name(),
            r.restitution.to_string(),
            r.n.to_string(),
            r.steps.to_string(),
            format!("{:.2e}", r.disc_steps_per_s),
            format!("{:.2e}", r.second_half_disc_steps_per_s),
            format!("{:.0}", 1e9 / r.disc_steps_per_s),
            split_cell(r.split),
            format!("{:.0}", r.contacts_per_step),
            format!("{:.1}%", 100.0 * r.first_half_contacts),
            format!("{:.1}%", 100.0 * r.tc_elastic_share),
            format!("{:.1}%", 100.0 * r.rest_speed_share),
            format!("{:.1}%", 100.0 * r.sleeper_share),
            format!("{:.1}%", 100.0 * r.settled_share),
            format!("{:.1}", r.wall_bounces_per_step),
            format!(
                "{} / {} / {}",
                r.events_per_disc_step[0], r.events_per_disc_step[1], r.events_per_disc_step[2]
            ),
            format!("{:.1}", r.steps_per_build),
            format!("{} / {}", r.searched_paths, r.strayed_paths),
            format!("{:.2}", r.pairs_per_disc),
            format!("{:.0}", r.ns_per_contact),
            format!("{:.2e}", r.contact_bound_disc_steps_per_s),
            format!("{:+.1e}", r.final_drift),
            format!("{:+.1e}", r.correction),
            format!("{:.1}%", 100.0 * r.asleep),
        ]);
    }
    t.markdown()
}
