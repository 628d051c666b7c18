//! The exact l1 merit function of Eq. 15 and the merit-weight update of Eq. 17.

use super::qp::Step;

/// The l1 merit function of Eq. 15: `phi = L - Q + rho sum_d max(0, Q - G_d)`.
pub fn merit(barrier: f64, q: f64, g: &[f64], rho: f64) -> f64 {
    barrier - q + rho * violation(q, g)
}

/// `sum_d max(0, Q - G_d)`: how far the slack exceeds the constraints.
pub fn violation(q: f64, g: &[f64]) -> f64 {
    g.iter().map(|gd| (q - gd).max(0.0)).sum()
}

/// The bound on the directional derivative of the merit along the step (Appendix):
/// `D phi <= dL^T dtheta - dQ - rho sum_d max(0, Q - G_d)`.
pub fn merit_slope(barrier_gradient: &[f64], step: &Step, violation: f64, rho: f64) -> f64 {
    dot(barrier_gradient, &step.theta) - step.slack - rho * violation
}

/// The merit weight update of Eq. 17: the smallest `rho >= current` with
/// `rho >= (dL^T dtheta - dQ) / ((1 - gamma) violation)` (so the slope is negative), and at
/// least the largest multiplier (so the l1 penalty is exact).
pub fn update_rho(
    current: f64,
    barrier_gradient: &[f64],
    step: &Step,
    violation: f64,
    gamma: f64,
) -> f64 {
    let mut rho = current.max(step.multipliers.iter().copied().fold(0.0, f64::max));
    if violation > 0.0 {
        let needed =
            (dot(barrier_gradient, &step.theta) - step.slack) / ((1.0 - gamma) * violation);
        rho = rho.max(needed);
    }
    rho
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}
