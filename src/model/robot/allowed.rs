//! The allowed-collision matrix: link pairs that may touch, and so are neither kept apart by
//! the planner nor counted as self-collision by the judge.
//!
//! Derived as MoveIt's setup assistant derives its matrix, from the model alone: adjacent
//! links (always allowed, [`super::pairs::non_adjacent_pairs`] leaves them out), pairs whose
//! hulls intersect at the default pose (collision meshes that overlap at rest, as real URDFs
//! have them: a thumb's base inside the palm's mesh), and pairs that intersect in (nearly) every
//! one of [`RANDOM_POSES`] random joint samples. To these a scene adds the pairs an SRDF
//! disables (`<disable_collisions link1= link2=>`, from `robot.srdf` or the `.srdf` beside the
//! URDF) and its own `robot.allow_collision`.

use std::path::Path;

use super::pairs::non_adjacent_pairs;
use super::{Robot, RobotError};
use crate::model::kinematics::{link_poses, Configuration};
use crate::util::rng::SplitMix64;

/// Random joint samples of the "always in collision" test, and the share of them a pair must
/// intersect in to be allowed (MoveIt: 95%).
pub const RANDOM_POSES: usize = 200;
pub const ALWAYS_SHARE: f64 = 0.95;

/// Why a pair of links may touch.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum AllowReason {
    /// Parent and child (or joined only through links without geometry).
    Adjacent,
    /// Their hulls intersect at the default pose.
    Default,
    /// Their hulls intersect in (nearly) every random pose.
    Always,
    /// An SRDF's `disable_collisions`.
    Srdf,
    /// The scene's `robot.allow_collision`.
    Scene,
}

impl AllowReason {
    pub fn name(self) -> &'static str {
        match self {
            AllowReason::Adjacent => "adjacent",
            AllowReason::Default => "default",
            AllowReason::Always => "always",
            AllowReason::Srdf => "srdf",
            AllowReason::Scene => "scene",
        }
    }
}

/// A pair `p < q` of links (indices into `Robot::links`) allowed to touch, and why.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct AllowedPair {
    pub p: usize,
    pub q: usize,
    pub reason: AllowReason,
}

/// Whether the hulls of links `p` and `q` intersect at the link `poses`.
fn intersect(robot: &Robot, poses: &[nalgebra::Isometry3<f64>], p: usize, q: usize) -> bool {
    match (&robot.links[p].hull, &robot.links[q].hull) {
        (Some(a), Some(b)) => a.intersects(&poses[p], b, &poses[q]),
        _ => false,
    }
}

/// The pairs the model itself allows (default pose, always in collision), in pair order.
/// Deterministic: the random poses come from a fixed seed.
pub fn derive(robot: &Robot) -> Vec<AllowedPair> {
    let pairs = non_adjacent_pairs(robot);
    let at = |q: Vec<f64>| {
        link_poses(
            robot,
            &Configuration {
                base: nalgebra::Isometry3::identity(),
                q,
            },
        )
    };
    let default = at(robot.default_dofs());
    let mut rng = SplitMix64::new(0x0a11_0ed0);
    let random: Vec<_> = (0..RANDOM_POSES)
        .map(|_| {
            let q = robot
                .dofs
                .iter()
                .map(|d| {
                    let u = rng.uniform();
                    if d.lower.is_finite() && d.upper.is_finite() {
                        d.lower + u * (d.upper - d.lower)
                    } else {
                        d.default_value()
                    }
                })
                .collect();
            at(q)
        })
        .collect();
    let needed = (ALWAYS_SHARE * RANDOM_POSES as f64).ceil() as usize;
    let mut allowed = Vec::new();
    for (p, q) in pairs {
        let reason = if intersect(robot, &default, p, q) {
            AllowReason::Default
        } else if random
            .iter()
            .filter(|poses| intersect(robot, poses, p, q))
            .count()
            >= needed
        {
            AllowReason::Always
        } else {
            continue;
        };
        allowed.push(AllowedPair { p, q, reason });
    }
    allowed
}

/// The link pairs an SRDF file disables (`<disable_collisions link1="a" link2="b"/>`), by
/// index; a link the robot does not have is an error naming the file and the element.
pub fn read_srdf(robot: &Robot, path: &Path) -> Result<Vec<(usize, usize)>, RobotError> {
    let err = |message: String| RobotError::Srdf {
        path: path.to_path_buf(),
        message,
    };
    let text = std::fs::read_to_string(path).map_err(|e| err(format!("cannot read: {e}")))?;
    let doc = roxmltree::Document::parse(&text).map_err(|e| err(format!("not XML: {e}")))?;
    let mut pairs = Vec::new();
    for node in doc
        .descendants()
        .filter(|n| n.has_tag_name("disable_collisions"))
    {
        let line = doc.text_pos_at(node.range().start).row;
        let index = |attribute: &str| {
            let name = node.attribute(attribute).ok_or_else(|| {
                err(format!(
                    "line {line}: <disable_collisions> without `{attribute}`"
                ))
            })?;
            robot.link_index(name).ok_or_else(|| {
                err(format!(
                    "line {line}: <disable_collisions {attribute}=\"{name}\">: the URDF has no \
                     link `{name}`"
                ))
            })
        };
        let (a, b) = (index("link1")?, index("link2")?);
        if a != b {
            pairs.push((a.min(b), a.max(b)));
        }
    }
    Ok(pairs)
}

impl Robot {
    /// Allows links `p` and `q` to touch for `reason`, unless they are allowed already.
    pub fn allow(&mut self, p: usize, q: usize, reason: AllowReason) {
        let (p, q) = (p.min(q), p.max(q));
        if !self.allowed.iter().any(|a| (a.p, a.q) == (p, q)) {
            self.allowed.push(AllowedPair { p, q, reason });
            self.allowed.sort_by_key(|a| (a.p, a.q));
        }
    }

    /// Whether links `p` and `q` may touch (adjacent pairs aside).
    pub fn is_allowed(&self, p: usize, q: usize) -> bool {
        let (p, q) = (p.min(q), p.max(q));
        self.allowed.iter().any(|a| (a.p, a.q) == (p, q))
    }

    /// Every pair of links with hulls that may touch, adjacent ones included, by name, with
    /// the reason, in pair order.
    pub fn disabled_pairs(&self) -> Vec<(String, String, AllowReason)> {
        let checked = non_adjacent_pairs(self);
        let mut out = Vec::new();
        for p in 0..self.links.len() {
            for q in p + 1..self.links.len() {
                if self.links[p].hull.is_none() || self.links[q].hull.is_none() {
                    continue;
                }
                let reason = if !checked.contains(&(p, q)) {
                    AllowReason::Adjacent
                } else if let Some(a) = self.allowed.iter().find(|a| (a.p, a.q) == (p, q)) {
                    a.reason
                } else {
                    continue;
                };
                let name = |l: usize| self.links[l].name.clone();
                out.push((name(p), name(q), reason));
            }
        }
        out
    }
}
