//! URDF features (primitives, scale, package://, collision falling back to visual, mimic
//! chains, joint kinds) and one test per kind of bad description.

use crate::common;

use std::f64::consts::PI;
use std::path::{Path, PathBuf};

use grasp_viz::model::kinematics::{link_poses, Configuration};
use grasp_viz::model::robot::{Drive, JointKind, Robot};
use nalgebra::{Isometry3, Point3, Vector3};

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(name);
    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
    std::fs::write(&path, text).unwrap();
    path
}

/// An ASCII STL of an axis-aligned box with corners `lo`, `hi` (outward winding).
fn box_stl(lo: [f64; 3], hi: [f64; 3]) -> String {
    let mesh = common::box_mesh(Point3::from(lo), Point3::from(hi));
    let mut s = String::from("solid box\n");
    for tri in &mesh.triangles {
        s += "facet normal 0 0 0\nouter loop\n";
        for &i in tri {
            let p = mesh.vertices[i as usize];
            s += &format!("vertex {} {} {}\n", p.x, p.y, p.z);
        }
        s += "endloop\nendfacet\n";
    }
    s + "endsolid box\n"
}

fn robot_with(links_and_joints: &str) -> String {
    format!("<robot name=\"test\">\n{links_and_joints}\n</robot>")
}

fn load_err(dir: &Path, urdf: &str) -> String {
    let path = write(dir, "robot.urdf", urdf);
    let msg = Robot::load(&path)
        .expect_err("the URDF should be rejected")
        .to_string();
    assert!(msg.contains("robot.urdf"), "message names no file: {msg}");
    msg
}

fn assert_mentions(msg: &str, parts: &[&str]) {
    for p in parts {
        assert!(msg.contains(p), "message lacks `{p}`: {msg}");
    }
}

fn volume(robot: &Robot, link: &str) -> f64 {
    robot.links[robot.link_index(link).unwrap()]
        .hull
        .as_ref()
        .unwrap()
        .volume
}

#[test]
fn primitives_become_hulls_of_the_right_volume() {
    let dir = tempfile::tempdir().unwrap();
    let urdf = robot_with(
        r#"<link name="base"><collision><geometry><box size="0.1 0.2 0.3"/></geometry></collision></link>
<link name="cyl"><collision><geometry><cylinder radius="0.02" length="0.1"/></geometry></collision></link>
<link name="ball"><collision><geometry><sphere radius="0.03"/></geometry></collision></link>
<link name="pill"><collision><geometry><capsule radius="0.01" length="0.04"/></geometry></collision></link>
<link name="pair"><collision><origin xyz="-0.05 0 0"/><geometry><box size="0.02 0.02 0.02"/></geometry></collision>
  <collision><origin xyz="0.05 0 0"/><geometry><box size="0.02 0.02 0.02"/></geometry></collision></link>
<joint name="a" type="fixed"><parent link="base"/><child link="cyl"/></joint>
<joint name="b" type="fixed"><parent link="base"/><child link="ball"/></joint>
<joint name="c" type="fixed"><parent link="base"/><child link="pill"/></joint>
<joint name="d" type="fixed"><parent link="base"/><child link="pair"/></joint>"#,
    );
    let robot = Robot::load(&write(dir.path(), "r.urdf", &urdf)).unwrap();
    let rel = |got: f64, exact: f64| (got - exact).abs() / exact;
    assert!(rel(volume(&robot, "base"), 0.1 * 0.2 * 0.3) < 1e-9);
    assert!(rel(volume(&robot, "cyl"), PI * 0.02f64.powi(2) * 0.1) < 0.01);
    let ball = volume(&robot, "ball");
    assert!(rel(ball, 4.0 / 3.0 * PI * 0.03f64.powi(3)) < 0.01, "{ball}");
    let capsule = PI * 0.01f64.powi(2) * 0.04 + 4.0 / 3.0 * PI * 0.01f64.powi(3);
    assert!(rel(volume(&robot, "pill"), capsule) < 0.01);
    // Two boxes in one link: one hull spanning both (0.12 x 0.02 x 0.02).
    assert!(rel(volume(&robot, "pair"), 0.12 * 0.02 * 0.02) < 1e-9);
    assert_eq!(robot.dofs.len(), 0);
}

#[test]
fn mesh_scale_package_paths_and_visual_fallback() {
    let dir = tempfile::tempdir().unwrap();
    // A package `my_hand` two levels above the URDF, found by its folder name, and a
    // package `other` found by its package.xml although its folder is named differently.
    write(
        dir.path(),
        "my_hand/meshes/part.stl",
        &box_stl([0.0; 3], [10.0, 20.0, 30.0]),
    );
    write(
        dir.path(),
        "renamed/package.xml",
        "<package><name>other</name></package>",
    );
    write(
        dir.path(),
        "renamed/m/part.STL",
        &box_stl([0.0; 3], [1.0, 1.0, 1.0]),
    );
    let urdf = robot_with(
        r#"<link name="palm"><visual><geometry><mesh filename="package://my_hand/meshes/part.stl" scale="0.001 0.001 0.001"/></geometry></visual></link>
<link name="f"><collision><geometry><mesh filename="package://other/m/part.STL" scale="0.01 0.02 0.03"/></geometry></collision>
  <visual><geometry><sphere radius="1"/></geometry></visual></link>
<link name="g"><collision><geometry><mesh filename="../../my_hand/meshes/part.stl" scale="0.001 0.001 0.001"/></geometry></collision></link>
<joint name="j" type="fixed"><parent link="palm"/><child link="f"/></joint>
<joint name="k" type="fixed"><parent link="palm"/><child link="g"/></joint>"#,
    );
    let path = write(dir.path(), "urdf/deeper/hand.urdf", &urdf);
    let robot = Robot::load(&path).unwrap();
    // Visual used when there is no collision element; scale applied per geometry.
    let v = volume(&robot, "palm");
    assert!((v - 0.01 * 0.02 * 0.03).abs() < 1e-12, "{v}");
    assert!((volume(&robot, "f") - 0.01 * 0.02 * 0.03).abs() < 1e-12);
    assert!((volume(&robot, "g") - 6e-6).abs() < 1e-12);
    let f = &robot.links[robot.link_index("f").unwrap()];
    assert_eq!(f.visual.len(), 1, "the visual element is kept for display");
}

#[test]
fn mimic_chains_continuous_and_prismatic_joints() {
    let dir = tempfile::tempdir().unwrap();
    let urdf = robot_with(
        r#"<link name="a"/><link name="b"/><link name="c"/><link name="d"/><link name="e"/>
<joint name="lead" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint>
<joint name="m1" type="revolute"><parent link="b"/><child link="c"/><origin xyz="0.1 0 0"/><axis xyz="0 0 1"/>
  <limit lower="-1" upper="1" effort="1" velocity="1"/><mimic joint="lead" multiplier="2" offset="0.1"/></joint>
<joint name="m2" type="revolute"><parent link="c"/><child link="d"/><origin xyz="0.1 0 0"/><axis xyz="0 0 1"/>
  <limit lower="-5" upper="5" effort="1" velocity="1"/><mimic joint="m1" multiplier="-0.5"/></joint>
<joint name="slide" type="prismatic"><parent link="a"/><child link="e"/><axis xyz="0 0 2"/>
  <limit lower="0" upper="0.05" effort="1" velocity="1"/></joint>"#,
    );
    let robot = Robot::load(&write(dir.path(), "r.urdf", &urdf)).unwrap();
    let names: Vec<&str> = robot.dofs.iter().map(|d| d.name.as_str()).collect();
    assert_eq!(names, ["lead", "slide"]);
    let m2 = &robot.joints[robot.joint_index("m2").unwrap()];
    // m2 = -0.5 * m1 = -0.5 * (2 lead + 0.1) = -lead - 0.05
    assert_eq!(
        m2.drive,
        Drive::Dof {
            dof: 0,
            multiplier: -1.0,
            offset: -0.05
        }
    );
    // lead is continuous, but m1's limits [-1, 1] bound it to [(-1 - 0.1) / 2, (1 - 0.1) / 2].
    assert!((robot.dofs[0].lower + 0.55).abs() < 1e-12);
    assert!((robot.dofs[0].upper - 0.45).abs() < 1e-12);
    assert_eq!(
        robot.joints[robot.joint_index("slide").unwrap()].kind,
        JointKind::Prismatic
    );
    let cfg = Configuration {
        base: Isometry3::identity(),
        q: vec![0.3, 0.04],
    };
    let poses = link_poses(&robot, &cfg);
    // The axis "0 0 2" is normalised: the slide moves 0.04 m, not 0.08 m.
    let e = poses[robot.link_index("e").unwrap()].translation.vector;
    assert!((e - Vector3::new(0.0, 0.0, 0.04)).norm() < 1e-12);
    // c sits at 0.1 m along b's x axis rotated by lead = 0.3.
    let c = poses[robot.link_index("c").unwrap()].translation.vector;
    assert!((c - Vector3::new(0.1 * 0.3f64.cos(), 0.1 * 0.3f64.sin(), 0.0)).norm() < 1e-12);
}

#[test]
fn malformed_xml_is_named() {
    let dir = tempfile::tempdir().unwrap();
    let msg = load_err(dir.path(), "<robot name=\"x\"><link name=\"a\">");
    assert_mentions(&msg, &["not a valid URDF"]);
}

#[test]
fn missing_urdf_and_mesh_are_named() {
    let dir = tempfile::tempdir().unwrap();
    let err = Robot::load(&dir.path().join("none.urdf"))
        .unwrap_err()
        .to_string();
    assert_mentions(&err, &["none.urdf", "no such file"]);
    let msg = load_err(
        dir.path(),
        &robot_with(
            r#"<link name="palm"><collision><geometry><mesh filename="meshes/palm.stl"/></geometry></collision></link>"#,
        ),
    );
    assert_mentions(&msg, &["link `palm`", "meshes/palm.stl", "no such file"]);
    let msg = load_err(
        dir.path(),
        &robot_with(
            r#"<link name="palm"><collision><geometry><mesh filename="package://nopkg/palm.stl"/></geometry></collision></link>"#,
        ),
    );
    assert_mentions(&msg, &["link `palm`", "package `nopkg`", "not found"]);
}

#[test]
fn broken_mesh_is_named() {
    let dir = tempfile::tempdir().unwrap();
    write(
        dir.path(),
        "bad.obj",
        "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n",
    );
    let msg = load_err(
        dir.path(),
        &robot_with(
            r#"<link name="palm"><collision><geometry><mesh filename="bad.obj"/></geometry></collision></link>"#,
        ),
    );
    assert_mentions(&msg, &["link `palm`", "bad.obj"]);
}

#[test]
fn bad_tree_is_named() {
    let dir = tempfile::tempdir().unwrap();
    let msg = load_err(
        dir.path(),
        &robot_with(r#"<link name="a"/><link name="b"/>"#),
    );
    assert_mentions(&msg, &["2 root links", "a, b"]);
    let msg = load_err(
        dir.path(),
        &robot_with(
            r#"<link name="a"/><joint name="j" type="fixed"><parent link="a"/><child link="ghost"/></joint>"#,
        ),
    );
    assert_mentions(&msg, &["joint `j`", "ghost", "not defined"]);
    let msg = load_err(
        dir.path(),
        &robot_with(
            r#"<link name="a"/><link name="b"/>
<joint name="j" type="fixed"><parent link="a"/><child link="b"/></joint>
<joint name="k" type="fixed"><parent link="b"/><child link="a"/></joint>"#,
        ),
    );
    assert_mentions(&msg, &["cycle"]);
}

#[test]
fn unsupported_joints_and_bad_mimics_are_named() {
    let dir = tempfile::tempdir().unwrap();
    let two = |joint: &str| {
        robot_with(&format!(
            r#"<link name="a"/><link name="b"/><link name="c"/>{joint}"#
        ))
    };
    let msg = load_err(
        dir.path(),
        &two(
            r#"<joint name="free" type="floating"><parent link="a"/><child link="b"/></joint>
<joint name="x" type="fixed"><parent link="a"/><child link="c"/></joint>"#,
        ),
    );
    assert_mentions(&msg, &["joint `free`", "Floating", "not supported"]);
    let msg = load_err(
        dir.path(),
        &two(
            r#"<joint name="m" type="revolute"><parent link="a"/><child link="b"/><limit lower="0" upper="1" effort="1" velocity="1"/><mimic joint="nobody"/></joint>
<joint name="x" type="fixed"><parent link="a"/><child link="c"/></joint>"#,
        ),
    );
    assert_mentions(&msg, &["joint `m`", "nobody", "does not exist"]);
    let msg = load_err(
        dir.path(),
        &two(
            r#"<joint name="p" type="revolute"><parent link="a"/><child link="b"/><limit lower="0" upper="1" effort="1" velocity="1"/><mimic joint="q"/></joint>
<joint name="q" type="revolute"><parent link="a"/><child link="c"/><limit lower="0" upper="1" effort="1" velocity="1"/><mimic joint="p"/></joint>"#,
        ),
    );
    assert_mentions(&msg, &["loops"]);
    let msg = load_err(
        dir.path(),
        &two(
            r#"<joint name="r" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 0"/><limit lower="0" upper="1" effort="1" velocity="1"/></joint>
<joint name="x" type="fixed"><parent link="a"/><child link="c"/></joint>"#,
        ),
    );
    assert_mentions(&msg, &["joint `r`", "axis"]);
    let msg = load_err(
        dir.path(),
        &two(
            r#"<joint name="r" type="revolute"><parent link="a"/><child link="b"/><limit lower="1" upper="0" effort="1" velocity="1"/></joint>
<joint name="x" type="fixed"><parent link="a"/><child link="c"/></joint>"#,
        ),
    );
    assert_mentions(&msg, &["joint `r`", "lower must not exceed upper"]);
}

#[test]
fn a_joint_without_range_is_held_with_a_warning() {
    let dir = tempfile::tempdir().unwrap();
    let urdf = robot_with(
        r#"<link name="a"/><link name="b"/>
<joint name="stuck" type="revolute"><parent link="a"/><child link="b"/></joint>"#,
    );
    let robot = Robot::load(&write(dir.path(), "r.urdf", &urdf)).unwrap();
    assert!(robot.dofs.is_empty());
    assert_eq!(robot.warnings.len(), 1);
    assert_mentions(&robot.warnings[0], &["stuck", "no range"]);
}

#[test]
fn flat_or_invalid_geometry_is_named() {
    let dir = tempfile::tempdir().unwrap();
    let msg = load_err(
        dir.path(),
        &robot_with(
            r#"<link name="plate"><collision><geometry><box size="0.1 0.1 0"/></geometry></collision></link>"#,
        ),
    );
    assert_mentions(&msg, &["link `plate`", "box size z", "> 0"]);
    write(
        dir.path(),
        "flat.obj",
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 4\nf 1 4 3\n",
    );
    let msg = load_err(
        dir.path(),
        &robot_with(
            r#"<link name="sheet"><collision><geometry><mesh filename="flat.obj"/></geometry></collision></link>"#,
        ),
    );
    assert_mentions(&msg, &["link `sheet`", "flat or degenerate"]);
}

#[test]
fn package_paths_are_found_through_ros_package_path() {
    let dir = tempfile::tempdir().unwrap();
    let packages = dir.path().join("workspace/src");
    write(
        &packages,
        "my_hand_description/meshes/palm.stl",
        &box_stl([0.0; 3], [0.05, 0.05, 0.01]),
    );
    let urdf = write(
        &dir.path().join("elsewhere"),
        "hand.urdf",
        &robot_with(
            "<link name=\"palm\"><collision><geometry>\
             <mesh filename=\"package://my_hand_description/meshes/palm.stl\"/>\
             </geometry></collision></link>",
        ),
    );
    let inspect = |ros_package_path: Option<&Path>| {
        let mut command = std::process::Command::new(env!("CARGO_BIN_EXE_grasp-viz"));
        command
            .arg("inspect")
            .arg(&urdf)
            .env_remove("ROS_PACKAGE_PATH");
        if let Some(paths) = ros_package_path {
            command.env("ROS_PACKAGE_PATH", paths);
        }
        let out = command.output().unwrap();
        (
            out.status.code(),
            String::from_utf8_lossy(&out.stderr).into_owned(),
        )
    };
    let (code, stderr) = inspect(None);
    assert_eq!(code, Some(2), "{stderr}");
    assert_mentions(&stderr, &["my_hand_description", "ROS_PACKAGE_PATH"]);
    let (code, stderr) = inspect(Some(&packages));
    assert_eq!(code, Some(0), "{stderr}");
}
