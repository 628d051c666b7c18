//! Every bundled scene, hand and object loads, starts in a trivial pose (open, free, about a
//! centimetre away), and `inspect` runs on the default scene.

use std::path::{Path, PathBuf};

use crate::common;

use grasp_viz::commands::{self, Overrides};
use grasp_viz::model::scene::Scene;

/// The `.toml` files of a folder, sorted.
fn scenes_in(dir: &Path) -> Vec<PathBuf> {
    let mut paths: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|entry| entry.unwrap().path())
        .filter(|path| path.extension().is_some_and(|e| e == "toml"))
        .collect();
    paths.sort();
    paths
}

fn file_names(paths: &[PathBuf]) -> Vec<String> {
    paths
        .iter()
        .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
        .collect()
}

/// Loads `path` as the command line does and checks its initial pose: no link in the object, no
/// two links in each other, the closest link 5 to 25 mm from the object mesh.
fn check_initial_pose(path: &Path, overrides: &Overrides) -> grasp_viz::plan::setup::Setup {
    let setup = commands::load(path, overrides, 1).unwrap_or_else(|e| panic!("{e}"));
    let metrics = setup.grasp_metrics(&setup.initial, 1e-3);
    let (distance, link) = setup.initial_clearance;
    let name = path.display();
    assert_eq!(metrics.max_penetration, 0.0, "{name}");
    assert!(
        !metrics.self_collision,
        "{name}: the initial pose collides with itself"
    );
    assert!(
        (0.005..=0.025).contains(&distance),
        "{name}: the closest link `{}` starts {:.1} mm from the object (5 to 25 mm expected)",
        setup.robot.links[link].name,
        distance * 1e3
    );
    assert_eq!(metrics.min_gap, distance, "{name}");
    setup
}

#[test]
fn every_bundled_scene_loads_and_starts_free_and_near() {
    let scenes = scenes_in(&common::repo().join("scenes"));
    let names = file_names(&scenes);
    for hand in ["barrett_", "shadow_"] {
        let count = names.iter().filter(|n| n.starts_with(hand)).count();
        assert_eq!(count, 10, "expected 10 {hand}* scenes: {names:?}");
    }
    assert!(names.contains(&"barrett_mug.toml".to_string()));
    for path in &scenes {
        let setup = check_initial_pose(path, &Overrides::default());
        assert!(setup.object_samples.len() > 1000, "{}", path.display());
        assert!(setup.hand_sample_count() > 1000, "{}", path.display());
    }
}

/// The paper's setting (objects at 0.3 m for the Barrett Hand, 0.5 m for the Shadow Hand): the
/// same scenes, the same initial-pose rules. They are sampled at 1 cm here, since their own
/// radius puts up to 57 000 samples on a 0.5 m object and the pose check does not use them.
#[test]
#[ignore = "slow tier: `cargo test --release -- --ignored` (CI runs it)"]
fn the_paper_scenes_match_the_bundled_ones_and_start_free_and_near() {
    let scenes = scenes_in(&common::repo().join("scenes/paper"));
    assert_eq!(
        file_names(&scenes),
        file_names(&scenes_in(&common::repo().join("scenes"))),
        "scenes/paper/ should hold the paper's setting of every bundled scene"
    );
    let coarse = Overrides {
        radius: Some(0.01),
        ..Overrides::default()
    };
    for path in &scenes {
        let setup = check_initial_pose(path, &coarse);
        let expected = if setup.scene.name.starts_with("barrett_") {
            0.3
        } else {
            0.5
        };
        assert_eq!(setup.scene.object.size, expected, "{}", path.display());
        let bundled = Scene::load(
            &common::repo()
                .join("scenes")
                .join(path.file_name().unwrap()),
        )
        .unwrap();
        let same = |a: &Path, b: &Path| a.canonicalize().unwrap() == b.canonicalize().unwrap();
        assert!(
            same(&setup.scene.object.mesh, &bundled.object.mesh)
                && same(&setup.scene.robot.urdf, &bundled.robot.urdf),
            "{}: another object or hand than scenes/{}",
            path.display(),
            bundled.name
        );
    }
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
        "extent after normalisation 0.1200",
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
    // Exit code 2: bad input (see `grasp_viz::plan::pipeline::exit`).
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("broken.toml") && err.contains("urdf"), "{err}");
}
