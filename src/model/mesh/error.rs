//! Errors of mesh loading, validation, normalisation and sampling.

/// What went wrong with a mesh, and for which mesh.
///
/// Every variant names its mesh by `origin`: the file path for [`TriMesh::load`](super::TriMesh::load),
/// the caller's label for [`TriMesh::validate`](super::TriMesh::validate), and
/// [`IN_MEMORY`](super::IN_MEMORY) for [`normalize`](super::normalize) and
/// [`poisson_disk`](super::poisson_disk), which callers can relabel with
/// [`with_origin`](Self::with_origin).
#[derive(Debug, thiserror::Error)]
pub enum MeshError {
    /// The file could not be read.
    #[error(
        "{origin}: cannot read the mesh file ({error}); check that the path exists and is readable"
    )]
    Io {
        origin: String,
        #[source]
        error: std::io::Error,
    },
    /// The file extension is not one of the supported formats.
    #[error(
        "{origin}: unsupported mesh file extension {extension:?}; use an .stl, .obj or .dae file \
         (any letter case)"
    )]
    UnsupportedFormat { origin: String, extension: String },
    /// The file content is not valid for its format.
    #[error(
        "{origin}: cannot parse as {format}: {reason}; check that the file is a complete, valid \
         {format} file"
    )]
    Parse {
        origin: String,
        format: &'static str,
        reason: String,
    },
    /// The mesh has no triangles at all.
    #[error(
        "{origin}: the mesh has no triangles; a grasped object needs a surface mesh with at least \
         one triangle of non-zero area"
    )]
    NoTriangles { origin: String },
    /// A vertex coordinate is NaN or infinite.
    #[error(
        "{origin}: vertex {vertex} has a non-finite coordinate {coords:?}; repair or re-export the \
         mesh"
    )]
    NonFiniteVertex {
        origin: String,
        vertex: usize,
        coords: [f64; 3],
    },
    /// A triangle refers to a vertex that does not exist.
    #[error(
        "{origin}: triangle {triangle} refers to vertex index {index}, but the mesh has only \
         {vertex_count} vertices; the mesh is corrupt or truncated"
    )]
    IndexOutOfRange {
        origin: String,
        triangle: usize,
        index: u32,
        vertex_count: usize,
    },
    /// Every triangle has zero area.
    #[error(
        "{origin}: all {triangles} triangles have zero area, so the mesh has no surface; check for \
         collapsed geometry or a zero scale"
    )]
    ZeroArea { origin: String, triangles: usize },
    /// The mesh spans no volume, nor does its convex hull: a sheet.
    #[error(
        "{origin}: the mesh is flat: it encloses no volume, nor does its convex hull (volume \
         {volume:.1e} for an extent of {extent:.3e}, in the file's units); the grasp is judged by \
         the object's weight, so give a solid: a closed mesh, or one with thickness"
    )]
    Flat {
        origin: String,
        volume: f64,
        extent: f64,
    },
    /// The normalisation size is not a positive finite length.
    #[error(
        "{origin}: the normalisation size must be finite and > 0 m, got {size}; pass the wanted \
         largest bounding-box extent in metres"
    )]
    InvalidSize { origin: String, size: f64 },
    /// The Poisson-disk radius is not a positive finite length.
    #[error(
        "{origin}: the Poisson-disk radius must be finite and > 0 m, got {radius}; pass the minimum \
         sample spacing in metres"
    )]
    InvalidRadius { origin: String, radius: f64 },
    /// The Poisson-disk radius would give too many samples.
    #[error(
        "{origin}: the Poisson-disk radius {radius} m is too small for this mesh: its area of \
         {area:.3e} m^2 would need about {expected:.1e} samples (limit {limit:.0e}); use a radius of \
         at least {suggested:.3e} m (about {limit:.0e} samples) or a smaller mesh"
    )]
    RadiusTooSmall {
        origin: String,
        radius: f64,
        area: f64,
        expected: f64,
        limit: f64,
        suggested: f64,
    },
}

impl MeshError {
    /// The error with its mesh named `origin` (e.g. the file a mesh was loaded from).
    #[must_use]
    pub fn with_origin(mut self, origin: impl Into<String>) -> Self {
        *self.origin_mut() = origin.into();
        self
    }

    fn origin_mut(&mut self) -> &mut String {
        match self {
            Self::Io { origin, .. }
            | Self::UnsupportedFormat { origin, .. }
            | Self::Parse { origin, .. }
            | Self::NoTriangles { origin }
            | Self::NonFiniteVertex { origin, .. }
            | Self::IndexOutOfRange { origin, .. }
            | Self::ZeroArea { origin, .. }
            | Self::Flat { origin, .. }
            | Self::InvalidSize { origin, .. }
            | Self::InvalidRadius { origin, .. }
            | Self::RadiusTooSmall { origin, .. } => origin,
        }
    }
}
