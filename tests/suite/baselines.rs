//! The paper's two baselines in the same tool: the scene's `method` field, the closeness energy
//! (its Jacobian against central differences, a short plan), the annealing over eigengrasps
//! (its posture file, a short run), and a batch over several methods.

use crate::common;

use std::path::{Path, PathBuf};

use grasp_viz::baselines::closeness::Closeness;
use grasp_viz::baselines::plan;
use grasp_viz::commands::summary;
use grasp_viz::commands::Overrides;
use grasp_viz::ipcc::problem::Objective;
use grasp_viz::model::collision::ObjectShape;
use grasp_viz::model::kinematics::{link_jacobians, Configuration};
use grasp_viz::model::robot::posture::PostureSpace;
use grasp_viz::model::robot::Robot;
use grasp_viz::model::scene::{PlanMethod, Scene};
use grasp_viz::plan::control::Control;
use grasp_viz::plan::observer::Silent;
use grasp_viz::plan::report::PlanReport;
use grasp_viz::plan::setup::Setup;
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};

/// A scene text beside the bundled scenes (so its relative paths resolve) with `extra` lines.
fn parse(extra: &str) -> Result<Scene, grasp_viz::model::scene::SceneError> {
    let path = common::repo().join("scenes/barrett_mug.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    // Top-level keys go before the first table.
    Scene::parse(&format!("{extra}\n{text}"), &path)
}

#[test]
fn the_method_field_defaults_to_ipcc_and_names_the_valid_values() {
    assert_eq!(parse("").unwrap().method, PlanMethod::Ipcc);
    for method in PlanMethod::ALL {
        let scene = parse(&format!("method = \"{method}\"")).unwrap();
        assert_eq!(scene.method, method);
    }
    let msg = parse("method = \"simplex\"").unwrap_err().to_string();
    for part in [
        "barrett_mug.toml",
        "`method`",
        "simplex",
        "ipcc, closeness, anneal",
    ] {
        assert!(msg.contains(part), "{part} missing from: {msg}");
    }
    let scene = parse("").unwrap();
    let text = std::fs::read_to_string(&scene.path).unwrap();
    let with = |table: &str| Scene::parse(&format!("{text}\n[anneal]\n{table}\n"), &scene.path);
    let anneal = with("states = 7\ncooling = 0.5").unwrap().anneal;
    assert_eq!((anneal.states, anneal.cooling), (7, 0.5));
    let msg = with("cooling = 1.5").unwrap_err().to_string();
    assert!(msg.contains("anneal.cooling"), "{msg}");
    let msg = with("states = 0").unwrap_err().to_string();
    assert!(msg.contains("anneal.states"), "{msg}");
}

#[test]
fn closeness_jacobian_matches_finite_differences() {
    let robot = Robot::load(&common::repo().join("robots/barrett/barrett.urdf")).unwrap();
    let hand = robot.sample_hulls(0.01, 3).unwrap();
    // A convex object: every point outside has one closest surface point, so the energy is
    // differentiable at every configuration with the hand outside.
    let object = common::box_mesh(
        Point3::new(-0.03, -0.04, -0.05),
        Point3::new(0.03, 0.04, 0.02),
    );
    let shape = ObjectShape::new(&object).unwrap();
    let mut closeness = Closeness::new(&robot, &shape, &hand, &[], 0.005, 0.06);
    let mut energy = |cfg: &Configuration| {
        let (poses, jacobians) = link_jacobians(&robot, cfg);
        let (g, state) = closeness.evaluate(&poses);
        (g[0], closeness.jacobian(&state, &jacobians))
    };
    let mut rng = common::TestRng::new(5);
    for _ in 0..3 {
        let cfg = Configuration {
            base: Isometry3::from_parts(
                Translation3::new(rng.range(-0.02, 0.02), rng.range(-0.02, 0.02), -0.16),
                UnitQuaternion::from_scaled_axis(Vector3::new(
                    rng.range(-0.3, 0.3),
                    rng.range(-0.3, 0.3),
                    rng.range(-0.3, 0.3),
                )),
            ),
            q: robot
                .dofs
                .iter()
                .map(|d| rng.range(d.lower, d.upper.min(1.5)))
                .collect(),
        };
        let (g, jacobian) = energy(&cfg);
        assert!(g < 0.0 && g.is_finite(), "G_1 = -E < 0: {g}");
        let scale = jacobian.amax();
        assert!(scale > 0.0);
        let h = 1e-6;
        for k in 0..cfg.dimension() {
            let mut delta = vec![0.0; cfg.dimension()];
            delta[k] = h;
            let plus = energy(&cfg.step(&delta)).0;
            delta[k] = -h;
            let minus = energy(&cfg.step(&delta)).0;
            let fd = (plus - minus) / (2.0 * h);
            let err = (fd - jacobian[(0, k)]).abs();
            assert!(
                err <= 1e-6 * scale,
                "dG_1/dtheta_{k}: analytic {} vs fd {fd} (scale {scale})",
                jacobian[(0, k)]
            );
        }
    }
}

/// The default scene, coarse, by `method` with `change` applied.
fn default_scene(method: PlanMethod, change: impl Fn(&mut Scene)) -> Setup {
    let mut scene = Scene::load(&common::repo().join("scenes/barrett_mug.toml")).unwrap();
    scene.sampling.radius = 0.012;
    scene.method = method;
    change(&mut scene);
    Setup::load(scene).unwrap()
}

/// The result file without its timings, the only thing allowed to differ between runs.
fn without_timing(report: &PlanReport) -> String {
    let mut v: serde_json::Value = serde_json::from_str(&report.to_json()).unwrap();
    v.as_object_mut().unwrap().remove("timing");
    v.to_string()
}

/// Plans twice: the results agree bit for bit, are collision-free, and name their method.
fn deterministic_and_free(setup: &Setup) -> PlanReport {
    let run = || plan(setup, &Control::new(), &mut Silent).unwrap();
    let (first, second) = (run(), run());
    assert_eq!(without_timing(&first), without_timing(&second));
    assert_eq!(first.method, setup.scene.method.name());
    assert_eq!(first.collision.max_penetration_m, 0.0);
    assert!(!first.collision.self_collision);
    assert!(first.evaluation.is_some(), "{:?}", first.evaluation_error);
    // Q_inf is measured at the ends as for IPCC: the paper's units, positive near the object.
    assert!(first.q_inf.initial > 0.0 && first.q_inf.final_ > 0.0);
    first
}

#[test]
fn a_short_closeness_plan_is_collision_free_and_deterministic() {
    let setup = default_scene(PlanMethod::Closeness, |s| {
        s.solver.max_iterations = 4;
        s.search.approaches = 1;
    });
    let report = deterministic_and_free(&setup);
    assert_eq!(report.iterations, 4);
    assert!(report.closing.is_some(), "the closing stage runs");
    assert!(report.kernel.stages.iter().all(|s| s.method == "closeness"));
}

#[test]
fn a_short_annealing_is_collision_free_and_deterministic() {
    let setup = default_scene(PlanMethod::Anneal, |s| s.anneal.states = 4);
    let report = deterministic_and_free(&setup);
    assert_eq!(
        (report.iterations, report.status.as_str()),
        (4, "max_iterations")
    );
    // The grasp is closed onto the object: some link touches.
    assert!(!report.contact.links.is_empty());
}

#[test]
fn the_posture_space_is_the_eigengrasp_file_or_the_joints() {
    let barrett = Robot::load(&common::repo().join("robots/barrett/barrett.urdf")).unwrap();
    let space = PostureSpace::for_robot(&barrett).unwrap();
    assert!(space.source.is_some(), "robots/barrett/eigengrasps.toml");
    assert_eq!(space.dimension(), 2);
    // A posture of the subspace (inside the bounds) is found again from its joint values.
    let q = space.posture(&barrett, &[0.3, 1.1]);
    let a = space.amplitudes(&q);
    assert!(
        (a[0] - 0.3).abs() < 1e-12 && (a[1] - 1.1).abs() < 1e-12,
        "{a:?}"
    );

    for urdf in ["shadow_hand_right_coupled.urdf", "shadow_hand_right.urdf"] {
        let shadow = Robot::load(&common::repo().join("robots/shadow").join(urdf)).unwrap();
        assert_eq!(
            PostureSpace::for_robot(&shadow).unwrap().dimension(),
            2,
            "{urdf}"
        );
    }

    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("eigengrasps.toml");
    std::fs::write(&file, "[[eigengrasp]]\nflex_9 = 1.0\n").unwrap();
    let msg = PostureSpace::load(&barrett, &file).unwrap_err().to_string();
    for part in [
        "eigengrasps.toml",
        "eigengrasp[0].flex_9",
        "spread_1, flex_1",
    ] {
        assert!(msg.contains(part), "{part} missing from: {msg}");
    }
    let joints = PostureSpace::joints(&barrett);
    assert_eq!(joints.dimension(), barrett.dofs.len());
    assert_eq!(
        joints.posture(&barrett, &[0.1, 0.2, 0.3, 0.4]),
        [0.1, 0.2, 0.3, 0.4]
    );
}

/// Without an eigengrasp file the posture space is the hand's closing synergy (every joint
/// toward its far limit, one unit direction), then each joint on its own.
#[test]
fn a_hand_without_eigengrasps_gets_its_closing_synergy_first() {
    let barrett = Robot::load(&common::repo().join("robots/barrett/barrett.urdf")).unwrap();
    let space = PostureSpace::derived(&barrett);
    assert_eq!(space.dimension(), barrett.dofs.len() + 1);
    assert_eq!(space.mean, barrett.default_dofs());
    let synergy = &space.directions[0];
    let norm = synergy.iter().map(|v| v * v).sum::<f64>().sqrt();
    assert!((norm - 1.0).abs() < 1e-12);
    for (d, w) in barrett.dofs.iter().zip(synergy) {
        let toward = d.far_limit(d.default_value()) - d.default_value();
        assert!(
            w * toward >= 0.0 && (toward == 0.0) == (*w == 0.0),
            "{}: {w}",
            d.name
        );
    }
    // A positive amplitude closes every joint at once, a negative one is clamped open.
    let closed = space.posture(&barrett, &[0.5, 0.0, 0.0, 0.0, 0.0]);
    let flexing = barrett
        .dofs
        .iter()
        .zip(&closed)
        .filter(|(d, q)| **q > d.default_value());
    assert!(flexing.count() >= 3, "{closed:?}");
}

/// The torus scene with absolute paths and a tiny annealing budget, in `dir`.
fn torus_scene(dir: &Path) -> PathBuf {
    let repo = common::repo();
    let text = std::fs::read_to_string(repo.join("scenes/barrett_torus.toml")).unwrap();
    let path = dir.join("barrett_torus.toml");
    let text = text.replace("\"../", &format!("\"{}/", repo.display()));
    std::fs::write(&path, text + "\n[anneal]\nstates = 3\n").unwrap();
    path
}

#[test]
fn a_batch_over_several_methods_writes_a_result_per_method() {
    let dir = tempfile::tempdir().unwrap();
    let scene = torus_scene(dir.path());
    let out = dir.path().join("out");
    let result = std::process::Command::new(env!("CARGO_BIN_EXE_grasp-viz"))
        .arg("batch")
        .arg(&scene)
        .args(["--methods", "ipcc,closeness,anneal"])
        .args([
            "--radius",
            "0.012",
            "--max-iters",
            "2",
            "--jobs",
            "2",
            "--out",
        ])
        .arg(&out)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&result.stderr);
    assert_eq!(result.status.code(), Some(0), "{stderr}");
    let rows = summary::summarize(std::slice::from_ref(&out)).unwrap();
    let got: Vec<(&str, &str)> = rows
        .iter()
        .map(|r| (r.scene.as_str(), r.method.as_str()))
        .collect();
    assert_eq!(
        got,
        [
            ("barrett_torus.anneal", "anneal"),
            ("barrett_torus.closeness", "closeness"),
            ("barrett_torus.ipcc", "ipcc"),
        ]
    );
    for method in PlanMethod::ALL {
        assert!(out
            .join(format!("barrett_torus.{method}.result.json"))
            .is_file());
    }
    let csv = std::fs::read_to_string(out.join("summary.csv")).unwrap();
    assert!(csv.starts_with("scene,object,hand,method,status,"), "{csv}");
    assert!(csv.contains(",closeness,"), "{csv}");
    let md = std::fs::read_to_string(out.join("summary.md")).unwrap();
    assert!(
        md.contains("| hand | method | status |") && md.contains("| anneal |"),
        "{md}"
    );

    // One method keeps the scene's own name (an earlier batch's results are found again),
    // and a result file from before the baselines, without `method`, counts as IPCC's.
    let single = grasp_viz::commands::batch::jobs(
        std::slice::from_ref(&scene),
        &Overrides::default(),
        &[PlanMethod::Anneal],
    );
    assert_eq!(single[0].name, "barrett_torus");
    assert_eq!(single[0].overrides.method, Some(PlanMethod::Anneal));
    let old = dir.path().join("old");
    std::fs::create_dir_all(&old).unwrap();
    let text = std::fs::read_to_string(out.join("barrett_torus.ipcc.result.json")).unwrap();
    let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
    v.as_object_mut().unwrap().remove("method");
    std::fs::write(old.join("barrett_torus.result.json"), v.to_string()).unwrap();
    assert_eq!(summary::summarize(&[old]).unwrap()[0].method, "ipcc");
}
