//! The reference evaluator: every (object sample, hand sample) pair, no approximation.

use nalgebra::Point3;
use rayon::prelude::*;

use super::{KernelEvaluator, KernelMoments, SourceLink, Structure, MOMENTS_PER_LINK};

/// Direct summation over all pairs: `O(N M)` exps. Object samples are processed in parallel;
/// each row is summed in a fixed order, so the result does not depend on the number of threads.
#[derive(Clone, Debug)]
pub struct BruteForce {
    targets: Vec<Point3<f64>>,
    alpha: f64,
}

impl BruteForce {
    /// The evaluator over the object samples `targets` (world frame, m), prepared for `alpha`.
    pub fn new(targets: &[Point3<f64>], alpha: f64) -> BruteForce {
        BruteForce {
            targets: targets.to_vec(),
            alpha,
        }
    }
}

impl KernelEvaluator for BruteForce {
    fn name(&self) -> &'static str {
        "brute"
    }

    fn prepare(&mut self, alpha: f64) {
        self.alpha = alpha;
    }

    fn alpha(&self) -> f64 {
        self.alpha
    }

    fn moments(&mut self, sources: &[SourceLink<'_>]) -> KernelMoments {
        let inv_alpha = 1.0 / self.alpha;
        let row_len = MOMENTS_PER_LINK * sources.len();
        let mut data = vec![0.0; self.targets.len() * row_len];
        data.par_chunks_exact_mut(row_len.max(1))
            .zip(self.targets.par_iter())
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

    fn structure(&self) -> Structure {
        Structure::default()
    }
}
