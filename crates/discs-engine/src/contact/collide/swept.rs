//! The swept test of a pair on the chords of its discs' paths, and what it writes: a
//! [`Contact`] with its normal and time without forces, a [`Candidate`] for the event stage
//! under forces.

use super::settings::CONTACT_SLOP;
use crate::dynamics::store::Discs;
use glam::DVec2;

/// What the cheap rejection of a pair reads of one disc, kept together so it is one load.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub(super) struct Near {
    /// Position at the end of the step, or, once the contact stage has cut the disc's path,
    /// at the end of its current segment: exactly the position the segment's state reaches
    /// there, which the exact contact times read instead of computing it again.
    pub(super) end_m: DVec2,
    /// (radius + distance moved in the step)·(1 + [`CONTACT_SLOP`]): two discs whose end
    /// positions are farther apart than the sum of their reaches cannot have touched.
    pub(super) reach_m: f64,
}

impl Near {
    /// The cheap rejection: false when the two discs' end positions are farther apart than
    /// the sum of their reaches, so they cannot have touched.
    #[inline]
    pub(super) fn may_meet(self, other: Near) -> bool {
        let bound = self.reach_m + other.reach_m;
        (other.end_m - self.end_m).length_squared() <= bound * bound
    }
}

/// A pair in contact during the step.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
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

/// A pair the event stage looks at closer in one step, and why.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Candidate {
    /// The lower disc index.
    pub i: usize,
    /// The higher disc index.
    pub j: usize,
    /// Why the pair is looked at.
    pub reason: Reason,
}

/// Why the event stage looks at a pair.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Reason {
    /// The swept test on the chords of the discs' paths finds a contact.
    Swept,
    /// It finds none, but a disc may have met a wall in the step, so its path is not its
    /// chord and the chord test cannot rule a contact out.
    MayHaveMetWall,
}

/// What the swept test of a pair writes: a [`Contact`] with its normal and time without
/// forces, a [`Candidate`] under forces.
pub(super) trait PairTest: Sized + Send {
    /// The pair `i < j` when the swept test on the chords finds a contact.
    fn swept(i: usize, j: usize, start_m: &[DVec2], d: &Discs) -> Option<Self>;
    /// The pair `i < j` when the chord test found none but a disc may have met a wall.
    fn bent(i: usize, j: usize) -> Option<Self>;
}

impl PairTest for Contact {
    fn swept(i: usize, j: usize, start_m: &[DVec2], d: &Discs) -> Option<Self> {
        contact(i, j, start_m, d)
    }

    /// Without forces no path bends before the contact stage: nothing to look closer at.
    fn bent(_: usize, _: usize) -> Option<Self> {
        None
    }
}

impl PairTest for Candidate {
    /// The event stage finds each pair's own contact time and normal: only whether there
    /// is a contact is decided here ([`swept_meets`]).
    fn swept(i: usize, j: usize, start_m: &[DVec2], d: &Discs) -> Option<Self> {
        let (d0, d1) = (start_m[j] - start_m[i], d.pos_m[j] - d.pos_m[i]);
        swept_meets(d0, d1, d.radius_m[i] + d.radius_m[j]).then_some(Candidate {
            i,
            j,
            reason: Reason::Swept,
        })
    }

    fn bent(i: usize, j: usize) -> Option<Self> {
        Some(Candidate {
            i,
            j,
            reason: Reason::MayHaveMetWall,
        })
    }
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
    // Started apart: did the centres come within `reach`?
    let Approach { m, a, b, disc } = Approach::new(d0, d1, reach);
    if a > 0.0 && b < 0.0 && disc >= 0.0 {
        let t = (-b - disc.sqrt()) / a;
        if t <= 1.0 {
            return Some(((d0 + m * t).normalize(), t.max(0.0)));
        }
    }
    touching_at_end.then(|| (end_normal(), 1.0))
}

/// The quadratic |d0 + m·t|² = reach² of a separation moving linearly from d0 to d1 over the
/// step (t from 0 to 1): a·t² + 2b·t + c = 0 with its discriminant b² − a·c, and m = d1 − d0.
#[derive(Clone, Copy)]
struct Approach {
    m: DVec2,
    a: f64,
    b: f64,
    disc: f64,
}

impl Approach {
    #[inline]
    fn new(d0: DVec2, d1: DVec2, reach: f64) -> Self {
        let m = d1 - d0;
        let (a, b, c) = (
            m.length_squared(),
            d0.dot(m),
            d0.length_squared() - reach * reach,
        );
        Approach {
            m,
            a,
            b,
            disc: b * b - a * c,
        }
    }
}

/// Whether [`swept_contact`] finds a contact, decided the same way without the normal and
/// time, and without a branch on the outcome: most pairs the listed-pair test asks about do
/// not touch, and which ones do follows no pattern a branch predictor can learn.
#[inline]
pub(super) fn swept_meets(d0: DVec2, d1: DVec2, reach: f64) -> bool {
    let touch = reach * (1.0 + CONTACT_SLOP);
    let touching_at_end = d1.length_squared() <= touch * touch;
    let touching_at_start = d0.length_squared() <= touch * touch;
    let Approach { a, b, disc, .. } = Approach::new(d0, d1, reach);
    let t = (-b - disc.max(0.0).sqrt()) / a;
    let hit = (a > 0.0) & (b < 0.0) & (disc >= 0.0) & (t <= 1.0);
    touching_at_end | (!touching_at_start & hit)
}

/// The swept test of `pairs`, in order, onto `out`: each pair whose cheap rejection passes
/// and whose swept test finds a contact, or, when a disc may have met a wall (`kinked`, empty
/// for none), that the event stage must look at closer ([`PairTest`]).
pub(super) fn test_pairs<T: PairTest>(
    pairs: &[[u32; 2]],
    (near, kinked): (&[Near], &[bool]),
    start_m: &[DVec2],
    d: &Discs,
    out: &mut Vec<T>,
) {
    let bent = |k: usize| kinked.get(k).copied().unwrap_or(false);
    for &[i, j] in pairs {
        let (i, j) = (i as usize, j as usize);
        if !near[i].may_meet(near[j]) || (d.is_asleep(i) && d.is_asleep(j)) {
            continue;
        }
        let found = match T::swept(i, j, start_m, d) {
            Some(c) => Some(c),
            // A bounce off a wall bends the path: let the contact stage look closer.
            None if bent(i) || bent(j) => T::bent(i, j),
            None => None,
        };
        if let Some(c) = found {
            out.push(c);
        }
    }
}
