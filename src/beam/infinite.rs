//! Infinite Euler–Bernoulli beam on a Winkler or Pasternak foundation under a constant moving load
//! (thesis ch. 2, eq. 2.1–2.65), steady state in the moving frame ξ = x − vt.
//!
//! One method covers every regime (sub-/super-critical, undamped, under-/over-damped, one or two
//! foundation parameters): the four roots γ_j of Q(γ) = γ⁴ − 2av²γ² + 2c₁γ² − idvγ + b² (eq. 2.40) and
//! the residue sums W(ξ) = (P/EI)·i·Σ_{Im γ_j > 0} e^{iγ_jξ}/Q′(γ_j) for ξ > 0 and
//! −(P/EI)·i·Σ_{Im γ_j < 0} … for ξ < 0. Without damping, roots on the real axis (supercritical speed)
//! are assigned by the radiation condition, i.e. the limit d → 0⁺. The roots come from the real
//! quartic Q(is) = s⁴ + (2av² − 2c₁)s² + dv s + b².
//!
//! Deflection w is positive downward (in the load's direction); M = EI w″ (eq. 2.24), T = EI w‴ (eq. 2.27).
use crate::error::{finite, non_negative, positive, Error, InputError, Result};
use nalgebra::Complex;

const I: Complex<f64> = Complex::new(0.0, 1.0);
use serde::Serialize;

/// Beam and foundation (SI).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BeamParams {
    /// Bending stiffness EI (N m²).
    pub ei_n_m2: f64,
    /// Mass per length ρ_r (kg/m).
    pub mass_kg_m: f64,
    /// Winkler modulus k_f (N/m²).
    pub foundation_n_m2: f64,
    /// Pasternak shear parameter k₁ (N); 0 for a Winkler foundation.
    pub shear_n: f64,
    /// Moving load P (N).
    pub load_n: f64,
}

impl BeamParams {
    /// Table 2.1 (Mallik et al. 2006).
    pub fn table_2_1() -> Self {
        Self {
            ei_n_m2: 1.75e6,
            mass_kg_m: 25.0,
            foundation_n_m2: 40.78e5,
            shear_n: 66.6875e4,
            load_n: 99.36e3,
        }
    }

    pub fn validate(&self) -> Result<(), InputError> {
        positive("ei_n_m2", self.ei_n_m2)?;
        positive("mass_kg_m", self.mass_kg_m)?;
        non_negative("foundation_n_m2", self.foundation_n_m2)?;
        non_negative("shear_n", self.shear_n)?;
        finite("load_n", self.load_n)?;
        Ok(())
    }

    /// a = ρ/(2EI) (s²/m⁴).
    pub fn a(&self) -> f64 {
        self.mass_kg_m / (2.0 * self.ei_n_m2)
    }
    /// b = √(k_f/EI) (1/m²).
    pub fn b(&self) -> f64 {
        (self.foundation_n_m2 / self.ei_n_m2).sqrt()
    }
    /// c₁ = k₁/(2EI) (1/m²).
    pub fn c1(&self) -> f64 {
        self.shear_n / (2.0 * self.ei_n_m2)
    }
    /// Characteristic wavenumber λ = √(b/2) (1/m), the distance scale of sec. 2.6.
    pub fn lambda(&self) -> f64 {
        (0.5 * self.b()).sqrt()
    }
    /// Critical speed v_cr = √((b + c₁)/a) (m/s).
    pub fn critical_speed_m_s(&self) -> f64 {
        ((self.b() + self.c1()) / self.a()).sqrt()
    }
    /// Critical damping c_cr = 2√(ρ k_f) (N s/m²); the damping ratio is c/c_cr.
    pub fn critical_damping_n_s_m2(&self) -> f64 {
        2.0 * (self.mass_kg_m * self.foundation_n_m2).sqrt()
    }

    /// The same beam on a Winkler foundation (k₁ = 0).
    pub fn winkler(self) -> Self {
        Self {
            shear_n: 0.0,
            ..self
        }
    }
}

/// Steady-state response to the moving load at one speed and damping.
#[derive(Debug, Clone)]
pub struct SteadyState {
    /// Residue coefficients and roots for ξ ≥ 0 (upper half plane) and ξ < 0 (lower).
    ahead: Vec<(Complex<f64>, Complex<f64>)>,
    behind: Vec<(Complex<f64>, Complex<f64>)>,
    ei: f64,
}

impl SteadyState {
    /// Response at speed `v_m_s` with viscous damping `c_n_s_m2` (per length).
    pub fn new(beam: &BeamParams, v_m_s: f64, c_n_s_m2: f64) -> Result<Self> {
        beam.validate()?;
        positive("foundation_n_m2", beam.foundation_n_m2)?; // an infinite beam needs a foundation
        non_negative("speed_m_s", v_m_s)?;
        non_negative("damping_n_s_m2", c_n_s_m2)?;
        let (a, b, c1, d) = (beam.a(), beam.b(), beam.c1(), c_n_s_m2 / beam.ei_n_m2);
        let (qa, qb, qc) = (2.0 * a * v_m_s * v_m_s - 2.0 * c1, d * v_m_s, b * b);
        let roots = quartic_roots(qa, qb, qc);
        let scale = roots.iter().map(|r| r.norm()).fold(0.0, f64::max);
        for i in 0..4 {
            for j in i + 1..4 {
                if (roots[i] - roots[j]).norm() < 1e-7 * scale {
                    return Err(Error::Input(InputError::Invalid {
                        field: "speed_m_s".into(),
                        reason: format!(
                            "v = {v_m_s:.6} m/s is the critical speed {:.6} m/s of an undamped beam: the steady response is unbounded; add damping",
                            beam.critical_speed_m_s()
                        ),
                    }));
                }
            }
        }
        let q = |g: Complex<f64>| g.powi(4) - g * g * qa + qc - I * qb * g;
        let dq = |g: Complex<f64>| g.powi(3) * 4.0 - g * 2.0 * qa - I * qb;
        let p_ei = beam.load_n / beam.ei_n_m2;
        let (mut ahead, mut behind) = (Vec::new(), Vec::new());
        for mut g in roots {
            for _ in 0..3 {
                let step = q(g) / dq(g);
                if step.norm().is_finite() {
                    g -= step;
                }
            }
            let qp = dq(g);
            let on_axis = g.im.abs() <= 1e-10 * scale;
            // Radiation condition: a real root moves by δγ = i d v γ / Q′(γ) when damping appears.
            let upper = if on_axis {
                (g.re / qp.re) > 0.0
            } else {
                g.im > 0.0
            };
            if upper {
                ahead.push((I * p_ei / qp, g));
            } else {
                behind.push((-I * p_ei / qp, g));
            }
        }
        Ok(Self {
            ahead,
            behind,
            ei: beam.ei_n_m2,
        })
    }

    /// n-th derivative of the deflection with respect to ξ at `xi_m` (m^(1−n)).
    pub fn derivative(&self, xi_m: f64, n: i32) -> f64 {
        let set = if xi_m >= 0.0 {
            &self.ahead
        } else {
            &self.behind
        };
        set.iter()
            .map(|(c, g)| (c * (I * g).powi(n) * (I * g * xi_m).exp()).re)
            .sum::<f64>()
    }

    /// Deflection w(ξ) (m, downward positive).
    pub fn deflection_m(&self, xi_m: f64) -> f64 {
        self.derivative(xi_m, 0)
    }
    /// Bending moment M = EI w″ (N m), eq. 2.24.
    pub fn moment_n_m(&self, xi_m: f64) -> f64 {
        self.ei * self.derivative(xi_m, 2)
    }
    /// Shear force T = EI w‴ (N), eq. 2.27.
    pub fn shear_n(&self, xi_m: f64) -> f64 {
        self.ei * self.derivative(xi_m, 3)
    }
}

/// Roots of Q(γ) = γ⁴ − Aγ² − iBγ + C (eq. 2.40 with A = 2av² − 2c₁, B = dv, C = b²) by the
/// Aberth–Ehrlich iteration (simultaneous, cubically convergent; a companion-matrix QR can stall on
/// this structure).
fn quartic_roots(a: f64, b: f64, c: f64) -> [Complex<f64>; 4] {
    let coef = [
        Complex::new(c, 0.0),
        Complex::new(0.0, -b),
        Complex::new(-a, 0.0),
        Complex::new(0.0, 0.0),
        Complex::new(1.0, 0.0),
    ];
    let eval = |z: Complex<f64>| {
        let (mut p, mut dp) = (Complex::new(0.0, 0.0), Complex::new(0.0, 0.0));
        for k in (0..5).rev() {
            dp = dp * z + p;
            p = p * z + coef[k];
        }
        (p, dp)
    };
    let radius = 1.5 * (c.abs().sqrt() + a.abs() + b.abs().cbrt()).sqrt().max(1e-3);
    let mut z: [Complex<f64>; 4] = [0, 1, 2, 3]
        .map(|k| Complex::from_polar(radius, 0.4 + k as f64 * std::f64::consts::FRAC_PI_2));
    for _ in 0..500 {
        let mut moved = 0.0_f64;
        for i in 0..4 {
            let (p, dp) = eval(z[i]);
            if p.norm() == 0.0 {
                continue;
            }
            let ratio = p / dp;
            let repulse: Complex<f64> = (0..4)
                .filter(|&j| j != i)
                .map(|j| Complex::new(1.0, 0.0) / (z[i] - z[j]))
                .sum();
            let step = ratio / (Complex::new(1.0, 0.0) - ratio * repulse);
            if step.norm().is_finite() {
                z[i] -= step;
                moved = moved.max(step.norm() / z[i].norm().max(1e-300));
            }
        }
        if moved < 1e-15 {
            break;
        }
    }
    z
}

/// Static maxima of the same beam: deflection under the load (m), |moment| under the load (N m) and
/// the shear just beside it, P/2 (N).
pub fn static_maxima(beam: &BeamParams) -> Result<(f64, f64, f64)> {
    let s = SteadyState::new(beam, 0.0, 0.0)?;
    Ok((
        s.deflection_m(0.0),
        s.moment_n_m(0.0).abs(),
        0.5 * beam.load_n.abs(),
    ))
}

/// Dynamic magnification factors (Figs 2.16–2.19), each relative to the static maximum.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Dmf {
    /// max |w| / w_st.
    pub deflection: f64,
    /// |w(0)| / w_st (under the load).
    pub deflection_under: f64,
    /// Largest downward deflection behind the load (settlement) / w_st.
    pub settlement_behind: f64,
    /// Largest upward deflection ahead of the load (uplift) / w_st.
    pub uplift_ahead: f64,
    /// max |M| / M_st.
    pub moment: f64,
    /// |M(0)| / M_st.
    pub moment_under: f64,
}

/// DMFs at speed ratio `r` = v/v_cr and damping ratio `zeta` = c/c_cr, over ξλ ∈ [−40, 40].
pub fn dmf(beam: &BeamParams, r: f64, zeta: f64) -> Result<Dmf> {
    non_negative("speed_ratio", r)?;
    non_negative("damping_ratio", zeta)?;
    let s = SteadyState::new(
        beam,
        r * beam.critical_speed_m_s(),
        zeta * beam.critical_damping_n_s_m2(),
    )?;
    let (w_st, m_st, _) = static_maxima(beam)?;
    let lam = beam.lambda();
    let n = 16_000;
    let xs = (0..=n).map(|i| (-40.0 + 80.0 * i as f64 / n as f64) / lam);
    let (mut w_abs, mut settle, mut uplift, mut m_abs) = (0.0_f64, 0.0_f64, 0.0_f64, 0.0_f64);
    for xi in xs {
        let w = s.deflection_m(xi);
        w_abs = w_abs.max(w.abs());
        if xi <= 0.0 {
            settle = settle.max(w);
        }
        if xi >= 0.0 {
            uplift = uplift.max(-w);
        }
        m_abs = m_abs.max(s.moment_n_m(xi).abs());
    }
    Ok(Dmf {
        deflection: w_abs / w_st,
        deflection_under: s.deflection_m(0.0).abs() / w_st,
        settlement_behind: settle / w_st,
        uplift_ahead: uplift / w_st,
        moment: m_abs / m_st,
        moment_under: s.moment_n_m(0.0).abs() / m_st,
    })
}

/// Deflection at `xi_m` by direct numerical Fourier inversion of eq. 2.40 on the real axis (adaptive
/// Gauss–Kronrod, breakpoints at the poles' real parts, |γ| ≤ 2000λ): the independent check of the
/// residue solution.
pub fn deflection_by_quadrature(beam: &BeamParams, v_m_s: f64, c_n_s_m2: f64, xi_m: f64) -> f64 {
    let (a, b, c1, d) = (beam.a(), beam.b(), beam.c1(), c_n_s_m2 / beam.ei_n_m2);
    let qa = 2.0 * a * v_m_s * v_m_s - 2.0 * c1;
    let f = |g: f64| {
        let q = Complex::new(g.powi(4) - qa * g * g + b * b, -d * v_m_s * g);
        (Complex::new(0.0, g * xi_m).exp() / q).re
    };
    let big = 2000.0 * beam.lambda();
    let mut cuts: Vec<f64> = quartic_roots(qa, d * v_m_s, b * b)
        .iter()
        .map(|g| g.re)
        .filter(|x| x.abs() < big)
        .collect();
    cuts.extend([-big, big, 0.0]);
    let extra: Vec<f64> = (1..200)
        .map(|i| -big + 2.0 * big * i as f64 / 200.0)
        .collect();
    cuts.extend(extra);
    cuts.sort_by(f64::total_cmp);
    cuts.dedup();
    // Target 1e-9 of the static integral scale 2π/(8λ³), shared between the panels.
    let tol = 1e-9 * 2.0 * std::f64::consts::PI / (8.0 * beam.lambda().powi(3)) / cuts.len() as f64;
    let total: f64 = cuts
        .windows(2)
        .map(|w| adaptive_gk(&f, w[0], w[1], tol, 30))
        .sum();
    beam.load_n / beam.ei_n_m2 / (2.0 * std::f64::consts::PI) * total
}

/// Adaptive 7–15 Gauss–Kronrod quadrature of `f` on [a, b] to absolute tolerance `tol`.
fn adaptive_gk(f: &impl Fn(f64) -> f64, a: f64, b: f64, tol: f64, depth: u32) -> f64 {
    const XK: [f64; 8] = [
        0.991455371120813,
        0.949107912342759,
        0.864864423359769,
        0.741531185599394,
        0.586087235467691,
        0.405845151377397,
        0.207784955007898,
        0.0,
    ];
    const WK: [f64; 8] = [
        0.022935322010529,
        0.063092092629979,
        0.104790010322250,
        0.140653259715525,
        0.169004726639267,
        0.190350578064785,
        0.204432940075298,
        0.209482141084728,
    ];
    const WG: [f64; 4] = [
        0.129484966168870,
        0.279705391489277,
        0.381830050505119,
        0.417959183673469,
    ];
    let (c, h) = (0.5 * (a + b), 0.5 * (b - a));
    let (mut k, mut g) = (WK[7] * f(c), WG[3] * f(c));
    for i in 0..7 {
        let s = f(c - h * XK[i]) + f(c + h * XK[i]);
        k += WK[i] * s;
        if i % 2 == 1 {
            g += WG[i / 2] * s;
        }
    }
    let (k, g) = (k * h, g * h);
    if (k - g).abs() <= tol || depth == 0 {
        return k;
    }
    adaptive_gk(f, a, c, 0.5 * tol, depth - 1) + adaptive_gk(f, c, b, 0.5 * tol, depth - 1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn static_winkler_deflection_is_p_over_8_ei_lambda_cubed() {
        let b = BeamParams::table_2_1().winkler();
        let (w, m, _) = static_maxima(&b).unwrap();
        let lam = b.lambda();
        assert!(
            (w / (b.load_n / (8.0 * b.ei_n_m2 * lam.powi(3))) - 1.0).abs() < 1e-12,
            "w {w}"
        );
        assert!((m / (b.load_n / (4.0 * lam)) - 1.0).abs() < 1e-12, "M {m}");
    }

    #[test]
    fn undamped_winkler_under_the_load_follows_the_closed_form() {
        let b = BeamParams::table_2_1().winkler();
        let (w_st, _, _) = static_maxima(&b).unwrap();
        for r in [0.1, 0.3, 0.5, 0.75, 0.9, 0.99] {
            let s = SteadyState::new(&b, r * b.critical_speed_m_s(), 0.0).unwrap();
            let want = 1.0 / (1.0 - r * r).sqrt();
            assert!(
                (s.deflection_m(0.0) / w_st / want - 1.0).abs() < 1e-9,
                "r = {r}"
            );
        }
    }

    #[test]
    fn residues_match_numerical_fourier_inversion() {
        let b = BeamParams::table_2_1();
        let (w_st, _, _) = static_maxima(&b).unwrap();
        let lam = b.lambda();
        for r in [0.3, 0.9, 1.25, 2.0] {
            for z in [0.0005, 0.1, 0.3, 1.5] {
                let (v, c) = (r * b.critical_speed_m_s(), z * b.critical_damping_n_s_m2());
                let s = SteadyState::new(&b, v, c).unwrap();
                for xl in [-3.0, -1.0, -0.2, 0.0, 0.5, 2.0] {
                    let xi = xl / lam;
                    let (res, num) = (s.deflection_m(xi), deflection_by_quadrature(&b, v, c, xi));
                    assert!(
                        (res - num).abs() <= 1e-6 * w_st,
                        "r {r} z {z} ξλ {xl}: {res} vs {num}"
                    );
                }
            }
        }
    }

    #[test]
    fn undamped_critical_speed_is_a_clear_error_and_near_critical_is_finite() {
        let b = BeamParams::table_2_1();
        let e = SteadyState::new(&b, b.critical_speed_m_s(), 0.0)
            .unwrap_err()
            .to_string();
        assert!(e.contains("critical"), "{e}");
        let s = SteadyState::new(&b, 0.999 * b.critical_speed_m_s(), 0.0).unwrap();
        assert!(s.deflection_m(0.0).is_finite());
        let s = SteadyState::new(&b, 1.001 * b.critical_speed_m_s(), 0.0).unwrap();
        assert!(s.deflection_m(-0.5).is_finite() && s.deflection_m(0.5).is_finite());
    }

    /// Supercritical and undamped: the radiation condition puts the long wave behind and the short one ahead.
    #[test]
    fn supercritical_undamped_waves_are_continuous_at_the_load() {
        let b = BeamParams::table_2_1();
        let s = SteadyState::new(&b, 1.5 * b.critical_speed_m_s(), 0.0).unwrap();
        let (w_st, _, _) = static_maxima(&b).unwrap();
        let e = 1e-9;
        for n in [0, 1, 2] {
            let (l, r) = (s.derivative(-e, n), s.derivative(e, n));
            let scale = w_st * b.lambda().powi(n);
            assert!((l - r).abs() <= 1e-6 * scale, "derivative {n}: {l} vs {r}");
        }
        // The shear force jumps by the load.
        assert!(((s.shear_n(e) - s.shear_n(-e)).abs() / b.load_n - 1.0).abs() < 1e-6);
    }
}
