//! `grasp-viz families`: the generated benchmark is written whole (meshes, a scene per object in
//! its split's folder, the table), every scene loads with the hand 10 mm from the object, and a
//! written mesh is the generator's.

use crate::common;

use grasp_viz::judge::families::{generate, hand_span, FAMILIES};
use grasp_viz::model::mesh::TriMesh;
use grasp_viz::model::robot::Robot;
use grasp_viz::model::scene::Scene;
use grasp_viz::plan::placement::AUTO_GAP;
use grasp_viz::plan::setup::Setup;

#[test]
fn families_writes_a_scene_per_object_in_its_split_that_loads_placed() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().display().to_string();
    let args = [
        "families",
        "--out",
        &out,
        "--hand",
        "robots/barrett/barrett.urdf",
    ];
    let (code, stdout, stderr) = common::grasp_viz(&[&args[..], &["--per-family", "2"]].concat());
    assert_eq!(code, Some(0), "{stderr}");
    assert!(stdout.contains("families.csv"), "{stdout}");
    let table = std::fs::read_to_string(dir.path().join("families.csv")).unwrap();
    let rows: Vec<&str> = table.lines().skip(1).collect();
    assert_eq!(rows.len(), 2 * FAMILIES.len());
    // Variant 0 of every family is tuning, variant 1 validation.
    for (split, variant) in [("tuning", "00"), ("validation", "01")] {
        for family in FAMILIES {
            let scene = dir
                .path()
                .join(split)
                .join(format!("barrett_{family}_{variant}.toml"));
            assert!(scene.is_file(), "{} missing", scene.display());
        }
    }
    // A large object stops the slide 10 mm away; a small one sits between the open fingers,
    // the hand's grasp centre at its centre, further from every link.
    for (name, small) in [
        ("validation/barrett_span_01.toml", false),
        ("tuning/barrett_coin_00.toml", true),
    ] {
        let setup = Setup::load(Scene::load(&dir.path().join(name)).unwrap()).unwrap();
        let gap = setup.initial_clearance.0;
        let expected = if small {
            AUTO_GAP * 1.5..0.1
        } else {
            AUTO_GAP * 0.99..AUTO_GAP * 1.03
        };
        assert!(expected.contains(&gap), "{name}: {gap}");
    }
    let robot = Robot::load(&common::repo().join("robots/barrett/barrett.urdf")).unwrap();
    let torus = generate(2, 0, hand_span(&robot))
        .into_iter()
        .find(|o| o.name == "torus_01")
        .unwrap();
    let written = TriMesh::load(&dir.path().join("objects/torus_01.obj")).unwrap();
    let made = torus.shape.mesh("torus_01").unwrap();
    // Written to 0.1 µm: the same triangles, volume and box.
    assert_eq!(written.triangles.len(), made.triangles.len());
    let (volume, exact) = (written.signed_volume(), made.signed_volume());
    assert!(
        (volume - exact).abs() < 1e-5 * exact,
        "{volume} for {exact}"
    );
    let ((a, b), (c, d)) = (written.aabb(), made.aabb());
    assert!((a - c).norm() < 1e-7 && (b - d).norm() < 1e-7);
}

#[test]
fn a_bad_hand_is_a_named_error_and_writes_no_table() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("bench").display().to_string();
    let (code, _, stderr) =
        common::grasp_viz(&["families", "--out", &out, "--hand", "robots/absent.urdf"]);
    assert_eq!(code, Some(2));
    assert!(stderr.contains("absent.urdf"), "{stderr}");
    assert!(!dir.path().join("bench/families.csv").exists());
}
