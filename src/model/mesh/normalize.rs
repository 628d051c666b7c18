//! The object normalisation of the planner: centre, uniform scale and outward orientation.

use std::sync::OnceLock;

use nalgebra::{Point3, Vector3};

use super::{poisson_disk, MeshError, SurfaceSamples, TriMesh, IN_MEMORY};

/// Which centroid [`normalize`] put at the origin.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CentreKind {
    /// The centroid of the enclosed solid (the centre of mass of a uniform-density object).
    Volume,
    /// The centroid of the surface, used for open meshes whose enclosed volume is meaningless.
    Area,
}

/// A mesh in the planning frame, with the map from the file frame.
///
/// A planning-frame point is `scale * file_point + translation`.
#[derive(Clone, Debug, PartialEq)]
pub struct NormalizedMesh {
    /// The centred, scaled and outward-oriented mesh (m).
    pub mesh: TriMesh,
    /// Uniform scale factor from the file frame (dimensionless).
    pub scale: f64,
    /// Translation applied after scaling (m).
    pub translation: Vector3<f64>,
    /// Which centroid is now at the origin.
    pub centre: CentreKind,
    /// Whether the mesh was found closed (watertight with a non-negligible volume).
    pub closed: bool,
    /// The surface sampled at [`SURFACE_SPACING`], on first use
    /// ([`NormalizedMesh::surface_samples`]); empty when built.
    pub surface: OnceLock<SurfaceSamples>,
}

/// The spacing of [`NormalizedMesh::surface_samples`], m.
pub const SURFACE_SPACING: f64 = 0.004;

impl NormalizedMesh {
    /// The whole surface Poisson-disk sampled at [`SURFACE_SPACING`] (seed 0): sampled once, on
    /// the first call, for every judgement of a grasp of this object that needs points all over
    /// it (the simulation's contact candidates, [`crate::judge::settle`]).
    pub fn surface_samples(&self) -> Result<&SurfaceSamples, MeshError> {
        if let Some(samples) = self.surface.get() {
            return Ok(samples);
        }
        let samples = poisson_disk(&self.mesh, SURFACE_SPACING, 0)?;
        Ok(self.surface.get_or_init(|| samples))
    }
}

/// Below this `|V| / (A · L)` (volume over area times largest extent) a mesh counts as having no
/// volume; a cube has 1/6, a closed plate of thickness `t` and side `L` about `t / (2 L)`.
const MIN_VOLUME_RATIO: f64 = 1e-6;

/// Normalises a mesh as the planner's design does: centres it at its volume centroid (the paper
/// puts the centre of mass at the origin), scales it uniformly so that its largest bounding-box
/// extent is `size` (m), and orients it outward (every triangle flipped if the signed volume
/// about the new origin is negative).
///
/// A mesh is closed when every edge, after welding vertices with identical coordinates, is shared
/// by exactly two triangles traversing it in opposite directions, and `|V| > 1e-6 · A · L`. An open
/// mesh has no meaningful volume centroid, so its area centroid is used instead, and its
/// orientation test is a heuristic. The mesh is [`validate`](TriMesh::validate)d first (its
/// zero-area triangles are dropped); `size` must be finite and > 0.
pub fn normalize(mesh: &TriMesh, size: f64) -> Result<NormalizedMesh, MeshError> {
    if !(size.is_finite() && size > 0.0) {
        return Err(MeshError::InvalidSize {
            origin: IN_MEMORY.to_owned(),
            size,
        });
    }
    let mesh = mesh.clone().validate(IN_MEMORY)?;
    let (lo, hi) = mesh.aabb();
    let extent = (hi - lo).max();
    // Moments about the box centre keep the sums well conditioned for meshes far from the origin.
    let reference = nalgebra::center(&lo, &hi);
    let moments = Moments::of(&mesh, &reference);
    let closed =
        is_closed_surface(&mesh) && moments.volume.abs() > MIN_VOLUME_RATIO * moments.area * extent;
    if !closed {
        // An open mesh is judged as the solid of its convex hull (`judge::mass`); a sheet has
        // none, and no weight to hold.
        let volume = parry3d_f64::transformation::try_convex_hull(&mesh.vertices).map_or(
            0.0,
            |(vertices, triangles)| {
                TriMesh {
                    vertices,
                    triangles,
                }
                .signed_volume()
                .abs()
            },
        );
        // (A NaN volume, from a hull parry could not close, is no solid either.)
        let solid = volume > MIN_VOLUME_RATIO * moments.area * extent;
        if !solid {
            return Err(MeshError::Flat {
                origin: IN_MEMORY.to_owned(),
                volume,
                extent,
            });
        }
    }
    let (offset, centre) = if closed {
        (moments.volume_moment / moments.volume, CentreKind::Volume)
    } else {
        (moments.area_moment / moments.area, CentreKind::Area)
    };
    let scale = size / extent;
    let translation = -(reference.coords + offset) * scale;
    let mut mesh = TriMesh {
        vertices: mesh
            .vertices
            .iter()
            .map(|p| (p.coords * scale + translation).into())
            .collect(),
        triangles: mesh.triangles,
    };
    if mesh.signed_volume() < 0.0 {
        mesh.flip_winding();
    }
    Ok(NormalizedMesh {
        mesh,
        scale,
        translation,
        centre,
        closed,
        surface: OnceLock::new(),
    })
}

/// Area and volume with their first moments about a reference point `o`: for each triangle
/// `(a, b, c)` taken relative to `o`, area `A = |(b - a) × (c - a)| / 2` with moment
/// `A (a + b + c) / 3`, and the signed volume `V = a · (b × c) / 6` of the tetrahedron `(o, a, b, c)`
/// with moment `V (a + b + c) / 4`.
struct Moments {
    area: f64,
    area_moment: Vector3<f64>,
    volume: f64,
    volume_moment: Vector3<f64>,
}

impl Moments {
    fn of(mesh: &TriMesh, o: &Point3<f64>) -> Self {
        let mut m = Self {
            area: 0.0,
            area_moment: Vector3::zeros(),
            volume: 0.0,
            volume_moment: Vector3::zeros(),
        };
        for [a, b, c] in mesh.all_corners().map(|t| t.map(|p| p - o)) {
            let sum = a + b + c;
            let area = (b - a).cross(&(c - a)).norm() / 2.0;
            let volume = a.dot(&b.cross(&c)) / 6.0;
            m.area += area;
            m.area_moment += sum * (area / 3.0);
            m.volume += volume;
            m.volume_moment += sum * (volume / 4.0);
        }
        m
    }
}

/// Whether the mesh is a closed, consistently oriented surface: after welding vertices with
/// identical coordinates, every edge is used by exactly two triangles, once in each direction.
fn is_closed_surface(mesh: &TriMesh) -> bool {
    let ids = weld(&mesh.vertices);
    // (smaller id, larger id, whether the triangle runs from the smaller to the larger)
    let mut edges: Vec<(usize, usize, bool)> = Vec::with_capacity(3 * mesh.triangles.len());
    for t in &mesh.triangles {
        for k in 0..3 {
            let (i, j) = (ids[t[k] as usize], ids[t[(k + 1) % 3] as usize]);
            edges.push((i.min(j), i.max(j), i < j));
        }
    }
    edges.sort_unstable();
    edges
        .chunk_by(|e, f| (e.0, e.1) == (f.0, f.1))
        .all(|run| run.len() == 2 && run[0].2 != run[1].2)
}

/// A vertex id per vertex, equal for vertices with identical coordinates (STL files repeat each
/// shared vertex in every triangle). Deterministic: ids follow the lexicographic coordinate order.
fn weld(vertices: &[Point3<f64>]) -> Vec<usize> {
    // `+ 0.0` turns -0.0 into 0.0 so that both weld together.
    let key = |i: usize| vertices[i].coords.map(|c| c + 0.0);
    let mut order: Vec<usize> = (0..vertices.len()).collect();
    order.sort_unstable_by(|&i, &j| {
        let (p, q) = (key(i), key(j));
        p.x.total_cmp(&q.x)
            .then(p.y.total_cmp(&q.y))
            .then(p.z.total_cmp(&q.z))
    });
    let mut ids = vec![0; vertices.len()];
    let mut id = 0;
    for (k, pair) in order.windows(2).enumerate() {
        if key(pair[0]) != key(pair[1]) {
            id += 1;
        }
        ids[order[k + 1]] = id;
    }
    ids
}
