//! The plan benchmark (`grasp-viz bench plan`): per relative density and kernel method, the
//! mean SQP iteration time and the final Q_inf of a plan of the scene (the paper's Figures 3
//! and 4), every method in one run.
//!
//! Each plan is [`crate::plan::pipeline::plan`] with the scene's settings, the method and at most
//! `max_iterations` SQP iterations, from the scene's pose alone (`search.approaches = 1`: the
//! methods are compared on one and the same SQP path, and the iterates of a later approach
//! would come after a closing stage and an evaluation), without the refinement stage, and
//! without closing and judging the stage ends (`closing.keep_best = false`: that judging runs
//! on a second thread beside the SQP and changes nothing on its path, but on a 2-core machine
//! it takes a core from the SQP's parallel sums; the final closing stage still runs).
//!
//! The mean iteration time is the wall time from the first accepted iterate to the last SQP
//! one over the iterations between them: the one-time start (the evaluator's build, the first
//! evaluation) is left out, the rebuilds of later alpha stages (and `auto`'s pick there) are
//! in. Over the same iterations the table splits that time into the kernel sums (the
//! evaluator's moment sums over sample pairs, with the hand samples' transform to the world)
//! and the rest of the iteration: the barriers and the exact check, kinematics, G_d and its
//! Jacobian from the moments, the QP, the BFGS update and the stage changes.

use std::fmt::Write as _;
use std::time::{Duration, Instant};

use super::{load_at_density, BenchError};
use crate::baselines;
use crate::model::scene::KernelMethod;
use crate::model::scene::Scene;
use crate::plan::control::Control;
use crate::plan::iterate::Iterate;
use crate::plan::observer::Sink;
use crate::plan::pipeline::PlanError;
use crate::plan::report::PlanReport;
use crate::plan::setup::Setup;

/// Brute force plans only up to this many pairs (`N M`, about density 3 on the default scene,
/// where one evaluation takes about a second): beyond it a plan would take hours. Its rows are
/// then marked skipped.
pub const PLAN_BRUTE_MAX_PAIRS: f64 = 2e8;

/// One line of the plan benchmark: a method at a density.
#[derive(Clone, Debug, PartialEq)]
pub struct PlanBenchRow {
    /// Relative density `k` (`r = 0.01 / k` m).
    pub density: u32,
    pub radius_m: f64,
    /// The method; for `auto` with the evaluators it picked, e.g. `auto:grid+hybrid`.
    pub method: String,
    /// SQP iterations (accepted steps).
    pub iterations: usize,
    /// `None`: skipped, or fewer than two iterations.
    pub mean_iteration_ms: Option<f64>,
    /// The part of `mean_iteration_ms` spent in kernel sums.
    pub mean_kernel_ms: Option<f64>,
    /// Q_inf at the final pose with the scene's alpha (paper units); `None`: skipped.
    pub q_inf_final: Option<f64>,
}

/// Plans `scene` at the relative `densities` with every method of `methods`, each for at most
/// `max_iterations` SQP iterations; brute force is skipped beyond [`PLAN_BRUTE_MAX_PAIRS`].
pub fn plan_bench(
    scene: &Scene,
    densities: &[u32],
    methods: &[KernelMethod],
    max_iterations: usize,
) -> Result<Vec<PlanBenchRow>, BenchError> {
    let mut scene = scene.clone();
    scene.solver.max_iterations = max_iterations;
    scene.search.approaches = 1;
    // The benchmark measures the SQP; the refinement after it and the judging of the stage
    // ends beside it are no SQP iteration.
    scene.refine.states = 0;
    scene.closing.keep_best = false;
    let mut rows = Vec::new();
    for &density in densities {
        let mut setup = load_at_density(&scene, density)?;
        let pairs = setup.object_samples.len() as f64 * setup.hand_sample_count() as f64;
        for &method in methods {
            let mut row = PlanBenchRow {
                density,
                radius_m: setup.scene.sampling.radius,
                method: format!("{method} (skipped)"),
                iterations: 0,
                mean_iteration_ms: None,
                mean_kernel_ms: None,
                q_inf_final: None,
            };
            if method != KernelMethod::Brute || pairs <= PLAN_BRUTE_MAX_PAIRS {
                setup.scene.kernel.method = method;
                let (report, mean) = timed_plan(&setup).map_err(|source| BenchError::Plan {
                    density,
                    method,
                    source: Box::new(source),
                })?;
                row.method = label(method, &report);
                row.iterations = report.iterations;
                (row.mean_iteration_ms, row.mean_kernel_ms) = mean.unzip();
                row.q_inf_final = Some(report.q_inf.final_);
            }
            rows.push(row);
        }
    }
    Ok(rows)
}

/// The plan's report, its mean SQP iteration time and the kernel sums' part of it, ms (see
/// the module docs).
fn timed_plan(setup: &Setup) -> Result<(PlanReport, Option<(f64, f64)>), PlanError> {
    let mut accepted: Vec<(Instant, Duration)> = Vec::new();
    let report = baselines::plan_on_the_pool(
        setup,
        &Control::new(),
        &mut Sink::sqp(|it: &Iterate| accepted.push((Instant::now(), it.kernel_time))),
    )?;
    let n = report.iterations.min(accepted.len());
    let mean = (n >= 2).then(|| {
        let ((t0, k0), (t1, k1)) = (accepted[0], accepted[n - 1]);
        let per_iteration = |d: Duration| d.as_secs_f64() * 1e3 / (n - 1) as f64;
        (per_iteration(t1 - t0), per_iteration(k1 - k0))
    });
    Ok((report, mean))
}

/// `method`'s name; for `auto` followed by the evaluators it picked over the stages.
fn label(method: KernelMethod, report: &PlanReport) -> String {
    if method != KernelMethod::Auto {
        return method.name().to_string();
    }
    let mut picks: Vec<&str> = Vec::new();
    for stage in &report.kernel.stages {
        let pick = stage.method.trim_start_matches("auto:");
        if picks.last() != Some(&pick) {
            picks.push(pick);
        }
    }
    format!("auto:{}", picks.join("+"))
}

/// The rows as CSV with the header
/// `density,radius_m,method,iterations,mean_iteration_ms,q_inf_final` (empty fields where a
/// figure was not measured).
pub fn plan_csv(rows: &[PlanBenchRow]) -> String {
    let mut csv =
        String::from("density,radius_m,method,iterations,mean_iteration_ms,q_inf_final\n");
    let field = |v: Option<f64>| v.map_or(String::new(), |v| format!("{v:e}"));
    for r in rows {
        let _ = writeln!(
            csv,
            "{},{},{},{},{},{}",
            r.density,
            r.radius_m,
            r.method,
            r.iterations,
            field(r.mean_iteration_ms),
            field(r.q_inf_final)
        );
    }
    csv
}

/// The rows as an aligned text table: the iteration time split into the kernel sums and the
/// rest, and each method's Q_inf over brute force's at the same density where brute force ran.
pub fn plan_table(rows: &[PlanBenchRow]) -> String {
    let mut out = format!(
        "{:>7} {:>8} {:<22} {:>6} {:>10} {:>10} {:>10} {:>12} {:>9}\n",
        "density",
        "r (m)",
        "method",
        "iters",
        "ms/iter",
        "kernel ms",
        "rest ms",
        "Q_inf final",
        "Q/Q_brute"
    );
    let cell = |v: Option<f64>, f: &dyn Fn(f64) -> String| v.map_or("-".to_string(), f);
    for r in rows {
        let brute = rows
            .iter()
            .find(|b| b.density == r.density && b.method == "brute")
            .and_then(|b| b.q_inf_final);
        let ratio = r.q_inf_final.zip(brute).map(|(q, b)| q / b);
        let rest = r
            .mean_iteration_ms
            .zip(r.mean_kernel_ms)
            .map(|(t, k)| t - k);
        let ms = |v: f64| format!("{v:.2}");
        let _ = writeln!(
            out,
            "{:>7} {:>8.5} {:<22} {:>6} {:>10} {:>10} {:>10} {:>12} {:>9}",
            r.density,
            r.radius_m,
            r.method,
            r.iterations,
            cell(r.mean_iteration_ms, &ms),
            cell(r.mean_kernel_ms, &ms),
            cell(rest, &ms),
            cell(r.q_inf_final, &|v| format!("{v:.5e}")),
            cell(ratio, &|v| format!("{v:.5}")),
        );
    }
    if rows.iter().any(|r| r.method.ends_with("(skipped)")) {
        let _ = writeln!(
            out,
            "brute force skipped where N M > {PLAN_BRUTE_MAX_PAIRS:e} pairs (a plan would take hours)"
        );
    }
    out.push_str(
        "the SQP alone: from the scene's pose, no refinement, stage ends not judged beside it\n",
    );
    out
}
