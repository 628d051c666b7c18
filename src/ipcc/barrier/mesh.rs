//! The hull vertices against the exact object mesh: the counterpart of the object barrier.
//!
//! Object samples against link hulls (Eq. 7) cannot see a hull corner that pokes into the mesh
//! between two samples; this term keeps every hull vertex outside the mesh, so the exact
//! collision check of the line search rarely has to reject a step.

use nalgebra::Isometry3;

use super::{Accumulator, BarrierValue};
use crate::model::collision::ObjectShape;
use crate::model::kinematics::LinkJacobian;
use crate::model::robot::Robot;

/// `sum_l sum_{v in hull(l)} b(d(v))`, `d(v)` the distance from the world vertex `v` to the
/// object surface (infeasible when `v` is inside). With the outward direction
/// `n = (v - p) / d` from the closest surface point `p`, `dd/dtheta_k = n . (v_k + w_k x v)`.
///
/// Only the links with `near[l]` are visited (the projections are the cost): a link whose hull
/// is outside the object and at least `d0` from its surface ([`ObjectShape::clearance`]) has
/// no vertex inside or within `d0`, so it adds nothing. The visited hulls must be free of the
/// object (the planner's exact check comes first): then no vertex lies deeper inside than the
/// surface's reach, each vertex is projected only within `d0`
/// ([`ObjectShape::project_within`]), and one farther adds nothing.
pub fn hull_vertex_barrier(
    object: &ObjectShape,
    robot: &Robot,
    poses: &[Isometry3<f64>],
    jacobians: &[LinkJacobian],
    near: &[bool],
    d0: f64,
    weight: f64,
) -> BarrierValue {
    let dimension = jacobians.first().map_or(0, |j| j.linear.ncols());
    let mut acc = Accumulator::new(robot.links.len(), weight);
    for (l, (link, pose)) in robot.links.iter().zip(poses).enumerate() {
        let Some(hull) = link.hull.as_ref().filter(|_| near[l]) else {
            continue;
        };
        for v in &hull.mesh.vertices {
            let v = pose * v;
            let Some(proj) = object.project_within(&v, d0) else {
                continue;
            };
            if proj.is_inside {
                acc.add_infeasible();
                continue;
            }
            let offset = v - proj.point;
            let d = offset.norm();
            if d >= d0 {
                continue;
            }
            let n = offset / d;
            acc.add(l, d, d0, n, v.coords.cross(&n));
        }
    }
    acc.finish(jacobians, dimension)
}
