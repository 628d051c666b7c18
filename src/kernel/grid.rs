//! The truncated direct sum: only pairs closer than the cut-off radius `R`
//! ([`cutoff_radius`]), found through a lattice of cells of side `R / 2` built over the object
//! samples once per kernel width.
//!
//! At each evaluation the hand samples of every link are binned into the same cells; a
//! (target cell, source cell) pair is visited only if their bounding boxes are closer than `R`,
//! and within it a block of [`LANES`] targets only if the block's bounds are. The pair loop
//! ([`direct::accumulate`]) drops the remaining pairs beyond `R` exactly, so the result is the
//! sum over the pairs within `R` and the accuracy contract of [`crate::kernel`] holds with
//! the cut-off error alone (plus the 1e-14 relative error of the exponential).

use nalgebra::{Point3, Vector3};
use rayon::prelude::*;

use super::direct::{self, Points};
use super::lattice::{cell_box, stencil, Key, SourceBins, TargetLattice, LANES};
use super::simd::Isa;
use super::{
    cutoff_radius, KernelEvaluator, KernelMoments, MomentEntry, SourceLink, Structure,
    StructureTracker,
};

/// Cells per cut-off radius: smaller cells visit fewer pairs beyond `R` but more cells.
const CELLS_PER_REACH: f64 = 2.0;

/// A (target cell, link block, source cell) triple within reach.
type Interaction = (u32, u32, u32);

/// The truncated direct sum over a cell lattice (see the module docs).
#[derive(Clone, Debug)]
pub struct Grid {
    targets: Vec<Point3<f64>>,
    tolerance: f64,
    alpha: f64,
    reach: f64,
    lattice: TargetLattice,
    stencil: Vec<Key>,
    isa: Isa,
    structure: StructureTracker,
}

impl Grid {
    /// The evaluator over the object samples `targets` (m) for kernel width `alpha` (m^2) and
    /// the error bound `tolerance` (see [`crate::kernel`]).
    pub fn new(targets: &[Point3<f64>], alpha: f64, tolerance: f64) -> Grid {
        let mut grid = Grid {
            targets: targets.to_vec(),
            tolerance,
            alpha: f64::NAN,
            reach: f64::NAN,
            lattice: TargetLattice::new(&[], 1.0),
            stencil: Vec::new(),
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

    /// Every (target cell, link block, source cell) triple whose bounds are within reach,
    /// sorted.
    fn interactions(&self, bins: &[SourceBins]) -> Vec<Interaction> {
        let reach2 = self.reach * self.reach;
        let mut pairs: Vec<Interaction> = bins
            .par_iter()
            .enumerate()
            .flat_map_iter(|(block, bin)| {
                (0..bin.len()).flat_map(move |sc| {
                    self.stencil.iter().filter_map(move |&by| {
                        let tc = self.lattice.find(bin.keys[sc], by)?;
                        let near = self.lattice.cells[tc]
                            .bounds
                            .distance_squared(&bin.bounds[sc])
                            < reach2;
                        near.then_some((tc as u32, block as u32, sc as u32))
                    })
                })
            })
            .collect();
        pairs.sort_unstable();
        pairs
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
                runs.extend(group.iter().filter_map(|&(_, _, sc)| {
                    let sc = sc as usize;
                    (bounds.distance_squared(&bin.bounds[sc]) < reach2)
                        .then(|| (bin.starts[sc], bin.starts[sc + 1]))
                }));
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
                for l in 0..LANES.min(cell.start + cell.len - first) {
                    if sums[0][l] > 0.0 {
                        let id = lattice.ids[first + l];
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
        let side = self.reach / CELLS_PER_REACH;
        self.lattice = TargetLattice::new(&self.targets, side);
        self.stencil = stencil(side, self.reach);
        self.structure.reset();
    }

    fn alpha(&self) -> f64 {
        self.alpha
    }

    fn moments(&mut self, sources: &[SourceLink<'_>]) -> KernelMoments {
        let inv_side = 1.0 / self.lattice.side;
        let bins: Vec<SourceBins> = sources
            .par_iter()
            .map(|s| SourceBins::new(s.points, inv_side))
            .collect();
        let pairs = self.interactions(&bins);
        let tasks: Vec<&[Interaction]> = pairs.chunk_by(|p, q| p.0 == q.0).collect();
        let parts: Vec<Vec<MomentEntry>> = tasks
            .par_iter()
            .map(|task| self.cell_moments(task, &bins))
            .collect();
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
