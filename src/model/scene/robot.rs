//! `[robot]`: the hand's URDF and its initial pose and joint values.

use std::path::PathBuf;

use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion};
use serde::Deserialize;

use super::check::{Check, SceneError};

/// Where the hand starts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Placement {
    /// At the scene's `base_translation` and rotation.
    Given,
    /// Palm toward the object, 10 mm away (`plan::placement`): `placement = "auto"`, or a scene
    /// that gives no base pose at all.
    Auto,
}

#[derive(Clone, Debug, PartialEq)]
pub struct RobotSpec {
    pub urdf: PathBuf,
    pub placement: Placement,
    /// Initial pose of the hand's root link in the object frame (the object's centroid is the
    /// origin); the identity with [`Placement::Auto`], which the setup replaces.
    pub base_pose: Isometry3<f64>,
    /// Initial joint values (rad or m) by joint name, in file order. Joints not named start at
    /// the value nearest to zero inside their limits.
    pub joints: Vec<(String, f64)>,
    /// An SRDF whose `disable_collisions` pairs may touch (besides the one beside the URDF).
    pub srdf: Option<PathBuf>,
    /// Link pairs, by name, that may touch (`robot.allow_collision`).
    pub allow_collision: Vec<[String; 2]>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RobotFile {
    urdf: PathBuf,
    placement: Option<String>,
    base_translation: Option<[f64; 3]>,
    base_rpy: Option<[f64; 3]>,
    base_rotation_xyzw: Option<[f64; 4]>,
    #[serde(default)]
    joints: toml::Table,
    srdf: Option<PathBuf>,
    #[serde(default)]
    allow_collision: Vec<[String; 2]>,
}

impl Check<'_> {
    pub(super) fn robot(&self, robot: RobotFile) -> Result<RobotSpec, SceneError> {
        let urdf = self.existing_file("robot.urdf", &robot.urdf)?;
        let posed = robot.base_translation.is_some()
            || robot.base_rpy.is_some()
            || robot.base_rotation_xyzw.is_some();
        let placement =
            match robot.placement.as_deref() {
                None if !posed => Placement::Auto,
                None | Some("given") => Placement::Given,
                Some("auto") if !posed => Placement::Auto,
                Some("auto") => return Err(self.fail(
                    "robot.placement",
                    "= \"auto\" places the hand itself: drop `base_translation`, `base_rpy` and \
                     `base_rotation_xyzw`, or drop `placement`"
                        .into(),
                )),
                Some(other) => {
                    return Err(self.fail(
                        "robot.placement",
                        format!("= \"{other}\": use \"auto\" or \"given\""),
                    ))
                }
            };
        let translation = robot.base_translation.unwrap_or_default();
        for (i, v) in translation.iter().enumerate() {
            self.finite(&format!("robot.base_translation[{i}]"), *v, "m")?;
        }
        let rotation = self.base_rotation(robot.base_rpy, robot.base_rotation_xyzw)?;
        let base_pose = Isometry3::from_parts(
            Translation3::from(nalgebra::Vector3::from(translation)),
            rotation,
        );
        let mut joints = Vec::with_capacity(robot.joints.len());
        for (name, value) in robot.joints {
            let field = format!("robot.joints.{name}");
            let v = value.as_float().or(value.as_integer().map(|i| i as f64));
            let Some(v) = v else {
                return Err(self.fail(
                    field,
                    format!(
                        "= {value} is not a number: give the joint value in radians (revolute) \
                         or metres (prismatic)"
                    ),
                ));
            };
            self.finite(&field, v, "rad or m")?;
            joints.push((name, v));
        }
        let srdf = robot
            .srdf
            .map(|p| self.existing_file("robot.srdf", &p))
            .transpose()?;
        Ok(RobotSpec {
            urdf,
            placement,
            base_pose,
            joints,
            srdf,
            allow_collision: robot.allow_collision,
        })
    }

    pub(super) fn base_rotation(
        &self,
        rpy: Option<[f64; 3]>,
        xyzw: Option<[f64; 4]>,
    ) -> Result<UnitQuaternion<f64>, SceneError> {
        match (rpy, xyzw) {
            (Some(_), Some(_)) => Err(self.fail(
                "robot.base_rpy",
                "and `robot.base_rotation_xyzw` are both given: give one of them (roll-pitch-yaw \
                 in radians, or a unit quaternion x y z w)"
                    .into(),
            )),
            (None, None) => Ok(UnitQuaternion::identity()),
            (Some(rpy), None) => {
                for (i, v) in rpy.iter().enumerate() {
                    self.finite(&format!("robot.base_rpy[{i}]"), *v, "rad")?;
                }
                Ok(UnitQuaternion::from_euler_angles(rpy[0], rpy[1], rpy[2]))
            }
            (None, Some([x, y, z, w])) => {
                let q = Quaternion::new(w, x, y, z);
                let norm = q.norm();
                if !norm.is_finite() || (norm - 1.0).abs() > 1e-3 {
                    return Err(self.fail(
                        "robot.base_rotation_xyzw",
                        format!(
                            "= [{x}, {y}, {z}, {w}] is not a unit quaternion (norm {norm}): give \
                             x y z w with x^2+y^2+z^2+w^2 = 1, e.g. [0, 0, 0, 1] for no rotation"
                        ),
                    ));
                }
                Ok(UnitQuaternion::from_quaternion(q))
            }
        }
    }
}
