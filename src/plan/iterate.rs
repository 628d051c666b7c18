//! What the planner reports after every accepted step ([`Iterate`]), to its observers: the
//! viewer, the progress line, the benchmarks.

use std::sync::Arc;
use std::time::Duration;

use nalgebra::{Isometry3, Point3, Vector3};

use crate::ipcc::barrier::LinkPair;
use crate::ipcc::kernel::Cell;
use crate::judge::Judgement;
use crate::model::kinematics::Configuration;

/// A contact force at an object sample, for display.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactForce {
    /// The object sample, m.
    pub point: Point3<f64>,
    /// The optimal cone force of the binding direction (Eq. 5, unit normal force) times the
    /// normalised contact strength.
    pub force: Vector3<f64>,
}

/// One accepted SQP iterate, as reported to observers (the viewer, the progress line).
#[derive(Clone, Debug)]
pub struct Iterate {
    pub iteration: usize,
    /// Kernel width of this iterate's stage, m^2.
    pub alpha: f64,
    pub configuration: Configuration,
    /// World pose of every link.
    pub link_poses: Vec<Isometry3<f64>>,
    /// `Q_inf = min_d G_d` in the paper's units, and the binding direction `d` (`NaN` for the
    /// annealing, which does not compute it per state: `baselines::anneal`).
    pub q_inf: f64,
    pub binding_direction: usize,
    pub merit: f64,
    /// Step length factor accepted by the line search.
    pub step: f64,
    pub rho: f64,
    pub barrier_object: f64,
    pub barrier_self: f64,
    /// The smallest object-barrier distance (object sample or hull vertex to the other side),
    /// m, when some is within the barrier's reach `d0`; `None` when everything is farther.
    pub closest_within_reach: Option<f64>,
    /// Normalised contact strength `c(x) / (pi alpha)` of every object sample (1 for a flat
    /// hand surface touching it).
    pub contact_strength: Vec<f64>,
    /// The contact forces of the binding direction at the samples in contact.
    pub contact_forces: Vec<ContactForce>,
    /// The separating planes between link pairs.
    pub planes: Vec<LinkPair>,
    /// The kernel evaluator's cells in this iteration.
    pub kernel_cells: Arc<Vec<Cell>>,
    /// Changes whenever `kernel_cells` do.
    pub kernel_generation: u64,
    /// Time spent in kernel sums since the plan from this approach started (zero for a
    /// planner without them).
    pub kernel_time: Duration,
    /// Notable events of this iteration (line-search trouble, stage changes), for the log.
    pub notes: Vec<String>,
}

impl Iterate {
    /// One line: iteration, Q_inf, merit, step, alpha and the closest approach.
    pub fn summary(&self) -> String {
        let closest = match self.closest_within_reach {
            Some(d) => format!("closest {:.3} mm", d * 1e3),
            None => "nothing within the barrier's reach".to_string(),
        };
        let q_inf = if self.q_inf.is_nan() {
            "not computed".to_string()
        } else {
            format!("{:.4e}", self.q_inf)
        };
        format!(
            "iteration {:>5}: Q_inf {q_inf}, merit {:+.6e}, step {:.3}, alpha {:.2e} m^2, {closest}",
            self.iteration, self.merit, self.step, self.alpha
        )
    }
}

/// A grasp the run closed and judged on its way, for display beside the iterates: each alpha
/// stage's end, each approach's grasp, each state the refinement accepted.
#[derive(Clone, Debug, PartialEq)]
pub struct JudgedGrasp {
    pub kind: GraspKind,
    /// Whether it is the one the run kept at its level (the stage selection's choice, the
    /// search's approach, the refinement's last accepted state).
    pub kept: bool,
    /// The viewer's timeline (`Iterate::iteration`) when it was judged.
    pub reported: usize,
    pub configuration: Configuration,
    pub judgement: Judgement,
}

/// Where in the run a [`JudgedGrasp`] comes from.
#[derive(Clone, Debug, PartialEq)]
pub enum GraspKind {
    /// The end of alpha stage `index` (from 0) of the kept approach, at kernel width `alpha`
    /// (m^2), whose sums the evaluator `kernel` computed.
    Stage {
        index: usize,
        alpha: f64,
        kernel: String,
    },
    /// The grasp kept from approach `index` of the search (its `label`).
    Approach { index: usize, label: String },
    /// A state of the refinement that replaced the best before it (`state` from 1).
    Refined { state: usize },
}
