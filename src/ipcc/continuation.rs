//! The alpha continuation: Lemma 4.1 holds as alpha tends to 0, so the kernel width starts wide
//! (the hand feels the object from centimetres away) and shrinks in stages toward a contact
//! scale, so the final contacts sit on the surface (DESIGN.md, "A grasp must touch").

/// The schedule of kernel widths.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Schedule {
    /// The first stage's alpha, m^2.
    pub alpha: f64,
    /// The last stage's alpha, m^2 (`<= alpha`; equal switches the continuation off).
    pub alpha_min: f64,
    /// Factor from one stage's alpha to the next, in (0, 1).
    pub shrink: f64,
    /// Accepted iterations after which a stage ends even if it has not converged.
    pub stage_iterations: usize,
}

/// Where the continuation stands.
#[derive(Clone, Debug, PartialEq)]
pub struct Continuation {
    schedule: Schedule,
    alpha: f64,
    iterations_in_stage: usize,
}

impl Continuation {
    pub fn new(schedule: Schedule) -> Continuation {
        Continuation {
            alpha: schedule.alpha,
            schedule,
            iterations_in_stage: 0,
        }
    }

    /// The current stage's alpha, m^2.
    pub fn alpha(&self) -> f64 {
        self.alpha
    }

    /// Whether this is the last stage (alpha has reached `alpha_min`).
    pub fn is_last_stage(&self) -> bool {
        self.alpha <= self.schedule.alpha_min
    }

    /// Counts an accepted iteration of the current stage.
    pub fn count_iteration(&mut self) {
        self.iterations_in_stage += 1;
    }

    /// Whether the current stage has used up its iterations (never for the last stage).
    pub fn stage_exhausted(&self) -> bool {
        !self.is_last_stage() && self.iterations_in_stage >= self.schedule.stage_iterations
    }

    /// Moves to the next stage: alpha shrinks by the factor, but not below `alpha_min`.
    /// Returns the alphas before and after.
    pub fn advance(&mut self) -> (f64, f64) {
        let before = self.alpha;
        self.alpha = (self.alpha * self.schedule.shrink).max(self.schedule.alpha_min);
        self.iterations_in_stage = 0;
        (before, self.alpha)
    }

    /// Moves to a stage at `alpha` (m^2) chosen by the caller rather than the schedule; the
    /// stages after it shrink on from it, and it is the last if it is at or below `alpha_min`.
    /// Returns the alphas before and after.
    pub fn advance_to(&mut self, alpha: f64) -> (f64, f64) {
        let before = self.alpha;
        self.alpha = alpha;
        self.iterations_in_stage = 0;
        (before, self.alpha)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn schedule() -> Schedule {
        Schedule {
            alpha: 1e-3,
            alpha_min: 3e-4,
            shrink: 0.5,
            stage_iterations: 2,
        }
    }

    #[test]
    fn alpha_halves_down_to_its_floor() {
        let mut c = Continuation::new(schedule());
        assert_eq!(c.advance(), (1e-3, 5e-4));
        assert!(!c.is_last_stage());
        // 2.5e-4 would undershoot: the floor is taken instead, and it is the last stage.
        assert_eq!(c.advance(), (5e-4, 3e-4));
        assert!(c.is_last_stage());
        assert_eq!(c.advance(), (3e-4, 3e-4));
    }

    #[test]
    fn a_stage_ends_after_its_iterations_except_the_last() {
        let mut c = Continuation::new(schedule());
        c.count_iteration();
        assert!(!c.stage_exhausted());
        c.count_iteration();
        assert!(c.stage_exhausted());
        c.advance();
        assert!(
            !c.stage_exhausted(),
            "a new stage starts with no iterations"
        );
        c.advance();
        for _ in 0..10 {
            c.count_iteration();
        }
        assert!(
            !c.stage_exhausted(),
            "the last stage runs until the iteration limit"
        );
    }

    #[test]
    fn a_chosen_alpha_starts_a_stage_the_schedule_shrinks_on_from() {
        let mut c = Continuation::new(schedule());
        c.count_iteration();
        assert_eq!(c.advance_to(8e-4), (1e-3, 8e-4));
        assert!(
            !c.stage_exhausted(),
            "the chosen stage starts with no iterations"
        );
        assert_eq!(c.advance(), (8e-4, 4e-4));
        // Below the floor: the user's value stands, and that stage is the last.
        assert_eq!(c.advance_to(1e-4), (4e-4, 1e-4));
        assert!(c.is_last_stage());
    }

    #[test]
    fn equal_bounds_switch_the_continuation_off() {
        let c = Continuation::new(Schedule {
            alpha_min: 1e-3,
            ..schedule()
        });
        assert!(c.is_last_stage());
    }
}
