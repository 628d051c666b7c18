//! The independent collision check: the exact object mesh against every link hull.
//!
//! The planner keeps its iterates collision-free through barriers on the object *samples*; this
//! module checks the result against the *mesh* (DESIGN.md: "Collision-free means no penetration
//! of the exact mesh, not just of its samples"). It is also how a scene whose initial pose is
//! already in collision is caught.

use nalgebra::{Isometry3, Point3};
use parry3d_f64::query::{self, PointProjection, PointQuery, PointQueryWithLocation};
use parry3d_f64::shape::{TriMesh as ParryTriMesh, TriMeshFlags};

use crate::mesh::{MeshError, TriMesh, IN_MEMORY};
use crate::robot::{ConvexHull, Robot};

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

    /// The distance (m) between a hull placed at `pose` and the object, 0 when they intersect:
    /// [`clearance`](Self::clearance)`.distance` without the penetration depth, which costs a
    /// projection of every object vertex.
    pub fn distance(&self, hull: &ConvexHull, pose: &Isometry3<f64>) -> f64 {
        let distance = query::distance(&Isometry3::identity(), &self.shape, pose, &hull.polyhedron)
            .unwrap_or(0.0);
        // A hull wholly inside the object does not touch its surface: test containment too.
        if distance > 0.0 && !self.project(&(pose * hull.mesh.vertices[0])).is_inside {
            distance
        } else {
            0.0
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
            let proj = hull.polyhedron.project_local_point(&local, true);
            if proj.is_inside {
                let depth = hull.polyhedron.project_local_point(&local, false).point - local;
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
    /// at `pose` (planning frame), or `None` when they touch or intersect.
    pub fn closest_points(
        &self,
        hull: &ConvexHull,
        pose: &Isometry3<f64>,
    ) -> Option<(Point3<f64>, Point3<f64>)> {
        let found = query::closest_points(
            &Isometry3::identity(),
            &self.shape,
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
}
