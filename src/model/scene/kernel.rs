//! `[kernel]`: the kernel width alpha, its continuation, and how the kernel sums are computed.

use std::fmt;
use std::str::FromStr;

use serde::Deserialize;

use super::check::{Check, SceneError};
use super::solver::{ITERATIONS_WHY, MAX_ITERATIONS};

/// Kernel width alpha of `K(d) = exp(-d^2 / alpha)`, m^2 (paper, Sec. VI).
pub const DEFAULT_ALPHA: f64 = 1e-3;
/// Default `kernel.alpha_min` in units of r^2: the kernel's width shrinks to about the sample
/// spacing, below which the discrete sums stop resolving the surface.
pub const DEFAULT_ALPHA_MIN_PER_R2: f64 = 1.0;
/// Default factor of each continuation stage.
pub const DEFAULT_ALPHA_SHRINK: f64 = 0.5;
/// Default number of SQP iterations per continuation stage.
pub const DEFAULT_ALPHA_STAGE_ITERATIONS: usize = 40;

/// The default error bound, relative to the sum of the weights (the paper's FGT error, 1e-6).
pub const DEFAULT_TOLERANCE: f64 = 1e-6;

/// The tolerances an evaluator accepts: below 1e-15 the cut-off and expansion orders would
/// chase rounding errors; above 1e-2 the approximation is no longer the kernel.
pub const TOLERANCE_RANGE: (f64, f64) = (1e-15, 1e-2);

/// A tolerance outside [`TOLERANCE_RANGE`].
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
#[error(
    "= {0} is outside [{lo:e}, {hi:e}]: give an error bound relative to the kernel's total mass \
     (the default is {DEFAULT_TOLERANCE:e})",
    lo = TOLERANCE_RANGE.0,
    hi = TOLERANCE_RANGE.1
)]
pub struct ToleranceError(pub f64);

/// Checks a tolerance against [`TOLERANCE_RANGE`], with a message that names the range.
pub fn check_tolerance(tolerance: f64) -> Result<(), ToleranceError> {
    let (lo, hi) = TOLERANCE_RANGE;
    if tolerance.is_finite() && (lo..=hi).contains(&tolerance) {
        Ok(())
    } else {
        Err(ToleranceError(tolerance))
    }
}

/// The ways of computing the kernel sums.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum KernelMethod {
    /// Per kernel width, the fast method with the smallest modelled cost (`ipcc::kernel::Auto`).
    Auto,
    /// Every pair, libm's exp: the reference.
    Brute,
    /// The truncated direct sum over a cell lattice (`ipcc::kernel::Grid`).
    Grid,
    /// The paper's fast Gauss transform (`ipcc::kernel::Fgt::new`).
    Fgt,
    /// Per box pair the cheaper of direct sum and expansion (`ipcc::kernel::Fgt::hybrid`).
    Hybrid,
}

impl KernelMethod {
    /// Every method, in the order of [`KernelMethod::name`]s in messages.
    pub const ALL: [KernelMethod; 5] = [
        KernelMethod::Auto,
        KernelMethod::Brute,
        KernelMethod::Grid,
        KernelMethod::Fgt,
        KernelMethod::Hybrid,
    ];

    /// The snake_case name (as in scene files).
    pub fn name(self) -> &'static str {
        match self {
            KernelMethod::Auto => "auto",
            KernelMethod::Brute => "brute",
            KernelMethod::Grid => "grid",
            KernelMethod::Fgt => "fgt",
            KernelMethod::Hybrid => "hybrid",
        }
    }
}

impl fmt::Display for KernelMethod {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A kernel method name that is none of [`KernelMethod::ALL`].
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error(
    "unknown kernel method `{0}`; the methods are: {names}",
    names = KernelMethod::ALL.map(KernelMethod::name).join(", ")
)]
pub struct UnknownKernelMethod(pub String);

impl FromStr for KernelMethod {
    type Err = UnknownKernelMethod;

    fn from_str(s: &str) -> Result<KernelMethod, UnknownKernelMethod> {
        KernelMethod::ALL
            .into_iter()
            .find(|m| m.name() == s)
            .ok_or_else(|| UnknownKernelMethod(s.to_string()))
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Kernel {
    /// Kernel width alpha at the start, m^2.
    pub alpha: f64,
    /// The continuation's last alpha, m^2 (Lemma 4.1 holds as alpha -> 0): alpha is multiplied
    /// by `alpha_shrink` whenever the SQP has converged at the current alpha or spent
    /// `alpha_stage_iterations` on it, until it reaches `alpha_min`. `alpha_min = alpha`
    /// switches the continuation off. `None`: r^2 (see [`super::Scene::alpha_min`]).
    pub alpha_min: Option<f64>,
    pub alpha_shrink: f64,
    pub alpha_stage_iterations: usize,
    /// How the kernel sums are computed (`kernel.method`, default `auto`: per alpha stage the
    /// fast method with the smallest modelled cost; see `ipcc::kernel::Auto`).
    pub method: KernelMethod,
    /// Error bound of the approximate methods, relative to the kernel's total mass (see
    /// `ipcc::kernel`); brute force is exact.
    pub tolerance: f64,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub(super) struct KernelFile {
    alpha: Option<f64>,
    alpha_min: Option<f64>,
    alpha_shrink: Option<f64>,
    alpha_stage_iterations: Option<usize>,
    method: Option<String>,
    tolerance: Option<f64>,
}

impl Check<'_> {
    pub(super) fn kernel(&self, file: KernelFile) -> Result<Kernel, SceneError> {
        let alpha = self.positive("kernel.alpha", file.alpha.unwrap_or(DEFAULT_ALPHA), "m^2")?;
        let alpha_min = file
            .alpha_min
            .map(|a| self.positive("kernel.alpha_min", a, "m^2"))
            .transpose()?;
        if let Some(min) = alpha_min.filter(|&m| m > alpha) {
            return Err(self.fail(
                "kernel.alpha_min",
                format!(
                    "= {min} is larger than `kernel.alpha` = {alpha}: the continuation only \
                     shrinks alpha; set alpha_min <= alpha (equal switches it off)"
                ),
            ));
        }
        Ok(Kernel {
            alpha,
            alpha_min,
            alpha_shrink: self.open_unit(
                "kernel.alpha_shrink",
                file.alpha_shrink.unwrap_or(DEFAULT_ALPHA_SHRINK),
            )?,
            alpha_stage_iterations: self.count(
                "kernel.alpha_stage_iterations",
                file.alpha_stage_iterations
                    .unwrap_or(DEFAULT_ALPHA_STAGE_ITERATIONS),
                1..=MAX_ITERATIONS,
                ITERATIONS_WHY,
            )?,
            method: match file.method {
                Some(name) => name.parse().map_err(|e: UnknownKernelMethod| {
                    self.fail("kernel.method", format!("= \"{name}\": {e}"))
                })?,
                None => KernelMethod::Auto,
            },
            tolerance: {
                let tolerance = file.tolerance.unwrap_or(DEFAULT_TOLERANCE);
                check_tolerance(tolerance)
                    .map_err(|e| self.fail("kernel.tolerance", e.to_string()))?;
                tolerance
            },
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for m in KernelMethod::ALL {
            assert_eq!(m.to_string().parse::<KernelMethod>(), Ok(m));
            let parsed: KernelMethod =
                serde::Deserialize::deserialize(serde::de::value::StrDeserializer::<
                    serde::de::value::Error,
                >::new(m.name()))
                .unwrap();
            assert_eq!(parsed, m);
        }
        assert!("fast"
            .parse::<KernelMethod>()
            .unwrap_err()
            .to_string()
            .contains("auto, brute, grid, fgt, hybrid"));
    }

    #[test]
    fn tolerance_range_is_checked() {
        assert!(check_tolerance(1e-6).is_ok());
        for bad in [0.0, -1e-6, 0.5, f64::NAN, 1e-16] {
            assert!(check_tolerance(bad)
                .unwrap_err()
                .to_string()
                .contains("outside"));
        }
    }
}
