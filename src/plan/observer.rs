//! The sink of a plan's iterates ([`Iterate`]): what an observer is shown, and what showing it
//! costs the planner.
//!
//! The planner shows every observer each accepted SQP iterate, where the closing stage ended
//! and each grasp it keeps or refines. The closing's rounds (the fingers moving onto the
//! object, round by round) it shows only to an observer that asks for them, a viewer or a
//! recording: an iterate carries the problem's values at its configuration, so each round
//! shown is one more evaluation of the kernel sums and the barriers on the planner's thread.
//! On `shadow_scissors` the 80 rounds of its closing cost 1.1 s of a 4.5 s plan, for a
//! progress line that prints none of them. The plan does not depend on what is shown: the
//! closing makes the same rounds, the same grasp and the same result file either way.

use super::iterate::Iterate;

/// What watches a plan.
pub trait Observer {
    /// Sees one iterate.
    fn observe(&mut self, it: &Iterate);

    /// Whether the closing stage's rounds are shown to it.
    fn sees_closing_rounds(&self) -> bool;
}

/// An observer made of a closure.
pub struct Sink<F> {
    observe: F,
    closing_rounds: bool,
}

impl<F: FnMut(&Iterate)> Sink<F> {
    /// Shown every iterate, the closing stage's rounds too: a viewer, a recording.
    pub fn every(observe: F) -> Sink<F> {
        Sink::new(true, observe)
    }

    /// Shown the SQP's iterates, the closing's end and the grasps the plan keeps, not each of
    /// the closing's rounds: a progress line.
    pub fn sqp(observe: F) -> Sink<F> {
        Sink::new(false, observe)
    }

    /// Shown the closing's rounds when `closing_rounds` says so: a wrapper that numbers or
    /// annotates the iterates it passes on to another observer, and asks for what that one
    /// asks for.
    pub fn new(closing_rounds: bool, observe: F) -> Sink<F> {
        Sink {
            observe,
            closing_rounds,
        }
    }
}

impl<F: FnMut(&Iterate)> Observer for Sink<F> {
    fn observe(&mut self, it: &Iterate) {
        (self.observe)(it)
    }

    fn sees_closing_rounds(&self) -> bool {
        self.closing_rounds
    }
}

/// Sees nothing: a batch's plans, a benchmark's.
pub struct Silent;

impl Observer for Silent {
    fn observe(&mut self, _: &Iterate) {}

    fn sees_closing_rounds(&self) -> bool {
        false
    }
}
