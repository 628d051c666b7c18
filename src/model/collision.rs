//! The independent collision check: the exact object mesh against every link hull.
//!
//! The planner keeps its iterates collision-free through barriers on the object *samples*; this
//! module checks the result against the *mesh* (DESIGN.md: "Collision-free means no penetration
//! of the exact mesh, not just of its samples"). It is also how a scene whose initial pose is
//! already in collision is caught.

use nalgebra::{Isometry3, Point3, Unit, Vector3};
use parry3d_f64::bounding_volume::{Aabb, BoundingVolume};
use parry3d_f64::math::DEFAULT_EPSILON;
use parry3d_f64::partitioning::BvhNode;
use parry3d_f64::query::gjk::{self, CSOPoint, GJKResult, VoronoiSimplex};
use parry3d_f64::query::{self, PointProjection, PointQueryWithLocation};
use parry3d_f64::shape::{Shape, TriMesh as ParryTriMesh, TriMeshFlags, Triangle};

use crate::model::mesh::{MeshError, TriMesh, IN_MEMORY};
use crate::model::robot::{ConvexHull, Robot, PLANE_ROUNDING};
use rayon::prelude::*;

/// A node or triangle is pruned by a box bound only when the bound exceeds the best distance
/// by more than this, m. The bounds are rounded, and the triangles that share a link's nearest
/// vertex or edge tie to within rounding: pruned on a rounded bound, which of them is measured
/// would depend on the order of the search (and the search's start), and the minimum by the
/// last bits. With the margin every triangle within rounding of the minimum is measured, so
/// the minimum is the same from any start.
const BOX_ROUNDING: f64 = 1e-12;

/// The margin of the box bounds when the best distance so far is `best`: [`BOX_ROUNDING`], or
/// none once a triangle meets the hull (`best = 0`, exact: nothing is nearer, and a search
/// that went on would measure every triangle whose box touches the hull's).
fn tie_margin(best: f64) -> f64 {
    if best > 0.0 {
        BOX_ROUNDING
    } else {
        0.0
    }
}

/// A link is answered from its last measurement only when the bounds clear 0 and the reach by
/// more than this, m: far above the error of GJK's distances (it stops within about 1e-7 of
/// the distance, under 1e-10 m at a barrier's reach of a millimetre), so the answer is the one
/// a search would give.
const MEMO_MARGIN: f64 = 1e-7;

/// Where a link hull stands against the object, as the barriers ask it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Proximity {
    /// The hull meets the object's surface or lies inside the object.
    Crossing,
    /// Clear of the object and nearer than the reach.
    Within,
    /// At least the reach away.
    Beyond,
}

/// What [`ObjectShape::proximity`] remembers of one link between calls: where its search
/// starts, and its last measured clearance.
#[derive(Clone, Debug, Default)]
pub struct ProximityMemo {
    /// The object triangle nearest to the hull at the last search (within reach).
    nearest: Option<u32>,
    /// The pose and distance (m) of the last search that found the hull clear and within
    /// reach.
    measured: Option<(Isometry3<f64>, f64)>,
}

/// The object mesh prepared for distance and containment queries.
pub struct ObjectShape {
    shape: ParryTriMesh,
}

/// How one link hull relates to the object.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinkClearance {
    /// Distance between the hull and the object surface, m (0 when they intersect).
    pub distance: f64,
    /// Whether the hull overlaps the object's volume (crosses its surface or lies inside it).
    pub intersects: bool,
    /// A lower bound of the penetration depth, m (0 when free): the deepest hull vertex inside
    /// the object or object vertex inside the hull, measured to the other's surface.
    pub penetration: f64,
}

impl ObjectShape {
    /// Builds the query structure; duplicate vertices (STL repeats them) are merged so the
    /// surface is oriented and an inside can be told from an outside.
    pub fn new(mesh: &TriMesh) -> Result<ObjectShape, MeshError> {
        let flags = TriMeshFlags::MERGE_DUPLICATE_VERTICES
            | TriMeshFlags::DELETE_DEGENERATE_TRIANGLES
            | TriMeshFlags::ORIENTED;
        let shape = ParryTriMesh::with_flags(mesh.vertices.clone(), mesh.triangles.clone(), flags)
            .map_err(|e| MeshError::Parse {
                origin: IN_MEMORY.to_owned(),
                format: "mesh",
                reason: format!("it cannot be used for collision checks ({e:?})"),
            })?;
        Ok(ObjectShape { shape })
    }

    /// The closest surface point to `p` (planning frame), and whether `p` lies inside: parry
    /// decides inside from the pseudo-normals of the oriented mesh.
    pub fn project(&self, p: &Point3<f64>) -> PointProjection {
        self.shape.project_local_point_and_get_location(p, false).0
    }

    /// [`project`](Self::project) when the closest surface point is nearer than `reach` (m),
    /// `None` when it is not: the mesh's BVH is searched from `reach` down, so a point far from
    /// the surface costs a few box tests. The same projection as `project` where it answers.
    pub fn project_within(&self, p: &Point3<f64>, reach: f64) -> Option<PointProjection> {
        self.shape
            .project_local_point_and_get_location_with_max_dist(p, false, reach)
            .map(|(projection, _)| projection)
    }

    /// The distance (m) between a hull placed at `pose` and the object, 0 when they intersect:
    /// [`clearance`](Self::clearance)`.distance` without the penetration depth, which costs a
    /// projection of every object vertex.
    pub fn distance(&self, hull: &ConvexHull, pose: &Isometry3<f64>) -> f64 {
        self.distance_within(hull, pose, f64::INFINITY)
            .unwrap_or(f64::INFINITY)
    }

    /// The distance (m) between a hull placed at `pose` and the object when it is less than
    /// `reach` (0 when they intersect), `None` when it is not.
    ///
    /// The distance is the smallest over the mesh's triangles of the GJK distance between
    /// triangle and hull (what parry's mesh-to-shape distance computes, to the last bit), found
    /// at a fraction of its cost: the search visits only the triangles whose bounding boxes come
    /// within the best distance so far of the hull's (starting from `reach`), skips a triangle
    /// whose box in the hull's frame is that far from the hull's own box, and stops a GJK run as
    /// soon as it proves the triangle no nearer than the best. The barriers and the closing stage
    /// only ask whether a link is within a millimetre or two, and most triangles near a link are
    /// farther than that.
    pub fn distance_within(
        &self,
        hull: &ConvexHull,
        pose: &Isometry3<f64>,
        reach: f64,
    ) -> Option<f64> {
        self.distance_within_from(hull, pose, reach, &mut None)
    }

    /// [`distance_within`](Self::distance_within), the search started from the triangle
    /// `nearest` (the one nearest to the hull at a nearby pose, e.g. the previous line-search
    /// trial's): its distance, when within reach, bounds the search from the first node, which
    /// then visits fewer of the triangles that cannot beat it. `nearest` becomes the triangle
    /// found nearest (`None` beyond reach). The distance is the same to the last bit: GJK's
    /// bound only ever stops a run that proves its triangle farther, so every triangle within
    /// the bound gets the same distance whatever the bound, and the box bounds prune with a
    /// margin ([`BOX_ROUNDING`]), so every triangle within rounding of the minimum is measured
    /// whatever the start (without it, triangles tied at a shared vertex or edge were measured
    /// or pruned by the order of the search, and the minimum moved by an ulp or two).
    pub fn distance_within_from(
        &self,
        hull: &ConvexHull,
        pose: &Isometry3<f64>,
        reach: f64,
        nearest: &mut Option<u32>,
    ) -> Option<f64> {
        let seed = nearest.and_then(|t| {
            distance_below(&self.shape.triangle(t), pose, hull, reach).map(|d| (t, d))
        });
        let hull_box = hull.polyhedron.compute_aabb(pose);
        let (centre, half) = (hull_box.center().coords, hull_box.half_extents());
        let hull_local_box = hull.polyhedron.compute_local_aabb();
        let to_hull = pose.inverse();
        let rotation_abs = to_hull.rotation.to_rotation_matrix().matrix().abs();
        let found = self.shape.bvh().find_best(
            seed.map_or(reach, |(_, d)| d),
            // The distance between a node's box and the hull's box bounds the distance between
            // anything inside them; so does the distance between the box around the node's box
            // in the hull's frame and the hull's own box, the tighter of the two for a slanted
            // link.
            |node: &BvhNode, best| {
                let world = Aabb::new(node.mins() - centre - half, node.maxs() - centre + half)
                    .distance_to_origin();
                let node_centre = to_hull * nalgebra::center(&node.mins(), &node.maxs());
                let node_half = rotation_abs * ((node.maxs() - node.mins()) * 0.5);
                let local = box_gap(
                    &Aabb::new(node_centre - node_half, node_centre + node_half),
                    &hull_local_box,
                );
                world.max(local) - tie_margin(best)
            },
            |triangle, best| {
                let triangle = self.shape.triangle(triangle);
                // The hull's own box is tight where the box in the object's frame is not (a
                // finger link lies slanted): the distance between it and the triangle's box in
                // the hull's frame bounds the distance from below, and costs no GJK run.
                // The hull's face planes bound it tighter still, for the many triangles beside
                // a link's contact that lie beyond the contact face (by more than rounding).
                let corners = [triangle.a, triangle.b, triangle.c].map(|v| to_hull * v);
                let bound = best + tie_margin(best);
                (box_gap(&Aabb::from_points(corners), &hull_local_box) < bound
                    && !hull.separated_by(&corners, best + PLANE_ROUNDING))
                .then(|| distance_below(&triangle, pose, hull, bound))
                .flatten()
            },
        );
        // The search finds only triangles strictly nearer than the seed.
        let found = found.or(seed);
        *nearest = found.map(|(t, _)| t);
        // A hull wholly inside the object meets no triangle: test containment too (only a hull
        // whose box lies inside the object's box can be inside).
        let inside = || {
            self.shape.local_aabb().contains(&hull_box)
                && self.project(&(pose * hull.mesh.vertices[0])).is_inside
        };
        match found {
            Some((_, distance)) if distance > 0.0 && !inside() => Some(distance),
            Some(_) => Some(0.0),
            None => inside().then_some(0.0),
        }
    }

    /// Where a hull placed at `pose` stands against the object with the reach `reach` (m):
    /// [`distance_within_from`](Self::distance_within_from) read as crossing, within or
    /// beyond, with no search where `memo`'s last measurement decides it.
    ///
    /// Between two poses the distance between the hull and the object changes by at most the
    /// hull's [`displacement`](ConvexHull::displacement). So a hull last measured clear at
    /// distance `d` and moved by at most `m` since, with `d - m > 0` and `d + m < reach`, is
    /// still clear and within reach: the answer of a search, without one. Near the end of an
    /// SQP stage, where the contact links move by micrometres per trial, most checks end there.
    pub fn proximity(
        &self,
        hull: &ConvexHull,
        pose: &Isometry3<f64>,
        reach: f64,
        memo: &mut ProximityMemo,
    ) -> Proximity {
        if let Some((measured_at, distance)) = &memo.measured {
            let moved = hull.displacement(measured_at, pose);
            if distance - moved > MEMO_MARGIN && distance + moved < reach - MEMO_MARGIN {
                return Proximity::Within;
            }
        }
        let distance = self.distance_within_from(hull, pose, reach, &mut memo.nearest);
        memo.measured = distance.filter(|&d| d > 0.0).map(|d| (*pose, d));
        match distance {
            Some(d) if d > 0.0 => Proximity::Within,
            Some(_) => Proximity::Crossing,
            None => Proximity::Beyond,
        }
    }

    /// The clearance of a hull placed at `pose`.
    pub fn clearance(&self, hull: &ConvexHull, pose: &Isometry3<f64>) -> LinkClearance {
        let distance = self.distance(hull, pose);
        if distance > 0.0 {
            return LinkClearance {
                distance,
                intersects: false,
                penetration: 0.0,
            };
        }
        let world: Vec<Point3<f64>> = hull.mesh.vertices.iter().map(|v| pose * v).collect();
        let mut penetration: f64 = 0.0;
        for v in &world {
            let proj = self.project(v);
            if proj.is_inside {
                penetration = penetration.max((proj.point - v).norm());
            }
        }
        let inverse = pose.inverse();
        for v in self.shape.vertices() {
            let local = inverse * v;
            let proj = hull.project_local_point(&local, true);
            if proj.is_inside {
                let depth = hull.project_local_point(&local, false).point - local;
                penetration = penetration.max(depth.norm());
            }
        }
        LinkClearance {
            distance: 0.0,
            intersects: true,
            penetration,
        }
    }

    /// The closest points `(on the object, on the hull)` between the object and a hull placed
    /// at `pose` (planning frame), or `None` when they touch or intersect. The nearest triangle
    /// is found as [`distance_within_from`](Self::distance_within_from) finds it, from
    /// `nearest` (and becomes it), and the points are those between it and the hull: parry's
    /// search of the whole mesh (`query::closest_points`, with no bound to prune by) took a
    /// tenth of a Shadow plan's time.
    pub fn closest_points(
        &self,
        hull: &ConvexHull,
        pose: &Isometry3<f64>,
        nearest: &mut Option<u32>,
    ) -> Option<(Point3<f64>, Point3<f64>)> {
        let distance = self.distance_within_from(hull, pose, f64::INFINITY, nearest)?;
        let triangle = self.shape.triangle((*nearest)?);
        if distance <= 0.0 {
            return None;
        }
        let found = query::closest_points(
            &Isometry3::identity(),
            &triangle,
            pose,
            &hull.polyhedron,
            f64::MAX,
        );
        match found {
            Ok(query::ClosestPoints::WithinMargin(a, b)) if a != b => Some((a, b)),
            _ => None,
        }
    }

    /// The clearance of every link (indexed like `robot.links`; `None` without a hull).
    pub fn hand_clearance(
        &self,
        robot: &Robot,
        poses: &[Isometry3<f64>],
    ) -> Vec<Option<LinkClearance>> {
        robot
            .links
            .iter()
            .zip(poses)
            .map(|(link, pose)| link.hull.as_ref().map(|h| self.clearance(h, pose)))
            .collect()
    }

    /// Whether some link hull at `poses` (indexed like `robot.links`) comes within `reach` (m)
    /// of the object, touching or inside it included: the bounded question of
    /// [`distance_within`](Self::distance_within), asked of the whole hand.
    pub fn hand_within(&self, robot: &Robot, poses: &[Isometry3<f64>], reach: f64) -> bool {
        robot.links.iter().zip(poses).any(|(link, pose)| {
            link.hull
                .as_ref()
                .is_some_and(|hull| self.distance_within(hull, pose, reach).is_some())
        })
    }
}

/// The distance between a triangle (planning frame) and a hull placed at `pose` when it is
/// below `bound`, `None` when it is not: the GJK run of `query::distance`, stopped as soon as
/// it proves the distance at least `bound` (most of the triangles near a hull).
fn distance_below(
    triangle: &Triangle,
    pose: &Isometry3<f64>,
    hull: &ConvexHull,
    bound: f64,
) -> Option<f64> {
    // The start `query::distance` takes, so that the figures agree to the last bit.
    let start =
        Unit::try_new(-pose.translation.vector, DEFAULT_EPSILON).unwrap_or(Vector3::x_axis());
    let support = hull.support();
    let mut simplex = VoronoiSimplex::new();
    simplex.reset(CSOPoint::from_shapes(pose, triangle, &support, &start));
    match gjk::closest_points(pose, triangle, &support, bound, true, &mut simplex) {
        GJKResult::Intersection => Some(0.0),
        GJKResult::ClosestPoints(a, b, _) => {
            Some(nalgebra::distance(&a, &b)).filter(|&d| d < bound)
        }
        // GJK also gives up this way after 100 iterations, which `query::distance` reads as
        // touching: ask it.
        GJKResult::NoIntersection(direction) if direction == Vector3::x_axis() => Some(
            query::distance(&Isometry3::identity(), triangle, pose, &hull.polyhedron)
                .unwrap_or(0.0),
        ),
        GJKResult::NoIntersection(_) | GJKResult::Proximity(_) => None,
    }
}

/// The distance between two boxes (0 when they overlap), m.
fn box_gap(a: &Aabb, b: &Aabb) -> f64 {
    let below = b.mins - a.maxs;
    let above = a.mins - b.maxs;
    below.sup(&above).sup(&nalgebra::Vector3::zeros()).norm()
}

/// A display value per point: `exp(-(d / scale)^2)` with `d` the point's distance (m) to the
/// nearest link hull at `poses`: 1 on a hull, about 0 beyond a few `scale` (m).
pub fn contact_proximity(
    robot: &Robot,
    poses: &[Isometry3<f64>],
    points: &[Point3<f64>],
    scale: f64,
) -> Vec<f64> {
    let hulls: Vec<_> = robot
        .links
        .iter()
        .zip(poses)
        .filter_map(|(link, pose)| link.hull.as_ref().map(|h| (h, pose.inverse())))
        .collect();
    points
        .par_iter()
        .map(|x| {
            let d = hulls
                .iter()
                .map(|(h, inverse)| h.distance_to_local_point(&(inverse * x), true))
                .fold(f64::INFINITY, f64::min);
            (-(d / scale).powi(2)).exp()
        })
        .collect()
}
