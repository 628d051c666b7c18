//! The QP subproblem of Eq. 16, solved with Clarabel over a working set of its constraints.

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

/// How many constraints of Eq. 16 the first working set holds: those of the smallest `G_d`.
/// At the solutions of the default scene's plan one to four constraints bind (1.7 on
/// average); a set of 16 holds them nearly always, so one solve of a sixth of the size
/// usually suffices.
const WORKING_SET: usize = 16;

/// A left-out constraint counts as violated when its linearisation falls below the new slack
/// by more than this share of `1 + |Q + dQ|`: about Clarabel's own feasibility tolerance, so
/// that the working-set solution satisfies every constraint as well as a solve of all of
/// them would.
const VIOLATION_TOLERANCE: f64 = 1e-8;

impl Subproblem<'_> {
    /// Solves `min 1/2 dtheta^T H dtheta + dL^T dtheta - dQ`
    /// `s.t. Q + dQ <= G_d + dG_d^T dtheta` (Eq. 16) and the step bounds, with Clarabel, over a
    /// working set of the constraints: the [`WORKING_SET`] of the smallest `G_d` first; the
    /// constraints the solution violates join the set and it is solved again. The result is
    /// the solution of the whole subproblem: the whole feasible set lies within the working
    /// set's, so a working-set solution that satisfies every constraint is optimal for all of
    /// them. Left-out constraints have zero multipliers.
    pub fn solve(&self) -> Result<Step, QpError> {
        let d_count = self.g.len();
        let mut order: Vec<usize> = (0..d_count).collect();
        order.sort_by(|&a, &b| self.g[a].total_cmp(&self.g[b]));
        let mut working: Vec<usize> = order[..WORKING_SET.min(d_count)].to_vec();
        loop {
            let step = self.solve_over(&working)?;
            let level = self.q + step.slack;
            let tolerance = VIOLATION_TOLERANCE * (1.0 + level.abs());
            let violated: Vec<usize> = order
                .iter()
                .copied()
                .filter(|d| !working.contains(d))
                .filter(|&d| self.linearised(d, &step.theta) < level - tolerance)
                .collect();
            if violated.is_empty() {
                return Ok(step);
            }
            working.extend(violated);
        }
    }

    /// Solves the subproblem with every constraint at once: the reference the working-set
    /// [`solve`](Self::solve) is tested against.
    pub fn solve_all(&self) -> Result<Step, QpError> {
        self.solve_over(&(0..self.g.len()).collect::<Vec<_>>())
    }

    /// `G_d + dG_d^T dtheta`.
    fn linearised(&self, d: usize, theta: &[f64]) -> f64 {
        let row = self.g_jacobian.row(d);
        self.g[d] + row.iter().zip(theta).map(|(j, t)| j * t).sum::<f64>()
    }

    /// The subproblem with the constraints `rows` only; the multipliers of the others are 0.
    fn solve_over(&self, rows: &[usize]) -> Result<Step, QpError> {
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

        // Rows: the linearised constraints, then upper and lower step bounds.
        let mut a_rows = Vec::with_capacity(rows.len() + 2 * n);
        let mut b = Vec::with_capacity(rows.len() + 2 * n);
        for &d in rows {
            let mut row: Vec<f64> = (0..n).map(|k| -self.g_jacobian[(d, k)]).collect();
            row.push(1.0);
            a_rows.push(row);
            b.push(self.g[d] - self.q);
        }
        for i in 0..n {
            let mut up = vec![0.0; vars];
            up[i] = 1.0;
            a_rows.push(up);
            b.push(self.upper[i]);
            let mut low = vec![0.0; vars];
            low[i] = -1.0;
            a_rows.push(low);
            b.push(-self.lower[i]);
        }
        let a = CscMatrix::from(&a_rows);
        let cones = [NonnegativeConeT(a_rows.len())];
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
        let mut multipliers = vec![0.0; d_count];
        for (&d, &z) in rows.iter().zip(&solver.solution.z) {
            multipliers[d] = z;
        }
        Ok(Step {
            theta: x[..n].to_vec(),
            slack: x[n],
            multipliers,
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
