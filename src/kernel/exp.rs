//! `e^x` for the kernel's arguments `x <= 0`, written so that a loop over lanes vectorises:
//! no branch, no table, no call, no slow path for tiny results.
//!
//! Range reduction `x = n ln 2 + r` with `n = round(x / ln 2)` and `|r| <= ln 2 / 2`
//! (Cody-Waite: `ln 2` split into a high part exact in products with `n` and a low part), then
//! `e^r` by its Taylor polynomial of degree 11, then the scale `2^n` built from the exponent
//! bits. The truncation error is below `(ln 2 / 2)^12 / 12! < 7e-15` relative; with rounding
//! the result is within 1e-14 relative of `e^x` for `x` in `[-700, 0]` (tested against libm).
//! Arguments below -700 (and NaN) are clamped to -700, whose exponential (1e-304) is still a
//! normal number: the kernel is far below any tolerance there.

/// `1 / ln 2`.
const LOG2E: f64 = std::f64::consts::LOG2_E;
/// `1.5 * 2^52`: adding it rounds a number of magnitude below `2^51` to an integer, which then
/// sits in the low mantissa bits.
const SHIFTER: f64 = 6_755_399_441_055_744.0;
/// High part of `ln 2` (fdlibm's `ln2_hi`: its low 21 bits are zero, so `n * LN2_HI` is exact
/// for `|n| < 2^21`).
const LN2_HI: f64 = 6.931_471_803_691_238_164_90e-1;
/// `ln 2 - LN2_HI`.
const LN2_LO: f64 = 1.908_214_929_270_587_700_02e-10;
/// Smallest argument: `e^-700` is a normal number, so the exponent bits below never underflow.
const MIN_ARG: f64 = -700.0;

/// `1 / k!` for `k = 0..=11`.
const INV_FACTORIAL: [f64; 12] = [
    1.0,
    1.0,
    1.0 / 2.0,
    1.0 / 6.0,
    1.0 / 24.0,
    1.0 / 120.0,
    1.0 / 720.0,
    1.0 / 5040.0,
    1.0 / 40320.0,
    1.0 / 362_880.0,
    1.0 / 3_628_800.0,
    1.0 / 39_916_800.0,
];

/// `e^x` for `x <= 0` (see the module docs); for `x > 0` the result is wrong by design (the
/// kernel never asks).
#[inline(always)]
pub(crate) fn exp_nonpositive(x: f64) -> f64 {
    // `x > MIN_ARG` is false for NaN, so NaN is clamped too.
    let x = if x > MIN_ARG { x } else { MIN_ARG };
    let shifted = x.mul_add(LOG2E, SHIFTER);
    let n = shifted - SHIFTER;
    let r = n.mul_add(-LN2_HI, x);
    let r = n.mul_add(-LN2_LO, r);
    let mut p = INV_FACTORIAL[11];
    for &c in INV_FACTORIAL[..11].iter().rev() {
        p = p.mul_add(r, c);
    }
    // The low mantissa bits of `shifted` hold `2^51 + n`; adding the exponent bias and shifting
    // by 52 leaves exactly the biased exponent `n + 1023` (in [323, 1023]) of `2^n`.
    let scale = f64::from_bits(shifted.to_bits().wrapping_add(1023) << 52);
    p * scale
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_libm_to_1e_14_relative() {
        let mut worst: f64 = 0.0;
        let steps = 2_000_000;
        for i in 0..=steps {
            let x = -700.0 * (i as f64 / steps as f64).powi(2);
            let (fast, exact) = (exp_nonpositive(x), x.exp());
            worst = worst.max((fast - exact).abs() / exact);
        }
        assert!(worst <= 1e-14, "worst relative error {worst:e}");
    }

    #[test]
    fn edge_arguments() {
        assert_eq!(exp_nonpositive(0.0), 1.0);
        assert_eq!(exp_nonpositive(-0.0), 1.0);
        let floor = exp_nonpositive(MIN_ARG);
        assert!(floor > 0.0 && floor.is_normal());
        assert_eq!(exp_nonpositive(-1e300), floor);
        assert_eq!(exp_nonpositive(f64::NEG_INFINITY), floor);
        assert_eq!(exp_nonpositive(f64::NAN), floor);
    }
}
