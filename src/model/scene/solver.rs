//! `[solver]`: the line-search SQP's settings and the result's contact tolerance.

use serde::Deserialize;

use super::check::{Check, SceneError};
use super::object::ObjectSpec;

/// The most SQP iterations a run may take (`solver.max_iterations`, `--max-iters`), and the
/// longest stage and stall window: the bundled scenes take at most about 4000, and at 5 to 50 ms
/// an iteration this bound is 8 minutes to 1.4 hours of planning, not days.
pub const MAX_ITERATIONS: usize = 100_000;

/// Why iteration counts are bounded, for the error.
pub(super) const ITERATIONS_WHY: &str = "a bound on the planning time";

/// Settings of the line-search SQP (Appendix, Algorithm 2).
#[derive(Clone, Debug, PartialEq)]
pub struct Solver {
    pub max_iterations: usize,
    /// Armijo constant c of the sufficient-decrease test.
    pub armijo: f64,
    /// Backtracking factor beta of the line search.
    pub backtrack: f64,
    /// gamma of the merit-weight update, Eq. 17.
    pub merit_gamma: f64,
    /// tau: stop when the step (infinity norm) falls below it.
    pub tolerance: f64,
    /// Largest condition number allowed for the Hessian approximation.
    pub max_hessian_condition: f64,
    /// Largest step per iteration of the base translation (m), of the base rotation (rad) and
    /// of each joint (rad or m): a trust box that keeps the linearisation honest.
    pub max_step_translation: f64,
    pub max_step_rotation: f64,
    pub max_step_joint: f64,
    /// Distance under which a link counts as touching the object in the result, m.
    pub contact_tolerance: f64,
    /// The stall test: a stage ends when the merit falls by less than `stall_tolerance` of its
    /// size over `stall_window` accepted iterations (`stall_window = 0` switches it off).
    pub stall_window: usize,
    pub stall_tolerance: f64,
}

impl Default for Solver {
    fn default() -> Self {
        Self {
            max_iterations: 1000,
            armijo: 0.1,
            backtrack: 0.5,
            merit_gamma: 0.1,
            tolerance: 1e-10,
            max_hessian_condition: 1e5,
            max_step_translation: 0.01,
            max_step_rotation: 0.1,
            max_step_joint: 0.1,
            contact_tolerance: 1e-3,
            stall_window: 20,
            stall_tolerance: 1e-3,
        }
    }
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub(super) struct SolverFile {
    max_iterations: Option<usize>,
    armijo: Option<f64>,
    backtrack: Option<f64>,
    merit_gamma: Option<f64>,
    tolerance: Option<f64>,
    max_hessian_condition: Option<f64>,
    max_step_translation: Option<f64>,
    max_step_rotation: Option<f64>,
    max_step_joint: Option<f64>,
    contact_tolerance: Option<f64>,
    stall_window: Option<usize>,
    stall_tolerance: Option<f64>,
}

impl Check<'_> {
    pub(super) fn solver(&self, s: SolverFile, object: &ObjectSpec) -> Result<Solver, SceneError> {
        let d = Solver::default();
        let solver = Solver {
            max_iterations: self.count(
                "solver.max_iterations",
                s.max_iterations.unwrap_or(d.max_iterations),
                0..=MAX_ITERATIONS,
                ITERATIONS_WHY,
            )?,
            armijo: self.open_unit("solver.armijo", s.armijo.unwrap_or(d.armijo))?,
            backtrack: self.open_unit("solver.backtrack", s.backtrack.unwrap_or(d.backtrack))?,
            merit_gamma: self
                .open_unit("solver.merit_gamma", s.merit_gamma.unwrap_or(d.merit_gamma))?,
            tolerance: self.positive("solver.tolerance", s.tolerance.unwrap_or(d.tolerance), "")?,
            max_hessian_condition: self.positive(
                "solver.max_hessian_condition",
                s.max_hessian_condition.unwrap_or(d.max_hessian_condition),
                "",
            )?,
            max_step_translation: self.positive(
                "solver.max_step_translation",
                s.max_step_translation.unwrap_or(d.max_step_translation),
                "m",
            )?,
            max_step_rotation: self.positive(
                "solver.max_step_rotation",
                s.max_step_rotation.unwrap_or(d.max_step_rotation),
                "rad",
            )?,
            max_step_joint: self.positive(
                "solver.max_step_joint",
                s.max_step_joint.unwrap_or(d.max_step_joint),
                "rad or m",
            )?,
            contact_tolerance: self.positive(
                "solver.contact_tolerance",
                s.contact_tolerance.unwrap_or(d.contact_tolerance),
                "m",
            )?,
            stall_window: self.count(
                "solver.stall_window",
                s.stall_window.unwrap_or(d.stall_window),
                0..=MAX_ITERATIONS,
                "0 switches the stall test off",
            )?,
            stall_tolerance: self.positive(
                "solver.stall_tolerance",
                s.stall_tolerance.unwrap_or(d.stall_tolerance),
                "",
            )?,
        };
        // The contact set of the evaluation samples the object within this distance of every
        // link: a tolerance the size of the object would sample all of it, for every link.
        if solver.contact_tolerance > object.size / 10.0 {
            return Err(self.fail(
                "solver.contact_tolerance",
                format!(
                    "= {} m is more than a tenth of `object.size` = {} m: a link that far away \
                     does not touch the object; the default is 0.001",
                    solver.contact_tolerance, object.size
                ),
            ));
        }
        if solver.max_hessian_condition < 1.0 {
            return Err(self.fail(
                "solver.max_hessian_condition",
                format!(
                    "= {} is below 1: a condition number is >= 1; the reference uses 1e5",
                    solver.max_hessian_condition
                ),
            ));
        }
        Ok(solver)
    }
}
