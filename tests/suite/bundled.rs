//! Every bundled scene, hand and object loads, and `inspect` runs on the default scene.

use crate::common;

use grasp_viz::scene::Scene;
use grasp_viz::setup::Setup;

#[test]
fn every_bundled_scene_loads_and_samples() {
    let mut count = 0;
    for entry in std::fs::read_dir(common::repo().join("scenes")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "toml") {
            let scene = Scene::load(&path).unwrap_or_else(|e| panic!("{e}"));
            let setup = Setup::load(scene).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            assert!(setup.object_samples.len() > 1000, "{}", path.display());
            assert!(setup.hand_sample_count() > 1000, "{}", path.display());
            count += 1;
        }
    }
    assert!(count >= 4, "expected the bundled scenes, found {count}");
}

#[test]
fn inspect_prints_the_default_scene() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_grasp-viz"))
        .args(["inspect", "scenes/barrett_mug.toml", "--radius", "0.01"])
        .current_dir(common::repo())
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    for part in [
        "spread_1",
        "tip_1",
        "= 0.3442622950819672 * flex_1",
        "distal_3",
        "samples at r = 0.01 m",
        "extent after normalisation 0.3000",
    ] {
        assert!(
            text.contains(part),
            "inspect output lacks `{part}`:\n{text}"
        );
    }
}

#[test]
fn a_bad_scene_exits_non_zero_with_a_message() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("broken.toml");
    std::fs::write(&path, "[robot]\nurdf = 3\n").unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_grasp-viz"))
        .args(["inspect".as_ref(), path.as_os_str()])
        .output()
        .unwrap();
    // Exit code 2: bad input (see `grasp_viz::pipeline::exit`).
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("broken.toml") && err.contains("urdf"), "{err}");
}
