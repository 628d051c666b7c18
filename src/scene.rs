//! The scene file (`scene.toml`): which hand, which object, and every parameter of a run.
//!
//! A scene is parsed strictly (unknown keys and wrong types are errors), then validated field by
//! field; every error names the file, the field and what is allowed. Relative paths resolve
//! against the folder of the scene file. Defaults are the paper's (see `DESIGN.md`).

use std::fmt;
use std::path::{Path, PathBuf};

use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion};
use serde::Deserialize;

/// Kernel width alpha of `K(d) = exp(-d^2 / alpha)`, m^2 (paper, Sec. VI).
pub const DEFAULT_ALPHA: f64 = 1e-3;
/// Poisson-disk radius r, m ("relative density 2" of the reference runs).
pub const DEFAULT_RADIUS: f64 = 0.005;
/// Coulomb friction coefficient mu of the reference runs.
pub const DEFAULT_FRICTION: f64 = 0.1;
/// Number of wrench directions D of the paper.
pub const DEFAULT_DIRECTION_COUNT: usize = 128;
/// Default `kernel.alpha_min` in units of r^2: the kernel's width shrinks to about the sample
/// spacing, below which the discrete sums stop resolving the surface.
pub const DEFAULT_ALPHA_MIN_PER_R2: f64 = 1.0;
/// Default factor of each continuation stage.
pub const DEFAULT_ALPHA_SHRINK: f64 = 0.5;
/// Default number of SQP iterations per continuation stage.
pub const DEFAULT_ALPHA_STAGE_ITERATIONS: usize = 40;
/// Default reach of the object barrier, m: the contact scale the result calls touching (the
/// reference used r/2 to r, which leaves every link millimetres off the surface).
pub const DEFAULT_OBJECT_D0: f64 = 0.001;
/// Default reach of the self-collision barrier, m.
pub const DEFAULT_SELF_D0: f64 = 0.002;
/// Default weight of the barriers relative to the normalised quality.
pub const DEFAULT_BARRIER_WEIGHT: f64 = 1e-4;

/// A validated scene. Paths are absolute (resolved against the scene file's folder).
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// The scene file this was read from.
    pub path: PathBuf,
    /// Scene name: the file stem (`barrett_mug` for `scenes/barrett_mug.toml`).
    pub name: String,
    pub robot: RobotSpec,
    pub object: ObjectSpec,
    pub sampling: Sampling,
    pub kernel: Kernel,
    pub barrier: Barrier,
    pub wrench: Wrench,
    pub solver: Solver,
    /// Seed of every random choice (Poisson-disk sampling): same scene and seed, same result.
    pub seed: u64,
}

#[derive(Clone, Debug, PartialEq)]
pub struct RobotSpec {
    pub urdf: PathBuf,
    /// Initial pose of the hand's root link in the object frame (the object's centroid is the origin).
    pub base_pose: Isometry3<f64>,
    /// Initial joint values (rad or m) by joint name, in file order. Joints not named start at
    /// the value nearest to zero inside their limits.
    pub joints: Vec<(String, f64)>,
}

#[derive(Clone, Debug, PartialEq)]
pub struct ObjectSpec {
    pub mesh: PathBuf,
    /// Largest bounding-box extent after normalisation, m.
    pub size: f64,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Sampling {
    /// Poisson-disk radius r for object and hand surfaces, m.
    pub radius: f64,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Kernel {
    /// Kernel width alpha at the start, m^2.
    pub alpha: f64,
    /// The continuation's last alpha, m^2 (Lemma 4.1 holds as alpha -> 0): alpha is multiplied
    /// by `alpha_shrink` whenever the SQP has converged at the current alpha or spent
    /// `alpha_stage_iterations` on it, until it reaches `alpha_min`. `alpha_min = alpha`
    /// switches the continuation off. `None`: r^2 (see [`Scene::alpha_min`]).
    pub alpha_min: Option<f64>,
    pub alpha_shrink: f64,
    pub alpha_stage_iterations: usize,
}

/// The collision barriers (Eq. 7 and the separating planes of Sec. IV-A).
#[derive(Clone, Debug, PartialEq)]
pub struct Barrier {
    /// Reach of the object barrier: it is zero for samples farther than this from a link, m.
    /// `None`: 1 mm (see [`Scene::object_d0`]).
    pub object_d0: Option<f64>,
    /// Reach of the self-collision barrier (hull vertices to separating planes), m.
    pub self_d0: f64,
    /// Weight of both barriers relative to the normalised grasp quality.
    pub weight: f64,
}

/// Which unit wrench directions w_o^d sample the sphere of Eq. 1.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DirectionSet {
    /// `count` directions spread uniformly over the unit sphere of 6-D wrench space (the paper).
    Sphere,
    /// The reference code's 98 force-only directions (cube vertices subdivided twice, normalised).
    Force98,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Wrench {
    /// Coulomb friction coefficient mu (dimensionless).
    pub friction: f64,
    pub directions: DirectionSet,
    /// Number of directions for [`DirectionSet::Sphere`].
    pub count: usize,
    /// Characteristic length that makes torque commensurable with force, m: a wrench is
    /// `(f, tau / torque_length)`. Defaults to half the object size.
    pub torque_length: f64,
}

/// Settings of the line-search SQP (Appendix, Algorithm 2).
#[derive(Clone, Debug, PartialEq)]
pub struct Solver {
    pub max_iterations: usize,
    /// Armijo constant c of the sufficient-decrease test.
    pub armijo: f64,
    /// Backtracking factor beta of the line search.
    pub backtrack: f64,
    /// gamma of the merit-weight update, Eq. 17.
    pub merit_gamma: f64,
    /// tau: stop when the step (infinity norm) falls below it.
    pub tolerance: f64,
    /// Largest condition number allowed for the Hessian approximation.
    pub max_hessian_condition: f64,
    /// Largest step per iteration of the base translation (m), of the base rotation (rad) and
    /// of each joint (rad or m): a trust box that keeps the linearisation honest.
    pub max_step_translation: f64,
    pub max_step_rotation: f64,
    pub max_step_joint: f64,
    /// Distance under which a link counts as touching the object in the result, m.
    pub contact_tolerance: f64,
}

impl Default for Solver {
    fn default() -> Self {
        Self {
            max_iterations: 1000,
            armijo: 0.1,
            backtrack: 0.5,
            merit_gamma: 0.1,
            tolerance: 1e-10,
            max_hessian_condition: 1e5,
            max_step_translation: 0.01,
            max_step_rotation: 0.1,
            max_step_joint: 0.1,
            contact_tolerance: 1e-3,
        }
    }
}

/// A scene that could not be read; the message names the file, the field and the fix.
#[derive(Debug)]
pub struct SceneError {
    pub path: PathBuf,
    pub message: String,
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "scene {}: {}", self.path.display(), self.message)
    }
}

impl std::error::Error for SceneError {}

// ---- The file format: what serde reads before validation. ----

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SceneFile {
    robot: RobotFile,
    object: ObjectFile,
    #[serde(default)]
    sampling: SamplingFile,
    #[serde(default)]
    kernel: KernelFile,
    #[serde(default)]
    barrier: BarrierFile,
    #[serde(default)]
    wrench: WrenchFile,
    #[serde(default)]
    solver: SolverFile,
    #[serde(default)]
    seed: u64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RobotFile {
    urdf: PathBuf,
    #[serde(default)]
    base_translation: [f64; 3],
    base_rpy: Option<[f64; 3]>,
    base_rotation_xyzw: Option<[f64; 4]>,
    #[serde(default)]
    joints: toml::Table,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ObjectFile {
    mesh: PathBuf,
    size: f64,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct SamplingFile {
    radius: Option<f64>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct KernelFile {
    alpha: Option<f64>,
    alpha_min: Option<f64>,
    alpha_shrink: Option<f64>,
    alpha_stage_iterations: Option<usize>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct BarrierFile {
    object_d0: Option<f64>,
    self_d0: Option<f64>,
    weight: Option<f64>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct WrenchFile {
    friction: Option<f64>,
    directions: Option<DirectionSet>,
    count: Option<usize>,
    torque_length: Option<f64>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct SolverFile {
    max_iterations: Option<usize>,
    armijo: Option<f64>,
    backtrack: Option<f64>,
    merit_gamma: Option<f64>,
    tolerance: Option<f64>,
    max_hessian_condition: Option<f64>,
    max_step_translation: Option<f64>,
    max_step_rotation: Option<f64>,
    max_step_joint: Option<f64>,
    contact_tolerance: Option<f64>,
}

impl Scene {
    /// Reads and validates a scene file.
    pub fn load(path: &Path) -> Result<Scene, SceneError> {
        let text = std::fs::read_to_string(path).map_err(|e| SceneError {
            path: path.to_path_buf(),
            message: format!("cannot read the file: {e}"),
        })?;
        Self::parse(&text, path)
    }

    /// Parses and validates scene text as if it were the file `path` (relative paths in it
    /// resolve against `path`'s folder).
    pub fn parse(text: &str, path: &Path) -> Result<Scene, SceneError> {
        let fail = |message: String| SceneError {
            path: path.to_path_buf(),
            message,
        };
        let file: SceneFile = toml::from_str(text).map_err(|e| fail(describe_toml_error(&e)))?;
        let folder = path.parent().unwrap_or(Path::new("."));
        let check = Check { fail: &fail };

        let robot = file.robot;
        let urdf = check.existing_file("robot.urdf", folder, &robot.urdf)?;
        for (i, v) in robot.base_translation.iter().enumerate() {
            check.finite(&format!("robot.base_translation[{i}]"), *v, "m")?;
        }
        let rotation =
            match (robot.base_rpy, robot.base_rotation_xyzw) {
                (Some(_), Some(_)) => return Err(fail(
                    "field `robot.base_rpy` and `robot.base_rotation_xyzw` both given: give one \
                     of them (roll-pitch-yaw in radians, or a unit quaternion x y z w)"
                        .into(),
                )),
                (None, None) => UnitQuaternion::identity(),
                (Some(rpy), None) => {
                    for (i, v) in rpy.iter().enumerate() {
                        check.finite(&format!("robot.base_rpy[{i}]"), *v, "rad")?;
                    }
                    UnitQuaternion::from_euler_angles(rpy[0], rpy[1], rpy[2])
                }
                (None, Some([x, y, z, w])) => {
                    let q = Quaternion::new(w, x, y, z);
                    let norm = q.norm();
                    if !norm.is_finite() || (norm - 1.0).abs() > 1e-3 {
                        return Err(fail(format!(
                        "field `robot.base_rotation_xyzw` = [{x}, {y}, {z}, {w}] is not a unit \
                         quaternion (norm {norm}): give x y z w with x^2+y^2+z^2+w^2 = 1, \
                         e.g. [0, 0, 0, 1] for no rotation"
                    )));
                    }
                    UnitQuaternion::from_quaternion(q)
                }
            };
        let base_pose = Isometry3::from_parts(
            Translation3::from(nalgebra::Vector3::from(robot.base_translation)),
            rotation,
        );
        let mut joints = Vec::with_capacity(robot.joints.len());
        for (name, value) in robot.joints {
            let field = format!("robot.joints.{name}");
            let v = value.as_float().or(value.as_integer().map(|i| i as f64));
            let Some(v) = v else {
                return Err(fail(format!(
                    "field `{field}` = {value} is not a number: give the joint value in \
                     radians (revolute) or metres (prismatic)"
                )));
            };
            check.finite(&field, v, "rad or m")?;
            joints.push((name, v));
        }

        let object = ObjectSpec {
            mesh: check.existing_file("object.mesh", folder, &file.object.mesh)?,
            size: check.positive("object.size", file.object.size, "m")?,
        };
        let sampling = Sampling {
            radius: check.positive(
                "sampling.radius",
                file.sampling.radius.unwrap_or(DEFAULT_RADIUS),
                "m",
            )?,
        };
        if sampling.radius > object.size {
            return Err(fail(format!(
                "field `sampling.radius` = {} m is larger than `object.size` = {} m: the object \
                 would get a single sample; use a radius well below the size, e.g. {}",
                sampling.radius,
                object.size,
                DEFAULT_RADIUS.min(object.size / 20.0)
            )));
        }
        let alpha = check.positive(
            "kernel.alpha",
            file.kernel.alpha.unwrap_or(DEFAULT_ALPHA),
            "m^2",
        )?;
        let kernel = Kernel {
            alpha,
            alpha_min: file
                .kernel
                .alpha_min
                .map(|a| check.positive("kernel.alpha_min", a, "m^2"))
                .transpose()?,
            alpha_shrink: check.open_unit(
                "kernel.alpha_shrink",
                file.kernel.alpha_shrink.unwrap_or(DEFAULT_ALPHA_SHRINK),
            )?,
            alpha_stage_iterations: file
                .kernel
                .alpha_stage_iterations
                .unwrap_or(DEFAULT_ALPHA_STAGE_ITERATIONS),
        };
        if let Some(min) = kernel.alpha_min.filter(|&m| m > alpha) {
            return Err(fail(format!(
                "field `kernel.alpha_min` = {min} is larger than `kernel.alpha` = {alpha}: the \
                 continuation only shrinks alpha; set alpha_min <= alpha (equal switches it off)"
            )));
        }
        let b = file.barrier;
        let barrier = Barrier {
            object_d0: b
                .object_d0
                .map(|d| check.positive("barrier.object_d0", d, "m"))
                .transpose()?,
            self_d0: check.positive(
                "barrier.self_d0",
                b.self_d0.unwrap_or(DEFAULT_SELF_D0),
                "m",
            )?,
            weight: check.positive(
                "barrier.weight",
                b.weight.unwrap_or(DEFAULT_BARRIER_WEIGHT),
                "",
            )?,
        };
        let w = file.wrench;
        let friction = w.friction.unwrap_or(DEFAULT_FRICTION);
        check.finite("wrench.friction", friction, "")?;
        if friction < 0.0 {
            return Err(fail(format!(
                "field `wrench.friction` = {friction} is negative: the friction coefficient mu \
                 must be >= 0 (0 = frictionless, 0.1 = the paper's default)"
            )));
        }
        let directions = w.directions.unwrap_or(DirectionSet::Sphere);
        let count = w.count.unwrap_or(DEFAULT_DIRECTION_COUNT);
        if directions == DirectionSet::Force98 && w.count.is_some_and(|c| c != 98) {
            return Err(fail(format!(
                "field `wrench.count` = {count} does not fit `wrench.directions = \"force98\"`, \
                 which has exactly 98 directions: drop `count`, or use `directions = \"sphere\"`"
            )));
        }
        if directions == DirectionSet::Sphere && count < 12 {
            return Err(fail(format!(
                "field `wrench.count` = {count} is too small: Q_inf needs directions all over \
                 the 6-D wrench sphere; use at least 12 (the paper uses 128)"
            )));
        }
        let wrench = Wrench {
            friction,
            directions,
            count: if directions == DirectionSet::Force98 {
                98
            } else {
                count
            },
            torque_length: check.positive(
                "wrench.torque_length",
                w.torque_length.unwrap_or(object.size / 2.0),
                "m",
            )?,
        };

        let s = file.solver;
        let defaults = Solver::default();
        let solver = Solver {
            max_iterations: s.max_iterations.unwrap_or(defaults.max_iterations),
            armijo: check.open_unit("solver.armijo", s.armijo.unwrap_or(defaults.armijo))?,
            backtrack: check.open_unit(
                "solver.backtrack",
                s.backtrack.unwrap_or(defaults.backtrack),
            )?,
            merit_gamma: check.open_unit(
                "solver.merit_gamma",
                s.merit_gamma.unwrap_or(defaults.merit_gamma),
            )?,
            tolerance: check.positive(
                "solver.tolerance",
                s.tolerance.unwrap_or(defaults.tolerance),
                "",
            )?,
            max_hessian_condition: check.positive(
                "solver.max_hessian_condition",
                s.max_hessian_condition
                    .unwrap_or(defaults.max_hessian_condition),
                "",
            )?,
            max_step_translation: check.positive(
                "solver.max_step_translation",
                s.max_step_translation
                    .unwrap_or(defaults.max_step_translation),
                "m",
            )?,
            max_step_rotation: check.positive(
                "solver.max_step_rotation",
                s.max_step_rotation.unwrap_or(defaults.max_step_rotation),
                "rad",
            )?,
            max_step_joint: check.positive(
                "solver.max_step_joint",
                s.max_step_joint.unwrap_or(defaults.max_step_joint),
                "rad or m",
            )?,
            contact_tolerance: check.positive(
                "solver.contact_tolerance",
                s.contact_tolerance.unwrap_or(defaults.contact_tolerance),
                "m",
            )?,
        };
        if solver.max_hessian_condition < 1.0 {
            return Err(fail(format!(
                "field `solver.max_hessian_condition` = {} is below 1: a condition number is \
                 >= 1; the reference uses 1e5",
                solver.max_hessian_condition
            )));
        }

        Ok(Scene {
            path: path.to_path_buf(),
            name: path
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_else(|| "scene".into()),
            robot: RobotSpec {
                urdf,
                base_pose,
                joints,
            },
            object,
            sampling,
            kernel,
            barrier,
            wrench,
            solver,
            seed: file.seed,
        })
    }

    /// The continuation's last alpha, m^2: `kernel.alpha_min`, by default r^2 (the kernel's
    /// width shrinks to about the sample spacing, below which the discrete sums stop resolving
    /// the surface), never above `kernel.alpha`.
    pub fn alpha_min(&self) -> f64 {
        self.kernel
            .alpha_min
            .unwrap_or(DEFAULT_ALPHA_MIN_PER_R2 * self.sampling.radius.powi(2))
            .min(self.kernel.alpha)
    }

    /// The object barrier's reach, m: `barrier.object_d0`, by default 1 mm.
    pub fn object_d0(&self) -> f64 {
        self.barrier.object_d0.unwrap_or(DEFAULT_OBJECT_D0)
    }

    /// An error about this scene (for checks that need the loaded robot or mesh).
    pub fn error(&self, message: String) -> SceneError {
        SceneError {
            path: self.path.clone(),
            message,
        }
    }
}

/// Field checks that turn a bad value into a message naming the field and what is allowed.
struct Check<'a, F: Fn(String) -> SceneError> {
    fail: &'a F,
}

impl<F: Fn(String) -> SceneError> Check<'_, F> {
    fn finite(&self, field: &str, v: f64, unit: &str) -> Result<f64, SceneError> {
        if v.is_finite() {
            Ok(v)
        } else {
            Err((self.fail)(format!(
                "field `{field}` = {v} is not a finite number: give a finite value{}",
                unit_suffix(unit)
            )))
        }
    }

    fn positive(&self, field: &str, v: f64, unit: &str) -> Result<f64, SceneError> {
        if v.is_finite() && v > 0.0 {
            Ok(v)
        } else {
            Err((self.fail)(format!(
                "field `{field}` = {v} must be a finite number > 0{}",
                unit_suffix(unit)
            )))
        }
    }

    fn open_unit(&self, field: &str, v: f64) -> Result<f64, SceneError> {
        if v.is_finite() && v > 0.0 && v < 1.0 {
            Ok(v)
        } else {
            Err((self.fail)(format!(
                "field `{field}` = {v} must lie strictly between 0 and 1"
            )))
        }
    }

    fn existing_file(&self, field: &str, folder: &Path, p: &Path) -> Result<PathBuf, SceneError> {
        let full = folder.join(p);
        if full.is_file() {
            Ok(std::path::absolute(&full).unwrap_or(full))
        } else {
            Err((self.fail)(format!(
                "field `{field}` = \"{}\": no such file (looked for {}; relative paths start \
                 at the scene file's folder)",
                p.display(),
                full.display()
            )))
        }
    }
}

fn unit_suffix(unit: &str) -> String {
    if unit.is_empty() {
        String::new()
    } else {
        format!(" (in {unit})")
    }
}

/// toml's own message gives the line, the column, the offending key and what was expected.
fn describe_toml_error(e: &toml::de::Error) -> String {
    format!(
        "{}\n(see the README's scene reference for every field)",
        e.to_string().trim_end()
    )
}
