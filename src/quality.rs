//! The kernel-integral grasp quality (Eq. 6) and its exact derivative with respect to the free
//! variables.
//!
//! Discretised with object samples `x` (area `A_o` each) and hand samples `y` (area `A_l` each
//! on link `l`):
//!
//! `G_d(theta) = A_o sum_x g_d(x) sum_l A_l a_l(x)`, and `Q_inf = min_d G_d` (Eq. 1, 6).
//!
//! A link moving with spatial velocity `(v, w)` (world frame, at the origin) changes it at the
//! rate `(2 A_o A_l / alpha) sum_x g_d(x) [u_l(x) . v + (x cross u_l(x)) . w]` (see
//! [`crate::kernel`]), so the D directions enter only through one dense product of the
//! `D x N` support table with the `N x 7L` moment table.

use nalgebra::{DMatrix, DMatrixView, Isometry3, Matrix6xX, Point3};

use crate::kernel::{KernelMoments, MOMENTS_PER_LINK};
use crate::kinematics::LinkJacobian;
use crate::mesh::SurfaceSamples;
use crate::wrench::SupportTable;

/// `G_d` for every wrench direction and its Jacobian.
#[derive(Clone, Debug)]
pub struct Quality {
    /// `G_d`, one per direction (N m^4-ish units: support value times area squared).
    pub g: Vec<f64>,
    /// `dG_d / dtheta`, `D x n`.
    pub jacobian: DMatrix<f64>,
}

impl Quality {
    /// `Q_inf = min_d G_d` and the binding direction `d`.
    pub fn q_inf(&self) -> (f64, usize) {
        self.g.iter().enumerate().fold(
            (f64::INFINITY, 0),
            |best, (d, &v)| {
                if v < best.0 {
                    (v, d)
                } else {
                    best
                }
            },
        )
    }
}

/// Evaluates `G_d` and `dG_d/dtheta` from the kernel moments.
///
/// `link_weights[i]` is the area per sample of the link of column block `i` of `moments`;
/// `jacobians` are the link-pose derivatives indexed like `Robot::links`.
pub fn evaluate(
    support: &SupportTable,
    object_weight: f64,
    moments: &KernelMoments,
    link_weights: &[f64],
    jacobians: &[LinkJacobian],
    alpha: f64,
) -> Quality {
    let (d_count, n_samples) = (support.direction_count(), support.sample_count());
    assert_eq!(
        moments.target_count(),
        n_samples,
        "moments and support differ"
    );
    let dimension = jacobians.first().map_or(0, |j| j.linear.ncols());
    let row_len = moments.row_len();
    // P^T (7L x D) = M^T (7L x N) * S^T (N x D); both are the stored buffers read column-major.
    let m_t = DMatrixView::from_slice(&moments.data, row_len, n_samples);
    let s_t = DMatrixView::from_slice(support.as_slice(), n_samples, d_count);
    let p_t = m_t * s_t;

    let mut g = vec![0.0; d_count];
    let mut jacobian = DMatrix::zeros(d_count, dimension);
    for (block, (&link, &weight)) in moments.links.iter().zip(link_weights).enumerate() {
        let base = block * MOMENTS_PER_LINK;
        for (d, gd) in g.iter_mut().enumerate() {
            *gd += object_weight * weight * p_t[(base, d)];
        }
        // Rows 1..7 of the block: sum_x g_d u_l (3) and sum_x g_d (x cross u_l) (3).
        let rates = p_t.rows(base + 1, 6).transpose(); // D x 6
        let mut twist = Matrix6xX::zeros(dimension);
        twist.rows_mut(0, 3).copy_from(&jacobians[link].linear);
        twist.rows_mut(3, 3).copy_from(&jacobians[link].angular);
        jacobian += (2.0 * object_weight * weight / alpha) * rates * twist;
    }
    Quality { g, jacobian }
}

/// Every link's samples moved to the world frame by its pose (`None` stays `None`).
pub fn world_samples(
    samples: &[Option<SurfaceSamples>],
    poses: &[Isometry3<f64>],
) -> Vec<Option<Vec<Point3<f64>>>> {
    samples
        .iter()
        .zip(poses)
        .map(|(s, pose)| {
            s.as_ref()
                .map(|s| s.points.iter().map(|p| pose * p).collect())
        })
        .collect()
}

/// `G_d` alone (no Jacobian), for line-search trials: `A_o S c` with the kernel integral `c`.
pub fn values(support: &SupportTable, object_weight: f64, kernel_integral: &[f64]) -> Vec<f64> {
    (0..support.direction_count())
        .map(|d| {
            object_weight
                * support
                    .row(d)
                    .iter()
                    .zip(kernel_integral)
                    .map(|(g, c)| g * c)
                    .sum::<f64>()
        })
        .collect()
}
