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
//! seed give the same grasp, bit for bit. A state's draws do not depend on the grasp it starts
//! from, so two states are tried at once, on both cores, from the current grasp: when the
//! first improves it, the second is tried again from the new grasp, with the same draws. Most
//! states improve nothing, so the walk runs on two cores, and it is the serial walk to the bit
//! (a batch's plans, side by side on their own threads, walk one state at a time).

use std::sync::Arc;
use std::time::{Duration, Instant};

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::judge::Judgement;
use crate::model::collision::contact_proximity;
use crate::model::kinematics::{link_poses, Configuration, BASE_DOFS};
use crate::model::robot::Robot;
use crate::model::scene::RefineSpec;
use crate::plan::closing::{Closer, ClosingSettings, DofClosing};
use crate::plan::control::Control;
use crate::plan::iterate::{GraspKind, Iterate, JudgedGrasp};
use crate::plan::observer::Observer;
use crate::plan::outcome::{Outcome, Status};
use crate::plan::setup::Setup;
use crate::util::rng::normal;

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
    /// Every state that replaced the best before it, in order, for the viewer (the result file
    /// has the kept one as its grasp).
    #[serde(skip)]
    pub accepted: Vec<JudgedGrasp>,
}

/// The standard normal draws of one state: six for the base move, one per joint variable.
struct Draws {
    base: [f64; BASE_DOFS],
    posture: Vec<f64>,
}

impl Draws {
    /// The next state's draws, in the order the walk has always drawn them.
    fn next(joints: usize, rng: &mut ChaCha8Rng) -> Draws {
        let base = std::array::from_fn(|_| normal(rng));
        let posture = (0..joints).map(|_| normal(rng)).collect();
        Draws { base, posture }
    }
}

/// Where the closing that made the closed grasp `cfg` started (each closing joint,
/// `closing[k].direction != 0`, opened by its travel: a collision-free pre-grasp), and a
/// Gaussian move from there by `draws`, as [`Configuration::step`] takes it: the base by
/// translation and rotation vector, each closing joint opened by the magnitude of a step, each
/// other joint moved either way.
fn neighbour(
    cfg: &Configuration,
    closing: &[DofClosing],
    spec: &RefineSpec,
    draws: &Draws,
) -> (Configuration, Vec<f64>) {
    let mut start = cfg.clone();
    let mut delta = base_move(spec.step_translation, spec.step_rotation, &draws.base).to_vec();
    delta.resize(cfg.dimension(), 0.0);
    let joints = start.q.iter_mut().zip(&mut delta[BASE_DOFS..]);
    for (k, ((q, d), z)) in joints.zip(&draws.posture).enumerate() {
        let draw = spec.step_posture * z;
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

/// A closed grasp the walk visited: the configuration, what the closing did, its rounds and
/// the judge's verdict (`None`: it ranks no higher than the grasp it was drawn from).
struct Visited {
    configuration: Configuration,
    closing: Vec<DofClosing>,
    rounds: usize,
    judgement: Option<Judgement>,
}

/// Judges a closed grasp against the grasp it was drawn from (judged before): its judgement,
/// or `None` when it cannot rank above that one ([`crate::judge::screen`], which spares the
/// states that lose their Q1 hull).
pub type Screen<'a> = &'a (dyn Fn(&Configuration, &Configuration) -> Option<Judgement> + Sync);

/// One state of the walk from the grasp `cfg` (closed by `closing`): moved by `draws`, kept
/// clear of the object, closed and judged; `None` when its start is not free.
fn visit(
    closer: &Closer,
    setup: &Setup,
    judge: Screen,
    (cfg, closing): (&Configuration, &[DofClosing]),
    draws: &Draws,
) -> Option<Visited> {
    let spec = &setup.scene.refine;
    let (start, delta) = neighbour(cfg, closing, spec, draws);
    let gap = 0.5 * setup.scene.closing.contact_gap;
    let pre = moved_clear(closer, &setup.robot, &start, &delta, gap)?;
    let mut rounds = 0;
    let (configuration, closing) = closer.close(&pre, &mut |_| rounds += 1);
    Some(Visited {
        judgement: judge(&configuration, cfg),
        configuration,
        closing,
        rounds,
    })
}

/// `start` moved by the largest part `t` in [0, 1] of `delta` (bisected; joints within their
/// limits) that keeps every hull farther than `gap` (m) from the object and the links apart: a
/// move away from the object is taken whole, a move into it stops where a link meets the
/// object, which seats the palm as the closing seats the fingers. A `start` closer than `gap`
/// (a plan may end with a link that near) only has to stay free of the object. `None` when
/// `start` itself is not free.
pub fn moved_clear(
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
/// planned grasp as `planned` and judges each state against the grasp it was drawn from;
/// `control`'s stop ends the search after the current state, and `observer` sees every grasp it
/// improved to, numbered from 1.
pub fn refine(
    setup: &Setup,
    outcome: &mut Outcome,
    planned: Judgement,
    judge: Screen,
    control: &Control,
    observer: &mut dyn Observer,
) -> Refinement {
    let clock = Instant::now();
    let spec = &setup.scene.refine;
    let robot = &setup.robot;
    let pairs = &setup.meeting_pairs;
    let settings = ClosingSettings::of(&setup.scene.closing);
    // One closer per core: a closer keeps each link's nearest triangle between its checks.
    let [mut closer, mut other_closer] =
        [0, 1].map(|_| Closer::new(robot, &setup.object_shape, pairs, settings));
    let joints = outcome.configuration.q.len();
    // Two states at once only on a thread of rayon's pool (a single plan runs there,
    // `pipeline::plan_on_the_pool`). A batch runs its plans on threads of its own, side by
    // side: there a state of a tenth of a second on a pool worker holds up the other plan's
    // kernel sums (in a Table III run that did, closeness's 20 runs took 869 s of planning
    // against 627 s in the next run, without).
    let ahead = rayon::current_thread_index().is_some();
    let mut rng = ChaCha8Rng::seed_from_u64(setup.scene.seed);
    let mut walk = Walk {
        planned,
        best: planned,
        refinement: Refinement {
            states: 0,
            improved: 0,
            q1_planned: planned.q1,
            q1_kept: planned.q1,
            seconds: 0.0,
            accepted: Vec::new(),
        },
    };
    let mut k = 0;
    while k < spec.states {
        if control.stopped() {
            outcome.status = Status::Interrupted;
            break;
        }
        let first = Draws::next(joints, &mut rng);
        let second = (k + 1 < spec.states).then(|| Draws::next(joints, &mut rng));
        let current = (&outcome.configuration, &outcome.closing[..]);
        let (first_visit, second_visit) = if ahead {
            let (one, other, next) = (&mut closer, &mut other_closer, second.as_ref());
            rayon::join(
                move || visit(one, setup, judge, current, &first),
                move || next.map(|d| visit(other, setup, judge, current, d)),
            )
        } else {
            (visit(&closer, setup, judge, current, &first), None)
        };
        let replaced = walk.consider(setup, outcome, k, first_visit, observer);
        if let Some(draws) = &second {
            if control.stopped() {
                outcome.status = Status::Interrupted;
                break;
            }
            // Tried ahead from the grasp before the pair: valid unless the first state replaced
            // it.
            let visited = match second_visit {
                Some(visited) if !replaced => visited,
                _ => {
                    let current = (&outcome.configuration, &outcome.closing[..]);
                    visit(&other_closer, setup, judge, current, draws)
                }
            };
            walk.consider(setup, outcome, k + 1, visited, observer);
        }
        k += 2;
    }
    let mut refinement = walk.refinement;
    refinement.q1_kept = walk.best.q1;
    refinement.seconds = clock.elapsed().as_secs_f64();
    outcome.total_time += clock.elapsed();
    refinement
}

/// The walk so far: the planned grasp's judgement, the best one, and the counts.
struct Walk {
    planned: Judgement,
    best: Judgement,
    refinement: Refinement,
}

impl Walk {
    /// Counts state `state` (from 0) and keeps its grasp in `outcome` when it ranks higher than
    /// the best so far (reported to `observer`); whether it did.
    fn consider(
        &mut self,
        setup: &Setup,
        outcome: &mut Outcome,
        state: usize,
        visited: Option<Visited>,
        observer: &mut dyn Observer,
    ) -> bool {
        self.refinement.states += 1;
        let Some(visited) = visited else {
            return false;
        };
        let Some(judgement) = visited.judgement.filter(|j| j.better_than(&self.best)) else {
            return false;
        };
        self.refinement.improved += 1;
        self.best = judgement;
        // Numbered as its iterate below; the last one accepted is the one kept.
        if let Some(before) = self.refinement.accepted.last_mut() {
            before.kept = false;
        }
        self.refinement.accepted.push(JudgedGrasp {
            kind: GraspKind::Refined { state: state + 1 },
            kept: true,
            reported: self.refinement.improved,
            configuration: visited.configuration.clone(),
            judgement,
        });
        outcome.configuration = visited.configuration;
        outcome.closing = visited.closing;
        outcome.closing_rounds = visited.rounds;
        // The viewer's merit curve shows -Q1 here (lower is better, as for the SQP's merit);
        // the moves have no scale or temperature schedule.
        observer.observe(&closed_iterate(
            setup,
            &outcome.configuration,
            self.refinement.improved,
            -self.best.q1,
            1.0,
            0.0,
            None,
            vec![format!(
                "refinement state {}: Q1 {:.4} (planned {:.4})",
                state + 1,
                self.best.q1,
                self.planned.q1
            )],
        ));
        true
    }
}

/// A Gaussian move of the base as [`Configuration::step`] takes it, from the standard normal
/// draws `z` (in order, [`normal`]): each axis of the translation with standard deviation
/// `translation` (m), each of the world-frame rotation vector with `rotation` (rad).
pub fn base_move(translation: f64, rotation: f64, z: &[f64; BASE_DOFS]) -> [f64; BASE_DOFS] {
    std::array::from_fn(|i| {
        let step = if i < 3 { translation } else { rotation };
        step * z[i]
    })
}

/// The iterate of a closed grasp found by a search (an improvement here, an accepted state of
/// the annealing): numbered `index`, with the search's `merit`, move scale `step` and
/// temperature `rho`, and the smallest link-to-object distance `closest` (m) when known; Q_inf
/// is not computed (`NaN`).
#[allow(clippy::too_many_arguments)]
pub fn closed_iterate(
    setup: &Setup,
    closed: &Configuration,
    index: usize,
    merit: f64,
    step: f64,
    rho: f64,
    closest: Option<f64>,
    notes: Vec<String>,
) -> Iterate {
    let poses = link_poses(&setup.robot, closed);
    Iterate {
        iteration: index,
        alpha: setup.scene.kernel.alpha,
        contact_strength: contact_proximity(
            &setup.robot,
            &poses,
            &setup.object_samples.points,
            setup.scene.sampling.radius,
        ),
        link_poses: poses,
        configuration: closed.clone(),
        q_inf: f64::NAN,
        binding_direction: 0,
        merit,
        step,
        rho,
        barrier_object: 0.0,
        barrier_self: 0.0,
        closest_within_reach: closest,
        contact_forces: Vec::new(),
        planes: Vec::new(),
        kernel_cells: Arc::default(),
        kernel_generation: 0,
        kernel_time: Duration::ZERO,
        notes,
    }
}
