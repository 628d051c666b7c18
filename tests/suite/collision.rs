//! The independent collision check (object mesh against link hulls), and the error for a scene
//! whose initial pose is already in collision.

use crate::common;

use grasp_viz::collision::ObjectShape;
use grasp_viz::mesh::TriMesh;
use grasp_viz::robot::ConvexHull;
use grasp_viz::scene::Scene;
use grasp_viz::setup::{Setup, SetupError};
use nalgebra::{Isometry3, Point3};

fn box_mesh(lo: [f64; 3], hi: [f64; 3]) -> TriMesh {
    common::box_mesh(Point3::from(lo), Point3::from(hi))
}

fn cube_hull(half: f64) -> ConvexHull {
    ConvexHull::from_points(&box_mesh([-half; 3], [half; 3]).vertices).unwrap()
}

#[test]
fn gap_contact_crossing_and_containment() {
    let object = ObjectShape::new(&box_mesh([-0.1; 3], [0.1; 3])).unwrap();
    let hull = cube_hull(0.01);
    // 5 cm beyond the +x face.
    let free = object.clearance(&hull, &Isometry3::translation(0.16, 0.0, 0.0));
    assert!(
        !free.intersects && (free.distance - 0.05).abs() < 1e-9,
        "{free:?}"
    );
    // Crossing the face by 4 mm.
    let crossing = object.clearance(&hull, &Isometry3::translation(0.106, 0.0, 0.0));
    assert!(
        crossing.intersects && (crossing.penetration - 0.004).abs() < 1e-9,
        "{crossing:?}"
    );
    // Wholly inside: no surface contact, still a collision.
    let inside = object.clearance(&hull, &Isometry3::translation(0.0, 0.02, 0.0));
    assert!(inside.intersects && inside.penetration > 0.08, "{inside:?}");
}

#[test]
fn an_initial_pose_in_collision_is_an_error() {
    let path = common::repo().join("scenes/barrett_bottle.toml");
    let mut scene = Scene::load(&path).unwrap();
    scene.robot.base_pose = Isometry3::translation(0.0, -0.06, 0.0);
    let err = match Setup::load(scene) {
        Err(e @ SetupError::InitialCollision { .. }) => e.to_string(),
        Err(e) => panic!("wrong error: {e}"),
        Ok(_) => panic!("the palm inside the bottle must be rejected"),
    };
    for part in [
        "barrett_bottle.toml",
        "initial pose is in collision",
        "link `palm`",
        "robot.base_translation",
    ] {
        assert!(err.contains(part), "message lacks `{part}`: {err}");
    }
}
