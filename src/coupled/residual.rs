//! Residual flexibility (static correction) of the rail modes a truncated model leaves out.
//!
//! The rail field is `w = Σ_{k ≤ K} sin(α_k x) q_k`; the modes above K respond to the wheel load below
//! their natural frequencies, i.e. quasi-statically. Their static deflection under a point load P at x is
//! `P · c(x)`, `c(x) = Σ_{k > K} sin²(α_k x) · 2/(ρAL) / a_eff,k` (a_eff,k: the deflection stiffness of
//! mode k with its rotation condensed), which a truncated model misses: its contact is too stiff, and the
//! impact factor converges only like 1/K. Adding `c` as a spring in series with the Hertz spring restores
//! the exact static compliance under the wheel for any K, so a few hundred modes carry the dynamics.
//!
//! The pads are point loads on the rail too: their law is seen through the same compliance
//! ([`pad_in_series`]).
//!
//! `c(x)` is taken at its span average (`sin² → ½`); the neglected `cos 2α_k x` part is below 1 % of `c`
//! more than `L/(2πK)·50` from the rail ends. The residual coupling between a wheel and a pad or another
//! wheel is neglected too: it decays within ~1/α_K of the load (a few cm at K = 400).

use crate::track::laws::SupportLaw;

/// Span-averaged residual compliance (m/N) of the modes above those in `a_eff` (per-mode deflection
/// stiffness a_eff,k = (κGA + k₁) α_k²/ρA + … divided by ρA, 1/s²), for modes k = 1, 2, … with wavenumber
/// α_k = kπ/L: `½ Σ_{k > K} load_scale / a_eff,k`. Modes up to 64 K are summed from `a_eff_of`, the rest
/// from the shear-dominated asymptote a_eff,k → `shear_n · α_k² / mass_kg_m` in closed form (the tail of
/// Σ 1/k²).
pub fn residual_compliance_m_n(
    retained: usize,
    length_m: f64,
    load_scale: f64,
    a_eff_of: impl Fn(f64) -> f64,
    shear_n: f64,
    mass_kg_m: f64,
) -> f64 {
    let k_max = 64 * retained.max(16);
    let alpha = |k: usize| k as f64 * std::f64::consts::PI / length_m;
    let summed: f64 = (retained + 1..=k_max)
        .map(|k| 1.0 / a_eff_of(alpha(k)))
        .sum();
    // Σ_{k > k_max} 1/k² ≈ 1/(k_max + ½).
    let tail =
        mass_kg_m / shear_n * (length_m / std::f64::consts::PI).powi(2) / (k_max as f64 + 0.5);
    0.5 * load_scale * (summed + tail)
}

/// Hertz contact (eq. 3.47) in series with a linear compliance `c_m_n`: the force P with
/// `P = C_H δ^{3/2}` and `δ + c P = overlap_m` (the approach shared between the contact and the
/// residual rail deflection). Zero without overlap; c = 0 gives eq. 3.47 itself.
#[inline]
pub fn hertz_force_in_series(c_h: f64, c_m_n: f64, overlap_m: f64) -> f64 {
    hertz_forces_in_series(c_h, c_m_n, [overlap_m])[0]
}

/// [`hertz_force_in_series`] for N contacts at once (the wheels of the car): the Newton steps run
/// on all N side by side, each contact frozen once its own step is below its tolerance, so every
/// contact takes the steps it takes alone (the same results, bitwise). One contact after the other,
/// each waited on its chain of divisions.
#[inline(always)]
pub fn hertz_forces_in_series<const N: usize>(
    c_h: f64,
    c_m_n: f64,
    overlap_m: [f64; N],
) -> [f64; N] {
    if c_m_n == 0.0 {
        return overlap_m.map(|o| crate::coupled::contact::hertz_force(c_h, o));
    }
    // In s = √δ: f(s) = s² + a s³ − overlap, a = c C_H, convex and increasing for s > 0, so Newton from
    // the right (s = √overlap, f ≥ 0) decreases monotonically onto the root.
    let a = c_m_n * c_h;
    let mut done = overlap_m.map(|o| o <= 0.0); // no contact: zero force
    let mut s = overlap_m.map(|o| o.max(0.0).sqrt());
    for _ in 0..30 {
        if done.iter().all(|&d| d) {
            break;
        }
        for j in 0..N {
            let f = s[j] * s[j] * (1.0 + a * s[j]) - overlap_m[j];
            let ds = f / (s[j] * (2.0 + 3.0 * a * s[j]));
            let next = s[j] - ds;
            s[j] = if done[j] { s[j] } else { next };
            done[j] |= ds <= 1e-15 * next;
        }
    }
    std::array::from_fn(|j| {
        if overlap_m[j] <= 0.0 {
            0.0
        } else {
            c_h * s[j] * s[j] * s[j]
        }
    })
}

/// A pad law in series with the residual compliance `c_m_n`: the force F with
/// `F = f(z − c F, ż)` for the pad's compression `z_m` and rate `zdot_m_s` seen by the retained modes
/// (the residual modes are quasi-static, so the damper sees the retained modes' rate). Two Newton
/// steps from the first-order force f(z)/(1 + c K): c K is 1–5 % at K = 400 under service loads
/// (0.14 at 250 kN), so at rest they converge to rounding (the static state is exact); in motion the
/// tangent omits the damping's dependence on z and the error is ~1e-8 of the force.
#[inline(always)]
pub fn pad_in_series<P: SupportLaw>(pad: &P, z_m: f64, zdot_m_s: f64, c_m_n: f64) -> f64 {
    pad_in_series_lanes(pad, [z_m], [zdot_m_s], c_m_n)[0]
}

/// [`pad_in_series`] on N pads side by side (so the laws' exponentials run on the SIMD lanes), each
/// pad's result bitwise its own.
#[inline(always)]
pub fn pad_in_series_lanes<P: SupportLaw, const N: usize>(
    pad: &P,
    z_m: [f64; N],
    zdot_m_s: [f64; N],
    c_m_n: f64,
) -> [f64; N] {
    let (mut f, k) = pad.force_and_stiffness_lanes(z_m, zdot_m_s);
    for j in 0..N {
        f[j] /= 1.0 + c_m_n * k[j];
    }
    for _ in 0..2 {
        let mut z = [0.0; N];
        for j in 0..N {
            z[j] = z_m[j] - c_m_n * f[j];
        }
        let (g, k) = pad.force_and_stiffness_lanes(z, zdot_m_s);
        for j in 0..N {
            f[j] -= (f[j] - g[j]) / (1.0 + c_m_n * k[j]);
        }
    }
    f
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::coupled::contact::{hertz_force, HERTZ_CONSTANT_N_M15};

    #[test]
    fn series_contact_shares_the_approach() {
        let c_h = HERTZ_CONSTANT_N_M15;
        for c in [0.0, 1e-11, 7e-11, 1e-9] {
            for overlap in [1e-7, 3e-5, 1e-4, 4e-4] {
                let p = hertz_force_in_series(c_h, c, overlap);
                let delta = (p / c_h).powf(2.0 / 3.0);
                assert!(
                    (delta + c * p - overlap).abs() < 1e-13 * overlap.max(1e-6),
                    "c {c:e}, overlap {overlap:e}: δ {delta:e} + cP {:e}",
                    c * p
                );
            }
        }
        assert_eq!(
            hertz_force_in_series(c_h, 0.0, 1e-4),
            hertz_force(c_h, 1e-4)
        );
        assert_eq!(hertz_force_in_series(c_h, 1e-10, -1e-6), 0.0);
    }

    /// The contacts side by side give each contact's own result bitwise, whatever the others'
    /// Newton steps: no contact, small and large overlaps in one call.
    #[test]
    fn series_contacts_at_once_match_one_at_a_time() {
        let c_h = HERTZ_CONSTANT_N_M15;
        let overlaps = [-1e-6, 0.0, 1e-9, 3e-5, 1e-4, 4e-4, 2e-3, 7e-5];
        for c in [0.0, 1e-11, 7e-11, 1e-9] {
            let together = hertz_forces_in_series(c_h, c, overlaps);
            for (p, o) in together.iter().zip(overlaps) {
                assert_eq!(
                    p.to_bits(),
                    hertz_force_in_series(c_h, c, o).to_bits(),
                    "c {c:e}, {o:e}"
                );
            }
        }
    }

    /// The series pad force shares the compression: F = f(z − c F) for the exponential pad, and
    /// F = z / (1/k + c) for a linear spring at rest.
    #[test]
    fn pad_in_series_shares_the_compression() {
        use crate::track::laws::{LinearLaw, Support};
        use crate::track::{ForceLaw, Law, TrackParams};
        let c = 7e-11;
        let lin = LinearLaw {
            k_n_m: 140e6,
            c_n_s_m: 0.0,
        };
        let d = 1.3e-4;
        let f = pad_in_series(&lin, d, 0.0, c);
        assert!((f / (d / (1.0 / 140e6 + c)) - 1.0).abs() < 1e-13);
        let pad = Support::pad(
            &TrackParams::thesis_4_1(),
            Law::Nonlinear,
            ForceLaw::Tangent,
        );
        for (z, zd) in [(5e-5, 0.0), (2e-4, 0.0), (4e-4, 0.05), (-1e-5, -0.02)] {
            let f = pad_in_series(&pad, z, zd, c);
            let g = pad.force(z - c * f, zd);
            // Newton takes the elastic tangent only: quadratic at rest, linear (rate ∝ c ∂C/∂z ż) in motion.
            let tol = if zd == 0.0 { 1e-12 } else { 1e-7 };
            assert!(
                (f - g).abs() < tol * g.abs().max(1.0),
                "z {z:e}: {f} vs {g}"
            );
        }
    }

    /// Simply supported beam with a(α) = s α²/m: ½ Σ_{k>K} scale/a_k = ½ scale m L²/(π² s) Σ_{k>K} 1/k².
    #[test]
    fn residual_compliance_matches_the_series_tail() {
        let (l, m, s, scale) = (60.0, 60.0, 2.0e8, 2.0 / (60.0 * 60.0));
        for retained in [100, 400, 1600] {
            let c = residual_compliance_m_n(retained, l, scale, |a| s * a * a / m, s, m);
            let exact: f64 = 0.5 * scale * m / s
                * (l / std::f64::consts::PI).powi(2)
                * (std::f64::consts::PI.powi(2) / 6.0
                    - (1..=retained)
                        .map(|k| 1.0 / (k as f64).powi(2))
                        .sum::<f64>());
            assert!(
                (c / exact - 1.0).abs() < 1e-5,
                "K {retained}: {c:e} vs {exact:e}"
            );
        }
    }
}
