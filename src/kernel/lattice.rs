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

/// Largest dense cell index (cells of the targets' bounding box); beyond it a hash map.
const MAX_DENSE_CELLS: usize = 1 << 22;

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

fn offset(key: Key, by: Key) -> Key {
    [
        key[0].saturating_add(by[0]),
        key[1].saturating_add(by[1]),
        key[2].saturating_add(by[2]),
    ]
}

/// The cell offsets `o` whose cells can hold a point within `reach` of a point of cell 0: the
/// gap between two cells `o` apart is `(|o_i| - 1)^+ side` along axis `i`.
pub(crate) fn stencil(side: f64, reach: f64) -> Vec<Key> {
    let n = 1 + (reach / side).floor() as i32;
    let mut offsets = Vec::new();
    for i in -n..=n {
        for j in -n..=n {
            for k in -n..=n {
                let gap2: f64 = [i, j, k]
                    .iter()
                    .map(|&o| {
                        let g = (o.abs() - 1).max(0) as f64 * side;
                        g * g
                    })
                    .sum();
                if gap2 < reach * reach {
                    offsets.push([i, j, k]);
                }
            }
        }
    }
    offsets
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

/// Where the cell of a key is.
#[derive(Clone, Debug)]
enum Lookup {
    /// Cell indices over the targets' key box, `u32::MAX` for no cell.
    Dense {
        origin: Key,
        dims: [usize; 3],
        index: Vec<u32>,
    },
    Hashed(HashMap<Key, u32>),
}

/// The targets sorted into cells of side `side`, as padded structure-of-arrays slots. Within a
/// cell the targets are in Morton order of a 4 x 4 x 4 subdivision, so each block of
/// [`LANES`] slots is compact (its bounds prune pairs that the cell's bounds cannot).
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
    /// The smallest and largest cell coordinates along each axis.
    key_lo: Key,
    key_hi: Key,
    lookup: Lookup,
}

/// Morton code of the 4 x 4 x 4 sub-cell of `p` in the cell `key`.
fn sub_cell(p: &Point3<f64>, key: Key, inv_side: f64) -> u32 {
    let sub = |c: f64, k: i32| (((c * inv_side - k as f64) * 4.0) as u32).min(3);
    let (a, b, c) = (sub(p.x, key[0]), sub(p.y, key[1]), sub(p.z, key[2]));
    let spread = |v: u32| (v & 1) | ((v & 2) << 2);
    spread(a) | (spread(b) << 1) | (spread(c) << 2)
}

impl TargetLattice {
    /// Sorts `targets` (m) into cells of side `side` (m).
    pub(crate) fn new(targets: &[Point3<f64>], side: f64) -> TargetLattice {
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
            key_lo: [i32::MAX; 3],
            key_hi: [i32::MIN; 3],
            lookup: Lookup::Hashed(HashMap::new()),
        };
        for run in order.chunk_by(|&a, &b| keys[a as usize] == keys[b as usize]) {
            lattice.push_cell(keys[run[0] as usize], run, targets);
        }
        for c in &lattice.cells {
            for i in 0..3 {
                lattice.key_lo[i] = lattice.key_lo[i].min(c.key[i]);
                lattice.key_hi[i] = lattice.key_hi[i].max(c.key[i]);
            }
        }
        lattice.lookup = Self::index(&lattice.cells, lattice.key_lo, lattice.key_hi);
        lattice
    }

    /// Whether a cell within `n` cells (per axis) of `key` can hold targets.
    pub(crate) fn near(&self, key: Key, n: i32) -> bool {
        (0..3).all(|i| {
            key[i] >= self.key_lo[i].saturating_sub(n) && key[i] <= self.key_hi[i].saturating_add(n)
        })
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

    fn index(cells: &[TargetCell], lo: Key, hi: Key) -> Lookup {
        let dims = [0, 1, 2].map(|i| (hi[i] as i64 - lo[i] as i64 + 1).max(0) as usize);
        let total = dims.iter().try_fold(1usize, |a, &d| a.checked_mul(d));
        match total {
            Some(total) if total <= MAX_DENSE_CELLS && !cells.is_empty() => {
                let mut index = vec![u32::MAX; total];
                for (i, c) in cells.iter().enumerate() {
                    index[Self::dense_position(lo, dims, c.key).unwrap()] = i as u32;
                }
                Lookup::Dense {
                    origin: lo,
                    dims,
                    index,
                }
            }
            _ => Lookup::Hashed(
                cells
                    .iter()
                    .enumerate()
                    .map(|(i, c)| (c.key, i as u32))
                    .collect(),
            ),
        }
    }

    fn dense_position(origin: Key, dims: [usize; 3], key: Key) -> Option<usize> {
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

    /// The index of the cell `key + by`, if it holds targets.
    pub(crate) fn find(&self, key: Key, by: Key) -> Option<usize> {
        let key = offset(key, by);
        match &self.lookup {
            Lookup::Dense {
                origin,
                dims,
                index,
            } => Self::dense_position(*origin, *dims, key)
                .map(|p| index[p])
                .filter(|&i| i != u32::MAX)
                .map(|i| i as usize),
            Lookup::Hashed(map) => map.get(&key).map(|&i| i as usize),
        }
    }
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
    fn stencil_reaches_exactly_the_cells_within_reach() {
        // Side 1: a cell two apart along an axis leaves a gap of 1 there. Reach 1 keeps only
        // the 27 neighbours (gap 0); reach 1.5 also keeps cells two apart along one axis
        // (3 axes x 2 signs x 9) or two axes (3 pairs x 4 signs x 3), not all three (gap^2 3).
        assert_eq!(stencil(1.0, 1.0).len(), 27);
        assert_eq!(stencil(1.0, 1.5).len(), 27 + 54 + 36);
    }

    #[test]
    fn cells_cover_every_target_once_with_padded_slots() {
        let targets: Vec<Point3<f64>> = (0..100)
            .map(|i| Point3::new(i as f64 * 0.013, (i % 7) as f64 * 0.01, -0.02))
            .collect();
        let lattice = TargetLattice::new(&targets, 0.05);
        let mut seen = vec![0; targets.len()];
        for c in &lattice.cells {
            assert_eq!(c.start % LANES, 0);
            for s in c.start..c.start + c.len {
                seen[lattice.ids[s] as usize] += 1;
                let p = targets[lattice.ids[s] as usize];
                assert_eq!(key_of(&p, 1.0 / lattice.side), c.key);
                assert_eq!(
                    lattice
                        .find(c.key, [0, 0, 0])
                        .map(|i| &lattice.cells[i].key),
                    Some(&c.key)
                );
            }
        }
        assert!(seen.iter().all(|&n| n == 1));
        assert_eq!(lattice.x.len(), lattice.block_bounds.len() * LANES);
        assert_eq!(lattice.find([1000, 0, 0], [0, 0, 0]), None);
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
