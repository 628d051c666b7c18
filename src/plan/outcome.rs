//! What a plan produced: how it ended ([`Status`]), its grasp and everything the result file
//! reports of it ([`Outcome`]), and where its time went ([`Phases`]).

use std::time::Duration;

use crate::model::kinematics::Configuration;
use crate::plan::approach::Attempt;
use crate::plan::closing::DofClosing;
use crate::plan::refine::Refinement;
use crate::plan::selection::Candidate;

/// How a plan ended.
#[derive(Clone, Debug, PartialEq)]
pub enum Status {
    /// The step or the merit decrease vanished at the last alpha of the continuation.
    Converged,
    MaxIterations,
    /// Ended before the last alpha, as the judged stage ends decided
    /// ([`crate::plan::selection::continuation_done`]).
    Judged,
    /// Stopped by the caller (Ctrl-C) at the end of an iteration.
    Interrupted,
    /// The QP subproblem could not be solved, or the problem lost feasibility; the message
    /// says why.
    Failed(String),
}

impl Status {
    pub fn name(&self) -> &'static str {
        match self {
            Status::Converged => "converged",
            Status::MaxIterations => "max_iterations",
            Status::Judged => "judged",
            Status::Interrupted => "interrupted",
            Status::Failed(_) => "failed",
        }
    }

    /// The plan ran to its end (converged, at its iteration limit, or as its judged stage ends
    /// decided), neither interrupted nor failed.
    pub fn is_finished(&self) -> bool {
        matches!(
            self,
            Status::Converged | Status::MaxIterations | Status::Judged
        )
    }
}

/// The outcome of a plan.
#[derive(Clone, Debug)]
pub struct Outcome {
    pub status: Status,
    pub iterations: usize,
    pub initial: Configuration,
    pub configuration: Configuration,
    /// `Q_inf` at the start and at the end, both with the first alpha, paper units.
    pub q_inf_initial: f64,
    pub q_inf_final: f64,
    /// `Q_inf` at the end with the last alpha of the continuation.
    pub q_inf_final_alpha: f64,
    pub alpha_final: f64,
    /// The kernel evaluator that was used.
    pub kernel_method: String,
    /// Every alpha stage of the continuation with the kernel evaluator it used (`auto`
    /// picks per stage), in order.
    pub kernel_stages: Vec<KernelStage>,
    /// What the closing stage did to each joint variable (empty when it did not run), and in
    /// how many rounds.
    pub closing: Vec<DofClosing>,
    pub closing_rounds: usize,
    /// Every stage end, closed and judged, when the plan had a judge ([`crate::plan::selection`]),
    /// and the one kept (the `configuration` above).
    pub candidates: Vec<Candidate>,
    pub chosen: Option<usize>,
    /// Every approach of a multi-start search ([`crate::plan::approach`]) and the one whose grasp is
    /// reported; empty for a single start.
    pub approaches: Vec<Attempt>,
    pub chosen_approach: Option<usize>,
    /// The candidate approaches scouted after the scene's pose ([`crate::plan::scout`]).
    pub scouted: usize,
    /// What the refinement stage did ([`crate::plan::refine`]); `None` when it did not run.
    pub refinement: Option<Refinement>,
    pub total_time: Duration,
    pub kernel_time: Duration,
    /// How `total_time` divides (an SQP planner's; zero for the annealing).
    pub phases: Phases,
}

/// One alpha stage and the kernel evaluator that computed it.
#[derive(Clone, Debug, PartialEq)]
pub struct KernelStage {
    /// Kernel width, m^2.
    pub alpha: f64,
    /// [`crate::ipcc::kernel::KernelEvaluator::name`] (`auto:grid`, `brute`, ...).
    pub method: String,
}

/// Where a plan's wall time went (`grasp-viz bench grasp` splits a grasp's time by it).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Phases {
    /// The SQP's steps (Algorithm 2), the kernel sums in them, and its restarts between stages.
    pub sqp: Duration,
    /// What closing and judging the stage ends added: they run beside the SQP, so this is the
    /// time the SQP waited for them (its thread's, not theirs).
    pub stage_ends: Duration,
    /// Closing the fingers at the end of the run.
    pub closing: Duration,
    /// Judging the final grasp and keeping the best stage end.
    pub selection: Duration,
    /// Making the search's approaches ([`crate::plan::approach`]).
    pub search: Duration,
    /// The collision figures and the evaluation of the kept grasp, when it was not judged
    /// before ([`crate::plan::pipeline::plan`]).
    pub evaluation: Duration,
}

impl Phases {
    /// The sum, phase by phase.
    pub fn add(&mut self, other: &Phases) {
        self.sqp += other.sqp;
        self.stage_ends += other.stage_ends;
        self.closing += other.closing;
        self.selection += other.selection;
        self.search += other.search;
        self.evaluation += other.evaluation;
    }
}
