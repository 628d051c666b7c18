//! The reference evaluator: every (object sample, hand sample) pair, libm's `exp`, no
//! approximation.

use nalgebra::{Point3, Vector3};
use rayon::prelude::*;

use super::{KernelEvaluator, KernelMoments, MomentEntry, SourceLink, Structure};

/// Direct summation over all pairs: `O(N M)` exps. Object samples are processed in parallel;
/// each sum runs in a fixed order, so the result does not depend on the number of threads.
/// Every (object sample, link) pair gets an entry (the table is dense).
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
        let entries: Vec<MomentEntry> = self
            .targets
            .par_iter()
            .enumerate()
            .flat_map_iter(|(x, p)| {
                sources.iter().enumerate().map(move |(block, source)| {
                    let (mut a, mut u) = (0.0, Vector3::zeros());
                    for y in source.points {
                        let d = p - y;
                        let k = (-d.norm_squared() * inv_alpha).exp();
                        a += k;
                        u += d * k;
                    }
                    MomentEntry::new(x as u32, block as u32, p, a, u)
                })
            })
            .collect();
        KernelMoments::new(
            sources.iter().map(|s| s.link).collect(),
            self.targets.len(),
            entries,
        )
    }

    fn structure(&self) -> Structure {
        Structure::default()
    }
}
