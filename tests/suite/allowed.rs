//! The allowed-collision matrix: pairs overlapping at rest are allowed (and then neither kept
//! apart nor counted as self-collision), an SRDF beside the URDF or named by the scene and the
//! scene's `robot.allow_collision` add pairs, and every name they give is checked.

use crate::common;

use std::path::{Path, PathBuf};

use grasp_viz::model::robot::pairs::{collision_pairs, non_adjacent_pairs};
use grasp_viz::model::robot::{AllowReason, Robot};
use grasp_viz::model::scene::Scene;
use grasp_viz::plan::setup::Setup;

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

fn boxed(name: &str, xyz: &str, size: &str) -> String {
    format!(
        "<link name=\"{name}\"><collision><origin xyz=\"{xyz}\"/><geometry><box size=\"{size}\"/>\
         </geometry></collision></link>\n"
    )
}

/// A palm with a finger of two links: the tip (non-adjacent to the palm) is modelled reaching
/// back into the palm's box, as real collision meshes overlap at rest; a second finger's tip
/// stays clear.
fn overlapping_hand() -> String {
    let mut urdf = String::from("<robot name=\"overlap\">\n");
    urdf += &boxed("palm", "0 0 0", "0.1 0.1 0.02");
    for (finger, x) in [("a", 0.04), ("b", -0.04)] {
        urdf += &boxed(&format!("{finger}_base"), "0 0 0.05", "0.02 0.02 0.04");
        let tip_z = if finger == "a" { -0.04 } else { 0.04 };
        urdf += &boxed(
            &format!("{finger}_tip"),
            &format!("0 0 {tip_z}"),
            "0.02 0.02 0.02",
        );
        urdf += &format!(
            "<joint name=\"{finger}_fix\" type=\"fixed\"><parent link=\"palm\"/>\
             <child link=\"{finger}_base\"/><origin xyz=\"{x} 0 0\"/></joint>\n\
             <joint name=\"{finger}_flex\" type=\"revolute\"><parent link=\"{finger}_base\"/>\
             <child link=\"{finger}_tip\"/><origin xyz=\"0 0 0.05\"/><axis xyz=\"0 0 1\"/>\
             <limit lower=\"0\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n"
        );
    }
    urdf + "</robot>\n"
}

fn pair(robot: &Robot, a: &str, b: &str) -> (usize, usize) {
    let (p, q) = (robot.link_index(a).unwrap(), robot.link_index(b).unwrap());
    (p.min(q), p.max(q))
}

#[test]
fn pairs_overlapping_at_rest_are_allowed_and_not_kept_apart() {
    let dir = tempfile::tempdir().unwrap();
    let robot = Robot::load(&write(dir.path(), "hand.urdf", &overlapping_hand())).unwrap();
    let overlapping = pair(&robot, "palm", "a_tip");
    let clear = pair(&robot, "palm", "b_tip");
    assert!(non_adjacent_pairs(&robot).contains(&overlapping));
    assert!(!collision_pairs(&robot).contains(&overlapping));
    assert!(collision_pairs(&robot).contains(&clear));
    let disabled = robot.disabled_pairs();
    assert!(disabled.contains(&("palm".into(), "a_tip".into(), AllowReason::Default)));
    assert!(disabled.contains(&("palm".into(), "a_base".into(), AllowReason::Adjacent)));
    assert!(!disabled.iter().any(|(a, b, _)| a == "palm" && b == "b_tip"));
}

#[test]
fn an_srdf_beside_the_urdf_disables_its_pairs_and_names_unknown_links() {
    let dir = tempfile::tempdir().unwrap();
    let urdf = write(dir.path(), "hand.urdf", &overlapping_hand());
    write(
        dir.path(),
        "hand.srdf",
        "<robot name=\"overlap\">\n<disable_collisions link1=\"b_tip\" link2=\"palm\" \
         reason=\"Never\"/>\n</robot>\n",
    );
    let robot = Robot::load(&urdf).unwrap();
    let clear = pair(&robot, "palm", "b_tip");
    assert!(!collision_pairs(&robot).contains(&clear));
    assert!(robot
        .disabled_pairs()
        .contains(&("palm".into(), "b_tip".into(), AllowReason::Srdf)));

    write(
        dir.path(),
        "hand.srdf",
        "<robot name=\"overlap\">\n\n<disable_collisions link1=\"palm\" link2=\"thumb\"/>\n</robot>\n",
    );
    let message = Robot::load(&urdf).unwrap_err().to_string();
    for part in ["hand.srdf", "line 3", "link2=\"thumb\"", "no link `thumb`"] {
        assert!(message.contains(part), "`{part}` missing: {message}");
    }
}

/// The error of a scene that should not load.
fn refused(result: Result<Setup, String>) -> String {
    match result {
        Ok(_) => panic!("the scene loaded"),
        Err(message) => message,
    }
}

/// The default scene with `extra` added to its `[robot]` table.
fn mug_scene_with(dir: &Path, extra: &str) -> Result<Setup, String> {
    let text = std::fs::read_to_string(common::repo().join("scenes/barrett_mug.toml")).unwrap();
    let repo = common::repo().display().to_string();
    let text = text
        .replace("\"../", &format!("\"{repo}/"))
        .replace("[robot]\n", &format!("[robot]\n{extra}\n"));
    let path = write(dir, "scene.toml", &text);
    let scene = Scene::load(&path).map_err(|e| e.to_string())?;
    Setup::load(scene).map_err(|e| e.to_string())
}

#[test]
fn a_scene_allows_pairs_by_name_and_refuses_unknown_ones() {
    let dir = tempfile::tempdir().unwrap();
    let setup = mug_scene_with(
        dir.path(),
        "allow_collision = [[\"distal_1\", \"distal_2\"]]",
    )
    .unwrap();
    let robot = &setup.robot;
    assert!(!collision_pairs(robot).contains(&pair(robot, "distal_1", "distal_2")));
    assert!(robot.disabled_pairs().contains(&(
        "distal_1".into(),
        "distal_2".into(),
        AllowReason::Scene
    )));

    let message = refused(mug_scene_with(
        dir.path(),
        "allow_collision = [[\"distal_1\", \"thumb\"]]",
    ));
    for part in ["robot.allow_collision[0]", "`thumb`", "distal_3"] {
        assert!(message.contains(part), "`{part}` missing: {message}");
    }
    let srdf = write(
        dir.path(),
        "hand.srdf",
        "<robot name=\"bh\"><disable_collisions link1=\"distal_1\" link2=\"distal_3\"/></robot>",
    );
    let setup = mug_scene_with(dir.path(), &format!("srdf = \"{}\"", srdf.display())).unwrap();
    let robot = &setup.robot;
    assert!(!collision_pairs(robot).contains(&pair(robot, "distal_1", "distal_3")));
    let message = refused(mug_scene_with(dir.path(), "srdf = \"absent.srdf\""));
    assert!(message.contains("robot.srdf"), "{message}");
}

#[test]
fn the_inspire_hand_loads_with_its_overlapping_thumb_allowed() {
    let Some(urdf) = common::fixture("inspire_dexurdf/inspire_hand_right.urdf") else {
        return;
    };
    let robot = Robot::load(&urdf).unwrap();
    let thumb = pair(&robot, "hand_base_link", "thumb_proximal");
    assert!(!collision_pairs(&robot).contains(&thumb));
    assert!(robot.disabled_pairs().contains(&(
        "hand_base_link".into(),
        "thumb_proximal".into(),
        AllowReason::Default
    )));
}

#[test]
fn a_hand_whose_every_pair_intersects_is_refused_by_name() {
    let dir = tempfile::tempdir().unwrap();
    // Every link's box at the origin: all of them overlap at every pose.
    let mut urdf = String::from("<robot name=\"heap\">\n");
    urdf += &boxed("palm", "0 0 0", "0.05 0.05 0.05");
    for finger in ["a", "b"] {
        for (link, parent) in [
            ("base", "palm".to_string()),
            ("tip", format!("{finger}_base")),
        ] {
            urdf += &boxed(&format!("{finger}_{link}"), "0 0 0", "0.04 0.04 0.04");
            urdf += &format!(
                "<joint name=\"{finger}_{link}_j\" type=\"revolute\"><parent link=\"{parent}\"/>\
                 <child link=\"{finger}_{link}\"/><axis xyz=\"0 0 1\"/>\
                 <limit lower=\"0\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n"
            );
        }
    }
    urdf += "</robot>\n";
    let message = Robot::load(&write(dir.path(), "heap.urdf", &urdf))
        .unwrap_err()
        .to_string();
    for part in ["heap.urdf", "every one of the", "<origin>"] {
        assert!(message.contains(part), "`{part}` missing: {message}");
    }
}
