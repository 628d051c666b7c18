//! The pair loop of the truncated direct sum: one block of [`LANES`] targets against runs of
//! sources, one target per lane, every source broadcast to all lanes.
//!
//! Per pair: the squared distance, `K = exp(-d^2 / alpha)` by
//! [`ExpConstants::exp_nonpositive`], zero beyond the reach (a compare and a select, no
//! branch), and four fused multiply-adds into `a` and `u`. Each lane sums its sources in run
//! order, so the sums do not depend on the vector width.

#[cfg(test)]
use super::exp::exp_nonpositive;
use super::exp::ExpConstants;
use super::lattice::LANES;
use super::simd::multiversion;

/// Coordinates of the sources of a lattice (structure of arrays), m.
#[derive(Clone, Copy)]
pub(crate) struct Points<'a> {
    pub x: &'a [f64],
    pub y: &'a [f64],
    pub z: &'a [f64],
}

/// Per lane: `[a, u.x, u.y, u.z]` of the block's target.
pub(crate) type BlockSums = [[f64; LANES]; 4];

#[inline(always)]
fn accumulate_body<const W: usize>(
    targets: Points<'_>,
    sources: Points<'_>,
    runs: &[(u32, u32)],
    inv_alpha: f64,
    reach2: f64,
) -> BlockSums {
    // Opaque, so that the constants stay memory operands (see `ExpConstants`).
    let constants = ExpConstants::<W>::new();
    let exp = std::hint::black_box(&constants);
    let bounds = [[-inv_alpha; W], [reach2; W]];
    let [neg_inv_alpha, reach2] = std::hint::black_box(&bounds);
    let mut out = [[0.0; LANES]; 4];
    for h in (0..LANES).step_by(W) {
        let px: [f64; W] = std::array::from_fn(|l| targets.x[h + l]);
        let py: [f64; W] = std::array::from_fn(|l| targets.y[h + l]);
        let pz: [f64; W] = std::array::from_fn(|l| targets.z[h + l]);
        let (mut a, mut ux, mut uy, mut uz) = ([0.0; W], [0.0; W], [0.0; W], [0.0; W]);
        for &(start, end) in runs {
            let range = start as usize..end as usize;
            let (qx, qy, qz) = (
                &sources.x[range.clone()],
                &sources.y[range.clone()],
                &sources.z[range],
            );
            for ((&sx, &sy), &sz) in qx.iter().zip(qy).zip(qz) {
                for l in 0..W {
                    let (dx, dy, dz) = (px[l] - sx, py[l] - sy, pz[l] - sz);
                    let d2 = dx.mul_add(dx, dy.mul_add(dy, dz * dz));
                    let k = exp.exp_nonpositive(d2 * neg_inv_alpha[l], l);
                    let k = if d2 < reach2[l] { k } else { 0.0 };
                    a[l] += k;
                    ux[l] = dx.mul_add(k, ux[l]);
                    uy[l] = dy.mul_add(k, uy[l]);
                    uz[l] = dz.mul_add(k, uz[l]);
                }
            }
        }
        for (row, sums) in out.iter_mut().zip([a, ux, uy, uz]) {
            row[h..h + W].copy_from_slice(&sums);
        }
    }
    out
}

multiversion!(
    /// The sums over the sources of `runs` (index ranges into `sources`) at the [`LANES`]
    /// targets, keeping only pairs closer than `sqrt(reach2)`.
    pub(crate) fn accumulate(
        targets: Points<'_>,
        sources: Points<'_>,
        runs: &[(u32, u32)],
        inv_alpha: f64,
        reach2: f64,
    ) -> BlockSums => accumulate_body::<8, 4>
);

#[cfg(test)]
mod tests {
    use super::super::simd::Isa;
    use super::*;

    #[test]
    fn every_instruction_set_gives_the_same_bits_as_the_definition() {
        let t: Vec<f64> = (0..3 * LANES)
            .map(|i| (i as f64 * 0.37).sin() * 0.05)
            .collect();
        let s: Vec<f64> = (0..3 * 50)
            .map(|i| (i as f64 * 0.91).cos() * 0.05)
            .collect();
        let targets = Points {
            x: &t[..LANES],
            y: &t[LANES..2 * LANES],
            z: &t[2 * LANES..],
        };
        let sources = Points {
            x: &s[..50],
            y: &s[50..100],
            z: &s[100..],
        };
        let runs: [(u32, u32); 2] = [(0, 20), (35, 50)];
        let (inv_alpha, reach2) = (1.0 / 1e-3, 0.06 * 0.06);
        let mut expected = [[0.0; LANES]; 4];
        for (l, column) in (0..LANES).map(|l| (l, [t[l], t[LANES + l], t[2 * LANES + l]])) {
            for &(start, end) in &runs {
                for j in start as usize..end as usize {
                    let d = [0, 1, 2].map(|i| column[i] - s[50 * i + j]);
                    let d2 = d[0].mul_add(d[0], d[1].mul_add(d[1], d[2] * d[2]));
                    let k = if d2 < reach2 {
                        exp_nonpositive(d2 * -inv_alpha)
                    } else {
                        0.0
                    };
                    expected[0][l] += k;
                    for i in 0..3 {
                        expected[1 + i][l] = d[i].mul_add(k, expected[1 + i][l]);
                    }
                }
            }
        }
        assert!(expected[0].iter().any(|&a| a > 0.0));
        for isa in Isa::available() {
            let got = accumulate(isa, targets, sources, &runs, inv_alpha, reach2);
            assert_eq!(got, expected, "{isa:?}");
        }
    }
}
