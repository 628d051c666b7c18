//! The kernel-integral grasp quality (Eq. 6) and its exact derivative with respect to the free
//! variables.
//!
//! Discretised with object samples `x` (area `A_o` each) and hand samples `y` (area `A_l` each
//! on link `l`):
//!
//! `G_d(theta) = A_o sum_x g_d(x) sum_l A_l a_l(x)`, and `Q_inf = min_d G_d` (Eq. 1, 6).
//!
//! A link moving with spatial velocity `(v, w)` (world frame, at the origin) changes it at the
//! rate `(2 A_o A_l / alpha) sum_x g_d(x) [u_l(x) . v + (x cross u_l(x)) . w]` (see
//! [`crate::ipcc::kernel`]), so the D directions enter only through one product of the `D x N`
//! support table with the `N x 7L` moment table, taken over the stored (nonzero) moments.

use nalgebra::{DMatrix, Isometry3, Matrix6xX, Point3};

use crate::ipcc::kernel::map_by_work;
use crate::ipcc::kernel::simd::Isa;
use crate::ipcc::kernel::{KernelMoments, MomentEntry, MOMENTS_PER_LINK};
use crate::ipcc::wrench::SupportTable;
use crate::model::kinematics::LinkJacobian;
use crate::model::mesh::SurfaceSamples;

/// `G_d` for every wrench direction and its Jacobian (`Q_inf = min_d G_d` is
/// [`crate::ipcc::sqp::min`] of `g`).
#[derive(Clone, Debug)]
pub struct Quality {
    /// `G_d`, one per direction (N m^4-ish units: support value times area squared).
    pub g: Vec<f64>,
    /// `dG_d / dtheta`, `D x n`.
    pub jacobian: DMatrix<f64>,
}

/// Evaluates `G_d` and `dG_d/dtheta` from the kernel moments.
///
/// `link_weights[i]` is the area per sample of the link of column block `i` of `moments`;
/// `jacobians` are the link-pose derivatives indexed like `Robot::links`.
pub fn evaluate(
    support: &SupportTable,
    object_weight: f64,
    moments: &KernelMoments,
    link_weights: &[f64],
    jacobians: &[LinkJacobian],
    alpha: f64,
) -> Quality {
    let d_count = support.direction_count();
    assert_eq!(
        moments.target_count(),
        support.sample_count(),
        "moments and support differ"
    );
    assert_eq!(
        moments.links.len(),
        link_weights.len(),
        "one weight per link"
    );
    let dimension = jacobians.first().map_or(0, |j| j.linear.ncols());
    let p = support_moments(support, moments);

    let mut g = vec![0.0; d_count];
    let mut jacobian = DMatrix::zeros(d_count, dimension);
    for (block, (&link, &weight)) in moments.links.iter().zip(link_weights).enumerate() {
        let sums = |k: usize| &p[(block * MOMENTS_PER_LINK + k) * d_count..][..d_count];
        for (gd, s) in g.iter_mut().zip(sums(0)) {
            *gd += object_weight * weight * s;
        }
        // Moments 1..7 of the block: sum_x g_d u_l (3) and sum_x g_d (x cross u_l) (3).
        let rates = DMatrix::from_fn(d_count, 6, |d, k| sums(k + 1)[d]);
        let mut twist = Matrix6xX::zeros(dimension);
        twist.rows_mut(0, 3).copy_from(&jacobians[link].linear);
        twist.rows_mut(3, 3).copy_from(&jacobians[link].angular);
        jacobian += (2.0 * object_weight * weight / alpha) * rates * twist;
    }
    Quality { g, jacobian }
}

/// Object samples per tile of the support table in [`support_moments`]: a tile of
/// 256 x 16 values (32 KB) stays in the first-level cache while the entries of its samples
/// stream past it; only the columns of samples with entries are copied into it.
const TILE: usize = 256;

/// The stored moments grouped for the product: `order` lists the entries by
/// (tile, link block, sample); `runs` are its maximal ranges of one (tile, block).
struct Runs {
    order: Vec<u32>,
    runs: Vec<Run>,
}

#[derive(Clone, Copy)]
struct Run {
    tile: usize,
    block: usize,
    range: (usize, usize),
}

impl Runs {
    /// A stable counting sort of the entries (sorted by sample) by (tile, block).
    fn new(moments: &KernelMoments) -> Runs {
        let blocks = moments.links.len();
        let tiles = moments.target_count().div_ceil(TILE);
        let key = |e: &MomentEntry| (e.target as usize / TILE) * blocks + e.block as usize;
        let mut next = vec![0usize; tiles * blocks + 1];
        for e in moments.entries() {
            next[key(e) + 1] += 1;
        }
        for i in 1..next.len() {
            next[i] += next[i - 1];
        }
        let runs = (0..tiles * blocks)
            .filter(|&k| next[k + 1] > next[k])
            .map(|k| Run {
                tile: k / blocks,
                block: k % blocks,
                range: (next[k], next[k + 1]),
            })
            .collect();
        let mut order = vec![0u32; moments.entries().len()];
        for (i, e) in moments.entries().iter().enumerate() {
            let slot = &mut next[key(e)];
            order[*slot] = i as u32;
            *slot += 1;
        }
        Runs { order, runs }
    }
}

/// `P[b][k][d] = sum_x g_d(x) m_k(x, b)` for every stored moment `k` of link block `b` and
/// direction `d`, laid out as `(b * 7 + k) * D + d`: the `D x N` by `N x 7L` product of
/// DESIGN.md over the stored (nonzero) entries only.
///
/// Directions are split into lane blocks computed in parallel; within one, every sum runs
/// over tiles in order and within a tile over the samples in order, so the result depends
/// neither on the number of threads nor on the vector width.
fn support_moments(support: &SupportTable, moments: &KernelMoments) -> Vec<f64> {
    let d_count = support.direction_count();
    let blocks = moments.links.len();
    let runs = Runs::new(moments);
    let isa = Isa::detect();
    let lanes = if isa == Isa::Avx512 { 16 } else { 8 };
    let d_blocks: Vec<usize> = (0..d_count.div_ceil(lanes)).collect();
    let work = (moments.entries().len() * MOMENTS_PER_LINK * d_count) as f64;
    let parts = map_by_work(&d_blocks, work, |&db| {
        let table = SupportTiles {
            values: support.as_slice(),
            samples: support.sample_count(),
            directions: d_count,
            first: db * lanes,
        };
        product_with(isa, table, moments, &runs)
    });
    let mut p = vec![0.0; blocks * MOMENTS_PER_LINK * d_count];
    for (db, part) in parts.iter().enumerate() {
        for (row, chunk) in part.chunks_exact(lanes).enumerate() {
            let first = db * lanes;
            let n = lanes.min(d_count - first);
            p[row * d_count + first..][..n].copy_from_slice(&chunk[..n]);
        }
    }
    p
}

/// The support table (row-major `D x N`) seen from one block of directions `first..`.
#[derive(Clone, Copy)]
struct SupportTiles<'a> {
    values: &'a [f64],
    samples: usize,
    directions: usize,
    first: usize,
}

impl SupportTiles<'_> {
    /// Fills `tile[x - base][j]` with `g_{first + j}(x)` (0 past the last direction) for the
    /// samples `x` of `entries` (sorted by sample): only the columns the products read.
    fn fill<const W: usize>(&self, entries: &[MomentEntry], base: usize, tile: &mut [[f64; W]]) {
        let mut last = u32::MAX;
        for e in entries {
            if e.target == last {
                continue;
            }
            last = e.target;
            let x = e.target as usize;
            let row = &mut tile[x - base];
            for (j, g) in row.iter_mut().enumerate() {
                let d = self.first + j;
                *g = if d < self.directions {
                    self.values[d * self.samples + x]
                } else {
                    0.0
                };
            }
        }
    }
}

/// The sums of one run: `acc[k][j] += m_k(e) g_j(x_e)` over the entries `e` of `order`, each
/// sample's `g` read from `tile[x_e - base]`.
fn run_sum_portable<const W: usize>(
    acc: &mut [[f64; W]; MOMENTS_PER_LINK],
    entries: &[MomentEntry],
    order: &[u32],
    tile: &[[f64; W]],
    base: usize,
) {
    for &i in order {
        let e = &entries[i as usize];
        let g = &tile[e.target as usize - base];
        for (acc_k, &m) in acc.iter_mut().zip(&e.m) {
            for j in 0..W {
                acc_k[j] = m.mul_add(g[j], acc_k[j]);
            }
        }
    }
}

/// [`run_sum_portable`] for 16 directions as two AVX-512 vectors per moment: left to itself
/// the compiler vectorises this loop along the seven moments, with gathers and scatters.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
fn run_sum_avx512(
    acc: &mut [[f64; 16]; MOMENTS_PER_LINK],
    entries: &[MomentEntry],
    order: &[u32],
    tile: &[[f64; 16]],
    base: usize,
) {
    use std::arch::x86_64::*;
    let mut v = [[_mm512_setzero_pd(); 2]; MOMENTS_PER_LINK];
    for (vk, ak) in v.iter_mut().zip(acc.iter()) {
        // SAFETY: `ak` holds 16 values.
        *vk = unsafe {
            [
                _mm512_loadu_pd(ak.as_ptr()),
                _mm512_loadu_pd(ak.as_ptr().add(8)),
            ]
        };
    }
    for &i in order {
        let e = &entries[i as usize];
        let g = &tile[e.target as usize - base];
        // SAFETY: `g` holds 16 values.
        let (g0, g1) = unsafe {
            (
                _mm512_loadu_pd(g.as_ptr()),
                _mm512_loadu_pd(g.as_ptr().add(8)),
            )
        };
        for (vk, &m) in v.iter_mut().zip(&e.m) {
            let m = _mm512_set1_pd(m);
            vk[0] = _mm512_fmadd_pd(m, g0, vk[0]);
            vk[1] = _mm512_fmadd_pd(m, g1, vk[1]);
        }
    }
    for (vk, ak) in v.iter().zip(acc.iter_mut()) {
        // SAFETY: `ak` holds 16 values.
        unsafe {
            _mm512_storeu_pd(ak.as_mut_ptr(), vk[0]);
            _mm512_storeu_pd(ak.as_mut_ptr().add(8), vk[1]);
        }
    }
}

/// [`run_sum_portable`] for 8 directions as two AVX2 vectors per moment. In one pass the
/// fourteen accumulators, the two vectors of `g` and the broadcast moment would need 17 of the
/// 16 vector registers: two accumulators lived on the stack and every entry waited on their
/// store and reload. So the moments are summed in two passes over the entries, 0..4 and 4..7,
/// each sum the same operations in the same order.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn run_sum_avx2(
    acc: &mut [[f64; 8]; MOMENTS_PER_LINK],
    entries: &[MomentEntry],
    order: &[u32],
    tile: &[[f64; 8]],
    base: usize,
) {
    let (low, high) = acc.split_at_mut(4);
    run_sum_avx2_moments::<0, 4>(low, entries, order, tile, base);
    run_sum_avx2_moments::<4, 3>(high, entries, order, tile, base);
}

/// The sums of the `N` moments `FIRST..FIRST + N` of one run (`acc[k]` for moment `FIRST + k`).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn run_sum_avx2_moments<const FIRST: usize, const N: usize>(
    acc: &mut [[f64; 8]],
    entries: &[MomentEntry],
    order: &[u32],
    tile: &[[f64; 8]],
    base: usize,
) {
    use std::arch::x86_64::*;
    let mut v = [[_mm256_setzero_pd(); 2]; N];
    for (vk, ak) in v.iter_mut().zip(acc.iter()) {
        // SAFETY: `ak` holds 8 values.
        *vk = unsafe {
            [
                _mm256_loadu_pd(ak.as_ptr()),
                _mm256_loadu_pd(ak.as_ptr().add(4)),
            ]
        };
    }
    for &i in order {
        let e = &entries[i as usize];
        let g = &tile[e.target as usize - base];
        // SAFETY: `g` holds 8 values.
        let (g0, g1) = unsafe {
            (
                _mm256_loadu_pd(g.as_ptr()),
                _mm256_loadu_pd(g.as_ptr().add(4)),
            )
        };
        for (vk, &m) in v.iter_mut().zip(&e.m[FIRST..]) {
            let m = _mm256_set1_pd(m);
            vk[0] = _mm256_fmadd_pd(m, g0, vk[0]);
            vk[1] = _mm256_fmadd_pd(m, g1, vk[1]);
        }
    }
    for (vk, ak) in v.iter().zip(acc.iter_mut()) {
        // SAFETY: `ak` holds 8 values.
        unsafe {
            _mm256_storeu_pd(ak.as_mut_ptr(), vk[0]);
            _mm256_storeu_pd(ak.as_mut_ptr().add(4), vk[1]);
        }
    }
}

/// One lane block of [`support_moments`]: `out[(b * 7 + k) * W + j]`.
fn product<const W: usize>(
    table: SupportTiles<'_>,
    moments: &KernelMoments,
    runs: &Runs,
    run_sum: impl Fn(&mut [[f64; W]; MOMENTS_PER_LINK], &[u32], &[[f64; W]], usize),
) -> Vec<f64> {
    let mut out = vec![0.0; moments.links.len() * MOMENTS_PER_LINK * W];
    let mut tile = vec![[0.0; W]; TILE];
    let mut loaded = usize::MAX;
    let entries = moments.entries();
    for run in &runs.runs {
        if run.tile != loaded {
            let base = run.tile * TILE;
            let from = entries.partition_point(|e| (e.target as usize) < base);
            let to = entries.partition_point(|e| (e.target as usize) < base + TILE);
            table.fill(&entries[from..to], base, &mut tile);
            loaded = run.tile;
        }
        let mut acc = [[0.0; W]; MOMENTS_PER_LINK];
        let order = &runs.order[run.range.0..run.range.1];
        run_sum(&mut acc, order, &tile, run.tile * TILE);
        let dst = &mut out[run.block * MOMENTS_PER_LINK * W..][..MOMENTS_PER_LINK * W];
        for (d, a) in dst.chunks_exact_mut(W).zip(&acc) {
            for j in 0..W {
                d[j] += a[j];
            }
        }
    }
    out
}

/// [`product`] with the run sums of `isa` and its lane count (16 for AVX-512, else 8).
fn product_with(
    isa: Isa,
    table: SupportTiles<'_>,
    moments: &KernelMoments,
    runs: &Runs,
) -> Vec<f64> {
    let entries = moments.entries();
    #[cfg(target_arch = "x86_64")]
    match isa {
        // SAFETY (both): an `Isa` is only made for instruction sets the CPU has.
        Isa::Avx512 => {
            return product::<16>(table, moments, runs, |acc, order, tile, base| unsafe {
                run_sum_avx512(acc, entries, order, tile, base)
            })
        }
        Isa::Avx2 => {
            return product::<8>(table, moments, runs, |acc, order, tile, base| unsafe {
                run_sum_avx2(acc, entries, order, tile, base)
            })
        }
        Isa::Baseline => {}
    }
    product::<8>(table, moments, runs, |acc, order, tile, base| {
        run_sum_portable(acc, entries, order, tile, base)
    })
}

/// Every link's samples moved to the world frame by its pose (`None` stays `None`).
pub fn world_samples(
    samples: &[Option<SurfaceSamples>],
    poses: &[Isometry3<f64>],
) -> Vec<Option<Vec<Point3<f64>>>> {
    samples
        .iter()
        .zip(poses)
        .map(|(s, pose)| {
            s.as_ref()
                .map(|s| s.points.iter().map(|p| pose * p).collect())
        })
        .collect()
}

/// `G_d` alone (no Jacobian), for line-search trials: `A_o S c` with the kernel integral `c`.
/// Only samples with `c(x) != 0` are visited; each direction sums them in eight interleaved
/// partial sums combined in a fixed order.
pub fn values(support: &SupportTable, object_weight: f64, kernel_integral: &[f64]) -> Vec<f64> {
    assert_eq!(kernel_integral.len(), support.sample_count());
    let nonzero: Vec<(usize, f64)> = kernel_integral
        .iter()
        .enumerate()
        .filter(|(_, &c)| c != 0.0)
        .map(|(x, &c)| (x, c))
        .collect();
    let directions: Vec<usize> = (0..support.direction_count()).collect();
    let work = (nonzero.len() * directions.len()) as f64;
    map_by_work(&directions, work, |&d| {
        let row = support.row(d);
        let mut acc = [0.0; 8];
        let chunks = nonzero.chunks_exact(8);
        let tail = chunks.remainder();
        for chunk in chunks {
            for j in 0..8 {
                acc[j] += row[chunk[j].0] * chunk[j].1;
            }
        }
        for (a, &(x, c)) in acc.iter_mut().zip(tail) {
            *a += row[x] * c;
        }
        let pairs = [
            acc[0] + acc[4],
            acc[1] + acc[5],
            acc[2] + acc[6],
            acc[3] + acc[7],
        ];
        object_weight * ((pairs[0] + pairs[2]) + (pairs[1] + pairs[3]))
    })
}
