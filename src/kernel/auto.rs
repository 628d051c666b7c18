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

use super::{Fgt, Grid, KernelEvaluator, KernelMoments, Method, SourceLink, Structure};

/// Vector operations of the pair loop per hand sample and block of 8 object samples
/// (distance, exponential, cut-off and four sums: 31 instructions with AVX-512, plus loop).
pub(crate) const DIRECT_COST: f64 = 35.0;

/// Vector operations of the bookkeeping of one interacting (object cell, hand cell) pair:
/// finding it, sorting it, choosing its mode, the leaf tests of its pair loop.
pub(crate) const INTERACTION_COST: f64 = 150.0;

/// Lanes of the widest vectors (f64 under AVX-512).
pub(crate) const VECTOR_LANES: usize = 8;

/// The evaluator `auto` picked for the prepared alpha.
enum Pick {
    Grid(Grid),
    Hybrid(Fgt),
}

/// Picks [`Grid`] or [`Fgt::hybrid`] per kernel width (see the module docs).
pub struct Auto {
    targets: Vec<Point3<f64>>,
    tolerance: f64,
    pick: Pick,
    /// Modelled costs of the candidates at the prepared alpha.
    costs: [(Method, f64); 2],
    /// Counts the picks, so that the structure's generation changes with the evaluator.
    epoch: u64,
}

impl Auto {
    pub fn new(targets: &[Point3<f64>], alpha: f64, tolerance: f64) -> Auto {
        let (pick, costs) = Self::choose(targets, alpha, tolerance);
        Auto {
            targets: targets.to_vec(),
            tolerance,
            pick,
            costs,
            epoch: 0,
        }
    }

    fn choose(targets: &[Point3<f64>], alpha: f64, tolerance: f64) -> (Pick, [(Method, f64); 2]) {
        let grid = Grid::new(targets, alpha, tolerance);
        let hybrid = Fgt::hybrid(targets, alpha, tolerance);
        let costs = [
            (Method::Grid, grid.model_cost()),
            (Method::Hybrid, hybrid.model_cost()),
        ];
        let pick = if costs[1].1 < costs[0].1 {
            Pick::Hybrid(hybrid)
        } else {
            Pick::Grid(grid)
        };
        (pick, costs)
    }

    /// The method picked for the prepared alpha.
    pub fn picked(&self) -> Method {
        match self.pick {
            Pick::Grid(_) => Method::Grid,
            Pick::Hybrid(_) => Method::Hybrid,
        }
    }

    /// The modelled cost (vector operations) of each candidate at the prepared alpha.
    pub fn costs(&self) -> [(Method, f64); 2] {
        self.costs
    }

    fn inner(&self) -> &dyn KernelEvaluator {
        match &self.pick {
            Pick::Grid(g) => g,
            Pick::Hybrid(h) => h,
        }
    }

    fn inner_mut(&mut self) -> &mut dyn KernelEvaluator {
        match &mut self.pick {
            Pick::Grid(g) => g,
            Pick::Hybrid(h) => h,
        }
    }
}

impl KernelEvaluator for Auto {
    fn name(&self) -> &'static str {
        match self.pick {
            Pick::Grid(_) => "auto:grid",
            Pick::Hybrid(_) => "auto:hybrid",
        }
    }

    fn prepare(&mut self, alpha: f64) {
        if alpha == self.alpha() {
            return;
        }
        (self.pick, self.costs) = Self::choose(&self.targets, alpha, self.tolerance);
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
