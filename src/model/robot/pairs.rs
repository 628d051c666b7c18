//! Self-collision pairs derived from the model: the non-adjacent link pairs that can meet.
//!
//! [`non_adjacent_pairs`] lists every pair of links with hulls that are not
//! adjacent in the tree. Many of those can never come close (two knuckles of a five-fingered
//! hand, say), yet each costs a separating plane and a barrier over the vertices of both hulls.
//! [`meeting_pairs`] keeps a pair unless it is *proven* to stay more than `margin` apart over the
//! whole joint space; a pair that can touch is never dropped.
//!
//! The proof is a branch and bound over the box of joint bounds of the independent variables
//! that move the two links relative to each other (the joints on the tree paths from their
//! lowest common ancestor, mimic joints included). For a sub-box with centre `c` and half-widths
//! `h_k`, every point of either hull stays within
//! `r(box) = sum_k h_k w_k`,  `w_k = sum_{joints j driven by k} |m_j| rho_j`
//! of where it is at `c` (move the variables one at a time: a revolute joint turned by `dv`
//! moves a point by at most `rho dv`, `rho` its distance from the axis; a prismatic joint by
//! `dv`). `rho_j` is bounded without regard to the configuration by the triangle inequality
//! along the chain: the lengths of the joint origins below `j` plus the hull's largest vertex
//! norm. So the box is clear when `d(c) - r(box) > margin`, with `d(c)` the hull distance at
//! the centre; it holds a witness when `d(c) <= margin`; otherwise it is split in halves along
//! the variable with the largest `h_k w_k`. Boxes are searched best first (smallest lower bound
//! first), so witnesses are found early. A pair whose proof needs more than [`BOX_BUDGET`] boxes,
//! or that is moved by a variable without finite bounds, is kept.
//!
//! This is the conservative counterpart of MoveIt's setup assistant, which disables pairs never
//! seen in collision in a random sampling: here sampling can only confirm a pair, never drop it.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use nalgebra::Isometry3;
use rayon::prelude::*;

use super::{ConvexHull, Drive, JointKind, Robot};

/// The default margin (m): pairs proven to stay more than this apart are dropped.
pub const MEETING_MARGIN: f64 = 0.005;

/// Largest number of boxes evaluated per pair before the pair is kept unproven.
pub const BOX_BUDGET: usize = 5_000;

/// What the branch and bound found for one pair.
#[derive(Clone, Debug, PartialEq)]
pub enum Verdict {
    /// Some configuration (the independent joint values given) brings the hulls within the
    /// margin.
    Meets { q: Vec<f64> },
    /// Proven: over the whole joint space the hulls stay more than the margin apart.
    Apart { boxes: usize },
    /// Neither within [`BOX_BUDGET`] boxes, or a variable without finite bounds: kept.
    Undecided,
}

impl Verdict {
    /// Whether the pair is kept (everything not proven apart).
    pub fn kept(&self) -> bool {
        !matches!(self, Verdict::Apart { .. })
    }
}

/// The pairs `(p, q)`, `p < q`, of links with hulls that are not adjacent. Two links are
/// adjacent when the tree path between them passes through no other link with a hull: one is
/// the other's parent, or they are connected only through links without geometry.
pub fn non_adjacent_pairs(robot: &Robot) -> Vec<(usize, usize)> {
    let parent = |l: usize| robot.links[l].parent_joint.map(|j| robot.joints[j].parent);
    // Root-to-link chains.
    let chains: Vec<Vec<usize>> = (0..robot.links.len())
        .map(|l| {
            let mut chain = vec![l];
            while let Some(p) = parent(*chain.last().unwrap()) {
                chain.push(p);
            }
            chain.reverse();
            chain
        })
        .collect();
    let has_hull = |l: usize| robot.links[l].hull.is_some();
    let mut pairs = Vec::new();
    for p in 0..robot.links.len() {
        for q in p + 1..robot.links.len() {
            if !has_hull(p) || !has_hull(q) {
                continue;
            }
            let (a, b) = (&chains[p], &chains[q]);
            let common = a.iter().zip(b).take_while(|(x, y)| x == y).count();
            // The path: a[common-1] (the lowest common ancestor) and the rest of both chains.
            let mut interior = a[common..]
                .iter()
                .chain(&b[common..])
                .copied()
                .collect::<Vec<_>>();
            interior.push(a[common - 1]);
            let blocked = interior
                .into_iter()
                .filter(|&l| l != p && l != q)
                .any(has_hull);
            if blocked {
                pairs.push((p, q));
            }
        }
    }
    pairs
}

/// The pairs that must stay apart: the [`non_adjacent_pairs`] the robot's allowed-collision
/// matrix does not allow to touch ([`Robot::allowed`]), in the same order.
pub fn collision_pairs(robot: &Robot) -> Vec<(usize, usize)> {
    non_adjacent_pairs(robot)
        .into_iter()
        .filter(|&(p, q)| !robot.is_allowed(p, q))
        .collect()
}

/// The [`collision_pairs`] that are not proven to stay more than `margin` (m) apart, in the
/// same order. Deterministic: each pair is decided on its own.
pub fn meeting_pairs(robot: &Robot, margin: f64) -> Vec<(usize, usize)> {
    collision_pairs(robot)
        .into_par_iter()
        .filter(|&(p, q)| verdict(robot, p, q, margin).kept())
        .collect()
}

/// The branch and bound of the module doc for links `p` and `q` (both with hulls).
pub fn verdict(robot: &Robot, p: usize, q: usize, margin: f64) -> Verdict {
    let Some(bound) = MotionBound::new(robot, p, q) else {
        return Verdict::Undecided;
    };
    let Some(pair) = PairGeometry::new(robot, p, q) else {
        return Verdict::Apart { boxes: 0 }; // a link without hull touches nothing
    };
    let mut queue = BinaryHeap::new();
    queue.push(Candidate {
        lower: f64::NEG_INFINITY,
        order: 0,
        lo: bound.lower.clone(),
        hi: bound.upper.clone(),
    });
    let (mut evaluated, mut made) = (0, 1);
    while let Some(c) = queue.pop() {
        if evaluated == BOX_BUDGET {
            return Verdict::Undecided;
        }
        evaluated += 1;
        let centre: Vec<f64> = c.lo.iter().zip(&c.hi).map(|(a, b)| 0.5 * (a + b)).collect();
        // The independent joint values at the centre (the others at their defaults).
        let mut values = robot.default_dofs();
        for (&k, &v) in bound.dofs.iter().zip(&centre) {
            values[k] = v;
        }
        let d = pair.distance(&values);
        if d <= margin {
            return Verdict::Meets { q: values };
        }
        let spread: Vec<f64> = (0..centre.len())
            .map(|k| 0.5 * (c.hi[k] - c.lo[k]) * bound.weight[k])
            .collect();
        let lower = d - spread.iter().sum::<f64>();
        if lower > margin {
            continue;
        }
        let split = (0..spread.len())
            .max_by(|&a, &b| spread[a].total_cmp(&spread[b]).then(b.cmp(&a)))
            .expect("a box that is not clear has a variable to split");
        for (lo, hi) in [(c.lo[split], centre[split]), (centre[split], c.hi[split])] {
            let mut child = Candidate {
                lower,
                order: made,
                lo: c.lo.clone(),
                hi: c.hi.clone(),
            };
            child.lo[split] = lo;
            child.hi[split] = hi;
            queue.push(child);
            made += 1;
        }
    }
    Verdict::Apart { boxes: evaluated }
}

/// Two links' hulls and the joint chains that place them in the frame of their lowest common
/// ancestor.
struct PairGeometry<'a> {
    robot: &'a Robot,
    chains: [Vec<usize>; 2],
    hulls: [&'a ConvexHull; 2],
}

impl<'a> PairGeometry<'a> {
    /// `None` when a link has no hull.
    fn new(robot: &'a Robot, p: usize, q: usize) -> Option<PairGeometry<'a>> {
        let hull = |l: usize| robot.links[l].hull.as_ref();
        let (chain_p, chain_q) = relative_chains(robot, p, q);
        Some(PairGeometry {
            robot,
            chains: [chain_p, chain_q],
            hulls: [hull(p)?, hull(q)?],
        })
    }

    /// The distance (m) between the hulls at the independent joint values `values`; 0 when they
    /// intersect.
    fn distance(&self, values: &[f64]) -> f64 {
        let [a, b] = self.chains.each_ref().map(|chain| {
            chain.iter().fold(Isometry3::identity(), |pose, &j| {
                let joint = &self.robot.joints[j];
                pose * joint.transform(joint.value(values))
            })
        });
        // `query::distance`'s own path for two support maps, with the hulls' climbing support.
        let [p, q] = self.hulls.map(ConvexHull::support);
        parry3d_f64::query::details::distance_support_map_support_map(&a.inv_mul(&b), &p, &q)
    }
}

/// The variables that move `p` relative to `q`, their bounds, and the weight `w_k` (m per unit
/// of variable `k`) of the module doc.
struct MotionBound {
    dofs: Vec<usize>,
    lower: Vec<f64>,
    upper: Vec<f64>,
    weight: Vec<f64>,
}

impl MotionBound {
    /// `None` when a variable that moves the pair has no finite bounds.
    fn new(robot: &Robot, p: usize, q: usize) -> Option<MotionBound> {
        let (chain_p, chain_q) = relative_chains(robot, p, q);
        let mut bound = MotionBound {
            dofs: Vec::new(),
            lower: Vec::new(),
            upper: Vec::new(),
            weight: Vec::new(),
        };
        for (link, chain) in [(p, chain_p), (q, chain_q)] {
            for (j, rho) in chain_reach(robot, link, &chain) {
                let joint = &robot.joints[j];
                let Drive::Dof {
                    dof, multiplier, ..
                } = joint.drive
                else {
                    continue;
                };
                let k = match bound.dofs.iter().position(|&d| d == dof) {
                    Some(k) => k,
                    None => {
                        let d = &robot.dofs[dof];
                        if !(d.lower.is_finite() && d.upper.is_finite()) {
                            return None;
                        }
                        bound.dofs.push(dof);
                        bound.lower.push(d.lower);
                        bound.upper.push(d.upper);
                        bound.weight.push(0.0);
                        bound.dofs.len() - 1
                    }
                };
                bound.weight[k] += multiplier.abs() * rho;
            }
        }
        Some(bound)
    }
}

/// The joints (indices, root side first) on the tree paths from the lowest common ancestor of
/// `p` and `q` down to `p` and down to `q`.
fn relative_chains(robot: &Robot, p: usize, q: usize) -> (Vec<usize>, Vec<usize>) {
    let up = |mut l: usize| {
        let mut joints = Vec::new();
        while let Some(j) = robot.links[l].parent_joint {
            joints.push(j);
            l = robot.joints[j].parent;
        }
        joints.reverse();
        joints
    };
    let (a, b) = (up(p), up(q));
    let common = a.iter().zip(&b).take_while(|(x, y)| x == y).count();
    (a[common..].to_vec(), b[common..].to_vec())
}

/// For each joint of `chain` (ending at `link`): how far (m) a unit change of the joint's value
/// moves any point of `link`'s hull at most, whatever the configuration. Revolute joints: the
/// largest distance from the joint's origin (on its axis), by the triangle inequality along the
/// chain; prismatic joints: 1.
fn chain_reach(robot: &Robot, link: usize, chain: &[usize]) -> Vec<(usize, f64)> {
    let hull = robot.links[link].hull.as_ref();
    let mut radius = hull.map_or(0.0, |h| {
        h.mesh
            .vertices
            .iter()
            .map(|v| v.coords.norm())
            .fold(0.0, f64::max)
    });
    let mut reach = Vec::with_capacity(chain.len());
    for &j in chain.iter().rev() {
        let joint = &robot.joints[j];
        let rho = match joint.kind {
            JointKind::Prismatic => 1.0,
            JointKind::Revolute | JointKind::Fixed => radius,
        };
        reach.push((j, rho));
        // The joint's child origin lies within |origin| (+ the prismatic travel) of its parent's.
        let travel = match joint.kind {
            JointKind::Prismatic => joint.lower.abs().max(joint.upper.abs()),
            _ => 0.0,
        };
        radius += joint.origin.translation.vector.norm() + travel;
    }
    reach.reverse();
    reach
}

/// A box of the branch and bound, ordered so that the heap pops the smallest lower bound first
/// (ties: the earliest made).
struct Candidate {
    lower: f64,
    order: usize,
    lo: Vec<f64>,
    hi: Vec<f64>,
}

impl Ord for Candidate {
    fn cmp(&self, other: &Self) -> Ordering {
        other
            .lower
            .total_cmp(&self.lower)
            .then(other.order.cmp(&self.order))
    }
}

impl PartialOrd for Candidate {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl PartialEq for Candidate {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}

impl Eq for Candidate {}
