//! The search's approaches ranked before they are planned.
//!
//! A plan from one approach takes seconds (hundreds of SQP iterations through the
//! continuation); closing the fingers at an approach's pose takes milliseconds. When the scene's
//! own pose does not give a grasp that is enough, the multi-start search
//! ([`crate::plan::pipeline::plan_sqp`]) scouts every other candidate pose (the scene's pose
//! carried round the object, [`approach::approaches`], the hand along the object's principal
//! axes, [`approach::along_axes`], and the pinches, [`crate::plan::pinch`]): the hand is slid
//! toward the object until a link meets it (the move the refinement seats the palm with), the
//! fingers closed ([`Closer`]) and the closed grasp judged (when it can be planned:
//! [`ranked`]). The search then plans the
//! candidates in the order of those judgements ([`planning_order`]: enveloping grasps first,
//! then [`Judgement::better_than`]), best first: the SQP starts where closing the hand already
//! grasps, and the approaches that would only brush the object are planned last or not at
//! all. An approach keeps its scout's
//! grasp when that ranks above its plan's (`pipeline::keep_the_better`).
//!
//! Every scout starts from the same pose with a fresh [`Closer`], so the ranking is the same
//! whether the scouts run one after the other (a batch's plans) or on rayon's pool (a single
//! plan).

use nalgebra::Isometry3;
use rayon::prelude::*;

use crate::judge::{self, EvaluationParams, Judgement};
use crate::model::kinematics::Configuration;
use crate::plan::approach::{self, Approach};
use crate::plan::closing::{Closer, ClosingSettings, DofClosing};
use crate::plan::refine::moved_clear;
use crate::plan::selection::Judge;
use crate::plan::setup::Setup;

/// The grasp a scout closed: the configuration, what the closing did (where a refinement of it
/// starts from, [`crate::plan::refine`]) and its rounds, and the judge's verdict.
#[derive(Clone, Debug, PartialEq)]
pub struct Scout {
    pub grasp: Configuration,
    pub closing: Vec<DofClosing>,
    pub rounds: usize,
    pub judgement: Judgement,
}

/// Two candidate poses whose bases are within this angle (rad) and this distance (m) of each
/// other are one approach: the second is dropped before scouting. An object with symmetric
/// principal axes (a cylinder's two short axes) and a scene placed along them give the same
/// pose from both sources.
const SAME_ANGLE: f64 = 5.0 * std::f64::consts::PI / 180.0;
const SAME_DISTANCE: f64 = 0.005;

/// The approaches to plan after the scene's pose, best first, and how many candidates were
/// scouted ([`ranked`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Ranking {
    /// At most the number asked for, each with its [`Approach::scout`] set.
    pub best: Vec<Approach>,
    pub scouted: usize,
}

/// `candidates` without the poses that repeat an earlier one, each scouted, and the first
/// `planned` of them in the order [`planning_order`] ranks their scouts; ties keep the
/// candidates' order.
///
/// A scout's judgement is an evaluation of its grasp, whose simulated verdict is most of the
/// search's time (on `barrett_book` the scouts' simulations were half of the plan's samples
/// under `perf`), and a scout that does not wrap the hand round the object is seldom planned:
/// when at least `planned` scouts envelop the object and one of them holds in some direction,
/// every one of the first `planned` envelops ([`ranks_above`]), so the others are not judged.
/// Envelopment is read from the contact set ([`judge::envelops`]); the selection among the
/// enveloping scouts does not depend on the others, so the approaches are those the ranking of
/// every scout gives.
pub fn ranked(setup: &Setup, judge: Judge, candidates: Vec<Approach>, planned: usize) -> Ranking {
    let mut distinct: Vec<Approach> = Vec::new();
    for candidate in candidates {
        let repeats = |other: &Approach| same_pose(&candidate.initial.base, &other.initial.base);
        if !distinct.iter().any(repeats) && !same_pose(&candidate.initial.base, &setup.initial.base)
        {
            distinct.push(candidate);
        }
    }
    let scouted = distinct.len();
    let params = EvaluationParams::from_scene(&setup.scene);
    let closed = on_the_pool(distinct.into_iter().enumerate().collect(), |(k, a)| {
        let closed = close(setup, &a.initial);
        let wraps = closed
            .as_ref()
            .is_some_and(|c| judge::envelops(&setup.robot, &setup.object, &c.grasp, &params));
        (k, a, closed, wraps)
    });
    let (wrapping, others): (Vec<_>, Vec<_>) = closed.into_iter().partition(|c| c.3);
    let judged = |(k, a, closed, _): (usize, Approach, Option<Closed>, bool)| {
        let scout = closed.map(|c| c.judged(judge));
        (k, Approach { scout, ..a })
    };
    let mut scouts = on_the_pool(wrapping, judged);
    let enveloping = scouts.iter().filter(|(_, a)| judgement(a).envelops());
    let one_holds = enveloping
        .clone()
        .any(|(_, a)| judgement(a).directions_held > 0);
    if enveloping.count() < planned || !one_holds {
        scouts.extend(on_the_pool(others, judged));
        // In the candidates' order, which ties keep.
        scouts.sort_by_key(|(k, _)| *k);
    }
    let judgements: Vec<Judgement> = scouts.iter().map(|(_, a)| judgement(a)).collect();
    let mut slots: Vec<Option<Approach>> = scouts.into_iter().map(|(_, a)| Some(a)).collect();
    let best = planning_order(&judgements)
        .into_iter()
        .take(planned)
        .filter_map(|i| slots[i].take())
        .collect();
    Ranking { best, scouted }
}

/// `f` of every item, on rayon's pool only when the plan has the machine to itself (as the
/// refinement does): a batch's plans run side by side on threads of their own.
fn on_the_pool<T: Send, U: Send>(items: Vec<T>, f: impl Fn(T) -> U + Sync + Send) -> Vec<U> {
    if rayon::current_thread_index().is_some() {
        items.into_par_iter().map(f).collect()
    } else {
        items.into_iter().map(f).collect()
    }
}

/// The order in which the scouts' approaches are planned (indices into `judgements`), best
/// first: by [`ranks_above`], except when no scout that wraps the hand round the object holds
/// in any direction: then the scouts that hold in some direction come first. On the Inspire
/// Hand's mug every enveloping scout held nothing and the one that became the grasp (one
/// direction, three of five fingers) was planned ninth, after 40 s of approaches that held
/// nothing; first, the plan took 16 s and kept the same grasp. When an enveloping scout holds
/// something, envelopment stays first: letting scouts that hold one direction on three fingers
/// ahead of all the others pushed the approach that `shadow_plate_04` of the validation split
/// keeps out of the nine planned (MuJoCo 6 -> 3 of 6).
///
/// A selection, not a sort (the tie of [`Judgement::better_than`] on weight multiples is not
/// transitive), the first of equals first.
pub fn planning_order(judgements: &[Judgement]) -> Vec<usize> {
    let holds = |j: &Judgement| j.directions_held > 0;
    let holds_first = !judgements.iter().any(|j| j.envelops() && holds(j));
    let above = |a: &Judgement, b: &Judgement| {
        if holds_first && holds(a) != holds(b) {
            holds(a)
        } else {
            ranks_above(a, b)
        }
    };
    let mut left: Vec<usize> = (0..judgements.len()).collect();
    let mut order = Vec::with_capacity(left.len());
    while !left.is_empty() {
        let best = (1..left.len()).fold(0, |b, k| {
            if above(&judgements[left[k]], &judgements[left[b]]) {
                k
            } else {
                b
            }
        });
        order.push(left.remove(best));
    }
    order
}

/// The order of the scouts ([`planning_order`]): a grasp that wraps the hand round the object
/// ([`Judgement::envelops`]) first, then the judge's own order. A scout that holds by the palm
/// and one finger is a press the SQP, which starts from the open hand, does not come back to;
/// one that wraps is a start the SQP refines (on the tuning split, scouts on one finger that
/// held in all six directions led to plans that held in at most two).
pub fn ranks_above(a: &Judgement, b: &Judgement) -> bool {
    if a.envelops() != b.envelops() {
        a.envelops()
    } else {
        a.better_than(b)
    }
}

fn judgement(a: &Approach) -> Judgement {
    a.scout.as_ref().map_or(Judgement::NOTHING, |s| s.judgement)
}

fn same_pose(a: &Isometry3<f64>, b: &Isometry3<f64>) -> bool {
    a.rotation.angle_to(&b.rotation) < SAME_ANGLE
        && (a.translation.vector - b.translation.vector).norm() < SAME_DISTANCE
}

/// A scout's grasp before it is judged.
struct Closed {
    grasp: Configuration,
    closing: Vec<DofClosing>,
    rounds: usize,
}

impl Closed {
    fn judged(self, judge: Judge) -> Scout {
        Scout {
            judgement: judge(&self.grasp),
            grasp: self.grasp,
            closing: self.closing,
            rounds: self.rounds,
        }
    }
}

/// The grasp closed at `initial`: the hand slid toward the object's centre until a link comes
/// within half the contact gap, then the fingers closed (the links that may meet:
/// [`Setup::meeting_pairs`]); `None` when the pose is not free.
fn close(setup: &Setup, initial: &Configuration) -> Option<Closed> {
    let robot = &setup.robot;
    let settings = ClosingSettings::of(&setup.scene.closing);
    let closer = Closer::new(robot, &setup.object_shape, &setup.meeting_pairs, settings);
    let centre = approach::hand_centre(robot, initial);
    let mut delta = vec![0.0; initial.dimension()];
    for (d, c) in delta.iter_mut().zip(centre.coords.iter()) {
        *d = -c;
    }
    let seated = moved_clear(&closer, robot, initial, &delta, 0.5 * settings.contact_gap)?;
    let mut rounds = 0;
    let (grasp, closing) = closer.close(&seated, &mut |_| rounds += 1);
    Some(Closed {
        grasp,
        closing,
        rounds,
    })
}
