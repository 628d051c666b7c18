//! The truncated direct sum: only pairs closer than the cut-off radius `R`
//! ([`cutoff_radius`]), found through a lattice of cells of side `R / 2` or `R` built over the
//! object samples once per kernel width.
//!
//! At each evaluation the hand samples of every link are binned into the same cells; a
//! (target cell, source cell) pair is visited only if their bounding boxes are closer than `R`,
//! and within it a block of [`LANES`] targets only if the block's bounds are. The pair loop
//! ([`direct::accumulate`]) drops the remaining pairs beyond `R` exactly, so the result is the
//! sum over the pairs within `R` and the accuracy contract of [`crate::ipcc::kernel`] holds with
//! the cut-off error alone (plus the 1e-15 relative error of the exponential).

use super::auto::{DIRECT_COST, INTERACTION_COST};
use super::direct::{self, Points};
use super::lattice::{cell_box, interactions, Interaction, SourceBins, TargetLattice, LANES};
use super::simd::Isa;
use super::{
    cutoff_radius, map_by_work, KernelEvaluator, KernelMoments, MomentEntry, SourceLink, Structure,
    StructureTracker,
};
use nalgebra::{Point3, Vector3};

/// Cells of side `R / 2` are used when they hold at least this many targets on average, else
/// cells of side `R`: smaller cells visit fewer pairs beyond `R` but cost more cell tests per
/// source cell, which only pays while the cells are well filled (measured on the mug at
/// densities 2 and 8: the break-even lies between 10 and 40).
const MIN_TARGETS_PER_HALF_CELL: f64 = 24.0;

/// The share of the interacting cells' pairs that the leaf bounds leave to the pair loop
/// (measured on the mug: 0.4 to 0.6 at densities 2 to 8).
const VISITED_FRACTION: f64 = 0.5;

/// The truncated direct sum over a cell lattice (see the module docs).
#[derive(Clone, Debug)]
pub struct Grid {
    targets: Vec<Point3<f64>>,
    tolerance: f64,
    alpha: f64,
    reach: f64,
    lattice: TargetLattice,
    isa: Isa,
    structure: StructureTracker,
}

impl Grid {
    /// The evaluator over the object samples `targets` (m) for kernel width `alpha` (m^2) and
    /// the error bound `tolerance` (see [`crate::ipcc::kernel`]).
    pub fn new(targets: &[Point3<f64>], alpha: f64, tolerance: f64) -> Grid {
        let mut grid = Grid {
            targets: targets.to_vec(),
            tolerance,
            alpha: f64::NAN,
            reach: f64::NAN,
            lattice: TargetLattice::new(&[], 1.0, 1.0),
            isa: Isa::detect(),
            structure: StructureTracker::default(),
        };
        grid.prepare(alpha);
        grid
    }

    /// The cell side, m.
    pub fn cell_side(&self) -> f64 {
        self.lattice.side
    }

    /// The (object sample, hand sample) pairs of the interacting cells: an upper bound of the
    /// pair loop's work.
    fn pairs_visited(&self, pairs: &[Interaction], bins: &[SourceBins]) -> f64 {
        pairs
            .iter()
            .map(|&(tc, block, sc)| {
                let sources = bins[block as usize].count(sc as usize);
                self.lattice.cells[tc as usize].slots() as f64 * sources as f64
            })
            .sum()
    }

    /// The modelled cost (vector operations) of one evaluation with the object samples
    /// themselves as the hand samples: a hand sampled at the same radius as the object and
    /// touching it everywhere. [`super::Auto`] compares it with the other methods' (see
    /// `auto.rs` for the calibration).
    pub fn model_cost(&self) -> f64 {
        self.model_cost_for(&[&self.targets])
    }

    pub fn model_cost_for(&self, sources: &[&[Point3<f64>]]) -> f64 {
        let bins: Vec<SourceBins> = sources
            .iter()
            .map(|s| SourceBins::new(s, 1.0 / self.lattice.side))
            .collect();
        let pairs = interactions(&self.lattice, &bins, self.reach);
        let blocks_x_sources = self.pairs_visited(&pairs, &bins) / LANES as f64;
        blocks_x_sources * DIRECT_COST * VISITED_FRACTION + pairs.len() as f64 * INTERACTION_COST
    }

    /// The entries of one target cell from its interactions (sorted by link block), in
    /// (link block, target) order.
    fn cell_moments(&self, pairs: &[Interaction], bins: &[SourceBins]) -> Vec<MomentEntry> {
        let lattice = &self.lattice;
        let cell = &lattice.cells[pairs[0].0 as usize];
        let (inv_alpha, reach2) = (1.0 / self.alpha, self.reach * self.reach);
        let mut entries = Vec::new();
        let mut runs = Vec::new();
        for group in pairs.chunk_by(|p, q| p.1 == q.1) {
            let block = group[0].1;
            let bin = &bins[block as usize];
            let sources = Points {
                x: &bin.x,
                y: &bin.y,
                z: &bin.z,
            };
            for first in (cell.start..cell.start + cell.len).step_by(LANES) {
                let bounds = &lattice.block_bounds[first / LANES];
                runs.clear();
                for &(_, _, sc) in group {
                    bin.runs_near(sc as usize, bounds, reach2, &mut runs);
                }
                if runs.is_empty() {
                    continue;
                }
                let slots = first..first + LANES;
                let targets = Points {
                    x: &lattice.x[slots.clone()],
                    y: &lattice.y[slots.clone()],
                    z: &lattice.z[slots],
                };
                let sums = direct::accumulate(self.isa, targets, sources, &runs, inv_alpha, reach2);
                let real = LANES.min(cell.start + cell.len - first);
                for (l, &id) in lattice.ids[first..first + real].iter().enumerate() {
                    if sums[0][l] > 0.0 {
                        let u = Vector3::new(sums[1][l], sums[2][l], sums[3][l]);
                        let x = &self.targets[id as usize];
                        entries.push(MomentEntry::new(id, block, x, sums[0][l], u));
                    }
                }
            }
        }
        entries
    }
}

/// Merges per-cell entry lists into one list sorted by (target, block): a counting sort by
/// target (each target's entries come from one cell, already in block order).
pub(crate) fn merge_by_target(target_count: usize, parts: &[Vec<MomentEntry>]) -> Vec<MomentEntry> {
    let mut next = vec![0usize; target_count + 1];
    for e in parts.iter().flatten() {
        next[e.target as usize + 1] += 1;
    }
    for i in 1..next.len() {
        next[i] += next[i - 1];
    }
    let empty = MomentEntry {
        target: 0,
        block: 0,
        m: [0.0; 7],
    };
    let mut merged = vec![empty; next[target_count]];
    for e in parts.iter().flatten() {
        let slot = &mut next[e.target as usize];
        merged[*slot] = *e;
        *slot += 1;
    }
    merged
}

impl KernelEvaluator for Grid {
    fn name(&self) -> &'static str {
        "grid"
    }

    fn prepare(&mut self, alpha: f64) {
        if alpha == self.alpha {
            return;
        }
        assert!(alpha > 0.0 && alpha.is_finite(), "kernel width {alpha} m^2");
        self.alpha = alpha;
        self.reach = cutoff_radius(alpha, self.tolerance);
        let half = TargetLattice::new(&self.targets, self.reach / 2.0, self.reach);
        let filled =
            self.targets.len() as f64 >= MIN_TARGETS_PER_HALF_CELL * half.cells.len() as f64;
        self.lattice = if filled {
            half
        } else {
            TargetLattice::new(&self.targets, self.reach, self.reach)
        };
        self.structure.reset();
    }

    fn alpha(&self) -> f64 {
        self.alpha
    }

    fn moments(&mut self, sources: &[SourceLink<'_>]) -> KernelMoments {
        let inv_side = 1.0 / self.lattice.side;
        let count: usize = sources.iter().map(|s| s.points.len()).sum();
        let bins = map_by_work(sources, 100.0 * count as f64, |s| {
            SourceBins::new(s.points, inv_side)
        });
        let pairs = interactions(&self.lattice, &bins, self.reach);
        let work = self.pairs_visited(&pairs, &bins);
        let tasks: Vec<&[Interaction]> = pairs.chunk_by(|p, q| p.0 == q.0).collect();
        let parts = map_by_work(&tasks, work, |task| self.cell_moments(task, &bins));
        let (lattice, side) = (&self.lattice, self.lattice.side);
        self.structure
            .update(tasks.iter().map(|t| t[0].0).collect(), |c| {
                cell_box(lattice.cells[c as usize].key, side)
            });
        KernelMoments::new(
            sources.iter().map(|s| s.link).collect(),
            self.targets.len(),
            merge_by_target(self.targets.len(), &parts),
        )
    }

    fn structure(&self) -> Structure {
        self.structure.get()
    }
}
