//! The pieces of the simplified line-search SQP of the Appendix (Eq. 15-17, Algorithm 2):
//! the QP subproblem, a positive-definite Hessian approximation, the l1 merit function and the
//! merit-weight update. The loop that uses them is [`crate::planner`].
//!
//! The problem is `min_theta,Q  L(theta) - Q  s.t.  Q <= G_d(theta)` for every direction `d`
//! (Eq. 9), with joint limits as bounds on `theta`.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus,
};
use nalgebra::{DMatrix, DVector};

/// The linearisation at the current iterate that defines the QP subproblem (Eq. 16).
pub struct Subproblem<'a> {
    /// Positive-definite approximation of the Hessian of the Lagrangian, `n x n`.
    pub hessian: &'a DMatrix<f64>,
    /// `dL/dtheta`, length `n`.
    pub barrier_gradient: &'a [f64],
    /// `G_d(theta)`, length `D`.
    pub g: &'a [f64],
    /// `dG_d/dtheta`, `D x n`.
    pub g_jacobian: &'a DMatrix<f64>,
    /// The slack `Q`.
    pub q: f64,
    /// Bounds of the step: `lower[i] <= step[i] <= upper[i]` (joint limits and the trust box).
    pub lower: &'a [f64],
    pub upper: &'a [f64],
}

/// The solution of the QP subproblem.
#[derive(Clone, Debug)]
pub struct Step {
    pub theta: Vec<f64>,
    pub slack: f64,
    /// Multipliers of the constraints `Q + dQ <= G_d + dG_d dtheta`, length `D` (sum 1 at the
    /// optimum, by stationarity in `dQ`).
    pub multipliers: Vec<f64>,
}

impl Subproblem<'_> {
    /// Solves `min 1/2 dtheta^T H dtheta + dL^T dtheta - dQ`
    /// `s.t. Q + dQ <= G_d + dG_d^T dtheta` (Eq. 16) and the step bounds, with Clarabel.
    pub fn solve(&self) -> Result<Step, String> {
        let n = self.barrier_gradient.len();
        let d_count = self.g.len();
        let vars = n + 1;
        // P = blockdiag(H, 0), upper triangle in CSC.
        let mut p = vec![vec![0.0; vars]; vars];
        for (i, row) in p.iter_mut().enumerate().take(n) {
            for (j, v) in row.iter_mut().enumerate().take(n).skip(i) {
                *v = 0.5 * (self.hessian[(i, j)] + self.hessian[(j, i)]);
            }
        }
        let p = CscMatrix::from(&p).to_triu();
        let mut c: Vec<f64> = self.barrier_gradient.to_vec();
        c.push(-1.0);

        // Rows: D linearised constraints, then upper and lower step bounds.
        let mut rows = Vec::with_capacity(d_count + 2 * n);
        let mut b = Vec::with_capacity(d_count + 2 * n);
        for d in 0..d_count {
            let mut row: Vec<f64> = (0..n).map(|k| -self.g_jacobian[(d, k)]).collect();
            row.push(1.0);
            rows.push(row);
            b.push(self.g[d] - self.q);
        }
        for i in 0..n {
            let mut up = vec![0.0; vars];
            up[i] = 1.0;
            rows.push(up);
            b.push(self.upper[i]);
            let mut low = vec![0.0; vars];
            low[i] = -1.0;
            rows.push(low);
            b.push(-self.lower[i]);
        }
        let a = CscMatrix::from(&rows);
        let cones = [NonnegativeConeT(rows.len())];
        let settings = DefaultSettingsBuilder::default()
            .verbose(false)
            .build()
            .map_err(|e| format!("QP settings: {e:?}"))?;
        let mut solver = DefaultSolver::new(&p, &c, &a, &b, &cones, settings)
            .map_err(|e| format!("QP setup failed: {e:?}"))?;
        solver.solve();
        match solver.solution.status {
            SolverStatus::Solved | SolverStatus::AlmostSolved => {}
            other => return Err(format!("the QP subproblem was not solved ({other:?})")),
        }
        let x = &solver.solution.x;
        Ok(Step {
            theta: x[..n].to_vec(),
            slack: x[n],
            multipliers: solver.solution.z[..d_count].to_vec(),
        })
    }
}

/// The l1 merit function of Eq. 15: `phi = L - Q + rho sum_d max(0, Q - G_d)`.
pub fn merit(barrier: f64, q: f64, g: &[f64], rho: f64) -> f64 {
    barrier - q + rho * violation(q, g)
}

/// `sum_d max(0, Q - G_d)`: how far the slack exceeds the constraints.
pub fn violation(q: f64, g: &[f64]) -> f64 {
    g.iter().map(|gd| (q - gd).max(0.0)).sum()
}

/// The bound on the directional derivative of the merit along the step (Appendix):
/// `D phi <= dL^T dtheta - dQ - rho sum_d max(0, Q - G_d)`.
pub fn merit_slope(barrier_gradient: &[f64], step: &Step, violation: f64, rho: f64) -> f64 {
    dot(barrier_gradient, &step.theta) - step.slack - rho * violation
}

/// The merit weight update of Eq. 17: the smallest `rho >= current` with
/// `rho >= (dL^T dtheta - dQ) / ((1 - gamma) violation)` (so the slope is negative), and at
/// least the largest multiplier (so the l1 penalty is exact).
pub fn update_rho(
    current: f64,
    barrier_gradient: &[f64],
    step: &Step,
    violation: f64,
    gamma: f64,
) -> f64 {
    let mut rho = current.max(step.multipliers.iter().copied().fold(0.0, f64::max));
    if violation > 0.0 {
        let needed =
            (dot(barrier_gradient, &step.theta) - step.slack) / ((1.0 - gamma) * violation);
        rho = rho.max(needed);
    }
    rho
}

/// The symmetric matrix with the eigenvalues of `h` clamped from below to
/// `max(floor, largest / max_condition)`: positive definite with condition number at most
/// `max_condition` (the Appendix clamps by eigen-decomposition).
pub fn make_positive_definite(h: &DMatrix<f64>, max_condition: f64, floor: f64) -> DMatrix<f64> {
    let sym = (h + h.transpose()) * 0.5;
    let eig = sym.symmetric_eigen();
    let largest = eig.eigenvalues.iter().copied().fold(floor, f64::max);
    let lowest = (largest / max_condition).max(floor);
    let clamped = eig.eigenvalues.map(|v| v.max(lowest));
    &eig.eigenvectors * DMatrix::from_diagonal(&clamped) * eig.eigenvectors.transpose()
}

/// Damped BFGS update (Powell) of `b` with step `s` and gradient change `y`: keeps `b`
/// positive definite even when `s^T y <= 0`.
pub fn damped_bfgs_update(b: &mut DMatrix<f64>, s: &DVector<f64>, y: &DVector<f64>) {
    let bs = &*b * s;
    let sbs = s.dot(&bs);
    if sbs <= 0.0 || !sbs.is_finite() {
        return;
    }
    let sy = s.dot(y);
    let theta = if sy >= 0.2 * sbs {
        1.0
    } else {
        0.8 * sbs / (sbs - sy)
    };
    let r = y * theta + &bs * (1.0 - theta);
    let sr = s.dot(&r);
    if sr <= 0.0 || !sr.is_finite() {
        return;
    }
    *b -= &bs * bs.transpose() / sbs;
    *b += &r * r.transpose() / sr;
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}
