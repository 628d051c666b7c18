//! The closing stage: every finger that moves toward the object ends touching it (or blocked
//! by another link or its limit), and every configuration it visits is free of object and
//! self-collision by the exact check.

use crate::common;

use nalgebra::{Isometry3, Point3};

use grasp_viz::model::collision::ObjectShape;
use grasp_viz::model::kinematics::Configuration;
use grasp_viz::model::robot::pairs::{meeting_pairs, MEETING_MARGIN};
use grasp_viz::model::robot::Robot;
use grasp_viz::model::scene::Scene;
use grasp_viz::plan::closing::{Closer, ClosingSettings, DofClosing, Stop};
use grasp_viz::plan::setup::Setup;

fn setup(scene: &str) -> Setup {
    let mut scene = Scene::load(&common::repo().join(scene)).unwrap();
    scene.sampling.radius = 0.012; // samples are not used by the stage; keep the set-up fast
    Setup::load(scene).unwrap()
}

fn close_and_check(setup: &Setup) -> Vec<Stop> {
    let settings = ClosingSettings {
        step: 0.02,
        contact_gap: 2e-4,
    };
    let pairs = meeting_pairs(&setup.robot, MEETING_MARGIN);
    // The setup finds them once for every closing of the plan.
    assert_eq!(setup.meeting_pairs, pairs);
    assert_eq!(
        setup.plane_pairs, pairs,
        "d0 2 mm: planes for the same pairs"
    );
    let closer = Closer::new(&setup.robot, &setup.object_shape, &pairs, settings);
    let mut visited = Vec::new();
    let (closed, report) = closer.close(&setup.initial, &mut |cfg| visited.push(cfg.clone()));
    assert!(!visited.is_empty(), "nothing moved");
    visited.push(closed.clone());
    for cfg in &visited {
        let m = setup.grasp_metrics(cfg, 1e-3);
        assert_eq!(m.max_penetration, 0.0, "penetration at {:?}", cfg.q);
        assert!(!m.self_collision, "self-collision at {:?}", cfg.q);
        assert!(m.min_gap > 0.0, "contact at {:?}", cfg.q);
    }
    let closed_metrics = setup.grasp_metrics(&closed, 1e-3);
    for (k, r) in report.iter().enumerate() {
        let dof = &setup.robot.dofs[k];
        assert!(r.travel >= 0.0 && r.travel <= dof.upper - dof.lower + 1e-12);
        match r.stop {
            Stop::NotClosing => assert_eq!(r.travel, 0.0, "{}", dof.name),
            Stop::Limit => {
                let at = closed.q[k];
                let bound = if r.direction > 0.0 {
                    dof.upper
                } else {
                    dof.lower
                };
                assert!(
                    (at - bound).abs() < 1e-9,
                    "{} at {at}, limit {bound}",
                    dof.name
                );
            }
            Stop::Contact | Stop::SelfContact => {}
        }
    }
    assert!(
        closed_metrics.contact_links.len() >= 2,
        "{:?}",
        closed_metrics.contact_links
    );
    report.iter().map(|r| r.stop).collect()
}

#[test]
fn barrett_fingers_close_onto_the_mug_without_collision() {
    let setup = setup("scenes/barrett_mug.toml");
    let stops = close_and_check(&setup);
    let names: Vec<&str> = setup.robot.dofs.iter().map(|d| d.name.as_str()).collect();
    for (name, stop) in names.iter().zip(&stops) {
        if name.starts_with("flex") {
            assert!(
                matches!(stop, Stop::Contact | Stop::SelfContact),
                "{name}: {stop:?}"
            );
        } else {
            // The spread turns the fingers about the palm normal: sideways, not closing.
            assert_eq!(*stop, Stop::NotClosing, "{name}");
        }
    }
}

#[test]
fn shadow_fingers_close_without_collision() {
    let setup = setup("scenes/shadow_bowl.toml");
    let stops = close_and_check(&setup);
    assert!(
        stops.iter().filter(|s| **s == Stop::Contact).count() >= 3,
        "{stops:?}"
    );
}

#[test]
fn further_flexions_curl_after_their_parallel_neighbour_has_stopped() {
    // On the gear the middle and distal links start past the rim: moving J2 at the open pose
    // moves them sideways to the object, so J2 curls only as the proximal joint's follower.
    let setup = setup("scenes/shadow_gear.toml");
    close_and_check(&setup);
    let settings = ClosingSettings {
        step: 0.02,
        contact_gap: 2e-4,
    };
    let pairs = meeting_pairs(&setup.robot, MEETING_MARGIN);
    let closer = Closer::new(&setup.robot, &setup.object_shape, &pairs, settings);
    let mut visited = vec![setup.initial.clone()];
    let (closed, report) = closer.close(&setup.initial, &mut |cfg| visited.push(cfg.clone()));
    let index = |name: &str| {
        setup
            .robot
            .dofs
            .iter()
            .position(|d| d.name == name)
            .unwrap()
    };
    for finger in ["FF", "MF", "RF", "LF"] {
        let (j3, j2) = (index(&format!("{finger}J3")), index(&format!("{finger}J2")));
        assert_eq!(report[j2].after, Some(j3), "{finger}J2: {:?}", report[j2]);
        assert_eq!(report[j2].direction, report[j3].direction, "{finger}");
        assert!(report[j2].travel > 0.0, "{finger}J2 did not curl");
    }
    // A follower moves only once its neighbour is at its final value.
    for (k, r) in report.iter().enumerate() {
        let Some(a) = r.after else { continue };
        for cfg in &visited {
            if cfg.q[k] != setup.initial.q[k] {
                assert_eq!(cfg.q[a], closed.q[a], "{} moved before {} stopped", k, a);
            }
        }
    }
    // The spread joints have no parallel neighbour and stay where they were.
    for finger in ["FF", "MF", "LF"] {
        let j4 = index(&format!("{finger}J4"));
        assert_eq!(report[j4].after, None);
    }
}

/// A palm with two fingers lying flat beside it, opposite: phalanxes hinged 50 mm out on
/// either side (axes -y and +y, so the flexions lift them), each 72 mm long from 12 mm inboard
/// of its hinge, 6 mm thick.
const FLAT_FINGERS: &str = "<robot name=\"flat_fingers\">\
  <link name=\"palm\"><collision><origin xyz=\"0 0 -0.01\"/>\
    <geometry><box size=\"0.06 0.06 0.01\"/></geometry></collision></link>\
  <link name=\"phalanx\"><collision><origin xyz=\"0.024 0 0\"/>\
    <geometry><box size=\"0.072 0.02 0.006\"/></geometry></collision></link>\
  <joint name=\"flex\" type=\"revolute\"><parent link=\"palm\"/><child link=\"phalanx\"/>\
    <origin xyz=\"0.05 0 0\"/><axis xyz=\"0 -1 0\"/>\
    <limit lower=\"0\" upper=\"2.44\" effort=\"1\" velocity=\"1\"/></joint>\
  <link name=\"other\"><collision><origin xyz=\"-0.024 0 0\"/>\
    <geometry><box size=\"0.072 0.02 0.006\"/></geometry></collision></link>\
  <joint name=\"other_flex\" type=\"revolute\"><parent link=\"palm\"/><child link=\"other\"/>\
    <origin xyz=\"-0.05 0 0\"/><axis xyz=\"0 1 0\"/>\
    <limit lower=\"0\" upper=\"2.44\" effort=\"1\" velocity=\"1\"/></joint></robot>";

/// Closes the flat fingers onto a plate 48 mm square, 1 to 24 mm above the hinges' height, its
/// centre `offset` (m) along x from the palm's: what the first finger did.
fn close_the_flat_fingers_onto_a_plate(offset: f64) -> DofClosing {
    let dir = tempfile::tempdir().unwrap();
    let urdf = dir.path().join("flat_fingers.urdf");
    std::fs::write(&urdf, FLAT_FINGERS).unwrap();
    let robot = Robot::load(&urdf).unwrap();
    let plate = common::box_mesh(
        Point3::new(offset - 0.024, -0.024, 0.001),
        Point3::new(offset + 0.024, 0.024, 0.024),
    );
    let object = ObjectShape::new(&plate).unwrap();
    let settings = ClosingSettings {
        step: 0.02,
        contact_gap: 2e-4,
    };
    let closer = Closer::new(&robot, &object, &[], settings);
    let open = Configuration {
        base: Isometry3::identity(),
        q: vec![0.0, 0.0],
    };
    let (_, report) = closer.close(&open, &mut |_| {});
    report[0]
}

#[test]
fn a_finger_lying_flat_below_a_plate_rises_past_its_rim_and_bends_onto_it() {
    // The phalanx's point nearest the plate is on its inboard end, 1 to 3 mm above the hinge's
    // axis and 12 mm from it: the flexion moves it mostly up, not toward the plate (at most
    // 0.24 of its speed), so the sweep over the range decides.
    let closing = close_the_flat_fingers_onto_a_plate(0.0);
    assert_eq!(closing.direction, 1.0, "{closing:?}");
    assert_eq!(closing.stop, Stop::Contact, "{closing:?}");
    // It rises through upright (pi/2) and leans over the plate onto its top edge, which it
    // meets at about 2.3 rad.
    assert!(
        (2.1..2.44).contains(&closing.travel),
        "stopped at {} rad",
        closing.travel
    );
    // The same finger with the plate beyond its tip, 16 mm off: rising, it only leaves it.
    let away = close_the_flat_fingers_onto_a_plate(0.15);
    assert_eq!(away.stop, Stop::NotClosing, "{away:?}");
    assert_eq!(away.travel, 0.0);
}
