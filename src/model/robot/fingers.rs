//! The fingers of a hand, read from its kinematic tree: no names or counts are written down per
//! hand.
//!
//! The palm is the lowest common ancestor of the tree's leaves (the link every finger branches
//! from; below a wrist, not the forearm). Each branch of the tree that leaves the palm and has a
//! moving joint is one finger (a thumb is a finger here). A link belongs to its branch's finger,
//! except links joined to the palm by fixed joints only, which move with the palm.

use super::{JointKind, Robot};

/// The fingers of a robot and which finger each link belongs to.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Fingers {
    /// Each finger's name: the name of its first link below the palm.
    pub names: Vec<String>,
    /// For every link (indexed like `robot.links`), its finger; `None` for the palm and links
    /// rigid to it.
    pub of_link: Vec<Option<usize>>,
    /// The palm: the link every finger branches from (the root when the tree does not branch).
    pub palm: usize,
}

impl Fingers {
    /// The fingers of `robot`.
    pub fn of(robot: &Robot) -> Fingers {
        let n = robot.links.len();
        // `path[l]`: the links from the root down to `l`, and whether the joint into each moves.
        let path = |mut l: usize| {
            let mut up = vec![(l, false)];
            while let Some(j) = robot.links[l].parent_joint {
                let joint = &robot.joints[j];
                up.last_mut().expect("starts non-empty").1 = joint.kind != JointKind::Fixed;
                l = joint.parent;
                up.push((l, false));
            }
            up.reverse();
            up
        };
        let mut has_child = vec![false; n];
        for joint in &robot.joints {
            has_child[joint.parent] = true;
        }
        let leaf_paths: Vec<Vec<(usize, bool)>> =
            (0..n).filter(|&l| !has_child[l]).map(path).collect();
        // The palm: the deepest link on every leaf's path.
        let shortest = leaf_paths.iter().map(Vec::len).min().unwrap_or(0);
        let depth = (0..shortest)
            .take_while(|&d| leaf_paths.iter().all(|p| p[d].0 == leaf_paths[0][d].0))
            .count();
        let mut names = Vec::new();
        let mut branch_finger: Vec<Option<usize>> = vec![None; n];
        let of_link = (0..n)
            .map(|l| {
                let p = path(l);
                // Links at or above the palm, and links rigid to it, move with the palm.
                if p.len() <= depth || p[depth..].iter().all(|&(_, moves)| !moves) {
                    return None;
                }
                let branch = p[depth].0;
                Some(*branch_finger[branch].get_or_insert_with(|| {
                    names.push(robot.links[branch].name.clone());
                    names.len() - 1
                }))
            })
            .collect();
        let palm = depth
            .checked_sub(1)
            .and_then(|d| leaf_paths.first().map(|p| p[d].0))
            .unwrap_or(0);
        Fingers {
            names,
            of_link,
            palm,
        }
    }

    /// The names of the fingers with a link among `links` (link indices), in finger order.
    pub fn touching(&self, links: impl IntoIterator<Item = usize>) -> Vec<String> {
        let mut touching = vec![false; self.names.len()];
        for l in links {
            if let Some(f) = self.of_link[l] {
                touching[f] = true;
            }
        }
        self.names
            .iter()
            .zip(touching)
            .filter(|(_, t)| *t)
            .map(|(name, _)| name.clone())
            .collect()
    }
}
