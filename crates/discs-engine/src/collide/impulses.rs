//! The contact stage of a world without forces: every disc moves on a straight line, so
//! contacts are resolved as impulses over the step's contacts, and crossed pairs are put back
//! to their moment of contact.

use super::{Collisions, Contact};
use crate::energy::kinetic_j;
use crate::store::Discs;
use crate::walls::Rect;
use glam::DVec2;

/// Sweeps of impulses over a force-free step's contacts ([`Collisions::resolve`]).
pub const FREE_FLIGHT_SWEEPS: u32 = 4;

impl Collisions {
    /// Find and resolve the contacts of one step in a world without forces, where every disc
    /// moves on a straight line: impulses over the step's contacts in the list's order
    /// ([`FREE_FLIGHT_SWEEPS`] sweeps, so chains settle), crossed pairs put back to their moment
    /// of contact and moved on with their new velocities (exact for free flight), and any
    /// remaining overlap pushed apart, which changes no energy since there is no potential.
    /// `start_m` holds the positions at the start of the step, `dt_s` its length. Returns the
    /// kinetic energy lost (0 for e = 1, up to round-off). Worlds with forces use
    /// [`Collisions::resolve_events`].
    pub fn resolve(&mut self, start_m: &[DVec2], d: &mut Discs, rect: Rect, dt_s: f64) -> f64 {
        let started = std::time::Instant::now();
        self.detect(start_m, d, rect);
        let detected = std::time::Instant::now();
        self.stats.broadphase += detected - started;
        self.stats.contacts = self.found.len();
        self.stats.total_contacts += self.found.len() as u64;
        let loss_j = self.respond(start_m, d, rect, dt_s);
        self.stats.response += detected.elapsed();
        loss_j
    }

    fn respond(&mut self, start_m: &[DVec2], d: &mut Discs, rect: Rect, dt_s: f64) -> f64 {
        self.stats.virial_inner_j_s = 0.0;
        if self.found.is_empty() {
            return 0.0;
        }
        let ke = |d: &Discs, k: &Contact| {
            kinetic_j(d.mass_kg[k.i], d.vel_m_s[k.i]) + kinetic_j(d.mass_kg[k.j], d.vel_m_s[k.j])
        };
        let mut loss_j = 0.0;
        let e = self.settings.restitution;
        let region = self.virial_region;
        let mut virial_j_s = 0.0;
        for _ in 0..FREE_FLIGHT_SWEEPS {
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
                if let Some(bulk) = region {
                    // The collision virial of the bulk (crate::thermo): r_ij·Δp_i.
                    if bulk.contains((start_m[k.i] + start_m[k.j]) * 0.5) {
                        virial_j_s += (d.radius_m[k.i] + d.radius_m[k.j]) * impulse;
                    }
                }
                let (vi, vj) = (d.vel_m_s[k.i], d.vel_m_s[k.j]);
                d.vel_m_s[k.i] -= k.normal * (impulse * wi);
                d.vel_m_s[k.j] += k.normal * (impulse * wj);
                // The ledger: what this impulse did to the total momentum, which is only the
                // round-off of the two updates.
                self.stats.momentum_change_kg_m_s +=
                    (d.vel_m_s[k.i] - vi) * d.mass_kg[k.i] + (d.vel_m_s[k.j] - vj) * d.mass_kg[k.j];
                loss_j += before - ke(d, k);
            }
            if !any {
                break;
            }
        }
        self.stats.virial_inner_j_s = virial_j_s;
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
                d.pos_m[idx] = d.pos_m[idx].clamp(
                    DVec2::splat(r),
                    DVec2::new(rect.width_m - r, rect.height_m - r),
                );
            }
        }
        loss_j
    }
}
