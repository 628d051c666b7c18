//! The backtracking line search of Algorithm 2 (lines 6-14): Armijo's sufficient decrease of the
//! l1 merit, with every trial the problem finds infeasible rejected like a trial that does not
//! decrease enough. So every accepted configuration is collision-free (Sec. IV-A).

use super::merit::merit;
use super::qp::Step;
use super::{Point, Problem};
use crate::model::kinematics::Configuration;

/// Trial steps shorter than this fraction of the QP step are not tried.
const SHORTEST_STEP: f64 = 1e-10;

/// Where the line search starts: the configuration, the QP step, and the merit's value and
/// slope along the step.
pub struct Start<'a> {
    pub cfg: &'a Configuration,
    pub step: &'a Step,
    /// The slack `Q`.
    pub q: f64,
    /// The merit weight `rho`.
    pub rho: f64,
    /// The merit `phi` at `cfg` and its directional derivative bound along the step.
    pub merit: f64,
    pub slope: f64,
}

/// An accepted trial: the step factor, the configuration and its evaluation.
pub struct Accepted<S> {
    pub factor: f64,
    pub cfg: Configuration,
    pub point: Point<S>,
}

/// Tries the step factors `1, beta, beta^2, ...` and returns the first that is feasible and
/// decreases the merit by at least `armijo * factor * slope`; `None` when none down to
/// [`SHORTEST_STEP`] does.
pub fn backtrack<P: Problem>(
    problem: &mut P,
    start: &Start<'_>,
    armijo: f64,
    beta: f64,
) -> Option<Accepted<P::State>> {
    let mut t = 1.0;
    while t > SHORTEST_STEP {
        let delta: Vec<f64> = start.step.theta.iter().map(|d| d * t).collect();
        let trial = start.cfg.step(&delta);
        if let Some(point) = problem.evaluate(&trial) {
            let phi = merit(
                point.barrier,
                start.q + t * start.step.slack,
                &point.g,
                start.rho,
            );
            if phi <= start.merit + armijo * t * start.slope {
                return Some(Accepted {
                    factor: t,
                    cfg: trial,
                    point,
                });
            }
        }
        t *= beta;
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{DMatrix, Isometry3};

    /// One joint variable `x` (the base is fixed): `G(x) = -(x - 1)^2`, no barrier, and
    /// infeasible beyond `x = wall`.
    struct Parabola {
        wall: f64,
        evaluations: usize,
    }

    impl Problem for Parabola {
        type State = ();
        fn evaluate(&mut self, cfg: &Configuration) -> Option<Point<()>> {
            self.evaluations += 1;
            let x = cfg.q[0];
            (x < self.wall).then(|| Point {
                g: vec![-(x - 1.0).powi(2)],
                barrier: 0.0,
                barrier_gradient: vec![0.0; 7],
                barrier_hessian: DMatrix::zeros(7, 7),
                state: (),
            })
        }
        fn g_jacobian(&mut self, _: &Point<()>) -> DMatrix<f64> {
            unreachable!("the line search needs no Jacobian")
        }
        fn accept(&mut self, _: &mut Point<()>) {}
        fn joint_limits(&self) -> &[(f64, f64)] {
            &[]
        }
    }

    /// The start at `x = 0` with `Q = G(0) = -1`: `phi = -Q + rho max(0, Q - G) = 1`, and the
    /// slope of `-Q` along the step is `-slack`.
    fn start_at_zero<'a>(step: &'a Step, cfg: &'a Configuration) -> Start<'a> {
        Start {
            cfg,
            step,
            q: -1.0,
            rho: 10.0,
            merit: 1.0,
            slope: -step.slack,
        }
    }

    fn step(dx: f64, slack: f64) -> Step {
        let mut theta = vec![0.0; 7];
        theta[6] = dx;
        Step {
            theta,
            slack,
            multipliers: vec![1.0],
        }
    }

    fn origin() -> Configuration {
        Configuration {
            base: Isometry3::identity(),
            q: vec![0.0],
        }
    }

    #[test]
    fn a_good_full_step_is_taken_at_once() {
        let mut p = Parabola {
            wall: f64::INFINITY,
            evaluations: 0,
        };
        // The step to x = 1 raises G from -1 to 0, and Q with it.
        let s = step(1.0, 1.0);
        let got = backtrack(&mut p, &start_at_zero(&s, &origin()), 0.1, 0.5).unwrap();
        assert_eq!((got.factor, p.evaluations), (1.0, 1));
        assert_eq!(got.cfg.q, vec![1.0]);
    }

    #[test]
    fn infeasible_trials_are_backtracked_over() {
        // A wall at x = 0.3: the factors 1 and 0.5 are infeasible, 0.25 is the first feasible.
        let mut p = Parabola {
            wall: 0.3,
            evaluations: 0,
        };
        let s = step(1.0, 0.4);
        let got = backtrack(&mut p, &start_at_zero(&s, &origin()), 0.1, 0.5).unwrap();
        assert_eq!((got.factor, p.evaluations), (0.25, 3));
    }

    #[test]
    fn no_descent_gives_none() {
        // A step away from the optimum that promises an increase of Q it cannot deliver.
        let mut p = Parabola {
            wall: f64::INFINITY,
            evaluations: 0,
        };
        let s = step(-1.0, 1.0);
        assert!(backtrack(&mut p, &start_at_zero(&s, &origin()), 0.1, 0.5).is_none());
    }
}
