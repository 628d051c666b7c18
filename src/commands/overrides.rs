//! The flags that win over a scene's values, for tuning, and loading a scene with them.

use std::path::Path;

use super::Error;
use crate::model::scene::{KernelMethod, PlanMethod, Scene};
use crate::plan::setup::Setup;

/// Command-line values that win over the scene's, for tuning.
#[derive(clap::Args, Debug, Default, Clone, PartialEq)]
pub struct Overrides {
    /// SQP iteration limit (overrides `solver.max_iterations`).
    #[arg(long = "max-iters")]
    pub max_iterations: Option<usize>,
    /// Initial kernel width alpha in m^2 (overrides `kernel.alpha`; the continuation never
    /// goes above it).
    #[arg(long, allow_negative_numbers = true)]
    pub alpha: Option<f64>,
    /// Poisson-disk radius in m (overrides `sampling.radius`).
    #[arg(long, allow_negative_numbers = true)]
    pub radius: Option<f64>,
    /// Random seed (overrides `seed`).
    #[arg(long)]
    pub seed: Option<u64>,
    /// How the kernel sums are computed: auto, brute, grid, fgt or hybrid (overrides
    /// `kernel.method`).
    #[arg(long = "kernel", value_name = "METHOD")]
    pub kernel: Option<KernelMethod>,
    /// The planner: ipcc, closeness or anneal (overrides `method`).
    #[arg(long = "method", value_name = "NAME")]
    pub method: Option<PlanMethod>,
    /// States of the refinement after the plan, 0 for none (overrides `refine.states`).
    #[arg(long = "refine-states", value_name = "N")]
    pub refine_states: Option<usize>,
    /// Plan from every approach of the search and keep the best grasp, instead of stopping at
    /// the first that is enough (sets `search.exhaustive`).
    #[arg(long = "search-all")]
    pub search_all: bool,
}

/// A command-line value that cannot be used.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{flag} {value}: give a finite value > 0 in {unit}")]
pub struct OverrideError {
    pub flag: &'static str,
    pub value: f64,
    pub unit: &'static str,
}

/// `value` if it is finite and positive, else the error naming the flag and its unit.
pub fn positive_flag(
    flag: &'static str,
    value: f64,
    unit: &'static str,
) -> Result<f64, OverrideError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(OverrideError { flag, value, unit })
    }
}

impl Overrides {
    /// Applies the overrides to a loaded scene; a bad value is an error naming the flag.
    pub fn apply(&self, scene: &mut Scene) -> Result<(), OverrideError> {
        let positive = positive_flag;
        if let Some(n) = self.max_iterations {
            scene.solver.max_iterations = n;
        }
        if let Some(a) = self.alpha {
            scene.kernel.alpha = positive("--alpha", a, "m^2")?;
        }
        if let Some(r) = self.radius {
            scene.sampling.radius = positive("--radius", r, "m")?;
        }
        if let Some(s) = self.seed {
            scene.seed = s;
        }
        if let Some(method) = self.kernel {
            scene.kernel.method = method;
        }
        if let Some(method) = self.method {
            scene.method = method;
        }
        if let Some(states) = self.refine_states {
            scene.refine.states = states;
        }
        if self.search_all {
            scene.search.exhaustive = true;
        }
        Ok(())
    }
}

/// Loads and prepares the scene file `path` with the overrides applied.
pub fn load(path: &Path, overrides: &Overrides) -> Result<Setup, Error> {
    let mut scene = Scene::load(path)?;
    overrides.apply(&mut scene)?;
    Ok(Setup::load(scene)?)
}
