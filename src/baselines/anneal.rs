//! The GraspIt!-style baseline of the paper's Table III (`method = "anneal"`): simulated
//! annealing over the base pose and a low-dimensional posture space (eigengrasps,
//! [`PostureSpace`]), on Q1.
//!
//! A state is a pre-grasp: a base pose and posture amplitudes. It is judged as GraspIt!'s
//! auto-grasp quality energy judges it: the posture is applied, a pre-grasp that penetrates
//! the object or collides with itself (the exact checks of [`Closer::is_free`]) is rejected,
//! the fingers close onto the object ([`Closer`], the closing stage of every plan, at a step of
//! at least [`SEARCH_CLOSING_STEP`]; also when `closing.enabled` is false, since closing is part
//! of what a state is), and the closed grasp gets the energy
//!
//! `E = dbar / L - QUALITY_WEIGHT * Q1`,
//!
//! with `Q1` the Ferrari-Canny metric of its contact set on the exact mesh ([`crate::judge`],
//! at the evaluation's friction; a coarser contact rule than the final evaluation's, see
//! [`SEARCH_MAX_CONTACTS`]) and `dbar` the mean distance (m) of the link hulls to the object
//! after closing, over `L = wrench.torque_length`. The guide term `dbar / L` plays the part of
//! GraspIt!'s virtual-contact distance term (its `GuidedAutoGraspQualityEnergy`): without it
//! the energy would be flat at `Q1 = 0`, which is most of the space, and the search a random
//! walk. `Q1` of a good grasp (0.05 to 0.5, times [`QUALITY_WEIGHT`]) outweighs the guide's
//! variations between good states (0.01 to 0.1).
//!
//! The schedule is fixed ([`crate::model::scene::AnnealSpec`]): `states` states (the start, then one
//! proposal per step), temperature `T_k = initial_temperature * cooling^k`; a proposal moves
//! the current pre-grasp by Gaussian steps of standard deviation `step_* * sqrt(T_k / T_0)`
//! (base translation in the world frame, base rotation as a world-frame rotation vector, each
//! amplitude) and is accepted by the Metropolis rule. The best closed grasp is the result.
//! The moves are drawn from `ChaCha8Rng` seeded with the scene's `seed`: the same scene and
//! seed give the same grasp, bit for bit.
//!
//! Every accepted state is reported as an [`Iterate`](crate::plan::iterate::Iterate): its
//! closed grasp, with `merit` the energy, `step` the move scale `sqrt(T_k / T_0)` and `rho` the
//! temperature; Q_inf is not computed per state (`NaN`), only at the end ([`Annealing`]).

use crate::model::robot::posture::{PostureError, PostureSpace};

use std::time::{Duration, Instant};

use nalgebra::{Isometry3, Point3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::judge::contacts::{contact_set, ContactRule};
use crate::judge::mass::ObjectMass;
use crate::judge::q1::q1;
use crate::model::kinematics::{link_poses, Configuration};
use crate::model::scene::AnnealSpec;
use crate::plan::closing::{Closer, ClosingSettings, DofClosing};
use crate::plan::control::Control;
use crate::plan::observer::Observer;
use crate::plan::outcome::{Outcome, Status};
use crate::plan::pipeline::{self, Driver, PlanError};
use crate::plan::refine::{base_move, closed_iterate};
use crate::plan::selection::Judge as StageJudge;
use crate::plan::setup::Setup;
use crate::util::rng::normal;

/// Weight of Q1 against the guide term in the energy.
pub const QUALITY_WEIGHT: f64 = 10.0;
/// The search's contact sets have at most this many contacts (the final evaluation: 48) and
/// its friction cones [`SEARCH_CONE_EDGES`] edges (the final evaluation: 8), so a state's Q1
/// costs milliseconds, not a second; the result is judged by the full evaluation.
pub const SEARCH_MAX_CONTACTS: usize = 16;
pub const SEARCH_CONE_EDGES: usize = 4;
/// The closing step of the search, rad or m (at least; the scene's `closing.step` when larger):
/// a finger still stops within `closing.contact_gap` of the object (the last step is bisected),
/// but in a fifth of the rounds of the default 0.02. A link moves at most about 1.2 cm per step
/// at a Barrett fingertip, less than a link's thickness, so it cannot pass through a wall.
pub const SEARCH_CLOSING_STEP: f64 = 0.1;

/// A judged pre-grasp.
#[derive(Clone, Debug)]
struct State {
    base: Isometry3<f64>,
    amplitudes: Vec<f64>,
    /// The grasp after closing, what each joint did and in how many rounds.
    closed: Configuration,
    closing: Vec<DofClosing>,
    closing_rounds: usize,
    q1: f64,
    energy: f64,
    /// The smallest link-to-object distance of the closed grasp, m.
    closest: f64,
}

/// What judges a pre-grasp.
struct Judge<'a> {
    setup: &'a Setup,
    closer: Closer<'a>,
    space: PostureSpace,
    rule: ContactRule,
    /// Q1's reference point: the object's centre of mass (the origin for a mesh without volume).
    centre: Point3<f64>,
}

impl Judge<'_> {
    /// The state of the pre-grasp `(base, amplitudes)`, or `None` when it collides.
    fn judge(&self, base: Isometry3<f64>, amplitudes: Vec<f64>) -> Option<State> {
        let robot = &self.setup.robot;
        let pre = Configuration {
            base,
            q: self.space.posture(robot, &amplitudes),
        };
        if !self.closer.is_free(&pre) {
            return None;
        }
        let mut closing_rounds = 0;
        let (closed, closing) = self.closer.close(&pre, &mut |_| closing_rounds += 1);
        let poses = link_poses(robot, &closed);
        let distances: Vec<f64> = robot
            .links
            .iter()
            .zip(&poses)
            .filter_map(|(link, pose)| {
                let hull = link.hull.as_ref()?;
                Some(self.setup.object_shape.distance(hull, pose))
            })
            .collect();
        let mean_distance = distances.iter().sum::<f64>() / distances.len().max(1) as f64;
        let scene = &self.setup.scene;
        // A contact set or hull that cannot be computed counts as no grasp (Q1 = 0).
        let q1 = contact_set(robot, &poses, &self.setup.object.mesh, &self.rule)
            .ok()
            .and_then(|set| {
                q1(
                    &set.contacts,
                    &self.centre,
                    scene.evaluation.friction,
                    SEARCH_CONE_EDGES,
                    scene.wrench.torque_length,
                )
                .ok()
            })
            .unwrap_or(0.0);
        Some(State {
            base,
            amplitudes,
            closed,
            closing,
            closing_rounds,
            q1,
            energy: mean_distance / scene.wrench.torque_length - QUALITY_WEIGHT * q1,
            closest: distances.iter().copied().fold(f64::INFINITY, f64::min),
        })
    }
}

/// A proposal from the pre-grasp of `state`: Gaussian steps of the spec's sizes times `scale`.
fn neighbour(
    base: &Isometry3<f64>,
    amplitudes: &[f64],
    spec: &AnnealSpec,
    scale: f64,
    rng: &mut ChaCha8Rng,
) -> (Isometry3<f64>, Vec<f64>) {
    let delta = base_move(
        spec.step_translation * scale,
        spec.step_rotation * scale,
        &std::array::from_fn(|_| normal(rng)),
    );
    let moved = Configuration {
        base: *base,
        q: Vec::new(),
    }
    .step(&delta)
    .base;
    let amplitudes = amplitudes
        .iter()
        .map(|a| a + spec.step_posture * scale * normal(rng))
        .collect();
    (moved, amplitudes)
}

/// The annealing baseline as a planner ([`run`]); Q_inf is measured at its start and result
/// ([`pipeline::measure_q_inf`]) so the methods compare.
pub struct Annealing;

impl Driver for Annealing {
    fn plan(
        &self,
        setup: &Setup,
        _judge: StageJudge,
        control: &Control,
        observer: &mut dyn Observer,
    ) -> Result<Outcome, PlanError> {
        let mut outcome = run(setup, control, observer)?;
        pipeline::measure_q_inf(setup, &mut outcome);
        Ok(outcome)
    }
}

/// Anneals `setup` (see the module documentation); `control`'s stop ends it after the current state and
/// `observer` sees every accepted state. Only the posture file can make it fail to start.
pub fn run(
    setup: &Setup,
    control: &Control,
    observer: &mut dyn Observer,
) -> Result<Outcome, PostureError> {
    let clock = Instant::now();
    let spec = &setup.scene.anneal;
    let robot = &setup.robot;
    let pairs = &setup.meeting_pairs;
    let closing = ClosingSettings {
        step: setup.scene.closing.step.max(SEARCH_CLOSING_STEP),
        ..ClosingSettings::of(&setup.scene.closing)
    };
    let judge = Judge {
        setup,
        closer: Closer::new(robot, &setup.object_shape, pairs, closing),
        space: PostureSpace::for_robot(robot)?,
        rule: ContactRule {
            max_contacts: SEARCH_MAX_CONTACTS,
            ..ContactRule::with_tolerance(setup.scene.solver.contact_tolerance)
        },
        centre: ObjectMass::of(&setup.object).map_or(Point3::origin(), |m| m.centre),
    };
    let mut rng = ChaCha8Rng::seed_from_u64(setup.scene.seed);
    let start = judge.space.amplitudes(&setup.initial.q);
    let mut current = (setup.initial.base, start.clone(), f64::INFINITY);
    let mut best: Option<State> = None;
    let mut status = Status::MaxIterations;
    let mut tried = 0;
    for k in 0..spec.states {
        if control.stopped() {
            status = Status::Interrupted;
            break;
        }
        let temperature = spec.initial_temperature * spec.cooling.powi(k as i32);
        let scale = (temperature / spec.initial_temperature).sqrt();
        let (base, amplitudes) = if k == 0 {
            (setup.initial.base, start.clone())
        } else {
            neighbour(&current.0, &current.1, spec, scale, &mut rng)
        };
        tried += 1;
        let Some(state) = judge.judge(base, amplitudes) else {
            continue;
        };
        let worse = state.energy - current.2;
        if worse > 0.0 && rng.random::<f64>() >= (-worse / temperature).exp() {
            continue;
        }
        current = (state.base, state.amplitudes.clone(), state.energy);
        let mut notes = Vec::new();
        if best.as_ref().is_none_or(|b| state.energy < b.energy) {
            notes.push(format!(
                "state {k}: best so far, energy {:.4}, Q1 {:.4}",
                state.energy, state.q1
            ));
            best = Some(state.clone());
        }
        observer.observe(&closed_iterate(
            setup,
            &state.closed,
            k + 1,
            state.energy,
            scale,
            temperature,
            Some(state.closest),
            notes,
        ));
    }
    Ok(outcome(setup, best, status, tried, clock.elapsed()))
}

/// The outcome of the best state; the Q_inf fields are left for the caller to measure.
fn outcome(
    setup: &Setup,
    best: Option<State>,
    status: Status,
    tried: usize,
    total_time: Duration,
) -> Outcome {
    let (status, configuration, closing, closing_rounds) = match best {
        Some(b) => (status, b.closed, b.closing, b.closing_rounds),
        None => (
            Status::Failed(format!(
                "none of the {tried} states tried was free of collision"
            )),
            setup.initial.clone(),
            Vec::new(),
            0,
        ),
    };
    Outcome {
        status,
        iterations: tried,
        initial: setup.initial.clone(),
        configuration,
        q_inf_initial: f64::NAN,
        q_inf_final: f64::NAN,
        q_inf_final_alpha: f64::NAN,
        alpha_final: setup.scene.alpha_min(),
        kernel_method: "anneal".into(),
        kernel_stages: Vec::new(),
        closing,
        closing_rounds,
        // The search keeps its best state itself; there are no stage ends to choose from.
        candidates: Vec::new(),
        chosen: None,
        // The annealing is a global search of its own.
        approaches: Vec::new(),
        chosen_approach: None,
        scouted: 0,
        refinement: None,
        total_time,
        kernel_time: Duration::ZERO,
        phases: Default::default(),
    }
}
