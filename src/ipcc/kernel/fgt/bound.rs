//! The truncation error of the fast Gauss transform and the choice of its order.
//!
//! In kernel-width units (`t = x / sqrt(alpha)`), one axis of the kernel between a source
//! `c + s` of a box centred at `c` and a target `b + tau` of a box centred at `b` is
//! `f = exp(-(tau + delta - s)^2)` with `delta = b - c`; the Hermite expansion at the source
//! box (Eq. 10) followed by its Taylor expansion at the target box (Eq. 12) is the double series
//!
//! `f = sum_{n, m >= 0} (s^n / n!) (tau^m / m!) (-1)^m h_{n+m}(delta)`,
//!
//! with the Hermite functions `h_k(t) = (-1)^k d^k/dt^k exp(-t^2)`. The transform keeps the
//! terms with `n < p` and `m < p` on every axis. Cramer's inequality
//! `|h_k(t)| <= K 2^(k/2) sqrt(k!) exp(-t^2 / 2)` with `K = 1.086435` (Abramowitz & Stegun
//! 22.14.17) bounds the dropped terms of one axis, for `|s| <= rho_s` and `|tau| <= rho_t`, by
//!
//! `E(p) exp(-delta^2 / 2)`,  `E(p) = K sum_{n >= p or m >= p} rho_s^n rho_t^m 2^(k/2) sqrt(k!) / (n! m!)`
//!
//! (`k = n + m`), and those of the derivative in `tau` by the same with `m rho_t^(m-1)` for
//! `rho_t^m`. The three axes multiply: with `F_i >= |f_i|` and `F'_i >= |f_i'|` over the boxes,
//! the error of the product is at most `sum_i E_i prod_{j<i} (F_j + E_j) prod_{j>i} F_j`, and
//! that of its derivative along axis `j` at most `E'_j prod_{i!=j} (F_i + E_i) + F'_j` times
//! the product error of the other two axes. Per unit source weight the transform must keep the
//! value error below `tol` and half the gradient error norm (`u = -(sqrt(alpha) / 2) grad_tau a`)
//! below `tol`, the contract of [`crate::ipcc::kernel`]. Far box pairs (large `delta`) meet it with a
//! lower order: the order is chosen per box offset.

/// Cramer's constant `K` (Abramowitz & Stegun 22.14.17).
const CRAMER: f64 = 1.086_435;

/// The largest order per axis the transform uses.
pub(crate) const MAX_ORDER: usize = 24;

/// Terms of the double sums beyond this total order are below 1e-100 for every box size used
/// (`sqrt(2) (rho_s + rho_t) <= 2`): `2^k / sqrt(k!)` at `k = 200`.
const SUM_ORDER: usize = 200;

/// `E(p)` and `E'(p)` for `p = 0 ..= MAX_ORDER`, for half-sides `rho_s` and `rho_t` (kernel
/// widths) of the source and target boxes.
#[derive(Clone, Debug)]
pub(crate) struct Tails {
    rho: f64,
    value: Vec<f64>,
    gradient: Vec<f64>,
}

impl Tails {
    pub(crate) fn new(rho_s: f64, rho_t: f64) -> Tails {
        const N: usize = SUM_ORDER / 2;
        let ln_fact: Vec<f64> = (0..=SUM_ORDER)
            .scan(0.0, |acc: &mut f64, k| {
                *acc += (k.max(1) as f64).ln();
                Some(*acc)
            })
            .collect();
        // term(n, m, j) = rho_s^n rho_t^j 2^(k/2) sqrt(k!) / (n! j!) with k = n + m.
        let term = |n: usize, m: usize, j: usize| {
            let k = n + m;
            (n as f64 * rho_s.ln() - ln_fact[n] + j as f64 * rho_t.ln() - ln_fact[j]
                + 0.5 * k as f64 * std::f64::consts::LN_2
                + 0.5 * ln_fact[k])
                .exp()
        };
        // Suffix sums over m (all terms positive, summed from the small end).
        let suffix = |j_of_m: &dyn Fn(usize) -> Option<usize>| -> Vec<Vec<f64>> {
            (0..=N)
                .map(|n| {
                    let mut row = vec![0.0; N + 2];
                    for m in (0..=N).rev() {
                        row[m] = row[m + 1] + j_of_m(m).map_or(0.0, |j| term(n, m, j));
                    }
                    row
                })
                .collect()
        };
        let value_rows = suffix(&Some);
        let gradient_rows = suffix(&|m| m.checked_sub(1));
        // E(p) = sum_{n >= p} (all m) + sum_{n < p} (m >= p).
        let tail = |rows: &[Vec<f64>], p: usize| -> f64 {
            let far: f64 = (p..=N).rev().map(|n| rows[n][0]).sum();
            let near: f64 = (0..p).rev().map(|n| rows[n][p]).sum();
            CRAMER * (far + near)
        };
        Tails {
            rho: rho_s + rho_t,
            value: (0..=MAX_ORDER).map(|p| tail(&value_rows, p)).collect(),
            gradient: (0..=MAX_ORDER).map(|p| tail(&gradient_rows, p)).collect(),
        }
    }

    /// The bound (per unit source weight, in units of `tol`: value error, and half the norm of
    /// the gradient error) of the order-`p` transform between boxes whose centres differ by
    /// `delta` (kernel widths).
    pub(crate) fn pair_bound(&self, p: usize, delta: [f64; 3]) -> f64 {
        let damp = delta.map(|d| (-d * d / 2.0).exp());
        let e = damp.map(|g| g * self.value[p]);
        let de = damp.map(|g| g * self.gradient[p]);
        let f = delta.map(|d| {
            let gap = (d.abs() - self.rho).max(0.0);
            (-gap * gap).exp()
        });
        let df = delta.map(|d| {
            // max |2 z exp(-z^2)| over |z| in [|d| - rho, |d| + rho]; it peaks at 1/sqrt(2).
            let z = std::f64::consts::FRAC_1_SQRT_2
                .clamp((d.abs() - self.rho).max(0.0), d.abs() + self.rho);
            2.0 * z * (-z * z).exp()
        });
        // The error of the product over `axes` (telescoping over the factors).
        let product_error = |axes: &[usize]| -> f64 {
            (0..axes.len())
                .map(|a| {
                    let before: f64 = axes[..a].iter().map(|&j| f[j] + e[j]).product();
                    let after: f64 = axes[a + 1..].iter().map(|&j| f[j]).product();
                    e[axes[a]] * before * after
                })
                .sum()
        };
        let value = product_error(&[0, 1, 2]);
        let gradient2: f64 = (0..3)
            .map(|j| {
                let others: Vec<usize> = (0..3).filter(|&i| i != j).collect();
                let carried: f64 = others.iter().map(|&i| f[i] + e[i]).product();
                let g = de[j] * carried + df[j] * product_error(&others);
                g * g
            })
            .sum();
        value.max(0.5 * gradient2.sqrt())
    }

    /// The smallest order `p <= MAX_ORDER` whose bound for offset `delta` is at most `tol`.
    pub(crate) fn order(&self, delta: [f64; 3], tol: f64) -> Option<usize> {
        (1..=MAX_ORDER).find(|&p| self.pair_bound(p, delta) <= tol)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The bound must dominate the actual error of the truncated double series in one
    /// dimension, checked with exact Hermite functions over a grid of s, tau, delta.
    #[test]
    fn one_axis_tail_dominates_the_truncation_error() {
        let (rho_s, rho_t) = (0.25, 0.25);
        let tails = Tails::new(rho_s, rho_t);
        for p in [3, 6, 9] {
            for &delta in &[0.0, 0.5, 1.3, 2.7] {
                let h = super::super::hermite::functions(delta, 2 * MAX_ORDER);
                let mut worst: f64 = 0.0;
                for i in 0..=10 {
                    for j in 0..=10 {
                        let s = rho_s * (i as f64 / 5.0 - 1.0);
                        let tau = rho_t * (j as f64 / 5.0 - 1.0);
                        let exact = (-(tau + delta - s).powi(2)).exp();
                        let mut series = 0.0;
                        let (mut sn, mut fact_n) = (1.0, 1.0);
                        for n in 0..p {
                            let (mut tm, mut fact_m) = (1.0, 1.0);
                            for m in 0..p {
                                let sign = if m % 2 == 0 { 1.0 } else { -1.0 };
                                series += sn / fact_n * tm / fact_m * sign * h[n + m];
                                tm *= tau;
                                fact_m *= (m + 1) as f64;
                            }
                            sn *= s;
                            fact_n *= (n + 1) as f64;
                        }
                        worst = worst.max((exact - series).abs());
                    }
                }
                let bound = tails.value[p] * (-delta * delta / 2.0).exp();
                assert!(
                    worst <= bound,
                    "p {p}, delta {delta}: error {worst:e} > bound {bound:e}"
                );
            }
        }
    }

    #[test]
    fn orders_fall_with_distance_and_rise_with_box_size() {
        let small = Tails::new(0.25, 0.25);
        let near = small.order([0.0; 3], 1e-6).unwrap();
        let far = small.order([3.0, 0.5, 0.0], 1e-6).unwrap();
        assert!(far < near, "far {far} near {near}");
        assert_eq!(near, 11);
        let big = Tails::new(0.5, 0.5);
        assert!(big.order([0.0; 3], 1e-6).unwrap() > near);
        // The paper's boxes of side 2 sqrt(alpha) need more than MAX_ORDER for 1e-6.
        assert_eq!(Tails::new(1.0, 1.0).order([0.0; 3], 1e-6), None);
    }
}
