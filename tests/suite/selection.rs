//! Which grasp a plan keeps: the stage ends closed and judged by the evaluation, the best kept.

use crate::common;

use grasp_viz::baselines::plan;
use grasp_viz::judge::{firm, Judgement, AMPLE_MULTIPLE, ENOUGH_Q1, FIRM_Q1, MULTIPLE_TIE};
use grasp_viz::model::scene::Scene;
use grasp_viz::plan::control::Control;
use grasp_viz::plan::observer::Silent;
use grasp_viz::plan::selection::{best, continuation_done, Candidate, ABANDON_AFTER};
use grasp_viz::plan::setup::Setup;

/// A judgement of a grasp in form closure on all three of three fingers.
fn judgement(directions_held: usize, weakest_multiple: f64, q1: f64) -> Judgement {
    Judgement {
        directions_held,
        form_closure: true,
        fingers_touching: 3,
        fingers: 3,
        weakest_multiple,
        q1,
    }
}

fn on_fingers(fingers_touching: usize, fingers: usize, judgement: Judgement) -> Judgement {
    Judgement {
        fingers_touching,
        fingers,
        ..judgement
    }
}

fn candidates(judgements: &[Judgement]) -> Vec<Candidate> {
    let pose = grasp_viz::model::kinematics::Configuration {
        base: nalgebra::Isometry3::identity(),
        q: Vec::new(),
    };
    judgements
        .iter()
        .enumerate()
        .map(|(i, &judgement)| Candidate {
            alpha: 1e-3 / (1 << i) as f64,
            iteration: 10 * i,
            reported: 10 * i,
            judgement,
            configuration: pose.clone(),
            closing: Vec::new(),
        })
        .collect()
}

#[test]
fn judgements_rank_by_directions_then_an_ample_weakest_multiple_then_q1() {
    let six = judgement(6, 2.0, 0.01);
    assert!(six.better_than(&judgement(5, 900.0, 0.5)));
    assert!(six.better_than(&judgement(6, 1.5, 0.5)));
    assert!(six.better_than(&judgement(6, 2.0, 0.005)));
    assert!(!six.better_than(&six));
    assert!(!Judgement::NOTHING.better_than(&judgement(0, 0.0, 0.0)));
    // Beyond an ample multiple, Q1 decides.
    let ample = AMPLE_MULTIPLE;
    assert!(judgement(6, ample, 0.3).better_than(&judgement(6, 50.0 * ample, 0.2)));
    assert!(judgement(6, 0.9 * ample, 0.1).better_than(&judgement(6, 0.8 * ample, 0.3)));
    // Multiples apart by solver noise (here at the hold test's cap) tie, and Q1 decides.
    let capped = judgement(6, 999.999_999_973_6, 0.21);
    assert!(judgement(6, 999.999_999_973_1, 0.22).better_than(&capped));
    assert!(!capped.better_than(&judgement(6, 999.999_999_973_1, 0.22)));
    let a_hair_more = 2.0 * (1.0 + 0.5 * MULTIPLE_TIE);
    assert!(judgement(6, 2.0, 0.1).better_than(&judgement(6, a_hair_more, 0.0)));
    assert!(judgement(6, 2.1, 0.0).better_than(&judgement(6, 2.0, 0.1)));
    // A NaN never ranks above anything.
    assert!(!judgement(6, f64::NAN, 1.0).better_than(&judgement(6, 1.0, 0.0)));
}

/// Every finger but one must touch for a grasp to envelop the object; of grasps that hold
/// alike, the enveloping one ranks first whatever its weight margin.
#[test]
fn enveloping_grasps_rank_above_weightier_ones_that_hold_alike() {
    let strong = judgement(6, 900.0, 0.5);
    let weak = judgement(6, 2.0, 0.01);
    assert!(on_fingers(4, 5, weak).envelops());
    assert!(!on_fingers(3, 5, strong).envelops());
    assert!(on_fingers(2, 3, weak).envelops());
    assert!(!on_fingers(1, 3, weak).envelops());
    assert!(
        !on_fingers(0, 0, weak).envelops(),
        "a hand without fingers envelops nothing"
    );
    assert!(on_fingers(4, 5, weak).better_than(&on_fingers(3, 5, strong)));
    assert!(on_fingers(5, 5, strong).better_than(&on_fingers(4, 5, weak)));
    // Holding comes first.
    assert!(
        on_fingers(2, 5, judgement(6, 2.0, 0.01)).better_than(&on_fingers(
            5,
            5,
            judgement(5, 900.0, 0.5)
        ))
    );
    assert!(on_fingers(4, 5, weak).is_enough());
    assert!(!on_fingers(4, 5, judgement(5, 900.0, 0.5)).is_enough());
    assert!(!on_fingers(3, 5, strong).is_enough());
}

fn by_friction_only(judgement: Judgement) -> Judgement {
    Judgement {
        form_closure: false,
        ..judgement
    }
}

/// Of grasps that hold alike, the one in form closure ranks first whatever its fingers and
/// margins; a grasp that holds by friction only ends the search when its Q1 is at least
/// `ENOUGH_Q1` (a bottle's grasp is never in form closure).
#[test]
fn form_closure_ranks_above_envelopment_and_margins() {
    let caged = on_fingers(3, 5, judgement(6, 2.0, 0.01));
    let gripped = judgement(6, 900.0, 0.5);
    assert!(caged.better_than(&by_friction_only(gripped)));
    assert!(!by_friction_only(gripped).better_than(&caged));
    // Holding comes first.
    assert!(by_friction_only(gripped).better_than(&judgement(5, 900.0, 0.5)));
    assert!(gripped.is_enough());
    assert!(by_friction_only(gripped).is_enough());
    let slight = judgement(6, 900.0, 0.99 * ENOUGH_Q1);
    assert!(!by_friction_only(slight).is_enough());
    assert!(slight.is_enough(), "in form closure, any Q1 will do");
    assert!(!caged.is_enough(), "form closure alone does not envelop");
}

/// A grasp held by friction alone holds (the verdict) only with Q1 of at least `FIRM_Q1`, and
/// one that holds ranks above one that does not, even when the other is in form closure on
/// every finger; below the floor the six directions still rank above five.
#[test]
fn a_grasp_held_by_friction_with_almost_no_q1_does_not_hold() {
    let loose = by_friction_only(judgement(6, 900.0, 0.99 * FIRM_Q1));
    let firm_enough = on_fingers(2, 5, by_friction_only(judgement(6, 1.5, FIRM_Q1)));
    assert!(!loose.holds());
    assert!(firm_enough.holds());
    assert!(
        judgement(6, 1.5, 0.0).holds(),
        "form closure holds at any Q1"
    );
    assert!(
        !judgement(5, 900.0, 0.5).holds(),
        "five directions do not hold"
    );
    assert!(firm_enough.better_than(&loose));
    assert!(!loose.better_than(&firm_enough));
    assert!(loose.better_than(&judgement(5, 900.0, 0.5)));
    // The result file's verdict is the same rule.
    assert!(firm(6, false, FIRM_Q1) && firm(6, true, 0.0));
    assert!(!firm(6, false, 0.99 * FIRM_Q1) && !firm(5, true, 1.0));
    let enough = on_fingers(5, 5, by_friction_only(judgement(6, 1.5, ENOUGH_Q1)));
    assert!(
        enough.is_enough() && enough.holds(),
        "a grasp that is enough holds"
    );
}

#[test]
fn the_best_stage_end_is_kept_and_the_later_of_equals() {
    assert_eq!(best(&[]), None);
    let tied = judgement(6, 3.0, 0.1);
    let list = candidates(&[judgement(3, 0.0, 0.0), tied, judgement(6, 1.0, 0.2), tied]);
    assert_eq!(best(&list), Some(3));
    let list = candidates(&[judgement(6, 9.0, 0.1), judgement(2, 0.0, 0.0)]);
    assert_eq!(best(&list), Some(0));
}

/// The continuation is done once the best stage end is enough and one after it ranked no
/// higher (not while the best is the latest, nor while it is not enough), or once it has
/// stopped improving below the bar of the search's earlier approaches for `ABANDON_AFTER`
/// stage ends.
#[test]
fn the_continuation_is_done_when_the_judged_grasp_stops_improving() {
    let enough = judgement(6, 900.0, 0.3);
    let weaker = judgement(6, 900.0, 0.2);
    let short = judgement(5, 900.0, 0.5);
    let done = |list: &[Judgement], bar: Option<Judgement>| {
        continuation_done(&candidates(list), bar.as_ref())
    };
    assert!(!done(&[], None));
    assert!(!done(&[enough], None));
    assert!(done(&[enough, weaker], None));
    assert!(done(&[short, enough, short], None));
    assert!(!done(&[weaker, enough], None), "still improving");
    assert!(
        !done(&[enough, enough], None),
        "a tie keeps the later, which has none after it"
    );
    // Held by friction only: enough with Q1 from ENOUGH_Q1 up, not below.
    assert!(done(&[by_friction_only(enough), short], None));
    let friction_only = by_friction_only(judgement(6, 900.0, 0.9 * ENOUGH_Q1));
    assert!(!done(&[friction_only, short, short, short], None));
    // Below a bar: given up after ABANDON_AFTER stage ends without improvement.
    let bar = Some(enough);
    let mut stuck = vec![by_friction_only(judgement(6, 900.0, 0.8 * ENOUGH_Q1)); 1 + ABANDON_AFTER];
    stuck[0] = friction_only;
    assert!(done(&stuck, bar));
    assert!(!done(&stuck[..ABANDON_AFTER], bar));
    assert!(!done(&stuck, None), "no bar, no giving up");
    assert!(
        !done(&stuck, Some(short)),
        "a plan above the bar goes on until it is enough"
    );
    let mut rising = stuck.clone();
    rising.push(by_friction_only(judgement(6, 900.0, 0.95 * ENOUGH_Q1)));
    assert!(!done(&rising, bar), "it improved at its last stage end");
}

/// Ending the SQP early changes no stage end: the stopped plan's are
/// the first of the full plan's, to the bit (its last, the final closing, is the full plan's
/// stage end at the same iteration), and the grasp it keeps holds.
#[test]
fn a_plan_that_stops_early_judges_the_full_plans_first_stage_ends() {
    let plan_with = |stop: bool| {
        let mut scene = Scene::load(&common::repo().join("scenes/barrett_mug.toml")).unwrap();
        scene.search.approaches = 1;
        scene.refine.states = 0;
        scene.closing.stop_early = stop;
        let setup = Setup::load(scene).unwrap();
        plan(&setup, &Control::new(), &mut Silent).unwrap()
    };
    let (stopped, full) = (plan_with(true), plan_with(false));
    assert_eq!(stopped.status, "judged", "the mug's grasp holds early");
    assert_ne!(full.status, "judged");
    assert!(stopped.iterations < full.iterations);
    let stage_ends = |r: &grasp_viz::plan::report::PlanReport| {
        let s = r.selection.as_ref().expect("a selection section");
        let ends: Vec<String> = s
            .candidates
            .iter()
            .map(|c| serde_json::to_string(c).unwrap())
            .collect();
        (ends, s.chosen)
    };
    let ((stopped_ends, kept), (full_ends, _)) = (stage_ends(&stopped), stage_ends(&full));
    assert!(stopped_ends.len() < full_ends.len());
    assert_eq!(stopped_ends[..], full_ends[..stopped_ends.len()]);
    assert_eq!(
        stopped.selection.as_ref().unwrap().candidates[kept]
            .judgement
            .directions_held,
        6
    );
}

/// A short plan of the default scene through several alpha stages: every stage end is judged,
/// the result is the best of them, and its own evaluation agrees with the judgement it was
/// kept for.
#[test]
fn a_plan_reports_the_best_judged_stage_end() {
    let mut scene = Scene::load(&common::repo().join("scenes/barrett_mug.toml")).unwrap();
    scene.sampling.radius = 0.01;
    scene.solver.max_iterations = 24;
    scene.kernel.alpha_stage_iterations = 8;
    // The kept stage end is the result (no refinement moves it on).
    scene.refine.states = 0;
    let setup = Setup::load(scene).unwrap();
    let report = plan(&setup, &Control::new(), &mut Silent).unwrap();
    let selection = report.selection.as_ref().expect("a selection section");
    assert!(selection.candidates.len() >= 3, "one candidate per stage");
    let evaluation = report.evaluation.as_ref().unwrap();
    let judged = |c: &grasp_viz::plan::report::SelectionCandidate| Judgement {
        directions_held: c.judgement.directions_held,
        form_closure: c.judgement.form_closure,
        fingers_touching: c.judgement.fingers_touching,
        fingers: evaluation.fingers,
        weakest_multiple: c.judgement.weakest_multiple,
        q1: c.judgement.q1,
    };
    let chosen = &selection.candidates[selection.chosen];
    for c in &selection.candidates {
        assert!(
            !judged(c).better_than(&judged(chosen)),
            "{} directions on {} fingers (weakest {}) at alpha {} beat the kept grasp",
            c.judgement.directions_held,
            c.judgement.fingers_touching,
            c.judgement.weakest_multiple,
            c.alpha_m2
        );
    }
    let held = evaluation.hold.iter().filter(|h| h.holds).count();
    assert_eq!(held, chosen.judgement.directions_held);
    assert_eq!(evaluation.form_closure, chosen.judgement.form_closure);
    assert_eq!(
        evaluation.fingers_in_contact.len(),
        chosen.judgement.fingers_touching
    );
    assert_eq!(evaluation.q1, chosen.judgement.q1);
    assert_eq!(report.collision.max_penetration_m, 0.0);
    assert!(!report.collision.self_collision);
}

#[test]
fn keep_best_can_be_switched_off() {
    let path = common::repo().join("scenes/barrett_mug.toml");
    let text = std::fs::read_to_string(&path)
        .unwrap()
        .replace("\"../", &format!("\"{}/", common::repo().display()))
        + "\n[closing]\nkeep_best = false\n";
    let dir = tempfile::tempdir().unwrap();
    let copy = dir.path().join("mug.toml");
    std::fs::write(&copy, text).unwrap();
    let mut scene = Scene::load(&copy).unwrap();
    assert!(!scene.closing.keep_best);
    scene.sampling.radius = 0.015;
    scene.solver.max_iterations = 2;
    let report = plan(&Setup::load(scene).unwrap(), &Control::new(), &mut Silent).unwrap();
    assert!(report.selection.is_none());
}
