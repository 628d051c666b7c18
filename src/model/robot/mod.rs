//! A hand as the planner sees it: a kinematic tree of links, each one convex hull, driven by
//! the independent joint variables (mimic joints resolved) and a 6-DOF floating base.
//!
//! Built from a URDF ([`Robot::load`]); the world poses of the links and their derivatives live
//! in [`crate::model::kinematics`]. Which link pairs may touch is the robot's allowed-collision
//! matrix ([`allowed`]).

pub mod allowed;
mod climb;
mod cube_map;
mod fingers;
mod hull;
pub mod pairs;
pub mod posture;
mod shape;
mod urdf;

use std::path::PathBuf;

use nalgebra::{Isometry3, Unit, Vector3};
use rayon::prelude::*;

pub use allowed::{AllowReason, AllowedPair};
pub use fingers::Fingers;
pub(crate) use hull::max_displacement;
pub use hull::{ConvexHull, HullError, PLANE_ROUNDING};
pub use shape::{Geometry, Shape};

use crate::model::mesh::{MeshError, SurfaceSamples};
use crate::util::rng::derive_seed;

/// A robot hand loaded from a URDF.
#[derive(Clone, Debug)]
pub struct Robot {
    pub name: String,
    /// The URDF file, absolute.
    pub urdf: PathBuf,
    /// Links in topological order: `links[0]` is the root, every parent precedes its children.
    pub links: Vec<Link>,
    /// Joints in the order of their child links (`joints[i].child > joints[i].parent`).
    pub joints: Vec<Joint>,
    /// The independent joint variables (free joints that no mimic joint hides).
    pub dofs: Vec<Dof>,
    /// Things a user should know that did not stop the load (e.g. a joint without range).
    pub warnings: Vec<String>,
    /// The non-adjacent link pairs allowed to touch, in pair order ([`allowed`]).
    pub allowed: Vec<AllowedPair>,
}

#[derive(Clone, Debug)]
pub struct Link {
    pub name: String,
    /// Index into [`Robot::joints`] of the joint whose child this link is (`None` for the root).
    pub parent_joint: Option<usize>,
    /// The geometry the hull was built from: the URDF's collision elements, or its visual
    /// elements when the link has no collision element.
    pub collision: Vec<Geometry>,
    /// The URDF's visual elements (for display).
    pub visual: Vec<Geometry>,
    /// The convex hull of all of `collision`, in the link frame; `None` for a link without geometry.
    pub hull: Option<ConvexHull>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointKind {
    Fixed,
    /// Rotation by the joint value (rad) about the axis.
    Revolute,
    /// Translation by the joint value (m) along the axis.
    Prismatic,
}

/// How a joint's value follows from the independent variables.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Drive {
    /// Not moving: fixed joints, and movable joints whose limits leave no range.
    Locked { value: f64 },
    /// `value = multiplier * q[dof] + offset`; an independent joint has multiplier 1 and offset 0,
    /// a mimic joint (chains resolved) the product of the chain's multipliers.
    Dof {
        dof: usize,
        multiplier: f64,
        offset: f64,
    },
}

#[derive(Clone, Debug)]
pub struct Joint {
    pub name: String,
    pub kind: JointKind,
    /// Index of the parent link in [`Robot::links`].
    pub parent: usize,
    /// Index of the child link in [`Robot::links`].
    pub child: usize,
    /// Child frame at zero joint value, in the parent frame (URDF `<origin>`).
    pub origin: Isometry3<f64>,
    /// Unit axis in the joint frame.
    pub axis: Unit<Vector3<f64>>,
    /// The URDF limits (rad or m); infinite for continuous joints.
    pub lower: f64,
    pub upper: f64,
    /// The URDF's `<limit effort>`: the largest torque (N·m, revolute) or force (N, prismatic)
    /// the joint can exert; infinite when the URDF gives 0 or no `<limit>` (its default), and for
    /// fixed joints.
    pub effort: f64,
    pub drive: Drive,
    /// For a mimic joint, the name of the joint it mimics as written in the URDF.
    pub mimics: Option<String>,
}

impl Joint {
    /// The joint's value for the independent variables `q`.
    pub fn value(&self, q: &[f64]) -> f64 {
        match self.drive {
            Drive::Locked { value } => value,
            Drive::Dof {
                dof,
                multiplier,
                offset,
            } => multiplier * q[dof] + offset,
        }
    }

    /// The child frame in the parent frame at joint value `v`:
    /// `origin * Rot(axis, v)` or `origin * Trans(axis * v)`.
    pub fn transform(&self, v: f64) -> Isometry3<f64> {
        match self.kind {
            JointKind::Fixed => self.origin,
            JointKind::Revolute => {
                self.origin * nalgebra::UnitQuaternion::from_axis_angle(&self.axis, v)
            }
            JointKind::Prismatic => {
                self.origin * nalgebra::Translation3::from(self.axis.into_inner() * v)
            }
        }
    }
}

/// An independent joint variable: one free URDF joint and every joint that mimics it.
#[derive(Clone, Debug)]
pub struct Dof {
    /// The name of the URDF joint this variable is.
    pub name: String,
    /// Index into [`Robot::joints`].
    pub joint: usize,
    /// Bounds (rad or m): the joint's own limits, narrowed by the limits of its mimic joints.
    pub lower: f64,
    pub upper: f64,
}

impl Dof {
    /// The default value: the one nearest to zero inside the bounds.
    pub fn default_value(&self) -> f64 {
        0.0_f64.clamp(self.lower, self.upper)
    }

    /// The bound farther from `from` (rad or m): where a URDF hand's joint closes, since hands
    /// are described open at their default (0) and close toward the other limit.
    pub fn far_limit(&self, from: f64) -> f64 {
        if (self.upper - from).abs() >= (from - self.lower).abs() {
            self.upper
        } else {
            self.lower
        }
    }
}

/// Why a robot description could not be loaded. The message names the file, the element and the fix.
#[derive(Debug, thiserror::Error)]
pub enum RobotError {
    #[error("URDF {path}: {message}")]
    Urdf { path: PathBuf, message: String },
    #[error("URDF {path}: link `{link}`: {source}")]
    Mesh {
        path: PathBuf,
        link: String,
        source: MeshError,
    },
    #[error("SRDF {path}: {message}")]
    Srdf { path: PathBuf, message: String },
}

impl Robot {
    /// Reads a URDF: its tree, joints (mimic chains resolved), limits and the convex hull of
    /// every link.
    pub fn load(path: &std::path::Path) -> Result<Robot, RobotError> {
        urdf::load(path)
    }

    /// Index of the link called `name`.
    pub fn link_index(&self, name: &str) -> Option<usize> {
        self.links.iter().position(|l| l.name == name)
    }

    /// Index of the joint called `name`.
    pub fn joint_index(&self, name: &str) -> Option<usize> {
        self.joints.iter().position(|j| j.name == name)
    }

    /// The default independent joint values ([`Dof::default_value`]).
    pub fn default_dofs(&self) -> Vec<f64> {
        self.dofs.iter().map(Dof::default_value).collect()
    }

    /// Poisson-disk samples (radius `r`, m) of every link's hull surface, in the link frame;
    /// `None` for links without geometry. Each link's seed derives from `seed` and its index,
    /// so a link's samples do not depend on the other links, and the links are sampled in
    /// parallel (the first failing link in link order is the error).
    pub fn sample_hulls(
        &self,
        r: f64,
        seed: u64,
    ) -> Result<Vec<Option<SurfaceSamples>>, RobotError> {
        let per_link: Vec<Result<Option<SurfaceSamples>, RobotError>> = self
            .links
            .par_iter()
            .enumerate()
            .map(|(i, link)| {
                link.hull
                    .as_ref()
                    .map(|hull| {
                        crate::model::mesh::poisson_disk(&hull.mesh, r, derive_seed(seed, i as u64))
                            .map_err(|source| RobotError::Mesh {
                                path: self.urdf.clone(),
                                link: link.name.clone(),
                                source: source.with_origin("its convex hull"),
                            })
                    })
                    .transpose()
            })
            .collect();
        per_link.into_iter().collect()
    }
}
