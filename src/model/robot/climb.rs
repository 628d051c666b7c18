//! The support point of a detailed hull by hill climbing over its vertex graph.
//!
//! GJK asks a convex shape for its support point `argmax_v v·d` a few times per query, and
//! parry's [`ConvexPolyhedron`] answers by scanning every vertex. The hulls of real URDFs'
//! collision meshes have hundreds of vertices (the Inspire Hand's 682 to 1153), and there the
//! scans were an eighth of a plan's time (`perf` of the Inspire's mug: `CSOPoint::from_shapes`
//! 13%). A linear function over a convex polytope has no local maximum on the polytope's graph
//! of vertices and edges that is not the global one, so walking uphill from a good start
//! finds it after a few vertices and their neighbours.
//!
//! The answer is parry's, to the bit: the vertex of largest `v·d`, the first in the hull's
//! order among equals. The walk runs over the edges of the hull's triangulation and starts
//! from a table of support vertices over a [`cube_map`] of directions. Rounding can make it
//! stop short on a face that is almost perpendicular to `d`, so from where it stops every
//! vertex of the cap `v·d >= top - slack` is visited (the vertices of a polytope on one side
//! of a plane are connected through its edges, so the cap is reached whole from any of them)
//! and the best of the cap, taken as the scan takes it, is the answer; a cap of more than
//! [`CAP_LIMIT`] vertices (a big flat face toward `d`) is scanned instead.

use nalgebra::{Point3, Vector3};
use parry3d_f64::shape::{ConvexPolyhedron, SupportMap};
use parry3d_f64::utils::point_cloud_support_point_id as scan;

use super::cube_map;

/// Hulls with fewer vertices than this are scanned (the scan is as quick as the walk there,
/// and the bundled hands' hulls, of about 40 vertices, keep parry's own code).
pub const CLIMB_FROM: usize = 128;

/// The most vertices a cap may have before the support is found by the scan.
const CAP_LIMIT: usize = 64;

/// The cap's depth below the walk's top, relative to `|d|` times the hull's radius: far above
/// the rounding of a dot product (1e-16 of it) and of the hull's own convexity, below the
/// differences between most vertices.
const CAP_SLACK: f64 = 1e-7;

/// The vertex graph of a hull: the neighbours of vertex `i` are
/// `neighbours[starts[i]..starts[i + 1]]`.
#[derive(Clone, Debug)]
pub struct VertexGraph {
    starts: Vec<u32>,
    neighbours: Vec<u32>,
    /// The support vertex of the centre direction of each cell of a cube map of directions
    /// ([`cube_map`]): the walk starts from its direction's cell's, an edge or two from the top.
    starts_by_direction: Vec<u32>,
    /// The largest vertex distance from the origin, m.
    radius: f64,
}

impl VertexGraph {
    /// The graph of the edges of a hull's triangulation (`points`, outward `triangles`);
    /// `None` when it has fewer than [`CLIMB_FROM`] vertices or some vertex lies on no
    /// triangle (the walk could never reach it). Not parry's polygonal faces: it merges faces
    /// whose normals differ by up to 1.5e-8, and a vertex raised by that much inside a merged
    /// face is on no face loop's edge (the walk then stopped 1e-10 m short of the top on
    /// the BH282's hulls).
    pub fn of(points: &[Point3<f64>], triangles: &[[u32; 3]]) -> Option<VertexGraph> {
        let n = points.len();
        if n < CLIMB_FROM {
            return None;
        }
        let mut edges: Vec<(u32, u32)> = Vec::with_capacity(3 * triangles.len());
        for t in triangles {
            for k in 0..3 {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                edges.push((a.min(b), a.max(b)));
            }
        }
        edges.sort_unstable();
        edges.dedup();
        let mut degree = vec![0u32; n];
        for &(a, b) in &edges {
            degree[a as usize] += 1;
            degree[b as usize] += 1;
        }
        if degree.contains(&0) {
            return None;
        }
        let mut starts = Vec::with_capacity(n + 1);
        starts.push(0u32);
        for d in &degree {
            starts.push(starts.last().copied().unwrap_or(0) + d);
        }
        let mut fill: Vec<u32> = starts[..n].to_vec();
        let mut neighbours = vec![0u32; edges.len() * 2];
        for &(a, b) in &edges {
            neighbours[fill[a as usize] as usize] = b;
            fill[a as usize] += 1;
            neighbours[fill[b as usize] as usize] = a;
            fill[b as usize] += 1;
        }
        let starts_by_direction = (0..cube_map::CELLS)
            .map(|cell| scan(&cube_map::centre(cell), points) as u32)
            .collect();
        let radius = points.iter().map(|p| p.coords.norm()).fold(0.0, f64::max);
        Some(VertexGraph {
            starts,
            neighbours,
            starts_by_direction,
            radius,
        })
    }

    fn neighbours(&self, v: u32) -> &[u32] {
        &self.neighbours[self.starts[v as usize] as usize..self.starts[v as usize + 1] as usize]
    }
}

/// A hull as GJK's support map.
pub struct Climber<'a> {
    polyhedron: &'a ConvexPolyhedron,
    graph: Option<&'a VertexGraph>,
}

impl<'a> Climber<'a> {
    pub fn new(polyhedron: &'a ConvexPolyhedron, graph: Option<&'a VertexGraph>) -> Climber<'a> {
        Climber { polyhedron, graph }
    }

    /// The index of the support vertex along `dir`, as parry's scan
    /// (`point_cloud_support_point_id`, the first of the largest `p·dir`) finds it.
    fn support_id(&self, dir: &Vector3<f64>) -> usize {
        let points = self.polyhedron.points();
        let Some(graph) = self.graph else {
            return scan(dir, points);
        };
        // A NaN direction: every comparison fails and the scan answers its first vertex.
        if !(dir.x.is_finite() && dir.y.is_finite() && dir.z.is_finite()) {
            return scan(dir, points);
        }
        let dot = |v: u32| points[v as usize].coords.dot(dir);
        let start = graph.starts_by_direction[cube_map::cell_of(dir)];
        // Uphill, steepest first, until no neighbour is higher.
        let (mut top, mut top_dot) = (start, dot(start));
        loop {
            let mut next = None;
            for &w in graph.neighbours(top) {
                let d = dot(w);
                if d > top_dot {
                    top_dot = d;
                    next = Some(w);
                }
            }
            match next {
                Some(w) => top = w,
                None => break,
            }
        }
        // The cap below the top, whole; its best as the scan ranks it.
        let floor = top_dot - CAP_SLACK * dir.norm() * graph.radius;
        let mut cap = [0u32; CAP_LIMIT];
        cap[0] = top;
        let (mut len, mut k) = (1, 0);
        let (mut best, mut best_dot) = (top, top_dot);
        while k < len {
            for &w in graph.neighbours(cap[k]) {
                let d = dot(w);
                if d >= floor && !cap[..len].contains(&w) {
                    if len == CAP_LIMIT {
                        return scan(dir, points);
                    }
                    cap[len] = w;
                    len += 1;
                    if d > best_dot || (d == best_dot && w < best) {
                        (best, best_dot) = (w, d);
                    }
                }
            }
            k += 1;
        }
        best as usize
    }
}

impl SupportMap for Climber<'_> {
    fn local_support_point(&self, dir: &Vector3<f64>) -> Point3<f64> {
        self.polyhedron.points()[self.support_id(dir)]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::robot::ConvexHull;

    /// A deterministic stream in [0, 1).
    fn stream(seed: u64) -> impl FnMut() -> f64 {
        let mut s = seed;
        move || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    /// The hulls of a ball (every vertex on the hull), a ball cut flat at the top (ties on a
    /// face of a few dozen vertices), a cylinder (ties on faces of more than the cap limit) and
    /// a stretched blob.
    fn hulls() -> Vec<ConvexHull> {
        let mut r = stream(7);
        let mut sphere = |n: usize| -> Vec<Point3<f64>> {
            (0..n)
                .map(|_| {
                    let v = Vector3::new(r() - 0.5, r() - 0.5, r() - 0.5);
                    Point3::from(v.normalize() * 0.02)
                })
                .collect()
        };
        let ball = sphere(600);
        let cut: Vec<Point3<f64>> = sphere(900)
            .into_iter()
            .map(|p| Point3::new(p.x, p.y, p.z.min(0.012)))
            .collect();
        let cylinder: Vec<Point3<f64>> = (0..200)
            .map(|i| {
                let t = (i / 2) as f64 * std::f64::consts::TAU / 100.0;
                Point3::new(
                    0.01 * t.cos(),
                    0.01 * t.sin(),
                    if i % 2 == 0 { 0.03 } else { -0.03 },
                )
            })
            .collect();
        let blob: Vec<Point3<f64>> = sphere(900)
            .into_iter()
            .map(|p| {
                let v = p.coords.normalize();
                let bump = 1.0 + 0.3 * (5.0 * v.x).sin() * (3.0 * v.y).cos();
                Point3::new(0.05 * v.x, 0.012 * v.y, 0.02 * v.z) * bump
            })
            .collect();
        [ball, cut, cylinder, blob]
            .iter()
            .map(|p| ConvexHull::from_points(p).expect("a hull"))
            .collect()
    }

    #[test]
    fn the_walk_finds_the_scans_vertex() {
        let mut r = stream(11);
        for (h, hull) in hulls().iter().enumerate() {
            let polyhedron = &hull.polyhedron;
            let graph = VertexGraph::of(&hull.mesh.vertices, &hull.mesh.triangles);
            assert!(
                graph.is_some(),
                "hull {h}: {} vertices",
                polyhedron.points().len()
            );
            // Random directions, the axes and the diagonals (ties on the box's faces), the
            // edges between cube-map cells, no direction and a NaN.
            let mut dirs: Vec<Vector3<f64>> = (0..2000)
                .map(|_| Vector3::new(r() - 0.5, r() - 0.5, r() - 0.5) * (1.0 + 10.0 * r()))
                .collect();
            for i in [-1.0, 0.0, 1.0] {
                for j in [-1.0, 0.0, 1.0] {
                    for k in [-1.0, 0.0, 1.0] {
                        dirs.push(Vector3::new(i, j, k));
                    }
                }
            }
            for i in 0..=cube_map::SIDE {
                let edge = i as f64 / cube_map::SIDE as f64 * 2.0 - 1.0;
                dirs.push(Vector3::new(1.0, edge, 0.3));
                dirs.push(Vector3::new(-0.2, -1.0, edge));
            }
            dirs.push(Vector3::new(f64::NAN, 0.0, 1.0));
            dirs.push(Vector3::new(1e-13, -1e-13, 1.0));
            dirs.push(Vector3::new(0.0, 0.0, -1.0));
            let climber = Climber::new(polyhedron, graph.as_ref());
            for d in &dirs {
                let expected = polyhedron.local_support_point(d);
                assert_eq!(climber.local_support_point(d), expected, "hull {h}, {d:?}");
            }
        }
    }

    /// `ConvexHull::intersects` (GJK through the climbing support) answers as parry's own
    /// `intersection_test` of the two polyhedra, for every pair of the test hulls at random
    /// poses about as far apart as their sizes (about half of them intersecting).
    #[test]
    fn the_climbing_intersection_test_is_parrys() {
        let mut r = stream(13);
        // A translation within 4 cm per axis and a rotation vector within 3 rad per axis.
        let mut pose = || {
            let mut v = |scale: f64| Vector3::new(r() - 0.5, r() - 0.5, r() - 0.5) * scale;
            nalgebra::Isometry3::new(v(0.08), v(6.0))
        };
        let hulls = hulls();
        let mut hits = 0;
        let mut trials = 0;
        for a in &hulls {
            for b in &hulls {
                for _ in 0..300 {
                    let (pa, pb) = (pose(), pose());
                    let expected = parry3d_f64::query::intersection_test(
                        &pa,
                        &a.polyhedron,
                        &pb,
                        &b.polyhedron,
                    )
                    .unwrap();
                    assert_eq!(a.intersects(&pa, b, &pb), expected, "{pa:?} {pb:?}");
                    hits += usize::from(expected);
                    trials += 1;
                }
            }
        }
        assert!(
            (trials / 10..trials * 9 / 10).contains(&hits),
            "{hits} of {trials} intersect: the poses test too little"
        );
    }

    #[test]
    fn small_hulls_are_scanned() {
        let cube: Vec<Point3<f64>> = (0..8)
            .map(|i| Point3::new((i & 1) as f64, (i >> 1 & 1) as f64, (i >> 2) as f64))
            .collect();
        let hull = ConvexHull::from_points(&cube).expect("a hull");
        assert!(VertexGraph::of(&hull.mesh.vertices, &hull.mesh.triangles).is_none());
    }
}
