//! The flags that win over a scene's values, for tuning, and loading a scene with them.

use std::path::Path;

use super::Error;
use crate::model::scene::{KernelMethod, PlanMethod, Scene, MAX_ITERATIONS, MAX_REFINE_STATES};
use crate::plan::memory::{MemoryBudget, DEFAULT_MEMORY_BUDGET_GIB};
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
    /// The planner alone, as the paper runs it: from the scene's pose only
    /// (`search.approaches = 1`), no closing stage and so no stage-end selection
    /// (`closing.enabled = false`), no refinement (`refine.states = 0`). The annealing closes
    /// the fingers in every state as part of its method; it only loses the refinement.
    #[arg(long = "raw", conflicts_with_all = ["search_all", "refine_states"])]
    pub raw: bool,
    /// The memory one plan may take, GiB (default 8; a batch shares it among its --jobs): a
    /// scene whose samples, support table or meshes would take more is refused before they
    /// are allocated.
    #[arg(
        long = "memory-budget",
        value_name = "GIB",
        allow_negative_numbers = true
    )]
    pub memory_budget: Option<f64>,
}

/// A command-line value that cannot be used.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum OverrideError {
    #[error("{flag} {value}: give a finite value > 0 in {unit}")]
    NotPositive {
        flag: &'static str,
        value: f64,
        unit: &'static str,
    },
    #[error("--raw runs the planner alone: it cannot be combined with {flag}")]
    NotRaw { flag: &'static str },
    #[error("{flag} {value}: give a whole number from {min} to {max} ({why})")]
    OutOfRange {
        flag: &'static str,
        value: usize,
        min: usize,
        max: usize,
        why: &'static str,
    },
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
        Err(OverrideError::NotPositive { flag, value, unit })
    }
}

/// `value` if it lies in `min..=max`, else the error naming the flag, the range and `why`.
pub fn count_flag(
    flag: &'static str,
    value: usize,
    (min, max): (usize, usize),
    why: &'static str,
) -> Result<usize, OverrideError> {
    if (min..=max).contains(&value) {
        Ok(value)
    } else {
        Err(OverrideError::OutOfRange {
            flag,
            value,
            min,
            max,
            why,
        })
    }
}

impl Overrides {
    /// The flags that give these values, for another grasp-viz to run with (`bench grasp
    /// --against`); floats in Rust's shortest round-trip form, so they parse back to the bit.
    pub fn to_args(&self) -> Vec<String> {
        let mut args = Vec::new();
        let mut flag = |name: &str, value: Option<String>| {
            if let Some(value) = value {
                args.extend([name.to_string(), value]);
            }
        };
        flag("--max-iters", self.max_iterations.map(|n| n.to_string()));
        flag("--alpha", self.alpha.map(|a| a.to_string()));
        flag("--radius", self.radius.map(|r| r.to_string()));
        flag("--seed", self.seed.map(|s| s.to_string()));
        flag("--kernel", self.kernel.map(|k| k.name().to_string()));
        flag("--method", self.method.map(|m| m.name().to_string()));
        flag("--refine-states", self.refine_states.map(|n| n.to_string()));
        flag("--memory-budget", self.memory_budget.map(|g| g.to_string()));
        if self.search_all {
            args.push("--search-all".to_string());
        }
        if self.raw {
            args.push("--raw".to_string());
        }
        args
    }

    /// Checks every value against its range; a batch or sweep checks before its first plan,
    /// not once per scene.
    pub fn check(&self) -> Result<(), OverrideError> {
        self.memory_budget()?;
        if let Some(n) = self.max_iterations {
            let why = "a bound on the planning time";
            count_flag("--max-iters", n, (0, MAX_ITERATIONS), why)?;
        }
        if let Some(a) = self.alpha {
            positive_flag("--alpha", a, "m^2")?;
        }
        if let Some(r) = self.radius {
            positive_flag("--radius", r, "m")?;
        }
        if let Some(states) = self.refine_states {
            let why = "a bound on the refinement's time; 0 switches it off";
            count_flag("--refine-states", states, (0, MAX_REFINE_STATES), why)?;
        }
        // The command line refuses these together; a caller building overrides may not.
        let pipeline = [
            (self.search_all, "--search-all"),
            (self.refine_states.is_some(), "--refine-states"),
        ];
        match pipeline.iter().find(|&&(set, _)| set && self.raw) {
            Some(&(_, flag)) => Err(OverrideError::NotRaw { flag }),
            None => Ok(()),
        }
    }

    /// The memory budget of one plan ([`MemoryBudget`], `--memory-budget`).
    pub fn memory_budget(&self) -> Result<MemoryBudget, OverrideError> {
        let gib = match self.memory_budget {
            Some(g) => positive_flag("--memory-budget", g, "GiB")?,
            None => DEFAULT_MEMORY_BUDGET_GIB,
        };
        Ok(MemoryBudget::gib(gib))
    }

    /// Applies the overrides to a loaded scene; a bad value is an error naming the flag.
    pub fn apply(&self, scene: &mut Scene) -> Result<(), OverrideError> {
        self.check()?;
        if let Some(n) = self.max_iterations {
            scene.solver.max_iterations = n;
        }
        if let Some(a) = self.alpha {
            scene.kernel.alpha = a;
        }
        if let Some(r) = self.radius {
            scene.sampling.radius = r;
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
        if self.raw {
            scene.search.approaches = 1;
            scene.closing.enabled = false;
            scene.refine.states = 0;
        }
        Ok(())
    }
}

/// Loads and prepares the scene file `path` with the overrides applied, within the
/// `--memory-budget` shared by `plans_at_once` plans.
pub fn load(path: &Path, overrides: &Overrides, plans_at_once: usize) -> Result<Setup, Error> {
    let mut scene = Scene::load(path)?;
    overrides.apply(&mut scene)?;
    let budget = overrides.memory_budget()?.share(plans_at_once);
    Ok(Setup::load_within(scene, budget)?)
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser;

    #[derive(Parser)]
    struct Flags {
        #[command(flatten)]
        overrides: Overrides,
    }

    #[test]
    fn the_flags_of_overrides_parse_back_to_them() {
        let overrides = Overrides {
            max_iterations: Some(40),
            alpha: Some(2.5e-4 + 1e-19),
            radius: Some(0.007),
            seed: Some(3),
            kernel: Some(KernelMethod::Grid),
            method: Some(PlanMethod::Closeness),
            refine_states: Some(0),
            search_all: true,
            raw: false,
            memory_budget: Some(1.5),
        };
        let args = std::iter::once("x".to_string()).chain(overrides.to_args());
        assert_eq!(Flags::parse_from(args).overrides, overrides);
        assert!(Overrides::default().to_args().is_empty());
        let raw = Overrides {
            raw: true,
            ..Overrides::default()
        };
        let args = std::iter::once("x".to_string()).chain(raw.to_args());
        assert_eq!(Flags::parse_from(args).overrides, raw);
    }

    #[test]
    fn raw_runs_the_planner_alone_and_refuses_the_pipelines_flags() {
        let raw = Overrides {
            raw: true,
            ..Overrides::default()
        };
        let mut scene =
            Scene::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/barrett_mug.toml"))
                .unwrap();
        raw.apply(&mut scene).unwrap();
        assert_eq!(scene.search.approaches, 1);
        assert!(!scene.closing.enabled);
        assert_eq!(scene.refine.states, 0);
        for (extra, flag) in [
            ("--search-all", "--search-all"),
            ("--refine-states=4", "--refine-states"),
        ] {
            let args = ["x", "--raw", extra];
            assert!(
                Flags::try_parse_from(args).is_err(),
                "{flag} with --raw parsed"
            );
        }
        let both = Overrides {
            search_all: true,
            ..raw.clone()
        };
        assert_eq!(
            both.check(),
            Err(OverrideError::NotRaw {
                flag: "--search-all"
            })
        );
    }
}
