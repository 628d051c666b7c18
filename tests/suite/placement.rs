//! Automatic placement of any hand (`robot.placement = "auto"`, or no base pose) and
//! `grasp-viz new-scene`: the palm toward the object, the closest link 10 mm away, a scene that
//! loads as written; and the errors of hands and scenes that cannot be placed.

use crate::common;

use std::path::{Path, PathBuf};

use grasp_viz::model::robot::{Fingers, Robot};
use grasp_viz::model::scene::{Placement, Scene};
use grasp_viz::plan::placement::{hand_frame, AUTO_GAP};
use grasp_viz::plan::setup::Setup;

fn scene_text(robot: &str, extra: &str) -> String {
    let repo = common::repo();
    format!(
        "[robot]\nurdf = \"{}\"\n{extra}\n[object]\nmesh = \"{}\"\nsize = 0.12\n",
        repo.join(robot).display(),
        repo.join("objects/mug.obj").display()
    )
}

fn parse(text: &str) -> Result<Scene, String> {
    Scene::parse(text, Path::new("/tmp/placement.toml")).map_err(|e| e.to_string())
}

#[test]
fn a_scene_without_a_pose_or_with_placement_auto_is_placed_automatically() {
    let barrett = "robots/barrett/barrett.urdf";
    let auto = |extra: &str| parse(&scene_text(barrett, extra)).unwrap().robot.placement;
    assert_eq!(auto(""), Placement::Auto);
    assert_eq!(auto("placement = \"auto\""), Placement::Auto);
    assert_eq!(auto("base_translation = [0, -0.2, 0]"), Placement::Given);
    assert_eq!(auto("placement = \"given\""), Placement::Given);
    let both = parse(&scene_text(
        barrett,
        "placement = \"auto\"\nbase_rpy = [0, 0, 1]",
    ))
    .unwrap_err();
    assert!(
        both.contains("robot.placement") && both.contains("base_rpy"),
        "{both}"
    );
    let other = parse(&scene_text(barrett, "placement = \"beside\"")).unwrap_err();
    assert!(other.contains("\"auto\" or \"given\""), "{other}");
}

#[test]
fn the_barrett_is_placed_palm_toward_the_mug_ten_mm_away() {
    let scene = parse(&scene_text("robots/barrett/barrett.urdf", "")).unwrap();
    let setup = Setup::load(scene).unwrap();
    let (gap, _) = setup.initial_clearance;
    assert!(
        (AUTO_GAP..AUTO_GAP * 1.03).contains(&gap),
        "closest link {gap} m away"
    );
    // The palm faces the object: the way from the palm to the object's centre is within 30
    // degrees of the hand's approach axis.
    let robot = &setup.robot;
    let hand = hand_frame(robot, &setup.initial.q).unwrap();
    let base = setup.initial.base;
    let palm = base * hand.palm_centre;
    let facing = base.rotation * hand.approach.into_inner();
    let to_object = -palm.coords.normalize();
    let angle = facing.dot(&to_object).clamp(-1.0, 1.0).acos().to_degrees();
    assert!(
        angle < 30.0,
        "the palm faces {angle} degrees away from the object"
    );
    // The palm is the link the fingers branch from.
    assert_eq!(robot.links[Fingers::of(robot).palm].name, "palm");
}

#[test]
fn a_hand_without_fingers_cannot_be_placed_and_says_so() {
    let dir = tempfile::tempdir().unwrap();
    let urdf = dir.path().join("block.urdf");
    std::fs::write(
        &urdf,
        "<robot name=\"block\"><link name=\"block\"><collision><geometry>\
         <box size=\"0.05 0.05 0.05\"/></geometry></collision></link></robot>",
    )
    .unwrap();
    let robot = Robot::load(&urdf).unwrap();
    let message = hand_frame(&robot, &[]).unwrap_err().to_string();
    assert!(
        message.contains("no finger") && message.contains("robot.base_translation"),
        "{message}"
    );
}

#[test]
fn new_scene_writes_a_scene_that_loads_where_it_was_placed() {
    let dir = tempfile::tempdir().unwrap();
    let out: PathBuf = dir.path().join("hands/barrett_mug.toml");
    let out_text = out.display().to_string();
    let new_scene = |hand: &str| {
        common::grasp_viz(&[
            "new-scene",
            "--hand",
            hand,
            "--object",
            "objects/mug.obj",
            "--size",
            "0.12",
            "--out",
            &out_text,
        ])
    };
    let (code, stdout, stderr) = new_scene("robots/barrett/barrett.urdf");
    assert_eq!(code, Some(0), "{stderr}");
    assert!(stdout.contains("10.0 mm"), "{stdout}");
    let text = std::fs::read_to_string(&out).unwrap();
    for part in [
        "base_rotation_xyzw",
        "radius = 0.0050",
        "size = 0.12",
        "urdf = \"../",
    ] {
        assert!(text.contains(part), "`{part}` missing:\n{text}");
    }
    let scene = Scene::load(&out).unwrap();
    assert_eq!(scene.robot.placement, Placement::Given);
    let (gap, _) = Setup::load(scene).unwrap().initial_clearance;
    assert!((AUTO_GAP * 0.99..AUTO_GAP * 1.03).contains(&gap), "{gap}");
    let (code, _, stderr) = new_scene("robots/barrett/absent.urdf");
    assert_eq!(code, Some(2));
    assert!(stderr.contains("absent.urdf"), "{stderr}");
}

/// The Shadow Hand's own URDF (dex-urdf) has two wrist joints between its root and the palm.
/// Placement reads the hand from the palm: bending the wrist carries the palm and the fingers
/// together, so the approach and spread axes seen from the palm do not depend on the wrist's
/// values (before, the half-closed hand bent the wrist as well, and the hand met the object
/// with its fingertips).
#[test]
fn placement_reads_the_hand_from_its_palm_whatever_the_wrist_does() {
    let Some(urdf) = common::fixture("shadow_hand_dexurdf/shadow_hand_right.urdf") else {
        return;
    };
    let robot = Robot::load(&urdf).unwrap();
    let palm = Fingers::of(&robot).palm;
    assert_eq!(robot.links[palm].name, "palm");
    let mut q: Vec<f64> = robot.dofs.iter().map(|d| d.default_value()).collect();
    let seen_from_palm = |q: &[f64]| {
        let hand = hand_frame(&robot, q).unwrap();
        let poses = grasp_viz::model::kinematics::link_poses(
            &robot,
            &grasp_viz::model::kinematics::Configuration {
                base: nalgebra::Isometry3::identity(),
                q: q.to_vec(),
            },
        );
        let to_palm = poses[palm].rotation.inverse();
        (to_palm * hand.approach, to_palm * hand.spread)
    };
    let straight = seen_from_palm(&q);
    for (name, value) in [("WRJ1", 0.3), ("WRJ2", -0.3)] {
        let k = robot
            .dofs
            .iter()
            .position(|d| robot.joints[d.joint].name == name)
            .unwrap();
        q[k] = value;
    }
    let bent = seen_from_palm(&q);
    for (a, b, axis) in [
        (straight.0, bent.0, "approach"),
        (straight.1, bent.1, "spread"),
    ] {
        let turned = (a.into_inner() - b.into_inner()).norm();
        assert!(
            turned < 1e-9,
            "the {axis} axis turned {turned} rad with the wrist"
        );
    }
}

/// `grasp-viz inspect HAND.urdf` prints what placement reads from the tree: the palm, the axes,
/// and each finger with the way its DOFs close and which are flexions (the spreads and the
/// thumb's joints are not).
#[test]
fn inspect_prints_the_palm_the_fingers_and_how_they_close() {
    let urdf = common::repo().join("robots/shadow/shadow_hand_right_coupled.urdf");
    let (code, out, err) = common::grasp_viz(&["inspect", &urdf.display().to_string()]);
    assert_eq!(code, Some(0), "{err}");
    for part in [
        "palm `palm`; approach axis",
        "5 fingers, each closing",
        "ffknuckle              FFJ4 +, FFJ3 + flexion, FFJ2 + flexion",
        "thbase                 THJ5 +, THJ4 +, THJ3 +, THJ2 +, THJ1 +",
        "thumb `thbase`",
    ] {
        assert!(out.contains(part), "inspect lacks `{part}`:\n{out}");
    }
    let robot = Robot::load(&urdf).unwrap();
    let q: Vec<f64> = robot.dofs.iter().map(|d| d.default_value()).collect();
    let hand = grasp_viz::plan::placement::read_hand(&robot, &q).unwrap();
    assert_eq!(hand.frame, hand_frame(&robot, &q).unwrap());
    // Every DOF of the Shadow Hand is a finger's, and each is listed once.
    let mut listed: Vec<usize> = hand.closing.iter().flatten().map(|&(k, _)| k).collect();
    listed.sort_unstable();
    assert_eq!(listed, (0..robot.dofs.len()).collect::<Vec<_>>());
}

/// A gripper of two fingers standing opposite each other on a palm, 40 mm apart, each closing
/// toward the other.
const TWO_FINGERS: &str = "<robot name=\"two_fingers\">\
  <link name=\"palm\"><collision><geometry><box size=\"0.06 0.03 0.01\"/></geometry></collision></link>\
  <link name=\"left\"><collision><origin xyz=\"0 0 0.03\"/>\
    <geometry><box size=\"0.01 0.02 0.06\"/></geometry></collision></link>\
  <joint name=\"left_flex\" type=\"revolute\"><parent link=\"palm\"/><child link=\"left\"/>\
    <origin xyz=\"-0.02 0 0.005\"/><axis xyz=\"0 1 0\"/>\
    <limit lower=\"0\" upper=\"1.2\" effort=\"1\" velocity=\"1\"/></joint>\
  <link name=\"right\"><collision><origin xyz=\"0 0 0.03\"/>\
    <geometry><box size=\"0.01 0.02 0.06\"/></geometry></collision></link>\
  <joint name=\"right_flex\" type=\"revolute\"><parent link=\"palm\"/><child link=\"right\"/>\
    <origin xyz=\"0.02 0 0.005\"/><axis xyz=\"0 -1 0\"/>\
    <limit lower=\"0\" upper=\"1.2\" effort=\"1\" velocity=\"1\"/></joint></robot>";

/// The thumb is the finger that opposes the others across the grasp: the Barrett's fixed
/// finger, the Shadow's thumb, and on the fixtures (when present) the Allegro's, the Inspire's
/// and the BH282's; a gripper whose two fingers oppose each other alike has none.
#[test]
fn the_thumb_is_the_finger_that_opposes_the_others() {
    let thumb = |urdf: &Path| {
        let robot = Robot::load(urdf).unwrap();
        let q: Vec<f64> = robot.dofs.iter().map(|d| d.default_value()).collect();
        let hand = grasp_viz::plan::placement::read_hand(&robot, &q).unwrap();
        grasp_viz::plan::placement::thumb(&robot, &hand, &q).map(|t| hand.fingers.names[t].clone())
    };
    let repo = common::repo();
    let mut hands = vec![
        (repo.join("robots/barrett/barrett.urdf"), "knuckle_3"),
        (
            repo.join("robots/shadow/shadow_hand_right_coupled.urdf"),
            "thbase",
        ),
    ];
    for (fixture, name) in [
        ("allegro_dexurdf/allegro_hand_right.urdf", "link_12.0"),
        (
            "inspire_dexurdf/inspire_hand_right.urdf",
            "thumb_proximal_base",
        ),
        ("barrett_bh282_robotnik/bh282.urdf", "bh_finger_31_link"),
        ("shadow_hand_dexurdf/shadow_hand_right.urdf", "thbase"),
    ] {
        if let Some(path) = common::fixture(fixture) {
            hands.push((path, name));
        }
    }
    for (urdf, name) in &hands {
        assert_eq!(thumb(urdf).as_deref(), Some(*name), "{}", urdf.display());
    }
    let dir = tempfile::tempdir().unwrap();
    let gripper = dir.path().join("two_fingers.urdf");
    std::fs::write(&gripper, TWO_FINGERS).unwrap();
    assert_eq!(thumb(&gripper), None);
    let (code, out, err) = common::grasp_viz(&["inspect", &gripper.display().to_string()]);
    assert_eq!(code, Some(0), "{err}");
    assert!(out.contains("no thumb"), "{out}");
}
