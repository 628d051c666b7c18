//! The result file of a plan (JSON), written whole: to a temporary file beside the target,
//! then renamed, so an interrupted run never leaves a truncated result.

use std::collections::BTreeMap;

use serde::Serialize;

use crate::ipcc::kernel::plane_integral;
use crate::judge::{Evaluation, EvaluationError, GraspMetrics};
use crate::judge::{Judgement, BELOW_THE_FLOOR};
use crate::model::robot::{AllowReason, Robot};
use crate::model::scene::Scene;
use crate::plan::closing::Stop;
use crate::plan::iterate::{GraspKind, JudgedGrasp};
use crate::plan::outcome::Outcome;
use crate::plan::refine::Refinement;
use crate::plan::setup::Setup;

#[derive(Serialize)]
pub struct PlanReport {
    pub scene: SceneFile,
    /// The planner (`ipcc`, `closeness` or `anneal`; the scene's `method`).
    pub method: String,
    pub status: String,
    /// Why the plan failed, when it did.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub failure: Option<String>,
    pub iterations: usize,
    pub q_inf: QInf,
    pub collision: Collision,
    pub contact: Contact,
    pub base: Base,
    /// Every joint by name (mimic joints included), rad or m.
    pub joints: BTreeMap<String, f64>,
    pub samples: Samples,
    pub timing: Timing,
    pub parameters: Parameters,
    pub kernel: Kernel,
    pub robot: RobotFile,
    pub object: ObjectFile,
    /// What the closing stage did ([`crate::plan::closing`]); absent when it did not run.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub closing: Option<Closing>,
    /// The stage ends the grasp was chosen from ([`crate::plan::selection`]); absent without.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub selection: Option<Selection>,
    /// The approaches planned from ([`crate::plan::approach`]); absent for a single start.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub search: Option<Search>,
    /// What the refinement stage did ([`crate::plan::refine`]); absent when it did not run.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub refinement: Option<Refinement>,
    /// Does the grasp hold? The evaluation independent of the optimiser ([`crate::judge`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub evaluation: Option<Evaluation>,
    /// Why the grasp could not be evaluated, when it could not.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub evaluation_error: Option<String>,
    /// Every grasp the run judged on its way, with its configuration, for the viewer (the file
    /// lists their judgements under `selection`, `search` and `refinement`).
    #[serde(skip)]
    pub judged: Vec<JudgedGrasp>,
}

/// The stage ends of the kept approach, the approaches, and the refinement's accepted states.
fn judged_grasps(outcome: &Outcome) -> Vec<JudgedGrasp> {
    let stages = outcome.candidates.iter().enumerate().map(|(k, c)| {
        let kernel = outcome
            .kernel_stages
            .iter()
            .find(|stage| stage.alpha == c.alpha)
            .map_or_else(String::new, |stage| stage.method.clone());
        JudgedGrasp {
            kind: GraspKind::Stage {
                index: k,
                alpha: c.alpha,
                kernel,
            },
            kept: outcome.chosen == Some(k),
            reported: c.reported,
            configuration: c.configuration.clone(),
            judgement: c.judgement,
        }
    });
    let approaches = outcome
        .approaches
        .iter()
        .enumerate()
        .map(|(k, a)| JudgedGrasp {
            kind: GraspKind::Approach {
                index: k,
                label: if a.kept_scout {
                    format!("{}; its scout's closed grasp", a.label)
                } else {
                    a.label.clone()
                },
            },
            kept: outcome.chosen_approach == Some(k),
            reported: a.reported,
            configuration: a.grasp.clone(),
            judgement: a.judgement,
        });
    let refined = outcome
        .refinement
        .iter()
        .flat_map(|r| r.accepted.iter().cloned());
    stages.chain(approaches).chain(refined).collect()
}

/// Q_inf = min_d G_d (Eq. 1, 6), in the paper's units.
#[derive(Serialize)]
pub struct QInf {
    /// At the initial pose, with the scene's alpha.
    pub initial: f64,
    /// At the final pose, with the scene's alpha (comparable with `initial`).
    #[serde(rename = "final")]
    pub final_: f64,
    /// At the final pose, with the last alpha of the continuation.
    pub final_at_alpha_final: f64,
    pub alpha_final_m2: f64,
    /// `initial / (pi alpha)` and `final_at_alpha_final / (pi alpha_final)`: Q_inf in units that
    /// compare across alpha (the kernel integral of a plane grows as `pi alpha`).
    pub initial_over_pi_alpha: f64,
    pub final_over_pi_alpha: f64,
}

/// The grasp kept among the closed stage ends.
#[derive(Serialize)]
pub struct Selection {
    /// Index into `candidates` of the grasp reported.
    pub chosen: usize,
    pub candidates: Vec<SelectionCandidate>,
}

#[derive(Serialize)]
pub struct SelectionCandidate {
    pub alpha_m2: f64,
    /// Accepted SQP iterations at the end of the stage.
    pub iteration: usize,
    /// How the closed grasp was judged.
    #[serde(flatten)]
    pub judgement: Judged,
}

/// A grasp's judgement ([`Judgement`]) as the result file lists it.
#[derive(Serialize)]
pub struct Judged {
    /// Gravity directions (of 6) the grasp holds against.
    pub directions_held: usize,
    /// The contacts hold the object without friction.
    pub form_closure: bool,
    /// Fingers touching the object ([`crate::model::robot::Fingers`]).
    pub fingers_touching: usize,
    /// The weight multiple carried in the weakest direction.
    pub weakest_multiple: f64,
    pub q1: f64,
}

impl From<&Judgement> for Judged {
    fn from(j: &Judgement) -> Judged {
        Judged {
            directions_held: j.directions_held,
            form_closure: j.form_closure,
            fingers_touching: j.fingers_touching,
            weakest_multiple: j.weakest_multiple,
            q1: j.q1,
        }
    }
}

impl Selection {
    fn of(outcome: &Outcome) -> Option<Selection> {
        let candidates = outcome
            .candidates
            .iter()
            .map(|c| SelectionCandidate {
                alpha_m2: c.alpha,
                iteration: c.iteration,
                judgement: Judged::from(&c.judgement),
            })
            .collect();
        Some(Selection {
            chosen: outcome.chosen?,
            candidates,
        })
    }
}

/// The multi-start search: every approach planned, and the one whose grasp is reported (its
/// initial pose is the one `q_inf.initial` is measured at).
#[derive(Serialize)]
pub struct Search {
    /// Index into `approaches` of the grasp reported.
    pub chosen: usize,
    /// Candidate approaches scouted after the scene's pose (the fingers closed at each pose,
    /// the grasp judged), of which the best were planned in order.
    pub scouted: usize,
    pub approaches: Vec<SearchApproach>,
}

#[derive(Serialize)]
pub struct SearchApproach {
    /// How this approach's pose was made (the scene's pose turned, the hand along the
    /// object's principal axes, or a pinch).
    pub approach: String,
    /// The initial base pose (planning frame, m), as `base` below.
    pub initial_base: Base,
    /// The initial joint values by URDF joint name (rad or m), as `joints` below: the scene's,
    /// or a pinch's pre-shaped hand ([`crate::plan::pinch`]).
    pub initial_joints: BTreeMap<String, f64>,
    pub iterations: usize,
    /// How the grasp kept from this approach was judged.
    #[serde(flatten)]
    pub judgement: Judged,
    /// How the grasp closed at its initial pose was judged before it was planned (absent for
    /// the scene's pose).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub scout: Option<Judged>,
    /// Where the grasp kept from this approach comes from: `"plan"`, or `"scout"` when the
    /// scout's grasp ranked above the plan's.
    pub kept: &'static str,
}

impl Search {
    fn of(robot: &Robot, outcome: &Outcome) -> Option<Search> {
        let approaches = outcome
            .approaches
            .iter()
            .map(|a| SearchApproach {
                approach: a.label.to_string(),
                initial_base: Base::of(&a.initial.base),
                initial_joints: joint_values(robot, &a.initial.q),
                iterations: a.iterations,
                judgement: Judged::from(&a.judgement),
                scout: a.scout.as_ref().map(Judged::from),
                kept: if a.kept_scout { "scout" } else { "plan" },
            })
            .collect();
        Some(Search {
            chosen: outcome.chosen_approach?,
            scouted: outcome.scouted,
            approaches,
        })
    }
}

/// The closing stage: rounds, and per joint variable how it closed.
#[derive(Serialize)]
pub struct Closing {
    pub rounds: usize,
    pub joints: Vec<ClosingJoint>,
}

#[derive(Serialize)]
pub struct ClosingJoint {
    pub joint: String,
    /// +1 or -1: the closing direction; 0: the joint does not close.
    pub direction: f64,
    /// How far it moved, rad or m.
    pub travel: f64,
    /// `not_closing`, `contact`, `self_contact` or `limit`.
    pub stop: String,
    /// The joint it waited for: a further flexion of a finger curls once its parallel
    /// neighbour toward the palm has stopped.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub after: Option<String>,
}

impl Closing {
    fn of(robot: &Robot, outcome: &Outcome) -> Option<Closing> {
        if outcome.closing.is_empty() {
            return None;
        }
        let joints = robot
            .dofs
            .iter()
            .zip(&outcome.closing)
            .map(|(dof, c)| ClosingJoint {
                joint: dof.name.clone(),
                direction: c.direction,
                travel: c.travel,
                stop: match c.stop {
                    Stop::NotClosing => "not_closing",
                    Stop::Contact => "contact",
                    Stop::SelfContact => "self_contact",
                    Stop::Limit => "limit",
                }
                .to_string(),
                after: c.after.map(|a| robot.dofs[a].name.clone()),
            })
            .collect();
        Some(Closing {
            rounds: outcome.closing_rounds,
            joints,
        })
    }
}

#[derive(Serialize)]
pub struct Collision {
    pub min_distance_m: f64,
    pub max_penetration_m: f64,
    pub self_collision: bool,
}

#[derive(Serialize)]
pub struct Contact {
    pub tolerance_m: f64,
    pub links: Vec<String>,
    pub min_gap_m: f64,
}

#[derive(Serialize)]
pub struct Base {
    pub translation_m: [f64; 3],
    pub rotation_xyzw: [f64; 4],
}

impl Base {
    fn of(pose: &nalgebra::Isometry3<f64>) -> Base {
        let (t, r) = (pose.translation.vector, pose.rotation.coords);
        Base {
            translation_m: [t.x, t.y, t.z],
            rotation_xyzw: [r.x, r.y, r.z, r.w],
        }
    }
}

#[derive(Serialize)]
pub struct Samples {
    pub object: usize,
    pub hand: usize,
}

#[derive(Serialize)]
pub struct Timing {
    /// The whole plan, the refinement included.
    pub total_s: f64,
    /// The refinement's part of `total_s` (0 without one).
    pub refinement_s: f64,
    /// The plan without the refinement over its iterations.
    pub mean_iteration_ms: f64,
    /// Share of the total spent in the kernel sums.
    pub kernel_share: f64,
    /// How the total divides, s (the rest is the observers, the approaches' set-up and
    /// bookkeeping).
    pub phases: PhaseSeconds,
}

/// [`crate::plan::outcome::Phases`] in seconds.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PhaseSeconds {
    pub search_s: f64,
    pub sqp_s: f64,
    pub stage_ends_s: f64,
    pub closing_s: f64,
    pub selection_s: f64,
    pub refinement_s: f64,
    pub evaluation_s: f64,
}

/// How the kernel sums were computed: the scene's request and, per alpha stage, the
/// evaluator that did it (`auto` picks per stage).
#[derive(Serialize)]
pub struct Kernel {
    /// `kernel.method` (after `--kernel`).
    pub method: String,
    /// `kernel.tolerance`, relative to the kernel's total mass.
    pub tolerance: f64,
    pub stages: Vec<KernelStage>,
}

#[derive(Serialize)]
pub struct KernelStage {
    pub alpha_m2: f64,
    /// The evaluator's name, e.g. `auto:grid`.
    pub method: String,
}

impl Kernel {
    fn of(scene: &Scene, outcome: &Outcome) -> Kernel {
        Kernel {
            method: scene.kernel.method.name().to_string(),
            tolerance: scene.kernel.tolerance,
            stages: outcome
                .kernel_stages
                .iter()
                .map(|s| KernelStage {
                    alpha_m2: s.alpha,
                    method: s.method.clone(),
                })
                .collect(),
        }
    }
}

#[derive(Serialize)]
pub struct Parameters {
    pub radius_m: f64,
    pub alpha_m2: f64,
    pub alpha_min_m2: f64,
    pub alpha_shrink: f64,
    pub alpha_stage_iterations: usize,
    pub friction: f64,
    pub directions: String,
    pub direction_count: usize,
    pub torque_length_m: f64,
    pub barrier_object_d0_m: f64,
    pub barrier_self_d0_m: f64,
    pub barrier_weight: f64,
    pub max_iterations: usize,
    pub seed: u64,
}

impl Timing {
    fn of(outcome: &Outcome) -> Timing {
        let total = outcome.total_time.as_secs_f64();
        let refining = outcome.refinement.as_ref().map_or(0.0, |r| r.seconds);
        let p = &outcome.phases;
        Timing {
            total_s: total,
            refinement_s: refining,
            mean_iteration_ms: if outcome.iterations > 0 {
                (total - refining) * 1e3 / outcome.iterations as f64
            } else {
                0.0
            },
            kernel_share: if total > 0.0 {
                outcome.kernel_time.as_secs_f64() / total
            } else {
                0.0
            },
            phases: PhaseSeconds {
                search_s: p.search.as_secs_f64(),
                sqp_s: p.sqp.as_secs_f64(),
                stage_ends_s: p.stage_ends.as_secs_f64(),
                closing_s: p.closing.as_secs_f64(),
                selection_s: p.selection.as_secs_f64(),
                refinement_s: refining,
                evaluation_s: p.evaluation.as_secs_f64(),
            },
        }
    }
}

impl Parameters {
    /// The effective values of the scene's parameters.
    fn of(scene: &Scene) -> Parameters {
        Parameters {
            radius_m: scene.sampling.radius,
            alpha_m2: scene.kernel.alpha,
            alpha_min_m2: scene.alpha_min(),
            alpha_shrink: scene.kernel.alpha_shrink,
            alpha_stage_iterations: scene.kernel.alpha_stage_iterations,
            friction: scene.wrench.friction,
            directions: format!("{:?}", scene.wrench.directions).to_lowercase(),
            direction_count: scene.wrench.count,
            torque_length_m: scene.wrench.torque_length,
            barrier_object_d0_m: scene.object_d0(),
            barrier_self_d0_m: scene.barrier.self_d0,
            barrier_weight: scene.barrier.weight,
            max_iterations: scene.solver.max_iterations,
            seed: scene.seed,
        }
    }
}

#[derive(Serialize)]
pub struct RobotFile {
    /// The URDF's robot name.
    pub name: String,
    pub urdf: String,
    /// Every pair of links with hulls allowed to touch, and why (`adjacent`, `default`,
    /// `always`, `srdf`, `scene`): the pairs the planner does not keep apart.
    pub allowed_collisions: Vec<AllowedCollision>,
}

/// A pair of links allowed to touch.
#[derive(Serialize)]
pub struct AllowedCollision {
    pub links: [String; 2],
    pub reason: AllowReason,
}

/// The scene the plan came from.
#[derive(Serialize)]
pub struct SceneFile {
    /// The file stem (`barrett_mug`).
    pub name: String,
    pub path: String,
}

/// What rebuilds the planning frame: `planning = scale * mesh-file coordinates + translation`.
#[derive(Serialize)]
pub struct ObjectFile {
    pub mesh: String,
    pub scale: f64,
    pub translation_m: [f64; 3],
}

impl PlanReport {
    pub fn new(
        setup: &Setup,
        outcome: &Outcome,
        metrics: &GraspMetrics,
        evaluation: Result<Evaluation, EvaluationError>,
    ) -> PlanReport {
        let scene = &setup.scene;
        let cfg = &outcome.configuration;
        PlanReport {
            scene: SceneFile {
                name: scene.name.clone(),
                path: scene.path.display().to_string(),
            },
            method: scene.method.name().to_string(),
            status: outcome.status.name().to_string(),
            failure: match &outcome.status {
                crate::plan::outcome::Status::Failed(why) => Some(why.clone()),
                _ => None,
            },
            iterations: outcome.iterations,
            q_inf: QInf {
                initial: outcome.q_inf_initial,
                final_: outcome.q_inf_final,
                final_at_alpha_final: outcome.q_inf_final_alpha,
                alpha_final_m2: outcome.alpha_final,
                initial_over_pi_alpha: outcome.q_inf_initial / plane_integral(scene.kernel.alpha),
                final_over_pi_alpha: outcome.q_inf_final_alpha
                    / plane_integral(outcome.alpha_final),
            },
            collision: Collision {
                min_distance_m: metrics.min_sample_distance,
                max_penetration_m: metrics.max_penetration,
                self_collision: metrics.self_collision,
            },
            contact: Contact {
                tolerance_m: scene.solver.contact_tolerance,
                links: metrics.contact_links.clone(),
                min_gap_m: metrics.min_gap,
            },
            base: Base::of(&cfg.base),
            joints: joint_values(&setup.robot, &cfg.q),
            samples: Samples {
                object: setup.object_samples.len(),
                hand: setup.hand_sample_count(),
            },
            timing: Timing::of(outcome),
            parameters: Parameters::of(scene),
            kernel: Kernel::of(scene, outcome),
            robot: RobotFile {
                name: setup.robot.name.clone(),
                urdf: setup.robot.urdf.display().to_string(),
                allowed_collisions: setup
                    .robot
                    .disabled_pairs()
                    .into_iter()
                    .map(|(a, b, reason)| AllowedCollision {
                        links: [a, b],
                        reason,
                    })
                    .collect(),
            },
            object: ObjectFile {
                mesh: scene.object.mesh.display().to_string(),
                scale: setup.object.scale,
                translation_m: [
                    setup.object.translation.x,
                    setup.object.translation.y,
                    setup.object.translation.z,
                ],
            },
            closing: Closing::of(&setup.robot, outcome),
            selection: Selection::of(outcome),
            search: Search::of(&setup.robot, outcome),
            refinement: outcome.refinement.clone(),
            evaluation_error: evaluation.as_ref().err().map(ToString::to_string),
            evaluation: evaluation.ok(),
            judged: judged_grasps(outcome),
        }
    }

    /// The status and main figures as a short markdown document (for the viewer).
    pub fn summary_markdown(&self, scene: &str) -> String {
        let mut text = format!(
            "{scene}: {} after {} iterations\n\n\
             - Q_inf: {:.4e} -> {:.4e} (scene alpha)\n\
             - links in contact: {}\n\
             - smallest gap to the mesh: {:.3} mm, largest penetration: {:.3} mm, self-collision: {}\n\
             - time: {:.1} s, {:.1} ms per iteration\n",
            self.status,
            self.iterations,
            self.q_inf.initial,
            self.q_inf.final_,
            if self.contact.links.is_empty() {
                "none".to_string()
            } else {
                self.contact.links.join(", ")
            },
            self.contact.min_gap_m * 1e3,
            self.collision.max_penetration_m * 1e3,
            self.collision.self_collision,
            self.timing.total_s,
            self.timing.mean_iteration_ms
        );
        match (&self.evaluation, &self.evaluation_error) {
            (Some(e), _) => text.push_str(&hold_verdict_markdown(e)),
            (None, Some(error)) => text.push_str(&format!("- evaluation failed: {error}\n")),
            (None, None) => {}
        }
        text
    }

    /// The report as pretty JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("the report has only serialisable fields")
    }
}

/// The evaluation's verdict as markdown lines: the directions held, the hold margins, Q1 and
/// force closure.
fn hold_verdict_markdown(e: &Evaluation) -> String {
    let verdict = e.verdict_margins();
    let margins: Vec<String> = verdict
        .iter()
        .map(|h| format!("{} {:.3}", h.gravity, h.weight_multiple))
        .collect();
    let moved = match &e.simulated {
        Some(s) => format!(
            "in the simulated squeeze (which moved it {:.1} mm) and load, moved {}",
            1e3 * s.squeeze_shift_m,
            s.loads
                .iter()
                .map(|l| match l.displacement_m {
                    Some(d) => format!("{} {:.2} mm", l.gravity, 1e3 * d),
                    None => format!("{} –", l.gravity),
                })
                .collect::<Vec<_>>()
                .join(", ")
        ),
        None => "squeezed by the servos".into(),
    };
    format!(
        "- **{}**: holds its weight in {} of {} gravity directions {moved}; \
         squeezed weight multiples: {}, \
         friction {}, mass {:.3} kg\n\
         - Q1 {:.4e}, force closure: {}, {} contacts on the exact mesh\n",
        match (e.holds, e.directions_held() == verdict.len()) {
            (true, _) => "holds".to_string(),
            (false, true) => format!("does not hold ({BELOW_THE_FLOOR})"),
            (false, false) => "does not hold".to_string(),
        },
        e.directions_held(),
        verdict.len(),
        margins.join(", "),
        e.friction,
        e.mass_kg,
        e.q1,
        e.force_closure,
        e.contacts.len()
    )
}

/// Every joint's value for the independent joint values `q`, by name.
pub fn joint_values(robot: &Robot, q: &[f64]) -> BTreeMap<String, f64> {
    robot
        .joints
        .iter()
        .filter(|j| j.kind != crate::model::robot::JointKind::Fixed)
        .map(|j| (j.name.clone(), j.value(q)))
        .collect()
}
