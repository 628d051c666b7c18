//! The NLP of Eq. 9 at a configuration: an [`Objective`] (the functions `G_d` whose minimum is
//! maximised: the paper's [`QInf`], or a baseline's energy), the collision barriers
//! `L = L_o + L_r` (Eq. 7 and Sec. IV-A) and the exact-mesh check, assembled as a [`Problem`]
//! for the SQP driver.
//!
//! Every configuration the problem accepts is collision-free: a sample or a hull vertex touching
//! the object, two separated links meeting, or the exact object mesh crossing a link hull make
//! the configuration infeasible, and the line search never accepts an infeasible one.

mod q_inf;

use std::time::Duration;

use nalgebra::{DMatrix, Isometry3, Point3};

pub use q_inf::{QInf, QInfState};

use crate::ipcc::barrier::{
    hull_vertex_barrier, BarrierValue, LinkPair, NeighbourLists, ObjectBarrier, PlaneError,
    SelfCollision,
};
use crate::ipcc::kernel::Structure;
use crate::ipcc::sqp::{Point, Problem};
use crate::model::collision::{ObjectShape, Proximity, ProximityMemo};
use crate::model::kinematics::{link_jacobians, link_poses, Configuration, LinkJacobian};
use crate::model::robot::Robot;

/// The reach and weight of the collision barriers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BarrierSettings {
    /// Reach of the object barrier, m: zero beyond it (local support).
    pub object_d0: f64,
    /// Reach of the self-collision barrier (hull vertices to separating planes), m.
    pub self_d0: f64,
    /// Weight of both barriers against the objective.
    pub weight: f64,
}

/// The functions `G_d` of Eq. 9 at link poses, in the units the SQP works in.
pub trait Objective {
    /// What the objective keeps about a configuration for its Jacobian.
    type State;

    /// `G_d` at the link poses (indexed like `Robot::links`).
    fn evaluate(&mut self, poses: &[Isometry3<f64>]) -> (Vec<f64>, Self::State);

    /// `dG_d / dtheta` from the state of [`evaluate`](Self::evaluate) and the link Jacobians.
    fn jacobian(&self, state: &Self::State, jacobians: &[LinkJacobian]) -> DMatrix<f64>;

    /// The factor from the SQP's units back to the objective's own (the paper's for Q_inf).
    fn scale(&self) -> f64;

    /// Prepares for the kernel width `alpha` (m^2) of a continuation stage; an objective
    /// without a kernel ignores it.
    fn set_alpha(&mut self, alpha: f64);

    /// The normalised contact strength of every object sample (1: a flat hand surface
    /// touching it), for display.
    fn contact_strength(&self, state: &Self::State) -> Vec<f64>;

    /// The cells the kernel sums used at the configuration of `state` (empty without any),
    /// for display.
    fn structure(&self, state: &Self::State) -> Structure;

    /// How `G_d` is computed, for logs and the result file (e.g. the kernel evaluator).
    fn method(&self) -> String;

    /// Time spent in kernel sums so far.
    fn kernel_time(&self) -> Duration;
}

/// What the problem keeps about one configuration.
#[derive(Clone, Debug)]
pub struct State<S> {
    pub poses: Vec<Isometry3<f64>>,
    pub jacobians: Vec<LinkJacobian>,
    /// The object barrier, samples and hull vertices together, unweighted.
    pub object: BarrierValue,
    /// The self-collision barrier, unweighted.
    pub self_collision: BarrierValue,
    pub objective: S,
}

/// Why the problem cannot be set up at the initial configuration.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ProblemError {
    #[error("the initial pose is in self-collision: {0}")]
    InitialSelfCollision(#[from] PlaneError),
}

/// The grasp problem: a hand, an object and an objective.
pub struct GraspProblem<'a, O: Objective> {
    robot: &'a Robot,
    object_shape: &'a ObjectShape,
    pub objective: O,
    object_barrier: ObjectBarrier,
    self_collision: SelfCollision,
    settings: BarrierSettings,
    joint_limits: Vec<(f64, f64)>,
    /// Per link, what the exact check remembers between configurations (where its search
    /// starts, the last clearance it measured).
    proximity_memos: Vec<ProximityMemo>,
    /// The object barrier's neighbour lists, carried between configurations.
    neighbour_lists: NeighbourLists,
}

impl<'a, O: Objective> GraspProblem<'a, O> {
    /// The problem for `robot` against the object `object_shape` (exact mesh) sampled by
    /// `barrier_points` (the object barrier's samples, planning frame); the separating planes
    /// are those of the link pairs `meeting` (the pairs that can meet within
    /// [`SelfCollision::reach`] of the self-collision `d0`) and start at the maximum-margin
    /// planes of the configuration `initial`.
    pub fn new(
        robot: &'a Robot,
        object_shape: &'a ObjectShape,
        barrier_points: &[Point3<f64>],
        meeting: &[(usize, usize)],
        objective: O,
        settings: BarrierSettings,
        initial: &Configuration,
    ) -> Result<Self, ProblemError> {
        let poses = link_poses(robot, initial);
        Ok(GraspProblem {
            robot,
            object_shape,
            objective,
            object_barrier: ObjectBarrier::new(robot, barrier_points, settings.object_d0, 1.0),
            self_collision: SelfCollision::between(robot, meeting, &poses, settings.self_d0, 1.0)?,
            settings,
            joint_limits: robot.dofs.iter().map(|d| (d.lower, d.upper)).collect(),
            proximity_memos: vec![ProximityMemo::default(); robot.links.len()],
            neighbour_lists: NeighbourLists::default(),
        })
    }

    /// The separating planes between link pairs.
    pub fn planes(&self) -> &[LinkPair] {
        &self.self_collision.pairs
    }

    /// Re-fits the separating planes to `cfg` (after a move made outside the SQP).
    pub fn refit_planes(&mut self, cfg: &Configuration) {
        let poses = link_poses(self.robot, cfg);
        self.self_collision.update_planes(self.robot, &poses);
    }

    /// The link pairs kept apart by separating planes.
    pub fn self_collision_pairs(&self) -> Vec<(usize, usize)> {
        self.self_collision
            .pairs
            .iter()
            .map(|p| (p.p, p.q))
            .collect()
    }

    pub fn robot(&self) -> &'a Robot {
        self.robot
    }

    pub fn object_shape(&self) -> &'a ObjectShape {
        self.object_shape
    }

    /// The barrier weight of the settings.
    pub fn barrier_weight(&self) -> f64 {
        self.settings.weight
    }

    /// The barriers at the poses, or `None` when one is infinite or the exact mesh check finds
    /// a hull crossing the object.
    fn barriers(
        &mut self,
        poses: &[Isometry3<f64>],
        jacobians: &[LinkJacobian],
    ) -> Option<(BarrierValue, BarrierValue)> {
        let robot = self.robot;
        let samples = self
            .object_barrier
            .evaluate(poses, jacobians, &mut self.neighbour_lists);
        if samples.infeasible {
            return None;
        }
        // The exact check first: it tells which hulls are within the barrier's reach, and only
        // their vertices need projecting onto the mesh.
        let d0 = self.settings.object_d0;
        let shape = self.object_shape;
        let proximities: Vec<Option<Proximity>> = robot
            .links
            .iter()
            .zip(poses)
            .zip(&mut self.proximity_memos)
            .map(|((link, pose), memo)| {
                let hull = link.hull.as_ref()?;
                Some(shape.proximity(hull, pose, d0, memo))
            })
            .collect();
        if proximities.contains(&Some(Proximity::Crossing)) {
            return None;
        }

        let near: Vec<bool> = proximities
            .iter()
            .map(|p| *p == Some(Proximity::Within))
            .collect();
        let vertices =
            hull_vertex_barrier(self.object_shape, robot, poses, jacobians, &near, d0, 1.0);
        if vertices.infeasible {
            return None;
        }

        let self_collision = self.self_collision.evaluate(robot, poses, jacobians);
        if self_collision.infeasible {
            return None;
        }
        Some((samples.plus(&vertices), self_collision))
    }

    /// The SQP's view of a state: `G`, and the weighted barrier `w (L_o + L_r)`.
    fn point(&self, g: Vec<f64>, state: State<O::State>) -> Point<State<O::State>> {
        let (barrier, barrier_gradient, barrier_hessian) = self.weigh(&state);
        Point {
            g,
            barrier,
            barrier_gradient,
            barrier_hessian,
            state,
        }
    }

    /// `w (L_o + L_r)` with its gradient and Hessian.
    fn weigh(&self, state: &State<O::State>) -> (f64, Vec<f64>, DMatrix<f64>) {
        let w = self.settings.weight;
        let (object, own) = (&state.object, &state.self_collision);
        let gradient = object
            .gradient
            .iter()
            .zip(&own.gradient)
            .map(|(a, b)| w * (a + b))
            .collect();
        let hessian = (&object.hessian + &own.hessian) * w;
        (w * (object.value + own.value), gradient, hessian)
    }
}

impl<O: Objective> Problem for GraspProblem<'_, O> {
    type State = State<O::State>;

    fn evaluate(&mut self, cfg: &Configuration) -> Option<Point<Self::State>> {
        let (poses, jacobians) = link_jacobians(self.robot, cfg);
        let (object, self_collision) = self.barriers(&poses, &jacobians)?;
        let (g, objective) = self.objective.evaluate(&poses);
        let state = State {
            poses,
            jacobians,
            object,
            self_collision,
            objective,
        };
        Some(self.point(g, state))
    }

    fn g_jacobian(&mut self, point: &Point<Self::State>) -> DMatrix<f64> {
        self.objective
            .jacobian(&point.state.objective, &point.state.jacobians)
    }

    /// Algorithm 2, line 15: re-fit the separating planes, then refresh their barrier.
    fn accept(&mut self, point: &mut Point<Self::State>) {
        let s = &mut point.state;
        self.self_collision.update_planes(self.robot, &s.poses);
        s.self_collision = self
            .self_collision
            .evaluate(self.robot, &s.poses, &s.jacobians);
        (point.barrier, point.barrier_gradient, point.barrier_hessian) = self.weigh(&point.state);
    }

    fn joint_limits(&self) -> &[(f64, f64)] {
        &self.joint_limits
    }
}
