//! The scene file (`scene.toml`): which hand, which object, and every parameter of a run.
//!
//! A scene is parsed strictly (unknown keys and wrong types are errors), then validated field by
//! field; every error names the file, the field and what is allowed. Relative paths resolve
//! against the folder of the scene file. Defaults are the paper's (see `DESIGN.md`).

use std::path::{Path, PathBuf};

use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion};
use serde::Deserialize;

use crate::approach::MAX_APPROACHES;
use crate::kernel::{check_tolerance, Method, DEFAULT_TOLERANCE};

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
    pub evaluation: EvaluationSpec,
    pub closing: ClosingSpec,
    /// The multi-start search over approach directions (`[search]`, [`crate::approach`]).
    pub search: SearchSpec,
    /// Which planner makes the grasp (`method`).
    pub method: PlanMethod,
    /// The annealing's budget and steps (`[anneal]`, used by `method = "anneal"`).
    pub anneal: AnnealSpec,
    /// The local search about the planned grasp (`[refine]`, [`crate::refine`]), after every
    /// method.
    pub refine: RefineSpec,
    /// Seed of every random choice (Poisson-disk sampling, the annealing's moves): same scene
    /// and seed, same result.
    pub seed: u64,
}

/// The planner of a run: the paper's IPCC or one of the two baselines of its comparison
/// (Sec. VI, "Comparisons", Table III).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum PlanMethod {
    /// The paper's method: the SQP on Q_inf ([`crate::problem::QInf`]).
    #[default]
    Ipcc,
    /// The same SQP with the closeness energy in place of Q_inf
    /// ([`crate::problem::Closeness`]).
    Closeness,
    /// GraspIt!'s approach: simulated annealing on Q1 over eigengrasps and the base pose
    /// ([`crate::anneal`]).
    Anneal,
}

impl PlanMethod {
    /// Every method, in the order of the documentation.
    pub const ALL: [PlanMethod; 3] = [PlanMethod::Ipcc, PlanMethod::Closeness, PlanMethod::Anneal];

    /// The name in scene files, on the command line and in result files.
    pub fn name(self) -> &'static str {
        match self {
            PlanMethod::Ipcc => "ipcc",
            PlanMethod::Closeness => "closeness",
            PlanMethod::Anneal => "anneal",
        }
    }
}

impl std::fmt::Display for PlanMethod {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for PlanMethod {
    type Err = String;

    /// A method by name, or an error listing the valid names.
    fn from_str(name: &str) -> Result<PlanMethod, String> {
        PlanMethod::ALL
            .into_iter()
            .find(|m| m.name() == name)
            .ok_or_else(|| {
                let names: Vec<&str> = PlanMethod::ALL.iter().map(|m| m.name()).collect();
                format!("unknown method `{name}`: use one of {}", names.join(", "))
            })
    }
}

/// The simulated annealing of `method = "anneal"` ([`crate::anneal`]): a fixed budget of
/// states with a geometric temperature schedule `T_k = initial_temperature * cooling^k`. The
/// default budget, 40 states, takes about 25 s on the default scene (a state costs 0.5 to 1 s,
/// mostly the closing's exact distance queries); 0.89^40: the temperature falls about 100-fold.
#[derive(Clone, Debug, PartialEq)]
pub struct AnnealSpec {
    /// States tried (the budget; every state is closed onto the object and judged by Q1).
    pub states: usize,
    /// Temperature of the first state, in units of the annealing energy.
    pub initial_temperature: f64,
    /// Factor of the temperature per state, in (0, 1).
    pub cooling: f64,
    /// Standard deviation of a move of the base translation (m), of the base rotation (rad)
    /// and of each posture amplitude (rad or m) at the initial temperature; moves shrink with
    /// `sqrt(T / initial_temperature)`.
    pub step_translation: f64,
    pub step_rotation: f64,
    pub step_posture: f64,
}

impl Default for AnnealSpec {
    fn default() -> Self {
        AnnealSpec {
            states: 40,
            initial_temperature: 0.1,
            cooling: 0.89,
            step_translation: 0.01,
            step_rotation: 0.1,
            step_posture: 0.2,
        }
    }
}

/// The refinement stage after every method ([`crate::refine`]): a fixed budget of states about
/// the planned grasp, each a Gaussian move of the base, the fingers opened by Gaussian amounts
/// and closed again, judged as the plan's grasps are (a closing and a full evaluation: 48 states
/// took 2 to 16 s a run in the Table III batch).
#[derive(Clone, Debug, PartialEq)]
pub struct RefineSpec {
    /// States tried (0: no refinement).
    pub states: usize,
    /// Standard deviation of a move of the base translation (m), of the base rotation (rad)
    /// and of each joint (rad or m; a closing joint opens by its magnitude).
    pub step_translation: f64,
    pub step_rotation: f64,
    pub step_posture: f64,
}

impl Default for RefineSpec {
    fn default() -> Self {
        RefineSpec {
            states: 48,
            step_translation: 0.003,
            step_rotation: 0.03,
            step_posture: 0.1,
        }
    }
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
    /// How the kernel sums are computed (`kernel.method`, default `auto`: per alpha stage the
    /// fast method with the smallest modelled cost; see [`crate::kernel::Auto`]).
    pub method: Method,
    /// Error bound of the approximate methods, relative to the kernel's total mass (see
    /// [`crate::kernel`]); brute force is exact.
    pub tolerance: f64,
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

/// How a planned grasp is judged ([`crate::metrics`]): the physical contact and object the
/// hold test assumes, independent of the planner's own model.
#[derive(Clone, Debug, PartialEq)]
pub struct EvaluationSpec {
    /// Coulomb friction coefficient of the real contacts (rubber-coated fingers on a hard
    /// object: about 0.5; the planner's `wrench.friction` may be more conservative).
    pub friction: f64,
    /// Density of the object, kg/m^3: its mass is density x mesh volume.
    pub density: f64,
}

/// The closing stage after the SQP ([`crate::closing`]).
#[derive(Clone, Debug, PartialEq)]
pub struct ClosingSpec {
    pub enabled: bool,
    /// Largest joint step per round, rad or m.
    pub step: f64,
    /// A finger stops within this distance of the object, m.
    pub contact_gap: f64,
    /// Close the fingers at the end of every alpha stage too and keep the grasp the
    /// evaluation judges best ([`crate::selection`]).
    pub keep_best: bool,
}

/// The multi-start search of the SQP planners ([`crate::approach`]).
#[derive(Clone, Debug, PartialEq)]
pub struct SearchSpec {
    /// How many approaches to plan from at most, the scene's pose first; the next is tried only
    /// while no grasp so far is enough ([`crate::selection::Judgement::is_enough`]), unless
    /// `exhaustive`. 1: the scene's pose only.
    pub approaches: usize,
    /// Plan from every one of the `approaches` and keep the best grasp, instead of stopping at
    /// the first that is enough: more time for a better planned grasp.
    pub exhaustive: bool,
}

/// Default number of approaches: all of them (the search stops at the first grasp that is enough).
pub const DEFAULT_APPROACHES: usize = MAX_APPROACHES;

/// Default closing step, rad.
pub const DEFAULT_CLOSING_STEP: f64 = 0.02;
/// Default closing contact gap, m.
pub const DEFAULT_CLOSING_GAP: f64 = 2e-4;

/// Default friction of the evaluation.
pub const DEFAULT_EVALUATION_FRICTION: f64 = 0.5;
/// Default object density of the evaluation, kg/m^3 (a light plastic or wood object).
pub const DEFAULT_DENSITY: f64 = 500.0;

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
    /// The stall test: a stage ends when the merit falls by less than `stall_tolerance` of its
    /// size over `stall_window` accepted iterations (`stall_window = 0` switches it off).
    pub stall_window: usize,
    pub stall_tolerance: f64,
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
            stall_window: 20,
            stall_tolerance: 1e-3,
        }
    }
}

/// A scene that could not be read; the message names the file, the field and the fix.
#[derive(Debug, thiserror::Error)]
pub enum SceneError {
    #[error("scene {}: cannot read the file: {source}", path.display())]
    Read {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    /// Not TOML, an unknown key, a wrong type or a missing field (toml's own message gives the
    /// line, the column and the key).
    #[error("scene {}: {message}\n(see the README's scene reference for every field)", path.display())]
    Syntax { path: PathBuf, message: String },
    /// A field with a value that cannot be used.
    #[error("scene {}: field `{field}` {message}", path.display())]
    Field {
        path: PathBuf,
        field: String,
        message: String,
    },
}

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
    evaluation: EvaluationFile,
    #[serde(default)]
    closing: ClosingFile,
    #[serde(default)]
    search: SearchFile,
    method: Option<String>,
    #[serde(default)]
    anneal: AnnealFile,
    #[serde(default)]
    refine: RefineFile,
    #[serde(default)]
    seed: u64,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct AnnealFile {
    states: Option<usize>,
    initial_temperature: Option<f64>,
    cooling: Option<f64>,
    step_translation: Option<f64>,
    step_rotation: Option<f64>,
    step_posture: Option<f64>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct RefineFile {
    states: Option<usize>,
    step_translation: Option<f64>,
    step_rotation: Option<f64>,
    step_posture: Option<f64>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct SearchFile {
    approaches: Option<usize>,
    exhaustive: Option<bool>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct ClosingFile {
    enabled: Option<bool>,
    step: Option<f64>,
    contact_gap: Option<f64>,
    keep_best: Option<bool>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct EvaluationFile {
    friction: Option<f64>,
    density: Option<f64>,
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
    method: Option<String>,
    tolerance: Option<f64>,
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
    stall_window: Option<usize>,
    stall_tolerance: Option<f64>,
}

impl Scene {
    /// Reads and validates a scene file.
    pub fn load(path: &Path) -> Result<Scene, SceneError> {
        let text = std::fs::read_to_string(path).map_err(|source| SceneError::Read {
            path: path.to_path_buf(),
            source,
        })?;
        Self::parse(&text, path)
    }

    /// Parses and validates scene text as if it were the file `path` (relative paths in it
    /// resolve against `path`'s folder).
    pub fn parse(text: &str, path: &Path) -> Result<Scene, SceneError> {
        let file: SceneFile = toml::from_str(text).map_err(|e| SceneError::Syntax {
            path: path.to_path_buf(),
            message: e.to_string().trim_end().to_string(),
        })?;
        let check = Check {
            path,
            folder: path.parent().unwrap_or(Path::new(".")),
        };
        let robot = check.robot(file.robot)?;
        let object = check.object(file.object)?;
        Ok(Scene {
            path: path.to_path_buf(),
            name: path
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_else(|| "scene".into()),
            robot,
            sampling: check.sampling(file.sampling, &object)?,
            kernel: check.kernel(file.kernel)?,
            barrier: check.barrier(file.barrier)?,
            wrench: check.wrench(file.wrench, &object)?,
            solver: check.solver(file.solver)?,
            evaluation: check.evaluation(file.evaluation)?,
            closing: check.closing(file.closing)?,
            search: check.search(file.search)?,
            method: check.method(file.method)?,
            anneal: check.anneal(file.anneal)?,
            refine: check.refine(file.refine)?,
            object,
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

    /// An error about field `field` of this scene (for checks that need the loaded robot or
    /// mesh).
    pub fn field_error(&self, field: impl Into<String>, message: String) -> SceneError {
        SceneError::Field {
            path: self.path.clone(),
            field: field.into(),
            message,
        }
    }
}

/// The validation of each section: every bad value becomes an error naming the field and what
/// is allowed.
struct Check<'a> {
    path: &'a Path,
    /// Relative paths start here.
    folder: &'a Path,
}

impl Check<'_> {
    fn fail(&self, field: impl Into<String>, message: String) -> SceneError {
        SceneError::Field {
            path: self.path.to_path_buf(),
            field: field.into(),
            message,
        }
    }

    fn finite(&self, field: &str, v: f64, unit: &str) -> Result<f64, SceneError> {
        if v.is_finite() {
            Ok(v)
        } else {
            let why = format!(
                "= {v} is not a finite number: give a finite value{}",
                unit_suffix(unit)
            );
            Err(self.fail(field, why))
        }
    }

    fn positive(&self, field: &str, v: f64, unit: &str) -> Result<f64, SceneError> {
        if v.is_finite() && v > 0.0 {
            Ok(v)
        } else {
            let why = format!("= {v} must be a finite number > 0{}", unit_suffix(unit));
            Err(self.fail(field, why))
        }
    }

    fn open_unit(&self, field: &str, v: f64) -> Result<f64, SceneError> {
        if v.is_finite() && v > 0.0 && v < 1.0 {
            Ok(v)
        } else {
            Err(self.fail(field, format!("= {v} must lie strictly between 0 and 1")))
        }
    }

    fn existing_file(&self, field: &str, p: &Path) -> Result<PathBuf, SceneError> {
        let full = self.folder.join(p);
        if full.is_file() {
            Ok(std::path::absolute(&full).unwrap_or(full))
        } else {
            Err(self.fail(
                field,
                format!(
                    "= \"{}\": no such file (looked for {}; relative paths start at the scene \
                     file's folder)",
                    p.display(),
                    full.display()
                ),
            ))
        }
    }

    fn robot(&self, robot: RobotFile) -> Result<RobotSpec, SceneError> {
        let urdf = self.existing_file("robot.urdf", &robot.urdf)?;
        for (i, v) in robot.base_translation.iter().enumerate() {
            self.finite(&format!("robot.base_translation[{i}]"), *v, "m")?;
        }
        let rotation = self.base_rotation(robot.base_rpy, robot.base_rotation_xyzw)?;
        let base_pose = Isometry3::from_parts(
            Translation3::from(nalgebra::Vector3::from(robot.base_translation)),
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
        Ok(RobotSpec {
            urdf,
            base_pose,
            joints,
        })
    }

    fn base_rotation(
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

    fn object(&self, object: ObjectFile) -> Result<ObjectSpec, SceneError> {
        Ok(ObjectSpec {
            mesh: self.existing_file("object.mesh", &object.mesh)?,
            size: self.positive("object.size", object.size, "m")?,
        })
    }

    fn sampling(&self, file: SamplingFile, object: &ObjectSpec) -> Result<Sampling, SceneError> {
        let radius = self.positive(
            "sampling.radius",
            file.radius.unwrap_or(DEFAULT_RADIUS),
            "m",
        )?;
        if radius > object.size {
            return Err(self.fail(
                "sampling.radius",
                format!(
                    "= {radius} m is larger than `object.size` = {} m: the object would get a \
                     single sample; use a radius well below the size, e.g. {}",
                    object.size,
                    DEFAULT_RADIUS.min(object.size / 20.0)
                ),
            ));
        }
        Ok(Sampling { radius })
    }

    fn kernel(&self, file: KernelFile) -> Result<Kernel, SceneError> {
        let alpha = self.positive("kernel.alpha", file.alpha.unwrap_or(DEFAULT_ALPHA), "m^2")?;
        let alpha_min = file
            .alpha_min
            .map(|a| self.positive("kernel.alpha_min", a, "m^2"))
            .transpose()?;
        if let Some(min) = alpha_min.filter(|&m| m > alpha) {
            return Err(self.fail(
                "kernel.alpha_min",
                format!(
                    "= {min} is larger than `kernel.alpha` = {alpha}: the continuation only \
                     shrinks alpha; set alpha_min <= alpha (equal switches it off)"
                ),
            ));
        }
        Ok(Kernel {
            alpha,
            alpha_min,
            alpha_shrink: self.open_unit(
                "kernel.alpha_shrink",
                file.alpha_shrink.unwrap_or(DEFAULT_ALPHA_SHRINK),
            )?,
            alpha_stage_iterations: file
                .alpha_stage_iterations
                .unwrap_or(DEFAULT_ALPHA_STAGE_ITERATIONS),
            method: match file.method {
                Some(name) => name.parse().map_err(|e: String| {
                    self.fail("kernel.method", format!("= \"{name}\": {e}"))
                })?,
                None => Method::Auto,
            },
            tolerance: {
                let tolerance = file.tolerance.unwrap_or(DEFAULT_TOLERANCE);
                check_tolerance(tolerance).map_err(|e| self.fail("kernel.tolerance", e))?;
                tolerance
            },
        })
    }

    fn barrier(&self, b: BarrierFile) -> Result<Barrier, SceneError> {
        Ok(Barrier {
            object_d0: b
                .object_d0
                .map(|d| self.positive("barrier.object_d0", d, "m"))
                .transpose()?,
            self_d0: self.positive("barrier.self_d0", b.self_d0.unwrap_or(DEFAULT_SELF_D0), "m")?,
            weight: self.positive(
                "barrier.weight",
                b.weight.unwrap_or(DEFAULT_BARRIER_WEIGHT),
                "",
            )?,
        })
    }

    fn wrench(&self, w: WrenchFile, object: &ObjectSpec) -> Result<Wrench, SceneError> {
        let friction = self.finite(
            "wrench.friction",
            w.friction.unwrap_or(DEFAULT_FRICTION),
            "",
        )?;
        if friction < 0.0 {
            return Err(self.fail(
                "wrench.friction",
                format!(
                    "= {friction} is negative: the friction coefficient mu must be >= 0 (0 = \
                     frictionless, 0.1 = the paper's default)"
                ),
            ));
        }
        let directions = w.directions.unwrap_or(DirectionSet::Sphere);
        let count = w.count.unwrap_or(DEFAULT_DIRECTION_COUNT);
        if directions == DirectionSet::Force98 && w.count.is_some_and(|c| c != 98) {
            return Err(self.fail(
                "wrench.count",
                format!(
                    "= {count} does not fit `wrench.directions = \"force98\"`, which has exactly \
                     98 directions: drop `count`, or use `directions = \"sphere\"`"
                ),
            ));
        }
        if directions == DirectionSet::Sphere && count < 12 {
            return Err(self.fail(
                "wrench.count",
                format!(
                    "= {count} is too small: Q_inf needs directions all over the 6-D wrench \
                     sphere; use at least 12 (the paper uses 128)"
                ),
            ));
        }
        Ok(Wrench {
            friction,
            directions,
            count: if directions == DirectionSet::Force98 {
                98
            } else {
                count
            },
            torque_length: self.positive(
                "wrench.torque_length",
                w.torque_length.unwrap_or(object.size / 2.0),
                "m",
            )?,
        })
    }

    fn solver(&self, s: SolverFile) -> Result<Solver, SceneError> {
        let d = Solver::default();
        let solver = Solver {
            max_iterations: s.max_iterations.unwrap_or(d.max_iterations),
            armijo: self.open_unit("solver.armijo", s.armijo.unwrap_or(d.armijo))?,
            backtrack: self.open_unit("solver.backtrack", s.backtrack.unwrap_or(d.backtrack))?,
            merit_gamma: self
                .open_unit("solver.merit_gamma", s.merit_gamma.unwrap_or(d.merit_gamma))?,
            tolerance: self.positive("solver.tolerance", s.tolerance.unwrap_or(d.tolerance), "")?,
            max_hessian_condition: self.positive(
                "solver.max_hessian_condition",
                s.max_hessian_condition.unwrap_or(d.max_hessian_condition),
                "",
            )?,
            max_step_translation: self.positive(
                "solver.max_step_translation",
                s.max_step_translation.unwrap_or(d.max_step_translation),
                "m",
            )?,
            max_step_rotation: self.positive(
                "solver.max_step_rotation",
                s.max_step_rotation.unwrap_or(d.max_step_rotation),
                "rad",
            )?,
            max_step_joint: self.positive(
                "solver.max_step_joint",
                s.max_step_joint.unwrap_or(d.max_step_joint),
                "rad or m",
            )?,
            contact_tolerance: self.positive(
                "solver.contact_tolerance",
                s.contact_tolerance.unwrap_or(d.contact_tolerance),
                "m",
            )?,
            stall_window: s.stall_window.unwrap_or(d.stall_window),
            stall_tolerance: self.positive(
                "solver.stall_tolerance",
                s.stall_tolerance.unwrap_or(d.stall_tolerance),
                "",
            )?,
        };
        if solver.max_hessian_condition < 1.0 {
            return Err(self.fail(
                "solver.max_hessian_condition",
                format!(
                    "= {} is below 1: a condition number is >= 1; the reference uses 1e5",
                    solver.max_hessian_condition
                ),
            ));
        }
        Ok(solver)
    }
}

impl Check<'_> {
    fn method(&self, name: Option<String>) -> Result<PlanMethod, SceneError> {
        match name {
            None => Ok(PlanMethod::default()),
            Some(name) => name
                .parse()
                .map_err(|e: String| self.fail("method", format!("= \"{name}\": {e}"))),
        }
    }

    fn anneal(&self, a: AnnealFile) -> Result<AnnealSpec, SceneError> {
        let d = AnnealSpec::default();
        let states = a.states.unwrap_or(d.states);
        if states == 0 {
            return Err(self.fail(
                "anneal.states",
                format!(
                    "= 0: the annealing needs at least 1 state (default {})",
                    d.states
                ),
            ));
        }
        Ok(AnnealSpec {
            states,
            initial_temperature: self.positive(
                "anneal.initial_temperature",
                a.initial_temperature.unwrap_or(d.initial_temperature),
                "",
            )?,
            cooling: self.open_unit("anneal.cooling", a.cooling.unwrap_or(d.cooling))?,
            step_translation: self.positive(
                "anneal.step_translation",
                a.step_translation.unwrap_or(d.step_translation),
                "m",
            )?,
            step_rotation: self.positive(
                "anneal.step_rotation",
                a.step_rotation.unwrap_or(d.step_rotation),
                "rad",
            )?,
            step_posture: self.positive(
                "anneal.step_posture",
                a.step_posture.unwrap_or(d.step_posture),
                "rad or m",
            )?,
        })
    }

    fn refine(&self, r: RefineFile) -> Result<RefineSpec, SceneError> {
        let d = RefineSpec::default();
        Ok(RefineSpec {
            states: r.states.unwrap_or(d.states),
            step_translation: self.positive(
                "refine.step_translation",
                r.step_translation.unwrap_or(d.step_translation),
                "m",
            )?,
            step_rotation: self.positive(
                "refine.step_rotation",
                r.step_rotation.unwrap_or(d.step_rotation),
                "rad",
            )?,
            step_posture: self.positive(
                "refine.step_posture",
                r.step_posture.unwrap_or(d.step_posture),
                "rad or m",
            )?,
        })
    }

    fn closing(&self, c: ClosingFile) -> Result<ClosingSpec, SceneError> {
        Ok(ClosingSpec {
            enabled: c.enabled.unwrap_or(true),
            step: self.positive(
                "closing.step",
                c.step.unwrap_or(DEFAULT_CLOSING_STEP),
                "rad or m",
            )?,
            contact_gap: self.positive(
                "closing.contact_gap",
                c.contact_gap.unwrap_or(DEFAULT_CLOSING_GAP),
                "m",
            )?,
            keep_best: c.keep_best.unwrap_or(true),
        })
    }

    fn search(&self, s: SearchFile) -> Result<SearchSpec, SceneError> {
        let approaches = s.approaches.unwrap_or(DEFAULT_APPROACHES);
        if !(1..=MAX_APPROACHES).contains(&approaches) {
            return Err(self.fail(
                "search.approaches",
                format!(
                    "= {approaches}: give a whole number from 1 (the scene's pose only) to \
                     {MAX_APPROACHES}"
                ),
            ));
        }
        Ok(SearchSpec {
            approaches,
            exhaustive: s.exhaustive.unwrap_or(false),
        })
    }

    fn evaluation(&self, e: EvaluationFile) -> Result<EvaluationSpec, SceneError> {
        let friction = e.friction.unwrap_or(DEFAULT_EVALUATION_FRICTION);
        if !(friction.is_finite() && friction >= 0.0) {
            return Err(self.fail(
                "evaluation.friction",
                format!("= {friction} must be a finite number >= 0 (0.5: rubber on plastic)"),
            ));
        }
        Ok(EvaluationSpec {
            friction,
            density: self.positive(
                "evaluation.density",
                e.density.unwrap_or(DEFAULT_DENSITY),
                "kg/m^3",
            )?,
        })
    }
}

fn unit_suffix(unit: &str) -> String {
    if unit.is_empty() {
        String::new()
    } else {
        format!(" (in {unit})")
    }
}
