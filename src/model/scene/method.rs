//! `method` and `[anneal]`: which planner makes the grasp, and the annealing baseline's budget.

use serde::Deserialize;

use super::check::{Check, SceneError};

/// The planner of a run: the paper's IPCC or one of the two baselines of its comparison
/// (Sec. VI, "Comparisons", Table III).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum PlanMethod {
    /// The paper's method: the SQP on Q_inf (`ipcc::problem::QInf`).
    #[default]
    Ipcc,
    /// The same SQP with the closeness energy in place of Q_inf
    /// (`baselines::closeness`).
    Closeness,
    /// GraspIt!'s approach: simulated annealing on Q1 over eigengrasps and the base pose
    /// (`baselines::anneal`).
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

/// A planner name that is none of [`PlanMethod::ALL`].
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error(
    "unknown method `{0}`: use one of {names}",
    names = PlanMethod::ALL.map(PlanMethod::name).join(", ")
)]
pub struct UnknownPlanMethod(pub String);

impl std::str::FromStr for PlanMethod {
    type Err = UnknownPlanMethod;

    /// A method by name, or an error listing the valid names.
    fn from_str(name: &str) -> Result<PlanMethod, UnknownPlanMethod> {
        PlanMethod::ALL
            .into_iter()
            .find(|m| m.name() == name)
            .ok_or_else(|| UnknownPlanMethod(name.to_string()))
    }
}

/// The most states the annealing may try (`anneal.states`): a state costs 0.5 to 1 s, so this
/// is at most about three hours.
pub const MAX_ANNEAL_STATES: usize = 10_000;

/// The simulated annealing of `method = "anneal"` (`baselines::anneal`): a fixed budget of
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

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub(super) struct AnnealFile {
    states: Option<usize>,
    initial_temperature: Option<f64>,
    cooling: Option<f64>,
    step_translation: Option<f64>,
    step_rotation: Option<f64>,
    step_posture: Option<f64>,
}

impl Check<'_> {
    pub(super) fn method(&self, name: Option<String>) -> Result<PlanMethod, SceneError> {
        match name {
            None => Ok(PlanMethod::default()),
            Some(name) => name
                .parse()
                .map_err(|e: UnknownPlanMethod| self.fail("method", format!("= \"{name}\": {e}"))),
        }
    }

    pub(super) fn anneal(&self, a: AnnealFile) -> Result<AnnealSpec, SceneError> {
        let d = AnnealSpec::default();
        let states = self.count(
            "anneal.states",
            a.states.unwrap_or(d.states),
            1..=MAX_ANNEAL_STATES,
            "a bound on the annealing's time",
        )?;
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
}
