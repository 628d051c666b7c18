//! The planner end to end: collision-free iterates, a touching grasp on the default scene,
//! determinism, interruption, and the result file.

use crate::common;

use grasp_viz::baselines::plan;
use grasp_viz::model::robot::Fingers;
use grasp_viz::model::scene::{Scene, DEFAULT_APPROACHES};
use grasp_viz::plan::control::Control;
use grasp_viz::plan::iterate::Iterate;
use grasp_viz::plan::observer::{Silent, Sink};
use grasp_viz::plan::setup::Setup;

fn setup(scene: &str, radius: f64, iterations: usize) -> Setup {
    let mut scene = Scene::load(&common::repo().join("scenes").join(scene)).unwrap();
    scene.sampling.radius = radius;
    scene.solver.max_iterations = iterations;
    Setup::load(scene).unwrap_or_else(|e| panic!("{e}"))
}

/// Plans scene `name` at r = 1 cm for `iterations` SQP iterations and checks every iterate the
/// observer sees (SQP iterations, then closing rounds) with the independent check.
fn check_every_iterate(name: &str, iterations: usize) {
    let mut setup = setup(name, 0.01, iterations);
    // The scene's pose and one turned approach (the search goes on while no grasp is in form
    // closure, which at 1 cm and a few iterations is nearly always).
    setup.scene.search.approaches = 2;
    setup.scene.refine.states = 6;
    let mut checked = 0;
    let check = |it: &Iterate| {
        let m = setup.grasp_metrics(&it.configuration, 1e-3);
        assert_eq!(m.max_penetration, 0.0, "{name} iteration {}", it.iteration);
        assert!(!m.self_collision, "{name} iteration {}", it.iteration);
        assert!(
            m.min_sample_distance > 0.0,
            "{name} iteration {}",
            it.iteration
        );
        checked += 1;
    };
    let report = plan(&setup, &Control::new(), &mut Sink::every(check)).unwrap();
    // The observer sees every SQP iteration, then every closing round, then the grasp of an
    // earlier stage when that one is kept, then every grasp the refinement improved to.
    let improved = report.refinement.as_ref().map_or(0, |r| r.improved);
    let rounds = match improved {
        0 => report.closing.as_ref().map_or(0, |c| c.rounds),
        // The report gives the refined grasp's closing, which the observer does not see.
        _ => 0,
    };
    let kept_earlier = report
        .selection
        .as_ref()
        .is_some_and(|s| s.chosen + 1 < s.candidates.len());
    let expected = report.iterations + rounds + usize::from(kept_earlier) + improved;
    match &report.search {
        // Several approaches: each had its own closing rounds; the report gives the kept one's.
        Some(search) if search.approaches.len() > 1 => {
            assert!(checked >= expected, "{name}: {checked} of {expected}")
        }
        _ if improved > 0 => assert!(checked >= expected, "{name}: {checked} of {expected}"),
        _ => assert_eq!(checked, expected, "{name}"),
    }
    assert!(report.iterations > 0, "{name}: no step was accepted");
}

#[test]
fn every_accepted_iterate_is_collision_free_on_a_barrett_and_a_shadow_scene() {
    for name in ["barrett_hammer.toml", "shadow_wrench.toml"] {
        check_every_iterate(name, 10);
    }
}

#[test]
#[ignore = "slow tier: `cargo test --release -- --ignored` (CI runs it)"]
fn every_accepted_iterate_is_collision_free_on_every_scene() {
    for entry in std::fs::read_dir(common::repo().join("scenes")).unwrap() {
        let name = entry.unwrap().file_name().into_string().unwrap();
        if name.ends_with(".toml") {
            check_every_iterate(&name, 25);
        }
    }
}

/// An observer that is not shown the closing's rounds (a progress line) sees the SQP's
/// iterates, where the closing ended and the kept grasps, and the plan is the same as with one
/// that sees every round (a viewer): the rounds are made either way, only not evaluated for
/// showing.
#[test]
fn the_closing_rounds_are_shown_only_to_an_observer_that_asks_and_change_nothing() {
    let mut setup = setup("barrett_mug.toml", 0.01, 20);
    setup.scene.search.approaches = 1;
    setup.scene.refine.states = 0;
    let mut shown = [0, 0];
    let every = plan(
        &setup,
        &Control::new(),
        &mut Sink::every(|_: &Iterate| shown[0] += 1),
    );
    let sqp = plan(
        &setup,
        &Control::new(),
        &mut Sink::sqp(|_: &Iterate| shown[1] += 1),
    );
    let (every, sqp) = (every.unwrap().to_json(), sqp.unwrap().to_json());
    assert_eq!(without_timing(&every), without_timing(&sqp));
    let report: serde_json::Value = serde_json::from_str(&sqp).unwrap();
    let rounds = report["closing"]["rounds"].as_u64().unwrap() as usize;
    assert!(rounds > 0, "no closing round");
    assert_eq!(
        shown[0],
        shown[1] + rounds - 1,
        "{shown:?}, {rounds} rounds"
    );
}

/// The README's default scene as it is (r = 5 mm): about 20 s of planning.
#[test]
#[ignore = "slow tier: `cargo test --release -- --ignored` (CI runs it)"]
fn the_default_scene_ends_in_a_touching_grasp() {
    let setup = setup("barrett_mug.toml", 0.005, 300);
    let report = plan(&setup, &Control::new(), &mut Silent).unwrap();
    assert!(
        matches!(
            report.status.as_str(),
            "converged" | "max_iterations" | "judged"
        ),
        "{}",
        report.status
    );
    // The kept grasp is the one the verdict ranks first, not the one of highest Q_inf: with
    // the squeezed verdict it has 2.98 times the initial Q_inf (3.18 with the static one).
    assert!(
        report.q_inf.final_ > 2.5 * report.q_inf.initial,
        "Q_inf {} -> {}",
        report.q_inf.initial,
        report.q_inf.final_
    );
    let links = &report.contact.links;
    assert!(links.len() >= 3, "links in contact: {links:?}");
    let touching =
        Fingers::of(&setup.robot).touching(links.iter().filter_map(|l| setup.robot.link_index(l)));
    assert!(touching.len() >= 2, "links in contact: {links:?}");
    assert_eq!(report.collision.max_penetration_m, 0.0);
    assert!(!report.collision.self_collision);
}

/// The result without its timings, which are the only thing allowed to differ between runs.
fn without_timing(json: &str) -> String {
    let mut v: serde_json::Value = serde_json::from_str(json).unwrap();
    v.as_object_mut().unwrap().remove("timing");
    v.to_string()
}

/// The default scene at r = 1 cm for 40 iterations gives the result pinned in
/// `tests/golden/` (timings aside, paths relative to the repository), bit for bit: a refactoring
/// must not change what the planner computes. A change that is meant to change the result
/// re-pins it with `GRASP_VIZ_BLESS=1 cargo test --release pinned`.
#[test]
fn the_default_scene_result_is_pinned() {
    let setup = setup("barrett_mug.toml", 0.01, 40);
    let json = plan(&setup, &Control::new(), &mut Silent)
        .unwrap()
        .to_json();
    let mut v: serde_json::Value = serde_json::from_str(&json).unwrap();
    v.as_object_mut().unwrap().remove("timing");
    let repo = common::repo().display().to_string();
    let got = serde_json::to_string_pretty(&v)
        .unwrap()
        .replace(&repo, "<repo>")
        + "\n";
    let pinned = common::repo().join("tests/golden/barrett_mug.r10.i40.json");
    if std::env::var_os("GRASP_VIZ_BLESS").is_some() {
        std::fs::write(&pinned, &got).unwrap();
    }
    let want = std::fs::read_to_string(&pinned).unwrap();
    assert_eq!(
        got, want,
        "the planner's result changed (see the doc comment to re-pin)"
    );
}

#[test]
fn same_scene_and_seed_give_the_same_result() {
    let run = || {
        let setup = setup("barrett_torus.toml", 0.012, 15);
        plan(&setup, &Control::new(), &mut Silent)
            .unwrap()
            .to_json()
    };
    assert_eq!(without_timing(&run()), without_timing(&run()));
}

#[test]
fn a_stop_request_ends_the_run_after_one_iteration() {
    let setup = setup("barrett_bottle.toml", 0.012, 50);
    let control = Control::new();
    control.stop();
    let report = plan(&setup, &control, &mut Silent).unwrap();
    assert_eq!(report.status, "interrupted");
    assert_eq!(report.iterations, 1);
}

#[test]
fn plan_writes_a_complete_result_file() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("result.json");
    let status = std::process::Command::new(env!("CARGO_BIN_EXE_grasp-viz"))
        .args([
            "plan",
            "scenes/barrett_torus.toml",
            "--max-iters",
            "3",
            "--radius",
            "0.012",
        ])
        .arg("--out")
        .arg(&out)
        .current_dir(common::repo())
        .output()
        .unwrap();
    assert!(
        status.status.success(),
        "{}",
        String::from_utf8_lossy(&status.stderr)
    );
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    for path in [
        "/status",
        "/iterations",
        "/q_inf/initial",
        "/q_inf/final",
        "/collision/min_distance_m",
        "/collision/max_penetration_m",
        "/collision/self_collision",
        "/contact/links",
        "/contact/min_gap_m",
        "/contact/tolerance_m",
        "/base/translation_m",
        "/base/rotation_xyzw",
        "/joints/tip_1",
        "/joints/spread_2",
        "/samples/object",
        "/samples/hand",
        "/timing/total_s",
        "/timing/mean_iteration_ms",
        "/parameters/alpha_m2",
        "/parameters/radius_m",
        "/robot/urdf",
        "/object/mesh",
        "/object/scale",
        "/object/translation_m",
        "/evaluation/form_closure",
        "/evaluation/q1_frictionless",
    ] {
        assert!(v.pointer(path).is_some(), "result lacks {path}: {v}");
    }
    // 3 iterations (the flag) from each approach the search plans.
    let iterations = v["iterations"].as_u64().unwrap() as usize;
    assert!(
        (3..=3 * DEFAULT_APPROACHES).contains(&iterations),
        "{iterations}"
    );
    assert_eq!(v["parameters"]["radius_m"], 0.012);
    // Nothing but the result is left in the folder (the temporary file was renamed).
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
}

/// With one thread in rayon's pool (a machine or container with one CPU, or
/// `RAYON_NUM_THREADS=1`) `plan` still ends, with the grasp it makes on the default pool: the
/// planner judges its stage ends on a thread of its own whose sums need a worker of the pool,
/// so the plan must not occupy the pool's only worker (it did, and waited for ever).
#[test]
fn a_plan_on_a_pool_of_one_thread_ends_with_the_same_grasp() {
    let dir = tempfile::tempdir().unwrap();
    let run = |threads: Option<&str>, name: &str| {
        let out = dir.path().join(name);
        let mut command = std::process::Command::new(env!("CARGO_BIN_EXE_grasp-viz"));
        command
            .args(["plan", "scenes/barrett_mug.toml", "--radius", "0.01"])
            .args(["--max-iters", "60", "--refine-states", "4", "--out"])
            .arg(&out)
            .current_dir(common::repo())
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::null());
        if let Some(threads) = threads {
            command.env("RAYON_NUM_THREADS", threads);
        }
        let mut child = command.spawn().unwrap();
        // A deadlock fails the test instead of hanging it (the plan takes a few seconds).
        let started = std::time::Instant::now();
        let status = loop {
            if let Some(status) = child.try_wait().unwrap() {
                break status;
            }
            if started.elapsed() > std::time::Duration::from_secs(300) {
                child.kill().unwrap();
                panic!("the plan with RAYON_NUM_THREADS={threads:?} did not end in 300 s");
            }
            std::thread::sleep(std::time::Duration::from_millis(100));
        };
        assert!(status.success(), "{status:?}");
        let mut v: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
        v.as_object_mut().unwrap().remove("timing");
        v
    };
    let one = run(Some("1"), "one.json");
    let default = run(None, "default.json");
    assert_eq!(one, default);
}

/// `grasp-viz evaluate` on a result file gives the figures the planner wrote into it.
#[test]
fn evaluate_on_a_result_gives_the_planners_figures() {
    let dir = tempfile::tempdir().unwrap();
    let (result, evaluation) = (dir.path().join("r.json"), dir.path().join("e.json"));
    let bin = env!("CARGO_BIN_EXE_grasp-viz");
    let plan = std::process::Command::new(bin)
        .args([
            "plan",
            "scenes/barrett_torus.toml",
            "--max-iters",
            "3",
            "--radius",
            "0.012",
        ])
        .arg("--out")
        .arg(&result)
        .current_dir(common::repo())
        .output()
        .unwrap();
    assert!(
        plan.status.success(),
        "{}",
        String::from_utf8_lossy(&plan.stderr)
    );
    let out = std::process::Command::new(bin)
        .arg("evaluate")
        .arg(&result)
        .arg("--out")
        .arg(&evaluation)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let read = |p: &std::path::Path| -> serde_json::Value {
        serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap()
    };
    // The file gives the planner's pose to the bit (its quaternion is read as written), so the
    // evaluation is the planner's own, figure for figure: contacts, Q1, the hold test.
    assert_eq!(read(&result)["evaluation"], read(&evaluation));
}

#[test]
fn a_bad_override_is_an_error() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_grasp-viz"))
        .args(["plan", "scenes/barrett_torus.toml", "--alpha", "-1"])
        .current_dir(common::repo())
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(grasp_viz::commands::exit::BAD_INPUT as i32)
    );
    assert!(String::from_utf8_lossy(&out.stderr).contains("--alpha -1"));
}

/// A result path that cannot be written is found before planning, not after it.
#[test]
fn an_unwritable_result_path_fails_before_planning() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_grasp-viz"))
        .args([
            "plan",
            "scenes/barrett_mug.toml",
            "--out",
            "/nonexistent/dir/x.json",
        ])
        .current_dir(common::repo())
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(grasp_viz::commands::exit::OUTPUT as i32)
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("/nonexistent/dir/x.json"), "{err}");
    assert!(!err.contains("iteration"), "it planned first: {err}");
}

/// A real Ctrl-C (SIGINT) ends the run at the end of an iteration, and the result is still
/// written, marked interrupted.
#[cfg(unix)]
#[test]
fn ctrl_c_still_writes_the_result() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("result.json");
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_grasp-viz"))
        .args(["plan", "scenes/barrett_mug.toml", "--out"])
        .arg(&out)
        .current_dir(common::repo())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // Wait for the first progress line: the planner (and its Ctrl-C handler) is running.
    use std::io::BufRead;
    let mut progress = std::io::BufReader::new(child.stderr.take().unwrap()).lines();
    assert!(progress.any(|l| l.is_ok_and(|l| l.contains("iteration"))));
    let killed = std::process::Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(killed.success());
    // Keep draining stderr so the child never blocks on a full pipe.
    let drain = std::thread::spawn(move || progress.count());
    let status = child.wait().unwrap();
    drain.join().unwrap();
    assert_eq!(
        status.code(),
        Some(grasp_viz::commands::exit::INTERRUPTED as i32),
        "{status:?}"
    );
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert_eq!(v["status"], "interrupted", "{v}");
}

#[test]
fn an_end_stage_request_ends_the_stage_and_the_next_alpha_is_the_one_asked_for() {
    let mut setup = setup("barrett_torus.toml", 0.012, 30);
    setup.scene.search.approaches = 1;
    setup.scene.refine.states = 0;
    let control = Control::new();
    control.end_stage();
    control.set_next_alpha(2e-4).unwrap();
    let mut notes: Vec<(usize, String)> = Vec::new();
    plan(
        &setup,
        &control,
        &mut Sink::every(|it: &Iterate| {
            notes.extend(it.notes.iter().map(|n| (it.iteration, n.clone())));
        }),
    )
    .unwrap();
    let at = |text: &str| {
        notes
            .iter()
            .find(|(_, n)| n.contains(text))
            .map(|(k, _)| *k)
    };
    // Asked before the run: the first stage ends after its first iterate, and the notes go out
    // with the next one, the first of the stage at the alpha asked for.
    assert_eq!(at("the stage ends here, as asked"), Some(2), "{notes:?}");
    assert_eq!(
        at("alpha 1.000e-3 -> 2.000e-4 m^2, as asked"),
        Some(2),
        "{notes:?}"
    );
    assert!(!control.take_end_stage() && control.next_alpha().is_none());
}
