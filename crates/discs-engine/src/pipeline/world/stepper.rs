//! One disc's step with the world's integrator: the stepper that counts force evaluations
//! and serves the walls' bounce search from a recorded path, and the compensated (TwoSum)
//! sums that carry each step's rounding error to the next.

use crate::dynamics::forces::{Body, ForceSet};
use crate::dynamics::integrators::{
    Dense, DiscForces, DiscState, Increment, Integrator, LinearSplit, Memory, Rate, Rates, Rounding,
};
use glam::DVec2;
use std::cell::{Cell, RefCell};

/// The rounding error of a compensated sum, to be added to the next increment.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub(super) struct Carry {
    pub(super) pos_m: Compensation,
    pub(super) vel_m_s: Compensation,
}

#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub(super) struct Compensation(pub(super) DVec2);

impl Compensation {
    /// `sum + inc`, with the rounding error of this and earlier additions folded in and the new
    /// rounding error kept (Knuth's TwoSum, exact for any magnitudes).
    pub(super) fn add(&mut self, sum: DVec2, inc: DVec2) -> DVec2 {
        let y = inc + self.0;
        let s = sum + y;
        let y_part = s - sum;
        self.0 = (sum - (s - y_part)) + (y - y_part);
        s
    }

    /// `sum + inc + low`, where `low` (below `inc`'s last bit, this carry already folded in)
    /// replaces the carry: `sum + inc` exactly (TwoSum), then its error and `low` together,
    /// so nothing of `low` is rounded away at `inc`'s scale.
    pub(super) fn add_split(&mut self, sum: DVec2, inc: DVec2, low: DVec2) -> DVec2 {
        let s = sum + inc;
        let inc_part = s - sum;
        let error = (sum - (s - inc_part)) + (inc - inc_part);
        self.0 = DVec2::ZERO;
        self.add(s, error + low)
    }
}

/// One disc's step with the world's integrator, counting force evaluations.
pub(super) struct Stepper<'a> {
    integrator: Integrator,
    forces: &'a ForceSet,
    /// Force evaluations made through this stepper.
    pub(super) evaluations: Cell<u64>,
    /// The last recorded path ([`Stepper::path_step`]), and the body it was recorded for.
    path: RefCell<Option<(Body, Dense)>>,
}

impl<'a> Stepper<'a> {
    pub(super) fn new(integrator: Integrator, forces: &'a ForceSet) -> Self {
        Stepper {
            integrator,
            forces,
            evaluations: Cell::new(0),
            path: RefCell::new(None),
        }
    }

    pub(super) fn increment(&self, s: DiscState, h_s: f64, body: Body) -> Increment {
        self.integrator.increment(s, h_s, &self.rates(body))
    }

    /// [`Stepper::increment`] with the carry in and out and the disc's memory
    /// ([`Integrator::increment_with_rounding`]).
    pub(super) fn increment_with_rounding(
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
    /// for IAS15 a point on its recorded path from `s` ([`crate::dynamics::integrators::Dense`]). The
    /// search asks for many times from one start, and the path answers them all from one
    /// integration.
    pub(super) fn path_step(&self, s: DiscState, h_s: f64, body: Body) -> DiscState {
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
