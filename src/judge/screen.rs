//! Judging a grasp against a bar: whether it ranks above the best grasp so far
//! ([`Judgement::better_than`]), without Q1's 6-D hull when the answer does not need it.
//!
//! The ranking reads Q1 last, so a grasp that holds in fewer directions than the bar, or ties
//! it up to the weight multiples and has a Q1 that cannot exceed the bar's, ranks below it
//! whatever the hull would say. The first is known from the verdict alone (and before its
//! simulation, [`super::settle`], a grasp that would rank below the bar even if it held in all
//! six directions is not simulated); the second from
//! [`q1::upper_bound`] along the bar's own nearest facet normals, which for a grasp near the
//! bar (a refinement's state) are nearly where its Q1 is decided. Qhull's hull of a few
//! hundred wrenches is most of an evaluation's cost (half of a default plan's time, by
//! `perf record`); the bound costs microseconds. The screen never rejects a grasp that ranks
//! above the bar, so a walk that screens keeps exactly the grasps one that evaluates does.

use nalgebra::Vector6;

use super::{q1, Evaluation, EvaluationError, EvaluationParams, Judgement, Verdict};
use crate::model::kinematics::Configuration;
use crate::model::mesh::NormalizedMesh;
use crate::model::robot::Robot;

/// The outcome of [`evaluate_against`].
#[derive(Clone, Debug, PartialEq)]
pub enum Screened {
    /// The grasp may rank above the bar: its whole evaluation.
    Evaluated(Box<Evaluation>),
    /// It ranks no higher than the bar, whatever the parts not computed would say.
    Below,
}

/// Evaluates the grasp at `cfg` as [`super::evaluate_grasp`] does, unless it cannot rank above
/// `bar`, a grasp whose hull's nearest facet normals are `probes`
/// ([`Evaluation::q1_probes`]).
pub fn evaluate_against(
    robot: &Robot,
    object: &NormalizedMesh,
    cfg: &Configuration,
    params: &EvaluationParams,
    bar: &Judgement,
    probes: &[Vector6<f64>],
) -> Result<Screened, EvaluationError> {
    let verdict = Verdict::of(robot, object, cfg, params)?;
    // Before the simulation the verdict's judgement assumes all six directions held, the most
    // it can show: a grasp below the bar even so is below it. The simulation costs more than
    // Q1's hull, so Q1 is decided first: by the bound, then by the hull.
    if !verdict.judgement(params, 6, f64::INFINITY).better_than(bar) {
        return Ok(Screened::Below);
    }
    let wrenches = verdict.wrenches(params);
    if !q1_may_rank_above(&verdict, params, bar, probes, &wrenches) {
        return Ok(Screened::Below);
    }
    let q1 = q1::epsilon_and_probes(&wrenches)?;
    if !verdict.judgement(params, 6, q1.0).better_than(bar) {
        return Ok(Screened::Below);
    }
    let simulated = verdict.simulate(robot, object, cfg, params)?;
    if !verdict
        .judgement(params, simulated.directions_held(), q1.0)
        .better_than(bar)
    {
        return Ok(Screened::Below);
    }
    let evaluation = verdict.evaluation(robot, params, simulated, q1)?;
    Ok(Screened::Evaluated(Box::new(evaluation)))
}

/// Whether the grasp of `verdict` may rank above `bar` by its Q1: always when Q1 does not decide
/// (it ranks above with the worst Q1), else when the bound on its Q1 along `probes` exceeds
/// the bar's.
fn q1_may_rank_above(
    verdict: &Verdict,
    params: &EvaluationParams,
    bar: &Judgement,
    probes: &[Vector6<f64>],
    wrenches: &[Vector6<f64>],
) -> bool {
    if verdict
        .judgement(params, 6, f64::NEG_INFINITY)
        .better_than(bar)
    {
        return true;
    }
    let largest = wrenches.iter().map(|w| w.norm()).fold(0.0, f64::max);
    // Ranking above needs `q1 > bar.q1`.
    q1::upper_bound(wrenches, probes) + q1::JOGGLE_SLACK * largest > bar.q1
}
