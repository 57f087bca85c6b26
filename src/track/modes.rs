//! Natural frequencies of the linear track (thesis 3.6.2): one Timoshenko rail on discrete supports, each
//! a railpad, the rail's share of a sleeper and the ballast in series.
//!
//! Two independent methods:
//! - [`dsm_frequencies`]: the thesis' dynamic stiffness method (eq. 3.91–3.136). The span stiffness is
//!   built from the complex exponential solution (eq. 3.97–3.108, one formula for every frequency, no
//!   case split at the cut-off), the support enters as the frequency-dependent spring of eq. 3.129, and
//!   the roots of |K_R(ω)| = 0 are isolated with the Wittrick–Williams count, so none is missed or
//!   counted twice.
//! - [`fe_frequencies`]: Timoshenko finite elements (linear, reduced-integration shear) with the sleeper
//!   masses as degrees of freedom, Sturm-sequence bisection, and Richardson extrapolation over two meshes.
use crate::error::{positive, InputError, Result};
use crate::numerics::banded::SymBand;
use crate::track::TrackParams;
use nalgebra::{Complex, Matrix4, Vector4};
use serde::Serialize;
use std::f64::consts::PI;

/// Which stiffness sits under the sleeper mass in eq. 3.129.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum SupportReading {
    /// The ballast K_b: pad, sleeper and ballast in series (the static limit is K_p K_b/(K_p + K_b)).
    Ballast,
    /// K_s = K_p K_b/(K_p + K_b) as eq. 3.130 prints it (the pad then counts twice).
    PrintedKs,
}

/// Rail ends of the finite track.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Ends {
    /// Simply supported at x = 0 and L (the core model's rail).
    Pinned,
    /// Free ends at the outer sleepers (a track element assembly as in Fig 3.5).
    Free,
}

/// Timoshenko rail section.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct RailSection {
    /// Bending stiffness EI (N m²).
    pub ei: f64,
    /// Shear stiffness κGA (N).
    pub kga: f64,
    /// Mass per length (kg/m).
    pub mass_kg_m: f64,
    /// Rotary inertia per length ρI (kg m).
    pub rho_i: f64,
}

/// The linear periodic track of one rail.
#[derive(Debug, Clone, Serialize)]
pub struct TrackEigenModel {
    pub rail: RailSection,
    /// Support (sleeper) positions (m).
    pub supports_m: Vec<f64>,
    pub length_m: f64,
    pub ends: Ends,
    pub pad_n_m: f64,
    pub ballast_n_m: f64,
    /// Sleeper mass carried by one rail, M_t = M_s/2 (kg).
    pub sleeper_mass_kg: f64,
    pub reading: SupportReading,
}

impl TrackEigenModel {
    /// The core's track (pinned rail of `length_m` over all its sleepers) with `spans = None`, or a
    /// free-ended rail over `spans + 1` sleepers at the core's spacing.
    pub fn new(t: &TrackParams, spans: Option<usize>, reading: SupportReading) -> Result<Self> {
        t.validate()?;
        let rail = RailSection {
            ei: t.rail_youngs_modulus_pa * t.rail_second_moment_m4,
            kga: t.rail_shear_coefficient * t.rail_shear_modulus_pa * t.rail_area_m2,
            mass_kg_m: t.rail_mass_kg_m,
            rho_i: t.rail_density_kg_m3() * t.rail_second_moment_m4,
        };
        let (supports_m, length_m, ends) = match spans {
            None => (
                (0..t.sleepers).map(|i| t.sleeper_position_m(i)).collect(),
                t.length_m,
                Ends::Pinned,
            ),
            Some(0) => {
                return Err(InputError::NotPositive {
                    field: "spans".into(),
                    value: 0.0,
                }
                .into())
            }
            Some(n) => (
                (0..=n).map(|i| i as f64 * t.sleeper_spacing_m).collect(),
                n as f64 * t.sleeper_spacing_m,
                Ends::Free,
            ),
        };
        Ok(Self {
            rail,
            supports_m,
            length_m,
            ends,
            pad_n_m: t.pad_stiffness_n_m,
            ballast_n_m: t.ballast_stiffness_n_m,
            sleeper_mass_kg: 0.5 * t.sleeper_mass_kg,
            reading,
        })
    }

    /// The stiffness under the sleeper mass (N/m), per `reading`.
    fn under_sleeper_n_m(&self) -> f64 {
        match self.reading {
            SupportReading::Ballast => self.ballast_n_m,
            SupportReading::PrintedKs => {
                self.pad_n_m * self.ballast_n_m / (self.pad_n_m + self.ballast_n_m)
            } // eq. 3.130
        }
    }

    /// Eq. 3.129: K̄_e(ω) = K_p (1 − K_p / (K_p + K_s − M_t ω²)) (N/m).
    pub fn equivalent_support_n_m(&self, omega: f64) -> f64 {
        let kp = self.pad_n_m;
        kp * (1.0 - kp / (kp + self.under_sleeper_n_m() - self.sleeper_mass_kg * omega * omega))
    }

    /// Pole of eq. 3.129 (rad/s): the sleeper vibrating between the pad and its foundation with the rail held.
    pub fn support_pole_rad_s(&self) -> f64 {
        ((self.pad_n_m + self.under_sleeper_n_m()) / self.sleeper_mass_kg).sqrt()
    }

    /// Node positions: rail ends (if not at a support), supports, each gap cut into `sub` members.
    fn nodes(&self, sub: usize) -> (Vec<f64>, Vec<bool>) {
        let mut key: Vec<f64> = self.supports_m.clone();
        if self.ends == Ends::Pinned {
            key.insert(0, 0.0);
            key.push(self.length_m);
        }
        let mut x = vec![key[0]];
        for w in key.windows(2) {
            for s in 1..=sub {
                x.push(w[0] + (w[1] - w[0]) * s as f64 / sub as f64);
            }
        }
        let tol = 1e-9 * self.length_m;
        let support = x
            .iter()
            .map(|xi| self.supports_m.iter().any(|s| (s - xi).abs() < tol))
            .collect();
        (x, support)
    }

    /// Global DOF of (node, component 0 = Z / 1 = Ψ), `None` if constrained.
    fn dof_map(&self, nodes: usize) -> Vec<[Option<usize>; 2]> {
        let mut next = 0;
        (0..nodes)
            .map(|j| {
                let pinned = self.ends == Ends::Pinned && (j == 0 || j == nodes - 1);
                let z = if pinned { None } else { Some(next) };
                next += usize::from(!pinned);
                let p = Some(next);
                next += 1;
                [z, p]
            })
            .collect()
    }
}

/// Dynamic stiffness of a Timoshenko member of length `l` at ω (eq. 3.108, K = L P⁻¹), for the end
/// displacements [Z(0), Ψ(0), Z(l), Ψ(l)] and the work-conjugate end forces [−V(0), −M(0), V(l), M(l)]
/// with V = κGA(Z′ − Ψ), M = EI Ψ′. No axial force, no continuous foundation.
pub fn span_dynamic_stiffness(r: &RailSection, l: f64, omega: f64) -> [[f64; 4]; 4] {
    let w2 = omega * omega;
    let q1 = r.mass_kg_m * w2 / r.kga; // eq. 3.92 with k_s = 0
    let alpha = q1 + r.rho_i * w2 / r.ei; // eq. 3.96
    let beta = q1 * (r.rho_i * w2 - r.kga) / r.ei;
    let disc = Complex::new(alpha * alpha - 4.0 * beta, 0.0).sqrt();
    let mu = [(-alpha + disc) * 0.5, (-alpha - disc) * 0.5];
    let (l1, l3) = (mu[0].sqrt(), mu[1].sqrt());
    let lam = [l1, -l1, l3, -l3]; // eq. 3.99
    let s: Vec<Complex<f64>> = lam.iter().map(|&la| la + q1 / la).collect(); // eq. 3.101
    let e: Vec<Complex<f64>> = lam.iter().map(|&la| (la * l).exp()).collect();
    let mut p = Matrix4::<Complex<f64>>::zeros();
    let mut lm = Matrix4::<Complex<f64>>::zeros();
    for j in 0..4 {
        let v = -(q1 / lam[j]) * r.kga; // V = κGA (λ − s) C = −κGA q1/λ C
        let m = s[j] * lam[j] * r.ei;
        p.set_column(
            j,
            &Vector4::new(Complex::new(1.0, 0.0), s[j], e[j], s[j] * e[j]),
        );
        lm.set_column(j, &Vector4::new(-v, -m, v * e[j], m * e[j]));
    }
    let k = lm * p.try_inverse().unwrap_or_else(Matrix4::zeros);
    let mut out = [[0.0; 4]; 4];
    for a in 0..4 {
        for b in 0..4 {
            out[a][b] = 0.5 * (k[(a, b)].re + k[(b, a)].re);
        }
    }
    out
}

/// Lower bound (rad/s) on the first clamped–clamped frequency of a member of length `l`: Dunkerley's sum
/// over bending (Euler, clamped) and shear (string) flexibilities, capped by the thickness-shear cut-off
/// √(κGA/ρI) (eq. 3.109), with a factor 2 of margin.
fn member_clamped_bound(r: &RailSection, l: f64) -> f64 {
    let wb = 22.373 / (l * l) * (r.ei / r.mass_kg_m).sqrt();
    let ws = PI / l * (r.kga / r.mass_kg_m).sqrt();
    let dunkerley = 1.0 / (1.1 / (wb * wb) + PI * PI / 6.0 / (ws * ws)).sqrt();
    (0.5 * dunkerley).min(range_limit_rad_s(r))
}

/// Both counters work below half the thickness-shear cut-off √(κGA/ρI) of eq. 3.109 (rad/s).
fn range_limit_rad_s(r: &RailSection) -> f64 {
    0.5 * (r.kga / r.rho_i).sqrt()
}

/// Wittrick–Williams count J(ω) = J₀(ω) + s{K_R(ω)}: natural frequencies of the track below ω. J₀ counts
/// the sleepers' own mode with the rail held (the pole of eq. 3.129); members are cut short enough that
/// their clamped–clamped frequencies lie above ω.
/// `None` above the range where the member count is guaranteed (half the cut-off of eq. 3.109).
pub fn dsm_count(t: &TrackEigenModel, omega: f64) -> Option<usize> {
    let max_gap = gaps(t).fold(0.0_f64, f64::max);
    let sub = (1..=4096).find(|&s| member_clamped_bound(&t.rail, max_gap / s as f64) > omega)?;
    let (x, support) = t.nodes(sub);
    let map = t.dof_map(x.len());
    let ndof = map.iter().flatten().flatten().count();
    let mut k = SymBand::zeros(ndof, 3);
    for j in 0..x.len() - 1 {
        let ke = span_dynamic_stiffness(&t.rail, x[j + 1] - x[j], omega);
        k.add_element([map[j][0], map[j][1], map[j + 1][0], map[j + 1][1]], &ke);
    }
    let ke = t.equivalent_support_n_m(omega);
    for (j, &s) in support.iter().enumerate() {
        if s {
            if let Some(d) = map[j][0] {
                k.add(d, d, ke);
            }
        }
    }
    let j0 = if omega > t.support_pole_rad_s() {
        t.supports_m.len()
    } else {
        0
    };
    Some(j0 + k.negative_eigenvalues())
}

fn gaps(t: &TrackEigenModel) -> impl Iterator<Item = f64> + '_ {
    let (x, _) = t.nodes(1);
    (0..x.len() - 1).map(move |j| x[j + 1] - x[j])
}

/// Sturm count of the finite-element track with `per_gap` elements between nodes: eigenvalues of
/// (K, M) below ω².
pub fn fe_count(t: &TrackEigenModel, omega: f64, per_gap: usize) -> Option<usize> {
    if omega > range_limit_rad_s(&t.rail) {
        return None;
    }
    let (k, m) = fe_matrices(t, per_gap);
    Some(k.plus_scaled(-omega * omega, &m).negative_eigenvalues())
}

/// Stiffness and mass of the finite-element track: rail nodes [w, ψ], then each support's sleeper mass
/// as an extra DOF right after its rail node (so the half band stays 3).
fn fe_matrices(t: &TrackEigenModel, per_gap: usize) -> (SymBand, SymBand) {
    let (x, support) = t.nodes(per_gap);
    let nodes = x.len();
    let mut idx = Vec::with_capacity(nodes);
    let mut next = 0;
    for (j, &s) in support.iter().enumerate() {
        let pinned = t.ends == Ends::Pinned && (j == 0 || j == nodes - 1);
        let w = if pinned { None } else { Some(next) };
        next += usize::from(!pinned);
        let p = next;
        next += 1;
        let sl = if s {
            next += 1;
            Some(next - 1)
        } else {
            None
        };
        idx.push((w, p, sl));
    }
    let (mut k, mut m) = (SymBand::zeros(next, 4), SymBand::zeros(next, 4));
    let r = &t.rail;
    for j in 0..nodes - 1 {
        let h = x[j + 1] - x[j];
        let dofs = [idx[j].0, Some(idx[j].1), idx[j + 1].0, Some(idx[j + 1].1)];
        let g = [-1.0 / h, -0.5, 1.0 / h, -0.5]; // one-point shear strain w′ − ψ
        let mut ke = [[0.0; 4]; 4];
        let mut me = [[0.0; 4]; 4];
        for a in 0..4 {
            for b in 0..4 {
                ke[a][b] = r.kga * h * g[a] * g[b];
            }
        }
        let eb = r.ei / h;
        ke[1][1] += eb;
        ke[3][3] += eb;
        ke[1][3] -= eb;
        ke[3][1] -= eb;
        for (a, b, c) in [(0, 2, r.mass_kg_m), (1, 3, r.rho_i)] {
            me[a][a] = c * h / 3.0;
            me[b][b] = c * h / 3.0;
            me[a][b] = c * h / 6.0;
            me[b][a] = c * h / 6.0;
        }
        k.add_element(dofs, &ke);
        m.add_element(dofs, &me);
    }
    let (kp, kb) = (t.pad_n_m, t.under_sleeper_n_m());
    for &(w, _, sl) in &idx {
        if let Some(s) = sl {
            k.add_element([w, Some(s)], &[[kp, -kp], [-kp, kp]]);
            k.add(s, s, kb);
            m.add(s, s, t.sleeper_mass_kg);
        }
    }
    (k, m)
}

/// The first `count` natural frequencies (Hz) by bisection on a frequency counter (`None` = beyond the
/// counter's range).
fn bisect_frequencies(count: usize, counter: impl Fn(f64) -> Option<usize>) -> Result<Vec<f64>> {
    let beyond = || {
        InputError::Invalid {
        field: "count".into(),
        reason: format!("fewer than {count} natural frequencies lie below half the rail's shear cut-off (eq. 3.109)"),
    }
    };
    let mut hi = 2.0 * PI * 10.0;
    while counter(hi).ok_or_else(beyond)? < count {
        hi *= 1.5;
    }
    (1..=count)
        .map(|i| {
            let (mut lo, mut up) = (0.0, hi);
            while up - lo > 1e-11 * up {
                let mid = 0.5 * (lo + up);
                if counter(mid).ok_or_else(beyond)? >= i {
                    up = mid
                } else {
                    lo = mid
                }
            }
            Ok(0.5 * (lo + up) / (2.0 * PI))
        })
        .collect()
}

/// The first `count` natural frequencies (Hz) by the dynamic stiffness method.
pub fn dsm_frequencies(t: &TrackEigenModel, count: usize) -> Result<Vec<f64>> {
    positive("count", count as f64)?;
    bisect_frequencies(count, |w| dsm_count(t, w))
}

/// The first `count` natural frequencies (Hz) by finite elements with `per_gap` and 2·`per_gap` elements
/// between nodes, Richardson-extrapolated for the O(h²) error.
pub fn fe_frequencies(t: &TrackEigenModel, count: usize, per_gap: usize) -> Result<Vec<f64>> {
    positive("count", count as f64)?;
    positive("per_gap", per_gap as f64)?;
    let coarse = bisect_frequencies(count, |w| fe_count(t, w, per_gap))?;
    let fine = bisect_frequencies(count, |w| fe_count(t, w, 2 * per_gap))?;
    Ok(coarse
        .iter()
        .zip(&fine)
        .map(|(c, f)| (4.0 * f - c) / 3.0)
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rail() -> RailSection {
        let t = TrackParams::thesis_4_3();
        TrackEigenModel::new(&t, None, SupportReading::Ballast)
            .unwrap()
            .rail
    }

    /// At low frequency the dynamic stiffness tends to the static Timoshenko element stiffness.
    #[test]
    fn span_stiffness_tends_to_the_static_timoshenko_element() {
        let r = rail();
        let l = 0.6;
        // ω = 1 rad/s: the inertia correction is ~1e-6 of the entries; much lower ω loses digits to the
        // cancellation of the nearly equal exponentials.
        let k = span_dynamic_stiffness(&r, l, 1.0);
        let phi = 12.0 * r.ei / (r.kga * l * l);
        let c = r.ei / (l * l * l * (1.0 + phi));
        // Standard Timoshenko element with ψ ≈ w′ (Przemieniecki).
        let want = [
            [12.0 * c, 6.0 * l * c, -12.0 * c, 6.0 * l * c],
            [
                6.0 * l * c,
                (4.0 + phi) * l * l * c,
                -6.0 * l * c,
                (2.0 - phi) * l * l * c,
            ],
            [-12.0 * c, -6.0 * l * c, 12.0 * c, -6.0 * l * c],
            [
                6.0 * l * c,
                (2.0 - phi) * l * l * c,
                -6.0 * l * c,
                (4.0 + phi) * l * l * c,
            ],
        ];
        for a in 0..4 {
            for b in 0..4 {
                let scale = want[0][0] * l * l;
                assert!(
                    (k[a][b] - want[a][b]).abs() < 1e-5 * scale,
                    "K{a}{b}: {} vs {}",
                    k[a][b],
                    want[a][b]
                );
            }
        }
    }

    /// Pinned rail without supports: the DSM count reproduces the simply supported Timoshenko frequencies
    /// (the sine modes solve the span equations exactly).
    #[test]
    fn unsupported_pinned_rail_has_the_closed_form_frequencies() {
        let r = rail();
        let t = TrackEigenModel {
            rail: r,
            supports_m: vec![],
            length_m: 3.0,
            ends: Ends::Pinned,
            pad_n_m: 1.0,
            ballast_n_m: 1.0,
            sleeper_mass_kg: 1.0,
            reading: SupportReading::Ballast,
        };
        let got = dsm_frequencies(&t, 4).unwrap();
        for (k, f) in got.iter().enumerate() {
            let a = (k + 1) as f64 * PI / t.length_m;
            // det of [[κGA a² − mω², κGA a], [κGA a, EI a² + κGA − ρI ω²]] = 0, lower root.
            let (m, j) = (r.mass_kg_m, r.rho_i);
            let (p, q) = (r.kga * a * a, r.ei * a * a + r.kga);
            let (aa, bb, cc) = (m * j, -(p * j + q * m), p * q - r.kga * r.kga * a * a);
            let w2 = (-bb - (bb * bb - 4.0 * aa * cc).sqrt()) / (2.0 * aa);
            let want = w2.sqrt() / (2.0 * PI);
            assert!(
                (f / want - 1.0).abs() < 1e-8,
                "mode {}: {f} vs {want}",
                k + 1
            );
        }
    }

    /// The two independent methods agree on a small supported track.
    #[test]
    fn dynamic_stiffness_and_finite_elements_agree() {
        let t = TrackEigenModel::new(
            &TrackParams::thesis_4_3(),
            Some(12),
            SupportReading::Ballast,
        )
        .unwrap();
        let dsm = dsm_frequencies(&t, 10).unwrap();
        let fe = fe_frequencies(&t, 10, 8).unwrap();
        for (a, b) in dsm.iter().zip(&fe) {
            assert!((a / b - 1.0).abs() < 2e-4, "{a} vs {b}");
        }
        assert!(dsm.windows(2).all(|w| w[1] >= w[0]));
    }

    /// Acceptance: the full pinned 60 m track on 100 sleepers, first 10 frequencies, within 0.5 %.
    #[test]
    fn full_track_methods_agree_within_half_a_percent() {
        for reading in [SupportReading::Ballast, SupportReading::PrintedKs] {
            let t = TrackEigenModel::new(&TrackParams::thesis_4_3(), None, reading).unwrap();
            let dsm = dsm_frequencies(&t, 10).unwrap();
            let fe = fe_frequencies(&t, 10, 4).unwrap();
            for (a, b) in dsm.iter().zip(&fe) {
                assert!((a / b - 1.0).abs() < 5e-3, "{reading:?}: {a} vs {b}");
            }
        }
    }

    #[test]
    fn too_many_frequencies_is_a_clear_error() {
        let t = TrackEigenModel::new(&TrackParams::thesis_4_3(), Some(1), SupportReading::Ballast)
            .unwrap();
        let e = dsm_frequencies(&t, 50).unwrap_err().to_string();
        assert!(e.contains("cut-off"), "{e}");
    }
}
