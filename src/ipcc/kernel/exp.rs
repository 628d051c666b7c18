//! `e^x` for the kernel's arguments `x <= 0`, written so that a loop over lanes vectorises:
//! no branch, no table, no call, no slow path for tiny results.
//!
//! Range reduction `x = n ln 2 + r` with `n = round(x / ln 2)` and `|r| <= ln 2 / 2`
//! (Cody-Waite: `ln 2` split into a high part exact in products with `n` and a low part), then
//! `e^r` by a degree-10 polynomial (the Chebyshev interpolant of `e^r` on
//! `[-0.347, 0.347]`, relative error 3e-16), then the scale `2^n` made from the exponent bits
//! of the rounding sum itself. The result is within 1e-15 relative of `e^x` for `x` in
//! `[-700, 0]` (tested against libm). Arguments below -700 (and NaN) are clamped to -700,
//! whose exponential (1e-304) is still a normal number: the kernel is far below any
//! tolerance there.

/// `1 / ln 2`.
const LOG2E: f64 = std::f64::consts::LOG2_E;
/// `1.5 * 2^52 + 1023`: adding it rounds a number of magnitude below `2^50` to an integer
/// `n`, and leaves `n + 1023`, the biased exponent of `2^n`, in the low mantissa bits.
const SHIFTER: f64 = 6_755_399_441_056_767.0;
/// High part of `ln 2` (fdlibm's `ln2_hi`: its low 21 bits are zero, so `n * LN2_HI` is exact
/// for `|n| < 2^21`).
const LN2_HI: f64 = 0.693_147_180_369_123_8;
/// `ln 2 - LN2_HI`.
const LN2_LO: f64 = 1.908_214_929_270_587_7e-10;
/// Smallest argument: `e^-700` is a normal number, so the exponent bits below never underflow.
const MIN_ARG: f64 = -700.0;

/// The polynomial's coefficients of `r^0 .. r^10` (Chebyshev interpolation of `e^r` at 11
/// nodes on `[-0.347, 0.347]`, computed with 50 digits by mpmath's `chebyfit`).
const POLY: [f64; 11] = [
    1.0,
    1.000_000_000_000_006_9,
    0.500_000_000_000_000_6,
    0.166_666_666_665_535_03,
    0.041_666_666_666_572_39,
    0.008_333_333_385_982_784,
    0.001_388_888_893_275_1,
    0.000_198_411_698_712_027_34,
    2.480_150_401_442_690_6e-5,
    2.764_034_682_613_85e-6,
    2.762_649_554_643_219_6e-7,
];

/// The constants of the exponential, each repeated over `W` lanes (`ln 2`'s parts negated, so
/// that every step is a plain multiply-add; negation is exact, so the result is the same).
///
/// The vector loops read them through an opaque reference ([`std::hint::black_box`]), which
/// keeps each one in memory as the operand of the instruction that uses it: AVX2 has 16 vector
/// registers, too few for these 16 constants and a pair loop's dozen live values, and without
/// it the compiler re-broadcasts every constant into a register on every pass (the direct sum's
/// loop then has 62 instructions instead of 38, and is 15% slower).
#[repr(C, align(64))]
pub(crate) struct ExpConstants<const W: usize> {
    min_arg: [f64; W],
    log2e: [f64; W],
    shifter: [f64; W],
    neg_ln2_hi: [f64; W],
    neg_ln2_lo: [f64; W],
    poly: [[f64; W]; 11],
}

impl<const W: usize> ExpConstants<W> {
    pub(crate) const fn new() -> ExpConstants<W> {
        let mut poly = [[0.0; W]; 11];
        let mut i = 0;
        while i < POLY.len() {
            poly[i] = [POLY[i]; W];
            i += 1;
        }
        ExpConstants {
            min_arg: [MIN_ARG; W],
            log2e: [LOG2E; W],
            shifter: [SHIFTER; W],
            neg_ln2_hi: [-LN2_HI; W],
            neg_ln2_lo: [-LN2_LO; W],
            poly,
        }
    }

    /// `e^x` for `x <= 0` in lane `l` (see the module docs); for `x > 0` the result is wrong by
    /// design (the kernel never asks).
    #[inline(always)]
    pub(crate) fn exp_nonpositive(&self, x: f64, l: usize) -> f64 {
        // `x > MIN_ARG` is false for NaN, so NaN is clamped too.
        let x = if x > self.min_arg[l] {
            x
        } else {
            self.min_arg[l]
        };
        let shifted = x.mul_add(self.log2e[l], self.shifter[l]);
        let n = shifted - self.shifter[l];
        let r = n.mul_add(self.neg_ln2_hi[l], x);
        let r = n.mul_add(self.neg_ln2_lo[l], r);
        let mut p = self.poly[10][l];
        for c in self.poly[..10].iter().rev() {
            p = p.mul_add(r, c[l]);
        }
        // The low mantissa bits of `shifted` are `2^51 + n + 1023`; shifted up by 52 only the
        // biased exponent `n + 1023` (in [13, 1023]) remains, with a zero sign and mantissa.
        let scale = f64::from_bits(shifted.to_bits() << 52);
        p * scale
    }
}

/// `e^x` for `x <= 0` (see the module docs), one number at a time: the definition that the
/// tests hold the vector loops and libm to.
#[cfg(test)]
pub(crate) fn exp_nonpositive(x: f64) -> f64 {
    const SCALAR: ExpConstants<1> = ExpConstants::new();
    SCALAR.exp_nonpositive(x, 0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_libm_to_1e_15_relative() {
        let mut worst: f64 = 0.0;
        let steps = 2_000_000;
        for i in 0..=steps {
            let x = -700.0 * (i as f64 / steps as f64).powi(2);
            let (fast, exact) = (exp_nonpositive(x), x.exp());
            worst = worst.max((fast - exact).abs() / exact);
        }
        println!("worst relative error {worst:e}");
        assert!(worst <= 1e-15, "worst relative error {worst:e}");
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
