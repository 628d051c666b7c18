//! The refinement's screen ([`grasp_viz::judge::screen`]) against the whole evaluation: on
//! grasps near a good one (the pinned mug grasp, moved by a few millimetres and hundredths of
//! a radian), it never turns away a grasp that ranks above the bar, it returns the whole
//! evaluation of those it does not turn away, and it spares the hull of some.

use crate::common::{repo, TestRng};

use grasp_viz::judge::evaluate_grasp;
use grasp_viz::judge::q1::{epsilon_and_probes, upper_bound};
use grasp_viz::judge::result_file::GraspFile;
use grasp_viz::judge::screen::{evaluate_against, Screened};
use nalgebra::Vector6;

#[test]
fn the_screen_turns_away_only_grasps_that_rank_no_higher_than_the_bar() {
    // The pinned result names its files from `<repo>`.
    let dir = tempfile::tempdir().unwrap();
    let pinned = std::fs::read_to_string(repo().join("tests/golden/barrett_mug.r10.i40.json"))
        .unwrap()
        .replace("<repo>", &repo().display().to_string());
    let file = dir.path().join("mug.result.json");
    std::fs::write(&file, pinned).unwrap();
    let grasp = GraspFile::load(&file).unwrap();
    let params = grasp.default_params();
    let bar = grasp.evaluate(&params).unwrap();
    assert!(
        !bar.q1_probes.is_empty(),
        "a grasp in force closure has facets"
    );
    let mut rng = TestRng::new(7);
    let (mut below, mut above) = (0, 0);
    for _ in 0..24 {
        let delta: Vec<f64> = (0..grasp.configuration.dimension())
            .map(|k| {
                let scale = if k < 3 { 0.002 } else { 0.02 };
                rng.range(-scale, scale)
            })
            .collect();
        let cfg = grasp.configuration.step(&delta);
        let full = evaluate_grasp(&grasp.robot, &grasp.object, &cfg, &params).unwrap();
        let screened = evaluate_against(
            &grasp.robot,
            &grasp.object,
            &cfg,
            &params,
            &bar.judgement(),
            &bar.q1_probes,
        )
        .unwrap();
        match screened {
            Screened::Below => {
                below += 1;
                assert!(
                    !full.judgement().better_than(&bar.judgement()),
                    "turned away a grasp above the bar: {:?} against {:?}",
                    full.judgement(),
                    bar.judgement()
                );
            }
            Screened::Evaluated(evaluation) => {
                above += 1;
                assert_eq!(*evaluation, full);
            }
        }
    }
    assert!(
        below > 0,
        "the screen spared no evaluation ({above} evaluated)"
    );
}

#[test]
fn the_upper_bound_bounds_q1_and_meets_it_along_its_own_facets() {
    let mut rng = TestRng::new(3);
    for trial in 0..20 {
        let wrenches: Vec<Vector6<f64>> = (0..60)
            .map(|_| Vector6::from_fn(|_, _| rng.range(-1.0, 1.0)))
            .collect();
        let (q1, probes) = epsilon_and_probes(&wrenches).unwrap();
        let own = upper_bound(&wrenches, &probes);
        assert!(
            own >= q1 - 1e-9 && own <= q1 + 1e-9,
            "trial {trial}: {own} vs {q1}"
        );
        // Moved a little, the set's Q1 stays below the bound the old facets give.
        let moved: Vec<Vector6<f64>> = wrenches
            .iter()
            .map(|w| w + Vector6::from_fn(|_, _| rng.range(-0.05, 0.05)))
            .collect();
        let (q1_moved, _) = epsilon_and_probes(&moved).unwrap();
        assert!(
            upper_bound(&moved, &probes) >= q1_moved - 1e-9,
            "trial {trial}"
        );
    }
}
