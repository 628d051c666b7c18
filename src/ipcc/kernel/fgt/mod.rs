//! The fast Gauss transform of Sec. V (Algorithm 1), per link, for the weights 1 and the
//! gradient moments: Hermite expansions of the hand samples at their boxes (M2M, Eq. 10-11),
//! translated to Taylor expansions at the object boxes (M2L, Eq. 12-13), evaluated with their
//! gradient at every object sample (L2L, Eq. 12-14; see [`expansion`] for how the gradient
//! moments of Eq. 11 and 13 become the derivative of the local expansion).
//!
//! Boxes: one lattice of side `2 rho sqrt(alpha)` for object and hand samples, `rho = 1/4`
//! kernel widths (smaller if the tolerance demands it). The paper's boxes of side
//! `2 sqrt(alpha)` (`rho = 1`) cannot reach 1e-6 with fewer than 25 terms per axis by the
//! bound of [`bound`]; with `rho = 1/4` the order per axis is 11 for the nearest box pairs and
//! falls to 5 for the farthest: the order is chosen per box offset from that bound, so that
//! every hand sample's contribution is within `tol` (value) and `tol sqrt(alpha)` (`u`) of
//! exact. Box pairs farther apart than the cut-off radius are pruned (the same bound as the
//! grid's cut-off).
//!
//! [`Fgt::hybrid`] is the FIGTree-like variant: per box pair it takes the direct sum (the
//! grid's pair loop, exact within the cut-off) when that is cheaper than the translation, and
//! per (object box, link) it drops the expansion when the evaluation at the object samples
//! would cost more than it saves. Both choices depend on sample counts only, so the result is
//! deterministic.

mod bound;
mod expansion;
mod hermite;

use std::sync::Arc;

use nalgebra::{Point3, Vector3};

use super::auto::{DIRECT_COST, INTERACTION_COST, VECTOR_LANES};
use super::direct::{self, Points};
use super::grid::merge_by_target;
use super::lattice::{
    cell_box, interactions, interactions_at_most, Interaction, Key, SourceBins, TargetLattice,
    LANES,
};
use super::simd::Isa;
use super::{
    cutoff_radius, map_by_work, reach_in_widths, KernelEvaluator, KernelMoments, MomentEntry,
    SourceLink, Structure, StructureTracker,
};
use bound::Tails;

/// Box half-sides tried, in kernel widths: the largest whose orders stay within
/// [`bound::MAX_ORDER`] for every box offset within reach.
const HALF_SIDES: [f64; 4] = [0.25, 0.125, 0.0625, 0.03125];

/// The share of the interacting boxes' pairs that the leaf bounds leave to the pair loop
/// (boxes are smaller than the grid's cells, so fewer pairs are pruned).
const VISITED_FRACTION: f64 = 0.7;

/// The expansions' orders per box offset and the Hermite functions at every offset. In
/// kernel widths they depend on the tolerance only, not on alpha: they are worked out once
/// per evaluator and shared by the plans of every alpha.
#[derive(Debug)]
struct Orders {
    /// The box half-side, kernel widths.
    half_side: f64,
    /// The largest order (the stride of every coefficient tensor).
    p: usize,
    /// Offsets range over `-span ..= span` per axis.
    span: i32,
    /// Order per box offset (0: beyond reach), over the cube of offsets.
    orders: Vec<u8>,
    /// `h_k(k_i 2 rho)` for `k < 2 p` at every axis offset `k_i` (index `k_i + span`).
    hermite: Vec<Vec<f64>>,
}

impl Orders {
    /// The orders of the largest box half-side of [`HALF_SIDES`] that meets `tolerance`.
    fn for_tolerance(tolerance: f64) -> Orders {
        let rho_reach = reach_in_widths(tolerance);
        HALF_SIDES
            .iter()
            .find_map(|&rho| Self::with_half_side(rho, rho_reach, tolerance))
            .unwrap_or_else(|| {
                panic!(
                    "no box size reaches the tolerance {tolerance:e} (outside the checked range)"
                )
            })
    }

    fn with_half_side(rho: f64, rho_reach: f64, tolerance: f64) -> Option<Orders> {
        let tails = Tails::new(rho, rho);
        let side = 2.0 * rho;
        let span = 1 + (rho_reach / side).floor() as i32;
        let n = (2 * span + 1) as usize;
        let mut orders = vec![0u8; n * n * n];
        for (i, order) in orders.iter_mut().enumerate() {
            let k = [i / (n * n), i / n % n, i % n].map(|c| c as i32 - span);
            let gap2: f64 = k
                .iter()
                .map(|&c| ((c.abs() - 1).max(0) as f64 * side).powi(2))
                .sum();
            if gap2 < rho_reach * rho_reach {
                *order = tails.order(k.map(|c| c as f64 * side), tolerance)? as u8;
            }
        }
        let p = *orders.iter().max()? as usize;
        let hermite = (-span..=span)
            .map(|k| hermite::functions(k as f64 * side, 2 * p))
            .collect();
        Some(Orders {
            half_side: rho,
            p,
            span,
            orders,
            hermite,
        })
    }
}

/// Everything that depends on alpha: the box lattice, with the shared [`Orders`].
#[derive(Clone, Debug)]
struct Plan {
    /// `sqrt(alpha)`, m.
    width: f64,
    lattice: TargetLattice,
    orders: Arc<Orders>,
}

impl Plan {
    fn new(targets: &[Point3<f64>], alpha: f64, tolerance: f64, orders: Arc<Orders>) -> Plan {
        let width = alpha.sqrt();
        let side = 2.0 * orders.half_side * width;
        Plan {
            width,
            lattice: TargetLattice::new(targets, side, reach_in_widths(tolerance) * width),
            orders,
        }
    }

    /// Order of the box pair (target key - source key), 0 beyond reach.
    fn order(&self, k: Key) -> usize {
        let Orders { span, orders, .. } = &*self.orders;
        let n = (2 * span + 1) as usize;
        let index = |c: i32| {
            let c = c + span;
            (0..n as i32).contains(&c).then_some(c as usize)
        };
        match (index(k[0]), index(k[1]), index(k[2])) {
            (Some(a), Some(b), Some(c)) => orders[(a * n + b) * n + c] as usize,
            _ => 0,
        }
    }

    fn hermite(&self, k: Key) -> [&[f64]; 3] {
        k.map(|c| &self.orders.hermite[(c + self.orders.span) as usize][..])
    }

    /// Vector operations of one translation of order `q` (three `q x q` by `q x q^2`
    /// products and the index rotations).
    fn translate_cost(q: usize) -> f64 {
        (3 * q * q * (q * q).div_ceil(VECTOR_LANES) + 4 * q * q * q) as f64
    }

    /// Vector operations of the Hermite moments of one hand sample.
    fn moments_cost(&self) -> f64 {
        let p = self.orders.p;
        (p * (p * p).div_ceil(VECTOR_LANES) + p * p) as f64
    }

    /// Vector operations of evaluating an order-`q` local expansion at one block of targets.
    fn evaluate_cost(q: usize) -> f64 {
        (2 * q * q * q + 3 * q * q + 4 * q) as f64
    }
}

/// How a box pair is summed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Mode {
    Direct,
    /// Translation of the given order.
    Expand(usize),
}

/// The fast Gauss transform (see the module docs).
#[derive(Clone, Debug)]
pub struct Fgt {
    targets: Vec<Point3<f64>>,
    tolerance: f64,
    hybrid: bool,
    alpha: f64,
    reach: f64,
    plan: Plan,
    isa: Isa,
    structure: StructureTracker,
}

impl Fgt {
    /// The paper's transform: every box pair within reach through the expansions.
    pub fn new(targets: &[Point3<f64>], alpha: f64, tolerance: f64) -> Fgt {
        Self::build(targets, alpha, tolerance, false)
    }

    /// The FIGTree-like variant: per box pair the cheaper of direct sum and expansion.
    pub fn hybrid(targets: &[Point3<f64>], alpha: f64, tolerance: f64) -> Fgt {
        Self::build(targets, alpha, tolerance, true)
    }

    fn build(targets: &[Point3<f64>], alpha: f64, tolerance: f64, hybrid: bool) -> Fgt {
        assert!(alpha > 0.0 && alpha.is_finite(), "kernel width {alpha} m^2");
        Fgt {
            targets: targets.to_vec(),
            tolerance,
            hybrid,
            alpha,
            reach: cutoff_radius(alpha, tolerance),
            plan: Plan::new(
                targets,
                alpha,
                tolerance,
                Arc::new(Orders::for_tolerance(tolerance)),
            ),
            isa: Isa::detect(),
            structure: StructureTracker::default(),
        }
    }

    /// The box side, m.
    pub fn box_side(&self) -> f64 {
        self.plan.lattice.side
    }

    /// The largest expansion order per axis at the prepared alpha.
    pub fn max_order(&self) -> usize {
        self.plan.orders.p
    }

    /// The box offset (target key - source key) of an interaction.
    fn offset(&self, pair: Interaction, bins: &[SourceBins]) -> Key {
        let t = self.plan.lattice.cells[pair.0 as usize].key;
        let s = bins[pair.1 as usize].keys[pair.2 as usize];
        [0, 1, 2].map(|i| t[i].saturating_sub(s[i]))
    }

    /// The mode of every interaction (see the module docs for the hybrid's rule).
    fn modes(&self, pairs: &[Interaction], bins: &[SourceBins]) -> Vec<Mode> {
        let expand = |pair: Interaction| match self.plan.order(self.offset(pair, bins)) {
            0 => Mode::Direct,
            q => Mode::Expand(q),
        };
        if !self.hybrid {
            return pairs.iter().map(|&pair| expand(pair)).collect();
        }
        let mut modes = Vec::with_capacity(pairs.len());
        for group in pairs.chunk_by(|a, b| (a.0, a.1) == (b.0, b.1)) {
            let blocks = self.plan.lattice.cells[group[0].0 as usize].slots() / LANES;
            let start = modes.len();
            let (mut saving, mut q_eff) = (0.0, 0);
            for &pair in group {
                let count = bins[pair.1 as usize].count(pair.2 as usize);
                let direct = (blocks * count) as f64 * DIRECT_COST * VISITED_FRACTION;
                match expand(pair) {
                    Mode::Expand(q) if Plan::translate_cost(q) < direct => {
                        saving += direct - Plan::translate_cost(q);
                        q_eff = q_eff.max(q);
                        modes.push(Mode::Expand(q));
                    }
                    _ => modes.push(Mode::Direct),
                }
            }
            if saving <= blocks as f64 * Plan::evaluate_cost(q_eff) {
                modes[start..].fill(Mode::Direct);
            }
        }
        modes
    }

    /// The modelled cost (vector operations) of one evaluation with the object samples
    /// themselves as the hand samples, like [`crate::ipcc::kernel::Grid::model_cost`]. The count
    /// stops as soon as it reaches `limit` (every term is positive), and what it has then is
    /// returned: `auto` only asks whether the cost is below the grid's. With an infinite
    /// `limit`, the whole count.
    pub fn model_cost(&self, limit: f64) -> f64 {
        self.model_cost_for(&[&self.targets], limit)
    }

    pub fn model_cost_for(&self, sources: &[&[Point3<f64>]], limit: f64) -> f64 {
        let bins: Vec<SourceBins> = sources
            .iter()
            .map(|s| SourceBins::new(s, 1.0 / self.plan.lattice.side))
            .collect();
        // More pairs than this cost `limit` by their bookkeeping alone (`as` saturates: an
        // infinite limit allows any number).
        let max_pairs = (limit / INTERACTION_COST) as usize;
        let Some(pairs) = interactions_at_most(&self.plan.lattice, &bins, self.reach, max_pairs)
        else {
            return (max_pairs + 1) as f64 * INTERACTION_COST;
        };
        let mut cost = pairs.len() as f64 * INTERACTION_COST;
        if cost >= limit {
            return cost;
        }
        let modes = self.modes(&pairs, &bins);
        let mut expanded: Vec<Vec<bool>> = bins.iter().map(|b| vec![false; b.len()]).collect();
        let mut start = 0;
        for group in pairs.chunk_by(|a, b| (a.0, a.1) == (b.0, b.1)) {
            let blocks = (self.plan.lattice.cells[group[0].0 as usize].slots() / LANES) as f64;
            let mut q_eff = 0;
            for (&(_, b, sc), &mode) in group.iter().zip(&modes[start..]) {
                let count = bins[b as usize].count(sc as usize) as f64;
                match mode {
                    Mode::Direct => cost += blocks * count * DIRECT_COST * VISITED_FRACTION,
                    Mode::Expand(q) => {
                        cost += Plan::translate_cost(q);
                        q_eff = q_eff.max(q);
                        if !expanded[b as usize][sc as usize] {
                            expanded[b as usize][sc as usize] = true;
                            cost += count * self.plan.moments_cost();
                        }
                    }
                }
            }
            if q_eff > 0 {
                cost += blocks * Plan::evaluate_cost(q_eff);
            }
            if cost >= limit {
                return cost;
            }
            start += group.len();
        }
        cost
    }

    /// The Hermite moments of every (block, source cell) some pair expands, indexed
    /// `[block][source cell]` (empty where none is needed).
    fn hermite_moments(
        &self,
        pairs: &[Interaction],
        modes: &[Mode],
        bins: &[SourceBins],
    ) -> Vec<Vec<Vec<f64>>> {
        let mut needed: Vec<(u32, u32)> = pairs
            .iter()
            .zip(modes)
            .filter(|(_, m)| matches!(m, Mode::Expand(_)))
            .map(|(p, _)| (p.1, p.2))
            .collect();
        needed.sort_unstable();
        needed.dedup();
        let p = self.plan.orders.p;
        let (side, inv_width) = (self.plan.lattice.side, 1.0 / self.plan.width);
        let work: f64 = needed
            .iter()
            .map(|&(b, sc)| bins[b as usize].count(sc as usize) as f64)
            .sum::<f64>()
            * (p * p * p) as f64;
        let computed = map_by_work(&needed, work, |&(b, sc)| {
            let bin = &bins[b as usize];
            let range = bin.range(sc as usize);
            let sources = Points {
                x: &bin.x[range.clone()],
                y: &bin.y[range.clone()],
                z: &bin.z[range],
            };
            let centre = cell_box(bin.keys[sc as usize], side).centre;
            let mut moments = vec![0.0; p * p * p];
            expansion::hermite_moments(
                self.isa,
                sources,
                centre.coords.into(),
                inv_width,
                p,
                &mut moments,
            );
            moments
        });
        let mut table: Vec<Vec<Vec<f64>>> =
            bins.iter().map(|b| vec![Vec::new(); b.len()]).collect();
        for (&(b, sc), moments) in needed.iter().zip(computed) {
            table[b as usize][sc as usize] = moments;
        }
        table
    }

    /// The entries of one object box from its interactions and their modes, in (link block,
    /// target) order.
    fn cell_moments(
        &self,
        pairs: &[Interaction],
        modes: &[Mode],
        bins: &[SourceBins],
        moments: &[Vec<Vec<f64>>],
    ) -> Vec<MomentEntry> {
        let plan = &self.plan;
        let (lattice, p) = (&plan.lattice, plan.orders.p);
        let cell = &lattice.cells[pairs[0].0 as usize];
        let centre: [f64; 3] = cell_box(cell.key, lattice.side).centre.coords.into();
        let (inv_alpha, reach2) = (1.0 / self.alpha, self.reach * self.reach);
        let mut entries = Vec::new();
        let (mut local, mut scratch) = (vec![0.0; p * p * p], vec![0.0; 2 * p * p * p]);
        let mut runs = Vec::new();
        let mut start = 0;
        for group in pairs.chunk_by(|a, b| a.1 == b.1) {
            let group_modes = &modes[start..start + group.len()];
            start += group.len();
            let block = group[0].1;
            let bin = &bins[block as usize];
            local.fill(0.0);
            let mut q_eff = 0;
            for (&pair, &mode) in group.iter().zip(group_modes) {
                if let Mode::Expand(q) = mode {
                    let a = &moments[block as usize][pair.2 as usize];
                    let h = plan.hermite(self.offset(pair, bins));
                    expansion::translate(self.isa, a, p, q, h, &mut local, &mut scratch);
                    q_eff = q_eff.max(q);
                }
            }
            expansion::finish_local(&mut local, p, q_eff);
            let sources = Points {
                x: &bin.x,
                y: &bin.y,
                z: &bin.z,
            };
            for first in (cell.start..cell.start + cell.len).step_by(LANES) {
                let bounds = &lattice.block_bounds[first / LANES];
                runs.clear();
                for (&(_, _, sc), _) in group
                    .iter()
                    .zip(group_modes)
                    .filter(|(_, &m)| m == Mode::Direct)
                {
                    bin.runs_near(sc as usize, bounds, reach2, &mut runs);
                }
                if runs.is_empty() && q_eff == 0 {
                    continue;
                }
                let slots = first..first + LANES;
                let targets = Points {
                    x: &lattice.x[slots.clone()],
                    y: &lattice.y[slots.clone()],
                    z: &lattice.z[slots],
                };
                let near = direct::accumulate(self.isa, targets, sources, &runs, inv_alpha, reach2);
                let far = if q_eff > 0 {
                    expansion::local_sums(
                        self.isa,
                        &local,
                        p,
                        q_eff,
                        targets,
                        centre,
                        1.0 / plan.width,
                    )
                } else {
                    [[0.0; LANES]; 4]
                };
                let real = LANES.min(cell.start + cell.len - first);
                for (l, &id) in lattice.ids[first..first + real].iter().enumerate() {
                    let a = near[0][l] + far[0][l];
                    if q_eff > 0 || a > 0.0 {
                        // u = -(sqrt(alpha) / 2) grad_tau a for the expansion's part.
                        let u = Vector3::new(near[1][l], near[2][l], near[3][l])
                            - Vector3::new(far[1][l], far[2][l], far[3][l]) * (plan.width / 2.0);
                        entries.push(MomentEntry::new(
                            id,
                            block,
                            &self.targets[id as usize],
                            a,
                            u,
                        ));
                    }
                }
            }
        }
        entries
    }
}

impl KernelEvaluator for Fgt {
    fn name(&self) -> &'static str {
        if self.hybrid {
            "hybrid"
        } else {
            "fgt"
        }
    }

    fn prepare(&mut self, alpha: f64) {
        if alpha == self.alpha {
            return;
        }
        assert!(alpha > 0.0 && alpha.is_finite(), "kernel width {alpha} m^2");
        self.alpha = alpha;
        self.reach = cutoff_radius(alpha, self.tolerance);
        let orders = Arc::clone(&self.plan.orders);
        self.plan = Plan::new(&self.targets, alpha, self.tolerance, orders);
        self.structure.reset();
    }

    fn alpha(&self) -> f64 {
        self.alpha
    }

    fn moments(&mut self, sources: &[SourceLink<'_>]) -> KernelMoments {
        let lattice = &self.plan.lattice;
        let inv_side = 1.0 / lattice.side;
        let count: usize = sources.iter().map(|s| s.points.len()).sum();
        let bins = map_by_work(sources, 100.0 * count as f64, |s| {
            SourceBins::new(s.points, inv_side)
        });
        let pairs = interactions(lattice, &bins, self.reach);
        let modes = self.modes(&pairs, &bins);
        let moments = self.hermite_moments(&pairs, &modes, &bins);
        let p = self.plan.orders.p;
        let work: f64 = pairs
            .iter()
            .zip(&modes)
            .map(|(&(tc, b, sc), mode)| {
                let slots = lattice.cells[tc as usize].slots() as f64;
                match mode {
                    Mode::Direct => slots * bins[b as usize].count(sc as usize) as f64,
                    Mode::Expand(_) => (3 * p * p * p * p) as f64 + slots * (2 * p * p * p) as f64,
                }
            })
            .sum();
        let mut tasks = Vec::new();
        let mut at = 0;
        for task in pairs.chunk_by(|p, q| p.0 == q.0) {
            tasks.push((task, &modes[at..at + task.len()]));
            at += task.len();
        }
        let parts = map_by_work(&tasks, work, |(task, task_modes)| {
            self.cell_moments(task, task_modes, &bins, &moments)
        });
        let side = lattice.side;
        self.structure
            .update(tasks.iter().map(|t| t.0[0].0).collect(), |c| {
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
