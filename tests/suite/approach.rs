//! The multi-start search: the hand's fingers read from its tree, the approaches made from the
//! scene's pose and from the object's principal axes, their scouts' ranking, and a plan that
//! tries them in turn.

use crate::common;

use grasp_viz::baselines::plan;
use grasp_viz::judge::{evaluate_grasp, EvaluationParams, Judgement};
use grasp_viz::model::kinematics::link_poses;
use grasp_viz::model::kinematics::Configuration;
use grasp_viz::model::mesh::PrincipalAxes;
use grasp_viz::model::robot::{Fingers, Robot};
use grasp_viz::model::scene::Scene;
use grasp_viz::model::scene::MAX_APPROACHES;
use grasp_viz::plan::approach::{along_axes, approaches, Approach};
use grasp_viz::plan::control::Control;
use grasp_viz::plan::iterate::Iterate;
use grasp_viz::plan::observer::{Silent, Sink};
use grasp_viz::plan::placement::hand_frame;
use grasp_viz::plan::scout::{planning_order, ranked, ranks_above};
use grasp_viz::plan::setup::Setup;
use nalgebra::{Unit, Vector3};

fn fingers_of(path: &std::path::Path) -> (Robot, Fingers) {
    let robot = Robot::load(path).unwrap_or_else(|e| panic!("{e}"));
    let fingers = Fingers::of(&robot);
    (robot, fingers)
}

fn finger_of<'a>(robot: &Robot, fingers: &'a Fingers, link: &str) -> Option<&'a str> {
    let l = robot
        .link_index(link)
        .unwrap_or_else(|| panic!("no link {link}"));
    fingers.of_link[l].map(|f| fingers.names[f].as_str())
}

#[test]
fn the_shipped_hands_have_their_fingers() {
    let (barrett, fingers) = fingers_of(&common::repo().join("robots/barrett/barrett.urdf"));
    assert_eq!(fingers.names, ["knuckle_1", "knuckle_2", "knuckle_3"]);
    assert_eq!(finger_of(&barrett, &fingers, "palm"), None);
    // knuckle_3 is bolted to the palm; the finger starts with it but it does not move.
    assert_eq!(finger_of(&barrett, &fingers, "knuckle_3"), None);
    assert_eq!(finger_of(&barrett, &fingers, "distal_3"), Some("knuckle_3"));
    assert_eq!(
        finger_of(&barrett, &fingers, "knuckle_1"),
        Some("knuckle_1")
    );

    for file in ["shadow_hand_right.urdf", "shadow_hand_right_coupled.urdf"] {
        let (shadow, fingers) = fingers_of(&common::repo().join("robots/shadow").join(file));
        assert_eq!(
            fingers.names,
            [
                "ffknuckle",
                "mfknuckle",
                "rfknuckle",
                "lfmetacarpal",
                "thbase"
            ],
            "{file}"
        );
        assert_eq!(finger_of(&shadow, &fingers, "palm"), None);
        assert_eq!(
            finger_of(&shadow, &fingers, "lfdistal"),
            Some("lfmetacarpal")
        );
        assert_eq!(finger_of(&shadow, &fingers, "thtip"), Some("thbase"));
        let touching = fingers.touching(
            ["palm", "ffdistal", "ffmiddle", "thhub"]
                .iter()
                .map(|l| shadow.link_index(l).unwrap()),
        );
        assert_eq!(touching, ["ffknuckle", "thbase"]);
    }
}

/// Below a wrist, the palm is where the fingers branch, not the forearm; links fixed to the
/// palm (the fixture's `imu`, `ee_link`) belong to no finger.
#[test]
fn the_fixture_hands_have_their_fingers() {
    if let Some(path) = common::fixture("shadow_hand_dexurdf/shadow_hand_right.urdf") {
        let (shadow, fingers) = fingers_of(&path);
        assert_eq!(fingers.names.len(), 5, "{:?}", fingers.names);
        for link in ["forearm", "wrist", "palm", "imu"] {
            assert_eq!(finger_of(&shadow, &fingers, link), None, "{link}");
        }
        assert_eq!(finger_of(&shadow, &fingers, "mfdistal"), Some("mfknuckle"));
    }
    if let Some(path) = common::fixture("barrett_bh282_robotnik/bh282.urdf") {
        let (_, fingers) = fingers_of(&path);
        assert_eq!(fingers.names.len(), 3, "{:?}", fingers.names);
    }
}

fn load_setup(scene: &str, radius: f64) -> Setup {
    let mut scene = Scene::load(&common::repo().join("scenes").join(scene)).unwrap();
    scene.sampling.radius = radius;
    Setup::load(scene).unwrap()
}

/// Asserts that approach `a` of `scene` starts collision-free with the scene pose's clearance
/// (to the placement's 2%) and the scene's joints.
fn starts_at_the_scenes_gap(setup: &Setup, a: &Approach, scene: &str) {
    let gap = setup.initial_clearance.0;
    let clearance = setup
        .object_shape
        .hand_clearance(&setup.robot, &link_poses(&setup.robot, &a.initial));
    assert!(
        clearance.iter().flatten().all(|c| !c.intersects),
        "{scene}: {}",
        a.label
    );
    let closest = clearance
        .iter()
        .flatten()
        .map(|c| c.distance)
        .fold(f64::INFINITY, f64::min);
    assert!(
        closest >= gap * (1.0 - 1e-9) && closest <= gap * 1.03 + 1e-4,
        "{scene}, {}: closest link {closest} m, the scene's {gap} m",
        a.label
    );
    assert_eq!(a.initial.q, setup.initial.q);
}

/// Every approach starts collision-free with the scene pose's clearance (to the placement's
/// 2%), the joints of the scene, the first being the scene's pose itself.
#[test]
fn approaches_start_clear_at_the_scenes_gap() {
    for scene in [
        "barrett_mug.toml",
        "shadow_banana.toml",
        "barrett_torus.toml",
    ] {
        let setup = load_setup(scene, 0.01);
        let list = approaches(
            &setup.robot,
            &setup.object_shape,
            setup.scene.object.size,
            &setup.initial,
            MAX_APPROACHES,
        );
        assert!(
            list.len() >= MAX_APPROACHES - 1,
            "{scene}: {} approaches",
            list.len()
        );
        assert_eq!(list[0].initial, setup.initial);
        for a in &list {
            starts_at_the_scenes_gap(&setup, a, scene);
        }
        let distinct = list.iter().filter(|a| a.initial.base != setup.initial.base);
        assert_eq!(distinct.count(), list.len() - 1, "{scene}");
        let two = approaches(
            &setup.robot,
            &setup.object_shape,
            setup.scene.object.size,
            &setup.initial,
            2,
        );
        assert_eq!(two[..], list[..2]);
    }
}

/// Short plans with open fingers (no closing stage) hold nothing; an exhaustive search tries
/// every approach, reports each (the scouted ones with their scouts), keeps the best judged,
/// and numbers the iterates on through the approaches.
#[test]
fn the_search_plans_each_approach_and_keeps_the_best() {
    let mut setup = load_setup("barrett_torus.toml", 0.012);
    setup.scene.search.approaches = 3;
    setup.scene.search.exhaustive = true;
    setup.params.max_iterations = 6;
    setup.params.closing = None;
    // The search itself: the refinement after it would move the kept grasp.
    setup.scene.refine.states = 0;
    let mut numbers = Vec::new();
    let report = plan(
        &setup,
        &Control::new(),
        &mut Sink::every(|it: &Iterate| numbers.push(it.iteration)),
    )
    .unwrap();
    let search = report.search.as_ref().expect("a search section");
    assert_eq!(search.approaches.len(), 3);
    assert_eq!(search.approaches[0].approach, "the scene's pose");
    // Every approach names the joints it started from: the scene's, but a pinch's own.
    let scene_joints = grasp_viz::plan::report::joint_values(&setup.robot, &setup.initial.q);
    for a in &search.approaches {
        assert_eq!(
            a.initial_joints.keys().collect::<Vec<_>>(),
            scene_joints.keys().collect::<Vec<_>>()
        );
        if !a.approach.starts_with("a pinch") {
            assert_eq!(a.initial_joints, scene_joints, "{}", a.approach);
        }
    }
    let total: usize = search.approaches.iter().map(|a| a.iterations).sum();
    assert_eq!(report.iterations, total);
    assert!(numbers.windows(2).all(|w| w[1] == w[0] + 1), "{numbers:?}");
    let chosen = &search.approaches[search.chosen];
    let evaluation = report.evaluation.as_ref().unwrap();
    assert_eq!(
        evaluation.directions_held(),
        chosen.judgement.directions_held
    );
    assert_eq!(
        evaluation.fingers_in_contact.len(),
        chosen.judgement.fingers_touching
    );
    for a in &search.approaches {
        assert!(a.judgement.directions_held <= chosen.judgement.directions_held);
    }
    // The open hands of six iterations hold nothing; the scouts close the fingers, and an
    // approach keeps its scout's grasp when that ranks higher.
    assert!(search.scouted >= search.approaches.len() - 1);
    assert!(search.approaches[0].scout.is_none());
    assert_eq!(search.approaches[0].kept, "plan");
    for a in &search.approaches[1..] {
        let scout = a.scout.as_ref().expect("a scouted approach");
        let json = serde_json::to_string;
        match a.kept {
            "scout" => assert_eq!(json(scout).unwrap(), json(&a.judgement).unwrap()),
            kept => assert_eq!(kept, "plan"),
        }
    }
    assert!(
        search.approaches.iter().any(|a| a.kept == "scout"),
        "no scout's closed grasp ranked above an open hand's"
    );
    if chosen.kept == "scout" {
        assert!(
            report.selection.is_none(),
            "a stage end is kept, not the scout"
        );
    }

    setup.scene.search.approaches = 1;
    let single = plan(&setup, &Control::new(), &mut Silent).unwrap();
    assert!(single.search.is_none());
    assert_eq!(single.iterations, search.approaches[0].iterations);
}

/// On the default scene the first approach's grasp is enough (all six directions, form
/// closure, two of three fingers or more), so the search stops there; an exhaustive search
/// plans the next approach too, the first exactly as before, and keeps a grasp as good.
#[test]
fn an_exhaustive_search_goes_on_past_a_grasp_that_is_enough() {
    let mut setup = load_setup("barrett_mug.toml", 0.01);
    setup.scene.search.approaches = 2;
    setup.scene.refine.states = 0;
    let stopping = plan(&setup, &Control::new(), &mut Silent).unwrap();
    let stopping = stopping.search.expect("a search section");
    assert_eq!(stopping.approaches.len(), 1);
    let first = &stopping.approaches[0].judgement;
    assert!(
        first.directions_held == 6 && first.form_closure && first.fingers_touching >= 2,
        "the first grasp is not enough: {}",
        serde_json::to_string(first).unwrap()
    );

    setup.scene.search.exhaustive = true;
    let all = plan(&setup, &Control::new(), &mut Silent).unwrap();
    let all = all.search.expect("a search section");
    assert_eq!(all.approaches.len(), 2);
    let json = |a: &grasp_viz::plan::report::SearchApproach| serde_json::to_string(a).unwrap();
    assert_eq!(json(&all.approaches[0]), json(&stopping.approaches[0]));
    let chosen = &all.approaches[all.chosen].judgement;
    assert_eq!(chosen.directions_held, 6);
    assert!(chosen.form_closure);
}

/// The hand along the object's principal axes: every pose clear of the object at the scene
/// pose's gap, with the scene's joints, its approach axis along a principal axis and its
/// spread axis along another.
#[test]
fn the_hand_along_the_principal_axes_starts_clear_at_the_scenes_gap() {
    for scene in ["barrett_mug.toml", "shadow_banana.toml"] {
        let setup = load_setup(scene, 0.01);
        let axes = PrincipalAxes::of(&setup.object_samples.points).unwrap();
        let list = along_axes(
            &setup.robot,
            &setup.object_shape,
            setup.scene.object.size,
            &axes,
            &setup.initial,
        );
        assert!(
            list.len() >= 20 && list.len() <= 24,
            "{scene}: {}",
            list.len()
        );
        let hand = hand_frame(&setup.robot, &setup.initial.q).unwrap();
        for a in &list {
            starts_at_the_scenes_gap(&setup, a, scene);
            assert!(a.scout.is_none());
            let along = |v: &Unit<Vector3<f64>>| {
                let turned = a.initial.base.rotation * v.into_inner();
                axes.axes
                    .iter()
                    .position(|e| (e.dot(&turned).abs() - 1.0).abs() < 1e-9)
            };
            let (d, s) = (along(&hand.approach), along(&hand.spread));
            assert!(d.is_some() && s.is_some() && d != s, "{scene}: {}", a.label);
        }
        let labels: std::collections::BTreeSet<&str> =
            list.iter().map(|a| a.label.as_str()).collect();
        assert_eq!(labels.len(), list.len(), "{scene}: labels repeat");
    }
}

/// The scouts rank the candidates best first (no later one ranks above an earlier), with no
/// pose twice, and alike whether they run on one thread or on rayon's pool.
#[test]
fn the_scouts_rank_the_candidates_alike_on_one_thread_and_on_the_pool() {
    let setup = load_setup("barrett_torus.toml", 0.012);
    let judge = |cfg: &Configuration| {
        evaluate_grasp(
            &setup.robot,
            &setup.object,
            cfg,
            &EvaluationParams::from_scene(&setup.scene),
        )
        .map(|e| e.judgement())
        .unwrap_or(Judgement::NOTHING)
    };
    let candidates = || {
        let mut list = approaches(
            &setup.robot,
            &setup.object_shape,
            setup.scene.object.size,
            &setup.initial,
            MAX_APPROACHES,
        );
        list.remove(0);
        let axes = PrincipalAxes::of(&setup.object_samples.points).unwrap();
        list.extend(along_axes(
            &setup.robot,
            &setup.object_shape,
            setup.scene.object.size,
            &axes,
            &setup.initial,
        ));
        list
    };
    let alone = ranked(&setup, &judge, candidates(), usize::MAX);
    let pooled = rayon::join(|| ranked(&setup, &judge, candidates(), usize::MAX), || ()).0;
    assert_eq!(alone, pooled);
    assert_eq!(alone.scouted, alone.best.len());
    let alone = alone.best;
    assert!(alone.len() > 10 && alone.len() <= candidates().len());
    let scout =
        |a: &grasp_viz::plan::approach::Approach| a.scout.as_ref().expect("scouted").judgement;
    for (i, a) in alone.iter().enumerate() {
        for b in &alone[i + 1..] {
            assert!(
                !ranks_above(&scout(b), &scout(a)),
                "{} above {}",
                b.label,
                a.label
            );
            let (p, q) = (&a.initial.base, &b.initial.base);
            let apart = p.rotation.angle_to(&q.rotation) > 1e-3
                || (p.translation.vector - q.translation.vector).norm() > 1e-3;
            assert!(apart, "{} and {} are one pose", a.label, b.label);
        }
    }
    assert!(
        scout(&alone[0]).directions_held > 0,
        "no scout of the torus holds"
    );
}

/// The first eight approaches of the ranking are those of the ranking of every scout, also
/// when the scouts that do not wrap the hand round the object are not judged (the Shadow
/// Hand's wine glass and banana: more than eight of the 32 scouts envelop, some do not).
#[test]
fn the_first_approaches_are_the_full_rankings_when_the_others_are_not_judged() {
    for scene in ["shadow_wine_glass.toml", "shadow_banana.toml"] {
        let setup = load_setup(scene, 0.008);
        let params = EvaluationParams::from_scene(&setup.scene);
        let judge = |cfg: &Configuration| {
            evaluate_grasp(&setup.robot, &setup.object, cfg, &params)
                .map(|e| e.judgement())
                .unwrap_or(Judgement::NOTHING)
        };
        let candidates = || {
            let axes = PrincipalAxes::of(&setup.object_samples.points).unwrap();
            let size = setup.scene.object.size;
            let mut list = approaches(
                &setup.robot,
                &setup.object_shape,
                size,
                &setup.initial,
                MAX_APPROACHES,
            );
            list.remove(0);
            list.extend(along_axes(
                &setup.robot,
                &setup.object_shape,
                size,
                &axes,
                &setup.initial,
            ));
            list
        };
        let every = ranked(&setup, &judge, candidates(), usize::MAX);
        let first = ranked(&setup, &judge, candidates(), 8);
        let judgement = |a: &Approach| a.scout.as_ref().expect("scouted").judgement;
        let enveloping = every.best.iter().filter(|a| judgement(a).envelops());
        assert!(
            enveloping.count() >= 8,
            "{scene}: too few enveloping scouts"
        );
        assert!(
            every.best.iter().any(|a| !judgement(a).envelops()),
            "{scene}: every scout envelops, none is left out"
        );
        assert_eq!(first.scouted, every.scouted, "{scene}");
        assert_eq!(first.best, every.best[..8], "{scene}");
    }
}

/// A scout's judgement: `held` directions on `touching` of five fingers, Q1 `q1`.
fn judged(held: usize, touching: usize, q1: f64) -> Judgement {
    Judgement {
        directions_held: held,
        form_closure: false,
        fingers_touching: touching,
        fingers: 5,
        weakest_multiple: if held == 6 { 2.0 } else { 0.0 },
        q1,
    }
}

#[test]
fn scouts_that_hold_come_first_when_no_enveloping_scout_holds() {
    let order = |scouts: &[(usize, usize, f64)]| {
        let judgements: Vec<Judgement> = scouts.iter().map(|&(h, t, q)| judged(h, t, q)).collect();
        planning_order(&judgements)
    };
    // Every enveloping scout holds nothing (the Inspire Hand's mug): the one that holds a
    // direction on three fingers is planned first, the others by envelopment after it.
    let none_wrap_and_hold = [(0, 4, 0.0), (0, 3, 0.0), (1, 3, 0.0), (0, 5, 0.0)];
    assert_eq!(order(&none_wrap_and_hold), vec![2, 0, 3, 1]);
    // An enveloping scout holds something: envelopment first, as `ranks_above` orders.
    let one_wraps_and_holds = [(1, 3, 0.0), (0, 4, 0.0), (1, 4, 0.0), (6, 3, 0.2)];
    assert_eq!(order(&one_wraps_and_holds), vec![2, 1, 3, 0]);
    let j = |i: usize| {
        let (h, t, q) = one_wraps_and_holds[i];
        judged(h, t, q)
    };
    assert!(ranks_above(&j(2), &j(1)) && ranks_above(&j(1), &j(3)) && ranks_above(&j(3), &j(0)));
    // Equals keep their order.
    assert_eq!(order(&[(0, 2, 0.0); 3]), vec![0, 1, 2]);
    assert!(order(&[]).is_empty());
}

/// A pinch puts the object between the thumb's tip and the other fingers' tips: along the
/// pinch's principal axis the thumb tip's hull lies wholly beyond one face of the object and
/// the other tips' beyond the other, with no two links meeting and every link at the scene's
/// gap from the object (the Barrett's mug, the Shadow Hand's duck and the coupled Shadow's
/// gear, thin along one axis).
#[test]
fn a_pinch_puts_the_object_between_the_thumb_and_the_fingers() {
    use grasp_viz::plan::closing::{Closer, ClosingSettings};
    use grasp_viz::plan::pinch::{pinches, MARGIN};
    for (scene, thumb_tip, tips) in [
        (
            "barrett_mug.toml",
            "distal_3",
            &["distal_1", "distal_2"][..],
        ),
        (
            "shadow_duck.toml",
            "thdistal",
            &["ffdistal", "mfdistal", "rfdistal", "lfdistal"][..],
        ),
        (
            "shadow_gear.toml",
            "thdistal",
            &["ffdistal", "mfdistal", "rfdistal", "lfdistal"][..],
        ),
    ] {
        let setup = load_setup(scene, 0.01);
        let robot = &setup.robot;
        let axes = PrincipalAxes::of(&setup.object_samples.points).unwrap();
        let closer = Closer::new(
            robot,
            &setup.object_shape,
            &setup.meeting_pairs,
            ClosingSettings::of(&setup.scene.closing),
        );
        let list = pinches(
            robot,
            &setup.object_shape,
            setup.scene.object.size,
            &setup.object_samples.points,
            &axes,
            &setup.initial,
            |poses| closer.links_meet(poses),
        );
        assert!(
            !list.is_empty() && list.len() <= 12,
            "{scene}: {}",
            list.len()
        );
        let labels: std::collections::BTreeSet<&str> =
            list.iter().map(|a| a.label.as_str()).collect();
        assert_eq!(labels.len(), list.len(), "{scene}: labels repeat");
        let hull_points = |cfg: &Configuration, name: &str| {
            let l = robot.link_index(name).unwrap();
            let pose = link_poses(robot, cfg)[l];
            let hull = robot.links[l].hull.as_ref().unwrap();
            hull.mesh
                .vertices
                .iter()
                .map(|v| pose * v)
                .collect::<Vec<_>>()
        };
        for a in &list {
            assert!(closer.is_free(&a.initial), "{scene}, {}", a.label);
            let clearance = setup
                .object_shape
                .hand_clearance(robot, &link_poses(robot, &a.initial));
            let closest = clearance
                .iter()
                .flatten()
                .map(|c| c.distance)
                .fold(f64::INFINITY, f64::min);
            let gap = setup.initial_clearance.0;
            assert!(
                closest >= gap * (1.0 - 1e-9) && closest <= gap * 1.03 + 1e-4,
                "{scene}, {}: closest link {closest} m, the scene's {gap} m",
                a.label
            );
            // The pinch's axis: the principal axis named in the label.
            let i = ["shortest", "middle", "longest"]
                .iter()
                .position(|n| a.label.contains(&format!("across the {n} axis")))
                .unwrap();
            let axis = axes.axes[i];
            let span = |points: &[nalgebra::Point3<f64>]| {
                points
                    .iter()
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                        let s = axis.dot(&p.coords);
                        (lo.min(s), hi.max(s))
                    })
            };
            let object = span(&setup.object_samples.points);
            let thumb = span(&hull_points(&a.initial, thumb_tip));
            let fingers: Vec<_> = tips
                .iter()
                .flat_map(|t| hull_points(&a.initial, t))
                .collect();
            let fingers = span(&fingers);
            let (below, above) = if thumb.1 <= object.0 {
                (thumb, fingers)
            } else {
                (fingers, thumb)
            };
            let slack = 0.5 * MARGIN;
            assert!(
                below.1 <= object.0 + slack && above.0 >= object.1 - slack,
                "{scene}, {}: tips {below:?} and {above:?} about the object's {object:?}",
                a.label
            );
        }
    }
}
