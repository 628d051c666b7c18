//! The scene file (`scene.toml`): which hand, which object, and every parameter of a run.
//!
//! A scene is parsed strictly (unknown keys and wrong types are errors), then validated field by
//! field; every error names the file, the field and what is allowed. Relative paths resolve
//! against the folder of the scene file. Defaults are the paper's (see `DESIGN.md`).
//!
//! One file per section: its validated type, what serde reads of it, and its check.

mod barrier;
mod check;
mod kernel;
mod method;
mod object;
mod robot;
mod solver;
mod stages;
mod wrench;

use std::path::{Path, PathBuf};

use serde::Deserialize;

use barrier::BarrierFile;
pub use barrier::{Barrier, DEFAULT_BARRIER_WEIGHT, DEFAULT_OBJECT_D0, DEFAULT_SELF_D0};
use check::Check;
pub use check::SceneError;
use kernel::KernelFile;
pub use kernel::{
    check_tolerance, Kernel, KernelMethod, ToleranceError, UnknownKernelMethod, DEFAULT_ALPHA,
    DEFAULT_ALPHA_MIN_PER_R2, DEFAULT_ALPHA_SHRINK, DEFAULT_ALPHA_STAGE_ITERATIONS,
    DEFAULT_TOLERANCE, TOLERANCE_RANGE,
};
use method::AnnealFile;
pub use method::{AnnealSpec, PlanMethod, UnknownPlanMethod, MAX_ANNEAL_STATES};
use object::{ObjectFile, SamplingFile};
pub use object::{ObjectSpec, Sampling, DEFAULT_RADIUS};
use robot::RobotFile;
pub use robot::{Placement, RobotSpec};
use solver::SolverFile;
pub use solver::{Solver, MAX_ITERATIONS};
use stages::{ClosingFile, EvaluationFile, RefineFile, SearchFile};
pub use stages::{
    ClosingSpec, EvaluationSpec, RefineSpec, SearchSpec, DEFAULT_APPROACHES, DEFAULT_CLOSING_GAP,
    DEFAULT_CLOSING_STEP, DEFAULT_DENSITY, DEFAULT_EVALUATION_FRICTION, MAX_APPROACHES,
    MAX_REFINE_STATES,
};
use wrench::WrenchFile;
pub use wrench::{
    DirectionSet, Wrench, DEFAULT_DIRECTION_COUNT, DEFAULT_FRICTION, MAX_DIRECTION_COUNT,
    MIN_DIRECTION_COUNT,
};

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
    /// The multi-start search over approach directions (`[search]`, `plan::approach`).
    pub search: SearchSpec,
    /// Which planner makes the grasp (`method`).
    pub method: PlanMethod,
    /// The annealing's budget and steps (`[anneal]`, used by `method = "anneal"`).
    pub anneal: AnnealSpec,
    /// The local search about the planned grasp (`[refine]`, `plan::refine`), after every
    /// method.
    pub refine: RefineSpec,
    /// Seed of every random choice (Poisson-disk sampling, the annealing's moves): same scene
    /// and seed, same result.
    pub seed: u64,
}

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
            solver: check.solver(file.solver, &object)?,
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
