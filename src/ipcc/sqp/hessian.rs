//! A positive-definite Hessian approximation: the eigenvalue clamp of the Appendix and a damped
//! BFGS update.

use nalgebra::{DMatrix, DVector};

/// The symmetric matrix with the eigenvalues of `h` clamped from below to
/// `max(floor, largest / max_condition)`: positive definite with condition number at most
/// `max_condition` (the Appendix clamps by eigen-decomposition).
pub fn make_positive_definite(h: &DMatrix<f64>, max_condition: f64, floor: f64) -> DMatrix<f64> {
    let sym = (h + h.transpose()) * 0.5;
    let eig = sym.symmetric_eigen();
    let largest = eig.eigenvalues.iter().copied().fold(floor, f64::max);
    let lowest = (largest / max_condition).max(floor);
    let clamped = eig.eigenvalues.map(|v| v.max(lowest));
    &eig.eigenvectors * DMatrix::from_diagonal(&clamped) * eig.eigenvectors.transpose()
}

/// Damped BFGS update (Powell) of `b` with step `s` and gradient change `y`: keeps `b`
/// positive definite even when `s^T y <= 0`.
pub fn damped_bfgs_update(b: &mut DMatrix<f64>, s: &DVector<f64>, y: &DVector<f64>) {
    let bs = &*b * s;
    let sbs = s.dot(&bs);
    if sbs <= 0.0 || !sbs.is_finite() {
        return;
    }
    let sy = s.dot(y);
    let theta = if sy >= 0.2 * sbs {
        1.0
    } else {
        0.8 * sbs / (sbs - sy)
    };
    let r = y * theta + &bs * (1.0 - theta);
    let sr = s.dot(&r);
    if sr <= 0.0 || !sr.is_finite() {
        return;
    }
    *b -= &bs * bs.transpose() / sbs;
    *b += &r * r.transpose() / sr;
}
