//! Poisson-disk sampling of a mesh surface.

use std::{
    collections::HashMap,
    hash::{BuildHasherDefault, Hasher},
};

use nalgebra::{Isometry3, Point3, Unit, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::{MeshError, TriMesh, IN_MEMORY};

/// Expected area per sample divided by `r²` for saturated random sequential Poisson-disk sampling
/// with minimum distance `r` on a flat surface.
///
/// Such a sampling is a jammed random packing of disks of radius `r / 2`, whose coverage is about
/// 0.547 (random sequential adsorption), so the area per sample is `π (r/2)² / 0.547 ≈ 1.436 r²`.
/// [`poisson_disk`], which saturates, measures 1.435 (the interior of a 1 m square at
/// r = 5 mm, four seeds, about 71 000 samples; see `tests/mesh.rs`). On closed surfaces the
/// 3D distance across edges and curvature lower the count by about 1–2 %.
pub const EXPECTED_AREA_PER_SAMPLE_FACTOR: f64 = 1.436;

/// Darts thrown at the whole surface per `r²` of area before the gaps are processed.
const DARTS_PER_R2: f64 = 5.0;

/// Gaps smaller than this times `r²` are dropped.
const MIN_GAP_AREA_R2: f64 = 1e-12;

/// The expected number of samples at radius `r` (m) on a surface of `area` (m^2): the count
/// that [`poisson_disk`] checks against its limit of 10⁶, and a plan's memory estimate uses.
pub fn expected_samples(area: f64, r: f64) -> f64 {
    area / (EXPECTED_AREA_PER_SAMPLE_FACTOR * r * r)
}

/// The largest expected number of samples [`poisson_disk`] accepts to produce.
const MAX_SAMPLES: f64 = 1e6;

/// Samples of a surface with their outward normals.
#[derive(Clone, Debug, PartialEq)]
pub struct SurfaceSamples {
    /// Sample positions (m).
    pub points: Vec<Point3<f64>>,
    /// Unit outward normal of the surface at each sample.
    pub normals: Vec<Unit<Vector3<f64>>>,
    /// Minimum distance between two samples (m).
    pub radius: f64,
    /// Area of the sampled surface (m²).
    pub surface_area: f64,
}

impl SurfaceSamples {
    /// Number of samples.
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// Whether there are no samples.
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    /// Surface area represented by each sample, `surface_area / len` (m²); infinite when empty.
    pub fn area_per_sample(&self) -> f64 {
        self.surface_area / self.len() as f64
    }

    /// The samples moved rigidly: points become `iso * p`, normals `iso.rotation * n`.
    pub fn transformed(&self, iso: &Isometry3<f64>) -> Self {
        Self {
            points: self.points.iter().map(|p| iso * p).collect(),
            normals: self.normals.iter().map(|n| iso.rotation * n).collect(),
            radius: self.radius,
            surface_area: self.surface_area,
        }
    }
}

/// Area-uniform Poisson-disk sampling of the mesh surface at radius `r` (m).
///
/// No two samples are closer than `r` (Euclidean distance in 3D), and the set is maximal: every
/// surface point lies within `r` of a sample (up to dropped gaps of less than `10⁻¹² r²` each), so
/// the samples are a saturated random sequential packing. A surface smaller than one disk still
/// gets one sample. The normal of a sample is the face normal `(b - a) × (c - a)` of the triangle
/// it lies on, outward for an oriented mesh (see [`normalize`](super::normalize)).
///
/// Method: adaptive dart throwing (maximal Poisson-disk sampling). First `5 · A / r²` darts (`A`
/// the surface area) are thrown at the whole surface, each a triangle chosen by binary search in
/// the cumulative areas and a uniform barycentric point in it; a dart is kept unless a kept sample
/// lies within `r`, found in a hash grid of cell size `r`. Then the triangles are split by
/// longest-edge bisection into pieces no longer than `r`, and pieces inside one sample's ball
/// (all three corners within `r`) are dropped, as they can take no sample. Rounds follow of one
/// dart per remaining piece (area-weighted) and another bisection, until no piece is left. Darts
/// are uniform over a superset of the free area, so kept samples are uniform over it, as in
/// random sequential adsorption. Deterministic for given `(mesh, radius, seed)`: the random
/// numbers come from `ChaCha8Rng::seed_from_u64(seed)` and no hash-map order is used.
///
/// Errors for a radius that is not finite and > 0, an invalid mesh (see
/// [`TriMesh::validate`]), or a radius so small that about 10⁶ samples would be exceeded (the error
/// suggests the radius giving 10⁶).
pub fn poisson_disk(mesh: &TriMesh, radius: f64, seed: u64) -> Result<SurfaceSamples, MeshError> {
    if !(radius.is_finite() && radius > 0.0) {
        return Err(MeshError::InvalidRadius {
            origin: IN_MEMORY.to_owned(),
            radius,
        });
    }
    mesh.check(IN_MEMORY)?;
    let faces: Vec<Piece> = mesh.all_corners().filter_map(Piece::new).collect();
    let area: f64 = faces.iter().map(|f| f.area).sum();
    if faces.is_empty() {
        return Err(MeshError::ZeroArea {
            origin: IN_MEMORY.to_owned(),
            triangles: mesh.triangles.len(),
        });
    }
    let r2 = radius * radius;
    let expected = expected_samples(area, radius);
    if !expected.is_finite() || expected > MAX_SAMPLES {
        return Err(MeshError::RadiusTooSmall {
            origin: IN_MEMORY.to_owned(),
            radius,
            area,
            expected,
            limit: MAX_SAMPLES,
            suggested: (area / (EXPECTED_AREA_PER_SAMPLE_FACTOR * MAX_SAMPLES)).sqrt(),
        });
    }

    let mut sampler = Sampler {
        rng: ChaCha8Rng::seed_from_u64(seed),
        grid: Grid::new(radius),
        points: Vec::new(),
        normals: Vec::new(),
    };
    // Bounded by the check above: at most 5 · 1.44 · 10⁶ darts.
    let darts = (DARTS_PER_R2 * area / r2).ceil() as usize;
    sampler.throw(&faces, darts);
    let mut gaps = Vec::new();
    for face in faces {
        sampler.refine(face, radius, &mut gaps);
    }
    while !gaps.is_empty() {
        sampler.throw(&gaps, gaps.len());
        let pieces = std::mem::take(&mut gaps);
        for piece in pieces.into_iter().flat_map(Piece::bisect) {
            if piece.area > MIN_GAP_AREA_R2 * r2 && !sampler.grid.covers(&piece) {
                gaps.push(piece);
            }
        }
    }
    Ok(SurfaceSamples {
        points: sampler.points,
        normals: sampler.normals,
        radius,
        surface_area: area,
    })
}

/// The growing sample set.
struct Sampler {
    rng: ChaCha8Rng,
    grid: Grid,
    points: Vec<Point3<f64>>,
    normals: Vec<Unit<Vector3<f64>>>,
}

impl Sampler {
    /// Throws `darts` area-uniform darts at `pieces`, keeping those farther than `r` from every
    /// sample.
    fn throw(&mut self, pieces: &[Piece], darts: usize) {
        let cumulative: Vec<f64> = pieces
            .iter()
            .scan(0.0, |total, piece| {
                *total += piece.area;
                Some(*total)
            })
            .collect();
        let Some(&total) = cumulative.last() else {
            return;
        };
        for _ in 0..darts {
            let target = self.rng.random::<f64>() * total;
            let k = cumulative
                .partition_point(|&c| c <= target)
                .min(pieces.len() - 1);
            let p = pieces[k].point(self.rng.random(), self.rng.random());
            if self.grid.is_free(&p) {
                self.grid.insert(&p);
                self.points.push(p);
                self.normals.push(pieces[k].normal);
            }
        }
    }

    /// Splits `piece` into pieces no longer than `r` and pushes those not covered by one sample's
    /// ball to `gaps`.
    fn refine(&self, piece: Piece, radius: f64, gaps: &mut Vec<Piece>) {
        let mut stack = vec![piece];
        while let Some(piece) = stack.pop() {
            let longest = piece.longest_edge();
            // A piece longer than 2r fits in no ball of radius r.
            if longest <= 2.0 * radius && self.grid.covers(&piece) {
                continue;
            }
            if longest > radius {
                stack.extend(piece.bisect());
            } else {
                gaps.push(piece);
            }
        }
    }
}

/// A triangle of non-zero area with the unit normal of the mesh triangle it is part of.
struct Piece {
    corners: [Point3<f64>; 3],
    normal: Unit<Vector3<f64>>,
    area: f64,
}

impl Piece {
    /// A mesh triangle with its normal `(b - a) × (c - a) / |…|`; `None` for zero area.
    fn new(corners: [Point3<f64>; 3]) -> Option<Self> {
        let [a, b, c] = corners;
        let (normal, twice_area) = Unit::try_new_and_get((b - a).cross(&(c - a)), 0.0)?;
        Some(Self {
            corners,
            normal,
            area: twice_area / 2.0,
        })
    }

    /// The point `a + u (b - a) + v (c - a)` for `u, v` uniform in `[0, 1)`, the unit square
    /// folded onto the triangle along `u + v = 1`, which makes the point area-uniform.
    fn point(&self, u: f64, v: f64) -> Point3<f64> {
        let [a, b, c] = self.corners;
        let (u, v) = if u + v > 1.0 {
            (1.0 - u, 1.0 - v)
        } else {
            (u, v)
        };
        a + (b - a) * u + (c - a) * v
    }

    fn longest_edge(&self) -> f64 {
        let [a, b, c] = self.corners;
        [b - a, c - b, a - c]
            .iter()
            .map(|e| e.norm())
            .fold(0.0, f64::max)
    }

    /// The two halves split at the midpoint of the longest edge.
    fn bisect(self) -> impl Iterator<Item = Self> {
        let [a, b, c] = self.corners;
        let lengths = [
            (b - a).norm_squared(),
            (c - b).norm_squared(),
            (a - c).norm_squared(),
        ];
        // Rotate so that the longest edge is (a, b).
        let [a, b, c] = if lengths[0] >= lengths[1] && lengths[0] >= lengths[2] {
            [a, b, c]
        } else if lengths[1] >= lengths[2] {
            [b, c, a]
        } else {
            [c, a, b]
        };
        let m = nalgebra::center(&a, &b);
        let half = self.area / 2.0;
        [[a, m, c], [m, b, c]].into_iter().map(move |corners| Self {
            corners,
            normal: self.normal,
            area: half,
        })
    }
}

/// A uniform hash grid of cubic cells of side `r` over the samples: every sample within `r` of a
/// point lies in the point's cell or one of its 26 neighbours.
struct Grid {
    cell: f64,
    cells: HashMap<u64, Vec<Point3<f64>>, BuildHasherDefault<CellHasher>>,
}

impl Grid {
    fn new(cell: f64) -> Self {
        Self {
            cell,
            cells: HashMap::default(),
        }
    }

    /// Integer cell coordinates; `as` saturates beyond the i64 range.
    fn coords(&self, p: &Point3<f64>) -> [i64; 3] {
        [p.x, p.y, p.z].map(|c| (c / self.cell).floor() as i64)
    }

    /// Cell coordinates packed into 21 bits each: far cells sharing a key only cost time.
    fn key(coords: [i64; 3]) -> u64 {
        const MASK: u64 = (1 << 21) - 1;
        let [x, y, z] = coords.map(|c| c as u64 & MASK);
        (x << 42) | (y << 21) | z
    }

    /// Whether `f` holds for some sample in the cell of `p` (tried first) or its 26 neighbours.
    fn any_near(&self, p: &Point3<f64>, mut f: impl FnMut(&Point3<f64>) -> bool) -> bool {
        const OFFSETS: [i64; 3] = [0, -1, 1];
        let [x, y, z] = self.coords(p);
        for dx in OFFSETS {
            for dy in OFFSETS {
                for dz in OFFSETS {
                    let key =
                        Self::key([x.wrapping_add(dx), y.wrapping_add(dy), z.wrapping_add(dz)]);
                    if self
                        .cells
                        .get(&key)
                        .is_some_and(|cell| cell.iter().any(&mut f))
                    {
                        return true;
                    }
                }
            }
        }
        false
    }

    /// Whether no sample lies closer than `r` to `p`.
    fn is_free(&self, p: &Point3<f64>) -> bool {
        let r2 = self.cell * self.cell;
        !self.any_near(p, |q| (q - p).norm_squared() < r2)
    }

    /// Whether one sample's closed ball of radius `r` contains the piece, i.e. its three corners
    /// (the ball is convex).
    fn covers(&self, piece: &Piece) -> bool {
        let r2 = self.cell * self.cell;
        let corners = &piece.corners;
        self.any_near(&corners[0], |s| {
            corners.iter().all(|q| (s - q).norm_squared() <= r2)
        })
    }

    fn insert(&mut self, p: &Point3<f64>) {
        self.cells
            .entry(Self::key(self.coords(p)))
            .or_default()
            .push(*p);
    }
}

/// Hashing of packed cell keys by the splitmix64 finaliser (std's default SipHash is several
/// times slower, and the keys need no protection against collision attacks).
#[derive(Default)]
struct CellHasher(u64);

impl Hasher for CellHasher {
    fn finish(&self) -> u64 {
        crate::util::rng::mix64(self.0)
    }

    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 = self.0.rotate_left(8) ^ u64::from(b);
        }
    }

    fn write_u64(&mut self, n: u64) {
        self.0 ^= n;
    }
}
