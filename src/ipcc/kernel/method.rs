//! Choosing an evaluator by name: the scene field `kernel.method` and the `--kernel` flag
//! ([`KernelMethod`]).

use nalgebra::Point3;

use super::{Auto, BruteForce, Fgt, Grid, KernelEvaluator};
use crate::model::scene::{check_tolerance, KernelMethod};

/// The evaluator of `method` over the object samples `targets` (m), prepared for `alpha`
/// (m^2) with the error bound `tolerance` (see [`crate::ipcc::kernel`]; brute force is exact).
///
/// # Panics
/// If `alpha` is not positive and finite or `tolerance` fails [`check_tolerance`] (validate
/// user input with it first).
pub fn build(
    method: KernelMethod,
    targets: &[Point3<f64>],
    alpha: f64,
    tolerance: f64,
) -> Box<dyn KernelEvaluator> {
    if let Err(e) = check_tolerance(tolerance) {
        panic!("kernel tolerance {e}");
    }
    assert!(alpha > 0.0 && alpha.is_finite(), "kernel width {alpha} m^2");
    match method {
        KernelMethod::Auto => Box::new(Auto::new(targets, alpha, tolerance)),
        KernelMethod::Brute => Box::new(BruteForce::new(targets, alpha)),
        KernelMethod::Grid => Box::new(Grid::new(targets, alpha, tolerance)),
        KernelMethod::Fgt => Box::new(Fgt::new(targets, alpha, tolerance)),
        KernelMethod::Hybrid => Box::new(Fgt::hybrid(targets, alpha, tolerance)),
    }
}
