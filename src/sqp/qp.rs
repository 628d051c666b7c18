//! The QP subproblem of Eq. 16, solved with Clarabel.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus,
};
use nalgebra::DMatrix;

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
    pub fn solve(&self) -> Result<Step, QpError> {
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
        // Presolve only drops rows with infinite bounds, and every bound here is finite.
        let settings = DefaultSettingsBuilder::default()
            .verbose(false)
            .presolve_enable(false)
            .build()
            .map_err(|e| QpError::Settings(format!("{e:?}")))?;
        let mut solver = DefaultSolver::new(&p, &c, &a, &b, &cones, settings)
            .map_err(|e| QpError::Setup(format!("{e:?}")))?;
        solver.solve();
        match solver.solution.status {
            SolverStatus::Solved | SolverStatus::AlmostSolved => {}
            other => return Err(QpError::NotSolved(format!("{other:?}"))),
        }
        let x = &solver.solution.x;
        Ok(Step {
            theta: x[..n].to_vec(),
            slack: x[n],
            multipliers: solver.solution.z[..d_count].to_vec(),
        })
    }
}

/// Why the QP subproblem could not be solved.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum QpError {
    #[error("the QP solver rejected its settings: {0}")]
    Settings(String),
    #[error(
        "the QP subproblem could not be set up (a non-finite value in the linearisation?): {0}"
    )]
    Setup(String),
    #[error("the QP subproblem was not solved (solver status {0})")]
    NotSolved(String),
}
