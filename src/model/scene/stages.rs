//! The stages after the SQP and how they judge: `[closing]`, `[search]`, `[refine]` and
//! `[evaluation]`.

use serde::Deserialize;

use super::check::{Check, SceneError};

/// Default closing step, rad.
pub const DEFAULT_CLOSING_STEP: f64 = 0.02;
/// Default closing contact gap, m.
pub const DEFAULT_CLOSING_GAP: f64 = 2e-4;
/// Default friction of the evaluation.
pub const DEFAULT_EVALUATION_FRICTION: f64 = 0.5;
/// Default object density of the evaluation, kg/m^3 (a light plastic or wood object).
pub const DEFAULT_DENSITY: f64 = 500.0;
/// The number of approaches the multi-start search knows (`plan::approach` makes them: the
/// scene's pose, its rolls and the other sides).
pub const MAX_APPROACHES: usize = 9;

/// The most states the refinement may try (`refine.states`, `--refine-states`): a state
/// costs a closing and an evaluation, 0.05 to 0.3 s, so this is at most about an hour.
pub const MAX_REFINE_STATES: usize = 10_000;

/// Default number of approaches: all of them (the search stops at the first grasp that is enough).
pub const DEFAULT_APPROACHES: usize = MAX_APPROACHES;

/// The closing stage after the SQP (`plan::closing`).
#[derive(Clone, Debug, PartialEq)]
pub struct ClosingSpec {
    pub enabled: bool,
    /// Largest joint step per round, rad or m.
    pub step: f64,
    /// A finger stops within this distance of the object, m.
    pub contact_gap: f64,
    /// Close the fingers at the end of every alpha stage too and keep the grasp the
    /// evaluation judges best (`plan::selection`).
    pub keep_best: bool,
    /// With `keep_best`: end the SQP before the last alpha once the judged stage ends say the
    /// rest would not change the outcome (`plan::selection::continuation_done`).
    pub stop_early: bool,
}

/// The multi-start search of the SQP planners (`plan::approach`).
#[derive(Clone, Debug, PartialEq)]
pub struct SearchSpec {
    /// How many approaches to plan from at most, the scene's pose first; the next is tried only
    /// while no grasp so far is enough (`judge::Judgement::is_enough`), unless
    /// `exhaustive`. 1: the scene's pose only.
    pub approaches: usize,
    /// Plan from every one of the `approaches` and keep the best grasp, instead of stopping at
    /// the first that is enough: more time for a better planned grasp.
    pub exhaustive: bool,
}

/// The refinement stage after every method (`plan::refine`): a fixed budget of states about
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

/// How a planned grasp is judged (`judge`): the physical contact and object the
/// hold test assumes, independent of the planner's own model.
#[derive(Clone, Debug, PartialEq)]
pub struct EvaluationSpec {
    /// Coulomb friction coefficient of the real contacts (rubber-coated fingers on a hard
    /// object: about 0.5; the planner's `wrench.friction` may be more conservative).
    pub friction: f64,
    /// Density of the object, kg/m^3: its mass is density x mesh volume.
    pub density: f64,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub(super) struct ClosingFile {
    enabled: Option<bool>,
    step: Option<f64>,
    contact_gap: Option<f64>,
    keep_best: Option<bool>,
    stop_early: Option<bool>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub(super) struct SearchFile {
    approaches: Option<usize>,
    exhaustive: Option<bool>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub(super) struct RefineFile {
    states: Option<usize>,
    step_translation: Option<f64>,
    step_rotation: Option<f64>,
    step_posture: Option<f64>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub(super) struct EvaluationFile {
    friction: Option<f64>,
    density: Option<f64>,
}

impl Check<'_> {
    pub(super) fn closing(&self, c: ClosingFile) -> Result<ClosingSpec, SceneError> {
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
            stop_early: c.stop_early.unwrap_or(true),
        })
    }

    pub(super) fn search(&self, s: SearchFile) -> Result<SearchSpec, SceneError> {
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

    pub(super) fn refine(&self, r: RefineFile) -> Result<RefineSpec, SceneError> {
        let d = RefineSpec::default();
        Ok(RefineSpec {
            states: self.count(
                "refine.states",
                r.states.unwrap_or(d.states),
                0..=MAX_REFINE_STATES,
                "a bound on the refinement's time; 0 switches it off",
            )?,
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

    pub(super) fn evaluation(&self, e: EvaluationFile) -> Result<EvaluationSpec, SceneError> {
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
