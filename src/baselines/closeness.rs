//! The closeness energy of the paper's comparison (Sec. VI, "Comparisons"; also GraspIt!'s
//! contact energy): the grasp that "minimizes the distance between points on grippers and
//! object surfaces", with no force-equilibrium term.
//!
//! Over the hand samples `y_j` (all links, world frame, `N` in all) with their distance
//! `d_j = |y_j - p(y_j)|` to the exact object surface (`p` the closest surface point, parry's
//! projection on the mesh),
//!
//! `E = 1 / (N L) * sum_j (sqrt(d_j^2 + delta^2) - delta)`,
//!
//! a pseudo-Huber distance: linear in `d_j` far from the object (every sample is pulled, also
//! from centimetres away, unlike a kernel), quadratic within `delta` of it and smooth
//! everywhere. `L` (m) makes it dimensionless and O(1) (the hand's mean distance in units of
//! `L`), the size of the normalised Q_inf (`G_hat`, [`crate::ipcc::problem::QInf`]) the barrier weight is set
//! against. The objective is the one function `G_1 = -E`; the SQP maximises it.
//!
//! Its gradient: where the closest point is unique, `dd_j / dy_j = (y_j - p_j) / d_j`, so
//! `dE / dy_j = (y_j - p_j) / (N L sqrt(d_j^2 + delta^2))` (no division by `d_j`), and through
//! the link Jacobians `dy/dtheta_k = v_k + w_k x y`, per link `F . v_k + T . w_k` with
//! `F = sum_j dE/dy_j` and `T = sum_j y_j x dE/dy_j`.

use std::time::{Duration, Instant};

use nalgebra::{DMatrix, Isometry3, Point3, Vector3};
use rayon::prelude::*;

use crate::ipcc::kernel::Structure;
use crate::ipcc::problem::Objective;
use crate::model::collision::{contact_proximity, ObjectShape};
use crate::model::kinematics::LinkJacobian;
use crate::model::mesh::SurfaceSamples;
use crate::model::robot::Robot;
use crate::plan::control::Control;
use crate::plan::observer::Observer;
use crate::plan::outcome::Outcome;
use crate::plan::pipeline::{self, Driver, PlanError};
use crate::plan::selection::Judge;
use crate::plan::setup::Setup;

/// The closeness energy's `G_1 = -E` (see the module documentation).
pub struct Closeness<'a> {
    robot: &'a Robot,
    object: &'a ObjectShape,
    hand_samples: &'a [Option<SurfaceSamples>],
    /// The object samples, for the display value ([`Objective::contact_strength`]).
    object_points: &'a [Point3<f64>],
    /// `delta`, m.
    smoothing: f64,
    /// `L`, m.
    length: f64,
    /// `N`.
    count: usize,
    time: Duration,
}

/// What the energy keeps about one configuration.
#[derive(Clone, Debug)]
pub struct ClosenessState {
    /// `E`, dimensionless.
    pub energy: f64,
    /// Per link with samples: the link, `F = sum_j dE/dy_j` (1/m) and `T = sum_j y_j x dE/dy_j`.
    link_sums: Vec<(usize, Vector3<f64>, Vector3<f64>)>,
    poses: Vec<Isometry3<f64>>,
}

impl<'a> Closeness<'a> {
    /// The energy of the hand samples (link frames, indexed like `robot.links`) against the
    /// object mesh, with smoothing length `delta` (m, > 0) and normalising length `length`
    /// (m, > 0); `object_points` are the object samples the display value is given at.
    pub fn new(
        robot: &'a Robot,
        object: &'a ObjectShape,
        hand_samples: &'a [Option<SurfaceSamples>],
        object_points: &'a [Point3<f64>],
        delta: f64,
        length: f64,
    ) -> Closeness<'a> {
        assert!(delta > 0.0 && length > 0.0, "delta and L must be positive");
        Closeness {
            robot,
            object,
            hand_samples,
            object_points,
            smoothing: delta,
            length,
            count: hand_samples.iter().flatten().map(SurfaceSamples::len).sum(),
            time: Duration::ZERO,
        }
    }

    /// `E` and its link sums at the link poses.
    fn energy(&self, poses: &[Isometry3<f64>]) -> ClosenessState {
        let norm = 1.0 / (self.count.max(1) as f64 * self.length);
        let delta = self.smoothing;
        let mut energy = 0.0;
        let mut link_sums = Vec::new();
        for (link, samples) in self.hand_samples.iter().enumerate() {
            let Some(samples) = samples else { continue };
            let pose = &poses[link];
            // Per sample in parallel, summed in sample order: deterministic.
            let terms: Vec<(f64, Point3<f64>, Vector3<f64>)> = samples
                .points
                .par_iter()
                .map(|local| {
                    let y = pose * local;
                    let offset = y - self.object.project(&y).point;
                    let root = (offset.norm_squared() + delta * delta).sqrt();
                    (root - delta, y, offset * (norm / root))
                })
                .collect();
            let (mut force, mut torque) = (Vector3::zeros(), Vector3::zeros());
            for (value, y, gradient) in &terms {
                energy += value * norm;
                force += gradient;
                torque += y.coords.cross(gradient);
            }
            link_sums.push((link, force, torque));
        }
        ClosenessState {
            energy,
            link_sums,
            poses: poses.to_vec(),
        }
    }
}

impl Objective for Closeness<'_> {
    type State = ClosenessState;

    fn evaluate(&mut self, poses: &[Isometry3<f64>]) -> (Vec<f64>, ClosenessState) {
        let clock = Instant::now();
        let state = self.energy(poses);
        self.time += clock.elapsed();
        (vec![-state.energy], state)
    }

    /// `dG_1/dtheta_k = -sum_links (F . v_k + T . w_k)`.
    fn jacobian(&self, state: &ClosenessState, jacobians: &[LinkJacobian]) -> DMatrix<f64> {
        let n = jacobians.first().map_or(0, |j| j.linear.ncols());
        let mut row = DMatrix::zeros(1, n);
        for (link, force, torque) in &state.link_sums {
            let jac = &jacobians[*link];
            for k in 0..n {
                row[(0, k)] -=
                    force.dot(&jac.linear.column(k)) + torque.dot(&jac.angular.column(k));
            }
        }
        row
    }

    /// `G_1` is in its own units.
    fn scale(&self) -> f64 {
        1.0
    }

    /// The energy has no kernel.
    fn set_alpha(&mut self, _alpha: f64) {}

    /// [`contact_proximity`] of the object samples at `delta`: 1 where a link touches.
    fn contact_strength(&self, state: &ClosenessState) -> Vec<f64> {
        contact_proximity(self.robot, &state.poses, self.object_points, self.smoothing)
    }

    fn structure(&self, _state: &ClosenessState) -> Structure {
        Structure::default()
    }

    fn method(&self) -> String {
        "closeness".into()
    }

    /// Time spent in the distance sums.
    fn kernel_time(&self) -> Duration {
        self.time
    }
}

/// The closeness baseline as a planner: IPCC's SQP, search, closing and selection with the
/// [`Closeness`] energy in place of Q_inf; Q_inf is measured at its start and result
/// ([`pipeline::measure_q_inf`]) so the methods compare.
pub struct ClosenessSqp;

impl Driver for ClosenessSqp {
    fn plan(
        &self,
        setup: &Setup,
        judge: Judge,
        control: &Control,
        observer: &mut dyn Observer,
    ) -> Result<Outcome, PlanError> {
        let objective = || {
            Closeness::new(
                &setup.robot,
                &setup.object_shape,
                &setup.hand_samples,
                &setup.object_samples.points,
                setup.scene.sampling.radius,
                setup.scene.wrench.torque_length,
            )
        };
        let mut outcome = pipeline::plan_sqp(setup, objective, judge, control, observer)?;
        pipeline::measure_q_inf(setup, &mut outcome);
        Ok(outcome)
    }
}
