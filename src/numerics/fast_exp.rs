//! A branch-free exponential that loops vectorise (libm's `exp` is an opaque scalar call): the railpad
//! law evaluates one per pad and stage, 200 per right-hand side.
//!
//! Cody–Waite reduction x = n ln 2 + r with |r| ≤ ln 2 / 2, e^r by its Taylor polynomial of degree 13
//! in Estrin's form (truncation < 5e-18 relative), 2ⁿ assembled in the exponent bits. Within 2 ulp of
//! libm on the test's grid of [−708, 709] (measured there, not a proven bound); outside it the
//! argument saturates (results near 2^±1022: the laws never get there, but nothing turns into a wrong
//! small number), NaN stays NaN.

const LOG2_E: f64 = std::f64::consts::LOG2_E;
/// ln 2 split so `n · LN2_HI` is exact for |n| < 2¹¹.
#[allow(clippy::excessive_precision)] // fdlibm's split of ln 2, as published
const LN2_HI: f64 = 6.931_471_803_691_238_164_90e-1;
#[allow(clippy::excessive_precision)]
const LN2_LO: f64 = 1.908_214_929_270_587_700_02e-10;
/// 1/i! for i = 0..=13: the Taylor coefficients of e^r.
const COEF: [f64; 14] = [
    1.0,
    1.0,
    0.5,
    1.0 / 6.0,
    1.0 / 24.0,
    1.0 / 120.0,
    1.0 / 720.0,
    1.0 / 5_040.0,
    1.0 / 40_320.0,
    1.0 / 362_880.0,
    1.0 / 3_628_800.0,
    1.0 / 39_916_800.0,
    1.0 / 479_001_600.0,
    1.0 / 6_227_020_800.0,
];
/// 1.5 · 2⁵²: adding it rounds to an integer held in the low mantissa bits.
const SHIFT: f64 = 6_755_399_441_055_744.0;

/// e^x, branch-free (see the module docs).
#[inline(always)]
pub fn exp(x: f64) -> f64 {
    exp_lanes([x])[0]
}

/// [`exp`] of N values, each loop over all N (the compiler vectorises them along the values), so the
/// N chains run side by side on the SIMD lanes. The same operations per value for every N: the
/// results are bitwise those of [`exp`].
#[inline(always)]
pub(crate) fn exp_lanes<const N: usize>(x: [f64; N]) -> [f64; N] {
    let (mut r, mut shifted) = ([0.0; N], [0.0; N]);
    for j in 0..N {
        // Two selects, not min/max or nested branches: NaN passes through, and the lanes vectorise.
        let xj = if x[j] > 709.0 { 709.0 } else { x[j] };
        let xj = if xj < -708.0 { -708.0 } else { xj };
        shifted[j] = xj.mul_add(LOG2_E, SHIFT);
        let n = shifted[j] - SHIFT;
        r[j] = n.mul_add(-LN2_LO, n.mul_add(-LN2_HI, xj));
    }
    // Estrin's scheme: the pairs c_{2i} + c_{2i+1} r joined by r², r⁴ and r⁸, 16 operations with a
    // critical path of 4 (Horner's 13 each waited on the one before).
    let c = &COEF;
    let mut p = [0.0; N];
    for j in 0..N {
        let r = r[j];
        let (r2, mut q) = (r * r, [0.0; 7]);
        for (i, q) in q.iter_mut().enumerate() {
            *q = c[2 * i + 1].mul_add(r, c[2 * i]);
        }
        let (r4, lo) = (r2 * r2, q[1].mul_add(r2, q[0]));
        let lo = q[3].mul_add(r2, q[2]).mul_add(r4, lo);
        let hi = q[6].mul_add(r4, q[5].mul_add(r2, q[4]));
        p[j] = hi.mul_add(r4 * r4, lo);
    }
    for j in 0..N {
        let n_bits = shifted[j].to_bits().wrapping_sub(SHIFT.to_bits()); // n, two's complement
        p[j] *= f64::from_bits(n_bits.wrapping_add(1023) << 52);
    }
    p
}

/// Largest |u| [`exp_small_lanes`] takes: its degree-6 Taylor polynomial truncates below 4.6e-17
/// relative there ((1/64)⁷/7!).
pub(crate) const SMALL_ARG: f64 = 1.0 / 64.0;

/// e^u for |u| ≤ [`SMALL_ARG`] on N lanes, by its Taylor polynomial of degree 6 in Estrin's form: no
/// reduction, no clamp, no exponent assembly (a critical path of 3 operations after u², where
/// [`exp_lanes`] has 9). Within 2 ulp of libm on the test's grid; outside |u| ≤ [`SMALL_ARG`] it
/// is not e^u.
#[inline(always)]
pub(crate) fn exp_small_lanes<const N: usize>(u: [f64; N]) -> [f64; N] {
    let c = &COEF;
    let mut p = [0.0; N];
    for j in 0..N {
        let u = u[j];
        let (u2, q0, q1) = (u * u, c[1].mul_add(u, c[0]), c[3].mul_add(u, c[2]));
        let q2 = c[5].mul_add(u, c[4]);
        let u4 = u2 * u2;
        let lo = q1.mul_add(u2, q0);
        p[j] = (c[6] * u2 + q2).mul_add(u4, lo);
    }
    p
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ulps(a: f64, b: f64) -> u64 {
        (a.to_bits() as i64 - b.to_bits() as i64).unsigned_abs()
    }

    #[test]
    fn matches_libm_within_two_ulp() {
        let mut worst = 0;
        for i in 0..200_001 {
            for x in [
                -708.0 + 1417.0 * i as f64 / 200_000.0,
                -12.0 + 24.0 * i as f64 / 200_000.0,
                (i as f64 - 1e5) * 1e-9,
            ] {
                let u = ulps(exp(x), x.exp());
                assert!(
                    u <= 2,
                    "exp({x:e}) = {:e}, libm {:e} ({u} ulp)",
                    exp(x),
                    x.exp()
                );
                worst = worst.max(u);
            }
        }
        assert!(worst <= 2);
    }

    /// The lane form gives the scalar form's results, bitwise, at several lane counts.
    #[test]
    fn lanes_match_scalar() {
        fn check<const N: usize>() {
            let x: [f64; N] = std::array::from_fn(|i| (i as f64 * 0.37).sin() * 3.0 - 0.5);
            for (o, &x) in exp_lanes(x).iter().zip(&x) {
                assert_eq!(o.to_bits(), exp(x).to_bits(), "N {N}, exp({x})");
            }
            assert!(exp_lanes([f64::NAN; N]).iter().all(|v| v.is_nan()));
        }
        check::<1>();
        check::<4>();
        check::<16>();
        check::<17>();
    }

    #[test]
    fn small_argument_form_matches_libm() {
        let mut worst = 0;
        for i in 0..=200_000 {
            let u = SMALL_ARG * (i as f64 / 100_000.0 - 1.0);
            let got = exp_small_lanes([u, -u, 0.37 * u, 1e-3 * u]);
            for (g, u) in got.iter().zip([u, -u, 0.37 * u, 1e-3 * u]) {
                worst = worst.max(ulps(*g, u.exp()));
            }
        }
        assert!(worst <= 2, "worst {worst} ulp");
    }

    #[test]
    fn edge_values() {
        assert_eq!(exp(0.0), 1.0);
        assert!(exp(f64::NAN).is_nan());
        assert!(exp(1e6).is_finite() && exp(1e6) > 1e307);
        assert!(exp(-1e6) > 0.0 && exp(-1e6) < 1e-307);
    }
}
