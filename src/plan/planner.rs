//! The grasp planner: the SQP of Algorithm 2 ([`crate::ipcc::sqp`]) on the grasp problem
//! ([`crate::ipcc::problem`]) through the alpha continuation ([`crate::ipcc::continuation`]). One [`Iterate`]
//! is reported per accepted step; the run ends in an [`Outcome`].

use std::thread::{Scope, ScopedJoinHandle};
use std::time::Instant;

use nalgebra::{Point3, Vector3};

use crate::ipcc::continuation::{Continuation, Schedule};
use crate::ipcc::kernel::Structure;
use crate::ipcc::problem::{BarrierSettings, GraspProblem, Objective, State};
use crate::ipcc::sqp::{merit, min, Point, Progress, Sqp, SqpSettings, SqpState};
use crate::ipcc::wrench::{contact_forces, WrenchDirections};
use crate::judge::Judgement;
use crate::model::kinematics::Configuration;
use crate::plan::closing::{Closer, ClosingSettings, DofClosing};
use crate::plan::control::Control;
use crate::plan::iterate::{ContactForce, Iterate};
use crate::plan::observer::Observer;
use crate::plan::outcome::{KernelStage, Outcome, Phases, Status};
use crate::plan::selection::{self, Candidate, Judge};

/// Contact forces are reported at object samples whose normalised contact strength is at least
/// this; weaker ones carry a negligible share of the grasp.
const CONTACT_FORCE_MIN_STRENGTH: f64 = 0.05;

/// Everything the planner needs to know, in its own terms (the scene file is read by
/// [`crate::plan::setup`]).
#[derive(Clone, Debug, PartialEq)]
pub struct PlanParams {
    pub continuation: Schedule,
    pub barrier: BarrierSettings,
    pub sqp: SqpSettings,
    /// SQP iteration limit over all stages.
    pub max_iterations: usize,
    /// Coulomb friction coefficient and torque length (m) of the wrench model (Eq. 5), for the
    /// reported contact forces.
    pub friction: f64,
    pub torque_length: f64,
    /// The closing stage after the SQP ([`crate::plan::closing`]); `None` switches it off.
    pub closing: Option<ClosingSettings>,
    /// The stall test; `None` switches it off.
    pub stall: Option<Stall>,
    /// End the SQP before the last alpha once the judged stage ends say the rest of the
    /// continuation would not change the outcome ([`selection::continuation_done`]); only
    /// with a judge.
    pub stop_early: bool,
}

/// What the planner needs besides the problem: the data an iterate reports.
pub struct PlanInput<'a> {
    pub initial: &'a Configuration,
    pub directions: &'a WrenchDirections,
    /// The object samples and their outward normals (planning frame).
    pub object_points: &'a [Point3<f64>],
    pub object_normals: &'a [nalgebra::Unit<Vector3<f64>>],
    /// Ranks closed grasps; with one (and the closing stage on), the fingers are closed at the
    /// end of every alpha stage and the best grasp is kept ([`crate::plan::selection`]).
    pub judge: Option<Judge<'a>>,
    /// The best grasp of the search's earlier approaches, if any: a plan that has stopped
    /// improving below it ends early ([`selection::continuation_done`]).
    pub bar: Option<Judgement>,
}

/// The planner for an objective (the paper's is [`crate::ipcc::problem::QInf`]).
pub struct Planner<'a, O: Objective> {
    input: PlanInput<'a>,
    params: PlanParams,
    problem: GraspProblem<'a, O>,
    sqp: Sqp,
    continuation: Continuation,
}

/// What the run does after an iteration.
enum Next {
    Continue,
    AdvanceAlpha,
    Stop(Status),
}

/// The stall test of [`Planner::stalled`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stall {
    /// Accepted steps the merit's decrease is measured over.
    pub window: usize,
    /// Relative decrease below which the stage counts as stalled.
    pub tolerance: f64,
}

/// The counters of a run.
struct Run {
    status: Status,
    /// Accepted SQP iterations.
    iteration: usize,
    /// Iterates reported (SQP iterations, then closing rounds): the viewer's timeline.
    iteration_reported: usize,
    closing_rounds: usize,
    /// The merit after each accepted step of the current stage.
    stage_merits: Vec<f64>,
    /// Consecutive iterations without an accepted step.
    failures: usize,
    /// Notable events since the last reported iterate; they go out with the next one.
    notes: Vec<String>,
    kernel_stages: Vec<KernelStage>,
    /// The stage ends closed and judged so far.
    candidates: Vec<Candidate>,
    phases: Phases,
}

impl Run {
    /// Records a judged stage end, with a note for the log.
    fn record_stage_end(&mut self, candidate: Candidate) {
        let judgement = &candidate.judgement;
        self.notes.push(format!(
            "alpha {:.3e} m^2 ends; closed, it holds in {} of 6 directions on {} of {} fingers \
             (Q1 {:.3e})",
            candidate.alpha,
            judgement.directions_held,
            judgement.fingers_touching,
            judgement.fingers,
            judgement.q1
        ));
        self.candidates.push(candidate);
    }

    /// Records the stage that starts at `alpha` with the evaluator `method`, for the log and
    /// the result file.
    fn stage_started(&mut self, alpha: f64, method: String) {
        self.notes
            .push(format!("alpha {alpha:.3e} m^2: kernel sums by {method}"));
        self.kernel_stages.push(KernelStage { alpha, method });
    }
}

impl<'a, O: Objective> Planner<'a, O> {
    /// The planner over `problem`, whose objective is set to the schedule's first alpha.
    pub fn new(
        input: PlanInput<'a>,
        params: PlanParams,
        mut problem: GraspProblem<'a, O>,
    ) -> Planner<'a, O> {
        problem.objective.set_alpha(params.continuation.alpha);
        Planner {
            sqp: Sqp::new(params.sqp, input.initial.dimension()),
            continuation: Continuation::new(params.continuation),
            input,
            params,
            problem,
        }
    }

    /// Runs Algorithm 2 from the initial configuration. `control` ([`Control`]: stop, end
    /// the stage, the next alpha) is read at the end of every iteration; `observer` sees
    /// every accepted iterate.
    pub fn run(&mut self, control: &Control, observer: &mut dyn Observer) -> Outcome {
        let clock = Instant::now();
        let initial = self.input.initial.clone();
        let Some(mut state) = self.sqp.start(&mut self.problem, &initial) else {
            let failed = Status::Failed("the initial pose is not collision-free".into());
            return self.outcome(failed, 0, initial, clock, 0.0);
        };
        let q_inf_initial = min(&state.point.g).0 * self.problem.objective.scale();
        let mut run = Run {
            status: Status::MaxIterations,
            iteration: 0,
            iteration_reported: 0,
            closing_rounds: 0,
            stage_merits: Vec::new(),
            failures: 0,
            notes: Vec::new(),
            kernel_stages: Vec::new(),
            candidates: Vec::new(),
            phases: Phases::default(),
        };
        run.stage_started(self.continuation.alpha(), self.problem.objective.method());
        std::thread::scope(|scope| self.run_stages(&mut state, &mut run, control, observer, scope));
        let (cfg, closing) = match self.params.closing {
            Some(settings) if run.status.is_finished() => {
                run.notes.push("closing the fingers".into());
                let clock = Instant::now();
                let (cfg, closing) =
                    self.close_fingers(&state.cfg, state.rho, settings, &mut run, &mut *observer);
                run.phases.closing += clock.elapsed();
                let clock = Instant::now();
                let kept = self.keep_best(cfg, closing, &state, &mut run, observer);
                run.phases.selection += clock.elapsed();
                kept
            }
            _ => (state.cfg, Vec::new()),
        };
        let mut outcome = self.outcome(run.status, run.iteration, cfg, clock, q_inf_initial);
        outcome.closing_rounds = run.closing_rounds;
        outcome.closing = closing;
        outcome.kernel_stages = run.kernel_stages;
        outcome.chosen = selection::best(&run.candidates);
        outcome.candidates = run.candidates;
        outcome.phases = run.phases;
        outcome
    }

    /// The SQP through the continuation's stages until it stops (the status in `run`).
    /// Each stage end is closed and judged on a thread of `scope` while the SQP goes on (the
    /// judging reads a copy of the stage's configuration): at most one at a time, joined before
    /// the next starts and before this returns, so the result is the same as judging in line.
    fn run_stages<'scope>(
        &mut self,
        state: &mut SqpState<State<O::State>>,
        run: &mut Run,
        control: &Control,
        observer: &mut dyn Observer,
        scope: &'scope Scope<'scope, '_>,
    ) where
        'a: 'scope,
    {
        let mut next_stage = false;
        let mut judging: Option<Judging<'_>> = None;
        while run.iteration < self.params.max_iterations {
            let clock = Instant::now();
            if std::mem::take(&mut next_stage) && !self.next_stage(state, run, control) {
                break;
            }
            let step = self.sqp.iterate(&mut self.problem, state);
            run.phases.sqp += clock.elapsed();
            let next = match step {
                Err(e) => Next::Stop(Status::Failed(e.to_string())),
                Ok(Progress::Stalled { .. }) if control.stopped() => {
                    Next::Stop(Status::Interrupted)
                }
                Ok(Progress::Stalled { converged }) => {
                    run.failures += 1;
                    if converged || run.failures >= 2 {
                        self.stage_done(control)
                    } else {
                        run.notes.push("line search failed: Hessian reset".into());
                        self.sqp.reset_hessian(state);
                        Next::Continue
                    }
                }
                Ok(Progress::Accepted { step }) => {
                    self.accepted(state, step, run, observer);
                    if control.stopped() {
                        Next::Stop(Status::Interrupted)
                    } else if asked_to_end_stage(control, run) || self.stalled(run) {
                        self.stage_done(control)
                    } else if self.continuation.stage_exhausted() {
                        Next::AdvanceAlpha
                    } else {
                        Next::Continue
                    }
                }
            };
            match next {
                Next::Continue => {}
                Next::AdvanceAlpha => {
                    // The stage end before this one is judged by now (or soon): with it, the
                    // judged stage ends may say that the continuation is done, and the final
                    // closing then judges this stage's end.
                    if let Some(previous) = judging.take() {
                        let candidate = joined(previous, &mut run.phases);
                        run.record_stage_end(candidate);
                        let bar = self.input.bar.as_ref();
                        if self.params.stop_early
                            && selection::continuation_done(&run.candidates, bar)
                        {
                            run.notes.push(
                                "the judged stage ends have stopped improving: the SQP ends here"
                                    .into(),
                            );
                            run.status = Status::Judged;
                            break;
                        }
                    }
                    judging = self.judge_stage_end(state, run, scope);
                    next_stage = true;
                }
                Next::Stop(status) => {
                    run.status = status;
                    break;
                }
            }
        }
        if let Some(job) = judging {
            let candidate = joined(job, &mut run.phases);
            run.record_stage_end(candidate);
        }
    }

    /// The closing stage from `from`: the separating planes follow the fingers, and every
    /// round is reported as an iterate (merit weight `rho`) to an observer that sees them (an
    /// iterate is an evaluation of the problem: [`crate::plan::observer`]).
    fn close_fingers(
        &mut self,
        from: &Configuration,
        rho: f64,
        settings: ClosingSettings,
        run: &mut Run,
        observer: &mut dyn Observer,
    ) -> (Configuration, Vec<DofClosing>) {
        let pairs = self.problem.self_collision_pairs();
        let closer = Closer::new(
            self.problem.robot(),
            self.problem.object_shape(),
            &pairs,
            settings,
        );
        let shown = observer.sees_closing_rounds();
        let rounds_before = run.closing_rounds;
        let (closed, closing) = closer.close(from, &mut |cfg: &Configuration| {
            // Collision-free by the closer's exact check; the planes follow the fingers.
            self.problem.refit_planes(cfg);
            run.closing_rounds += 1;
            if shown {
                self.show_closed(cfg, rho, run, observer);
            }
        });
        // An observer not shown the rounds is shown where they ended (and the notes so far).
        if !shown && run.closing_rounds > rounds_before {
            self.show_closed(&closed, rho, run, observer);
        }
        (closed, closing)
    }

    /// Shows `observer` the closed configuration `cfg` as an iterate (merit weight `rho`): a
    /// closing round, where a closing ended, or the earlier stage's grasp that is kept.
    fn show_closed(
        &mut self,
        cfg: &Configuration,
        rho: f64,
        run: &mut Run,
        observer: &mut dyn Observer,
    ) {
        use crate::ipcc::sqp::Problem;
        if let Some(point) = self.problem.evaluate(cfg) {
            let q = min(&point.g).0;
            let it = self.iterate(cfg, &point, q, rho, 1.0, run);
            observer.observe(&it);
        }
    }

    /// With a judge and the closing stage on: starts closing the fingers from the stage's last
    /// configuration (silently; the SQP goes on from the unclosed one) and judging the grasp,
    /// on a thread of `scope`.
    ///
    /// A stage that took no step ends where the stage before it ended (the SQP stalled at once
    /// at the narrower kernel; on a thin rim five stages in a row can): that stage end's
    /// closing and judgement are its own, only the alpha and the place on the timeline differ.
    fn judge_stage_end<'scope>(
        &self,
        state: &SqpState<State<O::State>>,
        run: &Run,
        scope: &'scope Scope<'scope, '_>,
    ) -> Option<Judging<'scope>>
    where
        'a: 'scope,
    {
        let (Some(settings), Some(judge)) = (self.params.closing, self.input.judge) else {
            return None;
        };
        if run.iteration >= self.params.max_iterations {
            return None; // the run ends here: the final closing judges this configuration
        }
        let (from, alpha, iteration, reported) = (
            state.cfg.clone(),
            self.continuation.alpha(),
            run.iteration,
            run.iteration_reported,
        );
        // Only an accepted step moves the configuration, and each counts an iteration: a stage
        // end at the iteration of the one before it (recorded last) was closed from the same.
        if let Some(last) = run.candidates.last().filter(|c| c.iteration == iteration) {
            return Some(Judging::Done(Candidate {
                alpha,
                iteration,
                reported,
                ..last.clone()
            }));
        }
        let (robot, object) = (self.problem.robot(), self.problem.object_shape());
        let pairs = self.problem.self_collision_pairs();
        Some(Judging::Running(scope.spawn(move || {
            let closer = Closer::new(robot, object, &pairs, settings);
            let (configuration, closing) = closer.close(&from, &mut |_| {});
            Candidate {
                alpha,
                iteration,
                reported,
                judgement: judge(&configuration),
                configuration,
                closing,
            }
        })))
    }

    /// With a judge: records the final closed grasp and returns the best of all stage ends
    /// ([`selection::best`]); an earlier stage's grasp is reported as one more iterate.
    fn keep_best(
        &mut self,
        cfg: Configuration,
        closing: Vec<DofClosing>,
        state: &SqpState<State<O::State>>,
        run: &mut Run,
        observer: &mut dyn Observer,
    ) -> (Configuration, Vec<DofClosing>) {
        let Some(judge) = self.input.judge else {
            return (cfg, closing);
        };
        run.candidates.push(Candidate {
            alpha: self.continuation.alpha(),
            iteration: run.iteration,
            reported: run.iteration_reported,
            judgement: judge(&cfg),
            configuration: cfg,
            closing,
        });
        let last = run.candidates.len() - 1;
        let chosen = selection::best(&run.candidates).unwrap_or(last);
        let kept = run.candidates[chosen].clone();
        if chosen != last {
            let final_stage = &run.candidates[last].judgement;
            run.notes.push(format!(
                "keeping the grasp of the stage at alpha {:.3e} m^2: it holds in {} of 6 \
                 directions, {:.0} times its weight in the weakest, Q1 {:.3}; the last \
                 stage's in {}, {:.0} times, Q1 {:.3}",
                kept.alpha,
                kept.judgement.directions_held,
                kept.judgement.weakest_multiple,
                kept.judgement.q1,
                final_stage.directions_held,
                final_stage.weakest_multiple,
                final_stage.q1
            ));
            self.problem.refit_planes(&kept.configuration);
            self.show_closed(&kept.configuration, state.rho, run, observer);
        }
        (kept.configuration, kept.closing)
    }

    /// Counts and reports an accepted step.
    fn accepted(
        &mut self,
        state: &SqpState<State<O::State>>,
        step: f64,
        run: &mut Run,
        observer: &mut dyn Observer,
    ) {
        run.failures = 0;
        run.iteration += 1;
        self.continuation.count_iteration();
        let it = self.iterate(&state.cfg, &state.point, state.q, state.rho, step, run);
        run.stage_merits.push(it.merit);
        observer.observe(&it);
    }

    /// No more progress at this alpha: the next stage of the continuation (the schedule's, or
    /// the one `control` asks for), or done.
    fn stage_done(&self, control: &Control) -> Next {
        if self.continuation.is_last_stage() && control.next_alpha().is_none() {
            Next::Stop(Status::Converged)
        } else {
            Next::AdvanceAlpha
        }
    }

    /// Whether the merit has stopped decreasing: over the last `stall.window` accepted steps
    /// of this stage it fell by less than `stall.tolerance` of its size. A line search that
    /// keeps accepting full steps of negligible gain would otherwise crawl to the iteration
    /// limit.
    fn stalled(&self, run: &mut Run) -> bool {
        let Some(stall) = self.params.stall else {
            return false;
        };
        let merits = &run.stage_merits;
        let n = merits.len();
        if n <= stall.window {
            return false;
        }
        let (before, now) = (merits[n - 1 - stall.window], merits[n - 1]);
        let stalled = before - now <= stall.tolerance * now.abs().max(f64::MIN_POSITIVE);
        if stalled {
            run.notes.push(format!(
                "stalled: the merit fell by {:.2e} over the last {} iterations",
                before - now,
                stall.window
            ));
        }
        stalled
    }

    /// Moves the continuation to its next alpha and restarts the SQP there; `false` (with the
    /// run marked failed) when the configuration is no longer feasible, which would be a bug:
    /// feasibility does not depend on alpha.
    fn next_stage(
        &mut self,
        state: &mut SqpState<State<O::State>>,
        run: &mut Run,
        control: &Control,
    ) -> bool {
        // A stage that ended by itself met a request to end it.
        control.take_end_stage();
        let ((from, to), why) = match control.take_next_alpha() {
            Some(alpha) => (self.continuation.advance_to(alpha), ", as asked"),
            None => (self.continuation.advance(), ""),
        };
        run.notes
            .push(format!("alpha {from:.3e} -> {to:.3e} m^2{why}"));
        run.stage_merits.clear();
        self.problem.objective.set_alpha(to);
        run.stage_started(to, self.problem.objective.method());
        run.failures = 0;
        if self.sqp.restart(&mut self.problem, state) {
            return true;
        }
        run.status = Status::Failed(
            "an accepted configuration was not collision-free after an alpha change (a bug: \
             please report)"
                .into(),
        );
        false
    }

    /// The report of an accepted iterate.
    fn iterate(
        &self,
        cfg: &Configuration,
        point: &Point<State<O::State>>,
        q: f64,
        rho: f64,
        step: f64,
        run: &mut Run,
    ) -> Iterate {
        run.iteration_reported += 1;
        let (q_hat, binding) = min(&point.g);
        let objective = &self.problem.objective;
        let weight = self.problem.barrier_weight();
        let strength = objective.contact_strength(&point.state.objective);
        let forces = contact_forces(
            &self.input.directions.as_slice()[binding],
            self.input.object_points,
            self.input.object_normals,
            &strength,
            self.params.friction,
            self.params.torque_length,
            CONTACT_FORCE_MIN_STRENGTH,
        );
        // The cells of the accepted point's own evaluation, not of the last trial.
        let structure: Structure = objective.structure(&point.state.objective);
        let closest = point.state.object.min_distance;
        Iterate {
            iteration: run.iteration_reported,
            alpha: self.continuation.alpha(),
            configuration: cfg.clone(),
            link_poses: point.state.poses.clone(),
            q_inf: q_hat * objective.scale(),
            binding_direction: binding,
            merit: merit(point.barrier, q, &point.g, rho),
            step,
            rho,
            barrier_object: weight * point.state.object.value,
            barrier_self: weight * point.state.self_collision.value,
            closest_within_reach: closest.is_finite().then_some(closest),
            contact_strength: strength,
            contact_forces: forces
                .into_iter()
                .map(|(point, force)| ContactForce { point, force })
                .collect(),
            planes: self.problem.planes().to_vec(),
            kernel_cells: structure.cells,
            kernel_generation: structure.generation,
            kernel_time: objective.kernel_time(),
            notes: std::mem::take(&mut run.notes),
        }
    }

    /// Q_inf at `cfg` with kernel width `alpha`, paper units (0 if `cfg` is infeasible).
    fn q_inf_at(&mut self, cfg: &Configuration, alpha: f64) -> f64 {
        use crate::ipcc::sqp::Problem;
        self.problem.objective.set_alpha(alpha);
        self.problem
            .evaluate(cfg)
            .map_or(0.0, |p| min(&p.g).0 * self.problem.objective.scale())
    }

    fn outcome(
        &mut self,
        status: Status,
        iterations: usize,
        cfg: Configuration,
        clock: Instant,
        q_inf_initial: f64,
    ) -> Outcome {
        let alpha = self.continuation.alpha();
        let q_inf_final = self.q_inf_at(&cfg, self.params.continuation.alpha);
        let q_inf_final_alpha = self.q_inf_at(&cfg, alpha);
        Outcome {
            status,
            iterations,
            initial: self.input.initial.clone(),
            configuration: cfg,
            q_inf_initial,
            q_inf_final,
            q_inf_final_alpha,
            alpha_final: alpha,
            kernel_method: self.problem.objective.method(),
            kernel_stages: Vec::new(),
            closing: Vec::new(),
            closing_rounds: 0,
            candidates: Vec::new(),
            chosen: None,
            approaches: Vec::new(),
            chosen_approach: None,
            scouted: 0,
            refinement: None,
            total_time: clock.elapsed(),
            kernel_time: self.problem.objective.kernel_time(),
            phases: Phases::default(),
        }
    }
}

/// Whether `control` asks to end the stage now (taking the request), with a note for the log.
fn asked_to_end_stage(control: &Control, run: &mut Run) -> bool {
    let asked = control.take_end_stage();
    if asked {
        run.notes.push("the stage ends here, as asked".into());
    }
    asked
}

/// A stage end being judged on a thread of its own, or judged already.
enum Judging<'scope> {
    Running(ScopedJoinHandle<'scope, Candidate>),
    Done(Candidate),
}

/// The judged stage end, the wait for its thread counted in `phases`; a panic there is the
/// planner's own.
fn joined(job: Judging<'_>, phases: &mut Phases) -> Candidate {
    let job = match job {
        Judging::Running(job) => job,
        Judging::Done(candidate) => return candidate,
    };
    let clock = Instant::now();
    let candidate = job
        .join()
        .unwrap_or_else(|panic| std::panic::resume_unwind(panic));
    phases.stage_ends += clock.elapsed();
    candidate
}
