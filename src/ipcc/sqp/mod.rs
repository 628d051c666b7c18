//! The simplified line-search SQP of the Appendix (Eq. 15-17, Algorithm 2), over any
//! [`Problem`] of the form of Eq. 9:
//!
//! `min_theta,Q  L(theta) - Q  s.t.  Q <= G_d(theta)` for every `d`,
//!
//! with `L` a barrier (infinite outside the feasible set), `G_d` the functions whose minimum is
//! maximised, joint limits as bounds and a trust box on each step. The pieces: the QP
//! subproblem ([`qp`], Eq. 16), the merit and its weight ([`merit`], Eq. 15, 17), the Hessian
//! approximation ([`hessian`]), the line search ([`line_search`]) and the trust box ([`trust`]).
//! [`Sqp::iterate`] is one pass of Algorithm 2's loop; what happens between passes (alpha
//! continuation, stopping) is the caller's (`plan::planner`).

pub mod hessian;
pub mod line_search;
pub mod merit;
pub mod qp;
pub mod trust;

use nalgebra::{DMatrix, DVector};

pub use hessian::{damped_bfgs_update, make_positive_definite};
pub use merit::{merit, merit_slope, update_rho, violation};
pub use qp::{QpError, Step, Subproblem};
pub use trust::TrustBox;

use crate::model::kinematics::Configuration;

/// What the SQP knows of the problem at one configuration.
#[derive(Clone, Debug)]
pub struct Point<S> {
    /// `G_d(theta)`, one per constraint of Eq. 9.
    pub g: Vec<f64>,
    /// The barrier `L(theta)` (Eq. 8), its gradient and a positive semidefinite Hessian
    /// approximation (`n x n`).
    pub barrier: f64,
    pub barrier_gradient: Vec<f64>,
    pub barrier_hessian: DMatrix<f64>,
    /// Whatever else the problem keeps about the configuration.
    pub state: S,
}

/// A problem of the form of Eq. 9, as the SQP sees it.
pub trait Problem {
    type State;

    /// Everything at `cfg`; `None` when `cfg` is infeasible (a barrier is infinite, or an
    /// exact check finds a collision): the line search then tries a shorter step.
    fn evaluate(&mut self, cfg: &Configuration) -> Option<Point<Self::State>>;

    /// `dG_d / dtheta` at `point`, `D x n`.
    fn g_jacobian(&mut self, point: &Point<Self::State>) -> DMatrix<f64>;

    /// Called once a step is accepted, before the next iteration: the place for updates made
    /// in alternation with the steps (Algorithm 2, line 15); it may change the barrier.
    fn accept(&mut self, point: &mut Point<Self::State>);

    /// `(lower, upper)` of every joint variable (rad or m).
    fn joint_limits(&self) -> &[(f64, f64)];
}

/// The settings of Algorithm 2.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SqpSettings {
    /// Armijo constant c of the sufficient-decrease test, in (0, 1).
    pub armijo: f64,
    /// Backtracking factor beta of the line search, in (0, 1).
    pub backtrack: f64,
    /// gamma of the merit-weight update, Eq. 17, in (0, 1).
    pub merit_gamma: f64,
    /// tau: a step whose largest component, in units of the trust box, is below this ends the
    /// iterations.
    pub tolerance: f64,
    /// Largest condition number of the Hessian approximation.
    pub max_hessian_condition: f64,
    pub trust: TrustBox,
}

/// The iterate of Algorithm 2 and what it carries from one iteration to the next.
#[derive(Clone, Debug)]
pub struct SqpState<S> {
    pub cfg: Configuration,
    pub point: Point<S>,
    /// `dG_d/dtheta` at `point`.
    pub g_jacobian: DMatrix<f64>,
    /// The slack `Q` of Eq. 9.
    pub q: f64,
    /// The merit weight `rho` of Eq. 15.
    pub rho: f64,
    /// The BFGS approximation of the Hessian of the Lagrangian's `G` part.
    pub bfgs: DMatrix<f64>,
}

/// What one iteration did.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Progress {
    /// A step was accepted with this step factor.
    Accepted { step: f64 },
    /// No step was accepted: `converged` when the QP step itself vanished (step below the
    /// tolerance, or no descent left), otherwise the line search found no acceptable trial.
    Stalled { converged: bool },
}

/// The driver of Algorithm 2.
pub struct Sqp {
    settings: SqpSettings,
    scales: DVector<f64>,
}

impl Sqp {
    /// The driver for `dimension` free variables.
    pub fn new(settings: SqpSettings, dimension: usize) -> Sqp {
        Sqp {
            scales: settings.trust.scales(dimension),
            settings,
        }
    }

    /// The initial Hessian: curvature such that a unit-gradient step is about the trust box.
    pub fn fresh_hessian(&self) -> DMatrix<f64> {
        DMatrix::from_diagonal(&self.scales.map(|s| 1e-2 / (s * s)))
    }

    /// The state at `cfg`, with the slack at `min_d G_d` and `rho = 1`; `None` when `cfg` is
    /// infeasible.
    pub fn start<P: Problem>(
        &self,
        problem: &mut P,
        cfg: &Configuration,
    ) -> Option<SqpState<P::State>> {
        let point = problem.evaluate(cfg)?;
        Some(SqpState {
            cfg: cfg.clone(),
            q: min(&point.g).0,
            g_jacobian: problem.g_jacobian(&point),
            point,
            rho: 1.0,
            bfgs: self.fresh_hessian(),
        })
    }

    /// Starts over at the state's configuration after the problem changed (a new alpha):
    /// re-evaluates, resets the slack and the Hessian, keeps `rho`. `false` when the
    /// configuration is no longer feasible (the state is then unchanged).
    pub fn restart<P: Problem>(&self, problem: &mut P, state: &mut SqpState<P::State>) -> bool {
        let Some(point) = problem.evaluate(&state.cfg) else {
            return false;
        };
        state.q = min(&point.g).0;
        state.g_jacobian = problem.g_jacobian(&point);
        state.point = point;
        state.bfgs = self.fresh_hessian();
        true
    }

    /// Forgets the curvature learnt so far (after a failed line search).
    pub fn reset_hessian<S>(&self, state: &mut SqpState<S>) {
        state.bfgs = self.fresh_hessian();
    }

    /// One iteration of Algorithm 2: the QP step (Eq. 16), the merit weight (Eq. 17), the line
    /// search (lines 6-14), the BFGS update and the problem's alternating update (line 15).
    pub fn iterate<P: Problem>(
        &self,
        problem: &mut P,
        state: &mut SqpState<P::State>,
    ) -> Result<Progress, QpError> {
        let s = &self.settings;
        let hessian = make_positive_definite(
            &(&state.bfgs + &state.point.barrier_hessian),
            s.max_hessian_condition,
            1e-12,
        );
        let (lower, upper) = s.trust.bounds(&state.cfg, problem.joint_limits());
        let step = Subproblem {
            hessian: &hessian,
            barrier_gradient: &state.point.barrier_gradient,
            g: &state.point.g,
            g_jacobian: &state.g_jacobian,
            q: state.q,
            lower: &lower,
            upper: &upper,
        }
        .solve()?;
        let gradient = &state.point.barrier_gradient;
        let viol = violation(state.q, &state.point.g);
        state.rho = update_rho(state.rho, gradient, &step, viol, s.merit_gamma);
        let phi = merit(state.point.barrier, state.q, &state.point.g, state.rho);
        let slope = merit_slope(gradient, &step, viol, state.rho);
        let step_size = step
            .theta
            .iter()
            .zip(self.scales.iter())
            .map(|(d, s)| (d / s).abs())
            .fold(0.0, f64::max);
        if step_size < s.tolerance || slope > -1e-14 * (1.0 + phi.abs()) {
            return Ok(Progress::Stalled { converged: true });
        }
        let start = line_search::Start {
            cfg: &state.cfg,
            step: &step,
            q: state.q,
            rho: state.rho,
            merit: phi,
            slope,
        };
        let Some(accepted) = line_search::backtrack(problem, &start, s.armijo, s.backtrack) else {
            return Ok(Progress::Stalled { converged: false });
        };
        let t = accepted.factor;
        // BFGS on the G part of the Lagrangian, -sum_d lambda_d G_d.
        let next_jacobian = problem.g_jacobian(&accepted.point);
        let multipliers = DVector::from_column_slice(&step.multipliers);
        let lagrangian_gradient = |jac: &DMatrix<f64>| -(jac.transpose() * &multipliers);
        let y = lagrangian_gradient(&next_jacobian) - lagrangian_gradient(&state.g_jacobian);
        damped_bfgs_update(
            &mut state.bfgs,
            &(DVector::from_column_slice(&step.theta) * t),
            &y,
        );
        state.cfg = accepted.cfg;
        state.point = accepted.point;
        state.g_jacobian = next_jacobian;
        state.q += t * step.slack;
        problem.accept(&mut state.point);
        Ok(Progress::Accepted { step: t })
    }
}

/// The smallest value and its index (the first of equal ones); `(inf, 0)` when empty.
pub fn min(values: &[f64]) -> (f64, usize) {
    values.iter().enumerate().fold(
        (f64::INFINITY, 0),
        |best, (i, &v)| if v < best.0 { (v, i) } else { best },
    )
}
