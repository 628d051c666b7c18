//! The collision and contact figures of a grasp: distances, penetration, self-collision and the
//! links in contact, measured against the exact object mesh and link hulls.

use nalgebra::{Isometry3, Point3};
use parry3d_f64::query::PointQuery;

use crate::model::collision::ObjectShape;
use crate::model::kinematics::{link_poses, Configuration};
use crate::model::robot::pairs::collision_pairs;
use crate::model::robot::Robot;

/// The collision and contact figures of a configuration.
#[derive(Clone, Debug, PartialEq)]
pub struct GraspMetrics {
    /// Smallest distance from an object sample to a link hull, m.
    pub min_sample_distance: f64,
    /// Largest penetration of a link hull into the object mesh, m (0 when free).
    pub max_penetration: f64,
    /// Whether two non-adjacent link hulls intersect.
    pub self_collision: bool,
    /// Links whose hull is within the tolerance of the object mesh, in link order.
    pub contact_links: Vec<String>,
    /// Smallest distance between the object mesh and a link hull, m.
    pub min_gap: f64,
}

impl GraspMetrics {
    /// Measures `robot` at `cfg` against the exact `object` and its `samples` (planning frame,
    /// m); links within `tolerance` (m) of the mesh count as in contact.
    pub fn measure(
        robot: &Robot,
        object: &ObjectShape,
        samples: &[Point3<f64>],
        cfg: &Configuration,
        tolerance: f64,
    ) -> GraspMetrics {
        let poses = link_poses(robot, cfg);
        let clearance = object.hand_clearance(robot, &poses);
        let mut max_penetration: f64 = 0.0;
        let mut min_gap = f64::INFINITY;
        let mut contact_links = Vec::new();
        for (link, c) in robot.links.iter().zip(&clearance) {
            let Some(c) = c else { continue };
            max_penetration = max_penetration.max(c.penetration);
            min_gap = min_gap.min(c.distance);
            if c.intersects || c.distance <= tolerance {
                contact_links.push(link.name.clone());
            }
        }
        let mut min_sample_distance = f64::INFINITY;
        for (link, pose) in robot.links.iter().zip(&poses) {
            let Some(hull) = &link.hull else { continue };
            let inverse = pose.inverse();
            for x in samples {
                let d = hull
                    .polyhedron
                    .distance_to_local_point(&(inverse * x), true);
                min_sample_distance = min_sample_distance.min(d);
            }
        }
        GraspMetrics {
            min_sample_distance,
            max_penetration,
            self_collision: self_collision(robot, &poses),
            contact_links,
            min_gap,
        }
    }
}

fn self_collision(robot: &Robot, poses: &[Isometry3<f64>]) -> bool {
    collision_pairs(robot).into_iter().any(|(p, q)| {
        match (&robot.links[p].hull, &robot.links[q].hull) {
            (Some(a), Some(b)) => a.intersects(&poses[p], b, &poses[q]),
            _ => false,
        }
    })
}
