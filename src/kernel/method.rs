//! Choosing an evaluator by name: the scene field `kernel.method` and the `--kernel` flag.

use std::fmt;
use std::str::FromStr;

use nalgebra::Point3;
use serde::Deserialize;

use super::{check_tolerance, Auto, BruteForce, Fgt, Grid, KernelEvaluator};

/// The ways of computing the kernel sums.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Method {
    /// Per kernel width, the fast method with the smallest modelled cost ([`Auto`]).
    Auto,
    /// Every pair, libm's exp: the reference.
    Brute,
    /// The truncated direct sum over a cell lattice ([`Grid`]).
    Grid,
    /// The paper's fast Gauss transform ([`Fgt::new`]).
    Fgt,
    /// Per box pair the cheaper of direct sum and expansion ([`Fgt::hybrid`]).
    Hybrid,
}

impl Method {
    /// Every method, in the order of [`Method::name`]s in messages.
    pub const ALL: [Method; 5] = [
        Method::Auto,
        Method::Brute,
        Method::Grid,
        Method::Fgt,
        Method::Hybrid,
    ];

    /// The snake_case name (as in scene files).
    pub fn name(self) -> &'static str {
        match self {
            Method::Auto => "auto",
            Method::Brute => "brute",
            Method::Grid => "grid",
            Method::Fgt => "fgt",
            Method::Hybrid => "hybrid",
        }
    }
}

impl fmt::Display for Method {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Method {
    type Err = String;

    fn from_str(s: &str) -> Result<Method, String> {
        Method::ALL
            .into_iter()
            .find(|m| m.name() == s)
            .ok_or_else(|| {
                let names: Vec<&str> = Method::ALL.iter().map(|m| m.name()).collect();
                format!(
                    "unknown kernel method `{s}`; the methods are: {}",
                    names.join(", ")
                )
            })
    }
}

/// The evaluator of `method` over the object samples `targets` (m), prepared for `alpha`
/// (m^2) with the error bound `tolerance` (see [`crate::kernel`]; brute force is exact).
///
/// # Panics
/// If `alpha` is not positive and finite or `tolerance` fails [`check_tolerance`] (validate
/// user input with it first).
pub fn build(
    method: Method,
    targets: &[Point3<f64>],
    alpha: f64,
    tolerance: f64,
) -> Box<dyn KernelEvaluator> {
    if let Err(e) = check_tolerance(tolerance) {
        panic!("kernel tolerance {e}");
    }
    assert!(alpha > 0.0 && alpha.is_finite(), "kernel width {alpha} m^2");
    match method {
        Method::Auto => Box::new(Auto::new(targets, alpha, tolerance)),
        Method::Brute => Box::new(BruteForce::new(targets, alpha)),
        Method::Grid => Box::new(Grid::new(targets, alpha, tolerance)),
        Method::Fgt => Box::new(Fgt::new(targets, alpha, tolerance)),
        Method::Hybrid => Box::new(Fgt::hybrid(targets, alpha, tolerance)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for m in Method::ALL {
            assert_eq!(m.to_string().parse::<Method>(), Ok(m));
            let parsed: Method =
                serde::Deserialize::deserialize(serde::de::value::StrDeserializer::<
                    serde::de::value::Error,
                >::new(m.name()))
                .unwrap();
            assert_eq!(parsed, m);
        }
        assert!("fast"
            .parse::<Method>()
            .unwrap_err()
            .contains("auto, brute, grid, fgt, hybrid"));
    }
}
