//! Disc–disc collisions (the lecture's task 4): a contact stage after every step.
//!
//! **Detection.** A swept test under linear relative motion between the start and end of the
//! step: a pair is in contact when its centres come within R₁ + R₂ at any time in the step
//! (so a fast disc cannot pass through another inside one step), or are within
//! [`CONTACT_SLOP`] of touching at its end (so resting and chained contacts, as in Newton's
//! cradle, transmit impulses). Candidates come from a uniform [`grid::Grid`] whose cells are at
//! least 2·R_max + 2·(largest displacement in the step) wide, so every pair that can touch is
//! in neighbouring cells and a step costs O(N) for a uniform gas. [`brute_force_pairs`] tests
//! every pair and exists for the tests, which prove the grid finds exactly the same pairs.
//!
//! **Response.** For each contact, in the grid's fixed order, an impulse along the contact
//! normal n, J = −(1 + e)·(v_rel·n)/(1/m₁ + 1/m₂), applied only while the pair approaches;
//! [`Collisions::iterations`] sweeps over all contacts let chains settle. The impulse is equal
//! and opposite, so momentum is conserved to round-off; with e = 1 kinetic energy is conserved
//! too, and any loss for e < 1 is counted as dissipated.
//!
//! **Positions.** A pair that crossed during the step is put back at its moment of contact and
//! moved on with its new velocities for the rest of the step (exact for free flight). A pair
//! still overlapping is pushed apart along n by its overlap, shared by inverse mass, which
//! moves no centre of mass and changes no velocity, so it injects no kinetic energy.
//!
//! **Limits.** Contacts found in one step are resolved in that step; a push that creates a new
//! overlap with a third disc is resolved in the next step. Motion within a step is assumed
//! linear for detection, so a disc whose path curves strongly within one step (dt far past the
//! stability limit) can still miss a contact.

pub mod grid;

use crate::world::Discs;
use glam::DVec2;

/// Pairs within this fraction of R₁ + R₂ of touching count as in contact.
pub const CONTACT_SLOP: f64 = 1e-9;

/// Settings and scratch space of the contact stage.
#[derive(Clone, Debug, PartialEq)]
pub struct Collisions {
    /// Restitution e of disc–disc impacts, in [0, 1]. CLI: `--restitution` (default 1).
    pub restitution: f64,
    /// Sweeps of impulses over the contacts of a step, ≥ 1. Default 4.
    pub iterations: u32,
    /// Contacts found in the last step.
    pub contacts: usize,
    /// Contacts found over all steps so far.
    pub total_contacts: u64,
    /// The change of total momentum made by the contact stage, summed over all steps, in
    /// kg·m/s: zero up to round-off, since every impulse is equal and opposite.
    pub momentum_change_kg_m_s: DVec2,
    /// Time spent building the grid and testing pairs, so far.
    pub broadphase: std::time::Duration,
    /// Time spent on impulses and position corrections, so far.
    pub response: std::time::Duration,
    grid: grid::Grid,
    found: Vec<Contact>,
}

impl Collisions {
    /// Collisions with restitution `e` and the default iterations.
    #[must_use]
    pub fn new(restitution: f64) -> Self {
        Collisions {
            restitution,
            iterations: 4,
            contacts: 0,
            total_contacts: 0,
            momentum_change_kg_m_s: DVec2::ZERO,
            broadphase: std::time::Duration::ZERO,
            response: std::time::Duration::ZERO,
            grid: grid::Grid::default(),
            found: Vec::new(),
        }
    }

    /// The disc indices in the grid's cell order, as of the last step's grid.
    #[must_use]
    pub fn cell_order(&self) -> &[u32] {
        self.grid.order()
    }

    /// Bytes of scratch space held.
    #[must_use]
    pub fn bytes(&self) -> usize {
        self.grid.bytes() + self.found.capacity() * std::mem::size_of::<Contact>()
    }
}

/// A pair in contact during the step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Contact {
    /// The lower disc index.
    pub i: usize,
    /// The higher disc index.
    pub j: usize,
    /// Unit normal from i to j at contact.
    pub normal: DVec2,
    /// Fraction of the step at which they touched; 1 for a pair touching or overlapping at
    /// the end of the step.
    pub at: f64,
}

/// The swept contact test of discs i and j, given their start and end positions.
#[must_use]
pub fn contact(i: usize, j: usize, start_m: &[DVec2], d: &Discs) -> Option<Contact> {
    let (d0, d1) = (start_m[j] - start_m[i], d.pos_m[j] - d.pos_m[i]);
    let reach = d.radius_m[i] + d.radius_m[j];
    swept_contact(d0, d1, reach).map(|(normal, at)| Contact { i, j, normal, at })
}

/// The swept test on the separation d0 (start) → d1 (end) of two discs with radii summing
/// to `reach`: the contact normal and the fraction of the step at which they touch.
///
/// A pair that started apart is in contact when its centres came within `reach` during the
/// step; the normal and time are those of first contact, so an impact is resolved with the
/// geometry it had, however far the discs moved into each other by the end of the step. A
/// pair already touching at the start (within [`CONTACT_SLOP`]) stays in contact while it is
/// still touching at the end, with the end normal: resting and chained contacts.
#[must_use]
pub fn swept_contact(d0: DVec2, d1: DVec2, reach: f64) -> Option<(DVec2, f64)> {
    let touch = reach * (1.0 + CONTACT_SLOP);
    let touching_at_end = d1.length_squared() <= touch * touch;
    let end_normal = || d1.try_normalize().unwrap_or(DVec2::X);
    if d0.length_squared() <= touch * touch {
        return touching_at_end.then(|| (end_normal(), 1.0));
    }
    // Started apart: did the centres come within `reach`? Solve |d0 + m·t| = reach.
    let m = d1 - d0;
    let (a, b, c) = (
        m.length_squared(),
        d0.dot(m),
        d0.length_squared() - reach * reach,
    );
    let disc = b * b - a * c;
    if a > 0.0 && b < 0.0 && disc >= 0.0 {
        let t = (-b - disc.sqrt()) / a;
        if t <= 1.0 {
            return Some(((d0 + m * t).normalize(), t.max(0.0)));
        }
    }
    touching_at_end.then(|| (end_normal(), 1.0))
}

/// Every contact among all pairs, O(N²): the reference the grid is tested against.
#[must_use]
pub fn brute_force_pairs(start_m: &[DVec2], d: &Discs) -> Vec<(usize, usize)> {
    let n = d.len();
    (0..n)
        .flat_map(|i| (i + 1..n).map(move |j| (i, j)))
        .filter(|&(i, j)| contact(i, j, start_m, d).is_some())
        .collect()
}

/// Every contact the grid finds, as (lower, higher) index pairs in the grid's order.
#[must_use]
pub fn grid_pairs(
    start_m: &[DVec2],
    d: &Discs,
    width_m: f64,
    height_m: f64,
) -> Vec<(usize, usize)> {
    let mut c = Collisions::new(1.0);
    c.detect(start_m, d, width_m, height_m);
    c.found.iter().map(|k| (k.i, k.j)).collect()
}

impl Collisions {
    fn detect(&mut self, start_m: &[DVec2], d: &Discs, width_m: f64, height_m: f64) {
        let r_max = d.radius_m.iter().copied().fold(0.0, f64::max);
        let moved = start_m
            .iter()
            .zip(&d.pos_m)
            .map(|(a, b)| (*b - *a).length_squared())
            .fold(0.0, f64::max)
            .sqrt();
        let cell_m = (2.0 * r_max + 2.0 * moved) * (1.0 + 2.0 * CONTACT_SLOP);
        self.grid
            .build(&d.pos_m, start_m, &d.radius_m, (width_m, height_m), cell_m);
        self.grid.contacts(moved, &mut self.found);
    }

    /// Find and resolve the contacts of one step. `start_m` holds the positions at the start
    /// of the step, `dt_s` its length. Returns the kinetic energy lost (0 for e = 1, up to
    /// round-off).
    pub fn resolve(
        &mut self,
        start_m: &[DVec2],
        d: &mut Discs,
        width_m: f64,
        height_m: f64,
        dt_s: f64,
    ) -> f64 {
        let started = std::time::Instant::now();
        self.detect(start_m, d, width_m, height_m);
        let detected = std::time::Instant::now();
        self.broadphase += detected - started;
        self.contacts = self.found.len();
        self.total_contacts += self.found.len() as u64;
        let momentum = |d: &Discs| {
            d.vel_m_s
                .iter()
                .zip(&d.mass_kg)
                .map(|(v, m)| *v * *m)
                .sum::<DVec2>()
        };
        let before = if self.found.is_empty() {
            DVec2::ZERO
        } else {
            momentum(d)
        };
        let loss_j = self.respond(start_m, d, width_m, height_m, dt_s);
        if !self.found.is_empty() {
            self.momentum_change_kg_m_s += momentum(d) - before;
        }
        self.response += detected.elapsed();
        loss_j
    }

    fn respond(
        &mut self,
        start_m: &[DVec2],
        d: &mut Discs,
        width_m: f64,
        height_m: f64,
        dt_s: f64,
    ) -> f64 {
        if self.found.is_empty() {
            return 0.0;
        }
        let ke = |d: &Discs, k: &Contact| {
            0.5 * (d.mass_kg[k.i] * d.vel_m_s[k.i].length_squared()
                + d.mass_kg[k.j] * d.vel_m_s[k.j].length_squared())
        };
        let mut loss_j = 0.0;
        let e = self.restitution;
        for _ in 0..self.iterations {
            let mut any = false;
            for k in &self.found {
                let (wi, wj) = (1.0 / d.mass_kg[k.i], 1.0 / d.mass_kg[k.j]);
                let vn = (d.vel_m_s[k.j] - d.vel_m_s[k.i]).dot(k.normal);
                if vn >= 0.0 {
                    continue;
                }
                any = true;
                let before = ke(d, k);
                let impulse = -(1.0 + e) * vn / (wi + wj);
                d.vel_m_s[k.i] -= k.normal * (impulse * wi);
                d.vel_m_s[k.j] += k.normal * (impulse * wj);
                loss_j += before - ke(d, k);
            }
            if !any {
                break;
            }
        }
        for k in &self.found {
            if k.at < 1.0 {
                // Crossed during the step: back to the moment of contact, then on with the
                // new velocities.
                for idx in [k.i, k.j] {
                    let contact_m = start_m[idx] + (d.pos_m[idx] - start_m[idx]) * k.at;
                    d.pos_m[idx] = contact_m + d.vel_m_s[idx] * ((1.0 - k.at) * dt_s);
                }
            }
            let gap = d.pos_m[k.j] - d.pos_m[k.i];
            let overlap = d.radius_m[k.i] + d.radius_m[k.j] - gap.length();
            if overlap > 0.0 {
                let n = gap.try_normalize().unwrap_or(k.normal);
                let (wi, wj) = (1.0 / d.mass_kg[k.i], 1.0 / d.mass_kg[k.j]);
                d.pos_m[k.i] -= n * (overlap * wi / (wi + wj));
                d.pos_m[k.j] += n * (overlap * wj / (wi + wj));
            }
        }
        for k in &self.found {
            for idx in [k.i, k.j] {
                let r = d.radius_m[idx];
                d.pos_m[idx] =
                    d.pos_m[idx].clamp(DVec2::splat(r), DVec2::new(width_m - r, height_m - r));
            }
        }
        loss_j
    }
}
