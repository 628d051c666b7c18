//! One pipeline from a scene file to a result: load, sample, check, plan, measure, report. The
//! command line, the tests and the batch and benchmark commands all go through it.

use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;
use std::sync::Mutex;
use std::time::Duration;

use crate::anneal::{self, PostureError};
use crate::approach::{self, Attempt};
use crate::export::mjcf::ExportError;
use crate::kernel::{self, Method};
use crate::kinematics::{link_poses, Configuration};
use crate::metrics::result_file::ResultFileError;
use crate::metrics::{evaluate_grasp, Evaluation, EvaluationError, EvaluationParams, GraspMetrics};
use crate::planner::{Iterate, Outcome, PlanInput, Planner, Status};
use crate::problem::{Closeness, GraspProblem, Objective, ProblemError, QInf};
use crate::refine::refine;
use crate::report::{write_atomically, PlanReport};
use crate::robot::RobotError;
use crate::scene::{PlanMethod, Scene, SceneError};
use crate::selection::{Judge, Judgement};
use crate::setup::{Setup, SetupError};
use crate::sqp::min;

/// Command-line values that win over the scene's, for tuning.
#[derive(clap::Args, Debug, Default, Clone, PartialEq)]
pub struct Overrides {
    /// SQP iteration limit (overrides `solver.max_iterations`).
    #[arg(long = "max-iters")]
    pub max_iterations: Option<usize>,
    /// Initial kernel width alpha in m^2 (overrides `kernel.alpha`; the continuation never
    /// goes above it).
    #[arg(long, allow_negative_numbers = true)]
    pub alpha: Option<f64>,
    /// Poisson-disk radius in m (overrides `sampling.radius`).
    #[arg(long, allow_negative_numbers = true)]
    pub radius: Option<f64>,
    /// Random seed (overrides `seed`).
    #[arg(long)]
    pub seed: Option<u64>,
    /// How the kernel sums are computed: auto, brute, grid, fgt or hybrid (overrides
    /// `kernel.method`).
    #[arg(long = "kernel", value_name = "METHOD", value_parser = parse_method)]
    pub kernel: Option<Method>,
    /// The planner: ipcc, closeness or anneal (overrides `method`).
    #[arg(long = "method", value_name = "NAME")]
    pub method: Option<PlanMethod>,
    /// States of the refinement after the plan, 0 for none (overrides `refine.states`).
    #[arg(long = "refine-states", value_name = "N")]
    pub refine_states: Option<usize>,
    /// Plan from every approach of the search and keep the best grasp, instead of stopping at
    /// the first that is enough (sets `search.exhaustive`).
    #[arg(long = "search-all")]
    pub search_all: bool,
}

/// A `--kernel` (or `--methods`) value: a method name, or an error listing the methods.
pub fn parse_method(name: &str) -> Result<Method, String> {
    name.parse()
}

/// A command-line value that cannot be used.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{flag} {value}: give a finite value > 0 in {unit}")]
pub struct OverrideError {
    pub flag: &'static str,
    pub value: f64,
    pub unit: &'static str,
}

/// `value` if it is finite and positive, else the error naming the flag and its unit.
pub fn positive_flag(
    flag: &'static str,
    value: f64,
    unit: &'static str,
) -> Result<f64, OverrideError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(OverrideError { flag, value, unit })
    }
}

impl Overrides {
    /// Applies the overrides to a loaded scene; a bad value is an error naming the flag.
    pub fn apply(&self, scene: &mut Scene) -> Result<(), OverrideError> {
        let positive = positive_flag;
        if let Some(n) = self.max_iterations {
            scene.solver.max_iterations = n;
        }
        if let Some(a) = self.alpha {
            scene.kernel.alpha = positive("--alpha", a, "m^2")?;
        }
        if let Some(r) = self.radius {
            scene.sampling.radius = positive("--radius", r, "m")?;
        }
        if let Some(s) = self.seed {
            scene.seed = s;
        }
        if let Some(method) = self.kernel {
            scene.kernel.method = method;
        }
        if let Some(method) = self.method {
            scene.method = method;
        }
        if let Some(states) = self.refine_states {
            scene.refine.states = states;
        }
        if self.search_all {
            scene.search.exhaustive = true;
        }
        Ok(())
    }
}

/// Why a run could not be made; [`Error::exit_code`] tells the command line how to end.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    #[error(transparent)]
    Scene(#[from] SceneError),
    #[error(transparent)]
    Setup(#[from] SetupError),
    #[error(transparent)]
    Override(#[from] OverrideError),
    #[error(transparent)]
    Robot(#[from] RobotError),
    #[error(transparent)]
    ResultFile(#[from] ResultFileError),
    #[error(transparent)]
    Export(#[from] ExportError),
    #[error(transparent)]
    Batch(#[from] crate::batch::BatchError),
    #[error(transparent)]
    Summary(#[from] crate::summary::SummaryError),
    #[error(transparent)]
    Sweep(#[from] crate::sweep::SweepError),
    #[error(transparent)]
    Bench(#[from] Box<crate::bench::BenchError>),
    #[error(transparent)]
    Posture(#[from] PostureError),
    #[error("scene {scene}: {source}; open the hand or change `robot.joints`")]
    Problem {
        scene: String,
        #[source]
        source: ProblemError,
    },
    #[error("cannot write {}: {source}; check that the folder exists and is writable", path.display())]
    Output {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
}

/// Exit codes of the command line.
pub mod exit {
    /// The plan converged or reached its iteration limit; the result is written.
    pub const SUCCESS: u8 = 0;
    /// An output file could not be written.
    pub const OUTPUT: u8 = 1;
    /// Bad input: a command-line value, the scene, a URDF or a mesh, or an initial pose in
    /// collision. Nothing was planned.
    pub const BAD_INPUT: u8 = 2;
    /// The plan failed (the result is written with `"status": "failed"`); for `batch`: some
    /// scene failed (bad input or a failed plan), the others were planned.
    pub const PLAN_FAILED: u8 = 3;
    /// Interrupted by Ctrl-C (the result is written with `"status": "interrupted"`).
    pub const INTERRUPTED: u8 = 130;
}

impl Error {
    /// The exit code for this error ([`exit`]).
    pub fn exit_code(&self) -> u8 {
        match self {
            Error::Output { .. }
            | Error::Export(ExportError::Io { .. })
            | Error::Summary(crate::summary::SummaryError::Read { .. })
            | Error::Sweep(crate::sweep::SweepError::Write { .. }) => exit::OUTPUT,
            _ => exit::BAD_INPUT,
        }
    }
}

/// Loads and prepares the scene file `path` with the overrides applied.
pub fn load(path: &Path, overrides: &Overrides) -> Result<Setup, Error> {
    let mut scene = Scene::load(path)?;
    overrides.apply(&mut scene)?;
    Ok(Setup::load(scene)?)
}

/// [`plan`] on a thread of rayon's pool, for a plan that has the machine to itself (the default
/// command, `plan`, the viewer's planner, `bench plan`): its parallel sums then start on the
/// planner's own thread while the other workers steal parts, instead of waiting for sleeping
/// workers to wake. On the default plan 6.73 against 6.12 ms per iteration (means of twelve
/// alternating runs of one binary, 9 of the 12 pairs in its favour; the kernel sums 3.85
/// against 3.37 ms). The result is the same: no sum depends on the threads. Batch and sweep run
/// their plans on `--jobs` threads of their own, which the pool's workers would limit.
pub fn plan_on_the_pool(
    setup: &Setup,
    stop: &AtomicBool,
    observer: &mut (dyn FnMut(&Iterate) + Send),
) -> Result<PlanReport, Error> {
    rayon::join(|| plan(setup, stop, observer), || ()).0
}

/// Plans `setup` by its method (`method`) and measures the result; `observer` sees every
/// accepted iterate and `stop` ends the run at the end of an iteration.
pub fn plan(
    setup: &Setup,
    stop: &AtomicBool,
    observer: &mut dyn FnMut(&Iterate),
) -> Result<PlanReport, Error> {
    let judged = Judged::default();
    // The refinement's iterates are numbered on from the plan's last one.
    let mut last_iteration = 0;
    let mut planning = |it: &Iterate| {
        last_iteration = it.iteration;
        observer(it)
    };
    let observed = &mut planning;
    let mut outcome = match setup.scene.method {
        PlanMethod::Ipcc => plan_sqp(setup, || q_inf_objective(setup), &judged, stop, observed)?,
        PlanMethod::Closeness => {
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
            let mut outcome = plan_sqp(setup, objective, &judged, stop, observed)?;
            measure_q_inf(setup, &mut outcome);
            outcome
        }
        PlanMethod::Anneal => {
            let mut outcome = anneal::run(setup, stop, observed)?;
            measure_q_inf(setup, &mut outcome);
            outcome
        }
    };
    if setup.scene.refine.states > 0 && outcome.status.is_finished() {
        let judge = |cfg: &Configuration| judged.judgement(setup, cfg);
        let planned = judge(&outcome.configuration);
        let refinement = refine(
            setup,
            &mut outcome,
            planned,
            &judge,
            stop,
            &mut |it: &Iterate| {
                let mut it = it.clone();
                it.iteration += last_iteration;
                observer(&it)
            },
        );
        if refinement.improved > 0 {
            measure_q_inf_final(setup, &mut outcome);
        }
        outcome.refinement = Some(refinement);
    }
    let tolerance = setup.scene.solver.contact_tolerance;
    let metrics = GraspMetrics::measure(setup, &outcome.configuration, tolerance);
    let evaluation = match judged.take(&outcome.configuration) {
        Some(evaluation) => Ok(evaluation),
        None => evaluate_grasp(
            &setup.robot,
            &setup.object,
            &outcome.configuration,
            &EvaluationParams::from_scene(&setup.scene),
        ),
    };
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
        let made = self
            .lock()
            .iter()
            .find(|(c, _)| c == cfg)
            .map(|(_, e)| e.judgement());
        made.unwrap_or_else(|| {
            self.evaluate(setup, cfg)
                .as_ref()
                .map_or(Judgement::NOTHING, |e| e.judgement())
        })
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
/// makes; from each approach of the scene's search ([`crate::approach`]) in turn until a grasp
/// is enough ([`Judgement::is_enough`]: it holds in all six directions, in form closure, and
/// envelops the object), or from every approach when the search is exhaustive, keeping the
/// best judged. An interrupted approach ends the search, and the result is marked interrupted.
fn plan_sqp<O: Objective>(
    setup: &Setup,
    objective: impl Fn() -> O,
    judged: &Judged,
    stop: &AtomicBool,
    observer: &mut dyn FnMut(&Iterate),
) -> Result<Outcome, Error> {
    // A stage that ends where the last one did (closeness, whose energy does not depend on
    // alpha, ends most stages so) closes to the grasp judged before: its evaluation is reused.
    let judge = |cfg: &_| judged.judgement(setup, cfg);
    let count = setup.scene.search.approaches;
    if count <= 1 {
        return plan_from(setup, &setup.initial, objective(), &judge, stop, observer);
    }
    let approaches = approach::approaches(
        &setup.robot,
        &setup.object_shape,
        setup.scene.object.size,
        &setup.initial,
        count,
    );
    let mut attempts: Vec<Attempt> = Vec::new();
    let mut best: Option<(usize, Outcome)> = None;
    let mut interrupted = false;
    let (mut reported, mut iterations, mut total_time, mut kernel_time) =
        (0, 0, Duration::ZERO, Duration::ZERO);
    for (k, approach) in approaches.iter().enumerate() {
        let mut opening = best.as_ref().map(|&(b, _)| {
            let j = &attempts[b].judgement;
            format!(
                "approach {} of {} ({}): the best grasp so far holds in {} of 6 directions on {} \
                 of {} fingers, {}",
                k + 1,
                approaches.len(),
                approach.label,
                j.directions_held,
                j.fingers_touching,
                j.fingers,
                if j.form_closure {
                    "in form closure"
                } else {
                    "by friction only"
                }
            )
        });
        // The viewer's timeline runs on through the approaches.
        let offset = reported;
        let mut numbered = |it: &Iterate| {
            let mut it = it.clone();
            it.iteration += offset;
            if let Some(note) = opening.take() {
                it.notes.insert(0, note);
            }
            reported = it.iteration;
            observer(&it);
        };
        let outcome = plan_from(
            setup,
            &approach.initial,
            objective(),
            &judge,
            stop,
            &mut numbered,
        )?;
        let judgement = match outcome.chosen {
            Some(c) => outcome.candidates[c].judgement,
            None => judge(&outcome.configuration),
        };
        iterations += outcome.iterations;
        total_time += outcome.total_time;
        kernel_time += outcome.kernel_time;
        attempts.push(Attempt {
            label: approach.label,
            initial: approach.initial.clone(),
            iterations: outcome.iterations,
            judgement,
        });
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
    }
    let (chosen, mut outcome) = best.expect("the scene's own pose is always the first approach");
    if interrupted {
        outcome.status = Status::Interrupted;
    }
    outcome.chosen_approach = Some(chosen);
    outcome.approaches = attempts;
    outcome.iterations = iterations;
    outcome.total_time = total_time;
    outcome.kernel_time = kernel_time;
    Ok(outcome)
}

/// One plan from `initial`: the SQP through the continuation, then the closing stage.
fn plan_from<O: Objective>(
    setup: &Setup,
    initial: &Configuration,
    objective: O,
    judge: Judge,
    stop: &AtomicBool,
    observer: &mut dyn FnMut(&Iterate),
) -> Result<Outcome, Error> {
    let params = &setup.params;
    let problem = GraspProblem::new(
        &setup.robot,
        &setup.object_shape,
        &setup.barrier_points,
        objective,
        params.barrier,
        initial,
    )
    .map_err(|source| Error::Problem {
        scene: setup.scene.path.display().to_string(),
        source,
    })?;
    let input = PlanInput {
        initial,
        directions: &setup.directions,
        object_points: &setup.object_samples.points,
        object_normals: &setup.object_samples.normals,
        judge: setup.scene.closing.keep_best.then_some(judge),
    };
    Ok(Planner::new(input, params.clone(), problem).run(stop, observer))
}

/// The Q_inf fields of an outcome whose objective was not Q_inf, measured at its initial and
/// final configurations as IPCC's are (the scene's alpha, and the outcome's last alpha): the
/// paper compares the methods "in terms of the Q_inf metric for fairness".
fn measure_q_inf(setup: &Setup, outcome: &mut Outcome) {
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

/// The folder, relative to the working directory, that results and recordings go to when no
/// path is given (`.gitignore`d in the repository, so runs leave the checkout clean).
pub const OUTPUT_FOLDER: &str = "results";

/// The default output file `results/<scene name><suffix>`; creates the folder.
pub fn default_output(scene_name: &str, suffix: &str) -> Result<PathBuf, Error> {
    let folder = PathBuf::from(OUTPUT_FOLDER);
    std::fs::create_dir_all(&folder).map_err(|source| Error::Output {
        path: folder.clone(),
        source,
    })?;
    Ok(folder.join(format!("{scene_name}{suffix}")))
}

/// Checks before planning that a file can be written at `path` (its folder exists and takes a
/// new file), so a long run does not fail at its end.
pub fn check_writable(path: &Path) -> Result<(), Error> {
    write_atomically(&probe_path(path), "").map_err(|source| Error::Output {
        path: path.to_path_buf(),
        source,
    })?;
    let _ = std::fs::remove_file(probe_path(path));
    Ok(())
}

fn probe_path(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    path.with_file_name(format!(".{name}.probe-{}", std::process::id()))
}

/// Writes the result file whole.
pub fn write_report(report: &PlanReport, path: &Path) -> Result<(), Error> {
    write_atomically(path, &report.to_json()).map_err(|source| Error::Output {
        path: path.to_path_buf(),
        source,
    })
}
