//! Hermite functions `h_k(t) = (-1)^k d^k/dt^k exp(-t^2) = H_k(t) exp(-t^2)`, the basis of the
//! fast Gauss transform's expansions (Sec. V-A).

/// `h_0(t) .. h_{count-1}(t)` by the three-term recurrence
/// `h_{k+1} = 2 t h_k - 2 k h_{k-1}` (that of the physicists' Hermite polynomials, stable
/// upwards), from `h_0 = exp(-t^2)` and `h_1 = 2 t exp(-t^2)`.
pub(crate) fn functions(t: f64, count: usize) -> Vec<f64> {
    let mut h = Vec::with_capacity(count);
    let h0 = (-t * t).exp();
    for k in 0..count {
        let next = match k {
            0 => h0,
            1 => 2.0 * t * h0,
            _ => 2.0 * t * h[k - 1] - 2.0 * (k - 1) as f64 * h[k - 2],
        };
        h.push(next);
    }
    h
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn first_functions_and_derivative_relation() {
        let t: f64 = 0.7;
        let g = (-t * t).exp();
        let h = functions(t, 6);
        let polys = [
            1.0,
            2.0 * t,
            4.0 * t * t - 2.0,
            8.0 * t.powi(3) - 12.0 * t,
            16.0 * t.powi(4) - 48.0 * t * t + 12.0,
        ];
        for (k, p) in polys.iter().enumerate() {
            assert!((h[k] - p * g).abs() <= 1e-14, "h_{k}");
        }
        // d/dt h_k = -h_{k+1}, by central differences.
        let eps = 1e-6;
        let (up, down) = (functions(t + eps, 6), functions(t - eps, 6));
        for k in 0..5 {
            let fd = (up[k] - down[k]) / (2.0 * eps);
            assert!((fd + h[k + 1]).abs() <= 1e-7, "h_{k}'");
        }
    }
}
