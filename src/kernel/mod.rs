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

mod brute;

use std::sync::Arc;

pub use brute::BruteForce;

use nalgebra::{Point3, Vector3};

/// Number of moments per (object sample, link): `a`, `u` (3), `x cross u` (3).
pub const MOMENTS_PER_LINK: usize = 7;

/// One link's samples in the world frame.
#[derive(Clone, Copy, Debug)]
pub struct SourceLink<'a> {
    /// Index of the link in `Robot::links`.
    pub link: usize,
    pub points: &'a [Point3<f64>],
}

/// The moments of every (object sample, link) pair: an `N x 7L` row-major table, row `x`
/// holding `[a_l, u_l.x, u_l.y, u_l.z, (x cross u_l).x, .y, .z]` for each link `l` in order.
#[derive(Clone, Debug, PartialEq)]
pub struct KernelMoments {
    /// The link indices, in the order of the column blocks.
    pub links: Vec<usize>,
    /// `N * 7 * links.len()` values.
    pub data: Vec<f64>,
}

impl KernelMoments {
    /// Number of values per object sample (`7 L`).
    pub fn row_len(&self) -> usize {
        MOMENTS_PER_LINK * self.links.len()
    }

    /// The moments of object sample `x`.
    pub fn row(&self, x: usize) -> &[f64] {
        let n = self.row_len();
        &self.data[x * n..(x + 1) * n]
    }

    /// Number of object samples.
    pub fn target_count(&self) -> usize {
        self.data.len().checked_div(self.row_len()).unwrap_or(0)
    }

    /// `sum_l weight_l a_l(x)` for every object sample: with `weight_l` the area per sample of
    /// link `l` this is the kernel integral `int_{S_r} K(|x - y|) dy` of Eq. 4 (m^2).
    pub fn kernel_integral(&self, link_weights: &[f64]) -> Vec<f64> {
        assert_eq!(link_weights.len(), self.links.len());
        (0..self.target_count())
            .map(|x| {
                self.row(x)
                    .chunks_exact(MOMENTS_PER_LINK)
                    .zip(link_weights)
                    .map(|(m, w)| w * m[0])
                    .sum()
            })
            .collect()
    }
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
    /// A short name for logs and result files (`"brute"`, ...).
    fn name(&self) -> &'static str;

    /// Prepares for kernel width `alpha` (m^2): every structure that depends on alpha is
    /// rebuilt here, not per evaluation.
    fn prepare(&mut self, alpha: f64);

    /// The kernel width the evaluator is prepared for, m^2.
    fn alpha(&self) -> f64;

    /// The moments of the hand links `sources` (world frame) at the prepared alpha.
    fn moments(&mut self, sources: &[SourceLink<'_>]) -> KernelMoments;

    /// The cells used by the last evaluation (empty for evaluators without any).
    fn structure(&self) -> Structure;
}
