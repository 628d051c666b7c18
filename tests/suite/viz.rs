//! The live debugger: a short plan recorded to memory decodes into every entity of the
//! interface; the viewer does not change the result; an unreachable viewer does not hang or
//! fail the run; `--save` writes a whole `.rrd`.

use crate::common;

use std::collections::{BTreeMap, BTreeSet};
use std::time::{Duration, Instant};

use grasp_viz::baselines::plan;
use grasp_viz::model::scene::Scene;
use grasp_viz::plan::control::Control;
use grasp_viz::plan::iterate::Iterate;
use grasp_viz::plan::observer::{Observer, Silent, Sink};
use grasp_viz::plan::setup::Setup;
use grasp_viz::viz::{SceneData, Stream, Viewer, METRICS};

fn setup(iterations: usize) -> Setup {
    let mut scene = Scene::load(&common::repo().join("scenes/barrett_torus.toml")).unwrap();
    scene.sampling.radius = 0.012;
    scene.solver.max_iterations = iterations;
    Setup::load(scene).unwrap()
}

fn without_timing(json: &str) -> String {
    let mut v: serde_json::Value = serde_json::from_str(json).unwrap();
    v.as_object_mut().unwrap().remove("timing");
    v.to_string()
}

#[test]
fn a_recorded_plan_holds_every_entity() {
    let setup = setup(6);
    let (rec, storage) = rerun::RecordingStreamBuilder::new("grasp_viz_test")
        .memory()
        .unwrap();
    let stream = Stream {
        label: "memory".into(),
        rec,
    };
    let viewer = Viewer::start(vec![stream], SceneData::new(&setup));
    let mut observed = 0;
    let report = {
        let mut to_viewer = viewer.observer();
        plan(
            &setup,
            &Control::new(),
            &mut Sink::every(|it: &Iterate| {
                observed += 1;
                to_viewer.observe(it)
            }),
        )
        .unwrap()
    };
    let with_viewer = report.to_json();
    let ghosts = grasp_viz::viz::ghosts(&setup.robot, &report.judged);
    assert!(viewer
        .finish(
            report.summary_markdown("test"),
            report.evaluation.as_ref(),
            ghosts.clone(),
            None
        )
        .is_empty());

    let mut rows: BTreeMap<String, usize> = BTreeMap::new();
    let mut statics: BTreeMap<String, usize> = BTreeMap::new();
    for msg in storage.take() {
        if let rerun::log::LogMsg::ArrowMsg(_, m) = &msg {
            let chunk = rerun::log::Chunk::from_arrow_msg(m).unwrap();
            let entity = chunk.entity_path().to_string();
            let table = if chunk.is_static() {
                &mut statics
            } else {
                &mut rows
            };
            *table.entry(entity).or_default() += chunk.num_rows();
        }
    }
    // Every reported iterate: the SQP's and the closing stage's rounds.
    let n = observed;
    assert!(
        n > report.iterations,
        "{n} iterates, {} SQP iterations",
        report.iterations
    );
    let mut per_iteration: Vec<String> = setup
        .robot
        .links
        .iter()
        .map(|l| format!("/hand/{}", l.name))
        .collect();
    per_iteration.extend(["/object/samples", "/planes", "/contacts/forces"].map(String::from));
    per_iteration.extend(METRICS.iter().map(|m| format!("/metrics/{m}")));
    for entity in &per_iteration {
        assert_eq!(rows.get(entity), Some(&n), "{entity}: {rows:?}");
    }
    // One text line per iteration, plus notes and the final summary.
    assert!(rows.get("/log").copied().unwrap_or(0) > n, "{rows:?}");
    // The clustering boxes are logged once per alpha stage.
    let stages = rows.get("/fgt/boxes").copied().unwrap_or(0);
    assert!((1..=n).contains(&stages), "{rows:?}");

    // The evaluation (contact set and hold verdict) is logged once, at the end.
    assert!(report.evaluation.is_some(), "{:?}", report.evaluation_error);
    for entity in ["/evaluation/contacts", "/evaluation/hold"] {
        assert_eq!(rows.get(entity), Some(&1), "{entity}: {rows:?}");
    }

    // A ghost hand per grasp judged on the way (every stage end, every approach, every
    // accepted refinement state), each link posed once, labelled once.
    assert!(
        ghosts.iter().any(|g| g.path.starts_with("stages/")),
        "{ghosts:?}"
    );
    for ghost in &ghosts {
        let label = format!("/{}/label", ghost.path);
        assert_eq!(rows.get(&label), Some(&1), "{label}: {rows:?}");
        for link in &setup.robot.links {
            let pose = format!("/{}/{}", ghost.path, link.name);
            assert_eq!(rows.get(&pose), Some(&1), "{pose}: {rows:?}");
        }
    }

    let mut once: BTreeSet<String> = ["/object/mesh", "/object/samples", "/result"]
        .map(String::from)
        .into();
    once.extend(
        setup
            .robot
            .links
            .iter()
            .filter(|l| l.hull.is_some())
            .map(|l| format!("/hand/{}/hull", l.name)),
    );
    for entity in &once {
        assert_eq!(statics.get(entity), Some(&1), "{entity}: {statics:?}");
    }

    // The same plan without a viewer gives the same result.
    let without = plan(&setup, &Control::new(), &mut Silent)
        .unwrap()
        .to_json();
    assert_eq!(without_timing(&with_viewer), without_timing(&without));
}

#[test]
fn an_unreachable_viewer_neither_hangs_nor_fails_the_run() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("result.json");
    let rrd = dir.path().join("run.rrd");
    let clock = Instant::now();
    let result = std::process::Command::new(env!("CARGO_BIN_EXE_grasp-viz"))
        .args([
            "scenes/barrett_torus.toml",
            "--max-iters",
            "3",
            "--radius",
            "0.012",
        ])
        .args(["--connect", "rerun+http://127.0.0.1:9/proxy"])
        .arg("--save")
        .arg(&rrd)
        .arg("--out")
        .arg(&out)
        .current_dir(common::repo())
        .output()
        .unwrap();
    let elapsed = clock.elapsed();
    let stderr = String::from_utf8_lossy(&result.stderr);
    assert!(result.status.success(), "{stderr}");
    assert!(elapsed < Duration::from_secs(60), "took {elapsed:?}");
    assert!(out.is_file(), "the result is written");
    // The file sink still got everything, and was moved into place whole.
    assert!(std::fs::metadata(&rrd).unwrap().len() > 10_000);
    let left: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
    assert_eq!(
        left.len(),
        2,
        "only the result and the recording remain: {left:?}"
    );
}

/// Visual meshes in a format the loader does not read (the `.glb` of dex-urdf hands) are
/// skipped with one warning naming their links; the hulls are still shown.
#[test]
fn unreadable_visual_meshes_are_skipped_with_one_warning() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("palm.glb"), b"glTF binary").unwrap();
    let mut urdf = String::from("<robot name=\"glb\">\n");
    for (name, z) in [("palm", 0.0), ("top", 0.1)] {
        urdf += &format!(
            "<link name=\"{name}\"><visual><geometry><mesh filename=\"palm.glb\"/></geometry>\
             </visual><collision><origin xyz=\"0 0 {z}\"/><geometry><box size=\"0.05 0.05 0.02\"/>\
             </geometry></collision></link>\n"
        );
    }
    urdf += "<joint name=\"j\" type=\"fixed\"><parent link=\"palm\"/><child link=\"top\"/></joint>\n</robot>\n";
    std::fs::write(dir.path().join("glb.urdf"), urdf).unwrap();
    let scene = format!(
        "[robot]\nurdf = \"glb.urdf\"\nbase_translation = [0, -0.3, 0]\n[object]\nmesh = \"{}\"\nsize = 0.12\n",
        common::repo().join("objects/mug.obj").display()
    );
    std::fs::write(dir.path().join("glb.toml"), scene).unwrap();
    let setup = Setup::load(Scene::load(&dir.path().join("glb.toml")).unwrap()).unwrap();
    let data = SceneData::new(&setup);
    assert_eq!(data.warnings.len(), 1, "{:?}", data.warnings);
    let warning = &data.warnings[0];
    assert!(
        warning.contains("2 visual meshes") && warning.contains("`palm`, `top`"),
        "{warning}"
    );
    assert!(data
        .links
        .iter()
        .all(|l| l.hull.is_some() && l.visual.is_empty()));
}
