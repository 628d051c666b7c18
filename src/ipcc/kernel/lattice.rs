//! Uniform cell lattices anchored at the origin (cell `k` along an axis is `[k s, (k + 1) s)`):
//! the object samples (targets) sorted into cells once per kernel width, and the hand samples
//! (sources) binned into the same cells at every evaluation.

use std::collections::HashMap;

use nalgebra::{Point3, Vector3};

use super::Cell;

/// Integer coordinates of a cell.
pub(crate) type Key = [i32; 3];

/// Targets per lane block: each cell's slots are padded to a multiple of this (the widest
/// vector, 8 lanes of f64), so every loop over targets runs over whole blocks.
pub(crate) const LANES: usize = 8;

/// Largest dense index of cell groups (groups of the targets' bounding box); beyond it a
/// hash map.
const MAX_DENSE_GROUPS: usize = 1 << 22;

/// A (target cell, link block, source cell) triple within reach.
pub(crate) type Interaction = (u32, u32, u32);

/// An axis-aligned bounding box, m; empty when `lo > hi`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Aabb {
    pub lo: [f64; 3],
    pub hi: [f64; 3],
}

impl Aabb {
    pub(crate) const EMPTY: Aabb = Aabb {
        lo: [f64::INFINITY; 3],
        hi: [f64::NEG_INFINITY; 3],
    };

    pub(crate) fn add(&mut self, p: [f64; 3]) {
        for ((lo, hi), c) in self.lo.iter_mut().zip(&mut self.hi).zip(p) {
            *lo = lo.min(c);
            *hi = hi.max(c);
        }
    }

    /// Squared distance between the closest points of two boxes (0 when they overlap,
    /// infinite when one is empty), m^2.
    pub(crate) fn distance_squared(&self, other: &Aabb) -> f64 {
        (0..3)
            .map(|i| {
                let gap = (other.lo[i] - self.hi[i])
                    .max(self.lo[i] - other.hi[i])
                    .max(0.0);
                gap * gap
            })
            .sum()
    }
}

/// `floor(v)` as an integer, saturating at the `i32` range (NaN gives 0), without the libm
/// call that `f64::floor` is on baseline x86-64.
fn floor_i32(v: f64) -> i32 {
    let t = v as i32;
    if (t as f64) > v {
        t.saturating_sub(1)
    } else {
        t
    }
}

/// The cell of `p` for cells of side `1 / inv_side` (saturating, so absurd coordinates land in
/// far-away cells instead of wrapping).
pub(crate) fn key_of(p: &Point3<f64>, inv_side: f64) -> Key {
    [
        floor_i32(p.x * inv_side),
        floor_i32(p.y * inv_side),
        floor_i32(p.z * inv_side),
    ]
}

/// The cells of `points` and their order by (cell, Morton code of the 4 x 4 x 4 sub-cell,
/// index): within a cell, consecutive points are close.
fn cell_order(points: &[Point3<f64>], inv_side: f64) -> (Vec<Key>, Vec<u32>) {
    let keys: Vec<Key> = points.iter().map(|p| key_of(p, inv_side)).collect();
    let mut sortable: Vec<(Key, u32, u32)> = points
        .iter()
        .zip(&keys)
        .enumerate()
        .map(|(i, (p, &k))| (k, sub_cell(p, k, inv_side), i as u32))
        .collect();
    sortable.sort_unstable();
    (keys, sortable.into_iter().map(|(_, _, i)| i).collect())
}

/// The cell of `key` for the viewer.
pub(crate) fn cell_box(key: Key, side: f64) -> Cell {
    let centre = |k: i32| (k as f64 + 0.5) * side;
    Cell {
        centre: Point3::new(centre(key[0]), centre(key[1]), centre(key[2])),
        half_extent: Vector3::repeat(side / 2.0),
    }
}

/// One cell of targets: slots `start .. start + padded(len)` of the lattice.
#[derive(Clone, Debug)]
pub(crate) struct TargetCell {
    pub key: Key,
    pub start: usize,
    /// Number of real targets (the rest of the padded slots repeat the first one).
    pub len: usize,
    pub bounds: Aabb,
}

impl TargetCell {
    /// Number of slots, a multiple of [`LANES`].
    pub(crate) fn slots(&self) -> usize {
        self.len.div_ceil(LANES) * LANES
    }
}

/// Where the group of a key is.
#[derive(Clone, Debug)]
enum KeyIndex {
    /// Group indices over the groups' key box, `u32::MAX` for none.
    Dense {
        origin: Key,
        dims: [usize; 3],
        index: Vec<u32>,
    },
    Hashed(HashMap<Key, u32>),
}

impl KeyIndex {
    fn new(keys: &[Key]) -> KeyIndex {
        let mut lo = [i32::MAX; 3];
        let mut hi = [i32::MIN; 3];
        for k in keys {
            for i in 0..3 {
                lo[i] = lo[i].min(k[i]);
                hi[i] = hi[i].max(k[i]);
            }
        }
        let dims = [0, 1, 2].map(|i| (hi[i] as i64 - lo[i] as i64 + 1).max(0) as usize);
        let total = dims.iter().try_fold(1usize, |a, &d| a.checked_mul(d));
        match total {
            Some(total) if total <= MAX_DENSE_GROUPS && !keys.is_empty() => {
                let mut index = vec![u32::MAX; total];
                for (i, &k) in keys.iter().enumerate() {
                    index[Self::position(lo, dims, k).unwrap()] = i as u32;
                }
                KeyIndex::Dense {
                    origin: lo,
                    dims,
                    index,
                }
            }
            _ => KeyIndex::Hashed(
                keys.iter()
                    .enumerate()
                    .map(|(i, &k)| (k, i as u32))
                    .collect(),
            ),
        }
    }

    fn position(origin: Key, dims: [usize; 3], key: Key) -> Option<usize> {
        let mut position = 0;
        for i in 0..3 {
            let d = key[i] as i64 - origin[i] as i64;
            if d < 0 || d >= dims[i] as i64 {
                return None;
            }
            position = position * dims[i] + d as usize;
        }
        Some(position)
    }

    fn get(&self, key: Key) -> Option<usize> {
        match self {
            KeyIndex::Dense {
                origin,
                dims,
                index,
            } => Self::position(*origin, *dims, key)
                .map(|p| index[p])
                .filter(|&i| i != u32::MAX)
                .map(|i| i as usize),
            KeyIndex::Hashed(map) => map.get(&key).map(|&i| i as usize),
        }
    }
}

/// The targets sorted into cells of side `side`, as padded structure-of-arrays slots, and the
/// cells into groups at least `reach` wide for finding the cells near a box. Within a cell the
/// targets are in Morton order of a 4 x 4 x 4 subdivision, so each block of [`LANES`] slots is
/// compact (its bounds prune pairs that the cell's bounds cannot).
#[derive(Clone, Debug)]
pub(crate) struct TargetLattice {
    pub side: f64,
    pub cells: Vec<TargetCell>,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub z: Vec<f64>,
    /// The target of each slot (padding slots repeat a real one).
    pub ids: Vec<u32>,
    /// Bounds of each block of [`LANES`] slots.
    pub block_bounds: Vec<Aabb>,
    /// Cells per group side: groups of `group x group x group` cells are at least the reach
    /// wide, so the cells near a box lie in at most 3 x 3 x 3 groups.
    group: i32,
    groups: KeyIndex,
    /// The cells of group `g` are `group_cells[group_starts[g] .. group_starts[g + 1]]`.
    group_starts: Vec<u32>,
    group_cells: Vec<u32>,
}

/// Morton code of the 4 x 4 x 4 sub-cell of `p` in the cell `key`.
fn sub_cell(p: &Point3<f64>, key: Key, inv_side: f64) -> u32 {
    let sub = |c: f64, k: i32| (((c * inv_side - k as f64) * 4.0) as u32).min(3);
    let (a, b, c) = (sub(p.x, key[0]), sub(p.y, key[1]), sub(p.z, key[2]));
    let spread = |v: u32| (v & 1) | ((v & 2) << 2);
    spread(a) | (spread(b) << 1) | (spread(c) << 2)
}

impl TargetLattice {
    /// Sorts `targets` (m) into cells of side `side` (m), grouped for queries within `reach`.
    pub(crate) fn new(targets: &[Point3<f64>], side: f64, reach: f64) -> TargetLattice {
        assert!(targets.len() < u32::MAX as usize, "too many object samples");
        let (keys, order) = cell_order(targets, 1.0 / side);
        let mut lattice = TargetLattice {
            side,
            cells: Vec::new(),
            x: Vec::new(),
            y: Vec::new(),
            z: Vec::new(),
            ids: Vec::new(),
            block_bounds: Vec::new(),
            group: ((reach / side).ceil() as i32).max(1),
            groups: KeyIndex::Hashed(HashMap::new()),
            group_starts: Vec::new(),
            group_cells: Vec::new(),
        };
        for run in order.chunk_by(|&a, &b| keys[a as usize] == keys[b as usize]) {
            lattice.push_cell(keys[run[0] as usize], run, targets);
        }
        lattice.build_groups();
        lattice
    }

    fn push_cell(&mut self, key: Key, members: &[u32], targets: &[Point3<f64>]) {
        let mut cell = TargetCell {
            key,
            start: self.ids.len(),
            len: members.len(),
            bounds: Aabb::EMPTY,
        };
        let slots = cell.slots();
        for s in 0..slots {
            let id = members[if s < members.len() { s } else { 0 }];
            let p = targets[id as usize];
            self.x.push(p.x);
            self.y.push(p.y);
            self.z.push(p.z);
            self.ids.push(id);
            if s % LANES == 0 {
                self.block_bounds.push(Aabb::EMPTY);
            }
            self.block_bounds.last_mut().unwrap().add(p.coords.into());
            cell.bounds.add(p.coords.into());
        }
        self.cells.push(cell);
    }

    fn group_of(&self, key: Key) -> Key {
        key.map(|k| k.div_euclid(self.group))
    }

    fn build_groups(&mut self) {
        let mut by_group: Vec<(Key, u32)> = (0..self.cells.len())
            .map(|c| (self.group_of(self.cells[c].key), c as u32))
            .collect();
        by_group.sort_unstable();
        let mut keys = Vec::new();
        for run in by_group.chunk_by(|a, b| a.0 == b.0) {
            keys.push(run[0].0);
            self.group_starts.push(self.group_cells.len() as u32);
            self.group_cells.extend(run.iter().map(|&(_, c)| c));
        }
        self.group_starts.push(self.group_cells.len() as u32);
        self.groups = KeyIndex::new(&keys);
    }

    /// Appends to `out` the cells whose bounds are closer than `reach` (m) to `bounds`, in a
    /// fixed order; `reach` must not exceed the one the lattice was built for.
    pub(crate) fn cells_near(&self, bounds: &Aabb, reach: f64, out: &mut Vec<u32>) {
        let group_side = self.side * self.group as f64;
        let range = |i: usize| {
            let lo = floor_i32((bounds.lo[i] - reach) / group_side);
            let hi = floor_i32((bounds.hi[i] + reach) / group_side);
            lo..=hi
        };
        let reach2 = reach * reach;
        for gx in range(0) {
            for gy in range(1) {
                for gz in range(2) {
                    let Some(g) = self.groups.get([gx, gy, gz]) else {
                        continue;
                    };
                    let members = self.group_starts[g] as usize..self.group_starts[g + 1] as usize;
                    out.extend(self.group_cells[members].iter().filter(|&&c| {
                        self.cells[c as usize].bounds.distance_squared(bounds) < reach2
                    }));
                }
            }
        }
    }
}

/// Every (target cell, link block, source cell) triple whose bounds are closer than `reach`,
/// sorted (a stable counting sort by target cell of the triples made in (block, source cell)
/// order).
pub(crate) fn interactions(
    lattice: &TargetLattice,
    bins: &[SourceBins],
    reach: f64,
) -> Vec<Interaction> {
    interactions_at_most(lattice, bins, reach, usize::MAX).unwrap_or_default()
}

/// [`interactions`] when there are at most `max` of them, `None` (found as soon as there are
/// more) when there are more: a cost model that only asks whether the pairs alone cost more
/// than a bound stops there.
pub(crate) fn interactions_at_most(
    lattice: &TargetLattice,
    bins: &[SourceBins],
    reach: f64,
    max: usize,
) -> Option<Vec<Interaction>> {
    let mut found = Vec::new();
    let mut near = Vec::new();
    for (block, bin) in bins.iter().enumerate() {
        for sc in 0..bin.len() {
            near.clear();
            lattice.cells_near(&bin.bounds[sc], reach, &mut near);
            found.extend(near.iter().map(|&tc| (tc, block as u32, sc as u32)));
            if found.len() > max {
                return None;
            }
        }
    }
    let mut next = vec![0usize; lattice.cells.len() + 1];
    for p in &found {
        next[p.0 as usize + 1] += 1;
    }
    for i in 1..next.len() {
        next[i] += next[i - 1];
    }
    let mut sorted = vec![(0, 0, 0); found.len()];
    for p in found {
        let slot = &mut next[p.0 as usize];
        sorted[*slot] = p;
        *slot += 1;
    }
    Some(sorted)
}

/// Sources per leaf: the pair loop visits a leaf only if its bounds are within reach of the
/// target block's, so pairs are pruned at the scale of 8 targets x 16 sources.
pub(crate) const SOURCE_LEAF: usize = 16;

/// The sources of one link binned into lattice cells, each cell cut into leaves of up to
/// [`SOURCE_LEAF`] samples in Morton order of a 4 x 4 x 4 subdivision (ties in sample order).
/// Cell `c` holds the leaves `leaves[c] .. leaves[c + 1]`, leaf `f` the sorted samples
/// `leaf_starts[f] .. leaf_starts[f + 1]`.
#[derive(Clone, Debug, Default)]
pub(crate) struct SourceBins {
    pub keys: Vec<Key>,
    pub bounds: Vec<Aabb>,
    pub leaves: Vec<u32>,
    pub leaf_starts: Vec<u32>,
    pub leaf_bounds: Vec<Aabb>,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub z: Vec<f64>,
}

impl SourceBins {
    /// Bins `points` (m) into cells of side `1 / inv_side`.
    pub(crate) fn new(points: &[Point3<f64>], inv_side: f64) -> SourceBins {
        let (keys, order) = cell_order(points, inv_side);
        let mut bins = SourceBins::default();
        for run in order.chunk_by(|&a, &b| keys[a as usize] == keys[b as usize]) {
            bins.keys.push(keys[run[0] as usize]);
            bins.leaves.push(bins.leaf_bounds.len() as u32);
            let mut bounds = Aabb::EMPTY;
            for leaf in run.chunks(SOURCE_LEAF) {
                bins.leaf_starts.push(bins.x.len() as u32);
                let mut leaf_bounds = Aabb::EMPTY;
                for &i in leaf {
                    let p = points[i as usize];
                    bins.x.push(p.x);
                    bins.y.push(p.y);
                    bins.z.push(p.z);
                    leaf_bounds.add(p.coords.into());
                }
                bounds.add(leaf_bounds.lo);
                bounds.add(leaf_bounds.hi);
                bins.leaf_bounds.push(leaf_bounds);
            }
            bins.bounds.push(bounds);
        }
        bins.leaves.push(bins.leaf_bounds.len() as u32);
        bins.leaf_starts.push(bins.x.len() as u32);
        bins
    }

    /// Number of occupied cells.
    pub(crate) fn len(&self) -> usize {
        self.keys.len()
    }

    /// The sorted samples of cell `c`.
    pub(crate) fn range(&self, c: usize) -> std::ops::Range<usize> {
        self.leaf_starts[self.leaves[c] as usize] as usize
            ..self.leaf_starts[self.leaves[c + 1] as usize] as usize
    }

    /// Number of samples in cell `c`.
    pub(crate) fn count(&self, c: usize) -> usize {
        self.range(c).len()
    }

    /// Appends to `runs` the sample ranges of the leaves of cell `c` within `reach2` (squared
    /// distance) of `bounds`, merging adjacent leaves.
    pub(crate) fn runs_near(
        &self,
        c: usize,
        bounds: &Aabb,
        reach2: f64,
        runs: &mut Vec<(u32, u32)>,
    ) {
        if bounds.distance_squared(&self.bounds[c]) >= reach2 {
            return;
        }
        for f in self.leaves[c] as usize..self.leaves[c + 1] as usize {
            if bounds.distance_squared(&self.leaf_bounds[f]) < reach2 {
                let (start, end) = (self.leaf_starts[f], self.leaf_starts[f + 1]);
                match runs.last_mut() {
                    Some(last) if last.1 == start => last.1 = end,
                    _ => runs.push((start, end)),
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cells_cover_every_target_once_with_padded_slots() {
        let targets: Vec<Point3<f64>> = (0..100)
            .map(|i| Point3::new(i as f64 * 0.013, (i % 7) as f64 * 0.01, -0.02))
            .collect();
        let lattice = TargetLattice::new(&targets, 0.05, 0.12);
        let mut seen = vec![0; targets.len()];
        for c in &lattice.cells {
            assert_eq!(c.start % LANES, 0);
            for s in c.start..c.start + c.len {
                seen[lattice.ids[s] as usize] += 1;
                let p = targets[lattice.ids[s] as usize];
                assert_eq!(key_of(&p, 1.0 / lattice.side), c.key);
            }
        }
        assert!(seen.iter().all(|&n| n == 1));
        assert_eq!(lattice.x.len(), lattice.block_bounds.len() * LANES);
        // Every cell near a query box, and only those, by brute force.
        for (i, q) in [[0.3, 0.05, -0.02], [0.7, 0.0, 0.05], [5.0, 0.0, 0.0]]
            .iter()
            .enumerate()
        {
            let mut query = Aabb::EMPTY;
            query.add(*q);
            query.add([q[0] + 0.01, q[1] + 0.02, q[2]]);
            let mut near = Vec::new();
            lattice.cells_near(&query, 0.12, &mut near);
            near.sort_unstable();
            let expected: Vec<u32> = (0..lattice.cells.len() as u32)
                .filter(|&c| lattice.cells[c as usize].bounds.distance_squared(&query) < 0.0144)
                .collect();
            assert_eq!(near, expected, "query {i}");
            assert_eq!(near.is_empty(), i == 2);
        }
    }

    #[test]
    fn box_distance() {
        let mut a = Aabb::EMPTY;
        a.add([0.0, 0.0, 0.0]);
        a.add([1.0, 1.0, 1.0]);
        let mut b = Aabb::EMPTY;
        b.add([4.0, 5.0, 0.5]);
        assert_eq!(a.distance_squared(&b), 9.0 + 16.0);
        assert_eq!(a.distance_squared(&Aabb::EMPTY), f64::INFINITY);
    }
}
