//! The three steps of the fast Gauss transform on coefficient tensors of order `p` per axis,
//! stored as `p^3` values with index `(n1 p + n2) p + n3`, in kernel-width units
//! (`s = (y - c) / sqrt(alpha)`, `tau = (x - b) / sqrt(alpha)`).
//!
//! - [`hermite_moments`] (M2M, Eq. 10 with weight 1): `A_n = sum_y s^n / n!` at the source box
//!   centre `c`, so that `sum_y exp(-|t - s|^2) = sum_n A_n h_n(t)`.
//! - [`translate`] (M2L, Eq. 12): `E_m += sum_n A_n h_{n+m}(delta)` with `delta = (b - c) /
//!   sqrt(alpha)`, separably one axis at a time (`3 q^4` multiply-adds for order `q`, in
//!   three `q x q` by `q x q^2` products); the factor `(-1)^|m| / m!` of Eq. 12 is applied
//!   once per target box by [`finish_local`].
//! - [`local_sums`] (L2L, Eq. 12-13): `a(x) = sum_m E_m tau^m` and its gradient in `tau` at a
//!   block of targets. The gradient moments of Eq. 11 and 13 (weights `S(y)` and the
//!   derivatives `B`, `C`, `F`, `H`, `I`) are exactly this derivative of the local expansion:
//!   `sum_y d/dy_j exp(-|x - y|^2 / alpha) = -d/dx_j sum_y exp(-|x - y|^2 / alpha)`, so
//!   `u = sum_y (x - y) K = -(alpha / 2) grad_x a = -(sqrt(alpha) / 2) grad_tau a`.

use super::super::direct::Points;
use super::super::lattice::LANES;
use super::super::simd::multiversion;

#[inline(always)]
fn hermite_moments_body<const W: usize>(
    sources: Points<'_>,
    centre: [f64; 3],
    inv_width: f64,
    p: usize,
    out: &mut [f64],
) {
    let mut powers = [[0.0; super::bound::MAX_ORDER]; 3];
    let mut plane = vec![0.0; p * p];
    for ((&x, &y), &z) in sources.x.iter().zip(sources.y).zip(sources.z) {
        for (axis, (&v, pw)) in [x, y, z].iter().zip(powers.iter_mut()).enumerate() {
            // s^n / n!, by s^n / n! = (s^(n-1) / (n-1)!) (s / n).
            let s = (v - centre[axis]) * inv_width;
            pw[0] = 1.0;
            for n in 1..p {
                pw[n] = pw[n - 1] * (s / n as f64);
            }
        }
        // The outer product one axis at a time, over rows of p^2 values.
        for (row, &s2) in plane.chunks_exact_mut(p).zip(&powers[1][..p]) {
            for (v, &s3) in row.iter_mut().zip(&powers[2][..p]) {
                *v = s2 * s3;
            }
        }
        for (slab, &s1) in out.chunks_exact_mut(p * p).zip(&powers[0][..p]) {
            for (a, &v) in slab.iter_mut().zip(&plane) {
                *a = s1.mul_add(v, *a);
            }
        }
    }
}

multiversion!(
    /// Adds the Hermite moments `A_n` (Eq. 10, weight 1) of `sources` about `centre` (m) to
    /// `out` (`p^3` values), with `inv_width = 1 / sqrt(alpha)`.
    pub(crate) fn hermite_moments(
        sources: Points<'_>,
        centre: [f64; 3],
        inv_width: f64,
        p: usize,
        out: &mut [f64],
    ) => hermite_moments_body::<8, 4>
);

#[inline(always)]
fn translate_body<const W: usize>(
    moments: &[f64],
    p: usize,
    q: usize,
    hermite: [&[f64]; 3],
    local: &mut [f64],
    scratch: &mut [f64],
) {
    let (q2, q3) = (q * q, q * q * q);
    let (x, rest) = scratch.split_at_mut(q3);
    let y = &mut rest[..q3];
    for (n12, row) in x.chunks_exact_mut(q).enumerate() {
        let (n1, n2) = (n12 / q, n12 % q);
        row.copy_from_slice(&moments[(n1 * p + n2) * p..][..q]);
    }
    // Each pass contracts the leading index with h_{n+m}(delta_axis), a q x q by q x q^2
    // product over contiguous rows, and rotates the indices: [n1 n2 n3] -> [n2 n3 m1] ->
    // [n3 m1 m2] -> [m1 m2 m3].
    for h in hermite {
        for (m, row) in y.chunks_exact_mut(q2).enumerate() {
            row.fill(0.0);
            for (n, slab) in x.chunks_exact(q2).enumerate() {
                let w = h[n + m];
                for (r, &v) in row.iter_mut().zip(slab) {
                    *r = w.mul_add(v, *r);
                }
            }
        }
        for (m, row) in y.chunks_exact(q2).enumerate() {
            for (j, &v) in row.iter().enumerate() {
                x[j * q + m] = v;
            }
        }
    }
    for (m12, row) in x.chunks_exact(q).enumerate() {
        let (m1, m2) = (m12 / q, m12 % q);
        for (e, &v) in local[(m1 * p + m2) * p..][..q].iter_mut().zip(row) {
            *e += v;
        }
    }
}

multiversion!(
    /// Adds the translation of the order-`q` corner of the Hermite moments `moments` (`p^3`)
    /// into the local coefficients `local` (`p^3`, before [`finish_local`]): `hermite[i][k]`
    /// is `h_k(delta_i)` for `k < 2 q - 1`; `scratch` holds `2 q^3` values.
    pub(crate) fn translate(
        moments: &[f64],
        p: usize,
        q: usize,
        hermite: [&[f64]; 3],
        local: &mut [f64],
        scratch: &mut [f64],
    ) => translate_body::<8, 4>
);

/// Multiplies the order-`q` corner of `local` (`p^3`) by `(-1)^|m| / m!` (Eq. 12).
pub(crate) fn finish_local(local: &mut [f64], p: usize, q: usize) {
    let factor: Vec<f64> = (0..q)
        .scan(1.0, |f: &mut f64, m| {
            if m > 0 {
                *f /= -(m as f64);
            }
            Some(*f)
        })
        .collect();
    for m1 in 0..q {
        for m2 in 0..q {
            let w = factor[m1] * factor[m2];
            for (e, f) in local[(m1 * p + m2) * p..][..q].iter_mut().zip(&factor) {
                *e *= w * f;
            }
        }
    }
}

/// Per lane: `[a, d a / d tau_1, d a / d tau_2, d a / d tau_3]`.
pub(crate) type LocalSums = [[f64; LANES]; 4];

#[inline(always)]
fn local_sums_body<const W: usize>(
    local: &[f64],
    p: usize,
    q: usize,
    targets: Points<'_>,
    centre: [f64; 3],
    inv_width: f64,
) -> LocalSums {
    let mut out = [[0.0; LANES]; 4];
    let coords = [targets.x, targets.y, targets.z];
    for h in (0..LANES).step_by(W) {
        // tau^m and m tau^(m-1) per axis and lane.
        let mut pw = [[[0.0; W]; super::bound::MAX_ORDER]; 3];
        let mut dpw = [[[0.0; W]; super::bound::MAX_ORDER]; 3];
        for axis in 0..3 {
            let tau: [f64; W] =
                std::array::from_fn(|l| (coords[axis][h + l] - centre[axis]) * inv_width);
            pw[axis][0] = [1.0; W];
            for m in 1..q {
                for l in 0..W {
                    pw[axis][m][l] = pw[axis][m - 1][l] * tau[l];
                    dpw[axis][m][l] = m as f64 * pw[axis][m - 1][l];
                }
            }
        }
        let (mut a, mut g1, mut g2, mut g3) = ([0.0; W], [0.0; W], [0.0; W], [0.0; W]);
        for m1 in 0..q {
            let (mut w, mut w2, mut w3) = ([0.0; W], [0.0; W], [0.0; W]);
            for m2 in 0..q {
                let (mut v, mut v3) = ([0.0; W], [0.0; W]);
                for (m3, &e) in local[(m1 * p + m2) * p..][..q].iter().enumerate() {
                    for l in 0..W {
                        v[l] = e.mul_add(pw[2][m3][l], v[l]);
                        v3[l] = e.mul_add(dpw[2][m3][l], v3[l]);
                    }
                }
                for l in 0..W {
                    w[l] = v[l].mul_add(pw[1][m2][l], w[l]);
                    w2[l] = v[l].mul_add(dpw[1][m2][l], w2[l]);
                    w3[l] = v3[l].mul_add(pw[1][m2][l], w3[l]);
                }
            }
            for l in 0..W {
                a[l] = w[l].mul_add(pw[0][m1][l], a[l]);
                g1[l] = w[l].mul_add(dpw[0][m1][l], g1[l]);
                g2[l] = w2[l].mul_add(pw[0][m1][l], g2[l]);
                g3[l] = w3[l].mul_add(pw[0][m1][l], g3[l]);
            }
        }
        for (row, sums) in out.iter_mut().zip([a, g1, g2, g3]) {
            row[h..h + W].copy_from_slice(&sums);
        }
    }
    out
}

multiversion!(
    /// The local expansion `local` (`p^3`, finished, order `q`) about `centre` (m) and its
    /// gradient in kernel-width units at the [`LANES`] targets.
    pub(crate) fn local_sums(
        local: &[f64],
        p: usize,
        q: usize,
        targets: Points<'_>,
        centre: [f64; 3],
        inv_width: f64,
    ) -> LocalSums => local_sums_body::<8, 4>
);

#[cfg(test)]
mod tests {
    use super::super::super::simd::Isa;
    use super::super::hermite;
    use super::*;

    /// S2M, M2L and L2T together reproduce the kernel sum and its gradient for a source box
    /// and a target box side by side (half-sides 0.25 kernel widths, order 12).
    #[test]
    fn transform_reproduces_the_kernel_sum() {
        let (p, width) = (12, 0.1);
        let c = [0.0, 0.0, 0.0];
        let b = [0.05, -0.05, 0.1];
        let sx = [0.01, -0.02, 0.012, 0.0];
        let sy = [0.0, 0.011, -0.024, 0.02];
        let sz = [-0.015, 0.02, 0.003, -0.01];
        let tx: Vec<f64> = (0..LANES).map(|i| b[0] + 0.006 * i as f64 - 0.02).collect();
        let ty: Vec<f64> = (0..LANES).map(|i| b[1] - 0.005 * i as f64 + 0.02).collect();
        let tz: Vec<f64> = (0..LANES).map(|i| b[2] + 0.003 * (i % 3) as f64).collect();
        for isa in Isa::available() {
            let mut moments = vec![0.0; p * p * p];
            let sources = Points {
                x: &sx,
                y: &sy,
                z: &sz,
            };
            hermite_moments(isa, sources, c, 1.0 / width, p, &mut moments);
            let delta: Vec<Vec<f64>> = (0..3)
                .map(|i| hermite::functions((b[i] - c[i]) / width, 2 * p))
                .collect();
            let mut local = vec![0.0; p * p * p];
            let mut scratch = vec![0.0; 2 * p * p * p];
            let h = [&delta[0][..], &delta[1][..], &delta[2][..]];
            translate(isa, &moments, p, p, h, &mut local, &mut scratch);
            finish_local(&mut local, p, p);
            let targets = Points {
                x: &tx,
                y: &ty,
                z: &tz,
            };
            let sums = local_sums(isa, &local, p, p, targets, b, 1.0 / width);
            for l in 0..LANES {
                let (mut a, mut u) = (0.0, [0.0; 3]);
                for j in 0..4 {
                    let d = [tx[l] - sx[j], ty[l] - sy[j], tz[l] - sz[j]];
                    let k = (-(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) / (width * width)).exp();
                    a += k;
                    for i in 0..3 {
                        u[i] += d[i] * k;
                    }
                }
                assert!(
                    (sums[0][l] - a).abs() < 1e-9,
                    "{isa:?} lane {l}: a {} vs {a}",
                    sums[0][l]
                );
                for i in 0..3 {
                    let fast = -width / 2.0 * sums[1 + i][l];
                    assert!(
                        (fast - u[i]).abs() < 1e-9 * width,
                        "{isa:?} lane {l}: u_{i}"
                    );
                }
            }
        }
    }
}
