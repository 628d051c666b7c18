//! Collision-free by construction (Sec. IV-A, Eq. 7): barrier terms that are finite exactly
//! when the hand does not touch the object ([`ObjectBarrier`]) and no two non-adjacent links
//! touch each other ([`SelfCollision`]). A line search that rejects every step making a barrier
//! infinite keeps every accepted iterate collision-free.
//!
//! Both use the same clamped log barrier with local support, [`barrier`]:
//! `b(d) = -(1 - d/d0)^3 ln(d/d0)` for `0 < d < d0`, `0` for `d >= d0`, `+inf` for `d <= 0`.
//! Smoothness: with `s = d/d0`, `ln s = (s - 1) + O((s - 1)^2)`, so `b = (1 - s)^4 + O((1 - s)^5)`
//! vanishes to fourth order at `s = 1`: `b, b', b'', b'''` are all 0 at `d0` and the extension by
//! zero is C3 (in particular C2). It is positive, decreasing and convex on `(0, d0)` (see
//! [`barrier`]) and tends to `+inf` as `d -> 0+`.

mod mesh;
mod object;
mod planes;

use nalgebra::{DMatrix, Matrix6, Point3, Vector3, Vector6};

pub use mesh::hull_vertex_barrier;
pub use object::{NeighbourLists, ObjectBarrier, NEIGHBOUR_SKIN};
pub use planes::{LinkPair, PlaneError, SelfCollision};

use crate::model::kinematics::LinkJacobian;
use crate::model::robot::ConvexHull;

/// The clamped log barrier with local support `d0` (m) and its first two derivatives with
/// respect to `d` (m): `(b, db/dd, d2b/dd2)`.
///
/// `b(d) = -(1 - s)^3 ln s` with `s = d / d0` for `0 < d < d0`, `(0, 0, 0)` for `d >= d0` and
/// `(+inf, -inf, +inf)` for `d <= 0` (or NaN). With `u = 1 - s` in `(0, 1)`:
/// `db/ds = 3 u^2 ln s - u^3 / s < 0` and `d2b/ds2 = -6 u ln s + 6 u^2 / s + u^3 / s^2 > 0`
/// (every term positive), so `b` is positive, decreasing and convex below `d0`; `b` and both
/// derivatives tend to 0 as `d -> d0-` (fourth-order zero, see the module docs).
pub fn barrier(d: f64, d0: f64) -> (f64, f64, f64) {
    if d.is_nan() || d <= 0.0 {
        return (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY);
    }
    if d >= d0 {
        return (0.0, 0.0, 0.0);
    }
    let s = d / d0;
    let u = 1.0 - s;
    let ln = s.ln();
    let u2 = u * u;
    let b = -u2 * u * ln;
    let db = 3.0 * u2 * ln - u2 * u / s;
    let ddb = -6.0 * u * ln + 6.0 * u2 / s + u2 * u / (s * s);
    (b, db / d0, ddb / (d0 * d0))
}

/// The value of a barrier term and its derivatives with respect to the free variables `theta`
/// (see [`crate::model::kinematics`]).
#[derive(Clone, Debug, PartialEq)]
pub struct BarrierValue {
    /// The weighted barrier sum; `+inf` when [`infeasible`](Self::infeasible).
    pub value: f64,
    /// `d value / d theta`, length `cfg.dimension()`. Only the finite terms are summed when
    /// infeasible (then it is not meaningful).
    pub gradient: Vec<f64>,
    /// Gauss-Newton Hessian `weight * sum b''(d) grad d grad d^T` (positive semidefinite; the
    /// curvature of the distances themselves is dropped), `dimension x dimension`.
    pub hessian: DMatrix<f64>,
    /// The smallest distance (m) below `d0` among the barrier's terms, `+inf` when no term is
    /// within `d0` (then every distance is at least `d0`); `0` when infeasible.
    pub min_distance: f64,
    /// Some term has distance `<= 0`: contact or penetration.
    pub infeasible: bool,
}

impl BarrierValue {
    /// The sum of two barrier terms of the same configuration.
    pub fn plus(&self, other: &BarrierValue) -> BarrierValue {
        BarrierValue {
            value: self.value + other.value,
            gradient: self
                .gradient
                .iter()
                .zip(&other.gradient)
                .map(|(a, b)| a + b)
                .collect(),
            hessian: &self.hessian + &other.hessian,
            min_distance: self.min_distance.min(other.min_distance),
            infeasible: self.infeasible || other.infeasible,
        }
    }
}

/// Sums of per-link wrenches `(f, tau)` such that a term's derivative is
/// `f . v_k + tau . w_k`, chained to `theta` through the link Jacobians at the end.
pub(crate) struct Accumulator {
    weight: f64,
    value: f64,
    min_distance: f64,
    infeasible: bool,
    /// Per link: the summed `b'(d) * (f, tau)` and `b''(d) * (f, tau)(f, tau)^T`.
    first: Vec<Vector6<f64>>,
    second: Vec<Matrix6<f64>>,
}

impl Accumulator {
    pub(crate) fn new(links: usize, weight: f64) -> Self {
        Accumulator {
            weight,
            value: 0.0,
            min_distance: f64::INFINITY,
            infeasible: false,
            first: vec![Vector6::zeros(); links],
            second: vec![Matrix6::zeros(); links],
        }
    }

    /// Adds the term `b(d)` whose distance moves as `dd/dtheta_k = f . v_k + tau . w_k`
    /// of link `link` (`f`, `tau` in the world frame).
    pub(crate) fn add(&mut self, link: usize, d: f64, d0: f64, f: Vector3<f64>, tau: Vector3<f64>) {
        if d <= 0.0 || d.is_nan() {
            self.infeasible = true;
            self.min_distance = 0.0;
            return;
        }
        if d >= d0 {
            return;
        }
        self.min_distance = self.min_distance.min(d);
        let (b, db, ddb) = barrier(d, d0);
        self.value += b;
        let g = Vector6::new(f.x, f.y, f.z, tau.x, tau.y, tau.z);
        self.first[link] += g * db;
        self.second[link] += g * g.transpose() * ddb;
    }

    /// Marks a term with distance `<= 0`.
    pub(crate) fn add_infeasible(&mut self) {
        self.infeasible = true;
        self.min_distance = 0.0;
    }

    pub(crate) fn finish(self, jacobians: &[LinkJacobian], dimension: usize) -> BarrierValue {
        let mut gradient = vec![0.0; dimension];
        let mut hessian = DMatrix::zeros(dimension, dimension);
        for ((jac, first), second) in jacobians.iter().zip(&self.first).zip(&self.second) {
            if first.iter().all(|&x| x == 0.0) && second.iter().all(|&x| x == 0.0) {
                continue;
            }
            // The 6 x n spatial Jacobian [linear; angular] of the link.
            let mut j6 = DMatrix::zeros(6, dimension);
            j6.view_mut((0, 0), (3, dimension)).copy_from(&jac.linear);
            j6.view_mut((3, 0), (3, dimension)).copy_from(&jac.angular);
            let g = j6.transpose() * first;
            for (out, x) in gradient.iter_mut().zip(g.iter()) {
                *out += self.weight * x;
            }
            hessian += (j6.transpose() * second * &j6) * self.weight;
        }
        BarrierValue {
            value: if self.infeasible {
                f64::INFINITY
            } else {
                self.weight * self.value
            },
            gradient,
            hessian,
            min_distance: self.min_distance,
            infeasible: self.infeasible,
        }
    }
}

/// A link hull prepared for exact distance queries, in the link frame.
#[derive(Clone, Debug)]
pub(crate) struct HullFaces {
    /// Per triangle: its corners, unit outward normal and plane offset (`n . x = offset` on it).
    pub(crate) faces: Vec<([Point3<f64>; 3], Vector3<f64>, f64)>,
    /// The distinct face planes (coplanar triangles merged): unit normal and offset.
    pub(crate) planes: Vec<(Vector3<f64>, f64)>,
    /// Bounding sphere: centre and radius.
    pub(crate) centre: Point3<f64>,
    pub(crate) radius: f64,
    pub(crate) lo: Point3<f64>,
    pub(crate) hi: Point3<f64>,
    /// The hull's vertices (for how far it moves between poses).
    pub(crate) vertices: Vec<Point3<f64>>,
}

impl HullFaces {
    pub(crate) fn new(hull: &ConvexHull) -> Self {
        let v = &hull.mesh.vertices;
        let faces: Vec<([Point3<f64>; 3], Vector3<f64>, f64)> = hull
            .mesh
            .triangles
            .iter()
            .filter_map(|t| {
                let [a, b, c] = t.map(|i| v[i as usize]);
                let n = (b - a).cross(&(c - a));
                let len = n.norm();
                (len > 0.0).then(|| {
                    let n = n / len;
                    ([a, b, c], n, n.dot(&a.coords))
                })
            })
            .collect();
        let planes = hull.planes.clone();
        let (lo, hi) = hull.mesh.aabb();
        let centre = nalgebra::center(&lo, &hi);
        let radius = v.iter().map(|p| (p - centre).norm()).fold(0.0, f64::max);
        HullFaces {
            faces,
            planes,
            centre,
            radius,
            lo,
            hi,
            vertices: v.clone(),
        }
    }

    /// The exact distance from `x` (link frame) to the solid hull and the closest point on it;
    /// `None` when `x` is inside or on the boundary. Distances known to be `>= cutoff` may be
    /// returned as `Some((f64::INFINITY, x))` without the projection.
    pub(crate) fn distance(&self, x: &Point3<f64>, cutoff: f64) -> Option<(f64, Point3<f64>)> {
        use parry3d_f64::query::PointQuery;
        // The distance is at least the largest signed distance to a face plane.
        let mut max_plane = f64::NEG_INFINITY;
        for (n, off) in &self.planes {
            let s = n.dot(&x.coords) - off;
            if s >= cutoff {
                return Some((f64::INFINITY, *x));
            }
            max_plane = max_plane.max(s);
        }
        if max_plane <= 0.0 {
            return None;
        }
        // The closest boundary point lies on a face whose plane has x on its outer side.
        let mut best = (f64::INFINITY, *x);
        for (corners, n, off) in &self.faces {
            if n.dot(&x.coords) - off <= 0.0 {
                continue;
            }
            let tri = parry3d_f64::shape::Triangle::new(corners[0], corners[1], corners[2]);
            let p = tri.project_local_point(x, false).point;
            let d2 = (x - p).norm_squared();
            if d2 < best.0 {
                best = (d2, p);
            }
        }
        let d = best.0.sqrt();
        if d <= 0.0 {
            return None;
        }
        Some((d, best.1))
    }
}
