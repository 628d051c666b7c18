//! Kernel sums between the fixed object samples (targets) and the moving hand samples
//! (sources), `K(d) = exp(-d^2 / alpha)` with `alpha` in m^2 (Sec. V).
//!
//! For every object sample `x` and hand link `l` with world samples `y`, an evaluator returns
//! the per-link moments (DESIGN.md, "Make D cost nothing in the hot loop"):
//! - `a_l(x) = sum_y K(|x - y|)` (dimensionless),
//! - `u_l(x) = sum_y (x - y) K(|x - y|)` (m),
//! - `x cross u_l(x)` (m^2), the moment of `u_l` about the world origin.
//!
//! With weights `g_d(x)` these seven numbers per (x, l) give the kernel integral and its
//! derivative with respect to the link's rigid motion for every wrench direction at once:
//! since `dK/dy = (2 / alpha) (x - y) K`, a link moved with spatial velocity `(v, w)` changes
//! `sum_x g(x) a_l(x)` at the rate `(2 / alpha) sum_x g(x) [u_l(x) . v + (x cross u_l(x)) . w]`
//! (using `y cross (x - y) = x cross (x - y)`).
//!
//! [`KernelEvaluator`] is the seam between the planner and the ways of computing these sums:
//! an evaluator is built once over the object samples (they never move), re-prepared when alpha
//! changes, and asked for the moments of the hand at each configuration.
//!
//! # Accuracy
//! Every approximate evaluator keeps, for every object sample `x` and link `l` with `M_l`
//! samples, `|a_l(x) - exact| <= tol M_l` and `|u_l(x) - exact| <= tol M_l sqrt(alpha)`: the
//! error is at most `tol` times the sum of the weights (FGT convention), with `u` measured in
//! units of the kernel width. Pairs farther apart than [`cutoff_radius`] are dropped: there
//! `K <= tol` and `|x - y| K <= tol sqrt(alpha)`.

mod auto;
mod brute;
mod direct;
mod exp;
mod fgt;
mod grid;
mod lattice;
mod method;
mod moments;
pub(crate) mod simd;

use std::sync::Arc;

pub use auto::Auto;
pub use brute::BruteForce;
pub use fgt::Fgt;
pub use grid::Grid;
pub use method::build;
pub use moments::{KernelMoments, MomentEntry};

use nalgebra::{Point3, Vector3};

/// Number of moments per (object sample, link): `a`, `u` (3), `x cross u` (3).
pub const MOMENTS_PER_LINK: usize = 7;

/// The reach in kernel widths: the smallest `rho >= 1` with `rho exp(-rho^2) <= tol`, so that
/// a dropped pair at distance `d >= rho sqrt(alpha)` has `K(d) <= exp(-rho^2) <= tol` and
/// `d K(d) <= rho sqrt(alpha) exp(-rho^2) <= tol sqrt(alpha)` (`d K(d)` decreases beyond
/// `sqrt(alpha / 2)`). For `tol = 1e-6`, `rho = 3.8955`; `sqrt(ln(1 / tol)) = 3.717` would
/// bound `a` alone.
pub fn reach_in_widths(tolerance: f64) -> f64 {
    // rho^2 = ln(rho / tol): the fixed-point iteration increases monotonically to the root.
    let mut rho = (1.0 / tolerance).ln().sqrt().max(1.0);
    for _ in 0..100 {
        let next = (rho / tolerance).ln().sqrt().max(1.0);
        if next <= rho {
            break;
        }
        rho = next;
    }
    // The iteration stops a few ulps below the root; step just past it.
    while rho * (-rho * rho).exp() > tolerance {
        rho *= 1.0 + 1e-12;
    }
    rho
}

/// The cut-off radius `reach_in_widths(tol) sqrt(alpha)`, m.
pub fn cutoff_radius(alpha: f64, tolerance: f64) -> f64 {
    reach_in_widths(tolerance) * alpha.sqrt()
}

/// One link's samples in the world frame.
#[derive(Clone, Copy, Debug)]
pub struct SourceLink<'a> {
    /// Index of the link in `Robot::links`.
    pub link: usize,
    pub points: &'a [Point3<f64>],
}

/// `int_plane K(|x - y|) dy = pi alpha` (m^2): the kernel integral over a plane through `x`, the
/// contact strength of a flat surface touching a sample. It normalises contact strengths and the
/// grasp quality so that their size does not change with alpha.
pub fn plane_integral(alpha: f64) -> f64 {
    std::f64::consts::PI * alpha
}

/// An axis-aligned box of space an evaluator clusters samples into (the boxes of the fast Gauss
/// transform, the cells of a grid), for the viewer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cell {
    /// Centre, m.
    pub centre: Point3<f64>,
    /// Half the side along each axis, m.
    pub half_extent: Vector3<f64>,
}

/// The cells an evaluator used, with a generation number that changes whenever they do, so a
/// viewer can log them only when they change.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Structure {
    pub generation: u64,
    pub cells: Arc<Vec<Cell>>,
}

/// A way of computing [`KernelMoments`]: built once over the fixed object samples.
pub trait KernelEvaluator: Send {
    /// A short name for logs and result files (`"brute"`, `"grid"`, `"auto:grid"`, ...).
    fn name(&self) -> &'static str;

    /// Prepares for kernel width `alpha` (m^2): every structure that depends on alpha is
    /// rebuilt here, not per evaluation.
    fn prepare(&mut self, alpha: f64);

    /// The kernel width the evaluator is prepared for, m^2.
    fn alpha(&self) -> f64;

    /// The moments of the hand links `sources` (world frame) at the prepared alpha.
    fn moments(&mut self, sources: &[SourceLink<'_>]) -> KernelMoments;

    /// The occupied cells the last evaluation used (empty for evaluators without any).
    fn structure(&self) -> Structure;
}

/// Below this many operations (pairs, multiply-adds) a loop runs on the calling thread: waking
/// the worker threads costs more than it saves (tens of microseconds, milliseconds on a busy
/// machine).
pub(crate) const PARALLEL_MIN_WORK: f64 = 2e5;

/// `items.map(f)` in parallel when `work` (a count of operations) reaches
/// [`PARALLEL_MIN_WORK`], else in order on this thread: each item is computed on its own, so
/// the results are the same either way.
pub(crate) fn map_by_work<T: Sync, R: Send>(
    items: &[T],
    work: f64,
    f: impl Fn(&T) -> R + Sync + Send,
) -> Vec<R> {
    use rayon::prelude::*;
    if work >= PARALLEL_MIN_WORK {
        items.par_iter().map(f).collect()
    } else {
        items.iter().map(f).collect()
    }
}

/// Keeps a [`Structure`] up to date: a new generation whenever the list of cells changes.
#[derive(Clone, Debug, Default)]
pub(crate) struct StructureTracker {
    structure: Structure,
    /// Identifies the current cells (cell indices of the evaluator's current lattice).
    ids: Vec<u32>,
}

impl StructureTracker {
    /// Forgets the cells (a new lattice): the next [`update`](Self::update) makes a new
    /// generation.
    pub(crate) fn reset(&mut self) {
        self.structure.generation += 1;
        self.structure.cells = Arc::new(Vec::new());
        self.ids.clear();
    }

    /// Records the cells `ids`; `cell` makes the box of an id when they changed.
    pub(crate) fn update(&mut self, ids: Vec<u32>, cell: impl Fn(u32) -> Cell) {
        if ids != self.ids {
            self.structure.generation += 1;
            self.structure.cells = Arc::new(ids.iter().map(|&i| cell(i)).collect());
            self.ids = ids;
        }
    }

    pub(crate) fn get(&self) -> Structure {
        self.structure.clone()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reach_bounds_both_moments() {
        for tol in [1e-2, 1e-6, 1e-10, 1e-15] {
            let rho = reach_in_widths(tol);
            assert!(
                rho >= 1.0 && rho * (-rho * rho).exp() <= tol,
                "tol {tol}: rho {rho}"
            );
            // Minimal: a slightly smaller rho breaks the bound.
            let less = rho * (1.0 - 1e-9);
            assert!(
                less * (-less * less).exp() > tol,
                "tol {tol}: rho {rho} not minimal"
            );
        }
        assert!((reach_in_widths(1e-6) - 3.8955).abs() < 1e-4);
    }
}
