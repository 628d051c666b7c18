//! The annealing's posture space: eigengrasps (Ciocarlie and Allen, "Hand posture subspaces
//! for dexterous robotic grasping", 2009; GraspIt!'s EigenGrasp planner) or, without them, the
//! independent joints themselves.
//!
//! A posture with amplitudes `a` is `q = clamp(mean + sum_i a_i e_i)` over the robot's
//! independent joints, clamped to their bounds. The eigengrasps come from the optional file
//! `eigengrasps.toml` beside the URDF:
//!
//! ```toml
//! [mean]                  # the posture at a = 0; joints not named: their default value
//! flex_1 = 0.0
//! [[eigengrasp]]          # one table per direction; joints not named: 0
//! spread_1 = 1.0
//! [[eigengrasp]]
//! flex_1 = 1.0
//! flex_2 = 1.0
//! ```
//!
//! Each direction is normalised to unit length, so an amplitude is in rad (or m). Without the
//! file the mean is the joints' default values and the directions are the hand's closing
//! synergy (every joint toward its far limit at once), then the unit vectors of the joints.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use nalgebra::{DMatrix, DVector};
use serde::Deserialize;

use super::Robot;

/// The name of the eigengrasp file, looked for in the URDF's folder.
pub const EIGENGRASP_FILE: &str = "eigengrasps.toml";

/// A linear posture subspace of the independent joints.
#[derive(Clone, Debug, PartialEq)]
pub struct PostureSpace {
    /// The posture at zero amplitudes, indexed like `Robot::dofs`.
    pub mean: Vec<f64>,
    /// Unit directions, each indexed like `Robot::dofs`.
    pub directions: Vec<Vec<f64>>,
    /// The eigengrasp file, or `None` for the joints themselves.
    pub source: Option<PathBuf>,
}

/// An eigengrasp file that cannot be used; the message names the file, the field and the fix.
#[derive(Debug, thiserror::Error)]
pub enum PostureError {
    #[error("eigengrasp file {}: cannot read it: {source}", path.display())]
    Read {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("eigengrasp file {}: {message}", path.display())]
    Syntax { path: PathBuf, message: String },
    #[error("eigengrasp file {}: field `{field}` {message}", path.display())]
    Field {
        path: PathBuf,
        field: String,
        message: String,
    },
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct EigengraspFile {
    #[serde(default)]
    mean: BTreeMap<String, f64>,
    #[serde(default)]
    eigengrasp: Vec<BTreeMap<String, f64>>,
}

impl PostureSpace {
    /// The robot's eigengrasps from [`EIGENGRASP_FILE`] beside its URDF, or, without such a
    /// file, the ones its joint limits give ([`PostureSpace::derived`]).
    pub fn for_robot(robot: &Robot) -> Result<PostureSpace, PostureError> {
        let path = robot
            .urdf
            .parent()
            .unwrap_or(Path::new("."))
            .join(EIGENGRASP_FILE);
        if path.is_file() {
            PostureSpace::load(robot, &path)
        } else {
            Ok(PostureSpace::derived(robot))
        }
    }

    /// A posture space from the joint limits alone: first the closing synergy, every joint
    /// toward the bound farther from its default ([`crate::model::robot::Dof::far_limit`]) in
    /// proportion to its range there, so one amplitude opens or closes the whole hand; then
    /// every joint on its own, so any posture is reachable.
    pub fn derived(robot: &Robot) -> PostureSpace {
        let mut space = PostureSpace::joints(robot);
        let closing: Vec<f64> = robot
            .dofs
            .iter()
            .map(|d| {
                let v = d.default_value();
                let step = d.far_limit(v) - v;
                if step.is_finite() {
                    step
                } else {
                    0.0
                }
            })
            .collect();
        let norm = closing.iter().map(|v| v * v).sum::<f64>().sqrt();
        if norm > 0.0 {
            let synergy = closing.iter().map(|v| v / norm).collect();
            space.directions.insert(0, synergy);
        }
        space
    }

    /// Every independent joint on its own, from the default values.
    pub fn joints(robot: &Robot) -> PostureSpace {
        let n = robot.dofs.len();
        PostureSpace {
            mean: robot.default_dofs(),
            directions: (0..n)
                .map(|k| (0..n).map(|j| f64::from(u8::from(j == k))).collect())
                .collect(),
            source: None,
        }
    }

    /// Reads an eigengrasp file for `robot`.
    pub fn load(robot: &Robot, path: &Path) -> Result<PostureSpace, PostureError> {
        let text = std::fs::read_to_string(path).map_err(|source| PostureError::Read {
            path: path.to_path_buf(),
            source,
        })?;
        let file: EigengraspFile = toml::from_str(&text).map_err(|e| PostureError::Syntax {
            path: path.to_path_buf(),
            message: e.to_string().trim_end().to_string(),
        })?;
        let fail = |FieldError { field, message }| PostureError::Field {
            path: path.to_path_buf(),
            field,
            message,
        };
        if file.eigengrasp.is_empty() {
            return Err(fail(FieldError {
                field: "eigengrasp".into(),
                message: "is missing: give at least one `[[eigengrasp]]` table of joint weights"
                    .into(),
            }));
        }
        let mut mean = robot.default_dofs();
        fill(robot, &file.mean, "mean", &mut mean).map_err(&fail)?;
        let mut directions = Vec::with_capacity(file.eigengrasp.len());
        for (i, table) in file.eigengrasp.iter().enumerate() {
            let field = format!("eigengrasp[{i}]");
            let mut e = vec![0.0; robot.dofs.len()];
            fill(robot, table, &field, &mut e).map_err(&fail)?;
            let norm = e.iter().map(|v| v * v).sum::<f64>().sqrt();
            if !(norm.is_finite() && norm > 0.0) {
                return Err(fail(FieldError {
                    field,
                    message: "has no non-zero finite weight: give each direction some joint \
                              weights"
                        .into(),
                }));
            }
            directions.push(e.iter().map(|v| v / norm).collect());
        }
        Ok(PostureSpace {
            mean,
            directions,
            source: Some(path.to_path_buf()),
        })
    }

    /// Number of amplitudes.
    pub fn dimension(&self) -> usize {
        self.directions.len()
    }

    /// The joint values of amplitudes `a`, clamped to the robot's bounds.
    pub fn posture(&self, robot: &Robot, a: &[f64]) -> Vec<f64> {
        robot
            .dofs
            .iter()
            .enumerate()
            .map(|(k, dof)| {
                let v = self.mean[k]
                    + self
                        .directions
                        .iter()
                        .zip(a)
                        .map(|(e, a)| e[k] * a)
                        .sum::<f64>();
                v.clamp(dof.lower, dof.upper)
            })
            .collect()
    }

    /// The amplitudes whose posture (before clamping) is nearest to `q`: least squares.
    pub fn amplitudes(&self, q: &[f64]) -> Vec<f64> {
        let n = q.len();
        let e = DMatrix::from_fn(n, self.dimension(), |k, i| self.directions[i][k]);
        let rhs = DVector::from_iterator(n, q.iter().zip(&self.mean).map(|(q, m)| q - m));
        e.svd(true, true).solve(&rhs, 1e-12).map_or_else(
            |_| vec![0.0; self.dimension()],
            |a| a.iter().copied().collect(),
        )
    }
}

/// A bad entry of the eigengrasp file, before the file's path is added to it.
struct FieldError {
    field: String,
    message: String,
}

/// Writes the values of `table` (joint name -> value) into `out` (indexed like `robot.dofs`);
/// an unknown, dependent or non-finite entry is an error naming its field.
fn fill(
    robot: &Robot,
    table: &BTreeMap<String, f64>,
    field: &str,
    out: &mut [f64],
) -> Result<(), FieldError> {
    for (name, value) in table {
        let key = format!("{field}.{name}");
        let Some(k) = robot.dofs.iter().position(|d| &d.name == name) else {
            let names: Vec<&str> = robot.dofs.iter().map(|d| d.name.as_str()).collect();
            return Err(FieldError {
                field: key,
                message: format!(
                    "names no independent joint of the robot `{}`; its independent joints are: {}",
                    robot.name,
                    names.join(", ")
                ),
            });
        };
        if !value.is_finite() {
            return Err(FieldError {
                field: key,
                message: format!("= {value} is not a finite number (rad or m)"),
            });
        }
        out[k] = *value;
    }
    Ok(())
}
