//! One plan from a prepared scene to its result: the planner ([`Driver`]: IPCC's [`Ipcc`], or a
//! baseline's), then the refinement, the collision figures and the evaluation of the kept
//! grasp, gathered in the result file's [`PlanReport`]. The command line, the viewer, the
//! batch and the benchmarks all go through it.

use std::sync::Mutex;
use std::time::{Duration, Instant};

use crate::ipcc::kernel;
use crate::ipcc::problem::{GraspProblem, Objective, ProblemError, QInf};
use crate::ipcc::sqp::min;
use crate::judge::screen::{evaluate_against, Screened};
use crate::judge::{evaluate_grasp, Evaluation, EvaluationError, EvaluationParams, Judgement};
use crate::model::kinematics::{link_poses, Configuration};
use crate::model::mesh::PrincipalAxes;
use crate::model::robot::posture::PostureError;
use crate::model::scene::MAX_APPROACHES;
use crate::plan::approach::{self, Approach, Attempt};
use crate::plan::closing::{Closer, ClosingSettings};
use crate::plan::control::Control;
use crate::plan::iterate::Iterate;
use crate::plan::observer::{Observer, Sink};
use crate::plan::outcome::{Outcome, Phases, Status};
use crate::plan::pinch;
use crate::plan::planner::{PlanInput, Planner};
use crate::plan::refine::refine;
use crate::plan::report::PlanReport;
use crate::plan::scout;
use crate::plan::selection::Judge;
use crate::plan::setup::Setup;

/// A planner: from a prepared scene to a planned grasp. `judge` ranks closed grasps (the
/// stage ends, the approaches' grasps); `observer` sees every accepted iterate; `control`'s
/// requests ([`Control`]) are met at the end of an iteration (a stop marks the outcome
/// interrupted).
pub trait Driver: Sync {
    fn plan(
        &self,
        setup: &Setup,
        judge: Judge,
        control: &Control,
        observer: &mut dyn Observer,
    ) -> Result<Outcome, PlanError>;
}

/// The paper's planner: the SQP on Q_inf through the continuation, closing and stage
/// selection, from each approach of the scene's search ([`plan_sqp`]).
pub struct Ipcc;

impl Driver for Ipcc {
    fn plan(
        &self,
        setup: &Setup,
        judge: Judge,
        control: &Control,
        observer: &mut dyn Observer,
    ) -> Result<Outcome, PlanError> {
        plan_sqp(setup, || q_inf_objective(setup), judge, control, observer)
    }
}

/// Why a plan could not be made.
#[derive(Debug, thiserror::Error)]
pub enum PlanError {
    #[error("scene {scene}: {source}; open the hand or change `robot.joints`")]
    Problem {
        scene: String,
        #[source]
        source: ProblemError,
    },
    /// The annealing's posture space (`eigengrasps.toml` beside the URDF) cannot be used.
    #[error(transparent)]
    Posture(#[from] PostureError),
}

/// [`plan`] on a thread of rayon's pool, for a plan that has the machine to itself (the default
/// command, `plan`, the viewer's planner, `bench plan`): its parallel sums then start on the
/// planner's own thread while the other workers steal parts, instead of waiting for sleeping
/// workers to wake. On the default plan 6.73 against 6.12 ms per iteration (means of twelve
/// alternating runs of one binary, 9 of the 12 pairs in its favour; the kernel sums 3.85
/// against 3.37 ms). The result is the same: no sum depends on the threads. Batch and sweep run
/// their plans on `--jobs` threads of their own, which the pool's workers would limit.
///
/// With a pool of one thread (`RAYON_NUM_THREADS=1`, or a machine or container with one CPU)
/// the plan runs on the calling thread instead: the planner judges its stage ends on a thread of
/// its own, whose sums wait for a worker of the pool, and the pool's only worker would be the
/// planner waiting for that thread.
pub fn plan_on_the_pool(
    setup: &Setup,
    driver: &dyn Driver,
    control: &Control,
    observer: &mut (dyn Observer + Send),
) -> Result<PlanReport, PlanError> {
    if rayon::current_num_threads() < 2 {
        return plan(setup, driver, control, observer);
    }
    rayon::join(|| plan(setup, driver, control, observer), || ()).0
}

/// Plans `setup` with `driver` and measures the result: the refinement about the planned grasp
/// ([`refine`]), the collision figures and the evaluation of the kept grasp. `observer` sees
/// every accepted iterate and `control` steers the run ([`Control`]).
pub fn plan(
    setup: &Setup,
    driver: &dyn Driver,
    control: &Control,
    observer: &mut dyn Observer,
) -> Result<PlanReport, PlanError> {
    let judged = Judged::default();
    // The refinement's iterates are numbered on from the plan's last one.
    let mut last_iteration = 0;
    let closing_rounds = observer.sees_closing_rounds();
    let mut planning = Sink::new(closing_rounds, |it: &Iterate| {
        last_iteration = it.iteration;
        observer.observe(it)
    });
    // A stage that ends where the last one did (closeness, whose energy does not depend on
    // alpha, ends most stages so) closes to the grasp judged before: its evaluation is reused.
    let judge = |cfg: &Configuration| judged.judgement(setup, cfg);
    let mut outcome = driver.plan(setup, &judge, control, &mut planning)?;
    if setup.scene.refine.states > 0 && outcome.status.is_finished() {
        let planned = judge(&outcome.configuration);
        let screen = |cfg: &Configuration, bar: &Configuration| judged.above(setup, cfg, bar);
        let mut refinement = refine(
            setup,
            &mut outcome,
            planned,
            &screen,
            control,
            &mut Sink::new(closing_rounds, |it: &Iterate| {
                let mut it = it.clone();
                it.iteration += last_iteration;
                observer.observe(&it)
            }),
        );
        if refinement.improved > 0 {
            measure_q_inf_final(setup, &mut outcome);
        }
        for state in &mut refinement.accepted {
            state.reported += last_iteration;
        }
        outcome.refinement = Some(refinement);
    }
    let clock = Instant::now();
    let tolerance = setup.scene.solver.contact_tolerance;
    let metrics = setup.grasp_metrics(&outcome.configuration, tolerance);
    let evaluation = match judged.take(&outcome.configuration) {
        Some(evaluation) => Ok(evaluation),
        None => evaluate_grasp(
            &setup.robot,
            &setup.object,
            &outcome.configuration,
            &EvaluationParams::from_scene(&setup.scene),
        ),
    };
    outcome.phases.evaluation = clock.elapsed();
    outcome.total_time += outcome.phases.evaluation;
    Ok(PlanReport::new(setup, &outcome, &metrics, evaluation))
}

/// The evaluations a plan's judge made ([`evaluate_grasp`], with the scene's parameters), kept
/// so that the kept grasp, which was judged already (as a stage end, or as an approach's final
/// grasp), is not evaluated a second time for the result (Q1's 6-D hull and the hold test's
/// conic programs: about 0.15 s on the default scene). Shared with the thread that
/// judges the stage ends.
#[derive(Default)]
struct Judged(Mutex<Vec<(Configuration, Evaluation)>>);

impl Judged {
    /// Evaluates the grasp at `cfg`, and keeps the evaluation.
    fn evaluate(&self, setup: &Setup, cfg: &Configuration) -> Result<Evaluation, EvaluationError> {
        let params = EvaluationParams::from_scene(&setup.scene);
        let evaluation = evaluate_grasp(&setup.robot, &setup.object, cfg, &params)?;
        self.lock().push((cfg.clone(), evaluation.clone()));
        Ok(evaluation)
    }

    /// The judgement of the grasp at `cfg`: from its evaluation when one was made, else
    /// evaluated (and kept); a grasp that cannot be evaluated holds nothing.
    fn judgement(&self, setup: &Setup, cfg: &Configuration) -> Judgement {
        let made = self.made(cfg, Evaluation::judgement);
        made.unwrap_or_else(|| {
            self.evaluate(setup, cfg)
                .as_ref()
                .map_or(Judgement::NOTHING, |e| e.judgement())
        })
    }

    /// The judgement of the grasp at `cfg` when it may rank above the grasp at `bar` (judged
    /// before), else `None`: [`evaluate_against`] spares what cannot change that answer. A
    /// grasp that cannot be evaluated holds nothing.
    fn above(&self, setup: &Setup, cfg: &Configuration, bar: &Configuration) -> Option<Judgement> {
        // A state often closes back onto a grasp judged before (its move blocked at once).
        if let Some(made) = self.made(cfg, Evaluation::judgement) {
            return Some(made);
        }
        let bar = self.made(bar, |e| (e.judgement(), e.q1_probes.clone()));
        let Some((bar, probes)) = bar else {
            return Some(self.judgement(setup, cfg));
        };
        let params = EvaluationParams::from_scene(&setup.scene);
        match evaluate_against(&setup.robot, &setup.object, cfg, &params, &bar, &probes) {
            Ok(Screened::Evaluated(evaluation)) => {
                let judgement = evaluation.judgement();
                self.lock().push((cfg.clone(), *evaluation));
                Some(judgement)
            }
            Ok(Screened::Below) => None,
            Err(_) => Some(Judgement::NOTHING),
        }
    }

    /// `read` of the evaluation made at exactly `cfg`, if one was.
    fn made<T>(&self, cfg: &Configuration, read: impl Fn(&Evaluation) -> T) -> Option<T> {
        self.lock()
            .iter()
            .find(|(c, _)| c == cfg)
            .map(|(_, e)| read(e))
    }

    /// The evaluation made at exactly `cfg`, if any.
    fn take(&self, cfg: &Configuration) -> Option<Evaluation> {
        let mut kept = self.lock();
        let at = kept.iter().position(|(c, _)| c == cfg)?;
        Some(kept.swap_remove(at).1)
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, Vec<(Configuration, Evaluation)>> {
        // A judging thread that panicked has left whole entries or none.
        self.0
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner())
    }
}

/// The paper's objective for `setup`, at the scene's initial alpha.
fn q_inf_objective(setup: &Setup) -> QInf<'_> {
    let kernel = &setup.scene.kernel;
    let evaluator = kernel::build(
        kernel.method,
        &setup.object_samples.points,
        setup.params.continuation.alpha,
        kernel.tolerance,
    );
    QInf::new(
        evaluator,
        &setup.hand_samples,
        &setup.support,
        setup.object_samples.area_per_sample(),
    )
}

/// The SQP through the continuation, then the closing stage, on the objective `objective`
/// makes; from the scene's pose, then from the search's other approaches
/// ([`crate::plan::approach`]) in the order their scouts rank them ([`scout::ranked`]), until a
/// grasp is enough ([`Judgement::is_enough`]: it holds in all six directions, envelops the
/// object, and is in form closure or has Q1 of at least [`crate::judge::ENOUGH_Q1`]), or from
/// every approach when the search is exhaustive, keeping the best judged. An interrupted
/// approach ends the search, and the result is marked interrupted.
pub fn plan_sqp<O: Objective>(
    setup: &Setup,
    objective: impl Fn() -> O,
    judge: Judge,
    control: &Control,
    observer: &mut dyn Observer,
) -> Result<Outcome, PlanError> {
    let count = setup.scene.search.approaches;
    if count <= 1 {
        return plan_from(
            setup,
            &setup.initial,
            objective(),
            judge,
            None,
            control,
            observer,
        );
    }
    // The scene's pose first; the other approaches are made and ranked only when its grasp is
    // not enough (`search`: the time that takes).
    let mut approaches = vec![Approach::scene(&setup.initial)];
    let mut search = Duration::ZERO;
    let mut scouted = 0;
    let mut attempts: Vec<Attempt> = Vec::new();
    let mut best: Option<(usize, Outcome)> = None;
    let mut interrupted = false;
    let mut reported = 0;
    let mut totals = SearchTotals::default();
    let mut k = 0;
    while k < approaches.len() {
        let approach = &approaches[k];
        let mut opening = best
            .as_ref()
            .map(|&(b, _)| opening_note(k, count, &approach.label, &attempts[b]));
        // The viewer's timeline runs on through the approaches.
        let offset = reported;
        let mut numbered = Sink::new(observer.sees_closing_rounds(), |it: &Iterate| {
            let mut it = it.clone();
            it.iteration += offset;
            if let Some(note) = opening.take() {
                it.notes.insert(0, note);
            }
            reported = it.iteration;
            observer.observe(&it);
        });
        let earlier = best.as_ref().map(|&(b, _)| attempts[b].judgement);
        let bar = bar(setup, earlier, approach);
        let mut outcome = plan_from(
            setup,
            &approach.initial,
            objective(),
            judge,
            bar,
            control,
            &mut numbered,
        )?;
        for candidate in &mut outcome.candidates {
            candidate.reported += offset;
        }
        let planned = match outcome.chosen {
            Some(c) => outcome.candidates[c].judgement,
            None => judge(&outcome.configuration),
        };
        let (judgement, kept_scout) = keep_the_better(&mut outcome, planned, approach);
        totals.add(&outcome);
        attempts.push(Attempt::of(
            approach, &outcome, judgement, kept_scout, reported,
        ));
        interrupted = outcome.status == Status::Interrupted;
        if best
            .as_ref()
            .is_none_or(|&(b, _)| judgement.better_than(&attempts[b].judgement))
        {
            best = Some((k, outcome));
        }
        if interrupted || (judgement.is_enough() && !setup.scene.search.exhaustive) {
            break;
        }
        if k == 0 {
            let clock = Instant::now();
            let ranking = scout::ranked(setup, judge, candidates(setup), count - 1);
            scouted = ranking.scouted;
            approaches.extend(ranking.best);
            search = clock.elapsed();
        }
        k += 1;
    }
    let (chosen, mut outcome) = best.expect("the scene's own pose is always the first approach");
    if interrupted {
        outcome.status = Status::Interrupted;
    }
    outcome.chosen_approach = Some(chosen);
    outcome.scouted = scouted;
    outcome.approaches = attempts;
    totals.set(&mut outcome, search);
    Ok(outcome)
}

/// The bar below which the plan from `approach` is given up once it stops improving
/// (`selection::continuation_done`): the best of the earlier approaches' grasps, `earlier`, and
/// its own scout's; none for the first approach or in an exhaustive search, which plans every
/// approach through.
fn bar(setup: &Setup, earlier: Option<Judgement>, approach: &Approach) -> Option<Judgement> {
    let earlier = earlier.filter(|_| !setup.scene.search.exhaustive)?;
    Some(match &approach.scout {
        Some(s) if s.judgement.better_than(&earlier) => s.judgement,
        _ => earlier,
    })
}

/// The judgement of the grasp `outcome` keeps from `approach`: its plan's, judged `planned`,
/// or its scout's when that ranks higher (then the outcome's grasp, closing and selection are
/// the scout's: no stage end is the one kept). The SQP is local, and from a start where the
/// closed hand already holds it can still end on a grasp that holds less: on the validation
/// split's `barrett_blob_01` three scouts held in form closure on all three fingers and the
/// plans from them did not.
fn keep_the_better(
    outcome: &mut Outcome,
    planned: Judgement,
    approach: &Approach,
) -> (Judgement, bool) {
    match &approach.scout {
        Some(scout) if scout.judgement.better_than(&planned) => {
            outcome.configuration = scout.grasp.clone();
            outcome.closing = scout.closing.clone();
            outcome.closing_rounds = scout.rounds;
            outcome.chosen = None;
            (scout.judgement, true)
        }
        _ => (planned, false),
    }
}

/// The search's candidates after the scene's pose: the scene's pose carried round the object,
/// the hand along the object's principal axes, then the pinches across them.
fn candidates(setup: &Setup) -> Vec<Approach> {
    let (robot, object, size) = (&setup.robot, &setup.object_shape, setup.scene.object.size);
    let mut candidates = approach::approaches(robot, object, size, &setup.initial, MAX_APPROACHES);
    candidates.remove(0);
    if let Some(axes) = PrincipalAxes::of(&setup.object_samples.points) {
        candidates.extend(approach::along_axes(
            robot,
            object,
            size,
            &axes,
            &setup.initial,
        ));
        let closer = Closer::new(
            robot,
            object,
            &setup.meeting_pairs,
            ClosingSettings::of(&setup.scene.closing),
        );
        candidates.extend(pinch::pinches(
            robot,
            object,
            size,
            &setup.object_samples.points,
            &axes,
            &setup.initial,
            |poses| closer.links_meet(poses),
        ));
    }
    candidates
}

/// What the search's approaches took together: the kept outcome reports the whole search.
#[derive(Default)]
struct SearchTotals {
    iterations: usize,
    total_time: Duration,
    kernel_time: Duration,
    phases: Phases,
}

impl SearchTotals {
    fn add(&mut self, outcome: &Outcome) {
        self.iterations += outcome.iterations;
        self.total_time += outcome.total_time;
        self.kernel_time += outcome.kernel_time;
        self.phases.add(&outcome.phases);
    }

    /// Sets the kept `outcome`'s counts to the whole search's, `search` (the approaches' own
    /// construction) included.
    fn set(self, outcome: &mut Outcome, search: Duration) {
        outcome.iterations = self.iterations;
        outcome.total_time = self.total_time + search;
        outcome.kernel_time = self.kernel_time;
        outcome.phases = self.phases;
        outcome.phases.search = search;
    }
}

/// The log's note as approach `k` (from 0) of `count` starts: the best grasp so far.
fn opening_note(k: usize, count: usize, label: &str, best: &Attempt) -> String {
    let j = &best.judgement;
    format!(
        "approach {} of {count} ({label}): the best grasp so far holds in {} of 6 directions on \
         {} of {} fingers, {}",
        k + 1,
        j.directions_held,
        j.fingers_touching,
        j.fingers,
        if j.form_closure {
            "in form closure"
        } else {
            "by friction only"
        }
    )
}

/// One plan from `initial`: the SQP through the continuation, then the closing stage; `bar`
/// is the best grasp of the search's earlier approaches ([`PlanInput::bar`]).
fn plan_from<O: Objective>(
    setup: &Setup,
    initial: &Configuration,
    objective: O,
    judge: Judge,
    bar: Option<Judgement>,
    control: &Control,
    observer: &mut dyn Observer,
) -> Result<Outcome, PlanError> {
    let params = &setup.params;
    let problem = GraspProblem::new(
        &setup.robot,
        &setup.object_shape,
        &setup.barrier_points,
        &setup.plane_pairs,
        objective,
        params.barrier,
        initial,
    )
    .map_err(|source| PlanError::Problem {
        scene: setup.scene.path.display().to_string(),
        source,
    })?;
    let input = PlanInput {
        initial,
        directions: &setup.directions,
        object_points: &setup.object_samples.points,
        object_normals: &setup.object_samples.normals,
        judge: setup.scene.closing.keep_best.then_some(judge),
        bar,
    };
    Ok(Planner::new(input, params.clone(), problem).run(control, observer))
}

/// The Q_inf fields of an outcome whose objective was not Q_inf, measured at its initial and
/// final configurations as IPCC's are (the scene's alpha, and the outcome's last alpha): the
/// paper compares the methods "in terms of the Q_inf metric for fairness".
pub fn measure_q_inf(setup: &Setup, outcome: &mut Outcome) {
    let mut objective = q_inf_objective(setup);
    let alpha = setup.params.continuation.alpha;
    outcome.q_inf_initial = q_inf_at(setup, &mut objective, &outcome.initial, alpha);
    measure_q_inf_final_with(setup, &mut objective, outcome);
}

/// The final Q_inf fields of an outcome, measured at its configuration (after the refinement
/// moved it, say).
fn measure_q_inf_final(setup: &Setup, outcome: &mut Outcome) {
    measure_q_inf_final_with(setup, &mut q_inf_objective(setup), outcome);
}

fn measure_q_inf_final_with(setup: &Setup, objective: &mut QInf, outcome: &mut Outcome) {
    let cfg = &outcome.configuration;
    outcome.q_inf_final = q_inf_at(setup, objective, cfg, setup.params.continuation.alpha);
    outcome.q_inf_final_alpha = q_inf_at(setup, objective, cfg, outcome.alpha_final);
}

/// Q_inf (paper units) of the grasp at `cfg` with kernel width `alpha`, m^2.
fn q_inf_at(setup: &Setup, objective: &mut QInf, cfg: &Configuration, alpha: f64) -> f64 {
    objective.set_alpha(alpha);
    let (g, _) = objective.evaluate(&link_poses(&setup.robot, cfg));
    min(&g).0 * objective.scale()
}
