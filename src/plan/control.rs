//! How the caller steers a plan while it runs: stop it (Ctrl-C, `q`), end the current alpha
//! stage now (`n`), or choose the next stage's alpha (`a VALUE`). The planner reads the
//! requests at the end of an iterate, so a request never cuts an iterate in half; pausing is
//! the caller's own (its observer simply does not return), and none of this is a viewer's.

use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

/// The requests a caller can make of a running plan; shared between the planner's thread and
/// the caller's (a signal handler, a reader of standard input).
#[derive(Debug, Default)]
pub struct Control {
    stop: AtomicBool,
    end_stage: AtomicBool,
    /// The next stage's alpha as `f64` bits; 0 (the bits of +0.0) for none.
    next_alpha: AtomicU64,
}

impl Control {
    /// No request made; `const` so that a program-wide one can be a `static`.
    pub const fn new() -> Control {
        Control {
            stop: AtomicBool::new(false),
            end_stage: AtomicBool::new(false),
            next_alpha: AtomicU64::new(0),
        }
    }

    /// Asks the plan to stop at the end of the current iterate (its result is then marked
    /// interrupted).
    pub fn stop(&self) {
        self.stop.store(true, Ordering::Relaxed);
    }

    /// Whether a stop was asked for.
    pub fn stopped(&self) -> bool {
        self.stop.load(Ordering::Relaxed)
    }

    /// Asks the planner to end the current alpha stage after this iterate, as if it had
    /// converged there (the stage end is closed and judged as usual).
    pub fn end_stage(&self) {
        self.end_stage.store(true, Ordering::Relaxed);
    }

    /// Sets the alpha (m^2, positive and finite) of the next stage; the continuation shrinks on
    /// from it. A value at or below the schedule's `alpha_min` makes that stage the last; a
    /// request made during the last stage adds one more stage.
    pub fn set_next_alpha(&self, alpha: f64) -> Result<(), ControlError> {
        if !(alpha.is_finite() && alpha > 0.0) {
            return Err(ControlError::Alpha(alpha));
        }
        self.next_alpha.store(alpha.to_bits(), Ordering::Relaxed);
        Ok(())
    }

    /// Takes the request to end the stage, if one was made.
    pub fn take_end_stage(&self) -> bool {
        self.end_stage.swap(false, Ordering::Relaxed)
    }

    /// The requested alpha of the next stage, if one was set and not yet taken.
    pub fn next_alpha(&self) -> Option<f64> {
        let bits = self.next_alpha.load(Ordering::Relaxed);
        (bits != 0).then(|| f64::from_bits(bits))
    }

    /// Takes the requested alpha of the next stage.
    pub fn take_next_alpha(&self) -> Option<f64> {
        let bits = self.next_alpha.swap(0, Ordering::Relaxed);
        (bits != 0).then(|| f64::from_bits(bits))
    }

    /// Forgets every request: for the next run of a program that plans again (`--watch`).
    pub fn reset(&self) {
        self.stop.store(false, Ordering::Relaxed);
        self.end_stage.store(false, Ordering::Relaxed);
        self.next_alpha.store(0, Ordering::Relaxed);
    }
}

#[derive(Debug, thiserror::Error, PartialEq)]
pub enum ControlError {
    #[error("alpha {0} is not a kernel width: give a positive number of m^2, e.g. `a 5e-4`")]
    Alpha(f64),
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn requests_are_taken_once() {
        let control = Control::new();
        assert!(!control.take_end_stage());
        control.end_stage();
        assert!(control.take_end_stage());
        assert!(!control.take_end_stage());
        control.set_next_alpha(5e-4).unwrap();
        assert_eq!(control.next_alpha(), Some(5e-4));
        assert_eq!(control.take_next_alpha(), Some(5e-4));
        assert_eq!(control.take_next_alpha(), None);
    }

    #[test]
    fn a_bad_alpha_is_refused_and_reset_forgets_everything() {
        let control = Control::new();
        for bad in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
            assert!(control.set_next_alpha(bad).is_err(), "{bad}");
        }
        control.stop();
        control.end_stage();
        control.set_next_alpha(1e-3).unwrap();
        control.reset();
        assert!(!control.stopped());
        assert!(!control.take_end_stage());
        assert_eq!(control.next_alpha(), None);
    }
}
