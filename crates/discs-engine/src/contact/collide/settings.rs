//! The contact stage's settings, in one place, each documented with its default (as rapier's
//! `IntegrationParameters`): the limits on the stage's work and the tolerances it keeps. The
//! contact law it applies (restitution, rest speed, the TC rule, sleeping) is the world's
//! ([`crate::contact::law`]).

use crate::contact::law::ContactLaw;

/// Pairs within this fraction of R₁ + R₂ of touching count as in contact.
pub const CONTACT_SLOP: f64 = 1e-9;

/// The neighbour list's skin is at least this many times the largest radius R_max. A wider
/// skin lists more pairs and is rebuilt less often. Tuned with `discs bench` on `gas`: 1, 2
/// and 3 gave 1.7, 2.4 and 4.0 steps per build and 0.9, 1.4 and 2.4 listed pairs per disc at
/// N = 10⁵, and 3 was fastest.
pub const SKIN_PER_RADIUS: f64 = 3.0;
/// …and at least this many times the largest displacement in the step that builds it, so
/// the list is good for that step (a disc may stray skin/2 from where it was listed). Must be
/// more than 2. Larger values keep the list longer when discs move more than R_max per step,
/// but list many more pairs (13 per disc at 6, against 3 at 2.5, for `gas` at N = 10⁶).
pub const SKIN_PER_MOVE: f64 = 2.5;
/// Under forces each disc has its own skin: at least [`SKIN_PER_RADIUS`]·R_max, and this many
/// times its own displacement in the step that builds the list, so a fast disc keeps its
/// pairs for about half this many steps while the slow ones keep the common skin. With one
/// skin for all, a settled pile's few fastest discs (a 10⁴-disc pile has discs at 30 m/s,
/// a radius per step) had the list rebuilt every step. Tuned on `discs bench`'s pile rows.
pub const SKIN_PER_OWN_MOVE: f64 = 8.0;

/// Events (contacts and wall bounces) followed per disc in one step, at most, by default
/// ([`crate::contact::collide::ContactSettings::max_events_per_disc_step`]; [`ContactSettings::max_events_when_sleeping`]
/// for a pile that sleeps). Past it the disc
/// finishes the step on its own free path, with the walls' own located bounces
/// ([`crate::contact::walls::Bouncing::advance`]), and its remaining contacts in the step are left: a pair
/// that ends the step overlapping is parted by its contact at the start of the next one, by
/// velocity alone. This bounds the cost of a jammed crystal, where one contact after another
/// falls at the same instant (sequential impulses through a stack converge slowly).
pub const MAX_EVENTS_PER_DISC_STEP: u32 = 64;

/// An overlap deeper than this fraction of the smaller radius at the end of a step is counted
/// ([`crate::contact::collide::ContactStats::overlaps_left`]) and left to the next step's contact to part, by velocity.
pub const OVERLAP_TOLERANCE: f64 = 1e-9;

/// An overlap deeper than this fraction of the smaller radius at the end of a step would be
/// visible, and is pushed apart; the potential energy the push changes is logged as a
/// correction ([`crate::contact::collide::Resolution::correction_j`]), never as dissipation.
pub const PUSH_TOLERANCE: f64 = 1e-2;

/// The events followed per disc in one step in a pile that sleeps
/// ([`ContactSettings::max_events_when_sleeping`]): a disc that gives up on its contacts leaves an
/// overlap, and a disc in an overlap never sleeps, so a pile that is to come to rest must
/// resolve the jams of its collapse. With sleeping the cost of those events is paid only
/// while the pile forms (`discs bench --pile`).
pub const MAX_EVENTS_WHEN_SLEEPING: u32 = 1024;

/// The default [`ContactSettings::stray_search_limit`]. Tuned with `discs bench --pile`.
pub const STRAY_SEARCH_LIMIT: f64 = 0.01;

/// How much work the contact stage may do. The contact law it applies is the world's
/// ([`crate::contact::law::ContactLaw`]); these settings decide only the stage's cost and
/// reach, and [`ContactSettings::max_events`] reads the law to pick the limit a pile that
/// sleeps follows.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ContactSettings {
    /// Events (contacts and wall bounces) followed per disc in one step, at most; past it the
    /// disc finishes the step on its own path. Default [`MAX_EVENTS_PER_DISC_STEP`].
    pub max_events_per_disc_step: u32,
    /// The same limit for a pile that sleeps ([`ContactLaw::sleeps`]). Default
    /// [`MAX_EVENTS_WHEN_SLEEPING`].
    pub max_events_when_sleeping: u32,
    /// Under forces, a step in which at most this fraction of the discs (rounded up to a
    /// whole disc) left the neighbour list's reach keeps the list, and finds those discs'
    /// partners in the last build's grid; with more, the list is built again. In [0, 1]; 0
    /// builds it whenever any disc has left. Default [`STRAY_SEARCH_LIMIT`].
    pub stray_search_limit: f64,
}

impl Default for ContactSettings {
    fn default() -> Self {
        ContactSettings {
            max_events_per_disc_step: MAX_EVENTS_PER_DISC_STEP,
            max_events_when_sleeping: MAX_EVENTS_WHEN_SLEEPING,
            stray_search_limit: STRAY_SEARCH_LIMIT,
        }
    }
}

impl ContactSettings {
    /// The events followed per disc in one step under `law`:
    /// [`ContactSettings::max_events_when_sleeping`] when its discs may sleep,
    /// [`ContactSettings::max_events_per_disc_step`] otherwise.
    #[must_use]
    pub fn max_events(&self, law: &ContactLaw) -> u32 {
        if law.sleeps() {
            self.max_events_when_sleeping
        } else {
            self.max_events_per_disc_step
        }
    }
}

#[cfg(test)]
mod tests {
    //! The work limit follows the law: a pile that may sleep is followed through its collapse
    //! for more events per disc and step than one that may not.
    use super::*;

    #[test]
    fn a_pile_that_sleeps_follows_more_events() {
        let s = ContactSettings::default();
        let sleeping = ContactLaw::with_restitution(0.5).with_sleep(0.04);
        assert_eq!(s.max_events(&sleeping), MAX_EVENTS_WHEN_SLEEPING);
        assert_eq!(
            s.max_events(&ContactLaw::with_restitution(0.5)),
            MAX_EVENTS_PER_DISC_STEP
        );
    }
}
