//! Judging a grasp against a bar: whether it ranks above the best grasp so far
//! ([`Judgement::better_than`]), without the parts of its evaluation that cannot change the
//! answer.
//!
//! The ranking reads the directions held, form closure and envelopment first, then the weakest
//! weight multiple, then Q1. So a grasp whose contact set alone shows it below the bar (even
//! holding in all six directions with the largest multiples) is below it, and so is one whose
//! Q1 cannot exceed the bar's where the multiples could at best tie: [`q1::upper_bound`] along
//! the bar's own nearest facet normals (for a grasp near the bar, a refinement's state, nearly
//! where its Q1 is decided) answers that in microseconds, before Q1 itself. The squeezed hold
//! test (six conic programs) and the simulation ([`super::settle`]) come last. In a
//! refinement most states end at the contact set or at Q1. The screen never rejects a grasp
//! that ranks above the bar, so a walk that screens keeps exactly the grasps one that
//! evaluates does.

use nalgebra::Vector6;

use super::{q1, Evaluation, EvaluationError, EvaluationParams, Judgement, Touching};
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
    let touching = Touching::of(robot, object, cfg, params)?;
    // The most the grasp can show before its hold test and simulation: all six directions
    // held, with the largest weight multiples (no margins: the cap). A grasp below the bar even
    // so is below it. The parts are decided cheapest first: Q1's bound, Q1 (a few small
    // hulls), the squeezed hold test (six conic programs), then the simulation.
    let at_most = |q1: f64| touching.judgement(params, 6, &[], q1).better_than(bar);
    if !at_most(f64::INFINITY) {
        return Ok(Screened::Below);
    }
    let wrenches = touching.wrenches(params);
    let largest = wrenches.iter().map(|w| w.norm()).fold(0.0, f64::max);
    if !at_most(q1::upper_bound(&wrenches, probes) + q1::JOGGLE_SLACK * largest) {
        return Ok(Screened::Below);
    }
    let q1 = q1::epsilon_and_probes(&wrenches)?;
    if !at_most(q1.0) {
        return Ok(Screened::Below);
    }
    let verdict = touching.squeezed(robot, cfg, params)?;
    if !verdict.judgement(params, 6, q1.0).better_than(bar) {
        return Ok(Screened::Below);
    }
    // Only whether it holds in as many directions as the bar, at least, is asked of the
    // simulation here: its loads stop once too many have dropped the object.
    let simulation = verdict.simulation(robot, object, cfg, params)?;
    let Some(simulated) = simulation.run_needing(&cfg.q, bar.directions_held)? else {
        return Ok(Screened::Below);
    };
    if !verdict
        .judgement(params, simulated.directions_held(), q1.0)
        .better_than(bar)
    {
        return Ok(Screened::Below);
    }
    let evaluation = verdict.evaluation(robot, params, simulated, q1)?;
    Ok(Screened::Evaluated(Box::new(evaluation)))
}

#[cfg(test)]
mod tests {
    use super::super::Verdict;
    use crate::judge::result_file::GraspFile;

    /// A simulation asked whether a grasp holds in at least `n` directions answers as the whole
    /// one: the whole result when it does not stop early, and a stop only when the whole one
    /// holds in fewer than `n`. On the grasps of tools/validation: the pinch that the squeeze
    /// pushes out of the hand, the wrap that holds and the open hand that holds nothing.
    #[test]
    fn a_simulation_cut_short_answers_as_the_whole_one() {
        let validation = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tools/validation");
        let mut cut = 0;
        for name in [
            "barrett_disc_pinch",
            "barrett_cylinder_wrap",
            "barrett_cylinder_open",
        ] {
            let grasp = GraspFile::load(&validation.join(format!("{name}.result.json"))).unwrap();
            let params = grasp.default_params();
            let cfg = &grasp.configuration;
            let verdict = Verdict::of(&grasp.robot, &grasp.object, cfg, &params).unwrap();
            let simulation = verdict
                .simulation(&grasp.robot, &grasp.object, cfg, &params)
                .unwrap();
            let whole = simulation.run(&cfg.q).unwrap();
            for needed in 0..=6 {
                match simulation.run_needing(&cfg.q, needed).unwrap() {
                    Some(simulated) => assert_eq!(simulated, whole, "{name}, {needed} needed"),
                    None => {
                        cut += 1;
                        assert!(
                            whole.directions_held() < needed,
                            "{name}: stopped short of {needed} directions, the whole holds {}",
                            whole.directions_held()
                        );
                    }
                }
            }
        }
        assert!(cut > 0, "no simulation stopped early");
    }
}
