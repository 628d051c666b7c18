//! The refinement stage: a local search about the planned grasp for one that ranks higher by
//! the plan's own judge ([`Judgement::better_than`]: directions held, form closure, envelopment,
//! weight carried, then the Ferrari-Canny Q1).
//!
//! The planners end on a closed grasp that their own objective rates: IPCC's Q_inf of the
//! kernel integral (Eq. 6), the closeness energy, or annealed Q1 on a coarse contact set. None
//! of these is the exact-mesh Q1 the grasp is measured by, and a grasp a few millimetres away
//! can rank higher by it. Each state of the search starts from the pre-grasp that the closing
//! of the current grasp started from (collision-free), moves it by a Gaussian step (the base
//! by a world-frame translation and rotation vector, every closing joint open by the magnitude
//! of a step, every other joint either way), shortened by bisection where it would bring a
//! link within half the contact gap of the object (so a move into the object seats the palm
//! against it, as the closing seats the fingers), closes the fingers again ([`Closer`]) and is
//! judged. A state that ranks higher than the current grasp replaces it, and the next state
//! starts from it: a greedy walk, so the kept grasp ranks at least as high as the planned one.
//! Every grasp the search visits is collision-free by the exact check.
//!
//! The same stage follows every planner (IPCC and the paper's two baselines, Table III), so
//! the comparison stays one of like with like.
//!
//! The moves are drawn from `ChaCha8Rng` seeded with the scene's `seed`: the same scene and
//! seed give the same grasp, bit for bit.

use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::anneal::{base_move, closed_iterate, normal};
use crate::closing::{Closer, ClosingSettings, DofClosing};
use crate::kinematics::{Configuration, BASE_DOFS};
use crate::planner::{Iterate, Outcome, Status};
use crate::robot::pairs::{meeting_pairs, MEETING_MARGIN};
use crate::robot::Robot;
use crate::scene::RefineSpec;
use crate::selection::{Judge, Judgement};
use crate::setup::Setup;

/// What the refinement did (the result file's `refinement`).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Refinement {
    /// States tried, and those that ranked higher than the best before them (each replaced it).
    pub states: usize,
    pub improved: usize,
    /// Q1 of the planned grasp and of the kept one.
    pub q1_planned: f64,
    pub q1_kept: f64,
    /// Wall time of the search, s (the result file gives it as `timing.refinement_s`, with
    /// the other timings).
    #[serde(skip)]
    pub seconds: f64,
}

/// Where the closing that made the closed grasp `cfg` started (each closing joint,
/// `closing[k].direction != 0`, opened by its travel: a collision-free pre-grasp), and a
/// Gaussian move from there, as [`Configuration::step`] takes it: the base by translation and
/// rotation vector, each closing joint opened by the magnitude of a step, each other joint
/// moved either way.
fn neighbour(
    cfg: &Configuration,
    closing: &[DofClosing],
    spec: &RefineSpec,
    rng: &mut ChaCha8Rng,
) -> (Configuration, Vec<f64>) {
    let mut start = cfg.clone();
    let mut delta = base_move(spec.step_translation, spec.step_rotation, rng).to_vec();
    delta.resize(cfg.dimension(), 0.0);
    for (k, (q, d)) in start.q.iter_mut().zip(&mut delta[BASE_DOFS..]).enumerate() {
        let draw = spec.step_posture * normal(rng);
        *d = match closing.get(k) {
            Some(c) if c.direction != 0.0 => {
                *q -= c.direction * c.travel;
                -c.direction * draw.abs()
            }
            _ => draw,
        };
    }
    (start, delta)
}

/// `start` moved by the largest part `t` in [0, 1] of `delta` (bisected; joints within their
/// limits) that keeps every hull farther than `gap` (m) from the object and the links apart: a
/// move away from the object is taken whole, a move into it stops where a link meets the
/// object, which seats the palm as the closing seats the fingers. A `start` closer than `gap`
/// (a plan may end with a link that near) only has to stay free of the object. `None` when
/// `start` itself is not free.
fn moved_clear(
    closer: &Closer,
    robot: &Robot,
    start: &Configuration,
    delta: &[f64],
    gap: f64,
) -> Option<Configuration> {
    let at = |t: f64| {
        let part: Vec<f64> = delta.iter().map(|d| t * d).collect();
        let mut moved = start.step(&part);
        for (q, dof) in moved.q.iter_mut().zip(&robot.dofs) {
            *q = q.clamp(dof.lower, dof.upper);
        }
        moved
    };
    let margin = if closer.is_clear(start, gap) {
        gap
    } else if closer.is_free(start) {
        f64::MIN_POSITIVE
    } else {
        return None;
    };
    let clear = |t: f64| closer.is_clear(&at(t), margin);
    if clear(1.0) {
        return Some(at(1.0));
    }
    let (mut free, mut blocked) = (0.0, 1.0);
    for _ in 0..MOVE_BISECTIONS {
        let mid = 0.5 * (free + blocked);
        if clear(mid) {
            free = mid;
        } else {
            blocked = mid;
        }
    }
    Some(at(free))
}

/// Bisection steps of [`moved_clear`]: a move stops within `2^-n` of its length of a contact.
const MOVE_BISECTIONS: usize = 10;

/// Refines the outcome's grasp (see the module documentation) by `judge`, which has judged the
/// planned grasp as `planned`; `stop` ends the search after the current state and `observer`
/// sees every grasp it improved to, numbered from 1.
pub fn refine(
    setup: &Setup,
    outcome: &mut Outcome,
    planned: Judgement,
    judge: Judge,
    stop: &AtomicBool,
    observer: &mut dyn FnMut(&Iterate),
) -> Refinement {
    let clock = Instant::now();
    let spec = &setup.scene.refine;
    let robot = &setup.robot;
    let pairs = meeting_pairs(robot, MEETING_MARGIN);
    let closer = Closer::new(
        robot,
        &setup.object_shape,
        &pairs,
        ClosingSettings {
            step: setup.scene.closing.step,
            contact_gap: setup.scene.closing.contact_gap,
        },
    );
    let gap = 0.5 * setup.scene.closing.contact_gap;
    let mut rng = ChaCha8Rng::seed_from_u64(setup.scene.seed);
    let mut best = planned;
    let mut refinement = Refinement {
        states: 0,
        improved: 0,
        q1_planned: planned.q1,
        q1_kept: planned.q1,
        seconds: 0.0,
    };
    for k in 0..spec.states {
        if stop.load(Ordering::Relaxed) {
            outcome.status = Status::Interrupted;
            break;
        }
        refinement.states += 1;
        let (start, delta) = neighbour(&outcome.configuration, &outcome.closing, spec, &mut rng);
        let Some(pre) = moved_clear(&closer, robot, &start, &delta, gap) else {
            continue;
        };
        let mut rounds = 0;
        let (closed, closing) = closer.close(&pre, &mut |_| rounds += 1);
        let judgement = judge(&closed);
        if !judgement.better_than(&best) {
            continue;
        }
        refinement.improved += 1;
        best = judgement;
        outcome.configuration = closed;
        outcome.closing = closing;
        outcome.closing_rounds = rounds;
        // The viewer's merit curve shows -Q1 here (lower is better, as for the SQP's merit);
        // the moves have no scale or temperature schedule.
        observer(&closed_iterate(
            setup,
            &outcome.configuration,
            refinement.improved,
            -judgement.q1,
            1.0,
            0.0,
            None,
            vec![format!(
                "refinement state {}: Q1 {:.4} (planned {:.4})",
                k + 1,
                judgement.q1,
                planned.q1
            )],
        ));
    }
    refinement.q1_kept = best.q1;
    refinement.seconds = clock.elapsed().as_secs_f64();
    outcome.total_time += clock.elapsed();
    refinement
}
