//! `auto`: per kernel width, the fast method with the smallest modelled cost.
//!
//! The model counts the work each method would do with the object samples themselves as the
//! hand samples (the hand is sampled at the same radius; where it touches the object, the
//! local picture is the same), in vector operations: for the grid, the pairs of its
//! interacting cells that survive the leaf bounds at 35 operations per hand sample against 8
//! object samples; for the hybrid transform, the same for its direct box pairs plus the
//! translations, the local evaluations and the Hermite moments of its expanded ones (see
//! [`Fgt::model_cost`]); both plus a fixed cost per interacting cell pair. The counts depend
//! on the object samples, alpha and the tolerance only, so the pick is deterministic. The
//! constants were calibrated against measured times on the mug at densities 2 to 8.

use nalgebra::Point3;

use super::{Fgt, Grid, KernelEvaluator, KernelMoments, SourceLink, Structure};

/// Vector operations of the pair loop per hand sample and block of 8 object samples
/// (distance, exponential, cut-off and four sums: 31 instructions with AVX-512, plus loop).
pub(crate) const DIRECT_COST: f64 = 35.0;

/// Vector operations of the bookkeeping of one interacting (object cell, hand cell) pair:
/// finding it, sorting it, choosing its mode, the leaf tests of its pair loop.
pub(crate) const INTERACTION_COST: f64 = 150.0;

/// Lanes of the widest vectors (f64 under AVX-512).
pub(crate) const VECTOR_LANES: usize = 8;

/// The candidate `auto` picked for the prepared alpha.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Pick {
    Grid,
    Hybrid,
}

/// Picks [`Grid`] or [`Fgt::hybrid`] per kernel width (see the module docs). Both are kept
/// and prepared for every alpha (the transform's expansion orders do not depend on alpha,
/// so only the lattices are rebuilt); the pick is used.
pub struct Auto {
    grid: Grid,
    hybrid: Fgt,
    pick: Pick,
    /// Counts the picks, so that the structure's generation changes with the evaluator.
    epoch: u64,
}

impl Auto {
    pub fn new(targets: &[Point3<f64>], alpha: f64, tolerance: f64) -> Auto {
        let mut auto = Auto {
            grid: Grid::new(targets, alpha, tolerance),
            hybrid: Fgt::hybrid(targets, alpha, tolerance),
            pick: Pick::Grid,
            epoch: 0,
        };
        auto.choose();
        auto
    }

    /// Picks the candidate of the smaller modelled cost at the prepared alpha (the grid on a
    /// tie). The transform's count stops once it passes the grid's.
    fn choose(&mut self) {
        let grid = self.grid.model_cost();
        self.pick = if self.hybrid.model_cost(grid) < grid {
            Pick::Hybrid
        } else {
            Pick::Grid
        };
    }

    fn inner(&self) -> &dyn KernelEvaluator {
        match self.pick {
            Pick::Grid => &self.grid,
            Pick::Hybrid => &self.hybrid,
        }
    }

    fn inner_mut(&mut self) -> &mut dyn KernelEvaluator {
        match self.pick {
            Pick::Grid => &mut self.grid,
            Pick::Hybrid => &mut self.hybrid,
        }
    }
}

impl KernelEvaluator for Auto {
    fn name(&self) -> &'static str {
        match self.pick {
            Pick::Grid => "auto:grid",
            Pick::Hybrid => "auto:hybrid",
        }
    }

    fn prepare(&mut self, alpha: f64) {
        if alpha == self.alpha() {
            return;
        }
        self.grid.prepare(alpha);
        self.hybrid.prepare(alpha);
        self.choose();
        self.epoch += 1;
    }

    fn alpha(&self) -> f64 {
        self.inner().alpha()
    }

    fn moments(&mut self, sources: &[SourceLink<'_>]) -> KernelMoments {
        self.inner_mut().moments(sources)
    }

    fn structure(&self) -> Structure {
        let inner = self.inner().structure();
        Structure {
            generation: (self.epoch << 32) | (inner.generation & 0xffff_ffff),
            cells: inner.cells,
        }
    }
}
