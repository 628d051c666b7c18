//! The closing stage: after the SQP, every finger that can close toward the object is flexed
//! until one of its links touches the object (or another link, or its joint limit), as
//! GraspIt!'s auto-grasp does. The kernel-integral objective (Eq. 6) attracts links only within
//! a few kernel widths, and the continuation shrinks that width to the contact scale, so a
//! finger the SQP left a few centimetres off the object would stay there; closing it puts the
//! grasp's contacts where a real hand, squeezing, would put them.
//!
//! Every configuration the stage visits is collision-free by the exact check (object mesh
//! against hulls, and hull against hull for the self-collision pairs): a step that would
//! collide is shortened by bisection until it stops short of contact.

use std::cell::{Cell, OnceCell};

use nalgebra::{Isometry3, Point3};

use crate::model::collision::ObjectShape;
use crate::model::kinematics::{link_poses, Configuration};
use crate::model::robot::{Drive, JointKind, Robot};
use crate::model::scene::ClosingSpec;
use crate::plan::placement;

/// The closest points `(on the object, on a link's hull)`, planning frame (m).
type ClosestPoints = (Point3<f64>, Point3<f64>);

/// How the fingers close.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClosingSettings {
    /// Largest step of a joint per round, rad or m.
    pub step: f64,
    /// A finger stops once one of its links is within this distance of the object, m.
    pub contact_gap: f64,
}

impl ClosingSettings {
    /// The scene's `[closing]` step and contact gap.
    pub fn of(spec: &ClosingSpec) -> ClosingSettings {
        ClosingSettings {
            step: spec.step,
            contact_gap: spec.contact_gap,
        }
    }
}

/// Why a joint variable stopped closing.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stop {
    /// It does not move its links toward the object (e.g. a spread joint).
    NotClosing,
    /// One of its links touches the object.
    Contact,
    /// One of its links would meet another link.
    SelfContact,
    /// It reached its joint limit.
    Limit,
}

/// What the stage did to one joint variable.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DofClosing {
    /// +1 or -1: the direction that closes; 0 when it does not close.
    pub direction: f64,
    /// How far it moved (rad or m, in the closing direction).
    pub travel: f64,
    pub stop: Stop,
    /// The variable it waited for, when it curls after its parallel neighbour (see
    /// [`Closer::close`]).
    pub after: Option<usize>,
}

/// Where a joint variable is in the closing stage.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum State {
    /// It closes but waits for its parallel neighbour to stop.
    Waiting,
    /// It closes and starts at the next round.
    Ready,
    Moving,
    Done,
}

/// The fingers of a robot and how to test a configuration.
pub struct Closer<'a> {
    robot: &'a Robot,
    object: &'a ObjectShape,
    /// Pairs of links that must stay apart.
    pairs: &'a [(usize, usize)],
    /// Per joint variable, the links with hulls it moves.
    moved: Vec<Vec<usize>>,
    /// Per joint variable, whether it is a flexion ([`flexions`]): a finger's first flexion is
    /// swept when its closest point gives no sign
    /// ([`closing_direction`](Self::closing_direction)).
    flexion: Vec<bool>,
    settings: ClosingSettings,
    /// Per link, the object triangle nearest to its hull at the last round's check: the next
    /// check starts from it ([`ObjectShape::distance_within_from`]; the same distances).
    nearest: Vec<Cell<Option<u32>>>,
    /// Per link, the pose of its last search and the distance found then (the reach when it
    /// was beyond): a link that cannot have come within the gap since is not searched again
    /// ([`distance`](Self::distance)).
    measured: Vec<Cell<Option<Measured>>>,
}

/// A link's pose at a search and the distance found (m).
type Measured = (Isometry3<f64>, f64);

/// What [`Closer::distance`] allows for rounding in the bound from a link's last
/// measurement, m.
const MEASURED_MARGIN: f64 = 1e-7;

/// A joint variable moves its links at least this share of their speed toward the object to
/// count as closing.
const CLOSING_SHARE: f64 = 0.3;
/// The samples and the largest range, rad, of the sweep that judges a finger's first flexion
/// whose closest point neither approaches nor leaves the object ([`Closer::swept_direction`]).
const SWEEP_SAMPLES: usize = 8;
const SWEEP_RANGE: f64 = std::f64::consts::PI;
/// A joint axis at most about 30 degrees from the hand's spread axis is a flexion's.
const FLEXION_COS: f64 = 0.85;
/// Two joint axes at most about 10 degrees apart count as parallel: the flexion joints of one
/// planar finger.
const PARALLEL_COS: f64 = 0.985;
/// Bisection steps when a step would collide: the stop lands within `step / 2^n` of contact.
const BISECTIONS: usize = 8;
/// Rounds at most: every active variable moves one step per round.
const MAX_ROUNDS: usize = 400;

impl<'a> Closer<'a> {
    pub fn new(
        robot: &'a Robot,
        object: &'a ObjectShape,
        pairs: &'a [(usize, usize)],
        settings: ClosingSettings,
    ) -> Closer<'a> {
        Closer {
            moved: moved_links(robot),
            flexion: flexions(robot),
            nearest: vec![Cell::new(None); robot.links.len()],
            measured: vec![Cell::new(None); robot.links.len()],
            robot,
            object,
            pairs,
            settings,
        }
    }

    /// Closes the fingers from `cfg`; `observer` sees the configuration after every round in
    /// which something moved. Returns the closed configuration and what each variable did.
    ///
    /// A variable closes when moving it brings its links toward the object (judged at `cfg`,
    /// see [`closing_direction`](Self::closing_direction)). A revolute variable judged otherwise
    /// whose nearest revolute neighbour up the chain turns about a parallel axis and closes is a
    /// further flexion of the same finger (a middle or distal joint whose links, at the open
    /// pose, lie past the object's edge): it curls the same way once that neighbour has stopped,
    /// so a finger wraps from its base outward, as a squeezing hand does.
    pub fn close(
        &self,
        cfg: &Configuration,
        observer: &mut dyn FnMut(&Configuration),
    ) -> (Configuration, Vec<DofClosing>) {
        let mut cfg = cfg.clone();
        // Each link's closest points are found once: a link is moved by every joint up its
        // chain (the Shadow's distal phalanx by four), and the search of the object's mesh
        // was a quarter of a plan's time (`perf record` of the Shadow duck's plan).
        let here = link_poses(self.robot, &cfg);
        let closest: Vec<OnceCell<Option<ClosestPoints>>> =
            vec![OnceCell::new(); self.robot.links.len()];
        let closest_of = |l: usize| {
            *closest[l].get_or_init(|| {
                let hull = self.robot.links[l].hull.as_ref()?;
                let mut nearest = self.nearest[l].get();
                let points = self.object.closest_points(hull, &here[l], &mut nearest);
                self.nearest[l].set(nearest);
                points
            })
        };
        let neighbour = parallel_neighbours(self.robot, &here);
        // A further flexion of a finger follows its neighbour (below); only a finger's first
        // flexion is swept.
        let own: Vec<f64> = (0..self.robot.dofs.len())
            .map(|k| {
                let sweep = self.flexion[k] && neighbour[k].is_none();
                self.closing_direction(&cfg, &here, k, &closest_of, sweep)
            })
            .collect();
        let mut report: Vec<DofClosing> = Vec::with_capacity(own.len());
        for k in 0..own.len() {
            let (direction, after) = Self::resolve(k, &own, &neighbour);
            report.push(DofClosing {
                direction,
                travel: 0.0,
                // Provisional for a moving variable: replaced when it stops.
                stop: if direction == 0.0 {
                    Stop::NotClosing
                } else {
                    Stop::Limit
                },
                after,
            });
        }
        let mut state: Vec<State> = report
            .iter()
            .map(|r| match (r.direction, r.after) {
                (0.0, _) => State::Done,
                (_, Some(_)) => State::Waiting,
                (_, None) => State::Ready,
            })
            .collect();
        for _ in 0..MAX_ROUNDS {
            // Start the variables that are ready (a chain of them in one round when the
            // neighbours' stops are already in place); one that already touches is done.
            let mut changed = true;
            while changed {
                changed = false;
                for k in 0..state.len() {
                    let ready = match (state[k], report[k].after) {
                        (State::Ready, _) => true,
                        (State::Waiting, Some(a)) => state[a] == State::Done,
                        _ => false,
                    };
                    if ready {
                        changed = true;
                        state[k] = if self.touches(&cfg, k) {
                            report[k].stop = Stop::Contact;
                            State::Done
                        } else {
                            State::Moving
                        };
                    }
                }
            }
            if !state.contains(&State::Moving) {
                break;
            }
            for k in 0..state.len() {
                if state[k] == State::Moving {
                    let (moved, stop) = self.advance(&mut cfg, k, report[k].direction);
                    report[k].travel += moved;
                    if let Some(stop) = stop {
                        report[k].stop = stop;
                        state[k] = State::Done;
                    }
                }
            }
            observer(&cfg);
        }
        (cfg, report)
    }

    /// The closing direction of variable `k` and the variable it waits for: its own direction
    /// when it has one, else its parallel neighbour's (turned by their axes' relative sense)
    /// once that one is resolved to close.
    fn resolve(k: usize, own: &[f64], neighbour: &[Option<(usize, f64)>]) -> (f64, Option<usize>) {
        if own[k] != 0.0 {
            return (own[k], None);
        }
        match neighbour[k] {
            Some((a, sense)) => match Self::resolve(a, own, neighbour) {
                (0.0, _) => (0.0, None),
                (direction, _) => (sense * direction, Some(a)),
            },
            None => (0.0, None),
        }
    }

    /// Moves variable `k` one step in `direction` (shorter when it would come closer than half
    /// the contact gap to the object, meet another link, or pass its limit); returns the
    /// distance moved and why it stopped, if it did.
    fn advance(&self, cfg: &mut Configuration, k: usize, direction: f64) -> (f64, Option<Stop>) {
        let dof = &self.robot.dofs[k];
        let bound = if direction > 0.0 {
            dof.upper
        } else {
            dof.lower
        };
        let room = (bound - cfg.q[k]) * direction;
        let full = self.settings.step.min(room.max(0.0));
        let at_limit = full < self.settings.step;
        let trial = |t: f64| {
            let mut c = cfg.clone();
            c.q[k] += direction * t;
            c
        };
        let distance = match self.check(&trial(full), k) {
            Ok(distance) => distance,
            Err(stop) => {
                // Bisect for the longest part of the step that keeps its distance.
                let (mut lo, mut hi) = (0.0, full);
                for _ in 0..BISECTIONS {
                    let mid = 0.5 * (lo + hi);
                    if self.check(&trial(mid), k).is_err() {
                        hi = mid;
                    } else {
                        lo = mid;
                    }
                }
                *cfg = trial(lo);
                return (lo, Some(stop));
            }
        };
        *cfg = trial(full);
        if distance <= self.settings.contact_gap {
            return (full, Some(Stop::Contact));
        }
        (full, at_limit.then_some(Stop::Limit))
    }

    /// The distance (m) between the object and the links moved by `k` at `cfg` (infinite beyond
    /// twice the contact gap, see [`distance`](Self::distance)), or why `cfg` is blocked: a
    /// link comes closer to the object than half the contact gap (`Contact`), or intersects
    /// another link (`SelfContact`). Keeping that small distance leaves every stop
    /// strictly collision-free for the planner's barriers too.
    fn check(&self, cfg: &Configuration, k: usize) -> Result<f64, Stop> {
        let poses = link_poses(self.robot, cfg);
        let distance = self.distance(&poses, k);
        if distance < 0.5 * self.settings.contact_gap {
            return Err(Stop::Contact);
        }
        let moved = &self.moved[k];
        let meets = self
            .pairs
            .iter()
            .filter(|(p, q)| moved.contains(p) || moved.contains(q))
            .any(|&(p, q)| self.hulls_intersect(&poses, p, q));
        if meets {
            Err(Stop::SelfContact)
        } else {
            Ok(distance)
        }
    }

    /// Whether `cfg` is collision-free by the exact check: no hull meets the object and no
    /// two links of the pairs meet (the check every state of a search starts with).
    pub fn is_free(&self, cfg: &Configuration) -> bool {
        self.is_clear(cfg, f64::MIN_POSITIVE)
    }

    /// Whether `cfg` keeps every hull farther than `margin` (m) from the object, and no two
    /// links of the pairs meet.
    pub fn is_clear(&self, cfg: &Configuration, margin: f64) -> bool {
        let poses = link_poses(self.robot, cfg);
        !self.object.hand_within(self.robot, &poses, margin) && !self.links_meet(&poses)
    }

    /// Whether two links of the pairs meet with the links at `poses`.
    pub fn links_meet(&self, poses: &[Isometry3<f64>]) -> bool {
        self.pairs
            .iter()
            .any(|&(p, q)| self.hulls_intersect(poses, p, q))
    }

    fn hulls_intersect(&self, poses: &[Isometry3<f64>], p: usize, q: usize) -> bool {
        let links = &self.robot.links;
        match (&links[p].hull, &links[q].hull) {
            (Some(a), Some(b)) => a.intersects(&poses[p], b, &poses[q]),
            _ => false,
        }
    }

    /// Whether a link moved by `k` is within the contact gap of the object at `cfg`.
    fn touches(&self, cfg: &Configuration, k: usize) -> bool {
        self.distance(&link_poses(self.robot, cfg), k) <= self.settings.contact_gap
    }

    /// The smallest distance between the object and the links moved by `k`, m, when it is
    /// within the contact gap; beyond the gap, some figure beyond it (the stage only compares
    /// it with the gap and its half).
    ///
    /// A link measured at distance `d` (or beyond the search's reach, `d` the reach) and moved
    /// by at most `m` since
    /// ([`ConvexHull::displacement`](crate::model::robot::ConvexHull::displacement)) is still
    /// farther than `d - m`: when that is beyond the gap, that bound stands for its distance,
    /// with no search. A finger
    /// closing from afar is searched a few times on its way, not at every step (the checks
    /// were a sixth of a Shadow plan's time, `perf record`). The stops are the same: every
    /// comparison with the gap comes out as the distance's would.
    fn distance(&self, poses: &[Isometry3<f64>], k: usize) -> f64 {
        let gap = self.settings.contact_gap;
        let reach = 2.0 * gap;
        self.moved[k]
            .iter()
            .filter_map(|&l| {
                let hull = self.robot.links[l].hull.as_ref()?;
                if let Some((at, d)) = self.measured[l].get() {
                    let bound = d - hull.displacement(&at, &poses[l]) - MEASURED_MARGIN;
                    if bound > gap {
                        return Some(bound);
                    }
                }
                let mut nearest = self.nearest[l].get();
                let distance =
                    self.object
                        .distance_within_from(hull, &poses[l], reach, &mut nearest);
                self.nearest[l].set(nearest);
                self.measured[l].set(Some((poses[l], distance.unwrap_or(reach))));
                Some(distance.unwrap_or(f64::INFINITY))
            })
            .fold(f64::INFINITY, f64::min)
    }

    /// +1 or -1 when moving variable `k` that way moves the point of its links closest to the
    /// object toward the object, at least [`CLOSING_SHARE`] of that point's speed (a flexion
    /// toward the object), or, with `sweep`, by a sweep over its range when the point moves
    /// too little toward or away from the object to tell ([`swept_direction`](Self::swept_direction));
    /// 0 when it moves it mostly sideways (a spread) or away, or when a link already touches.
    ///
    /// `here` are the link poses at `cfg`, and `closest_of(l)` link `l`'s closest points
    /// `(on the object, on its hull)` there ([`ObjectShape::closest_points`]).
    fn closing_direction(
        &self,
        cfg: &Configuration,
        here: &[Isometry3<f64>],
        k: usize,
        closest_of: &dyn Fn(usize) -> Option<ClosestPoints>,
        sweep: bool,
    ) -> f64 {
        let closest = self.moved[k]
            .iter()
            .filter_map(|&l| {
                let (on_object, on_hull) = closest_of(l)?;
                Some((l, on_object, on_hull))
            })
            .min_by(|a, b| (a.2 - a.1).norm().total_cmp(&(b.2 - b.1).norm()));
        let Some((l, on_object, on_hull)) = closest else {
            return 0.0;
        };
        let away = (on_hull - on_object).normalize();
        let local = here[l].inverse_transform_point(&on_hull);
        let dof = &self.robot.dofs[k];
        let h = 1e-4;
        for direction in [1.0, -1.0] {
            let mut c = cfg.clone();
            c.q[k] = (c.q[k] + direction * h).clamp(dof.lower, dof.upper);
            let moved = link_poses(self.robot, &c)[l] * local - on_hull;
            let approach = -away.dot(&moved);
            if moved.norm() > 0.0 && approach >= CLOSING_SHARE * moved.norm() {
                return direction;
            }
        }
        if sweep {
            self.swept_direction(cfg, k, l, &local, &on_hull, (on_hull - on_object).norm())
        } else {
            0.0
        }
    }

    /// The closing direction of a finger's first flexion `k` whose closest point gives no
    /// sign: +1 or -1 when a sweep that way over its range (at most [`SWEEP_RANGE`], in
    /// [`SWEEP_SAMPLES`] steps) brings the links it moves within the contact gap of the object,
    /// or nearer than `before` (m) by [`CLOSING_SHARE`] of how far the point `local` of link `l`
    /// (at `on_hull` in `cfg`) has moved; else 0.
    ///
    /// The closest point of a flexion may move sideways at first and the finger still close: a
    /// phalanx lying flat beneath a plate (the Barrett BH282's own meshes under a disc, the
    /// point by the flexion axis) rises past the plate's rim before it bends onto it. A spread
    /// or a thumb's rotation is not swept: swinging a finger round the object would reach it
    /// too, and close nothing.
    fn swept_direction(
        &self,
        cfg: &Configuration,
        k: usize,
        l: usize,
        local: &Point3<f64>,
        on_hull: &Point3<f64>,
        before: f64,
    ) -> f64 {
        let dof = &self.robot.dofs[k];
        for direction in [1.0, -1.0] {
            let room = if direction > 0.0 {
                dof.upper - cfg.q[k]
            } else {
                cfg.q[k] - dof.lower
            };
            let room = room.min(SWEEP_RANGE);
            if room <= 0.0 {
                continue;
            }
            for i in 1..=SWEEP_SAMPLES {
                let mut c = cfg.clone();
                c.q[k] += direction * room * i as f64 / SWEEP_SAMPLES as f64;
                let poses = link_poses(self.robot, &c);
                let moved = (poses[l] * local - on_hull).norm();
                let after = self.moved[k]
                    .iter()
                    .filter_map(|&m| {
                        let hull = self.robot.links[m].hull.as_ref()?;
                        self.object.distance_within(hull, &poses[m], before)
                    })
                    .fold(before, f64::min);
                if after <= self.settings.contact_gap || before - after >= CLOSING_SHARE * moved {
                    return direction;
                }
            }
        }
        0.0
    }
}

/// Per joint variable, the links with hulls whose root path has a joint it drives.
fn moved_links(robot: &Robot) -> Vec<Vec<usize>> {
    let mut moved = vec![Vec::new(); robot.dofs.len()];
    for (l, link) in robot.links.iter().enumerate() {
        if link.hull.is_none() {
            continue;
        }
        let mut drivers = Vec::new();
        let mut joint = link.parent_joint;
        while let Some(j) = joint {
            if let Drive::Dof { dof, .. } = robot.joints[j].drive {
                drivers.push(dof);
            }
            joint = robot.links[robot.joints[j].parent].parent_joint;
        }
        drivers.sort_unstable();
        drivers.dedup();
        for k in drivers {
            moved[k].push(l);
        }
    }
    moved
}

/// Per joint variable, whether it is a flexion: a revolute joint of a finger (below the palm, not
/// a wrist) whose axis, at the default joint values, is within [`FLEXION_COS`] of the hand's
/// spread axis, the axis the fingers wrap round ([`placement::read_hand`]). On the seven hands
/// of the bundle and the fixtures the flexions lie within 23 degrees of it, the spreads 68
/// degrees or more from it; a thumb's joints lie anywhere between. A hand placement cannot read
/// has none.
pub fn flexions(robot: &Robot) -> Vec<bool> {
    let q = robot.default_dofs();
    let Ok(hand) = placement::read_hand(robot, &q) else {
        return vec![false; robot.dofs.len()];
    };
    let poses = link_poses(
        robot,
        &Configuration {
            base: Isometry3::identity(),
            q,
        },
    );
    robot
        .dofs
        .iter()
        .map(|dof| {
            let joint = &robot.joints[dof.joint];
            let axis = poses[joint.child].rotation * joint.axis;
            joint.kind == JointKind::Revolute
                && hand.fingers.of_link[joint.child].is_some()
                && axis.dot(&hand.frame.spread).abs() >= FLEXION_COS
        })
        .collect()
}

/// Per joint variable, its parallel neighbour: the nearest revolute joint variable up its chain
/// when that one turns about a parallel axis at `poses` (the next flexion joint toward the palm
/// in a planar finger), with +1 when increasing both turns the same way, -1 when opposite.
fn parallel_neighbours(robot: &Robot, poses: &[Isometry3<f64>]) -> Vec<Option<(usize, f64)>> {
    // A joint's axis in the world: the child frame turns about it, so it is fixed in that frame.
    let world_axis = |j: usize| poses[robot.joints[j].child].rotation * robot.joints[j].axis;
    robot
        .dofs
        .iter()
        .enumerate()
        .map(|(k, dof)| {
            let joint = &robot.joints[dof.joint];
            if joint.kind != JointKind::Revolute {
                return None;
            }
            let mut up = robot.links[joint.parent].parent_joint;
            while let Some(j) = up {
                let above = &robot.joints[j];
                if let (
                    JointKind::Revolute,
                    Drive::Dof {
                        dof: a, multiplier, ..
                    },
                ) = (above.kind, above.drive)
                {
                    if a != k {
                        let cos = world_axis(dof.joint).dot(&world_axis(j)) * multiplier.signum();
                        return (cos.abs() >= PARALLEL_COS).then_some((a, cos.signum()));
                    }
                }
                up = robot.links[above.parent].parent_joint;
            }
            None
        })
        .collect()
}
