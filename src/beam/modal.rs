//! Finite simply supported beam on a Winkler/Pasternak foundation under a moving load or a moving
//! mass, by modal superposition (thesis eq. 2.66–2.72), integrated with RK4.
//!
//! Modal equations, multiplied by the modal mass m₀ = ρl/2 (eq. 2.71 with its sign and sum corrected,
//! INTERPRETATIONS B2–B3):
//! m₀ q̈_k + (cl/2) q̇_k + m₀ ω_k² q_k = F(t) Y_k(vt), ω_k² = (EIα_k⁴ + k₁α_k² + k_f)/ρ, α_k = kπ/l.
//! Moving load: F = P. Moving mass M = P/g: F = Mg − M ẅ_M, where the mass follows the beam under it,
//! ẅ_M = Σ_j (Y_j q̈_j + 2v Y_j′ q̇_j + v² Y_j″ q_j) (the total derivative; the thesis keeps only the
//! first term, available as [`Mover::MassThesis`]). The mass couples every mode through the rank-one
//! term M Y Yᵀ q̈, solved by Sherman–Morrison in O(K) per evaluation.
use crate::beam::BeamParams;
use crate::error::{non_negative, positive, Result};
use crate::input::units::STANDARD_GRAVITY_M_S2;
use crate::numerics::integrate::{Rk4, System};
use serde::Serialize;
use std::f64::consts::PI;

/// What moves along the beam.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Mover {
    /// A constant force P.
    Load,
    /// A mass M = P/g with its full (convective) acceleration.
    Mass,
    /// A mass with ẅ_M = Σ Y_j q̈_j only, as eq. 2.71 prints it.
    MassThesis,
}

/// A finite beam traverse.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Traverse {
    pub beam: BeamParams,
    /// Span l (m).
    pub length_m: f64,
    /// Number of sine modes K (the thesis uses 60).
    pub modes: usize,
    /// Viscous damping c per length (N s/m²).
    pub damping_n_s_m2: f64,
    pub speed_m_s: f64,
    pub mover: Mover,
}

/// Peak results of a traverse (over the time the load is on the span).
#[derive(Debug, Clone, Serialize)]
pub struct TraverseResult {
    /// Largest deflection under the load (m).
    pub max_deflection_under_m: f64,
    /// Largest |bending moment| under the load (N m).
    pub max_moment_under_n_m: f64,
    /// Largest midspan deflection (m).
    pub max_midspan_m: f64,
    /// Sampled history: time (s), load position (m), deflection under the load (m), moment under the load (N m).
    pub history: Vec<[f64; 4]>,
}

struct Modal<'a> {
    t: &'a Traverse,
    alpha: Vec<f64>,
    omega2: Vec<f64>,
    m0: f64,
    y: Vec<f64>,
    yp: Vec<f64>,
    ypp: Vec<f64>,
    r: Vec<f64>,
}

impl Modal<'_> {
    fn shapes(&mut self, x: f64) {
        for k in 0..self.alpha.len() {
            let (s, c) = (self.alpha[k] * x).sin_cos();
            self.y[k] = s;
            self.yp[k] = self.alpha[k] * c;
            self.ypp[k] = -self.alpha[k] * self.alpha[k] * s;
        }
    }
}

impl System for Modal<'_> {
    fn rhs(&mut self, t_s: f64, y: &[f64], dy: &mut [f64]) {
        let k = self.alpha.len();
        let (q, qd) = y.split_at(k);
        let (dq, dqd) = dy.split_at_mut(k);
        dq.copy_from_slice(qd);
        let tr = self.t;
        self.shapes(tr.speed_m_s * t_s);
        let p = tr.beam.load_n;
        let mass = p / STANDARD_GRAVITY_M_S2;
        let v = tr.speed_m_s;
        let (force, m_on) = match tr.mover {
            Mover::Load => (p, 0.0),
            Mover::MassThesis => (p, mass),
            Mover::Mass => {
                let conv: f64 = (0..k)
                    .map(|j| 2.0 * v * self.yp[j] * qd[j] + v * v * self.ypp[j] * q[j])
                    .sum();
                (p - mass * conv, mass)
            }
        };
        let c = 0.5 * tr.damping_n_s_m2 * tr.length_m;
        for j in 0..k {
            self.r[j] = (force * self.y[j] - c * qd[j]) / self.m0 - self.omega2[j] * q[j];
        }
        // (I + μ Y Yᵀ) q̈ = r with μ = M/m₀ (Sherman–Morrison).
        let mu = m_on / self.m0;
        let yr: f64 = self.y.iter().zip(&self.r).map(|(a, b)| a * b).sum();
        let yy: f64 = self.y.iter().map(|a| a * a).sum();
        let s = mu * yr / (1.0 + mu * yy);
        for j in 0..k {
            dqd[j] = self.r[j] - s * self.y[j];
        }
    }
}

impl Traverse {
    fn validate(&self) -> Result<()> {
        self.beam.validate()?;
        positive("length_m", self.length_m)?;
        positive("modes", self.modes as f64)?;
        non_negative("damping_n_s_m2", self.damping_n_s_m2)?;
        positive("speed_m_s", self.speed_m_s)?;
        Ok(())
    }

    /// Runs the traverse from the load entering at x = 0 (beam at rest) to its exit at x = l, keeping
    /// `samples` history points.
    pub fn run(&self, samples: usize) -> Result<TraverseResult> {
        self.validate()?;
        let b = &self.beam;
        let k = self.modes;
        let alpha: Vec<f64> = (1..=k).map(|j| j as f64 * PI / self.length_m).collect();
        let omega2: Vec<f64> = alpha
            .iter()
            .map(|a| (b.ei_n_m2 * a.powi(4) + b.shear_n * a * a + b.foundation_n_m2) / b.mass_kg_m)
            .collect();
        let duration = self.length_m / self.speed_m_s;
        // 0.5 rad per step at the highest mode: RK4 phase error ~ (ωdt)⁵/120 < 3e-4 per step there,
        // and the modes that carry the response are far slower.
        let steps = ((duration * omega2[k - 1].sqrt() / 0.5).ceil() as usize).max(200);
        let dt = duration / steps as f64;
        let mut sys = Modal {
            t: self,
            alpha,
            omega2,
            m0: 0.5 * b.mass_kg_m * self.length_m,
            y: vec![0.0; k],
            yp: vec![0.0; k],
            ypp: vec![0.0; k],
            r: vec![0.0; k],
        };
        let mut state = vec![0.0; 2 * k];
        let mut rk = Rk4::new(2 * k);
        let every = (steps / samples.max(1)).max(1);
        let mut out = TraverseResult {
            max_deflection_under_m: 0.0,
            max_moment_under_n_m: 0.0,
            max_midspan_m: 0.0,
            history: Vec::new(),
        };
        let mid: Vec<f64> = sys
            .alpha
            .iter()
            .map(|a| (a * 0.5 * self.length_m).sin())
            .collect();
        for n in 0..=steps {
            let t = n as f64 * dt;
            let x = self.speed_m_s * t;
            sys.shapes(x);
            let q = &state[..k];
            let w: f64 = q.iter().zip(&sys.y).map(|(a, b)| a * b).sum();
            let m: f64 = b.ei_n_m2 * q.iter().zip(&sys.ypp).map(|(a, b)| a * b).sum::<f64>();
            let wm: f64 = q.iter().zip(&mid).map(|(a, b)| a * b).sum();
            out.max_deflection_under_m = out.max_deflection_under_m.max(w);
            out.max_moment_under_n_m = out.max_moment_under_n_m.max(m.abs());
            out.max_midspan_m = out.max_midspan_m.max(wm);
            if n % every == 0 {
                out.history.push([t, x, w, m]);
            }
            if n < steps {
                rk.step(&mut sys, t, &mut state, dt, |_, _, _| {});
            }
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Frýba's simply supported beam under a moving force (no foundation, undamped): the modal solver
    /// against his closed-form series, and the classic maximum dynamic factor ≈ 1.74 near α ≈ 0.6.
    #[test]
    fn fryba_moving_force_on_a_simply_supported_beam() {
        let beam = BeamParams {
            ei_n_m2: 1e9,
            mass_kg_m: 1e4,
            foundation_n_m2: 0.0,
            shear_n: 0.0,
            load_n: 1e5,
        };
        let l = 30.0;
        let vcr = PI / l * (beam.ei_n_m2 / beam.mass_kg_m).sqrt();
        let static_mid = beam.load_n * l.powi(3) / (48.0 * beam.ei_n_m2);
        let modes = 15;
        let fryba = |alpha: f64| {
            // v(l/2, t) = v₀ Σ_j sin(jπ/2)/(j²(j² − α²)) [sin jωt − (α/j) sin ω_j t], v₀ = 2Pl³/(π⁴EI).
            let v0 = 2.0 * beam.load_n * l.powi(3) / (PI.powi(4) * beam.ei_n_m2);
            let (v, w1) = (
                alpha * vcr,
                (PI / l).powi(2) * (beam.ei_n_m2 / beam.mass_kg_m).sqrt(),
            );
            let omega = PI * v / l;
            let n = 20_000;
            (0..=n)
                .map(|i| {
                    let t = l / v * i as f64 / n as f64;
                    (1..=modes)
                        .map(|j| {
                            let jf = j as f64;
                            (jf * PI / 2.0).sin() / (jf * jf * (jf * jf - alpha * alpha))
                                * ((jf * omega * t).sin() - alpha / jf * (jf * jf * w1 * t).sin())
                        })
                        .sum::<f64>()
                        * v0
                })
                .fold(f64::MIN, f64::max)
        };
        let mut best = (0.0, 0.0);
        for alpha in [0.5, 0.55, 0.6, 0.65, 0.7] {
            let tr = Traverse {
                beam,
                length_m: l,
                modes,
                damping_n_s_m2: 0.0,
                speed_m_s: alpha * vcr,
                mover: Mover::Load,
            };
            let ours = tr.run(10).unwrap().max_midspan_m;
            let theirs = fryba(alpha);
            assert!(
                (ours / theirs - 1.0).abs() < 5e-3,
                "α {alpha}: {ours} vs {theirs}"
            );
            if ours / static_mid > best.1 {
                best = (alpha, ours / static_mid);
            }
        }
        assert!(
            (best.1 - 1.73).abs() < 0.03 && (0.55..=0.65).contains(&best.0),
            "max factor {best:?}"
        );
    }

    #[test]
    fn vanishing_mass_reproduces_the_moving_load() {
        let beam = BeamParams::table_2_1();
        let base = Traverse {
            beam,
            length_m: 20.0,
            modes: 30,
            damping_n_s_m2: 100.0,
            speed_m_s: 25.0,
            mover: Mover::Load,
        };
        let load = base.run(10).unwrap();
        for mover in [Mover::Mass, Mover::MassThesis] {
            // M = P/g → 0: scale the load by 1e-9 and compare per unit load (the response is linear in P
            // apart from the O(M) inertia).
            let mass_small = Traverse {
                beam: BeamParams {
                    load_n: 1e-9 * beam.load_n,
                    ..beam
                },
                mover,
                ..base
            };
            let r = mass_small.run(10).unwrap();
            let ratio = r.max_deflection_under_m / (1e-9 * load.max_deflection_under_m);
            assert!((ratio - 1.0).abs() < 1e-6, "{mover:?}: {ratio}");
        }
    }

    #[test]
    fn bad_traverse_is_refused() {
        let t = Traverse {
            beam: BeamParams::table_2_1(),
            length_m: -1.0,
            modes: 10,
            damping_n_s_m2: 0.0,
            speed_m_s: 10.0,
            mover: Mover::Load,
        };
        assert!(t.run(10).is_err());
    }
}
