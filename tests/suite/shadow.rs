//! The project's Shadow Dexterous Hand (`robots/shadow/`): kinematics against the dex-urdf
//! fixture, the shipped files, the hulls, and the self-collision pairs derived from the model
//! (`grasp_viz::model::robot::pairs`), which are also checked on the Barrett.

use std::collections::HashSet;
use std::path::PathBuf;

use crate::common::{fixture, repo, TestRng};
use grasp_viz::ipcc::barrier::SelfCollision;
use grasp_viz::model::kinematics::{link_poses, Configuration};
use grasp_viz::model::robot::pairs::non_adjacent_pairs;
use grasp_viz::model::robot::pairs::{meeting_pairs, verdict, Verdict, MEETING_MARGIN};
use grasp_viz::model::robot::{Drive, Robot};
use nalgebra::Isometry3;

const FIXTURE: &str = "shadow_hand_dexurdf/shadow_hand_right.urdf";

fn shipped(file: &str) -> PathBuf {
    repo().join("robots/shadow").join(file)
}

fn load(path: &std::path::Path) -> Robot {
    Robot::load(path).unwrap_or_else(|e| panic!("{e}"))
}

fn independent() -> Robot {
    load(&shipped("shadow_hand_right.urdf"))
}

fn coupled() -> Robot {
    load(&shipped("shadow_hand_right_coupled.urdf"))
}

/// `zero`: every joint 0; `mid`: every independent joint at the midpoint of its bounds
/// (hand-kinematics.md section 3).
fn config(robot: &Robot, which: &str, base: Isometry3<f64>) -> Configuration {
    let q = robot
        .dofs
        .iter()
        .map(|d| match which {
            "zero" => 0.0,
            _ => 0.5 * (d.lower + d.upper),
        })
        .collect();
    Configuration { base, q }
}

fn pose_of(robot: &Robot, poses: &[Isometry3<f64>], link: &str) -> Isometry3<f64> {
    poses[robot
        .link_index(link)
        .unwrap_or_else(|| panic!("no link `{link}`"))]
}

const TIPS: [&str; 5] = ["fftip", "mftip", "rftip", "lftip", "thtip"];

/// Our hand placed at the fixture's palm pose: every link the two share (not only the tips)
/// coincides with the fixture's, at `zero` and `mid`. For the coupled file `mid` is the same
/// configuration, since J1 and J2 have the same limits.
#[test]
fn forward_kinematics_agrees_with_the_fixture() {
    let Some(path) = fixture(FIXTURE) else { return };
    let reference = load(&path);
    for ours in [independent(), coupled()] {
        let mut worst: f64 = 0.0;
        for which in ["zero", "mid"] {
            let theirs = link_poses(
                &reference,
                &config(&reference, which, Isometry3::identity()),
            );
            let palm = pose_of(&reference, &theirs, "palm");
            let mine = link_poses(&ours, &config(&ours, which, palm));
            for link in &ours.links {
                let (a, b) = (
                    pose_of(&ours, &mine, &link.name),
                    pose_of(&reference, &theirs, &link.name),
                );
                let dt = (a.translation.vector - b.translation.vector).amax();
                let dr = a.rotation.angle_to(&b.rotation);
                assert!(
                    dt <= 1e-5 && dr <= 1e-5,
                    "{} {which} {}: {dt:.2e} m, {dr:.2e} rad",
                    ours.name,
                    link.name
                );
                worst = worst.max(dt);
            }
            for tip in TIPS {
                let d = pose_of(&ours, &mine, tip).translation.vector
                    - pose_of(&reference, &theirs, tip).translation.vector;
                assert!(d.norm() <= 1e-5, "{which} {tip}: {d:?}");
            }
        }
        eprintln!(
            "{}: largest link-origin difference {worst:.2e} m",
            ours.name
        );
    }
}

/// The fixture's own FK reproduces the tip table of hand-kinematics.md section 3, so the
/// joint values above are the ones the table was made with.
#[test]
fn fixture_tips_match_the_reference_table() {
    let Some(path) = fixture(FIXTURE) else { return };
    let reference = load(&path);
    let table = [
        ("zero", "fftip", [0.01, 0.033, 0.43801]),
        ("zero", "lftip", [0.01, -0.033, 0.42961]),
        ("zero", "mftip", [0.01, 0.011, 0.44201]),
        ("zero", "rftip", [0.01, -0.011, 0.43801]),
        ("zero", "thtip", [0.01858, 0.10294, 0.34495]),
        ("mid", "fftip", [0.07006, 0.00487, 0.37542]),
        ("mid", "lftip", [0.08676, -0.03017, 0.34386]),
        ("mid", "mftip", [0.06964, -0.01749, 0.37552]),
        ("mid", "rftip", [0.07006, -0.03846, 0.36778]),
        ("mid", "thtip", [0.06108, 0.05095, 0.35797]),
    ];
    for (which, tip, expected) in table {
        let poses = link_poses(
            &reference,
            &config(&reference, which, Isometry3::identity()),
        );
        let got = pose_of(&reference, &poses, tip).translation.vector;
        let d = (got - nalgebra::Vector3::from(expected)).amax();
        assert!(d <= 1e-5, "{which} {tip}: got {got:?}");
    }
}

const LINKS: [&str; 28] = [
    "palm",
    "ffknuckle",
    "ffproximal",
    "ffmiddle",
    "ffdistal",
    "fftip",
    "mfknuckle",
    "mfproximal",
    "mfmiddle",
    "mfdistal",
    "mftip",
    "rfknuckle",
    "rfproximal",
    "rfmiddle",
    "rfdistal",
    "rftip",
    "lfmetacarpal",
    "lfknuckle",
    "lfproximal",
    "lfmiddle",
    "lfdistal",
    "lftip",
    "thbase",
    "thproximal",
    "thhub",
    "thmiddle",
    "thdistal",
    "thtip",
];

#[test]
fn the_files_load_with_their_links_and_dofs() {
    for (robot, dofs) in [(independent(), 22), (coupled(), 18)] {
        assert_eq!(robot.dofs.len(), dofs, "{}", robot.name);
        assert_eq!(robot.links[0].name, "palm");
        let names: HashSet<&str> = robot.links.iter().map(|l| l.name.as_str()).collect();
        assert_eq!(names, LINKS.into_iter().collect(), "{}", robot.name);
        for link in &robot.links {
            let bare = link.name == "thbase" || link.name.ends_with("tip");
            assert_eq!(link.hull.is_none(), bare, "{}", link.name);
            if let Some(h) = &link.hull {
                assert!(
                    h.vertex_count() <= 48,
                    "{}: {}",
                    link.name,
                    h.vertex_count()
                );
                assert!(!link.visual.is_empty(), "{} has no visual", link.name);
            }
        }
    }
    // Coupled: every J1 but the thumb's is J2 of its finger, multiplier 1.
    let c = coupled();
    for f in ["FF", "MF", "RF", "LF"] {
        let j1 = &c.joints[c.joint_index(&format!("{f}J1")).unwrap()];
        let j2 = &c.joints[c.joint_index(&format!("{f}J2")).unwrap()];
        let (
            Drive::Dof {
                dof: a,
                multiplier,
                offset,
            },
            Drive::Dof { dof: b, .. },
        ) = (j1.drive, j2.drive)
        else {
            panic!("{f}J1 and {f}J2 must move");
        };
        assert_eq!((a, multiplier, offset), (b, 1.0, 0.0), "{f}J1");
    }
    assert!(c.dofs.iter().any(|d| d.name == "THJ1"));
    if let Some(path) = fixture(FIXTURE) {
        assert_eq!(load(&path).dofs.len(), 24);
    }
}

/// Names, origins, axes, limits and efforts of every joint as in the fixture (which has them
/// from sr_common); read with urdf-rs so the effort is compared too.
#[test]
fn joints_match_the_fixture_by_name() {
    let Some(path) = fixture(FIXTURE) else { return };
    let theirs = urdf_rs::read_file(&path).unwrap();
    for file in ["shadow_hand_right.urdf", "shadow_hand_right_coupled.urdf"] {
        let ours = urdf_rs::read_file(shipped(file)).unwrap();
        assert_eq!(ours.joints.len(), 27, "{file}: 22 revolute + 5 tips");
        for j in &ours.joints {
            let t = theirs
                .joints
                .iter()
                .find(|t| t.name == j.name)
                .unwrap_or_else(|| panic!("{file}: the fixture has no joint `{}`", j.name));
            assert_eq!(
                (&j.parent.link, &j.child.link),
                (&t.parent.link, &t.child.link)
            );
            let close = |a: [f64; 3], b: [f64; 3], tol: f64| {
                a.iter().zip(&b).all(|(x, y)| (x - y).abs() <= tol)
            };
            assert!(
                close(j.origin.xyz.0, t.origin.xyz.0, 1e-12),
                "{} xyz",
                j.name
            );
            assert!(
                close(j.origin.rpy.0, t.origin.rpy.0, 1e-9),
                "{} rpy",
                j.name
            );
            assert_eq!(j.joint_type, t.joint_type, "{}", j.name);
            if j.joint_type == urdf_rs::JointType::Revolute {
                assert!(close(j.axis.xyz.0, t.axis.xyz.0, 0.0), "{} axis", j.name);
                let l = [
                    j.limit.lower,
                    j.limit.upper,
                    j.limit.effort,
                    j.limit.velocity,
                ];
                let m = [
                    t.limit.lower,
                    t.limit.upper,
                    t.limit.effort,
                    t.limit.velocity,
                ];
                for (a, b) in l.iter().zip(&m) {
                    assert!((a - b).abs() <= 1e-9, "{} limits {l:?} vs {m:?}", j.name);
                }
            }
        }
    }
}

#[test]
fn inspect_passes_on_the_fixture_and_both_files() {
    let mut files = vec![
        (shipped("shadow_hand_right.urdf"), 22),
        (shipped("shadow_hand_right_coupled.urdf"), 18),
    ];
    files.extend(fixture(FIXTURE).map(|p| (p, 24)));
    for (path, dofs) in files {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_grasp-viz"))
            .arg("inspect")
            .arg(&path)
            .output()
            .unwrap();
        let stdout = String::from_utf8_lossy(&out.stdout);
        assert!(
            out.status.success(),
            "{}: {}\n{stdout}",
            path.display(),
            String::from_utf8_lossy(&out.stderr)
        );
        let expected = format!("6 (floating base) + {dofs} joints");
        assert!(stdout.contains(&expected), "{}:\n{stdout}", path.display());
    }
}

/// Uniform in the bounds, with a third of the values pushed to a bound, which is where links
/// come closest.
fn random_configs(robot: &Robot, count: usize, seed: u64) -> Vec<Configuration> {
    let mut rng = TestRng::new(seed);
    (0..count)
        .map(|_| Configuration {
            base: Isometry3::identity(),
            q: robot
                .dofs
                .iter()
                .map(|d| match rng.range(0.0, 6.0) as usize {
                    0 => d.lower,
                    1 => d.upper,
                    _ => rng.range(d.lower, d.upper),
                })
                .collect(),
        })
        .collect()
}

fn hull_distance(robot: &Robot, poses: &[Isometry3<f64>], p: usize, q: usize) -> f64 {
    let (a, b) = (
        &robot.links[p].hull.as_ref().unwrap().polyhedron,
        &robot.links[q].hull.as_ref().unwrap().polyhedron,
    );
    parry3d_f64::query::distance(&poses[p], a, &poses[q], b).unwrap()
}

/// Every non-adjacent pair that comes within `within` (m) in the sampling is kept.
fn assert_sampled_pairs_kept(robot: &Robot, configs: &[Configuration], within: f64) -> usize {
    let all = non_adjacent_pairs(robot);
    let kept: HashSet<(usize, usize)> = meeting_pairs(robot, MEETING_MARGIN).into_iter().collect();
    assert!(kept.iter().all(|pair| all.contains(pair)), "not a subset");
    let mut seen = HashSet::new();
    for cfg in configs {
        let poses = link_poses(robot, cfg);
        for &(p, q) in &all {
            if hull_distance(robot, &poses, p, q) <= within {
                seen.insert((p, q));
                assert!(
                    kept.contains(&(p, q)),
                    "{}: ({}, {}) comes within {within} m at {:?} but was dropped",
                    robot.name,
                    robot.links[p].name,
                    robot.links[q].name,
                    cfg.q
                );
            }
        }
    }
    seen.len()
}

#[test]
fn derived_pairs_keep_every_pair_that_comes_close_on_the_shadow() {
    for robot in [independent(), coupled()] {
        let configs = random_configs(&robot, 3000, 7);
        let seen = assert_sampled_pairs_kept(&robot, &configs, 1e-3);
        let kept = meeting_pairs(&robot, MEETING_MARGIN).len();
        eprintln!(
            "{}: {} non-adjacent pairs, {kept} kept, {seen} seen within 1 mm",
            robot.name,
            non_adjacent_pairs(&robot).len()
        );
        assert!(seen > 0 && kept < non_adjacent_pairs(&robot).len());
    }
}

/// On the Barrett: a 9^4 grid over the whole joint space plus random samples; every pair of the
/// old function that comes within 3 mm is kept.
#[test]
fn derived_pairs_keep_every_pair_that_comes_close_on_the_barrett() {
    let robot = load(&repo().join("robots/barrett/barrett.urdf"));
    let mut configs = random_configs(&robot, 3000, 11);
    for i in 0..9usize.pow(4) {
        let q = robot
            .dofs
            .iter()
            .enumerate()
            .map(|(k, d)| {
                d.lower + (d.upper - d.lower) * ((i / 9usize.pow(k as u32)) % 9) as f64 / 8.0
            })
            .collect();
        configs.push(Configuration {
            base: Isometry3::identity(),
            q,
        });
    }
    let seen = assert_sampled_pairs_kept(&robot, &configs, 3e-3);
    eprintln!(
        "barrett: {} non-adjacent pairs, {} kept, {seen} seen within 3 mm",
        non_adjacent_pairs(&robot).len(),
        meeting_pairs(&robot, MEETING_MARGIN).len()
    );
}

/// A witness is a real configuration inside the bounds at which the pair is within the margin.
#[test]
fn witnesses_are_real() {
    let robot = independent();
    let mut witnesses = 0;
    for (p, q) in non_adjacent_pairs(&robot) {
        if let Verdict::Meets { q: values } = verdict(&robot, p, q, MEETING_MARGIN) {
            for (v, d) in values.iter().zip(&robot.dofs) {
                assert!(*v >= d.lower && *v <= d.upper);
            }
            let cfg = Configuration {
                base: Isometry3::identity(),
                q: values,
            };
            let poses = link_poses(&robot, &cfg);
            assert!(hull_distance(&robot, &poses, p, q) <= MEETING_MARGIN);
            witnesses += 1;
        }
    }
    assert!(witnesses > 0);
}

/// At the open pose (every joint at the value nearest 0) no two non-adjacent hulls touch, and
/// the planner's self-collision planes can be built.
#[test]
fn the_open_pose_is_free_of_self_collision() {
    for robot in [independent(), coupled()] {
        let open = Configuration {
            base: Isometry3::identity(),
            q: robot.default_dofs(),
        };
        let poses = link_poses(&robot, &open);
        let mut closest = (f64::INFINITY, String::new());
        for (p, q) in non_adjacent_pairs(&robot) {
            let d = hull_distance(&robot, &poses, p, q);
            if d < closest.0 {
                closest = (
                    d,
                    format!("{} / {}", robot.links[p].name, robot.links[q].name),
                );
            }
        }
        assert!(
            closest.0 > 1e-3,
            "{}: {} at {} m",
            robot.name,
            closest.1,
            closest.0
        );
        eprintln!(
            "{}: closest pair {} at {:.2} mm",
            robot.name,
            closest.1,
            closest.0 * 1e3
        );
        SelfCollision::new(&robot, &poses, 0.002, 1.0).unwrap();
    }
}
