//! The real third-party hands load, and their kinematics, hulls and pose derivatives are right.
//! Reference values: `../shared/reference/hand-kinematics.md`, sections 1.4 and 3.

use crate::common;

use crate::common::{fixture, TestRng};
use grasp_viz::model::kinematics::{link_jacobians, link_poses, Configuration, BASE_DOFS};
use grasp_viz::model::robot::{Drive, Robot};
use nalgebra::{Isometry3, Matrix3, Point3, Translation3, UnitQuaternion, Vector3};

fn load(relative: &str) -> Option<Robot> {
    fixture(relative).map(|p| Robot::load(&p).unwrap_or_else(|e| panic!("{e}")))
}

/// Every independent joint at the midpoint of its bounds (mimic joints follow).
fn mid(robot: &Robot) -> Configuration {
    Configuration {
        base: Isometry3::identity(),
        q: robot
            .dofs
            .iter()
            .map(|d| 0.5 * (d.lower + d.upper))
            .collect(),
    }
}

fn zero(robot: &Robot) -> Configuration {
    Configuration {
        base: Isometry3::identity(),
        q: vec![0.0; robot.dofs.len()],
    }
}

fn assert_origins(robot: &Robot, reference: &str) {
    let poses_zero = link_poses(robot, &zero(robot));
    let poses_mid = link_poses(robot, &mid(robot));
    let mut checked = 0;
    for line in reference.lines().map(str::trim).filter(|l| !l.is_empty()) {
        let (which, rest) = line.split_once(' ').unwrap();
        let (link, coords) = rest.split_once(' ').unwrap();
        let v: Vec<f64> = coords
            .trim_matches(|c| c == '[' || c == ']')
            .split(',')
            .map(|s| s.trim().parse().unwrap())
            .collect();
        let expected = Vector3::new(v[0], v[1], v[2]);
        let i = robot
            .link_index(link)
            .unwrap_or_else(|| panic!("no link {link}"));
        let poses = if which == "zero" {
            &poses_zero
        } else {
            &poses_mid
        };
        let got = poses[i].translation.vector;
        assert!(
            (got - expected).amax() <= 1e-5,
            "{which} {link}: got {got:?}, expected {expected:?}"
        );
        checked += 1;
    }
    assert!(checked > 0);
}

fn hull_volume(robot: &Robot, link: &str) -> f64 {
    robot.links[robot.link_index(link).unwrap()]
        .hull
        .as_ref()
        .unwrap()
        .volume
}

fn assert_close(got: f64, expected: f64, rel: f64, what: &str) {
    assert!(
        (got - expected).abs() <= rel * expected.abs(),
        "{what}: got {got:.4e}, expected {expected:.4e} (within {rel})"
    );
}

#[test]
fn bh282_structure_mimic_and_kinematics() {
    let Some(robot) = load("barrett_bh282_robotnik/bh282.urdf") else {
        return;
    };
    assert_eq!(robot.links.len(), 12);
    let names: Vec<&str> = robot.dofs.iter().map(|d| d.name.as_str()).collect();
    assert_eq!(names.len(), 4, "{names:?}");
    for n in [
        "bh_j11_joint",
        "bh_j12_joint",
        "bh_j22_joint",
        "bh_j32_joint",
    ] {
        assert!(names.contains(&n), "{n} missing from {names:?}");
    }
    let j21 = &robot.joints[robot.joint_index("bh_j21_joint").unwrap()];
    let j13 = &robot.joints[robot.joint_index("bh_j13_joint").unwrap()];
    let dof_of = |name: &str| robot.dofs.iter().position(|d| d.name == name).unwrap();
    assert_eq!(
        j21.drive,
        Drive::Dof {
            dof: dof_of("bh_j11_joint"),
            multiplier: 1.0,
            offset: 0.0
        }
    );
    assert_eq!(
        j13.drive,
        Drive::Dof {
            dof: dof_of("bh_j12_joint"),
            multiplier: 0.3442622950819672,
            offset: 0.0
        }
    );
    // Flexion bounds: the joint's [0, 2.44] and the distal's [0, 0.84] / 0.344 = [0, 2.44].
    let flex = &robot.dofs[dof_of("bh_j12_joint")];
    assert!((flex.upper - 2.44).abs() < 1e-9, "{}", flex.upper);

    assert_origins(
        &robot,
        "zero bh_finger_13_link [-0.025, -0.11994, 0.0621]
         zero bh_finger_23_link [0.025, -0.11994, 0.0621]
         zero bh_finger_33_link [-0.0, 0.11994, 0.0621]
         mid bh_finger_13_link [-0.09622, -0.0, 0.12581]
         mid bh_finger_23_link [0.09622, 0.0, 0.12581]
         mid bh_finger_33_link [-0.0, 0.07122, 0.12581]",
    );
    // Section 1.4: convex-hull volumes of the STL parts.
    for (link, volume, part) in [
        ("bh_base_link", 3.44e-4, "palm_282"),
        ("bh_finger_11_link", 7.60e-5, "knuckle"),
        ("bh_finger_31_link", 2.32e-5, "knuckle_fixed"),
        ("bh_finger_12_link", 3.86e-5, "finger"),
        ("bh_finger_13_link", 2.40e-5, "finger_tip"),
    ] {
        assert_close(hull_volume(&robot, link), volume, 0.01, part);
    }
}

#[test]
fn bh280_kinematics() {
    let Some(robot) = load("barrett_bh282_robotnik/bh280.urdf") else {
        return;
    };
    assert_eq!(robot.dofs.len(), 4);
    assert_origins(
        &robot,
        "zero bh_finger_13_link [0.025, 0.11994, 0.0784]
         zero bh_finger_23_link [-0.025, 0.11994, 0.0784]
         zero bh_finger_33_link [0.0, -0.11994, 0.0784]
         mid bh_finger_13_link [0.09622, -0.0, 0.14211]
         mid bh_finger_23_link [-0.09622, -0.0, 0.14211]
         mid bh_finger_33_link [0.0, -0.07122, 0.14211]",
    );
    assert_close(
        hull_volume(&robot, "bh_base_link"),
        5.55e-4,
        0.01,
        "palm_280",
    );
}

#[test]
fn shadow_dexurdf_kinematics_and_mm_meshes() {
    let Some(robot) = load("shadow_hand_dexurdf/shadow_hand_right.urdf") else {
        return;
    };
    assert_eq!(robot.links.len(), 33);
    assert_eq!(robot.dofs.len(), 24, "wrist 2 + fingers 22");
    assert_origins(
        &robot,
        "zero fftip [0.01, 0.033, 0.43801]
         zero lftip [0.01, -0.033, 0.42961]
         zero mftip [0.01, 0.011, 0.44201]
         zero rftip [0.01, -0.011, 0.43801]
         zero thtip [0.01858, 0.10294, 0.34495]
         mid fftip [0.07006, 0.00487, 0.37542]
         mid lftip [0.08676, -0.03017, 0.34386]
         mid mftip [0.06964, -0.01749, 0.37552]
         mid rftip [0.07006, -0.03846, 0.36778]
         mid thtip [0.06108, 0.05095, 0.35797]",
    );
    // The distal collision mesh is in mm with scale 0.001 (section 2.2: hull 4.47e-6 m^3).
    assert_close(
        hull_volume(&robot, "ffdistal"),
        4.47e-6,
        0.01,
        "f_distal_pst",
    );
    // Every link with geometry got a hull of metre scale (a missed scale would give 1e9 x).
    for link in &robot.links {
        if let Some(h) = &link.hull {
            assert!(h.volume < 1e-2, "{}: hull volume {}", link.name, h.volume);
        }
    }
}

/// A random configuration inside the bounds, with a random base pose.
fn random_configuration(robot: &Robot, rng: &mut TestRng) -> Configuration {
    let axis = Vector3::new(
        rng.range(-1.0, 1.0),
        rng.range(-1.0, 1.0),
        rng.range(-1.0, 1.0),
    );
    Configuration {
        base: Isometry3::from_parts(
            Translation3::new(
                rng.range(-0.3, 0.3),
                rng.range(-0.3, 0.3),
                rng.range(-0.3, 0.3),
            ),
            UnitQuaternion::from_scaled_axis(axis * 1.5),
        ),
        q: robot
            .dofs
            .iter()
            .map(|d| rng.range(d.lower, d.upper))
            .collect(),
    }
}

/// dR/dtheta and dt/dtheta of every link against central differences, 1e-6 relative.
fn check_jacobians(robot: &Robot, seed: u64) {
    let mut rng = TestRng::new(seed);
    let h = 1e-6;
    for _ in 0..5 {
        let cfg = random_configuration(robot, &mut rng);
        let (poses, jacobians) = link_jacobians(robot, &cfg);
        let n = cfg.dimension();
        // Scale of the derivatives, for a relative tolerance.
        let scale = jacobians
            .iter()
            .map(|j| j.linear.amax().max(j.angular.amax()))
            .fold(0.0, f64::max);
        for k in 0..n {
            let mut delta = vec![0.0; n];
            delta[k] = h;
            let plus = link_poses(robot, &cfg.step(&delta));
            delta[k] = -h;
            let minus = link_poses(robot, &cfg.step(&delta));
            for l in 0..robot.links.len() {
                let fd_t = (plus[l].translation.vector - minus[l].translation.vector) / (2.0 * h);
                let fd_r: Matrix3<f64> = (plus[l].rotation.to_rotation_matrix().into_inner()
                    - minus[l].rotation.to_rotation_matrix().into_inner())
                    / (2.0 * h);
                let w = jacobians[l].angular.column(k).into_owned();
                let v = jacobians[l].linear.column(k).into_owned();
                let r = poses[l].rotation.to_rotation_matrix().into_inner();
                let dr = w.cross_matrix() * r;
                let dt = v + w.cross(&poses[l].translation.vector);
                let err = (fd_t - dt).amax().max((fd_r - dr).amax());
                assert!(
                    err <= 1e-6 * scale.max(1.0),
                    "link {} variable {k} ({}): error {err:.3e}",
                    robot.links[l].name,
                    if k < BASE_DOFS { "base" } else { "joint" }
                );
            }
        }
        // A point on the last link moves as the point Jacobian says.
        let l = robot.links.len() - 1;
        let p_local = Point3::new(0.01, -0.02, 0.03);
        let p = poses[l] * p_local;
        let jp = jacobians[l].point_jacobian(&p);
        for k in 0..n {
            let mut delta = vec![0.0; n];
            delta[k] = h;
            let a = link_poses(robot, &cfg.step(&delta))[l] * p_local;
            delta[k] = -h;
            let b = link_poses(robot, &cfg.step(&delta))[l] * p_local;
            let fd = (a - b) / (2.0 * h);
            assert!((fd - jp.column(k)).amax() <= 1e-6 * scale.max(1.0));
        }
    }
}

#[test]
fn bh282_pose_derivatives_match_finite_differences() {
    if let Some(robot) = load("barrett_bh282_robotnik/bh282.urdf") {
        check_jacobians(&robot, 1);
    }
}

#[test]
fn shadow_pose_derivatives_match_finite_differences() {
    if let Some(robot) = load("shadow_hand_dexurdf/shadow_hand_right.urdf") {
        check_jacobians(&robot, 2);
    }
}

/// Our own Barrett URDF has bh282's kinematics: every link pose agrees for random
/// configurations (its DOFs map one to one onto bh282's).
#[test]
fn our_barrett_matches_bh282() {
    let Some(reference) = load("barrett_bh282_robotnik/bh282.urdf") else {
        return;
    };
    let ours = Robot::load(&common::repo().join("robots/barrett/barrett.urdf")).unwrap();
    let dofs = [
        ("spread_1", "bh_j11_joint"),
        ("flex_1", "bh_j12_joint"),
        ("flex_2", "bh_j22_joint"),
        ("flex_3", "bh_j32_joint"),
    ];
    let links = [("palm", "bh_base_link")]
        .into_iter()
        .map(|(a, b)| (a.to_string(), b.to_string()))
        .chain((1..=3).flat_map(|f| {
            [("knuckle", 1), ("proximal", 2), ("distal", 3)]
                .map(|(name, k)| (format!("{name}_{f}"), format!("bh_finger_{f}{k}_link")))
        }));
    let links: Vec<(String, String)> = links.collect();
    assert_eq!(ours.dofs.len(), 4);
    let mut rng = TestRng::new(5);
    for _ in 0..50 {
        let cfg = random_configuration(&ours, &mut rng);
        let mut q_ref = vec![0.0; reference.dofs.len()];
        for (mine, theirs) in dofs {
            let i = ours.dofs.iter().position(|d| d.name == mine).unwrap();
            let j = reference
                .dofs
                .iter()
                .position(|d| d.name == theirs)
                .unwrap();
            q_ref[j] = cfg.q[i];
        }
        let cfg_ref = Configuration {
            base: cfg.base,
            q: q_ref,
        };
        let (a, b) = (link_poses(&ours, &cfg), link_poses(&reference, &cfg_ref));
        for (mine, theirs) in &links {
            let pa = a[ours.link_index(mine).unwrap()];
            let pb = b[reference.link_index(theirs).unwrap()];
            let err = (pa.translation.vector - pb.translation.vector).amax().max(
                (pa.rotation.to_rotation_matrix().into_inner()
                    - pb.rotation.to_rotation_matrix().into_inner())
                .amax(),
            );
            assert!(err < 1e-9, "{mine} vs {theirs}: {err}");
        }
    }
}
