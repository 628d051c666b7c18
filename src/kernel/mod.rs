//! Kernel sums between the fixed object samples (targets) and the moving hand samples
//! (sources), `K(d) = exp(-d^2 / alpha)` with `alpha` in m^2 (Sec. V).
//!
//! For every object sample `x` and hand link `l` with world samples `y`, the evaluators return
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

mod brute;

pub use brute::brute_force_moments;

use nalgebra::Point3;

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
