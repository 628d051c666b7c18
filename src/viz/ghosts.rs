//! The grasps a run judged on its way ([`JudgedGrasp`]: every alpha stage's closed grasp, every
//! approach's grasp, every state the refinement accepted), as ghost hands for the viewer:
//! plain data, no rerun types (those are in [`super::logger`]).

use nalgebra::Isometry3;

use crate::model::kinematics::link_poses;
use crate::model::robot::Robot;
use crate::plan::iterate::{GraspKind, JudgedGrasp};

/// A ghost hand: where it is logged, when, and what it says.
#[derive(Clone, Debug)]
pub struct Ghost {
    /// `stages/<k>`, `approaches/<k>` or `refinement/<k>` (k from 0, in the run's order).
    pub path: String,
    /// The timeline position (`iteration`) at which it was judged.
    pub iteration: usize,
    /// What it is and its verdict: `stage 3, alpha 2.5e-4 m^2 (auto:grid): holds in 6 of 6
    /// directions, Q1 0.031, kept`.
    pub label: String,
    /// The one kept at its level (the stage selection's, the search's, the refinement's).
    pub kept: bool,
    /// It holds in all six gravity directions.
    pub holds: bool,
    /// World pose of every link.
    pub link_poses: Vec<Isometry3<f64>>,
    /// The ghost this one takes the place of from its time on: each refinement state replaces
    /// the one before (it replaced it as the best), so the timeline shows one at a time.
    pub replaces: Option<String>,
}

/// The ghosts of `judged`, posed by `robot`'s kinematics.
pub fn ghosts(robot: &Robot, judged: &[JudgedGrasp]) -> Vec<Ghost> {
    let mut refined = 0;
    judged
        .iter()
        .map(|grasp| {
            let (path, what, replaces) = match &grasp.kind {
                GraspKind::Stage {
                    index,
                    alpha,
                    kernel,
                } => (
                    format!("stages/{index}"),
                    format!("stage {}, alpha {alpha:.2e} m^2 ({kernel})", index + 1),
                    None,
                ),
                GraspKind::Approach { index, label } => (
                    format!("approaches/{index}"),
                    format!("approach {} ({label})", index + 1),
                    None,
                ),
                GraspKind::Refined { state } => {
                    refined += 1;
                    (
                        format!("refinement/{}", refined - 1),
                        format!("refinement state {state}"),
                        (refined > 1).then(|| format!("refinement/{}", refined - 2)),
                    )
                }
            };
            let j = &grasp.judgement;
            Ghost {
                path,
                iteration: grasp.reported,
                label: format!(
                    "{what}: holds in {} of 6 directions, Q1 {:.3}{}",
                    j.directions_held,
                    j.q1,
                    if grasp.kept { ", kept" } else { "" }
                ),
                kept: grasp.kept,
                holds: j.holds(),
                link_poses: link_poses(robot, &grasp.configuration),
                replaces,
            }
        })
        .collect()
}
