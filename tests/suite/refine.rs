//! The refinement stage (`[refine]`, [`grasp_viz::plan::refine`]): its scene fields, and a short
//! refinement of a coarse plan, which is deterministic, collision-free and never ranks below
//! the planned grasp.

use crate::common;

use grasp_viz::baselines::{plan, plan_on_the_pool};
use grasp_viz::model::scene::Scene;
use grasp_viz::plan::control::Control;
use grasp_viz::plan::observer::Silent;
use grasp_viz::plan::report::PlanReport;
use grasp_viz::plan::setup::Setup;

#[test]
fn the_refine_table_sets_the_budget_and_names_a_bad_step() {
    let path = common::repo().join("scenes/barrett_mug.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    let with = |table: &str| Scene::parse(&format!("{text}\n[refine]\n{table}\n"), &path);
    let refine = with("states = 5\nstep_rotation = 0.01").unwrap().refine;
    assert_eq!((refine.states, refine.step_rotation), (5, 0.01));
    assert_eq!(with("states = 0").unwrap().refine.states, 0);
    let msg = with("step_translation = -0.001").unwrap_err().to_string();
    for part in ["barrett_mug.toml", "refine.step_translation", "-0.001"] {
        assert!(msg.contains(part), "{part} missing from: {msg}");
    }
}

/// The default scene, coarse and short, with `states` refinement states.
fn coarse_plan(states: usize) -> PlanReport {
    plan(&coarse_setup(states), &Control::new(), &mut Silent).unwrap()
}

fn coarse_setup(states: usize) -> Setup {
    let mut scene = Scene::load(&common::repo().join("scenes/barrett_mug.toml")).unwrap();
    scene.sampling.radius = 0.012;
    scene.solver.max_iterations = 30;
    scene.refine.states = states;
    Setup::load(scene).unwrap()
}

/// The result file without its timings, the only thing allowed to differ between runs.
fn without_timing(report: &PlanReport) -> String {
    let mut v: serde_json::Value = serde_json::from_str(&report.to_json()).unwrap();
    v.as_object_mut().unwrap().remove("timing");
    v.to_string()
}

#[test]
fn a_refined_grasp_is_free_deterministic_and_ranks_at_least_as_high_as_the_plan() {
    let planned = coarse_plan(0);
    assert!(planned.refinement.is_none(), "no states: no refinement");
    let refined = coarse_plan(12);
    assert_eq!(without_timing(&refined), without_timing(&coarse_plan(12)));
    assert_eq!(
        refined.iterations, planned.iterations,
        "the SQP is the same"
    );

    let r = refined.refinement.as_ref().unwrap();
    let judged = |report: &PlanReport| report.evaluation.as_ref().unwrap().judgement();
    let (before, after) = (judged(&planned), judged(&refined));
    assert_eq!(r.states, 12);
    assert_eq!((r.q1_planned, r.q1_kept), (before.q1, after.q1));
    assert!(
        !before.better_than(&after),
        "{before:?} ranks above {after:?}"
    );
    assert!(r.improved > 0, "some state ranks higher: {r:?}");
    assert!(after.better_than(&before), "{after:?} not above {before:?}");

    assert_eq!(refined.collision.max_penetration_m, 0.0);
    assert!(refined.collision.min_distance_m > 0.0);
    assert!(!refined.collision.self_collision);
}

/// On rayon's pool (a single plan) the refinement tries two states at once, each pair from the
/// same grasp, and tries the second again when the first replaced it; off the pool (a batch's
/// plans, and this test's own thread) it walks one state at a time. Both are the same walk, to
/// the bit, improvements and all.
#[test]
fn two_states_at_a_time_walk_as_one_at_a_time() {
    // From the scene's pose alone: its grasp is one the walk improves more than once.
    let mut setup = coarse_setup(16);
    setup.scene.search.approaches = 1;
    let (one, two) = (
        plan(&setup, &Control::new(), &mut Silent).unwrap(),
        plan_on_the_pool(&setup, &Control::new(), &mut Silent).unwrap(),
    );
    let r = one.refinement.as_ref().unwrap();
    assert!(
        r.improved >= 2,
        "a walk with improvements to compare: {r:?}"
    );
    assert_eq!(without_timing(&one), without_timing(&two));
}
