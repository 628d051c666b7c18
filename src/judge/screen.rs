//! Judging a grasp against a bar: whether it ranks above the best grasp so far
//! ([`Judgement::better_than`]), without Q1's 6-D hull when the answer does not need it.
//!
//! The ranking reads Q1 last, so a grasp that holds in fewer directions than the bar, or ties
//! it up to the weight multiples and has a Q1 that cannot exceed the bar's, ranks below it
//! whatever the hull would say. The first is known from the verdict alone; the second from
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

/// What the bound allows for beyond the exact inscribed radius, relative to the largest
/// wrench: Qhull's joggle moves Q1 by about 1e-11 of it ([`q1::epsilon`]).
const JOGGLE_SLACK: f64 = 1e-9;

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
    if !verdict.judgement(params, f64::INFINITY).better_than(bar) {
        return Ok(Screened::Below);
    }
    // Above the bar with the worst Q1: Q1 does not decide, and is computed for the record.
    let q1_decides = !verdict
        .judgement(params, f64::NEG_INFINITY)
        .better_than(bar);
    let wrenches = verdict.wrenches(params);
    if q1_decides {
        let largest = wrenches.iter().map(|w| w.norm()).fold(0.0, f64::max);
        let bound = q1::upper_bound(&wrenches, probes) + JOGGLE_SLACK * largest;
        // Ranking above needs `q1 > bar.q1`.
        if bound <= bar.q1 {
            return Ok(Screened::Below);
        }
    }
    let evaluation = verdict.evaluation(robot, params, &wrenches)?;
    Ok(Screened::Evaluated(Box::new(evaluation)))
}
