//! Run-time choice of the vector instruction set for the hot loops.
//!
//! The loops are written once over fixed-width lane arrays (`[f64; W]`) with explicit fused
//! multiply-adds; [`multiversion!`] compiles such a loop three times (AVX-512, AVX2 + FMA, and
//! the build's baseline) and calls the widest one the CPU has. Every lane does the same
//! operations in the same order in every version, so the results are bit-identical whichever
//! version runs (the baseline computes `mul_add` exactly too, only slower).

use std::sync::OnceLock;

/// An instruction set a [`multiversion!`] function can run with. Only [`Isa::detect`] and
/// [`Isa::available`] make values, so a value is always supported by the running CPU.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Isa {
    /// AVX-512 F/DQ/VL with FMA: 8 lanes of f64.
    Avx512,
    /// AVX2 with FMA: 4 lanes of f64.
    Avx2,
    /// Whatever the build targets (SSE2 on x86-64).
    Baseline,
}

impl Isa {
    /// The widest instruction set of this CPU (detected once).
    pub(crate) fn detect() -> Isa {
        static ISA: OnceLock<Isa> = OnceLock::new();
        *ISA.get_or_init(|| *Isa::available().first().unwrap_or(&Isa::Baseline))
    }

    /// Every instruction set this CPU runs, widest first (tests compare them).
    pub(crate) fn available() -> Vec<Isa> {
        let mut isas = Vec::new();
        #[cfg(target_arch = "x86_64")]
        {
            let fma = is_x86_feature_detected!("fma") && is_x86_feature_detected!("avx2");
            if fma
                && is_x86_feature_detected!("avx512f")
                && is_x86_feature_detected!("avx512dq")
                && is_x86_feature_detected!("avx512vl")
            {
                isas.push(Isa::Avx512);
            }
            if fma {
                isas.push(Isa::Avx2);
            }
        }
        isas.push(Isa::Baseline);
        isas
    }
}

/// `multiversion!(vis fn name(args) -> ret => body::<W512, W256>)` defines
/// `vis fn name(isa: Isa, args) -> ret` that runs `body::<W512>(args)` compiled for AVX-512,
/// `body::<W256>(args)` compiled for AVX2 + FMA, or `body::<W256>(args)` for the baseline.
/// `body` must be `#[inline(always)]` so that it is compiled inside each version.
macro_rules! multiversion {
    ($(#[$meta:meta])* $vis:vis fn $name:ident($($arg:ident: $ty:ty),* $(,)?) $(-> $ret:ty)?
        => $body:ident::<$w512:literal, $w256:literal>) => {
        $(#[$meta])*
        $vis fn $name(isa: $crate::ipcc::kernel::simd::Isa, $($arg: $ty),*) $(-> $ret)? {
            #[cfg(target_arch = "x86_64")]
            {
                #[target_feature(enable = "avx512f,avx512dq,avx512vl,avx2,fma")]
                unsafe fn avx512($($arg: $ty),*) $(-> $ret)? {
                    $body::<$w512>($($arg),*)
                }
                #[target_feature(enable = "avx2,fma")]
                unsafe fn avx2($($arg: $ty),*) $(-> $ret)? {
                    $body::<$w256>($($arg),*)
                }
                match isa {
                    // SAFETY: an `Isa` is only made by `Isa::detect`/`Isa::available`, which
                    // checked that this CPU has the features the version is compiled for.
                    $crate::ipcc::kernel::simd::Isa::Avx512 => return unsafe { avx512($($arg),*) },
                    $crate::ipcc::kernel::simd::Isa::Avx2 => return unsafe { avx2($($arg),*) },
                    $crate::ipcc::kernel::simd::Isa::Baseline => {}
                }
            }
            #[cfg(not(target_arch = "x86_64"))]
            let _ = isa;
            $body::<$w256>($($arg),*)
        }
    };
}

pub(crate) use multiversion;
