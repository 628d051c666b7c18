//! One convex hull per link: the paper assumes convex links (Sec. IV-A), so a link's
//! collision geometry, however many elements it has, is replaced by their common hull.

use nalgebra::Point3;
use parry3d_f64::shape::ConvexPolyhedron;

use crate::mesh::TriMesh;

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

/// The convex hull of a link's geometry, in the link frame.
#[derive(Clone, Debug)]
pub struct ConvexHull {
    /// The hull as an outward-wound triangle mesh (for sampling and display).
    pub mesh: TriMesh,
    /// The hull as parry's polyhedron (for distances and collision queries).
    pub polyhedron: ConvexPolyhedron,
    /// Enclosed volume, m^3.
    pub volume: f64,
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
        Ok(ConvexHull {
            mesh,
            polyhedron,
            volume,
        })
    }

    /// Number of hull vertices (the points of the self-collision barrier, Sec. IV-A).
    pub fn vertex_count(&self) -> usize {
        self.mesh.vertices.len()
    }
}
