//! The simulated world: discs in a box under a set of forces, advanced by one integrator.

use crate::collide::{Collisions, ContactMode};
use crate::energy::kinetic_j;
pub use crate::energy::Energy;
use crate::forces::{Body, Force, ForceSet};
use crate::integrators::{
    Dense, DiscForces, DiscState, Increment, Integrator, LinearSplit, Memory, Rate, Rates, Rounding,
};
use crate::parallel::{self, CHUNK};
use crate::param::Param;
use crate::store::Discs;
use crate::walls::{Rect, WallModel, Walls};
use glam::DVec2;
use std::cell::{Cell, RefCell};
use std::fmt;
use std::time::{Duration, Instant};

/// A run that blew up: the step, disc and integrator where it was detected.
#[derive(Clone, Debug, PartialEq)]
pub struct BlowUp {
    /// The step where it was detected (1 = the first step).
    pub step: u64,
    /// The id of the first disc with a non-finite state, or of the disc with the most kinetic
    /// energy.
    pub disc: usize,
    /// The integrator in use.
    pub integrator: Integrator,
    /// The time step in seconds.
    pub dt_s: f64,
    /// What was seen.
    pub kind: BlowUpKind,
    /// A dt that would be stable for the scene ([`crate::stability::stable_dt_s`]).
    pub suggested_dt_s: f64,
}

/// How a run blew up.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BlowUpKind {
    /// A position or velocity stopped being finite.
    NonFinite,
    /// The energy balance E_kin + E_pot + E_diss moved by more than [`RUNAWAY_FACTOR`] times
    /// the initial energy scale E_kin + |E_pot|; carries that ratio.
    Runaway(f64),
}

/// The energy change, in units of the initial energy scale, that counts as a runaway. No
/// stable run comes near it: explicit Euler on an orbit drifts by 0.45 over 20 s, while an
/// unstable dt grows the energy by factors of 10⁴ and more within a few steps.
pub const RUNAWAY_FACTOR: f64 = 1e3;

impl fmt::Display for BlowUp {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let what = match self.kind {
            BlowUpKind::NonFinite => "the state became non-finite".to_owned(),
            BlowUpKind::Runaway(ratio) => {
                format!("the energy ran away ({ratio:.2e} times its initial scale)")
            }
        };
        write!(
            f,
            "{what} at step {} (disc {}, integrator {}, dt {} s); try {} {:.2e}, or {} to record it anyway",
            self.step,
            self.disc,
            self.integrator,
            self.dt_s,
            Param::Dt,
            self.suggested_dt_s,
            Param::AllowBlowup
        )
    }
}

impl std::error::Error for BlowUp {}

impl BlowUp {
    /// The whole report for a blow-up of `world` at its current step: the disc at storage
    /// index `index`, named by its id, and a dt that would be stable for the scene. Every
    /// blow-up, non-finite or runaway, is built here.
    #[must_use]
    pub fn new(world: &World, index: usize, kind: BlowUpKind) -> Self {
        BlowUp {
            step: world.steps_taken,
            disc: world.discs.id.get(index).map_or(index, |&id| id as usize),
            integrator: world.integrator,
            dt_s: world.dt_s,
            kind,
            suggested_dt_s: world.stable_dt_s(),
        }
    }
}

/// A disc, by storage index, whose state stopped being finite within a step.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct NonFinite(usize);

/// Everything needed to advance the simulation.
#[derive(Clone, Debug, PartialEq)]
pub struct World {
    /// The discs.
    pub discs: Discs,
    /// The forces acting on every disc.
    pub forces: ForceSet,
    /// The box.
    pub walls: Walls,
    /// The integration method.
    pub integrator: Integrator,
    /// Time step in seconds, > 0.
    pub dt_s: f64,
    /// Steps taken so far.
    pub steps_taken: u64,
    /// Kinetic energy lost so far in inelastic wall bounces and disc–disc contacts, in
    /// joules: the dissipation that no disc's own ledger holds (drag's is in
    /// [`Discs::dissipated_j`]).
    pub inelastic_loss_j: f64,
    /// Force evaluations so far, summed over discs: the cost measure of `discs accuracy`.
    pub force_evaluations: u64,
    /// Keep running when the energy runs away (`--allow-blowup`), to record an explosion on
    /// purpose. A non-finite state still stops the run: NaN cannot be drawn. Default false.
    pub allow_blowup: bool,
    /// Disc–disc collisions, when the scene has them (`None`: no grid, no pair tests).
    pub collisions: Option<Collisions>,
    /// Time spent per phase so far.
    pub timings: PhaseTimes,
    /// Positions at the start of the step, kept only when there are collisions.
    start_m: Vec<DVec2>,
    /// Velocities and dissipated energies at the start of the step, likewise.
    start_v: Vec<DVec2>,
    start_diss: Vec<f64>,
    /// Potential energy changed by end-of-step overlap corrections of the contact stage so
    /// far, in joules: not counted as dissipated, so the drift shows it
    /// ([`Energy::correction_j`]).
    pub correction_j: f64,
    /// Rounding errors carried between steps, one per disc.
    carry: Vec<Carry>,
    /// Each disc's integrator memory between steps, for an integrator that keeps one
    /// ([`Integrator::keeps_memory`]); empty otherwise. Reset with the carry wherever a state is
    /// changed outside the integrator (a bounce, a contact).
    memory: Vec<Memory>,
    /// The temperature, pressure and Z of a force-free colliding world, from its first such
    /// step on ([`crate::thermo`]); `None` otherwise. It reads the run and changes nothing.
    pub thermo: Option<crate::thermo::Meter>,
}

/// The rounding error of a compensated sum, to be added to the next increment.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Carry {
    pos_m: Compensation,
    vel_m_s: Compensation,
}

#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Compensation(DVec2);

impl Compensation {
    /// `sum + inc`, with the rounding error of this and earlier additions folded in and the new
    /// rounding error kept (Knuth's TwoSum, exact for any magnitudes).
    fn add(&mut self, sum: DVec2, inc: DVec2) -> DVec2 {
        let y = inc + self.0;
        let s = sum + y;
        let y_part = s - sum;
        self.0 = (sum - (s - y_part)) + (y - y_part);
        s
    }

    /// `sum + inc + low`, where `low` (below `inc`'s last bit, this carry already folded in)
    /// replaces the carry: `sum + inc` exactly (TwoSum), then its error and `low` together,
    /// so nothing of `low` is rounded away at `inc`'s scale.
    fn add_split(&mut self, sum: DVec2, inc: DVec2, low: DVec2) -> DVec2 {
        let s = sum + inc;
        let inc_part = s - sum;
        let error = (sum - (s - inc_part)) + (inc - inc_part);
        self.0 = DVec2::ZERO;
        self.add(s, error + low)
    }
}

/// One disc's step with the world's integrator, counting force evaluations.
struct Stepper<'a> {
    integrator: Integrator,
    forces: &'a ForceSet,
    /// Force evaluations made through this stepper.
    evaluations: Cell<u64>,
    /// The last recorded path ([`Stepper::path_step`]), and the body it was recorded for.
    path: RefCell<Option<(Body, Dense)>>,
}

impl<'a> Stepper<'a> {
    fn new(integrator: Integrator, forces: &'a ForceSet) -> Self {
        Stepper {
            integrator,
            forces,
            evaluations: Cell::new(0),
            path: RefCell::new(None),
        }
    }

    fn increment(&self, s: DiscState, h_s: f64, body: Body) -> Increment {
        self.integrator.increment(s, h_s, &self.rates(body))
    }

    /// [`Stepper::increment`] with the carry in and out and the disc's memory
    /// ([`Integrator::increment_with_rounding`]).
    fn increment_with_rounding(
        &self,
        s: DiscState,
        h_s: f64,
        body: Body,
        carry: Rounding,
        memory: Option<&mut Memory>,
    ) -> (Increment, Rounding) {
        self.integrator
            .increment_with_rounding(s, h_s, &self.rates(body), carry, memory)
    }

    /// `s` advanced by `h_s`, for the walls' search for a bounce: the integrator's step, or
    /// for IAS15 a point on its recorded path from `s` ([`crate::integrators::Dense`]). The
    /// search asks for many times from one start, and the path answers them all from one
    /// integration.
    fn path_step(&self, s: DiscState, h_s: f64, body: Body) -> DiscState {
        let mut path = self.path.borrow_mut();
        if let Some((on, p)) = path.as_ref() {
            // The same disc from the same start (a stepper serves a whole chunk of discs).
            if *on == body && p.start() == s && h_s <= p.span_s() {
                return p.at(h_s);
            }
        }
        match self.integrator.dense(s, h_s, &self.rates(body)) {
            Some(p) => {
                let end = p.at(h_s);
                *path = Some((body, p));
                end
            }
            None => s.plus(self.increment(s, h_s, body)),
        }
    }

    /// The forces on `body`, counting their evaluations.
    fn rates(&self, body: Body) -> Counted<'_, DiscForces<'a>> {
        Counted {
            rates: DiscForces {
                forces: self.forces,
                body,
            },
            count: &self.evaluations,
        }
    }
}

/// Worlds with collisions that store their discs in cell order ([`World::keeps_cell_order`])
/// reorder them every this many steps, so that grid build and pair tests read memory nearly
/// in sequence.
pub const REORDER_EVERY: u64 = 16;

/// Worlds with collisions under forces and more discs than this store them in cell order
/// ([`REORDER_EVERY`]). From here the discs' data outgrows the fastest caches, and the
/// partners a contact re-tests, read in creation order, are scattered through it: the
/// `collisions` pile at N = 10⁴ runs about 7% faster in cell order (`discs bench --pile`,
/// `docs/performance.md`). Force-free worlds start at [`parallel::PARALLEL_ABOVE`] instead: the `gas` showed
/// no gain below it, and its contacts are taken in storage order, so reordering would move
/// its results for nothing.
pub const REORDER_ABOVE: usize = 4096;

/// One chunk of discs, from storage index `first`: its positions, velocities, dissipated
/// energies, carries, and the integrator's memories when it keeps them.
struct Chunk<'a> {
    first: usize,
    pos: &'a mut [DVec2],
    vel: &'a mut [DVec2],
    diss: &'a mut [f64],
    carry: &'a mut [Carry],
    memory: Option<&'a mut [Memory]>,
}

/// What every chunk of one step shares.
struct ChunkContext<'a> {
    /// Every disc's mass, by storage index.
    mass_kg: &'a [f64],
    /// Every disc's radius, by storage index.
    radius_m: &'a [f64],
    /// Whether each disc is asleep, by storage index: a sleeping disc is not integrated.
    asleep: &'a [bool],
    integrator: Integrator,
    forces: &'a ForceSet,
    walls: &'a Walls,
    dt_s: f64,
    /// No forces act ([`ForceSet::is_empty`]): the step is x + v·dt for every integrator,
    /// without calling it. Bounces still go through the integrator.
    free_flight: bool,
}

/// What integrating the discs, or one chunk of them, adds up to.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Integrated {
    /// Kinetic energy lost in inelastic wall bounces, in joules.
    wall_loss_j: f64,
    /// Force evaluations.
    force_evaluations: u64,
    /// The momentum the walls took, each bounce's |Δp| over the length of wall it can strike,
    /// in N·s/m: the gas meter's wall pressure, summed over the step.
    wall_n_s_per_m: f64,
}

impl ChunkContext<'_> {
    /// Advance the discs of one chunk: integrate, bounce off the walls at the moment of
    /// impact, and add plain steps with compensated summation. Returns the wall bounces' loss
    /// and the force evaluations, or the storage index of the first disc whose state stopped
    /// being finite.
    fn advance(&self, chunk: Chunk<'_>) -> Result<Integrated, NonFinite> {
        let Chunk {
            first,
            pos,
            vel,
            diss,
            carry,
            mut memory,
        } = chunk;
        let (mass_kg, radius_m) = (self.mass_kg, self.radius_m);
        let stepper = Stepper::new(self.integrator, self.forces);
        let mut inelastic_loss_j = 0.0;
        // Free flight: the walls' impulse per length a centre can reach ([`crate::thermo`]).
        let mut wall_n_s_per_m = 0.0;
        let rect = self.walls.rect();
        for k in 0..pos.len() {
            let i = first + k;
            if self.asleep[i] {
                continue; // at rest where it is (crate::collide::sleep)
            }
            let body = Body {
                mass_kg: mass_kg[i],
                radius_m: radius_m[i],
            };
            let start = DiscState {
                pos_m: pos[k],
                vel_m_s: vel[k],
                dissipated_j: diss[k],
            };
            let carried = Rounding {
                pos_m: carry[k].pos_m.0,
                vel_m_s: carry[k].vel_m_s.0,
            };
            let (inc, low) = if self.free_flight {
                let inc = Increment {
                    pos_m: start.vel_m_s * self.dt_s,
                    vel_m_s: DVec2::ZERO,
                    dissipated_j: 0.0,
                };
                (inc, carried)
            } else {
                let own = memory.as_deref_mut().map(|m| &mut m[k]);
                stepper.increment_with_rounding(start, self.dt_s, body, carried, own)
            };
            let end = start.plus(inc);
            if !(end.pos_m.is_finite() && end.vel_m_s.is_finite()) {
                return Err(NonFinite(i));
            }
            if self.walls.contains(end.pos_m, body.radius_m) {
                if self.integrator.folds_carry() {
                    // IAS15 hands back the carry with its own rounding folded in: add it
                    // apart from the increment, to the last bit of the carry.
                    pos[k] = carry[k].pos_m.add_split(start.pos_m, inc.pos_m, low.pos_m);
                    vel[k] = carry[k]
                        .vel_m_s
                        .add_split(start.vel_m_s, inc.vel_m_s, low.vel_m_s);
                    diss[k] = end.dissipated_j;
                    continue;
                }
                // The others hand the carry back as it was.
                pos[k] = carry[k].pos_m.add(start.pos_m, inc.pos_m);
                if !self.free_flight {
                    // (In free flight neither changes, and the velocity's carry stays zero.)
                    vel[k] = carry[k].vel_m_s.add(start.vel_m_s, inc.vel_m_s);
                    diss[k] = end.dissipated_j;
                }
                continue;
            }
            let advanced = self
                .walls
                .advance(start, self.dt_s, body, |s, h| stepper.path_step(s, h, body));
            let (after, loss_j) = advanced.ok_or(NonFinite(i))?;
            inelastic_loss_j += loss_j;
            if self.free_flight {
                // Without forces only the walls change a velocity in this stage.
                let dp = (after.vel_m_s - start.vel_m_s).abs() * body.mass_kg;
                let r2 = 2.0 * body.radius_m;
                wall_n_s_per_m += dp.x / (rect.height_m - r2) + dp.y / (rect.width_m - r2);
            }
            carry[k] = Carry::default();
            if let Some(w) = memory.as_deref_mut() {
                // Bounced: the memory of the path before the wall no longer applies.
                w[k] = Memory::default();
            }
            pos[k] = after.pos_m;
            vel[k] = after.vel_m_s;
            diss[k] = after.dissipated_j;
        }
        Ok(Integrated {
            wall_loss_j: inelastic_loss_j,
            force_evaluations: stepper.evaluations.get(),
            wall_n_s_per_m,
        })
    }
}

/// How a disc moves in a world with forces, for the event-driven contact stage: the
/// integrator's sub-steps with the walls' located bounces, exactly as
/// [`ChunkContext::advance`] takes a whole step. (Force-free worlds use the straight-line
/// contact stage and need none of this.)
struct Motion<'a> {
    stepper: Stepper<'a>,
    forces: &'a ForceSet,
    walls: &'a Walls,
    dt_s: f64,
}

impl Motion<'_> {
    fn free_step(&self, s: DiscState, h_s: f64, body: Body) -> DiscState {
        s.plus(self.stepper.increment(s, h_s, body))
    }
}

impl crate::collide::Dynamics for Motion<'_> {
    fn free(&self, s: DiscState, h_s: f64, body: Body) -> Option<DiscState> {
        let end = self.free_step(s, h_s, body);
        (end.pos_m.is_finite() && end.vel_m_s.is_finite()).then_some(end)
    }
    fn free_path(&self, s: DiscState, h_s: f64, body: Body) -> Option<crate::collide::FreePath> {
        use crate::collide::FreePath;
        let end = self.free(s, h_s, body)?;
        if self.walls.contains(end.pos_m, body.radius_m) {
            return Some(FreePath::End(end));
        }
        let step = |s: DiscState, h: f64| self.free_step(s, h, body);
        let Some((at_s, contact, outside)) = self.walls.first_exit(s, h_s, body.radius_m, &step)
        else {
            return Some(FreePath::End(end));
        };
        Some(FreePath::Wall(crate::collide::WallHit {
            at_s,
            contact,
            outside_m: outside.pos_m,
        }))
    }
    fn bounce(&self, hit: &crate::collide::WallHit, body: Body, elastic: bool) -> DVec2 {
        let e = if elastic { 1.0 } else { self.walls.restitution };
        self.walls
            .bounce_with(hit.contact.vel_m_s, hit.outside_m, body.radius_m, e)
    }
    fn advance(&self, s: DiscState, h_s: f64, body: Body) -> Option<(DiscState, f64)> {
        self.walls
            .advance(s, h_s, body, |s, h| self.free_step(s, h, body))
    }
    fn uniform(&self) -> bool {
        self.forces.drag.is_none() && self.forces.central.is_none()
    }
    fn pull_m_s2(&self, pos_m: DVec2, body: Body) -> f64 {
        self.forces.position_acceleration_m_s2(pos_m, body).length()
    }
    fn rest_acceleration_m_s2(&self, pos_m: DVec2, body: Body) -> DVec2 {
        self.forces.acceleration_m_s2(pos_m, DVec2::ZERO, body)
    }
    fn potential_j(&self, pos_m: DVec2, body: Body) -> f64 {
        self.forces.potential_energy_j(pos_m, body)
    }
    fn dt_s(&self) -> f64 {
        self.dt_s
    }
    fn box_m(&self) -> Rect {
        self.walls.rect()
    }
}

/// Wall-clock time spent in each phase of [`World::step`], for `discs bench`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PhaseTimes {
    /// Integrating forces and wall bounces.
    pub integrate: Duration,
    /// Finding and resolving disc–disc contacts.
    pub collide: Duration,
}

/// A force hook that counts its evaluations.
struct Counted<'a, R> {
    rates: R,
    count: &'a Cell<u64>,
}

impl<R: Rates> Rates for Counted<'_, R> {
    #[inline]
    fn rate(&self, pos_m: DVec2, vel_m_s: DVec2) -> Rate {
        self.count.set(self.count.get() + 1);
        self.rates.rate(pos_m, vel_m_s)
    }
    #[inline]
    fn rate_near(&self, base_m: DVec2, offset_m: [DVec2; 2], vel_m_s: DVec2) -> Rate {
        self.count.set(self.count.get() + 1);
        self.rates.rate_near(base_m, offset_m, vel_m_s)
    }
    #[inline]
    fn depends_on_velocity(&self) -> bool {
        self.rates.depends_on_velocity()
    }
    #[inline]
    fn split(&self) -> LinearSplit {
        self.rates.split()
    }
    #[inline]
    fn rest_m_s2(&self, pos_m: DVec2) -> DVec2 {
        self.count.set(self.count.get() + 1);
        self.rates.rest_m_s2(pos_m)
    }
}

impl World {
    /// A world at step 0.
    #[must_use]
    pub fn new(
        discs: Discs,
        forces: ForceSet,
        walls: Walls,
        integrator: Integrator,
        dt_s: f64,
    ) -> Self {
        let carry = vec![Carry::default(); discs.len()];
        World {
            discs,
            forces,
            walls,
            integrator,
            force_evaluations: 0,
            allow_blowup: false,
            collisions: None,
            timings: PhaseTimes::default(),
            start_m: Vec::new(),
            start_v: Vec::new(),
            start_diss: Vec::new(),
            correction_j: 0.0,
            dt_s,
            steps_taken: 0,
            inelastic_loss_j: 0.0,
            carry,
            memory: Vec::new(),
            thermo: None,
        }
    }

    /// A world with one white disc in a `box_side_m`-sided square box with elastic exact
    /// walls: the reference worlds of the accuracy lab and the tests.
    #[must_use]
    pub fn one_disc(
        forces: ForceSet,
        integrator: Integrator,
        dt_s: f64,
        box_side_m: f64,
        start: (DVec2, DVec2),
        body: Body,
    ) -> Self {
        let mut discs = Discs::default();
        discs.push(start.0, start.1, body, [255, 255, 255]);
        let walls = Walls {
            width_m: box_side_m,
            height_m: box_side_m,
            restitution: 1.0,
            model: WallModel::Exact,
            rest_speed_m_s: 0.0,
        };
        World::new(discs, forces, walls, integrator, dt_s)
    }

    /// Simulated time in seconds, step · dt (computed, not accumulated, so it does not drift).
    #[must_use]
    pub fn time_s(&self) -> f64 {
        self.steps_taken as f64 * self.dt_s
    }

    /// Advance every disc by one step: integrate the forces, bouncing off the walls at the
    /// moment of impact ([`Walls::advance`]).
    ///
    /// On a step without a bounce the integrator's increment is added with compensated
    /// (TwoSum) summation: the rounding error of each addition is carried to the next step, so
    /// even dt = 1e-7 s over 10⁷ steps loses no accuracy to round-off.
    ///
    /// # Errors
    /// [`BlowUp`] when a position or velocity stops being finite. The world is left at the
    /// failed step, so the caller can report it; the previous frame is the last good one.
    pub fn step(&mut self) -> Result<(), BlowUp> {
        self.steps_taken += 1;
        let started = Instant::now();
        let mode = self.contact_mode();
        if let Some(mode) = mode {
            self.start_m.clone_from(&self.discs.pos_m);
            if mode == ContactMode::Events {
                // Only the event-driven contact stage re-integrates from the step's start.
                self.start_v.clone_from(&self.discs.vel_m_s);
                self.start_diss.clone_from(&self.discs.dissipated_j);
            }
        }
        let integrated = self
            .integrate()
            .map_err(|NonFinite(index)| BlowUp::new(self, index, BlowUpKind::NonFinite))?;
        self.inelastic_loss_j += integrated.wall_loss_j;
        self.force_evaluations += integrated.force_evaluations;
        let integrated_at = Instant::now();
        self.timings.integrate += integrated_at - started;
        if let (Some(ContactMode::Impulses), Some(c)) = (mode, self.collisions.as_mut()) {
            // Straight lines: the contact stage needs no events and no integrator.
            let rect = self.walls.rect();
            let meter = self.thermo.get_or_insert_with(|| {
                crate::thermo::Meter::new(rect.width_m, rect.height_m, &self.discs.radius_m)
            });
            let free = crate::collide::FreeStep {
                start_m: &self.start_m,
                rect,
                dt_s: self.dt_s,
                virial_region: Some(meter.inner_region()),
            };
            self.inelastic_loss_j += c.resolve(&free, &mut self.discs);
            // The gas meter observes the step; it changes nothing.
            let report = crate::thermo::StepReport {
                step: self.steps_taken,
                dt_s: self.dt_s,
                virial_inner_j_s: c.stats.virial_inner_j_s,
                wall_n_s_per_m: integrated.wall_n_s_per_m,
                contacts_so_far: c.stats.total_contacts,
            };
            let d = &self.discs;
            meter.observe(&report, |bulk| {
                let inner = d.pos_m.iter().filter(|&&p| bulk.contains(p)).count();
                let kinetic_j: f64 = d
                    .mass_kg
                    .iter()
                    .zip(&d.vel_m_s)
                    .map(|(&m, v)| crate::energy::kinetic_j(m, *v))
                    .sum();
                (inner, kinetic_j / d.len().max(1) as f64)
            });
        } else if let (Some(ContactMode::Events), Some(c)) = (mode, self.collisions.as_mut()) {
            let motion = Motion {
                stepper: Stepper::new(self.integrator, &self.forces),
                forces: &self.forces,
                walls: &self.walls,
                dt_s: self.dt_s,
            };
            let start = crate::collide::StepStart {
                pos_m: &self.start_m,
                vel_m_s: &self.start_v,
                dissipated_j: &self.start_diss,
            };
            let r = c.resolve_events(&start, &mut self.discs, &motion);
            self.inelastic_loss_j += r.loss_j;
            self.correction_j += r.correction_j;
            // The kinetic energy of the discs that fall asleep goes into E_diss.
            self.inelastic_loss_j += c.settle(&start, &mut self.discs, &motion);
            self.force_evaluations += motion.stepper.evaluations.get();
            for &k in c.cut_discs().iter().chain(c.fell_asleep()) {
                // A cut segment's end is a fresh state: its rounding carry and the
                // integrator's memory no longer apply.
                self.carry[k as usize] = Carry::default();
                if let Some(w) = self.memory.get_mut(k as usize) {
                    *w = Memory::default();
                }
            }
        }
        let reorder = self.keeps_cell_order() && self.steps_taken.is_multiple_of(REORDER_EVERY);
        if let Some(c) = &mut self.collisions {
            if reorder {
                let order = c.cell_order().to_vec();
                self.discs.permute(&order);
                c.renumber(&order);
                let carry: Vec<Carry> = order.iter().map(|&i| self.carry[i as usize]).collect();
                self.carry = carry;
                if !self.memory.is_empty() {
                    let mut old = std::mem::take(&mut self.memory);
                    self.memory = order
                        .iter()
                        .map(|&i| std::mem::take(&mut old[i as usize]))
                        .collect();
                }
            }
            self.timings.collide += integrated_at.elapsed();
        }
        Ok(())
    }

    /// Whether this world stores its discs in the grid's cell order, re-sorted every
    /// [`REORDER_EVERY`] steps: with collisions, above [`REORDER_ABOVE`] discs under forces and
    /// above [`parallel::PARALLEL_ABOVE`] without. Each disc keeps its identity
    /// ([`Discs::id`]).
    #[must_use]
    pub fn keeps_cell_order(&self) -> bool {
        let n = self.discs.len();
        self.contact_mode().is_some_and(|mode| {
            parallel::is_parallel(n) || (n > REORDER_ABOVE && mode == ContactMode::Events)
        })
    }

    /// How this world's contact stage resolves contacts, `None` without collisions: impulses
    /// without forces, events under them ([`ContactMode::of`]). Every step asks here, so a
    /// world whose forces are changed between steps changes mode with them.
    #[must_use]
    pub fn contact_mode(&self) -> Option<ContactMode> {
        self.collisions
            .as_ref()
            .map(|_| ContactMode::of(&self.forces))
    }

    /// Integrate every disc, in chunks of [`CHUNK`] discs through [`parallel::map_ordered`].
    /// Each chunk's sums are combined in chunk order, so the result is bit-identical whatever
    /// the number of threads.
    fn integrate(&mut self) -> Result<Integrated, NonFinite> {
        let n = self.discs.len();
        if self.integrator.keeps_memory() {
            // Cold for discs added since, and for a world that has just changed integrator.
            self.memory.resize(n, Memory::default());
        } else {
            self.memory.clear();
        }
        let Discs {
            pos_m,
            vel_m_s,
            mass_kg,
            radius_m,
            dissipated_j,
            asleep,
            ..
        } = &mut self.discs;
        asleep.resize(pos_m.len(), false);
        let ctx = ChunkContext {
            mass_kg,
            radius_m,
            asleep,
            integrator: self.integrator,
            forces: &self.forces,
            walls: &self.walls,
            dt_s: self.dt_s,
            free_flight: self.forces.is_empty(),
        };
        let memory = self
            .memory
            .chunks_mut(CHUNK)
            .map(Some)
            .chain(std::iter::repeat_with(|| None));
        let chunks = pos_m
            .chunks_mut(CHUNK)
            .zip(vel_m_s.chunks_mut(CHUNK))
            .zip(dissipated_j.chunks_mut(CHUNK))
            .zip(self.carry.chunks_mut(CHUNK))
            .zip(memory)
            .enumerate();
        let chunks = chunks.map(|(c, ((((pos, vel), diss), carry), memory))| Chunk {
            first: c * CHUNK,
            pos,
            vel,
            diss,
            carry,
            memory,
        });
        let results = parallel::map_ordered(n, chunks, |chunk| ctx.advance(chunk));
        let mut sum = Integrated::default();
        for r in results {
            let r = r?;
            sum.wall_loss_j += r.wall_loss_j;
            sum.force_evaluations += r.force_evaluations;
            sum.wall_n_s_per_m += r.wall_n_s_per_m;
        }
        Ok(sum)
    }

    /// Whether this world is a force-free colliding one, a gas whose thermodynamics
    /// [`World::thermo`] meters from its first step.
    #[must_use]
    pub fn is_metered_gas(&self) -> bool {
        self.contact_mode() == Some(ContactMode::Impulses)
    }

    /// Gravity's g, in m/s²: 0 without gravity.
    #[must_use]
    pub fn gravity_m_s2(&self) -> f64 {
        self.forces.gravity.map_or(0.0, |g| g.g_m_s2)
    }

    /// Whether this world's colliding discs are a granular gas: they lose energy in their
    /// contacts (e < 1) or fall (gravity), so that the recording logs their granular
    /// temperature, their dissipation rate and, under gravity, their density against height
    /// ([`crate::granular`]).
    #[must_use]
    pub fn is_granular(&self) -> bool {
        self.collisions.is_some() && (self.dissipates() || self.gravity_m_s2() > 0.0)
    }

    /// Whether anything in this world can take energy out of the discs: inelastic contacts
    /// or walls (e < 1), or drag. An elastic world's ledger books only round-off.
    #[must_use]
    pub fn dissipates(&self) -> bool {
        self.collisions
            .as_ref()
            .is_some_and(|c| c.settings.restitution < 1.0)
            || self.walls.restitution < 1.0
            || self.forces.drag.is_some()
    }

    /// What [`World::thermo`] read: `None` for a world that is not a force-free colliding
    /// one, else its reading or why it has none ([`crate::thermo::Meter::reading`]).
    #[must_use]
    pub fn thermo_reading(&self) -> Option<Result<crate::thermo::Reading, String>> {
        let contacts = self.collisions.as_ref()?.stats.total_contacts;
        Some(self.thermo.as_ref()?.reading(contacts))
    }

    /// A dt that would be stable for this world whatever its state, for a run that blew up
    /// ([`crate::stability::stable_dt_s`] at [`crate::stability::Stiffness::worst`]).
    #[must_use]
    pub fn stable_dt_s(&self) -> f64 {
        let stiff = crate::stability::Stiffness::worst(&self.discs, &self.forces);
        crate::stability::stable_dt_s(&stiff, self.integrator, self.dt_s)
    }

    /// A warning when this world's dt is past its integrator's stability limit
    /// ([`crate::stability::warning`]).
    #[must_use]
    pub fn stability_warning(&self) -> Option<String> {
        let stiff = crate::stability::Stiffness::of(&self.discs, &self.forces);
        crate::stability::warning(&stiff, self.integrator, self.dt_s)
    }

    /// Energies of the current state.
    #[must_use]
    pub fn energy(&self) -> Energy {
        let d = &self.discs;
        let mut e = Energy {
            dissipated_j: self.inelastic_loss_j,
            correction_j: self.correction_j,
            ..Energy::default()
        };
        for i in 0..d.len() {
            let body = d.body(i);
            e.kinetic_j += kinetic_j(body.mass_kg, d.vel_m_s[i]);
            // The central pull's potential from the disc's offset to the last bit of its
            // carry (the position's compensation), as IAS15's forces see it.
            e.potential_j +=
                self.forces
                    .potential_energy_near_j(d.pos_m[i], self.carry[i].pos_m.0, body);
            e.dissipated_j += d.dissipated_j[i];
        }
        e
    }

    /// The storage index of the disc with the most kinetic energy (0 with no discs).
    #[must_use]
    pub fn most_energetic_disc(&self) -> usize {
        let d = &self.discs;
        (0..d.len())
            .max_by(|&a, &b| {
                let ke = |i: usize| d.mass_kg[i] * d.vel_m_s[i].length_squared();
                ke(a).total_cmp(&ke(b))
            })
            .unwrap_or(0)
    }

    /// Total momentum Σ m·v in kg·m/s.
    #[must_use]
    pub fn momentum_kg_m_s(&self) -> DVec2 {
        let d = &self.discs;
        d.vel_m_s.iter().zip(&d.mass_kg).map(|(v, m)| *v * *m).sum()
    }

    /// Mean speed |v| over all discs in m/s (0 with no discs).
    #[must_use]
    pub fn mean_speed_m_s(&self) -> f64 {
        let n = self.discs.len();
        if n == 0 {
            return 0.0;
        }
        self.discs.vel_m_s.iter().map(|v| v.length()).sum::<f64>() / n as f64
    }

    /// The terminal fall speed m·g/(6πμR) shared by every disc, when the world has gravity and
    /// drag and all discs have the same mass and radius; otherwise `None`.
    #[must_use]
    pub fn terminal_speed_m_s(&self) -> Option<f64> {
        let (gravity, drag) = (self.forces.gravity?, self.forces.drag?);
        let first = (!self.discs.is_empty()).then(|| self.discs.body(0))?;
        let uniform = (0..self.discs.len()).all(|i| self.discs.body(i) == first);
        (uniform && drag.viscosity_pa_s > 0.0)
            .then(|| gravity.g_m_s2 * drag.relaxation_time_s(first))
    }
}
