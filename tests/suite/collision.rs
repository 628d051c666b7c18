//! The independent collision check (object mesh against link hulls), and the error for a scene
//! whose initial pose is already in collision.

use crate::common;

use grasp_viz::model::collision::ObjectShape;
use grasp_viz::model::mesh::TriMesh;
use grasp_viz::model::robot::ConvexHull;
use grasp_viz::model::scene::Scene;
use grasp_viz::plan::setup::{Setup, SetupError};
use nalgebra::{Isometry3, Point3};

fn box_mesh(lo: [f64; 3], hi: [f64; 3]) -> TriMesh {
    common::box_mesh(Point3::from(lo), Point3::from(hi))
}

/// The bundled wine glass at 16 cm: thin features and a fine mesh.
fn wine_glass() -> TriMesh {
    let loaded = TriMesh::load(&common::repo().join("objects/wine_glass.obj")).unwrap();
    grasp_viz::model::mesh::normalize(&loaded, 0.16)
        .unwrap()
        .mesh
}

/// The bundled mug at 12 cm, as the default scene has it.
fn mug() -> TriMesh {
    let loaded = TriMesh::load(&common::repo().join("objects/mug.obj")).unwrap();
    grasp_viz::model::mesh::normalize(&loaded, 0.12)
        .unwrap()
        .mesh
}

fn barrett() -> grasp_viz::model::robot::Robot {
    grasp_viz::model::robot::Robot::load(&common::repo().join("robots/barrett/barrett.urdf"))
        .unwrap()
}

/// A vector with each coordinate uniform in `[-half, half]`, drawn x, y, z.
fn uniform_vector(rng: &mut common::TestRng, half: f64) -> nalgebra::Vector3<f64> {
    nalgebra::Vector3::new(
        rng.range(-half, half),
        rng.range(-half, half),
        rng.range(-half, half),
    )
}

/// The links' hulls, in link order (links without one left out).
fn hulls_of(robot: &grasp_viz::model::robot::Robot) -> Vec<&ConvexHull> {
    robot.links.iter().filter_map(|l| l.hull.as_ref()).collect()
}

/// A random point within `spread` (m, per axis, scaled by a random factor) of a random vertex
/// of `mesh`.
fn near_a_vertex(rng: &mut common::TestRng, mesh: &TriMesh, spread: f64) -> Point3<f64> {
    let anchor = mesh.vertices[(rng.range(0.0, 1.0) * mesh.vertices.len() as f64) as usize];
    let offset = uniform_vector(rng, 1.0) * rng.range(0.0, spread);
    anchor + offset
}

/// A pose at [`near_a_vertex`] turned by a random rotation vector (up to 3 rad per axis), and
/// that rotation vector.
fn pose_near_a_vertex(
    rng: &mut common::TestRng,
    mesh: &TriMesh,
    spread: f64,
) -> (Isometry3<f64>, nalgebra::Vector3<f64>) {
    let anchor = near_a_vertex(rng, mesh, spread);
    let axis = uniform_vector(rng, 3.0);
    let pose = Isometry3::from_parts(
        anchor.coords.into(),
        nalgebra::UnitQuaternion::from_scaled_axis(axis),
    );
    (pose, axis)
}

/// `mesh` as parry's own triangle mesh, built with the flags `ObjectShape` uses: the reference
/// the pruned searches are checked against.
fn parry_mesh(mesh: &TriMesh) -> parry3d_f64::shape::TriMesh {
    use parry3d_f64::shape::{TriMesh as ParryTriMesh, TriMeshFlags};
    let flags = TriMeshFlags::MERGE_DUPLICATE_VERTICES
        | TriMeshFlags::DELETE_DEGENERATE_TRIANGLES
        | TriMeshFlags::ORIENTED;
    ParryTriMesh::with_flags(mesh.vertices.clone(), mesh.triangles.clone(), flags).unwrap()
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

/// `distance_within` (and `distance`, built on it) against parry's own mesh-to-hull distance on
/// a real object and a real finger link, at random poses near the surface: the same figure to
/// 1e-12 m (two triangles sharing the closest vertex may give figures an ulp apart, and the two
/// searches need not visit the same one) below the reach, `None` beyond it, 0 for a crossing.
#[test]
fn the_bounded_distance_is_parrys_distance() {
    let mesh = wine_glass();
    let object = ObjectShape::new(&mesh).unwrap();
    let reference = parry_mesh(&mesh);
    let robot = barrett();
    let link = robot.links.iter().find(|l| l.name == "distal_1").unwrap();
    let hull = link.hull.as_ref().unwrap();

    let mut rng = common::TestRng::new(7);
    let (mut crossing, mut near, mut far) = (0, 0, 0);
    for _ in 0..400 {
        let anchor = near_a_vertex(&mut rng, &mesh, 0.04);
        let rotation = nalgebra::UnitQuaternion::from_scaled_axis(uniform_vector(&mut rng, 3.0));
        let pose = Isometry3::from_parts(anchor.coords.into(), rotation);
        let parry = parry3d_f64::query::distance(
            &Isometry3::identity(),
            &reference,
            &pose,
            &hull.polyhedron,
        )
        .unwrap();
        let inside = object.project(&(pose * hull.mesh.vertices[0])).is_inside;
        let expected = if parry > 0.0 && !inside { parry } else { 0.0 };
        const TOLERANCE: f64 = 1e-12;
        let distance = object.distance(hull, &pose);
        assert!(
            (distance - expected).abs() <= TOLERANCE,
            "{distance} vs {expected}"
        );
        assert_eq!(distance == 0.0, expected == 0.0);
        for reach in [1e-3, 5e-3, 2e-2] {
            if (expected - reach).abs() <= TOLERANCE {
                continue;
            }
            match object.distance_within(hull, &pose, reach) {
                Some(d) => assert!(expected < reach && (d - expected).abs() <= TOLERANCE),
                None => assert!(expected >= reach, "{expected} within {reach}"),
            }
        }
        match expected {
            0.0 => crossing += 1,
            d if d < 5e-3 => near += 1,
            _ => far += 1,
        }
    }
    assert!(
        crossing > 20 && near > 20 && far > 20,
        "{crossing} {near} {far}"
    );
}

/// `closest_points` (the nearest triangle by the pruned search, then the points between it
/// and the hull) against parry's closest points over the whole mesh, on a real object and
/// link at random poses up to 8 cm from a vertex, from no start and from the last
/// pose's nearest triangle: the same distance to 1e-12 m and the same points to 1e-9 m (a tie
/// between triangles sharing the nearest vertex may give points apart by rounding), `None`
/// where parry finds the two touching or intersecting.
#[test]
fn the_pruned_closest_points_are_parrys() {
    use parry3d_f64::query::ClosestPoints;
    let mesh = mug();
    let object = ObjectShape::new(&mesh).unwrap();
    let reference = parry_mesh(&mesh);
    let robot = barrett();
    let hulls = hulls_of(&robot);
    let mut rng = common::TestRng::new(31);
    let (mut apart, mut touching, mut stale) = (0, 0, None);
    for k in 0..400 {
        let hull = hulls[k % hulls.len()];
        let (pose, _) = pose_near_a_vertex(&mut rng, &mesh, 0.08);
        let parry = parry3d_f64::query::closest_points(
            &Isometry3::identity(),
            &reference,
            &pose,
            &hull.polyhedron,
            f64::MAX,
        )
        .unwrap();
        let inside = object.project(&(pose * hull.mesh.vertices[0])).is_inside;
        let expected = match parry {
            ClosestPoints::WithinMargin(a, b) if a != b && !inside => Some((a, b)),
            _ => None,
        };
        for start in [None, stale] {
            let mut nearest = start;
            let found = object.closest_points(hull, &pose, &mut nearest);
            match (found, expected) {
                (Some((a, b)), Some((ea, eb))) => {
                    let (d, ed) = ((b - a).norm(), (eb - ea).norm());
                    assert!((d - ed).abs() <= 1e-12, "{d} vs {ed}");
                    assert!((a - ea).norm() <= 1e-9 && (b - eb).norm() <= 1e-9);
                }
                (None, None) => {}
                _ => panic!("{found:?} vs {expected:?} from {start:?}"),
            }
            stale = nearest.or(stale);
        }
        match expected {
            Some(_) => apart += 1,
            None => touching += 1,
        }
    }
    assert!(
        apart > 100 && touching > 20,
        "{apart} apart, {touching} touching"
    );
}

/// The search started from a triangle (the barriers start each link's from the one nearest at
/// the previous trial) finds the same distance to the last bit as the search from scratch,
/// whether the triangle is the previous pose's nearest, a stale one (the nearest at another
/// pose far away) or none.
#[test]
fn the_seeded_bounded_distance_is_the_bounded_distance_to_the_bit() {
    let mesh = wine_glass();
    let object = ObjectShape::new(&mesh).unwrap();
    let robot = barrett();
    let link = robot.links.iter().find(|l| l.name == "distal_1").unwrap();
    let hull = link.hull.as_ref().unwrap();
    let reach = 1e-2;
    let mut rng = common::TestRng::new(11);
    let (mut seeded, mut crossing, mut stale) = (0, 0, None);
    for _ in 0..600 {
        let (pose, axis) = pose_near_a_vertex(&mut rng, &mesh, 0.05);
        let anchor = Point3::from(pose.translation.vector);
        // The next trial: up to half a millimetre and a hundredth of a radian away.
        let step = uniform_vector(&mut rng, 5e-4);
        let turn = nalgebra::UnitQuaternion::from_scaled_axis(axis.normalize() * 0.01);
        let next = Isometry3::from_parts((anchor.coords + step).into(), turn * pose.rotation);
        let mut nearest = None;
        object.distance_within_from(hull, &pose, reach, &mut nearest);
        let expected = object.distance_within(hull, &next, reach);
        for start in [nearest, stale, None] {
            let mut hint = start;
            let distance = object.distance_within_from(hull, &next, reach, &mut hint);
            assert_eq!(distance, expected, "started from {start:?}");
            assert_eq!(
                hint.is_some(),
                distance.is_some(),
                "{hint:?} for {distance:?}"
            );
        }
        match expected {
            Some(0.0) => crossing += 1,
            Some(_) if nearest.is_some() => seeded += 1,
            _ => {}
        }
        stale = nearest.or(stale);
    }
    assert!(
        seeded > 50 && crossing > 20,
        "{seeded} poses apart within reach of the previous nearest, {crossing} crossing"
    );
}

/// Triangles that share the nearest vertex or edge tie to within rounding; the search measures
/// every one of them whatever it starts from, so the distance is the same from each of their
/// starts, to the bit (the starts: the triangles nearest at poses up to 5 micrometres
/// away, among them the tied ones).
#[test]
fn tied_triangles_give_the_same_distance_from_any_start() {
    let mesh = mug();
    let object = ObjectShape::new(&mesh).unwrap();
    let robot = barrett();
    let hulls = hulls_of(&robot);
    let reach = 1e-2;
    let mut rng = common::TestRng::new(23);
    let mut tied = 0;
    for k in 0..600 {
        let hull = hulls[k % hulls.len()];
        let (pose, _) = pose_near_a_vertex(&mut rng, &mesh, 0.01);
        let anchor = Point3::from(pose.translation.vector);
        let Some(expected) = object.distance_within(hull, &pose, reach) else {
            continue;
        };
        let mut starts = Vec::new();
        for _ in 0..8 {
            let nudge = uniform_vector(&mut rng, 5e-6);
            let nudged = Isometry3::from_parts((anchor.coords + nudge).into(), pose.rotation);
            let mut nearest = None;
            object.distance_within_from(hull, &nudged, reach, &mut nearest);
            if nearest.is_some() && !starts.contains(&nearest) {
                starts.push(nearest);
            }
        }
        tied += usize::from(starts.len() > 1);
        for start in starts {
            let mut hint = start;
            let distance = object.distance_within_from(hull, &pose, reach, &mut hint);
            assert_eq!(distance, Some(expected), "started from {start:?}");
        }
    }
    assert!(tied >= 10, "{tied} poses with more than one start");
}

/// Along random walks of the Barrett links near the mug (steps of 20 micrometres to 2 mm, so
/// that some are answered from the memo and some searched; drifting out across the reach or in
/// to contact), `proximity` with a carried memo classifies every pose as the bounded distance
/// does: crossing at 0, within below the reach, beyond otherwise.
#[test]
fn proximity_from_a_memo_is_the_searched_answer() {
    use grasp_viz::model::collision::{Proximity, ProximityMemo};
    let mesh = mug();
    let object = ObjectShape::new(&mesh).unwrap();
    let robot = barrett();
    let hulls = hulls_of(&robot);
    let reach = 1e-3;
    let mut rng = common::TestRng::new(29);
    let mut seen = [0usize; 3];
    for k in 0..60 {
        let hull = hulls[k % hulls.len()];
        // From near a vertex, out from the centre until the hull is half the reach away.
        let (near, _) = pose_near_a_vertex(&mut rng, &mesh, 0.004);
        let out = near.translation.vector.normalize();
        let at = |s: f64| {
            Isometry3::from_parts((near.translation.vector + out * s).into(), near.rotation)
        };
        let (mut inside, mut outside) = (0.0, 0.01);
        while object.distance(hull, &at(outside)) < 0.5 * reach {
            outside *= 2.0;
        }
        for _ in 0..40 {
            let middle = 0.5 * (inside + outside);
            if object.distance(hull, &at(middle)) < 0.5 * reach {
                inside = middle;
            } else {
                outside = middle;
            }
        }
        let mut pose = at(outside);
        let mut memo = ProximityMemo::default();
        for step in 0..40 {
            let expected = match object.distance_within(hull, &pose, reach) {
                Some(d) if d > 0.0 => Proximity::Within,
                Some(_) => Proximity::Crossing,
                None => Proximity::Beyond,
            };
            assert_eq!(
                object.proximity(hull, &pose, reach, &mut memo),
                expected,
                "walk {k}, step {step}"
            );
            seen[expected as usize] += 1;
            let size = if step % 8 == 7 { 2e-3 } else { 2e-5 };
            let shift = uniform_vector(&mut rng, size);
            // A drift of 20 micrometres a step, out on odd walks and in on even ones, takes
            // the hull across the reach or into contact while the memo answers.
            let drift = out * if k % 2 == 1 { 2e-5 } else { -2e-5 };
            let turn = nalgebra::UnitQuaternion::from_scaled_axis(shift * 10.0);
            let moved = pose.translation.vector + shift + drift;
            pose = Isometry3::from_parts(moved.into(), turn * pose.rotation);
        }
    }
    assert!(
        seen.iter().all(|&n| n >= 20),
        "crossing, within, beyond: {seen:?}"
    );
}

/// The bounded projection (the hull-vertex barrier's) is the full projection wherever the
/// surface is within reach, to the last bit, and answers `None` exactly where it is not.
#[test]
fn the_bounded_projection_is_the_full_projection_within_reach() {
    let mesh = wine_glass();
    let object = ObjectShape::new(&mesh).unwrap();
    let reach = 0.002;
    let mut rng = common::TestRng::new(11);
    let (mut within, mut beyond) = (0, 0);
    for _ in 0..2000 {
        let p = near_a_vertex(&mut rng, &mesh, 0.006);
        let full = object.project(&p);
        let distance = (full.point - p).norm();
        match object.project_within(&p, reach) {
            Some(bounded) => {
                within += 1;
                assert!(distance < reach, "answered at {distance} m");
                assert_eq!(bounded.point, full.point);
                assert_eq!(bounded.is_inside, full.is_inside);
            }
            None => {
                beyond += 1;
                assert!(distance >= reach, "missed a surface {distance} m away");
            }
        }
    }
    assert!(
        within > 200 && beyond > 200,
        "{within} within, {beyond} beyond"
    );
}

/// The face-plane test that lets the bounded distance skip a triangle never claims more
/// separation than the true triangle-to-hull distance (parry's), and is tight for a triangle
/// facing a face.
#[test]
fn the_face_plane_bound_is_a_lower_bound_of_the_distance() {
    use parry3d_f64::shape::Triangle;
    let hull = cube_hull(0.01);
    let mut rng = common::TestRng::new(3);
    let mut positive = 0;
    for _ in 0..2000 {
        let mut corner = || Point3::from(uniform_vector(&mut rng, 0.04));
        let corners = [corner(), corner(), corner()];
        let distance = parry3d_f64::query::distance(
            &Isometry3::identity(),
            &Triangle::new(corners[0], corners[1], corners[2]),
            &Isometry3::identity(),
            &hull.polyhedron,
        )
        .unwrap();
        for gap in [0.0, 0.25 * distance, 0.5 * distance, distance + 1e-15, 0.01] {
            if hull.separated_by(&corners, gap) {
                assert!(
                    gap <= distance + 1e-15,
                    "separated by {gap} at distance {distance}"
                );
            }
        }
        positive += usize::from(distance > 0.0 && hull.separated_by(&corners, 0.25 * distance));
    }
    assert!(
        positive > 100,
        "the bound proved something {positive} times"
    );
    // A triangle parallel to the +x face, 5 mm beyond it: separated by 5 mm, not more.
    let facing = [
        Point3::new(0.015, -0.002, -0.002),
        Point3::new(0.015, 0.002, -0.002),
        Point3::new(0.015, 0.0, 0.003),
    ];
    assert!(hull.separated_by(&facing, 0.005 - 1e-15));
    assert!(!hull.separated_by(&facing, 0.005 + 1e-15));
    assert!(
        hull.separated_by(&facing, -1.0),
        "any point set is beyond a negative gap"
    );
}

/// The skips the judge takes on the face-plane test (`judge::contacts`: a triangle before its
/// contact query with the link's hull; `judge::settle`: a candidate before its projection onto
/// it) answer as the exact queries would: a triangle that the planes put beyond the tolerance
/// (plus `PLANE_ROUNDING`) has no contact within it, a point put beyond the gap projects
/// farther than the gap. Random triangles and points about a hull at a random pose, as the
/// judge sees them (planning frame, tested in the link frame).
#[test]
fn what_the_face_planes_skip_the_exact_queries_reject() {
    use grasp_viz::model::robot::PLANE_ROUNDING;
    use parry3d_f64::query::PointQuery;
    use parry3d_f64::shape::Triangle;
    let hull = cube_hull(0.01);
    let mut rng = common::TestRng::new(11);
    let (mut skipped, mut touching) = (0, 0);
    for _ in 0..2000 {
        let axis = uniform_vector(&mut rng, 1.0);
        let pose = Isometry3::new(uniform_vector(&mut rng, 0.01), axis);
        let inverse = pose.inverse();
        let mut corner = || Point3::from(uniform_vector(&mut rng, 0.03));
        let corners = [corner(), corner(), corner()];
        let local = corners.map(|c| inverse * c);
        for tolerance in [0.0, 0.001, 0.003] {
            let found = parry3d_f64::query::contact(
                &Isometry3::identity(),
                &Triangle::new(corners[0], corners[1], corners[2]),
                &pose,
                &hull.polyhedron,
                tolerance,
            )
            .unwrap();
            if hull.separated_by(&local, tolerance + PLANE_ROUNDING) {
                assert!(found.is_none(), "skipped, yet in contact: {found:?}");
                skipped += 1;
            } else {
                touching += usize::from(found.is_some());
            }
            let projection = hull.polyhedron.project_local_point(&local[0], false);
            if hull.separated_by(&local[..1], tolerance + PLANE_ROUNDING) {
                let gap = (local[0] - projection.point).norm();
                assert!(!projection.is_inside && gap > tolerance, "gap {gap}");
            }
        }
    }
    assert!(
        skipped > 500 && touching > 500,
        "the test decided {skipped} skips and {touching} contacts"
    );
}
