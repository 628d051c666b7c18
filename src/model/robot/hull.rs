//! One convex hull per link: the paper assumes convex links (Sec. IV-A), so a link's
//! collision geometry, however many elements it has, is replaced by their common hull.

use nalgebra::{Isometry3, Point3, Vector3};
use parry3d_f64::query::gjk::VoronoiSimplex;
use parry3d_f64::query::{self, PointProjection};
use parry3d_f64::shape::ConvexPolyhedron;

use super::climb::{Climber, VertexGraph};

use crate::model::mesh::TriMesh;

/// Why a link's geometry has no usable convex hull.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum HullError {
    #[error("its geometry is flat or degenerate: it has no convex hull ({0})")]
    NoHull(String),
    #[error(
        "its geometry is flat or degenerate (hull volume {volume:.3e} m^3 for an extent of \
         {extent:.3e} m): a link must enclose a volume"
    )]
    Flat { volume: f64, extent: f64 },
    #[error("parry could not build a polyhedron from its hull")]
    Polyhedron,
}

/// The margin (m) by which a face-plane bound ([`ConvexHull::separated_by`]) must clear a
/// distance before a test skips what the bound puts beyond it: the planes are rounded, and
/// GJK's distances too, and a skip must never change what the exact query would answer.
pub const PLANE_ROUNDING: f64 = 1e-12;

/// The convex hull of a link's geometry, in the link frame.
#[derive(Clone, Debug)]
pub struct ConvexHull {
    /// The hull as an outward-wound triangle mesh (for sampling and display).
    pub mesh: TriMesh,
    /// The hull as parry's polyhedron (for distances and collision queries).
    pub polyhedron: ConvexPolyhedron,
    /// Enclosed volume, m^3.
    pub volume: f64,
    /// The distinct face planes in the link frame (coplanar triangles merged): unit outward
    /// normal `n` and offset `o`, the hull being `{x : n . x <= o}` over all of them.
    pub planes: Vec<(Vector3<f64>, f64)>,
    /// The vertex graph the support point is found by hill climbing on (a detailed hull's;
    /// `None` for small hulls, which are scanned), [`super::climb`].
    graph: Option<VertexGraph>,
}

impl ConvexHull {
    /// The hull of `points`; an error when the points span no volume.
    pub fn from_points(points: &[Point3<f64>]) -> Result<ConvexHull, HullError> {
        let (vertices, triangles) = parry3d_f64::transformation::try_convex_hull(points)
            .map_err(|e| HullError::NoHull(format!("{e:?}")))?;
        let mesh = TriMesh {
            vertices,
            triangles,
        };
        let volume = mesh.signed_volume();
        let (lo, hi) = mesh.aabb();
        let extent = (hi - lo).max();
        // A flat or degenerate point set: its "hull" has (almost) no volume.
        if volume.is_nan() || volume <= 1e-9 * extent.powi(3) || extent <= 0.0 {
            return Err(HullError::Flat { volume, extent });
        }
        let polyhedron = ConvexPolyhedron::from_convex_mesh(mesh.vertices.clone(), &mesh.triangles)
            .ok_or(HullError::Polyhedron)?;
        let planes = face_planes(&mesh);
        // The walk runs over the triangulation's edges, on parry's points: they must be the same.
        let graph = (polyhedron.points() == &mesh.vertices[..])
            .then(|| VertexGraph::of(&mesh.vertices, &mesh.triangles))
            .flatten();
        Ok(ConvexHull {
            mesh,
            polyhedron,
            volume,
            planes,
            graph,
        })
    }

    /// The hull as GJK's support map: parry's polyhedron, with its support point found by
    /// hill climbing where the hull is detailed ([`super::climb`]; the same
    /// points, so the same answers to the bit).
    pub fn support(&self) -> Climber<'_> {
        Climber::new(&self.polyhedron, self.graph.as_ref())
    }

    /// The projection of `point` (link frame) onto the hull: parry's
    /// `ConvexPolyhedron::project_local_point` through [`Self::support`].
    pub fn project_local_point(&self, point: &Point3<f64>, solid: bool) -> PointProjection {
        let support = self.support();
        query::details::local_point_projection_on_support_map(
            &support,
            &mut VoronoiSimplex::new(),
            point,
            solid,
        )
    }

    /// The distance from `point` (link frame) to the hull, negative inside unless `solid`:
    /// parry's `distance_to_local_point` through [`Self::support`].
    pub fn distance_to_local_point(&self, point: &Point3<f64>, solid: bool) -> f64 {
        let projection = self.project_local_point(point, solid);
        let distance = nalgebra::distance(point, &projection.point);
        if solid || !projection.is_inside {
            distance
        } else {
            -distance
        }
    }

    /// Whether this hull at `pose` and `other` at `other_pose` (link poses in one frame)
    /// intersect: parry's `intersection_test` of two polyhedra (GJK on their support maps),
    /// through [`Self::support`] for both.
    pub fn intersects(
        &self,
        pose: &Isometry3<f64>,
        other: &ConvexHull,
        other_pose: &Isometry3<f64>,
    ) -> bool {
        query::details::intersection_test_support_map_support_map(
            &pose.inv_mul(other_pose),
            &self.support(),
            &other.support(),
        )
    }

    /// Whether some face plane has every one of `points` (link frame) at least `gap` (m)
    /// outside it: then every point of their convex hull lies that far outside the plane, so
    /// their hull is at least `gap` from this one (a lower bound of the distance). Decided at
    /// the first such plane, so a point set beside the hull costs a few planes rather than all
    /// of them (a detailed URDF mesh's hull has hundreds of faces, and the bounded distance
    /// asks this of every triangle it visits).
    pub fn separated_by(&self, points: &[Point3<f64>], gap: f64) -> bool {
        self.planes
            .iter()
            .any(|(n, offset)| points.iter().all(|p| n.dot(&p.coords) - offset >= gap))
    }

    /// The farthest any point of the hull moves (m) when the link goes from pose `from` to
    /// pose `to`: its farthest moving vertex's distance, since the displacement
    /// `|T' x - T x|` is convex in `x`. Nothing comes nearer to or farther from the hull by
    /// more than this.
    pub fn displacement(&self, from: &Isometry3<f64>, to: &Isometry3<f64>) -> f64 {
        max_displacement(&self.mesh.vertices, from, to)
    }

    /// Number of hull vertices (the points of the self-collision barrier, Sec. IV-A).
    pub fn vertex_count(&self) -> usize {
        self.mesh.vertices.len()
    }
}

/// The farthest any of `points` (link frame) moves between the poses `from` and `to`, m.
pub(crate) fn max_displacement(
    points: &[Point3<f64>],
    from: &Isometry3<f64>,
    to: &Isometry3<f64>,
) -> f64 {
    points
        .iter()
        .map(|p| (to * p - from * p).norm_squared())
        .fold(0.0, f64::max)
        .sqrt()
}

/// The distinct planes of an outward-wound convex mesh's faces (see [`ConvexHull::planes`]).
fn face_planes(mesh: &TriMesh) -> Vec<(Vector3<f64>, f64)> {
    let v = &mesh.vertices;
    let mut planes: Vec<(Vector3<f64>, f64)> = Vec::new();
    for t in &mesh.triangles {
        let [a, b, c] = t.map(|i| v[i as usize]);
        let n = (b - a).cross(&(c - a));
        let len = n.norm();
        if len == 0.0 {
            continue;
        }
        let (n, offset) = (n / len, (n / len).dot(&a.coords));
        let same = |(m, o): &(Vector3<f64>, f64)| {
            (m - n).norm_squared() <= 1e-24 && (o - offset).abs() <= 1e-12
        };
        if !planes.iter().any(same) {
            planes.push((n, offset));
        }
    }
    planes
}
