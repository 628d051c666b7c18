//! Self-collision by separating planes (Sec. IV-A, `L_r`; Algorithm 2, line 15): one plane per
//! pair of non-adjacent links, a barrier on the signed distances of the hull vertices to it,
//! and a plane update in alternation with the steps in `theta`.

use nalgebra::{Isometry3, Matrix3, Point3, Unit, UnitQuaternion, Vector3};
use parry3d_f64::query::{closest_points, ClosestPoints};

use super::{barrier, Accumulator, BarrierValue};
use crate::model::kinematics::LinkJacobian;
use crate::model::robot::Robot;

/// A separating plane `P(y) = <normal, y> + offset` (world frame) between the hull vertices of
/// link `p` (`P > 0`) and those of link `q` (`P < 0`).
#[derive(Clone, Debug, PartialEq)]
pub struct LinkPair {
    pub p: usize,
    pub q: usize,
    pub normal: Unit<Vector3<f64>>,
    /// m.
    pub offset: f64,
}

/// `L_r = weight * sum_pairs [sum_{i in V(p)} b(<n, y_i> + n0) + sum_{j in V(q)} b(-<n, y_j> - n0)]`
/// with the clamped log barrier [`super::barrier`] of support `d0` (pairs farther than `d0` from
/// their plane cost nothing). [`evaluate`](Self::evaluate) holds the planes fixed;
/// [`update_planes`](Self::update_planes) re-fits them to the current poses.
#[derive(Clone, Debug)]
pub struct SelfCollision {
    pub pairs: Vec<LinkPair>,
    /// Support (m).
    pub d0: f64,
    /// Scale (dimensionless).
    pub weight: f64,
}

/// Hull vertices of link `l` in the world frame.
fn world_vertices(robot: &Robot, poses: &[Isometry3<f64>], l: usize) -> Vec<Point3<f64>> {
    robot.links[l]
        .hull
        .as_ref()
        .map(|h| h.mesh.vertices.iter().map(|v| poses[l] * v).collect())
        .unwrap_or_default()
}

/// The plane-only barrier (unweighted) of one pair; `+inf` if a vertex is on the wrong side.
fn plane_value(n: &Vector3<f64>, n0: f64, yp: &[Point3<f64>], yq: &[Point3<f64>], d0: f64) -> f64 {
    let mut f = 0.0;
    for y in yp {
        f += barrier(n.dot(&y.coords) + n0, d0).0;
    }
    for y in yq {
        f += barrier(-(n.dot(&y.coords) + n0), d0).0;
    }
    f
}

/// Why no separating plane could be placed between two links (named by their link names).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum PlaneError {
    #[error("links `{0}` and `{1}` touch (not adjacent, so they must stay apart)")]
    Touching(String, String),
    #[error("links `{0}` and `{1}` intersect (not adjacent, so they must stay apart)")]
    Intersecting(String, String),
    #[error("links `{0}` and `{1}` are too close to separate by a plane")]
    TooClose(String, String),
    #[error("links `{0}` and `{1}`: no closest points found ({2})")]
    Query(String, String, String),
}

/// The maximum-margin plane between the hulls of `p` and `q` (both must have one): the
/// perpendicular bisector of their closest points, oriented towards `p`.
fn max_margin_plane(
    robot: &Robot,
    poses: &[Isometry3<f64>],
    p: usize,
    q: usize,
) -> Result<(Unit<Vector3<f64>>, f64), PlaneError> {
    let names = || (robot.links[p].name.clone(), robot.links[q].name.clone());
    let (Some(hp), Some(hq)) = (&robot.links[p].hull, &robot.links[q].hull) else {
        let (a, b) = names();
        return Err(PlaneError::Query(a, b, "a link has no hull".into()));
    };
    let result = closest_points(&poses[p], &hp.polyhedron, &poses[q], &hq.polyhedron, 1e6)
        .map_err(|e| {
            let (a, b) = names();
            PlaneError::Query(a, b, format!("{e:?}"))
        })?;
    match result {
        ClosestPoints::WithinMargin(a, b) => {
            let normal = Unit::try_new(a - b, 1e-12).ok_or_else(|| {
                let (a, b) = names();
                PlaneError::Touching(a, b)
            })?;
            let mid = nalgebra::center(&a, &b);
            Ok((normal, -normal.dot(&mid.coords)))
        }
        ClosestPoints::Intersecting => {
            let (a, b) = names();
            Err(PlaneError::Intersecting(a, b))
        }
        ClosestPoints::Disjoint => {
            let (a, b) = names();
            Err(PlaneError::Query(
                a,
                b,
                "disjoint beyond the search margin".into(),
            ))
        }
    }
}

impl SelfCollision {
    /// One plane per pair that can meet ([`crate::model::robot::pairs::meeting_pairs`]), initialised
    /// to the maximum-margin plane at the link poses `poses`. `Err` names the first two links
    /// that touch or intersect.
    pub fn new(
        robot: &Robot,
        poses: &[Isometry3<f64>],
        d0: f64,
        weight: f64,
    ) -> Result<SelfCollision, PlaneError> {
        let meeting = crate::model::robot::pairs::meeting_pairs(robot, SelfCollision::reach(d0));
        SelfCollision::between(robot, &meeting, poses, d0, weight)
    }

    /// How near (m) two links must be able to come for their pair to get a plane: a pair that
    /// stays `2 d0` apart never feels the barrier.
    pub fn reach(d0: f64) -> f64 {
        (2.0 * d0).max(crate::model::robot::pairs::MEETING_MARGIN)
    }

    /// As [`new`](Self::new), with the pairs that can meet within [`reach`](Self::reach)`(d0)`
    /// given (`meeting_pairs(robot, SelfCollision::reach(d0))`, computed once per scene).
    pub fn between(
        robot: &Robot,
        meeting: &[(usize, usize)],
        poses: &[Isometry3<f64>],
        d0: f64,
        weight: f64,
    ) -> Result<SelfCollision, PlaneError> {
        assert!(
            d0 > 0.0,
            "the barrier support d0 must be positive, got {d0}"
        );
        let mut pairs = Vec::new();
        for &(p, q) in meeting {
            let (normal, offset) = max_margin_plane(robot, poses, p, q)?;
            let (yp, yq) = (
                world_vertices(robot, poses, p),
                world_vertices(robot, poses, q),
            );
            if !plane_value(&normal, offset, &yp, &yq, d0).is_finite() {
                return Err(PlaneError::TooClose(
                    robot.links[p].name.clone(),
                    robot.links[q].name.clone(),
                ));
            }
            pairs.push(LinkPair {
                p,
                q,
                normal,
                offset,
            });
        }
        Ok(SelfCollision { pairs, d0, weight })
    }

    /// `L_r` at the link poses with the planes held fixed.
    pub fn evaluate(
        &self,
        robot: &Robot,
        poses: &[Isometry3<f64>],
        jacobians: &[LinkJacobian],
    ) -> BarrierValue {
        assert_eq!(poses.len(), robot.links.len(), "one pose per link");
        assert_eq!(jacobians.len(), robot.links.len(), "one Jacobian per link");
        let dimension = jacobians.first().map_or(0, |j| j.linear.ncols());
        let mut acc = Accumulator::new(robot.links.len(), self.weight);
        for pair in &self.pairs {
            let n = pair.normal.into_inner();
            for (link, sign) in [(pair.p, 1.0), (pair.q, -1.0)] {
                for y in world_vertices(robot, poses, link) {
                    // s = sign (<n, y> + n0); ds/dtheta_k = sign n . (v_k + w_k x y).
                    let s = sign * (n.dot(&y.coords) + pair.offset);
                    acc.add(link, s, self.d0, n * sign, y.coords.cross(&n) * sign);
                }
            }
        }
        acc.finish(jacobians, dimension)
    }

    /// Re-fits every pair's plane to the link poses `poses` (Algorithm 2, line 15): damped
    /// Newton iterations on the pair's plane-only barrier warm-started from the current plane
    /// (`n <- exp([T a]x) n` with `T` a tangent basis at `n`, plus the offset), with a
    /// backtracking line search that keeps every term finite; then the maximum-margin plane
    /// replaces the result if its barrier is lower. No pair's barrier increases, and a plane
    /// that separated still separates.
    pub fn update_planes(&mut self, robot: &Robot, poses: &[Isometry3<f64>]) {
        let d0 = self.d0;
        for pair in &mut self.pairs {
            let yp = world_vertices(robot, poses, pair.p);
            let yq = world_vertices(robot, poses, pair.q);
            let mut n = pair.normal;
            let mut n0 = pair.offset;
            let mut f = plane_value(&n, n0, &yp, &yq, d0);
            if f.is_finite() && f > 0.0 {
                (n, n0, f) = newton(n, n0, f, &yp, &yq, d0);
            }
            if f > 0.0 || !f.is_finite() {
                if let Ok((m, m0)) = max_margin_plane(robot, poses, pair.p, pair.q) {
                    let fm = plane_value(&m, m0, &yp, &yq, d0);
                    if fm < f {
                        (n, n0) = (m, m0);
                    }
                }
            }
            pair.normal = n;
            pair.offset = n0;
        }
    }
}

/// Damped Newton on the plane-only barrier of one pair, starting from a finite value `f`.
fn newton(
    mut n: Unit<Vector3<f64>>,
    mut n0: f64,
    mut f: f64,
    yp: &[Point3<f64>],
    yq: &[Point3<f64>],
    d0: f64,
) -> (Unit<Vector3<f64>>, f64, f64) {
    // Rotate about the centroid of all vertices so the angle and the offset decouple.
    let count = (yp.len() + yq.len()).max(1) as f64;
    let c = yp
        .iter()
        .chain(yq)
        .fold(Vector3::zeros(), |s, y| s + y.coords)
        / count;
    for _ in 0..20 {
        if f == 0.0 {
            break;
        }
        let (t1, t2) = tangent_basis(&n);
        let m = n.dot(&c) + n0;
        let Some((step, slope)) = newton_step(&n, m, &c, (&t1, &t2), (yp, yq), d0) else {
            break;
        };
        let mut t = 1.0;
        let mut accepted = false;
        for _ in 0..40 {
            let spin = UnitQuaternion::from_scaled_axis((t1 * step.x + t2 * step.y) * t);
            let n_new = spin * n;
            let n0_new = m + t * step.z - n_new.dot(&c);
            let f_new = plane_value(&n_new, n0_new, yp, yq, d0);
            if f_new.is_finite() && f_new <= f + 1e-4 * t * slope {
                let done = f - f_new <= 1e-12 * f;
                (n, n0, f) = (n_new, n0_new, f_new);
                accepted = !done;
                break;
            }
            t *= 0.5;
        }
        if !accepted {
            break;
        }
    }
    (n, n0, f)
}

/// Two unit vectors that complete `n` to a right-handed orthonormal basis.
fn tangent_basis(n: &Unit<Vector3<f64>>) -> (Vector3<f64>, Vector3<f64>) {
    let t1 = n
        .cross(&Vector3::x())
        .try_normalize(1e-6)
        .unwrap_or_else(|| {
            n.cross(&Vector3::y())
                .try_normalize(1e-6)
                .expect("a unit vector is parallel to at most one axis")
        });
    (t1, n.cross(&t1))
}

/// The damped Newton step in the parameters `z = (a1, a2, m)` of the plane
/// `s = sign (<n(a), y - c> + m)` (`n(a) = exp([a1 t1 + a2 t2]x) n`), scaled so the rotation
/// stays small and the offset within the barrier's reach, with the slope of the barrier along
/// it; `None` when there is no descent step.
fn newton_step(
    n: &Unit<Vector3<f64>>,
    m: f64,
    c: &Vector3<f64>,
    (t1, t2): (&Vector3<f64>, &Vector3<f64>),
    (yp, yq): (&[Point3<f64>], &[Point3<f64>]),
    d0: f64,
) -> Option<(Vector3<f64>, f64)> {
    let mut grad = Vector3::zeros();
    let mut gauss = Matrix3::zeros();
    let mut curv = 0.0;
    for (ys, sign) in [(yp, 1.0), (yq, -1.0)] {
        for y in ys {
            let r = y.coords - c;
            let s = sign * (n.dot(&r) + m);
            let (_, db, ddb) = barrier(s, d0);
            if db == 0.0 && ddb == 0.0 {
                continue;
            }
            let nr = n.cross(&r);
            let g = Vector3::new(t1.dot(&nr), t2.dot(&nr), 1.0) * sign;
            grad += g * db;
            gauss += g * g.transpose() * ddb;
            // d2s/da2 = -sign <n, r> I (second-order term of the rotation).
            curv += db * (-sign * n.dot(&r));
        }
    }
    let mut hess = gauss;
    hess[(0, 0)] += curv;
    hess[(1, 1)] += curv;
    let damping = 1e-9 * gauss.trace().max(1e-300);
    let mut step = (hess + Matrix3::identity() * damping)
        .cholesky()
        .or_else(|| (gauss + Matrix3::identity() * damping).cholesky())
        .map(|ch| -ch.solve(&grad))?;
    if !step.iter().all(|x| x.is_finite()) {
        return None;
    }
    let angle = step.xy().norm();
    let scale = (0.3 / angle.max(1e-300))
        .min(d0 / step.z.abs().max(1e-300))
        .min(1.0);
    step *= scale;
    let slope = grad.dot(&step);
    (slope < 0.0).then_some((step, slope))
}
