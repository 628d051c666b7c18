//! The reference evaluator: every (object sample, hand sample) pair, no approximation.

use nalgebra::Point3;
use rayon::prelude::*;

use super::{KernelMoments, SourceLink, MOMENTS_PER_LINK};

/// The moments of [`KernelMoments`] by direct summation over all pairs: `O(N M)` exps. Object
/// samples are processed in parallel; each row is summed in a fixed order, so the result does
/// not depend on the number of threads.
pub fn brute_force_moments(
    alpha: f64,
    targets: &[Point3<f64>],
    sources: &[SourceLink<'_>],
) -> KernelMoments {
    let inv_alpha = 1.0 / alpha;
    let row_len = MOMENTS_PER_LINK * sources.len();
    let mut data = vec![0.0; targets.len() * row_len];
    data.par_chunks_exact_mut(row_len.max(1))
        .zip(targets.par_iter())
        .for_each(|(row, x)| {
            for (source, m) in sources.iter().zip(row.chunks_exact_mut(MOMENTS_PER_LINK)) {
                let (mut a, mut u) = (0.0, nalgebra::Vector3::zeros());
                for y in source.points {
                    let d = x - y;
                    let k = (-d.norm_squared() * inv_alpha).exp();
                    a += k;
                    u += d * k;
                }
                let xu = x.coords.cross(&u);
                m.copy_from_slice(&[a, u.x, u.y, u.z, xu.x, xu.y, xu.z]);
            }
        });
    KernelMoments {
        links: sources.iter().map(|s| s.link).collect(),
        data,
    }
}
