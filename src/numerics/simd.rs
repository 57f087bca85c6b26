//! Which SIMD build of the hot loops runs (the right-hand side, the pad products, the integrator's
//! stage loops), chosen once from the CPU's features.

/// A build of the hot loops. Every build adds each element's terms in the same order, so the fused
/// builds give the same results at any SIMD width and differ from the portable one (separate multiply
/// and add) only in rounding; loops without `mul_add` give the same results in all three.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Simd {
    /// Baseline x86-64 (SSE2), or another architecture.
    Portable,
    /// AVX2 + FMA: 4 lanes.
    Fma,
    /// AVX-512F (with AVX2 + FMA): 8 lanes, 32 vector registers.
    Avx512,
}

impl Simd {
    /// The widest build this CPU runs.
    pub fn detect() -> Self {
        #[cfg(target_arch = "x86_64")]
        {
            use std::arch::is_x86_feature_detected as has;
            if has!("avx2") && has!("fma") {
                return if has!("avx512f") {
                    Simd::Avx512
                } else {
                    Simd::Fma
                };
            }
        }
        Simd::Portable
    }
}

/// The N values of `v` from `first`, as an array (a SIMD register's worth, for the hot loops).
#[inline(always)]
pub(crate) fn lanes_at<const N: usize>(v: &[f64], first: usize) -> [f64; N] {
    let mut out = [0.0; N];
    out.copy_from_slice(&v[first..first + N]);
    out
}
