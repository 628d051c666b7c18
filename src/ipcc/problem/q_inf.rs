//! The paper's objective: `G_d` of the kernel-integral relaxation (Eq. 6), whose minimum over
//! the wrench directions is Q_inf (Eq. 1).
//!
//! The SQP works with the normalised `G_hat_d = G_d / (pi alpha A_hand)`: `pi alpha` is the
//! kernel integral over a plane touching a sample ([`crate::ipcc::kernel::plane_integral`]) and
//! `A_hand` the hand's hull area, so `G_hat` is about "the support-weighted fraction of the
//! hand in contact" and keeps its size as alpha shrinks. This is the one place that
//! normalisation is made.

use std::time::{Duration, Instant};

use nalgebra::{DMatrix, Isometry3};

use super::Objective;
use crate::ipcc::kernel::{plane_integral, KernelEvaluator, KernelMoments, SourceLink, Structure};
use crate::ipcc::quality;
use crate::ipcc::wrench::SupportTable;
use crate::model::kinematics::LinkJacobian;
use crate::model::mesh::SurfaceSamples;

/// Q_inf's `G_d` from kernel sums between the object samples and the hand samples.
pub struct QInf<'a> {
    evaluator: Box<dyn KernelEvaluator>,
    hand_samples: &'a [Option<SurfaceSamples>],
    support: &'a SupportTable,
    /// Area per object sample, m^2.
    object_weight: f64,
    /// The links with samples, in the order of the moment blocks.
    sampled_links: Vec<usize>,
    /// Area per sample of each sampled link, m^2.
    link_weights: Vec<f64>,
    /// Total hull area of the hand, m^2.
    hand_area: f64,
    kernel_time: Duration,
}

/// The kernel moments of one configuration.
#[derive(Clone, Debug)]
pub struct QInfState {
    pub moments: KernelMoments,
    /// The cells the evaluator used for these moments.
    pub structure: Structure,
}

impl<'a> QInf<'a> {
    /// The objective with the support table `support` (one column per object sample, area
    /// `object_weight` m^2 each) and the hand's link samples (link frame), evaluated by
    /// `evaluator`.
    pub fn new(
        evaluator: Box<dyn KernelEvaluator>,
        hand_samples: &'a [Option<SurfaceSamples>],
        support: &'a SupportTable,
        object_weight: f64,
    ) -> QInf<'a> {
        let (sampled_links, link_weights) = hand_samples
            .iter()
            .enumerate()
            .filter_map(|(i, s)| s.as_ref().map(|s| (i, s.area_per_sample())))
            .unzip();
        QInf {
            evaluator,
            hand_samples,
            support,
            object_weight,
            sampled_links,
            link_weights,
            hand_area: hand_samples.iter().flatten().map(|s| s.surface_area).sum(),
            kernel_time: Duration::ZERO,
        }
    }

    /// The kernel width, m^2.
    pub fn alpha(&self) -> f64 {
        self.evaluator.alpha()
    }
}

impl Objective for QInf<'_> {
    type State = QInfState;

    fn evaluate(&mut self, poses: &[Isometry3<f64>]) -> (Vec<f64>, QInfState) {
        let clock = Instant::now();
        let world = quality::world_samples(self.hand_samples, poses);
        let sources: Vec<SourceLink> = self
            .sampled_links
            .iter()
            .map(|&link| SourceLink {
                link,
                points: world[link].as_deref().unwrap_or(&[]),
            })
            .collect();
        let moments = self.evaluator.moments(&sources);
        self.kernel_time += clock.elapsed();
        let c = moments.kernel_integral(&self.link_weights);
        let scale = self.scale();
        let g = quality::values(self.support, self.object_weight, &c)
            .into_iter()
            .map(|v| v / scale)
            .collect();
        let structure = self.evaluator.structure();
        (g, QInfState { moments, structure })
    }

    fn jacobian(&self, state: &QInfState, jacobians: &[LinkJacobian]) -> DMatrix<f64> {
        let q = quality::evaluate(
            self.support,
            self.object_weight,
            &state.moments,
            &self.link_weights,
            jacobians,
            self.alpha(),
        );
        q.jacobian / self.scale()
    }

    /// `pi alpha A_hand`: `G_d = scale * G_hat_d`.
    fn scale(&self) -> f64 {
        plane_integral(self.alpha()) * self.hand_area
    }

    fn set_alpha(&mut self, alpha: f64) {
        self.evaluator.prepare(alpha);
    }

    /// `c(x) / (pi alpha)` with `c(x) = int_{S_r} K(|x - y|) dy` (Eq. 4).
    fn contact_strength(&self, state: &QInfState) -> Vec<f64> {
        let plane = plane_integral(self.alpha());
        state
            .moments
            .kernel_integral(&self.link_weights)
            .into_iter()
            .map(|c| c / plane)
            .collect()
    }

    fn structure(&self, state: &QInfState) -> Structure {
        state.structure.clone()
    }

    fn method(&self) -> String {
        self.evaluator.name().to_string()
    }

    fn kernel_time(&self) -> Duration {
        self.kernel_time
    }
}
