//! Forward kinematics of a [`Robot`] and the exact derivative of every link pose with respect
//! to every free variable.
//!
//! The free variables are `theta = (t, omega, q)`: the base translation `t` (m, 3), a rotation
//! increment `omega` (rad, 3) applied in the world frame on top of the current base rotation,
//! `R = exp([omega]x) R0`, and the independent joint values `q` (mimic joints resolved). The
//! rotation is parametrised locally so no singularity appears (DESIGN.md, "The SQP"): the
//! derivatives are taken at `omega = 0`, and a step is applied with [`Configuration::step`].

use nalgebra::{Isometry3, Matrix3xX, Point3, Translation3, UnitQuaternion, Vector3};

use crate::model::robot::{Drive, JointKind, Robot};

/// Number of base variables in front of the joint variables: translation (3), rotation (3).
pub const BASE_DOFS: usize = 6;

/// A hand configuration: the root link's pose in the world (object) frame and the independent
/// joint values (rad or m).
#[derive(Clone, Debug, PartialEq)]
pub struct Configuration {
    pub base: Isometry3<f64>,
    pub q: Vec<f64>,
}

impl Configuration {
    /// Number of free variables `6 + q.len()`.
    pub fn dimension(&self) -> usize {
        BASE_DOFS + self.q.len()
    }

    /// The configuration moved by `delta` in the free variables: `t += delta[0..3]`,
    /// `R = exp([delta[3..6]]x) R`, `q += delta[6..]`.
    pub fn step(&self, delta: &[f64]) -> Configuration {
        assert_eq!(delta.len(), self.dimension(), "step of the wrong dimension");
        let t = self.base.translation.vector + Vector3::new(delta[0], delta[1], delta[2]);
        let spin = UnitQuaternion::from_scaled_axis(Vector3::new(delta[3], delta[4], delta[5]));
        Configuration {
            base: Isometry3::from_parts(Translation3::from(t), spin * self.base.rotation),
            q: self
                .q
                .iter()
                .zip(&delta[BASE_DOFS..])
                .map(|(a, b)| a + b)
                .collect(),
        }
    }
}

/// The derivative of one link's pose: column `k` is the spatial velocity `(v_k, w_k)` (world
/// frame, at the world origin) produced by a unit rate of free variable `k`. A point `p`
/// rigidly attached to the link moves as `dp/dtheta_k = v_k + w_k x p`; the pose `(R, t)` as
/// `dR/dtheta_k = [w_k]x R`, `dt/dtheta_k = v_k + w_k x t`.
#[derive(Clone, Debug, PartialEq)]
pub struct LinkJacobian {
    /// Linear parts `v_k`, one column per free variable, m per unit of the variable.
    pub linear: Matrix3xX<f64>,
    /// Angular parts `w_k`, rad per unit of the variable.
    pub angular: Matrix3xX<f64>,
}

impl LinkJacobian {
    /// `dp/dtheta` (3 x n) of a point `p` (world frame) fixed to the link.
    pub fn point_jacobian(&self, p: &Point3<f64>) -> Matrix3xX<f64> {
        let mut j = self.linear.clone();
        for (mut col, w) in j.column_iter_mut().zip(self.angular.column_iter()) {
            col += w.cross(&p.coords);
        }
        j
    }
}

/// World pose of every link (indexed like [`Robot::links`]).
pub fn link_poses(robot: &Robot, cfg: &Configuration) -> Vec<Isometry3<f64>> {
    check_dimension(robot, cfg);
    let mut poses = Vec::with_capacity(robot.links.len());
    for link in &robot.links {
        let pose = match link.parent_joint {
            None => cfg.base,
            Some(j) => {
                let joint = &robot.joints[j];
                poses[joint.parent] * joint.transform(joint.value(&cfg.q))
            }
        };
        poses.push(pose);
    }
    poses
}

/// World poses and pose derivatives ([`LinkJacobian`]) of every link.
///
/// Link `l`'s column for a joint variable sums the contributions of the joints on the path from
/// the root to `l` that the variable drives with multiplier `m`: a revolute joint with world
/// axis `a` through the point `o` moves a point `p` as `m a x (p - o)`, so `w = m a` and
/// `v = m (o x a)`; a prismatic joint gives `v = m a`.
/// The base columns are `v = e_i` (translation) and `w = e_i`, `v = t x e_i` (rotation about
/// the base origin `t`).
pub fn link_jacobians(
    robot: &Robot,
    cfg: &Configuration,
) -> (Vec<Isometry3<f64>>, Vec<LinkJacobian>) {
    let poses = link_poses(robot, cfg);
    let n = cfg.dimension();
    let mut root = LinkJacobian {
        linear: Matrix3xX::zeros(n),
        angular: Matrix3xX::zeros(n),
    };
    let t = cfg.base.translation.vector;
    for i in 0..3 {
        let e = Vector3::ith(i, 1.0);
        root.linear.set_column(i, &e);
        root.angular.set_column(3 + i, &e);
        root.linear.set_column(3 + i, &t.cross(&e));
    }

    let mut jacobians: Vec<LinkJacobian> = Vec::with_capacity(robot.links.len());
    for link in &robot.links {
        let Some(j) = link.parent_joint else {
            jacobians.push(root.clone());
            continue;
        };
        let joint = &robot.joints[j];
        let mut jac = jacobians[joint.parent].clone();
        if let Drive::Dof {
            dof, multiplier, ..
        } = joint.drive
        {
            // The joint frame is the parent pose times the joint origin; its axis in the world:
            let frame = poses[joint.parent] * joint.origin;
            let axis = frame.rotation * joint.axis.into_inner() * multiplier;
            let col = BASE_DOFS + dof;
            match joint.kind {
                JointKind::Revolute => {
                    let o = frame.translation.vector;
                    let v = jac.linear.column(col) + o.cross(&axis);
                    let w = jac.angular.column(col) + axis;
                    jac.linear.set_column(col, &v);
                    jac.angular.set_column(col, &w);
                }
                JointKind::Prismatic => {
                    let v = jac.linear.column(col) + axis;
                    jac.linear.set_column(col, &v);
                }
                JointKind::Fixed => {}
            }
        }
        jacobians.push(jac);
    }
    (poses, jacobians)
}

fn check_dimension(robot: &Robot, cfg: &Configuration) {
    assert_eq!(
        cfg.q.len(),
        robot.dofs.len(),
        "configuration has {} joint values, the robot {} DOFs",
        cfg.q.len(),
        robot.dofs.len()
    );
}
