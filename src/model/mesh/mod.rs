//! Triangle meshes of grasped objects: loading (STL, OBJ, COLLADA), validation, the object
//! normalisation of the planner, Poisson-disk surface sampling and the principal axes.
//!
//! Units are SI throughout: lengths in metres, areas in m², volumes in m³.

mod collada;
mod error;
mod load;
mod mesh_loader;
mod normalize;
mod poisson;
mod principal;
pub mod shapes;

pub use error::MeshError;
pub use normalize::{normalize, CentreKind, NormalizedMesh, SURFACE_SPACING};
pub use poisson::{
    expected_samples, poisson_disk, SurfaceSamples, EXPECTED_AREA_PER_SAMPLE_FACTOR,
};
pub use principal::PrincipalAxes;

use nalgebra::{Isometry3, Point3, Unit, Vector3};

/// The label that [`MeshError`]s carry for meshes that did not come from a file; replace it with
/// [`MeshError::with_origin`].
pub const IN_MEMORY: &str = "in-memory mesh";

/// A triangle mesh in metres.
///
/// Triangles are counter-clockwise seen from outside (outward normals) once normalised or
/// oriented, see [`normalize`].
#[derive(Clone, Debug, PartialEq)]
pub struct TriMesh {
    /// Vertex positions (m).
    pub vertices: Vec<Point3<f64>>,
    /// Vertex indices of each triangle.
    pub triangles: Vec<[u32; 3]>,
}

impl TriMesh {
    /// Builds a mesh from its parts and [`validate`](Self::validate)s it; `origin` names the mesh
    /// in errors.
    pub fn from_parts(
        vertices: Vec<Point3<f64>>,
        triangles: Vec<[u32; 3]>,
        origin: &str,
    ) -> Result<Self, MeshError> {
        Self {
            vertices,
            triangles,
        }
        .validate(origin)
    }

    /// Checks the mesh and drops its zero-area triangles.
    ///
    /// Errors if the mesh has no triangles, a non-finite vertex coordinate, a vertex index out of
    /// range, or no triangle of non-zero area. A triangle counts as zero-area when
    /// `|(b - a) × (c - a)| <= ε · max_edge²` (ε the `f64` machine epsilon): real meshes contain such
    /// triangles among good ones, and they are dropped silently. `origin` (a file path or any
    /// label) names the mesh in errors.
    pub fn validate(mut self, origin: &str) -> Result<Self, MeshError> {
        self.check(origin)?;
        let count = self.triangles.len();
        let vertices = &self.vertices;
        self.triangles
            .retain(|t| !is_degenerate(&t.map(|i| vertices[i as usize])));
        if self.triangles.is_empty() {
            return Err(MeshError::ZeroArea {
                origin: origin.to_owned(),
                triangles: count,
            });
        }
        Ok(self)
    }

    /// The structural checks of [`validate`](Self::validate): some triangles, finite vertices,
    /// indices in range.
    fn check(&self, origin: &str) -> Result<(), MeshError> {
        if self.triangles.is_empty() {
            return Err(MeshError::NoTriangles {
                origin: origin.to_owned(),
            });
        }
        if let Some(vertex) = self
            .vertices
            .iter()
            .position(|p| !p.iter().all(|c| c.is_finite()))
        {
            let p = self.vertices[vertex];
            return Err(MeshError::NonFiniteVertex {
                origin: origin.to_owned(),
                vertex,
                coords: [p.x, p.y, p.z],
            });
        }
        let vertex_count = self.vertices.len();
        for (triangle, t) in self.triangles.iter().enumerate() {
            if let Some(&index) = t.iter().find(|&&i| i as usize >= vertex_count) {
                return Err(MeshError::IndexOutOfRange {
                    origin: origin.to_owned(),
                    triangle,
                    index,
                    vertex_count,
                });
            }
        }
        Ok(())
    }

    /// The corners of triangle `i`, or `None` if `i` or one of its vertex indices is out of range.
    pub fn triangle(&self, i: usize) -> Option<[Point3<f64>; 3]> {
        self.corners(self.triangles.get(i)?)
    }

    /// The unit normal `(b - a) × (c - a) / |…|` of triangle `i`; `None` if the triangle does not
    /// exist or has exactly zero area.
    pub fn triangle_normal(&self, i: usize) -> Option<Unit<Vector3<f64>>> {
        let [a, b, c] = self.triangle(i)?;
        Unit::try_new((b - a).cross(&(c - a)), 0.0)
    }

    /// Surface area `Σ |(b - a) × (c - a)| / 2` (m²).
    pub fn area(&self) -> f64 {
        self.all_corners()
            .map(|[a, b, c]| (b - a).cross(&(c - a)).norm() / 2.0)
            .sum()
    }

    /// Signed enclosed volume by the divergence theorem, `Σ a · (b × c) / 6` (m³).
    ///
    /// Positive for a closed mesh with outward orientation; for an open mesh the value depends on
    /// where the origin is.
    pub fn signed_volume(&self) -> f64 {
        self.all_corners()
            .map(|[a, b, c]| a.coords.dot(&b.coords.cross(&c.coords)) / 6.0)
            .sum()
    }

    /// Axis-aligned bounding box `(min, max)` of the vertices (m); both corners are the origin for
    /// a mesh without vertices.
    pub fn aabb(&self) -> (Point3<f64>, Point3<f64>) {
        let Some(first) = self.vertices.first() else {
            return (Point3::origin(), Point3::origin());
        };
        self.vertices
            .iter()
            .fold((*first, *first), |(lo, hi), p| (lo.inf(p), hi.sup(p)))
    }

    /// The mesh moved rigidly: every vertex `p` becomes `iso * p`.
    pub fn transformed(&self, iso: &Isometry3<f64>) -> Self {
        Self {
            vertices: self.vertices.iter().map(|p| iso * p).collect(),
            triangles: self.triangles.clone(),
        }
    }

    /// The mesh scaled per axis (URDF `<mesh scale>`): every vertex `p` becomes
    /// `(sx·px, sy·py, sz·pz)`.
    ///
    /// A scale with negative determinant `sx·sy·sz < 0` mirrors the mesh; the winding of every
    /// triangle is then flipped so that outward normals stay outward.
    pub fn scaled(&self, scale: &Vector3<f64>) -> Self {
        let mut mesh = Self {
            vertices: self
                .vertices
                .iter()
                .map(|p| p.coords.component_mul(scale).into())
                .collect(),
            triangles: self.triangles.clone(),
        };
        if scale.x * scale.y * scale.z < 0.0 {
            mesh.flip_winding();
        }
        mesh
    }

    /// Reverses the orientation of every triangle.
    fn flip_winding(&mut self) {
        self.triangles.iter_mut().for_each(|t| t.swap(1, 2));
    }

    fn corners(&self, t: &[u32; 3]) -> Option<[Point3<f64>; 3]> {
        let vertex = |i: u32| self.vertices.get(i as usize).copied();
        Some([vertex(t[0])?, vertex(t[1])?, vertex(t[2])?])
    }

    /// The corners of every triangle whose indices are in range.
    fn all_corners(&self) -> impl Iterator<Item = [Point3<f64>; 3]> + '_ {
        self.triangles.iter().filter_map(|t| self.corners(t))
    }
}

/// Whether a triangle has zero area up to rounding: `|(b - a) × (c - a)| <= ε · max_edge²`.
fn is_degenerate([a, b, c]: &[Point3<f64>; 3]) -> bool {
    let longest_squared = [b - a, c - b, a - c]
        .iter()
        .map(|e| e.norm_squared())
        .fold(0.0, f64::max);
    (b - a).cross(&(c - a)).norm() <= f64::EPSILON * longest_squared
}
