//! The collision barriers (Sec. IV-A, Eq. 7): the clamped log barrier's smoothness, the object
//! barrier and the self-collision plane barrier against central differences and brute force,
//! and the plane update.

use crate::common;

use std::collections::HashSet;

use grasp_viz::ipcc::barrier::{
    barrier, BarrierValue, NeighbourLists, ObjectBarrier, SelfCollision, NEIGHBOUR_SKIN,
};
use grasp_viz::model::kinematics::{link_jacobians, link_poses, Configuration};
use grasp_viz::model::robot::pairs::non_adjacent_pairs;
use grasp_viz::model::robot::Robot;
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
use parry3d_f64::query::PointQuery;

/// Points on a sphere of radius `r` (Fibonacci lattice) centred at the origin.
fn sphere_samples(r: f64, n: usize) -> Vec<Point3<f64>> {
    let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    (0..n)
        .map(|i| {
            let z = 1.0 - 2.0 * (i as f64 + 0.5) / n as f64;
            let s = (1.0 - z * z).sqrt();
            let a = golden * i as f64;
            Point3::from(Vector3::new(s * a.cos(), s * a.sin(), z) * r)
        })
        .collect()
}

fn barrett() -> Robot {
    Robot::load(&common::repo().join("robots/barrett/barrett.urdf")).unwrap()
}

const D0: f64 = 0.01;

/// Hands below the sphere of radius 0.08: the palm top 4 to 6 mm under it, fingers barely bent.
fn near_configs(robot: &Robot, count: usize, seed: u64) -> Vec<Configuration> {
    let mut rng = common::TestRng::new(seed);
    (0..count)
        .map(|_| Configuration {
            base: Isometry3::from_parts(
                Translation3::new(
                    rng.range(-0.01, 0.01),
                    rng.range(-0.01, 0.01),
                    rng.range(-0.146, -0.144),
                ),
                UnitQuaternion::from_scaled_axis(Vector3::new(
                    rng.range(-0.03, 0.03),
                    rng.range(-0.03, 0.03),
                    rng.range(-1.0, 1.0),
                )),
            ),
            q: robot
                .dofs
                .iter()
                .map(|d| rng.range(d.lower, d.upper.min(0.5)))
                .collect(),
        })
        .collect()
}

/// Fingers wrapped around the sphere of radius 0.08, their distal links a few mm from it.
fn wrap_configs(count: usize, seed: u64) -> Vec<Configuration> {
    let mut rng = common::TestRng::new(seed);
    (0..count)
        .map(|_| Configuration {
            base: Isometry3::from_parts(
                Translation3::new(
                    rng.range(-0.002, 0.002),
                    rng.range(-0.002, 0.002),
                    rng.range(-0.161, -0.159),
                ),
                UnitQuaternion::from_scaled_axis(Vector3::new(
                    rng.range(-0.01, 0.01),
                    rng.range(-0.01, 0.01),
                    rng.range(-0.5, 0.5),
                )),
            ),
            q: vec![
                rng.range(0.45, 0.55),
                rng.range(0.84, 0.87),
                rng.range(0.84, 0.87),
                rng.range(0.73, 0.76),
            ],
        })
        .collect()
}

/// Every sample-to-hull distance by parry's own (GJK) projection; 0 inside.
fn brute_distances(robot: &Robot, object: &[Point3<f64>], cfg: &Configuration) -> Vec<f64> {
    let poses = link_poses(robot, cfg);
    let mut out = Vec::new();
    for (l, link) in robot.links.iter().enumerate() {
        let Some(hull) = &link.hull else { continue };
        for x in object {
            let p = hull.polyhedron.project_point(&poses[l], x, true);
            out.push(if p.is_inside {
                0.0
            } else {
                (p.point - x).norm()
            });
        }
    }
    out
}

fn object_value(robot: &Robot, barrier: &ObjectBarrier, cfg: &Configuration) -> BarrierValue {
    let (poses, jacobians) = link_jacobians(robot, cfg);
    barrier.evaluate(&poses, &jacobians, &mut NeighbourLists::default())
}

/// Checks `gradient` against central differences of `f` (h = 1e-7), to 1e-6 of its max entry.
fn check_gradient(cfg: &Configuration, gradient: &[f64], f: impl Fn(&Configuration) -> f64) {
    let scale = gradient.iter().fold(0.0_f64, |m, g| m.max(g.abs()));
    assert!(scale > 0.0, "the gradient must not vanish");
    let h = 1e-7;
    for k in 0..cfg.dimension() {
        let mut delta = vec![0.0; cfg.dimension()];
        delta[k] = h;
        let plus = f(&cfg.step(&delta));
        delta[k] = -h;
        let minus = f(&cfg.step(&delta));
        let fd = (plus - minus) / (2.0 * h);
        assert!(
            (fd - gradient[k]).abs() <= 1e-6 * scale,
            "d/dtheta_{k}: analytic {} vs fd {fd} (scale {scale})",
            gradient[k]
        );
    }
}

#[test]
fn barrier_is_zero_beyond_d0_c2_at_d0_and_infinite_at_contact() {
    for d0 in [1e-3, 0.01, 1.0] {
        for d in [d0, 1.5 * d0, 10.0 * d0] {
            assert_eq!(barrier(d, d0), (0.0, 0.0, 0.0));
        }
        // b, b', b'' tend to 0 at d0 from below (fourth-order zero: b ~ (1 - d/d0)^4).
        for eps in [1e-2, 1e-3, 1e-4] {
            let (b, db, ddb) = barrier(d0 * (1.0 - eps), d0);
            assert!(b > 0.0 && db < 0.0 && ddb > 0.0);
            assert!(b <= 2.0 * eps.powi(4), "b at 1 - {eps}: {b}");
            assert!(db.abs() * d0 <= 8.0 * eps.powi(3), "b' at 1 - {eps}: {db}");
            assert!(
                ddb * d0 * d0 <= 24.0 * eps.powi(2),
                "b'' at 1 - {eps}: {ddb}"
            );
        }
        // The derivatives are the derivatives: central differences of b and b' inside (0, d0),
        // and across d0 (where the one-sided pieces meet with matching b, b', b'').
        for s in [0.01, 0.1, 0.5, 0.9, 0.999, 1.0] {
            let d = s * d0;
            let h = 1e-6 * d0;
            let (_, db, ddb) = barrier(d, d0);
            let (bp, dbp, _) = barrier(d + h, d0);
            let (bm, dbm, _) = barrier(d - h, d0);
            let fd1 = (bp - bm) / (2.0 * h);
            let fd2 = (dbp - dbm) / (2.0 * h);
            assert!(
                (fd1 - db).abs() <= 1e-6 * db.abs().max(1.0 / d0),
                "b' at s {s}: {db} vs {fd1}"
            );
            assert!(
                (fd2 - ddb).abs() <= 1e-5 * ddb.abs().max(1.0 / (d0 * d0)),
                "b'' at s {s}: {ddb} vs {fd2}"
            );
        }
        // Decreasing towards contact and unbounded.
        let mut last = 0.0;
        for k in 1..=12 {
            let (b, _, _) = barrier(d0 * 10f64.powi(-k), d0);
            assert!(b > last);
            last = b;
        }
        assert!(last > 25.0);
        assert_eq!(barrier(0.0, d0).0, f64::INFINITY);
        assert_eq!(barrier(-d0, d0).0, f64::INFINITY);
    }
}

#[test]
fn object_barrier_gradient_matches_finite_differences() {
    let robot = barrett();
    let object = sphere_samples(0.08, 2000);
    let barrier = ObjectBarrier::new(&robot, &object, D0, 0.7);
    let wrapped = wrap_configs(3, 7);
    for cfg in near_configs(&robot, 4, 5)
        .into_iter()
        .chain(wrapped.clone())
    {
        let v = object_value(&robot, &barrier, &cfg);
        if wrapped.contains(&cfg) {
            // The fingers touch the barrier's reach: every flex joint has a say.
            assert!(
                v.gradient[7..].iter().all(|&g| g != 0.0),
                "{:?}",
                v.gradient
            );
        }
        assert!(
            !v.infeasible,
            "the test configuration must be collision-free"
        );
        assert!(v.min_distance > 0.0 && v.min_distance < D0);
        let active = brute_distances(&robot, &object, &cfg)
            .into_iter()
            .filter(|&d| d < D0)
            .count();
        assert!(active >= 5, "only {active} samples within d0");
        assert!(v.value.is_finite() && v.value > 0.0);
        check_gradient(&cfg, &v.gradient, |c| {
            object_value(&robot, &barrier, c).value
        });
        // The Gauss-Newton Hessian is symmetric positive semidefinite.
        let h = &v.hessian;
        assert!((h - h.transpose()).amax() <= 1e-12 * h.amax());
        let eig = h.clone().symmetric_eigen();
        assert!(eig.eigenvalues.min() >= -1e-9 * h.amax());
    }
}

#[test]
fn object_barrier_min_distance_and_broad_phase_match_brute_force() {
    let robot = barrett();
    let object = sphere_samples(0.08, 2000);
    let barrier = ObjectBarrier::new(&robot, &object, D0, 1.3);
    let mut brute = barrier.clone();
    brute.brute_force = true;
    for cfg in near_configs(&robot, 6, 9)
        .into_iter()
        .chain(wrap_configs(3, 13))
    {
        let v = object_value(&robot, &barrier, &cfg);
        let b = object_value(&robot, &brute, &cfg);
        assert!(
            (v.value - b.value).abs() <= 1e-12 * b.value,
            "{} vs {}",
            v.value,
            b.value
        );
        assert_eq!(v.min_distance, b.min_distance);
        for (x, y) in v.gradient.iter().zip(&b.gradient) {
            assert!(
                (x - y).abs() <= 1e-12 * b.gradient.iter().fold(0.0_f64, |m, g| m.max(g.abs()))
            );
        }
        let min = brute_distances(&robot, &object, &cfg)
            .into_iter()
            .fold(f64::INFINITY, f64::min);
        assert!(min < D0);
        assert!(
            (v.min_distance - min).abs() <= 1e-9,
            "min distance {} vs brute force {min}",
            v.min_distance
        );
    }
    // Far away: nothing within d0, value 0 and min distance +inf.
    let far = Configuration {
        base: Isometry3::translation(0.0, 0.0, -0.3),
        q: robot.default_dofs(),
    };
    let v = object_value(&robot, &barrier, &far);
    assert_eq!(v.value, 0.0);
    assert_eq!(v.min_distance, f64::INFINITY);
    assert!(v.gradient.iter().all(|&g| g == 0.0));
}

/// The neighbour lists carried along a path of small and large steps (a quarter of the skin up
/// to twice it, so some lists are kept for several steps and some remade) give the barrier of
/// fresh lists to the bit, at every step.
#[test]
fn object_barrier_with_carried_neighbour_lists_equals_fresh_lists() {
    let robot = barrett();
    let object = sphere_samples(0.08, 2000);
    let barrier = ObjectBarrier::new(&robot, &object, D0, 1.0);
    let mut rng = common::TestRng::new(21);
    let mut lists = NeighbourLists::default();
    let mut within = 0;
    for start in wrap_configs(3, 17) {
        let mut cfg = start;
        for step in 0..40 {
            let (poses, jacobians) = link_jacobians(&robot, &cfg);
            let carried = barrier.evaluate(&poses, &jacobians, &mut lists);
            let fresh = barrier.evaluate(&poses, &jacobians, &mut NeighbourLists::default());
            assert_eq!(carried, fresh, "step {step}");
            within += usize::from(carried.min_distance < D0);
            // Steps of a quarter of the skin mostly, every fifth one twice the skin (in
            // metres at the base; joint steps of the same size in radians).
            let size = if step % 5 == 4 { 2.0 } else { 0.25 } * NEIGHBOUR_SKIN;
            let delta: Vec<f64> = (0..cfg.dimension())
                .map(|_| rng.range(-size, size) / 3.0)
                .collect();
            cfg = cfg.step(&delta);
        }
    }
    assert!(
        within > 20,
        "the paths must stay near the object ({within} steps within d0)"
    );
}

#[test]
fn object_barrier_is_infinite_when_a_sample_is_inside_a_hull() {
    let robot = barrett();
    let object = sphere_samples(0.08, 2000);
    let barrier = ObjectBarrier::new(&robot, &object, D0, 1.0);
    // The palm top (z = 0.06 in the palm frame) 1 cm into the sphere.
    let cfg = Configuration {
        base: Isometry3::translation(0.0, 0.0, -0.13),
        q: robot.default_dofs(),
    };
    assert!(brute_distances(&robot, &object, &cfg).contains(&0.0));
    let v = object_value(&robot, &barrier, &cfg);
    assert!(v.infeasible);
    assert_eq!(v.value, f64::INFINITY);
    assert_eq!(v.min_distance, 0.0);
    // A single sample inside the palm.
    let inside = ObjectBarrier::new(&robot, &[Point3::new(0.0, 0.0, 0.03)], D0, 1.0);
    let home = Configuration {
        base: Isometry3::identity(),
        q: robot.default_dofs(),
    };
    assert_eq!(object_value(&robot, &inside, &home).value, f64::INFINITY);
}

fn link_names(robot: &Robot, pairs: &[(usize, usize)]) -> HashSet<(String, String)> {
    pairs
        .iter()
        .map(|&(p, q)| (robot.links[p].name.clone(), robot.links[q].name.clone()))
        .collect()
}

#[test]
fn barrett_non_adjacent_pairs() {
    let robot = barrett();
    let pairs = non_adjacent_pairs(&robot);
    let names = link_names(&robot, &pairs);
    let has = |a: &str, b: &str| {
        names.contains(&(a.to_string(), b.to_string()))
            || names.contains(&(b.to_string(), a.to_string()))
    };
    // 10 links with hulls, 9 joints between them: 45 - 9 pairs.
    assert_eq!(pairs.len(), 36);
    assert!(pairs.iter().all(|&(p, q)| p < q));
    let adjacent = [
        ("palm", "knuckle_1"),
        ("palm", "knuckle_2"),
        ("palm", "knuckle_3"),
        ("knuckle_1", "proximal_1"),
        ("knuckle_2", "proximal_2"),
        ("knuckle_3", "proximal_3"),
        ("proximal_1", "distal_1"),
        ("proximal_2", "distal_2"),
        ("proximal_3", "distal_3"),
    ];
    for (a, b) in adjacent {
        assert!(!has(a, b), "({a}, {b}) is adjacent");
    }
    for (a, b) in [
        ("palm", "proximal_1"),
        ("palm", "proximal_3"),
        ("palm", "distal_2"),
        ("knuckle_1", "knuckle_2"),
        ("knuckle_1", "knuckle_3"),
        ("knuckle_1", "distal_1"),
        ("proximal_1", "proximal_2"),
        ("distal_1", "distal_3"),
    ] {
        assert!(has(a, b), "({a}, {b}) must be a pair");
    }
}

#[test]
fn links_without_hulls_do_not_separate_adjacent_links() {
    // Strip the hull of knuckle_3 (fixed to the palm): palm and proximal_3 become adjacent
    // through it, and knuckle_3 takes part in no pair.
    let mut robot = barrett();
    let k3 = robot.link_index("knuckle_3").unwrap();
    robot.links[k3].hull = None;
    let pairs = non_adjacent_pairs(&robot);
    let names = link_names(&robot, &pairs);
    assert_eq!(pairs.len(), 36 - 7 - 1); // knuckle_3 had 7 pairs
    assert!(pairs.iter().all(|&(p, q)| p != k3 && q != k3));
    assert!(!names.contains(&("palm".to_string(), "proximal_3".to_string())));
    assert!(names.contains(&("palm".to_string(), "distal_3".to_string())));
}

/// Fingers bent towards each other so several hull vertices lie within the plane barrier's reach.
fn self_configs(count: usize, seed: u64) -> Vec<Configuration> {
    let mut rng = common::TestRng::new(seed);
    (0..count)
        .map(|_| Configuration {
            base: Isometry3::from_parts(
                Translation3::new(rng.range(-0.1, 0.1), rng.range(-0.1, 0.1), 0.0),
                UnitQuaternion::from_scaled_axis(Vector3::new(
                    rng.range(-1.0, 1.0),
                    rng.range(-1.0, 1.0),
                    rng.range(-1.0, 1.0),
                )),
            ),
            q: vec![
                rng.range(0.0, 0.3),
                rng.range(0.6, 1.2),
                rng.range(0.6, 1.2),
                rng.range(0.6, 1.2),
            ],
        })
        .collect()
}

const PLANE_D0: f64 = 0.02;

#[test]
fn plane_barrier_gradient_matches_finite_differences() {
    let robot = barrett();
    for cfg in self_configs(4, 21) {
        let (poses, jacobians) = link_jacobians(&robot, &cfg);
        let planes = SelfCollision::new(&robot, &poses, PLANE_D0, 0.4).unwrap();
        let v = planes.evaluate(&robot, &poses, &jacobians);
        assert!(!v.infeasible);
        assert!(v.value > 0.0 && v.min_distance < PLANE_D0);
        check_gradient(&cfg, &v.gradient, |c| {
            let (p, j) = link_jacobians(&robot, c);
            planes.evaluate(&robot, &p, &j).value
        });
        let h = &v.hessian;
        assert!((h - h.transpose()).amax() <= 1e-12 * h.amax());
        assert!(h.clone().symmetric_eigen().eigenvalues.min() >= -1e-9 * h.amax());
    }
}

/// Every hull vertex of p strictly on the positive side of its pair's plane, every vertex of q
/// strictly on the negative side.
fn assert_separating(robot: &Robot, planes: &SelfCollision, poses: &[Isometry3<f64>]) {
    for pair in &planes.pairs {
        for (link, sign) in [(pair.p, 1.0), (pair.q, -1.0)] {
            for v in &robot.links[link].hull.as_ref().unwrap().mesh.vertices {
                let y = poses[link] * v;
                let s = sign * (pair.normal.dot(&y.coords) + pair.offset);
                assert!(
                    s > 0.0,
                    "plane ({}, {}) has a vertex of {} on the wrong side ({s})",
                    robot.links[pair.p].name,
                    robot.links[pair.q].name,
                    robot.links[link].name
                );
            }
        }
    }
}

#[test]
fn plane_update_keeps_separation_and_does_not_increase_the_barrier() {
    let robot = barrett();
    for cfg in self_configs(3, 33) {
        let (poses, jacobians) = link_jacobians(&robot, &cfg);
        let mut planes = SelfCollision::new(&robot, &poses, PLANE_D0, 1.0).unwrap();
        assert_separating(&robot, &planes, &poses);
        // Walk the fingers in small steps, re-fitting the planes after each accepted step.
        let mut current = cfg.clone();
        let mut value = planes.evaluate(&robot, &poses, &jacobians).value;
        let mut moved = false;
        for step in 0..12 {
            let mut delta = vec![0.0; current.dimension()];
            delta[6] = 0.01;
            for d in &mut delta[7..] {
                *d = if step % 3 == 2 { -0.02 } else { 0.03 };
            }
            let next = current.step(&delta);
            let (poses, jacobians) = link_jacobians(&robot, &next);
            let before = planes.evaluate(&robot, &poses, &jacobians);
            if before.infeasible {
                continue; // the line search would reject this step
            }
            let old = planes.pairs.clone();
            planes.update_planes(&robot, &poses);
            moved |= old != planes.pairs;
            let after = planes.evaluate(&robot, &poses, &jacobians);
            assert!(
                after.value <= before.value * (1.0 + 1e-12),
                "update raised the barrier: {} -> {}",
                before.value,
                after.value
            );
            assert_separating(&robot, &planes, &poses);
            // Per pair too: each pair's plane is updated on its own.
            for (o, n) in old.iter().zip(&planes.pairs) {
                let single = |pair| SelfCollision {
                    pairs: vec![pair],
                    d0: PLANE_D0,
                    weight: 1.0,
                };
                let vo = single(o.clone()).evaluate(&robot, &poses, &jacobians).value;
                let vn = single(n.clone()).evaluate(&robot, &poses, &jacobians).value;
                assert!(vn <= vo * (1.0 + 1e-12) + 1e-300);
            }
            current = next;
            value = after.value;
        }
        assert!(value.is_finite());
        assert!(moved, "the planes never moved");
    }
}

#[test]
fn intersecting_links_are_reported_by_name() {
    let robot = barrett();
    // Fully bent finger 3: its proximal hull overlaps the palm hull.
    let cfg = Configuration {
        base: Isometry3::identity(),
        q: vec![0.0, 0.0, 0.0, 2.44],
    };
    let err = SelfCollision::new(&robot, &link_poses(&robot, &cfg), PLANE_D0, 1.0).unwrap_err();
    let err = err.to_string();
    assert!(err.contains("palm") && err.contains("proximal_3"), "{err}");
}

/// The hull-vertex barrier (hull vertices against the exact object mesh) against central
/// differences, with a reach that puts many vertices in range.
#[test]
fn hull_vertex_barrier_gradient_matches_finite_differences() {
    use grasp_viz::ipcc::barrier::hull_vertex_barrier;
    use grasp_viz::model::kinematics::link_jacobians;
    let mut scene =
        grasp_viz::model::scene::Scene::load(&common::repo().join("scenes/barrett_bottle.toml"))
            .unwrap();
    scene.sampling.radius = 0.02;
    let setup = grasp_viz::plan::setup::Setup::load(scene).unwrap();
    let d0 = 0.03;
    let all = vec![true; setup.robot.links.len()];
    let eval = |cfg: &grasp_viz::model::kinematics::Configuration| {
        let (poses, jac) = link_jacobians(&setup.robot, cfg);
        hull_vertex_barrier(
            &setup.object_shape,
            &setup.robot,
            &poses,
            &jac,
            &all,
            d0,
            1.0,
        )
    };
    let mut cfg = setup.initial.clone();
    cfg.q = vec![0.2, 0.5, 0.6, 0.7];
    let b = eval(&cfg);
    assert!(!b.infeasible && b.value > 0.0, "{b:?}");
    // Visiting only the hulls within d0 of the mesh (as the planner does) changes nothing.
    let (poses, jac) = link_jacobians(&setup.robot, &cfg);
    let near: Vec<bool> = (setup
        .object_shape
        .hand_clearance(&setup.robot, &poses)
        .iter())
    .map(|c| c.is_some_and(|c| c.distance < d0))
    .collect();
    let masked = hull_vertex_barrier(
        &setup.object_shape,
        &setup.robot,
        &poses,
        &jac,
        &near,
        d0,
        1.0,
    );
    assert_eq!((masked.value, &masked.gradient), (b.value, &b.gradient));
    let scale = b.gradient.iter().fold(0.0f64, |m, g| m.max(g.abs()));
    let h = 1e-7;
    for k in 0..cfg.dimension() {
        let mut delta = vec![0.0; cfg.dimension()];
        delta[k] = h;
        let plus = eval(&cfg.step(&delta)).value;
        delta[k] = -h;
        let minus = eval(&cfg.step(&delta)).value;
        let fd = (plus - minus) / (2.0 * h);
        assert!(
            (fd - b.gradient[k]).abs() <= 1e-6 * scale,
            "variable {k}: analytic {} vs fd {fd}",
            b.gradient[k]
        );
    }
}
