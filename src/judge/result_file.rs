//! A grasp read back from a result file (the planner's, see `plan::report`, or one written by
//! hand), and its evaluation.
//!
//! Fields read (JSON):
//!
//! | field | meaning |
//! |---|---|
//! | `robot.urdf` | the hand's URDF |
//! | `object.mesh` | the object's mesh file (STL, OBJ, DAE) |
//! | `object.scale`, `object.translation_m` | planning frame = scale × mesh-file coordinates + translation (m) |
//! | `base.translation_m`, `base.rotation_xyzw` | the root link's pose in the planning frame (unit quaternion, to 1e-3) |
//! | `joints` | joint values by URDF joint name (rad or m): every independent joint; mimic and locked joints may be omitted or must agree with their rule (to 1e-9) |
//! | `evaluation.friction`, `evaluation.density_kg_m3`, `parameters.torque_length_m`, `contact.tolerance_m` | optional: the defaults of [`GraspFile::default_params`] |
//!
//! Relative paths start at the result file's folder. Errors name the file and the field.

use std::path::{Path, PathBuf};

use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion, Vector3};
use serde_json::Value;

use super::{evaluate_grasp, Evaluation, EvaluationError, EvaluationParams};
use crate::model::kinematics::Configuration;
use crate::model::mesh::{self, MeshError, NormalizedMesh, TriMesh};
use crate::model::robot::{AllowReason, Drive, JointKind, Robot, RobotError};

/// How far a quaternion's norm may be from 1 (hand-written values have few digits).
const QUATERNION_NORM_TOLERANCE: f64 = 1e-3;
/// How far a joint value may be from its mimic rule or locked value, or outside its bounds.
const JOINT_TOLERANCE: f64 = 1e-9;

/// Why a result file could not be read or evaluated. Every message names the file and, where
/// there is one, the field.
#[derive(Debug, thiserror::Error)]
pub enum ResultFileError {
    #[error("result file {path}: {message}")]
    File { path: PathBuf, message: String },
    #[error("result file {path}: field `{field}`: {message}")]
    Field {
        path: PathBuf,
        field: String,
        message: String,
    },
    #[error("result file {path}: field `robot.urdf`: {source}")]
    Robot {
        path: PathBuf,
        source: Box<RobotError>,
    },
    #[error("result file {path}: field `object.mesh`: {source}")]
    Mesh {
        path: PathBuf,
        source: Box<MeshError>,
    },
    #[error("result file {path}: {source}")]
    Evaluation {
        path: PathBuf,
        source: EvaluationError,
    },
}

/// A grasp rebuilt from a result file.
#[derive(Clone, Debug)]
pub struct GraspFile {
    /// The result file.
    pub path: PathBuf,
    pub robot: Robot,
    /// The object in the planning frame.
    pub object: NormalizedMesh,
    /// The mesh file, as resolved.
    pub object_mesh: PathBuf,
    pub configuration: Configuration,
    /// `evaluation.friction` and `evaluation.density_kg_m3`, when the file has them.
    pub friction: Option<f64>,
    pub density: Option<f64>,
    /// `parameters.torque_length_m`, when the file has it (m).
    pub torque_length: Option<f64>,
    /// `contact.tolerance_m`, when the file has it (m).
    pub contact_tolerance: Option<f64>,
}

/// The pairs the file lists as allowed to touch by its scene or an SRDF
/// (`robot.allowed_collisions`), added to the robot's own; names the robot lacks are passed
/// over (a file written by hand may list none).
fn allow_listed_pairs(root: &Value, robot: &mut Robot) {
    let Some(list) = root
        .pointer("/robot/allowed_collisions")
        .and_then(Value::as_array)
    else {
        return;
    };
    for entry in list {
        let reason = match entry.get("reason").and_then(Value::as_str) {
            Some("srdf") => AllowReason::Srdf,
            Some("scene") => AllowReason::Scene,
            _ => continue,
        };
        let names = entry.get("links").and_then(Value::as_array);
        let index = |i: usize| {
            names
                .and_then(|n| n.get(i))
                .and_then(Value::as_str)
                .and_then(|name| robot.link_index(name))
        };
        if let (Some(p), Some(q)) = (index(0), index(1)) {
            if p != q {
                robot.allow(p, q, reason);
            }
        }
    }
}

impl GraspFile {
    /// Reads the result file at `path` and loads its robot and object.
    pub fn load(path: &Path) -> Result<GraspFile, ResultFileError> {
        let text = std::fs::read_to_string(path).map_err(|e| ResultFileError::File {
            path: path.to_path_buf(),
            message: format!("cannot read it: {e}"),
        })?;
        let root: Value = serde_json::from_str(&text).map_err(|e| ResultFileError::File {
            path: path.to_path_buf(),
            message: format!("not valid JSON: {e}"),
        })?;
        let fields = Fields { path, root: &root };
        let folder = path.parent().unwrap_or(Path::new("."));

        let urdf = folder.join(fields.string("robot.urdf")?);
        let mut robot = Robot::load(&urdf).map_err(|source| ResultFileError::Robot {
            path: path.to_path_buf(),
            source: Box::new(source),
        })?;
        allow_listed_pairs(&root, &mut robot);
        let object_mesh = folder.join(fields.string("object.mesh")?);
        let scale = fields.number("object.scale")?;
        if scale <= 0.0 {
            return Err(fields.error("object.scale", format!("{scale} must be > 0")));
        }
        let translation = Vector3::from(fields.array::<3>("object.translation_m")?);
        let object = planning_object(&object_mesh, scale, translation).map_err(|source| {
            ResultFileError::Mesh {
                path: path.to_path_buf(),
                source: Box::new(source),
            }
        })?;
        let base = base_pose(&fields)?;
        let q = joint_values(&fields, &robot)?;
        Ok(GraspFile {
            path: path.to_path_buf(),
            robot,
            object,
            object_mesh,
            configuration: Configuration { base, q },
            friction: fields.optional_number("evaluation.friction")?,
            density: fields.optional_number("evaluation.density_kg_m3")?,
            torque_length: fields.optional_number("parameters.torque_length_m")?,
            contact_tolerance: fields.optional_number("contact.tolerance_m")?,
        })
    }

    /// The evaluation parameters of this grasp: the file's friction, torque length and contact
    /// tolerance where it has them; otherwise [`EvaluationParams::default`]'s, and for the torque
    /// length half the object's largest bounding-box extent (the scenes' default).
    pub fn default_params(&self) -> EvaluationParams {
        let defaults = EvaluationParams::default();
        let (lo, hi) = self.object.mesh.aabb();
        EvaluationParams {
            friction: self.friction.unwrap_or(defaults.friction),
            density: self.density.unwrap_or(defaults.density),
            torque_length: self.torque_length.unwrap_or((hi - lo).max() / 2.0),
            contact_tolerance: self.contact_tolerance.unwrap_or(defaults.contact_tolerance),
            ..defaults
        }
    }

    /// [`evaluate_grasp`] of this grasp.
    pub fn evaluate(&self, params: &EvaluationParams) -> Result<Evaluation, ResultFileError> {
        evaluate_grasp(&self.robot, &self.object, &self.configuration, params).map_err(|source| {
            ResultFileError::Evaluation {
                path: self.path.clone(),
                source,
            }
        })
    }
}

/// `grasp-viz evaluate RESULT.json [--friction MU] [--density RHO]`: the grasp of the file
/// evaluated with [`GraspFile::default_params`], friction and density overridden when given.
pub fn evaluate_result_file(
    path: &Path,
    friction: Option<f64>,
    density: Option<f64>,
) -> Result<Evaluation, ResultFileError> {
    let grasp = GraspFile::load(path)?;
    let mut params = grasp.default_params();
    params.friction = friction.unwrap_or(params.friction);
    params.density = density.unwrap_or(params.density);
    grasp.evaluate(&params)
}

/// The object mesh in the planning frame: the file's vertices mapped by
/// `scale × p + translation` (the same arithmetic as [`mesh::normalize`], so a planner's result
/// rebuilds its object bit for bit), with the triangles validated and oriented outward by
/// [`mesh::normalize`].
fn planning_object(
    file: &Path,
    scale: f64,
    translation: Vector3<f64>,
) -> Result<NormalizedMesh, MeshError> {
    let origin = file.display().to_string();
    let loaded = TriMesh::load(file)?;
    let oriented = mesh::normalize(&loaded, 1.0).map_err(|e| e.with_origin(&origin))?;
    let vertices = loaded
        .vertices
        .iter()
        .map(|p| (p.coords * scale + translation).into())
        .collect();
    Ok(NormalizedMesh {
        mesh: TriMesh {
            vertices,
            triangles: oriented.mesh.triangles,
        },
        scale,
        translation,
        centre: oriented.centre,
        closed: oriented.closed,
        surface: std::sync::OnceLock::new(),
    })
}

fn base_pose(fields: &Fields) -> Result<Isometry3<f64>, ResultFileError> {
    let t = fields.array::<3>("base.translation_m")?;
    let [x, y, z, w] = fields.array::<4>("base.rotation_xyzw")?;
    let q = Quaternion::new(w, x, y, z);
    if (q.norm() - 1.0).abs() > QUATERNION_NORM_TOLERANCE {
        return Err(fields.error(
            "base.rotation_xyzw",
            format!(
                "[{x}, {y}, {z}, {w}] has norm {}: give a unit quaternion [x, y, z, w]",
                q.norm()
            ),
        ));
    }
    // A planner's own quaternion is unit to rounding: used as written, the pose is the
    // planner's to the bit (normalising it again moves the last bits, and with them which of
    // two nearly equidistant surface points is a contact). Any other is normalised.
    let rotation = if (q.norm() - 1.0).abs() <= 4.0 * f64::EPSILON {
        UnitQuaternion::new_unchecked(q)
    } else {
        UnitQuaternion::from_quaternion(q)
    };
    Ok(Isometry3::from_parts(
        Translation3::from(Vector3::from(t)),
        rotation,
    ))
}

/// The independent joint values from `joints`; mimic and locked joints are checked.
fn joint_values(fields: &Fields, robot: &Robot) -> Result<Vec<f64>, ResultFileError> {
    let joints = fields.get("joints")?.as_object().ok_or_else(|| {
        fields.error("joints", "must be an object of joint values by name".into())
    })?;
    let dof_names: Vec<&str> = robot.dofs.iter().map(|d| d.name.as_str()).collect();
    let mut q = vec![f64::NAN; robot.dofs.len()];
    for (name, value) in joints {
        let field = format!("joints.{name}");
        let value = value
            .as_f64()
            .filter(|v| v.is_finite())
            .ok_or_else(|| fields.error(&field, format!("{value} is not a finite number")))?;
        let Some(index) = robot.joint_index(name) else {
            return Err(fields.error(
                &field,
                format!(
                    "the robot `{}` has no joint `{name}`; its independent joints are: {}",
                    robot.name,
                    dof_names.join(", ")
                ),
            ));
        };
        if robot.joints[index].kind == JointKind::Fixed {
            return Err(fields.error(&field, format!("joint `{name}` is fixed: remove it")));
        }
        if let Some(dof) = robot.dofs.iter().position(|d| d.joint == index) {
            let d = &robot.dofs[dof];
            if value < d.lower - JOINT_TOLERANCE || value > d.upper + JOINT_TOLERANCE {
                return Err(fields.error(
                    &field,
                    format!(
                        "{value} is outside the joint's bounds [{}, {}] (mimic joints narrow a \
                         joint's own limits)",
                        d.lower, d.upper
                    ),
                ));
            }
            q[dof] = value;
        }
    }
    if let Some(missing) = q.iter().position(|v| v.is_nan()) {
        return Err(fields.error(
            &format!("joints.{}", dof_names[missing]),
            format!(
                "is missing: every independent joint needs a value ({})",
                dof_names.join(", ")
            ),
        ));
    }
    for (name, value) in joints {
        let joint = &robot.joints[robot.joint_index(name).expect("checked above")];
        let expected = joint.value(&q);
        let value = value.as_f64().expect("checked above");
        if (value - expected).abs() > JOINT_TOLERANCE * expected.abs().max(1.0) {
            let rule = match (joint.drive, &joint.mimics) {
                (
                    Drive::Dof {
                        multiplier,
                        offset,
                        dof,
                    },
                    Some(_),
                ) => format!(
                    "it mimics `{}`: {multiplier} × {} + {offset} = {expected}",
                    robot.dofs[dof].name, q[dof]
                ),
                _ => format!("it does not move and stays at {expected}"),
            };
            return Err(fields.error(&format!("joints.{name}"), format!("= {value}, but {rule}")));
        }
    }
    Ok(q)
}

/// Dotted-path access to the JSON fields with errors naming the file and the field.
struct Fields<'a> {
    path: &'a Path,
    root: &'a Value,
}

impl Fields<'_> {
    fn error(&self, field: &str, message: String) -> ResultFileError {
        ResultFileError::Field {
            path: self.path.to_path_buf(),
            field: field.to_string(),
            message,
        }
    }

    fn find(&self, field: &str) -> Option<&Value> {
        field
            .split('.')
            .try_fold(self.root, |value, key| value.get(key))
    }

    fn get(&self, field: &str) -> Result<&Value, ResultFileError> {
        self.find(field)
            .ok_or_else(|| self.error(field, "is missing".into()))
    }

    fn string(&self, field: &str) -> Result<&str, ResultFileError> {
        self.get(field)?
            .as_str()
            .ok_or_else(|| self.error(field, "must be a string (a file path)".into()))
    }

    fn number(&self, field: &str) -> Result<f64, ResultFileError> {
        let value = self.get(field)?;
        value
            .as_f64()
            .filter(|v| v.is_finite())
            .ok_or_else(|| self.error(field, format!("{value} is not a finite number")))
    }

    fn optional_number(&self, field: &str) -> Result<Option<f64>, ResultFileError> {
        self.find(field).map(|_| self.number(field)).transpose()
    }

    fn array<const N: usize>(&self, field: &str) -> Result<[f64; N], ResultFileError> {
        let value = self.get(field)?;
        let wrong = || {
            self.error(
                field,
                format!("{value} must be an array of {N} finite numbers"),
            )
        };
        let items = value.as_array().ok_or_else(wrong)?;
        if items.len() != N {
            return Err(wrong());
        }
        let mut out = [0.0; N];
        for (o, item) in out.iter_mut().zip(items) {
            *o = item.as_f64().filter(|v| v.is_finite()).ok_or_else(wrong)?;
        }
        Ok(out)
    }
}
