//! Scene files: defaults, path resolution, and one test per kind of bad input, each checking
//! that the message names the file, the field and what is allowed.

use std::path::{Path, PathBuf};

use grasp_viz::model::scene::{DirectionSet, Scene};
use grasp_viz::plan::setup::{initial_configuration, Setup};

/// A folder with `hand.urdf` (two box links, one mimic pair) and `cube.obj`.
fn workspace() -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("hand.urdf"),
        r#"<robot name="two_box">
  <link name="palm"><collision><geometry><box size="0.04 0.04 0.02"/></geometry></collision></link>
  <link name="finger"><collision><origin xyz="0 0 0.03"/><geometry><box size="0.01 0.01 0.03"/></geometry></collision></link>
  <link name="tip"><collision><origin xyz="0 0 0.02"/><geometry><box size="0.01 0.01 0.02"/></geometry></collision></link>
  <joint name="flex" type="revolute"><parent link="palm"/><child link="finger"/>
    <origin xyz="0 0 0.01"/><axis xyz="1 0 0"/><limit lower="0.2" upper="1.5" effort="1" velocity="1"/></joint>
  <joint name="tip_joint" type="revolute"><parent link="finger"/><child link="tip"/>
    <origin xyz="0 0 0.045"/><axis xyz="1 0 0"/><limit lower="0" upper="1" effort="1" velocity="1"/>
    <mimic joint="flex" multiplier="0.5"/></joint>
</robot>"#,
    )
    .unwrap();
    let mut obj = String::new();
    for x in [-0.05, 0.05] {
        for y in [-0.05, 0.05] {
            for z in [-0.05, 0.05] {
                obj += &format!("v {x} {y} {z}\n");
            }
        }
    }
    // Vertex index = 1 + 4 ix + 2 iy + iz; faces wound outward.
    obj += "f 1 2 4 3\nf 5 7 8 6\nf 1 5 6 2\nf 3 4 8 7\nf 1 3 7 5\nf 2 6 8 4\n";
    std::fs::write(dir.path().join("cube.obj"), obj).unwrap();
    dir
}

const GOOD: &str = r#"
[robot]
urdf = "hand.urdf"
base_translation = [0.0, 0.0, -0.3]
[object]
mesh = "cube.obj"
size = 0.3
"#;

fn write_scene(dir: &Path, text: &str) -> PathBuf {
    let path = dir.join("test_scene.toml");
    std::fs::write(&path, text).unwrap();
    path
}

fn error_of(text: &str) -> String {
    let dir = workspace();
    let path = write_scene(dir.path(), text);
    let err = Scene::load(&path).expect_err("the scene should be rejected");
    let msg = err.to_string();
    assert!(
        msg.contains("test_scene.toml"),
        "message names no file: {msg}"
    );
    msg
}

fn assert_mentions(msg: &str, parts: &[&str]) {
    for p in parts {
        assert!(msg.contains(p), "message lacks `{p}`: {msg}");
    }
}

#[test]
fn defaults_and_paths() {
    let dir = workspace();
    let scene = Scene::load(&write_scene(dir.path(), GOOD)).unwrap();
    assert_eq!(scene.name, "test_scene");
    assert!(scene.robot.urdf.is_absolute() && scene.robot.urdf.ends_with("hand.urdf"));
    assert_eq!(scene.sampling.radius, 0.005);
    assert_eq!(scene.kernel.alpha, 1e-3);
    assert_eq!(
        scene.kernel.method,
        grasp_viz::model::scene::KernelMethod::Auto
    );
    assert_eq!(scene.kernel.tolerance, 1e-6);
    assert_eq!(scene.wrench.friction, 0.1);
    assert_eq!(scene.wrench.directions, DirectionSet::Sphere);
    assert_eq!(scene.wrench.count, 128);
    assert_eq!(scene.wrench.torque_length, 0.15);
    assert_eq!(scene.solver.max_iterations, 1000);
    assert_eq!(scene.search.approaches, 9);
    assert!(!scene.search.exhaustive);
    assert_eq!(scene.seed, 0);
    assert_eq!(scene.robot.base_pose.translation.vector.z, -0.3);
}

#[test]
fn unnamed_joints_start_inside_their_limits() {
    let dir = workspace();
    let scene = Scene::load(&write_scene(dir.path(), GOOD)).unwrap();
    let setup = Setup::load(scene).unwrap();
    // `flex` has limits [0.2, 1.5] (narrowed by its mimic to [0.2, 1.5]): 0 clamps to 0.2.
    assert_eq!(setup.initial.q, vec![0.2]);
    assert!(setup.object_samples.len() > 100);
    let (lo, hi) = setup.object.mesh.aabb();
    assert!(((hi - lo).max() - 0.3).abs() < 1e-12);
}

#[test]
fn unknown_key_is_named() {
    let msg = error_of(&format!("{GOOD}\n[kernel]\nalpha = 1e-3\nbeta = 2\n"));
    assert_mentions(&msg, &["beta", "alpha"]);
}

#[test]
fn wrong_type_is_named() {
    let msg = error_of(&GOOD.replace("size = 0.3", "size = \"big\""));
    assert_mentions(&msg, &["size", "string"]);
}

#[test]
fn missing_section_is_named() {
    let msg = error_of("[robot]\nurdf = \"hand.urdf\"\n");
    assert_mentions(&msg, &["object"]);
}

#[test]
fn missing_files_are_named() {
    let msg = error_of(&GOOD.replace("cube.obj", "nothere.obj"));
    assert_mentions(&msg, &["object.mesh", "nothere.obj", "no such file"]);
    let msg = error_of(&GOOD.replace("hand.urdf", "gone.urdf"));
    assert_mentions(&msg, &["robot.urdf", "gone.urdf"]);
    let err = Scene::load(Path::new("/no/such/scene.toml")).unwrap_err();
    assert_mentions(&err.to_string(), &["/no/such/scene.toml", "cannot read"]);
}

#[test]
fn non_finite_values_are_rejected() {
    let msg = error_of(&format!("{GOOD}\n[kernel]\nalpha = nan\n"));
    assert_mentions(&msg, &["kernel.alpha", "> 0"]);
    let msg = error_of(&GOOD.replace("[0.0, 0.0, -0.3]", "[0.0, inf, -0.3]"));
    assert_mentions(&msg, &["robot.base_translation[1]", "finite"]);
}

#[test]
fn negative_and_out_of_range_values_are_rejected() {
    let msg = error_of(&format!("{GOOD}\n[sampling]\nradius = -0.01\n"));
    assert_mentions(&msg, &["sampling.radius", "> 0", "m"]);
    let msg = error_of(&format!("{GOOD}\n[wrench]\nfriction = -0.5\n"));
    assert_mentions(&msg, &["wrench.friction", ">= 0"]);
    let msg = error_of(&format!("{GOOD}\n[solver]\narmijo = 1.5\n"));
    assert_mentions(&msg, &["solver.armijo", "between 0 and 1"]);
    let msg = error_of(&format!(
        "{GOOD}\n[wrench]\ndirections = \"force98\"\ncount = 12\n"
    ));
    assert_mentions(&msg, &["wrench.count", "98"]);
    let msg = error_of(&format!("{GOOD}\n[wrench]\ndirections = \"cube\"\n"));
    assert_mentions(&msg, &["cube", "sphere", "force98"]);
    let msg = error_of(&format!("{GOOD}\n[sampling]\nradius = 1.0\n"));
    assert_mentions(&msg, &["sampling.radius", "object.size"]);
    let msg = error_of(&GOOD.replace("size = 0.3", "size = 0"));
    assert_mentions(&msg, &["object.size", "> 0"]);
    for bad in ["-1e-6", "nan", "0.5"] {
        let msg = error_of(&format!("{GOOD}\n[kernel]\ntolerance = {bad}\n"));
        assert_mentions(&msg, &["kernel.tolerance", "outside", "1e-6"]);
    }
    for bad in ["0", "10"] {
        let msg = error_of(&format!("{GOOD}\n[search]\napproaches = {bad}\n"));
        assert_mentions(&msg, &["search.approaches", "from 1", "to 9"]);
    }
    let msg = error_of(&format!("{GOOD}\n[search]\nexhaustive = 2\n"));
    assert_mentions(&msg, &["exhaustive = 2", "expected a boolean"]);
    let msg = error_of(&format!("{GOOD}\n[kernel]\nmethod = \"fast\"\n"));
    assert_mentions(
        &msg,
        &["kernel.method", "fast", "auto, brute, grid, fgt, hybrid"],
    );
}

#[test]
fn rotation_must_be_given_once_and_be_unit() {
    let both = GOOD.replace(
        "base_translation",
        "base_rpy = [0, 0, 0]\nbase_rotation_xyzw = [0, 0, 0, 1]\nbase_translation",
    );
    assert_mentions(&error_of(&both), &["base_rpy", "base_rotation_xyzw", "one"]);
    let not_unit = GOOD.replace(
        "base_translation",
        "base_rotation_xyzw = [0, 0, 0, 2]\nbase_translation",
    );
    assert_mentions(
        &error_of(&not_unit),
        &["base_rotation_xyzw", "unit quaternion"],
    );
}

#[test]
fn bad_joint_entries_are_named() {
    let dir = workspace();
    let check = |joints: &str, parts: &[&str]| {
        let path = write_scene(dir.path(), &format!("{GOOD}\n[robot.joints]\n{joints}\n"));
        let msg = match Scene::load(&path) {
            Err(e) => e.to_string(),
            Ok(scene) => {
                let robot = grasp_viz::model::robot::Robot::load(&scene.robot.urdf).unwrap();
                initial_configuration(&scene, &robot)
                    .expect_err("should be rejected")
                    .to_string()
            }
        };
        assert!(msg.contains("test_scene.toml"), "{msg}");
        assert_mentions(&msg, parts);
    };
    check("thumb = 0.1", &["robot.joints.thumb", "no joint", "flex"]);
    check(
        "tip_joint = 0.1",
        &["robot.joints.tip_joint", "mimics `flex`"],
    );
    check(
        "flex = 2.0",
        &["robot.joints.flex", "outside", "0.2", "1.5"],
    );
    check("flex = \"open\"", &["robot.joints.flex", "not a number"]);
}
