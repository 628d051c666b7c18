//! The object's collision geometry for a physics engine that collides convex shapes: convex
//! *tiles* that follow the exact surface from inside.
//!
//! A convex decomposition (V-HACD) approximates a concave object by parts that bulge out past
//! its surface (by 6.1 mm on the mug at 0.12 m with 32 parts at most, 2.6 mm on the torus:
//! `examples/tile_deviation`), so a grasp that touches the mesh already overlaps the parts. A
//! tile instead is the convex hull of a small patch of the mesh surface and of the same
//! vertices moved inward along their normals:
//!
//! ```text
//! tile(P) = hull { v, v - h n_v : v a vertex of a triangle of P }
//! ```
//!
//! with `n_v` the angle-weighted vertex normal (all triangles at `v`, vertices welded by
//! position) and `h` the depth (m). Its outer side is the patch itself where the patch is
//! convex; where it is concave the hull spans it by chords that stand out by the sagitta
//! `s² / 8R` (patch diameter `s`, radius of curvature `R`). So every tile is *measured*: points
//! on each hull face (at most [`FACE_SAMPLE_SPACING`] apart, [`face_samples`]) and its
//! vertices are located against the mesh, and a tile is kept only when none lies more than
//! `tolerance` outside the object. Otherwise, when a moved vertex is outside (the object is
//! thinner than `h` there) the patch is retried at half the depth, else it is split in two
//! (halves by the median of the triangle centroids along their widest axis), down to single
//! triangles. A triangle whose prism stays outside at every depth down to `tolerance` gets no
//! tile (counted in [`Tiling::uncovered`]).
//!
//! Patches grow from seed triangles (in index order) over shared edges: a triangle joins when
//! its centroid is within `size / 2` of the seed's and its normal within `max_normal_angle` of
//! the seed's.
//!
//! Inside or outside: a point is inside when parry's pseudo-normal test on the closest surface
//! point says so (exact on a closed manifold surface, and on a union of overlapping closed
//! shells it never calls an outside point inside); a point it calls outside by more than
//! `tolerance` is checked by the generalised winding number ([`winding_number`]), which is
//! right for overlapping shells too (the mug's handle is a second shell whose ends lie in the
//! cup wall).

use std::collections::HashMap;

use nalgebra::{Point3, Unit, Vector3};
use rayon::prelude::*;

use crate::model::collision::ObjectShape;
use crate::model::mesh::{MeshError, TriMesh};

/// Largest edge of the pieces of a hull face whose centroids are located against the mesh, m
/// ([`face_samples`]). The outside distance of a flat face over a surface of curvature radius
/// `R` varies quadratically, so a point at `δ` from the nearest sample exceeds the sampled
/// maximum by at most about `δ² / 2R` (5 µm for δ = 1 mm, R = 0.1 m; more where the surface
/// curves tightly: `examples/tile_deviation` measures up to 0.21 mm on the bundled hourglass
/// against the 0.2 mm tolerance).
pub const FACE_SAMPLE_SPACING: f64 = 0.001;

/// How the tiles are cut.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TileParams {
    /// Largest patch diameter, m (centroids within `size / 2` of the seed's).
    pub size: f64,
    /// Depth `h` of the inward extrusion, m (halved where the object is thinner).
    pub depth: f64,
    /// Largest angle between a patch triangle's normal and the seed's, rad.
    pub max_normal_angle: f64,
    /// Largest distance a tile may reach outside the object, m.
    pub tolerance: f64,
}

impl Default for TileParams {
    /// 3 cm patches, 4 mm deep, 30°, 0.2 mm outside at most.
    fn default() -> Self {
        TileParams {
            size: 0.03,
            depth: 0.004,
            max_normal_angle: 30f64.to_radians(),
            tolerance: 0.0002,
        }
    }
}

/// Tile parameters that cannot be used, or a mesh parry cannot query.
#[derive(Debug, thiserror::Error)]
pub enum TileError {
    #[error("tile parameter `{name}` = {value} must be finite and > 0")]
    Parameter { name: &'static str, value: f64 },
    #[error("tile parameter `max_normal_angle` = {0} rad must be in (0, pi)")]
    NormalAngle(f64),
    #[error("{0}")]
    Mesh(#[from] MeshError),
}

impl TileParams {
    fn validate(&self) -> Result<(), TileError> {
        let positive = |name: &'static str, value: f64| {
            if value.is_finite() && value > 0.0 {
                Ok(())
            } else {
                Err(TileError::Parameter { name, value })
            }
        };
        positive("size", self.size)?;
        positive("depth", self.depth)?;
        positive("tolerance", self.tolerance)?;
        if !(self.max_normal_angle > 0.0 && self.max_normal_angle < std::f64::consts::PI) {
            return Err(TileError::NormalAngle(self.max_normal_angle));
        }
        Ok(())
    }
}

/// The tiles of a mesh.
#[derive(Clone, Debug, PartialEq)]
pub struct Tiling {
    /// Every tile as its convex hull (outward-wound triangles), planning frame.
    pub tiles: Vec<TriMesh>,
    /// The largest measured distance of a tile point outside the object, m (≤ tolerance).
    pub max_outside: f64,
    /// Triangles that got no tile (their prism stays outside at every depth).
    pub uncovered: usize,
}

/// The tiles of the outward-oriented `mesh` (see the module documentation), in a fixed order:
/// patches by seed triangle, the halves of a split patch in order. Errors for bad parameters or
/// a mesh parry cannot query.
pub fn surface_tiles(mesh: &TriMesh, params: &TileParams) -> Result<Tiling, TileError> {
    params.validate()?;
    let shape = ObjectShape::new(mesh)?;
    let surface = Surface::new(mesh);
    let patches = surface.patches(params);
    let judge = Judge {
        shape: &shape,
        mesh,
        tolerance: params.tolerance,
    };
    let results: Vec<PatchTiles> = patches
        .par_iter()
        .map(|patch| surface.tile_patch(patch, params.depth, &judge))
        .collect();
    let mut tiling = Tiling {
        tiles: Vec::new(),
        max_outside: 0.0,
        uncovered: 0,
    };
    for r in results {
        tiling.tiles.extend(r.tiles);
        tiling.max_outside = tiling.max_outside.max(r.max_outside);
        tiling.uncovered += r.uncovered;
    }
    Ok(tiling)
}

/// The generalised winding number of the closed surface `mesh` about `p`:
/// `w(p) = Σ_t Ω_t(p) / 4π`, with `Ω_t` the signed solid angle of triangle `t` seen from `p`
/// (Van Oosterom and Strackee: `tan(Ω/2) = a·(b×c) / (|a||b||c| + (a·b)|c| + (b·c)|a| +
/// (c·a)|b|)`, `a, b, c` the corners relative to `p`). 1 inside an outward-wound closed shell, 0
/// outside, and the sum over shells where closed shells overlap.
pub fn winding_number(mesh: &TriMesh, p: &Point3<f64>) -> f64 {
    let total: f64 = mesh
        .triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| mesh.vertices[i as usize] - p);
            let (la, lb, lc) = (a.norm(), b.norm(), c.norm());
            let numerator = a.dot(&b.cross(&c));
            let denominator = la * lb * lc + a.dot(&b) * lc + b.dot(&c) * la + c.dot(&a) * lb;
            2.0 * numerator.atan2(denominator)
        })
        .sum();
    total / (4.0 * std::f64::consts::PI)
}

/// How far points lie outside the object.
struct Judge<'a> {
    shape: &'a ObjectShape,
    mesh: &'a TriMesh,
    tolerance: f64,
}

impl Judge<'_> {
    /// The distance of `p` outside the object, m (0 inside).
    fn outside(&self, p: &Point3<f64>) -> f64 {
        let projection = self.shape.project(p);
        if projection.is_inside {
            return 0.0;
        }
        let distance = (projection.point - p).norm();
        // Beyond the tolerance, the closest shell may not be the only one: ask them all.
        if distance > self.tolerance && winding_number(self.mesh, p) >= 0.5 {
            0.0
        } else {
            distance
        }
    }

    /// The largest outside distance over the hull's vertices and face samples; stops early
    /// (returning that sample's value) once one exceeds the tolerance.
    fn hull_outside(&self, hull: &TriMesh) -> f64 {
        let mut largest: f64 = 0.0;
        let samples = face_samples(hull, FACE_SAMPLE_SPACING);
        for p in hull.vertices.iter().chain(&samples) {
            largest = largest.max(self.outside(p));
            if largest > self.tolerance {
                break;
            }
        }
        largest
    }
}

/// Points on every face of `hull`: the centroids of the pieces of its longest-edge bisection
/// down to edges of at most `spacing` (m), so every face point is within `spacing` of a sample,
/// a long face is sampled as finely as a short one and a sliver gets as few samples as its area
/// needs. A spacing below 1 µm (or not a number) is taken as 1 µm.
pub fn face_samples(hull: &TriMesh, spacing: f64) -> Vec<Point3<f64>> {
    let spacing = spacing.max(1e-6);
    let mut samples = Vec::new();
    let mut pieces: Vec<[Point3<f64>; 3]> = hull
        .triangles
        .iter()
        .map(|t| t.map(|i| hull.vertices[i as usize]))
        .collect();
    while let Some([a, b, c]) = pieces.pop() {
        let edges = [(b - a).norm(), (c - b).norm(), (a - c).norm()];
        let longest = (0..3)
            .max_by(|&i, &j| edges[i].total_cmp(&edges[j]))
            .unwrap_or(0);
        if edges[longest] <= spacing || !edges[longest].is_finite() {
            samples.push(Point3::from((a.coords + b.coords + c.coords) / 3.0));
            continue;
        }
        // Rotated so that the longest edge is (p, q), which is halved.
        let [p, q, r] = [[a, b, c], [b, c, a], [c, a, b]][longest];
        let m = p + (q - p) / 2.0;
        pieces.push([p, m, r]);
        pieces.push([m, q, r]);
    }
    samples
}

/// The tiles of one patch.
struct PatchTiles {
    tiles: Vec<TriMesh>,
    max_outside: f64,
    uncovered: usize,
}

/// The mesh with welded vertices, triangle adjacency, centroids and normals.
struct Surface {
    vertices: Vec<Point3<f64>>,
    triangles: Vec<[usize; 3]>,
    centroids: Vec<Point3<f64>>,
    normals: Vec<Unit<Vector3<f64>>>,
    /// Angle-weighted unit normal per welded vertex.
    vertex_normals: Vec<Vector3<f64>>,
    /// Triangles sharing an edge, per triangle.
    neighbours: Vec<Vec<usize>>,
}

impl Surface {
    fn new(mesh: &TriMesh) -> Surface {
        let mut index: HashMap<[u64; 3], usize> = HashMap::new();
        let mut vertices = Vec::new();
        let welded: Vec<usize> = mesh
            .vertices
            .iter()
            .map(|p| {
                let key = [p.x, p.y, p.z].map(|c| (c + 0.0).to_bits());
                *index.entry(key).or_insert_with(|| {
                    vertices.push(*p);
                    vertices.len() - 1
                })
            })
            .collect();
        let mut triangles = Vec::new();
        let mut normals = Vec::new();
        for t in &mesh.triangles {
            let t = t.map(|i| welded[i as usize]);
            let [a, b, c] = t.map(|i| vertices[i]);
            if let Some(n) = Unit::try_new((b - a).cross(&(c - a)), 0.0) {
                triangles.push(t);
                normals.push(n);
            }
        }
        let centroids = triangles
            .iter()
            .map(|t| {
                Point3::from(t.iter().map(|&i| vertices[i].coords).sum::<Vector3<f64>>() / 3.0)
            })
            .collect();
        let vertex_normals = vertex_normals(&vertices, &triangles, &normals);
        let neighbours = edge_neighbours(&triangles);
        Surface {
            vertices,
            triangles,
            centroids,
            normals,
            vertex_normals,
            neighbours,
        }
    }

    /// Patches grown from seeds in triangle order (see the module documentation).
    fn patches(&self, params: &TileParams) -> Vec<Vec<usize>> {
        let cos_max = params.max_normal_angle.cos();
        let radius = params.size / 2.0;
        let mut assigned = vec![false; self.triangles.len()];
        let mut patches = Vec::new();
        for seed in 0..self.triangles.len() {
            if assigned[seed] {
                continue;
            }
            assigned[seed] = true;
            let mut patch = vec![seed];
            let mut next = 0;
            while next < patch.len() {
                let t = patch[next];
                next += 1;
                for &u in &self.neighbours[t] {
                    if !assigned[u]
                        && (self.centroids[u] - self.centroids[seed]).norm() <= radius
                        && self.normals[u].dot(&self.normals[seed]) >= cos_max
                    {
                        assigned[u] = true;
                        patch.push(u);
                    }
                }
            }
            patch.sort_unstable();
            patches.push(patch);
        }
        patches
    }

    /// The tiles of `patch` at `depth`: kept when within the tolerance, else retried thinner
    /// (a moved vertex is outside) or split (the hull spans a concave part).
    fn tile_patch(&self, patch: &[usize], depth: f64, judge: &Judge) -> PatchTiles {
        let mut done = PatchTiles {
            tiles: Vec::new(),
            max_outside: 0.0,
            uncovered: 0,
        };
        let mut stack = vec![(patch.to_vec(), depth)];
        while let Some((patch, depth)) = stack.pop() {
            let (surface, moved) = self.tile_points(&patch, depth);
            let too_deep = moved.iter().any(|p| judge.outside(p) > judge.tolerance);
            let hull = if too_deep {
                None
            } else {
                hull_of(&[surface, moved].concat())
            };
            let outside = hull.as_ref().map(|h| judge.hull_outside(h));
            match (hull, outside) {
                (Some(hull), Some(outside)) if outside <= judge.tolerance => {
                    done.max_outside = done.max_outside.max(outside);
                    done.tiles.push(hull);
                }
                _ if !too_deep && patch.len() > 1 => {
                    let (first, second) = self.split(patch);
                    // Pushed in reverse so that the first half is tiled first.
                    stack.push((second, depth));
                    stack.push((first, depth));
                }
                _ if depth / 2.0 >= judge.tolerance => stack.push((patch, depth / 2.0)),
                _ => done.uncovered += patch.len(),
            }
        }
        done
    }

    /// The patch's (welded, distinct) vertices, and the same moved `depth` inward.
    fn tile_points(&self, patch: &[usize], depth: f64) -> (Vec<Point3<f64>>, Vec<Point3<f64>>) {
        let mut ids: Vec<usize> = patch.iter().flat_map(|&t| self.triangles[t]).collect();
        ids.sort_unstable();
        ids.dedup();
        let surface: Vec<Point3<f64>> = ids.iter().map(|&i| self.vertices[i]).collect();
        let moved = ids
            .iter()
            .map(|&i| self.vertices[i] - self.vertex_normals[i] * depth)
            .collect();
        (surface, moved)
    }

    /// The two halves of a patch by the median centroid along the centroids' widest axis.
    fn split(&self, mut patch: Vec<usize>) -> (Vec<usize>, Vec<usize>) {
        let (lo, hi) = patch.iter().fold(
            (
                Point3::from(Vector3::repeat(f64::INFINITY)),
                Point3::from(Vector3::repeat(f64::NEG_INFINITY)),
            ),
            |(lo, hi), &t| (lo.inf(&self.centroids[t]), hi.sup(&self.centroids[t])),
        );
        let axis = (hi - lo).imax();
        patch.sort_by(|&a, &b| {
            self.centroids[a][axis]
                .total_cmp(&self.centroids[b][axis])
                .then(a.cmp(&b))
        });
        let second = patch.split_off(patch.len() / 2);
        (patch, second)
    }
}

/// The convex hull of `points` as an outward-wound mesh; `None` when it spans no volume.
fn hull_of(points: &[Point3<f64>]) -> Option<TriMesh> {
    let (vertices, triangles) = parry3d_f64::transformation::try_convex_hull(points).ok()?;
    let mesh = TriMesh {
        vertices,
        triangles,
    };
    (mesh.signed_volume() > 0.0).then_some(mesh)
}

/// Angle-weighted vertex normals (Thürmer and Wüthrich): each triangle adds its unit normal
/// times its interior angle at the vertex.
fn vertex_normals(
    vertices: &[Point3<f64>],
    triangles: &[[usize; 3]],
    normals: &[Unit<Vector3<f64>>],
) -> Vec<Vector3<f64>> {
    let mut sums = vec![Vector3::zeros(); vertices.len()];
    for (t, n) in triangles.iter().zip(normals) {
        for k in 0..3 {
            let (v, a, b) = (t[k], t[(k + 1) % 3], t[(k + 2) % 3]);
            let angle = (vertices[a] - vertices[v]).angle(&(vertices[b] - vertices[v]));
            sums[v] += n.into_inner() * angle;
        }
    }
    sums.into_iter()
        .map(|s| s.try_normalize(0.0).unwrap_or_else(Vector3::zeros))
        .collect()
}

/// Per triangle, the triangles that share one of its edges (welded vertices).
fn edge_neighbours(triangles: &[[usize; 3]]) -> Vec<Vec<usize>> {
    let mut edges: HashMap<(usize, usize), Vec<usize>> = HashMap::new();
    for (i, t) in triangles.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            edges.entry((a.min(b), a.max(b))).or_default().push(i);
        }
    }
    let mut neighbours = vec![Vec::new(); triangles.len()];
    for sharing in edges.values() {
        for &i in sharing {
            neighbours[i].extend(sharing.iter().filter(|&&j| j != i));
        }
    }
    for n in &mut neighbours {
        n.sort_unstable();
        n.dedup();
    }
    neighbours
}
