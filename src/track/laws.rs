//! Railpad and ballast laws (thesis eq. 3.40–3.45) as spring–damper forces.
//!
//! Each law is its own type so the sleeper loop of the right-hand side is compiled once per law
//! combination, with no branch on the law inside it; the forces are branch-free (selects, the
//! vectorisable [`crate::numerics::fast_exp::exp`]), so that loop runs on SIMD lanes.
use crate::numerics::fast_exp::{exp, exp_lanes, exp_small_lanes, SMALL_ARG};
use crate::track::TrackParams;
use serde::{Deserialize, Serialize};

/// Which railpad / ballast law to use (eq. 3.40–3.45 or the linear values of Table 4.1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Law {
    Linear,
    Nonlinear,
}

/// How the nonlinear stiffness K(z) of eq. 3.40 / 3.43 becomes a force.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ForceLaw {
    /// F = ∫₀ᶻ K(s) ds: K is the tangent (dynamic) stiffness at preload, as measured in ref. \[105\]. Default.
    Tangent,
    /// F = K(z)·z, as eq. 3.59 reads literally.
    Secant,
}

/// A spring–damper law: compression `z_m` positive, compression rate `zdot_m_s`.
pub trait SupportLaw: Copy {
    /// The stiffness K(z) the law prints (N/m).
    fn stiffness(&self, z_m: f64) -> f64;
    /// Elastic force (N).
    fn elastic_force(&self, z_m: f64) -> f64;
    /// Damping coefficient (N s/m).
    fn damping(&self, z_m: f64) -> f64;
    /// Elastic plus viscous force (N), evaluating the stiffness once.
    fn force(&self, z_m: f64, zdot_m_s: f64) -> f64;
    /// [`SupportLaw::force`] and [`SupportLaw::stiffness`] together (N, N/m).
    #[inline(always)]
    fn force_and_stiffness(&self, z_m: f64, zdot_m_s: f64) -> (f64, f64) {
        (self.force(z_m, zdot_m_s), self.stiffness(z_m))
    }
    /// [`SupportLaw::force`] on N lanes (the sleeper loop's form: a SIMD register's worth or two),
    /// each lane bitwise the scalar result.
    #[inline(always)]
    fn force_lanes<const N: usize>(&self, z_m: [f64; N], zdot_m_s: [f64; N]) -> [f64; N] {
        let mut f = [0.0; N];
        for j in 0..N {
            f[j] = self.force(z_m[j], zdot_m_s[j]);
        }
        f
    }
    /// Whether the law carries a value per support from an RK4 step's first stage to its later ones
    /// ([`SupportLaw::force_lanes_keep`], [`SupportLaw::force_lanes_kept`]).
    const KEEPS: bool = false;
    /// [`SupportLaw::force_lanes`] at a step's first stage, with the values its later stages reuse.
    #[inline(always)]
    fn force_lanes_keep<const N: usize>(
        &self,
        z_m: [f64; N],
        zdot_m_s: [f64; N],
    ) -> ([f64; N], [f64; N]) {
        (self.force_lanes(z_m, zdot_m_s), [0.0; N])
    }
    /// [`SupportLaw::force_lanes`] at a later stage, whose compressions `z_m` are the first stage's
    /// plus `dz_m`, from the values `kept` there (to rounding the same forces).
    #[inline(always)]
    fn force_lanes_kept<const N: usize>(
        &self,
        z_m: [f64; N],
        zdot_m_s: [f64; N],
        _dz_m: [f64; N],
        _kept: [f64; N],
    ) -> [f64; N] {
        self.force_lanes(z_m, zdot_m_s)
    }
    /// [`SupportLaw::force_and_stiffness`] on N lanes (the sleeper loop's form: a SIMD register's
    /// worth or two), each lane bitwise the scalar result; the pad law's own form runs its N
    /// exponentials side by side.
    #[inline(always)]
    fn force_and_stiffness_lanes<const N: usize>(
        &self,
        z_m: [f64; N],
        zdot_m_s: [f64; N],
    ) -> ([f64; N], [f64; N]) {
        let (mut f, mut k) = ([0.0; N], [0.0; N]);
        for j in 0..N {
            (f[j], k[j]) = self.force_and_stiffness(z_m[j], zdot_m_s[j]);
        }
        (f, k)
    }
}

/// Constant stiffness and damping (Table 4.1 values).
#[derive(Debug, Clone, Copy)]
pub struct LinearLaw {
    pub k_n_m: f64,
    pub c_n_s_m: f64,
}

/// Eq. 3.40–3.41: K = k₀ e^{bz}, C = η √(m K).
#[derive(Debug, Clone, Copy)]
pub struct PadLaw {
    pub k0_n_m: f64,
    pub b_1_m: f64,
    pub eta: f64,
    /// Effective mass of eq. 3.42 (kg).
    pub mass_kg: f64,
    /// η √(m k₀), the damping at zero compression (precomputed).
    c0_n_s_m: f64,
    /// k₀/b (precomputed: no division per pad).
    k0_over_b_n: f64,
    pub law: ForceLaw,
}

/// Eq. 3.43–3.44: K = k₀ + k₂ z², C = η √(m K).
#[derive(Debug, Clone, Copy)]
pub struct BallastLaw {
    pub k0_n_m: f64,
    pub k2_n_m3: f64,
    pub eta: f64,
    /// Effective mass of eq. 3.45 (kg).
    pub mass_kg: f64,
    /// Cubic coefficient of the elastic force: k₂/3 (tangent) or k₂ (secant), so the force has no
    /// branch on the law.
    k2_force_n_m3: f64,
    /// C² = η² m K = c2_0 + c2_2 z² (precomputed: one FMA and the square root per support).
    c2_0: f64,
    c2_2: f64,
    pub law: ForceLaw,
}

/// The law of one support layer, as the track configuration selects it.
#[derive(Debug, Clone, Copy)]
pub enum Support {
    Linear(LinearLaw),
    Pad(PadLaw),
    Ballast(BallastLaw),
}

impl Support {
    /// Railpad law of the track.
    pub fn pad(t: &TrackParams, law: Law, force: ForceLaw) -> Self {
        match law {
            Law::Linear => Support::Linear(LinearLaw {
                k_n_m: t.pad_stiffness_n_m,
                c_n_s_m: t.pad_damping_n_s_m,
            }),
            Law::Nonlinear => {
                let (ms, mr) = (t.sleeper_mass_kg, t.bay_rail_mass_kg());
                let mass_kg = ms * mr / (ms + mr); // eq. 3.42
                Support::Pad(PadLaw {
                    k0_n_m: t.pad_k0_n_m,
                    b_1_m: t.pad_exponent_1_m,
                    eta: t.pad_loss_factor,
                    mass_kg,
                    c0_n_s_m: t.pad_loss_factor * (mass_kg * t.pad_k0_n_m).sqrt(),
                    k0_over_b_n: if t.pad_exponent_1_m == 0.0 {
                        0.0
                    } else {
                        t.pad_k0_n_m / t.pad_exponent_1_m
                    },
                    law: force,
                })
            }
        }
    }

    /// Ballast law of the track (one spring–damper under each rail seat).
    pub fn ballast(t: &TrackParams, law: Law, force: ForceLaw) -> Self {
        let mass_kg = t.sleeper_mass_kg + t.bay_rail_mass_kg(); // eq. 3.45
        let eta2_m = t.ballast_loss_factor * t.ballast_loss_factor * mass_kg;
        match law {
            Law::Linear => Support::Linear(LinearLaw {
                k_n_m: t.ballast_stiffness_n_m,
                c_n_s_m: t.ballast_damping_n_s_m,
            }),
            Law::Nonlinear => Support::Ballast(BallastLaw {
                k0_n_m: t.ballast_k0_n_m,
                k2_n_m3: t.ballast_k2_n_m3,
                eta: t.ballast_loss_factor,
                mass_kg,
                k2_force_n_m3: match force {
                    ForceLaw::Tangent => t.ballast_k2_n_m3 / 3.0,
                    ForceLaw::Secant => t.ballast_k2_n_m3,
                },
                c2_0: eta2_m * t.ballast_k0_n_m,
                c2_2: eta2_m * t.ballast_k2_n_m3,
                law: force,
            }),
        }
    }
}

impl SupportLaw for LinearLaw {
    #[inline(always)]
    fn stiffness(&self, _z_m: f64) -> f64 {
        self.k_n_m
    }
    #[inline(always)]
    fn elastic_force(&self, z_m: f64) -> f64 {
        self.k_n_m * z_m
    }
    #[inline(always)]
    fn damping(&self, _z_m: f64) -> f64 {
        self.c_n_s_m
    }
    #[inline(always)]
    fn force(&self, z_m: f64, zdot_m_s: f64) -> f64 {
        self.k_n_m * z_m + self.c_n_s_m * zdot_m_s
    }
}

impl SupportLaw for PadLaw {
    fn stiffness(&self, z_m: f64) -> f64 {
        self.k0_n_m * (self.b_1_m * z_m).exp()
    }
    fn elastic_force(&self, z_m: f64) -> f64 {
        match self.law {
            ForceLaw::Secant => self.stiffness(z_m) * z_m,
            ForceLaw::Tangent if self.b_1_m == 0.0 => self.k0_n_m * z_m,
            ForceLaw::Tangent => self.k0_n_m * (self.b_1_m * z_m).exp_m1() / self.b_1_m,
        }
    }
    fn damping(&self, z_m: f64) -> f64 {
        self.eta * (self.mass_kg * self.stiffness(z_m)).sqrt()
    }
    #[inline(always)]
    fn force(&self, z_m: f64, zdot_m_s: f64) -> f64 {
        self.force_and_stiffness(z_m, zdot_m_s).0
    }
    /// One exponential: e = e^{bz/2}, K = k₀ e², C = η √(m k₀) e.
    #[inline(always)]
    fn force_and_stiffness(&self, z_m: f64, zdot_m_s: f64) -> (f64, f64) {
        self.with_law::<true>(z_m, zdot_m_s, exp(0.5 * (self.b_1_m * z_m)))
    }
    /// The N exponentials side by side ([`exp_lanes`]), then the forces.
    #[inline(always)]
    fn force_lanes<const N: usize>(&self, z_m: [f64; N], zdot_m_s: [f64; N]) -> [f64; N] {
        self.forces_from(z_m, zdot_m_s, self.half_exponentials(z_m))
    }
    /// Keeps e^{bz/2}.
    const KEEPS: bool = true;
    #[inline(always)]
    fn force_lanes_keep<const N: usize>(
        &self,
        z_m: [f64; N],
        zdot_m_s: [f64; N],
    ) -> ([f64; N], [f64; N]) {
        let e = self.half_exponentials(z_m);
        (self.forces_from(z_m, zdot_m_s, e), e)
    }
    /// e^{bz/2} = e^{bz₁/2} · e^{b dz/2}, the second factor by its short series
    /// ([`exp_small_lanes`]) where every lane's |b dz/2| ≤ 1/64 (the pads move by at most 4 µm
    /// since the first stage: 0.09 m/s over the thesis step; about 1 % of the chunks of the thesis
    /// cases move more), else [`exp_lanes`] directly.
    #[inline(always)]
    fn force_lanes_kept<const N: usize>(
        &self,
        z_m: [f64; N],
        zdot_m_s: [f64; N],
        dz_m: [f64; N],
        kept: [f64; N],
    ) -> [f64; N] {
        let mut u = [0.0; N];
        let mut small = true;
        for j in 0..N {
            u[j] = 0.5 * (self.b_1_m * dz_m[j]);
            small &= u[j].abs() <= SMALL_ARG; // NaN: not small
        }
        if !small {
            return self.force_lanes(z_m, zdot_m_s);
        }
        let step = exp_small_lanes(u);
        let e: [f64; N] = std::array::from_fn(|j| kept[j] * step[j]);
        self.forces_from(z_m, zdot_m_s, e)
    }
    /// As [`PadLaw::force_lanes`], with the stiffness (a separate method: returned and dropped, the
    /// stiffness lanes still cost 13 % of the sleeper loop).
    #[inline(always)]
    fn force_and_stiffness_lanes<const N: usize>(
        &self,
        z_m: [f64; N],
        zdot_m_s: [f64; N],
    ) -> ([f64; N], [f64; N]) {
        let e = self.half_exponentials(z_m);
        let loaded = self.loaded(z_m);
        let (mut f, mut k) = ([0.0; N], [0.0; N]);
        if loaded {
            for j in 0..N {
                (f[j], k[j]) = self.with_law::<false>(z_m[j], zdot_m_s[j], e[j]);
            }
        } else {
            for j in 0..N {
                (f[j], k[j]) = self.with_law::<true>(z_m[j], zdot_m_s[j], e[j]);
            }
        }
        (f, k)
    }
}

impl PadLaw {
    /// e^{bz/2} on N lanes.
    #[inline(always)]
    fn half_exponentials<const N: usize>(&self, z_m: [f64; N]) -> [f64; N] {
        exp_lanes(z_m.map(|z| 0.5 * (self.b_1_m * z)))
    }
    /// Whether every lane is loaded (|bz| > 1e-3, z > 0.13 µm): loaded pads never need the tangent
    /// law's series, so their lanes run without its division and half the multiplications (the
    /// results are the same).
    #[inline(always)]
    fn loaded<const N: usize>(&self, z_m: [f64; N]) -> bool {
        let mut loaded = true;
        for z in z_m {
            loaded &= (self.b_1_m * z).abs() > 1e-3; // NaN: not loaded; no early exit (SIMD lanes)
        }
        loaded
    }
    /// The forces from e = e^{bz/2} on N lanes.
    #[inline(always)]
    fn forces_from<const N: usize>(
        &self,
        z_m: [f64; N],
        zdot_m_s: [f64; N],
        e: [f64; N],
    ) -> [f64; N] {
        let mut f = [0.0; N];
        // The law and the load decided once for all N lanes: each loop holds only its arithmetic.
        match (self.law, self.loaded(z_m)) {
            (ForceLaw::Tangent, true) => {
                for j in 0..N {
                    f[j] = self
                        .with_exponential::<false, true>(z_m[j], zdot_m_s[j], e[j])
                        .0;
                }
            }
            (ForceLaw::Tangent, false) => {
                for j in 0..N {
                    f[j] = self
                        .with_exponential::<true, true>(z_m[j], zdot_m_s[j], e[j])
                        .0;
                }
            }
            (ForceLaw::Secant, _) => {
                for j in 0..N {
                    f[j] = self
                        .with_exponential::<false, false>(z_m[j], zdot_m_s[j], e[j])
                        .0;
                }
            }
        }
        f
    }
    /// [`PadLaw::with_exponential`] for the pad's force law.
    #[inline(always)]
    fn with_law<const NEAR_ZERO: bool>(&self, z_m: f64, zdot_m_s: f64, e: f64) -> (f64, f64) {
        match self.law {
            ForceLaw::Tangent => self.with_exponential::<NEAR_ZERO, true>(z_m, zdot_m_s, e),
            ForceLaw::Secant => self.with_exponential::<false, false>(z_m, zdot_m_s, e),
        }
    }
    /// Force and stiffness from e = e^{bz/2}, for the tangent law or (TANGENT false) the secant
    /// one; NEAR_ZERO false: |bz| > 1e-3 is known.
    #[inline(always)]
    fn with_exponential<const NEAR_ZERO: bool, const TANGENT: bool>(
        &self,
        z_m: f64,
        zdot_m_s: f64,
        e: f64,
    ) -> (f64, f64) {
        let bz = self.b_1_m * z_m;
        let e2 = e * e;
        let elastic = if !TANGENT {
            self.k0_n_m * e2 * z_m
        } else if !NEAR_ZERO || bz.abs() > 1e-3 {
            // (k₀/b)(e^{bz} − 1) in one rounding.
            self.k0_over_b_n.mul_add(e2, -self.k0_over_b_n)
        } else {
            // By its series where the difference cancels (|bz| ≤ 1e-3: truncation < 2e-18,
            // cancellation above < 1e-12 relative).
            self.k0_n_m
                * z_m
                * (1.0 + bz * (0.5 + bz * (1.0 / 6.0 + bz * (1.0 / 24.0 + bz / 120.0))))
        };
        (
            (self.c0_n_s_m * e).mul_add(zdot_m_s, elastic),
            self.k0_n_m * e2,
        )
    }
}

impl SupportLaw for BallastLaw {
    fn stiffness(&self, z_m: f64) -> f64 {
        self.k0_n_m + self.k2_n_m3 * z_m * z_m
    }
    fn elastic_force(&self, z_m: f64) -> f64 {
        match self.law {
            ForceLaw::Secant => self.stiffness(z_m) * z_m,
            ForceLaw::Tangent => (self.k0_n_m + self.k2_force_n_m3 * z_m * z_m) * z_m,
        }
    }
    fn damping(&self, z_m: f64) -> f64 {
        self.eta * (self.mass_kg * self.stiffness(z_m)).sqrt()
    }
    #[inline(always)]
    fn force(&self, z_m: f64, zdot_m_s: f64) -> f64 {
        let z2 = z_m * z_m;
        let damping = self.c2_2.mul_add(z2, self.c2_0).sqrt();
        let elastic = self.k2_force_n_m3.mul_add(z2, self.k0_n_m) * z_m;
        damping.mul_add(zdot_m_s, elastic)
    }
}

macro_rules! delegate {
    ($self:ident, $s:ident => $e:expr) => {
        match $self {
            Support::Linear($s) => $e,
            Support::Pad($s) => $e,
            Support::Ballast($s) => $e,
        }
    };
}

impl SupportLaw for Support {
    fn stiffness(&self, z_m: f64) -> f64 {
        delegate!(self, s => s.stiffness(z_m))
    }
    fn elastic_force(&self, z_m: f64) -> f64 {
        delegate!(self, s => s.elastic_force(z_m))
    }
    fn damping(&self, z_m: f64) -> f64 {
        delegate!(self, s => s.damping(z_m))
    }
    fn force(&self, z_m: f64, zdot_m_s: f64) -> f64 {
        delegate!(self, s => s.force(z_m, zdot_m_s))
    }
    fn force_and_stiffness(&self, z_m: f64, zdot_m_s: f64) -> (f64, f64) {
        delegate!(self, s => s.force_and_stiffness(z_m, zdot_m_s))
    }
    fn force_lanes<const N: usize>(&self, z_m: [f64; N], zdot_m_s: [f64; N]) -> [f64; N] {
        delegate!(self, s => s.force_lanes(z_m, zdot_m_s))
    }
    fn force_and_stiffness_lanes<const N: usize>(
        &self,
        z_m: [f64; N],
        zdot_m_s: [f64; N],
    ) -> ([f64; N], [f64; N]) {
        delegate!(self, s => s.force_and_stiffness_lanes(z_m, zdot_m_s))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tangent_law_derivative_is_printed_stiffness() {
        let t = TrackParams::thesis_4_1();
        for s in [
            Support::pad(&t, Law::Nonlinear, ForceLaw::Tangent),
            Support::ballast(&t, Law::Nonlinear, ForceLaw::Tangent),
        ] {
            for z in [-2e-4, 0.0, 1e-4, 5e-4, 1.5e-3] {
                let h = 1e-8;
                let d = (s.elastic_force(z + h) - s.elastic_force(z - h)) / (2.0 * h);
                assert!(
                    (d / s.stiffness(z) - 1.0).abs() < 1e-6,
                    "z={z}: dF/dz={d}, K={}",
                    s.stiffness(z)
                );
            }
        }
    }

    /// The fused, branch-free force against the separate elastic (libm exp / expm1) and viscous parts,
    /// on both sides of the series switch at |bz| = 1e-3 (z ≈ 1.3e-7 m for the thesis pad).
    #[test]
    fn fused_force_equals_elastic_plus_viscous() {
        let t = TrackParams::thesis_4_1();
        for law in [ForceLaw::Tangent, ForceLaw::Secant] {
            for s in [
                Support::pad(&t, Law::Nonlinear, law),
                Support::ballast(&t, Law::Nonlinear, law),
                Support::pad(&t, Law::Linear, law),
            ] {
                for z in [
                    -3e-4, -1.3e-7, -1e-9, 0.0, 2e-9, 1.33e-7, 1.34e-7, 1e-4, 8e-4,
                ] {
                    let want = s.elastic_force(z) + s.damping(z) * 0.37;
                    let got = s.force(z, 0.37);
                    assert!(
                        (got - want).abs() <= 1e-12 * want.abs().max(1e-3),
                        "z={z}: {got} vs {want}"
                    );
                }
            }
        }
    }

    #[test]
    fn secant_law_is_k_times_z() {
        let t = TrackParams::thesis_4_1();
        let s = Support::pad(&t, Law::Nonlinear, ForceLaw::Secant);
        let z = 3e-4;
        assert!((s.elastic_force(z) - s.stiffness(z) * z).abs() < 1e-9);
    }

    #[test]
    fn pad_damping_follows_eq_3_41() {
        let t = TrackParams::thesis_4_1();
        let s = Support::pad(&t, Law::Nonlinear, ForceLaw::Tangent);
        let m1 = 270.0 * 36.384 / (270.0 + 36.384);
        assert!((s.damping(0.0) - 0.25 * (m1 * 115.2e6_f64).sqrt()).abs() < 1e-6);
    }
    /// The lane forms equal the scalar forms bitwise, for both force laws and every support law,
    /// over compressions that are all loaded and over ones that mix loaded pads with pads near zero
    /// (where the tangent law takes its series), at several lane counts.
    #[test]
    fn lane_forms_match_scalar() {
        let t = TrackParams::thesis_4_1();
        let loaded: Vec<f64> = (0..40).map(|i| 2e-4 * (1.2 + (i as f64).sin())).collect();
        let mixed: Vec<f64> = (0..40)
            .map(|i| {
                if i % 3 == 0 {
                    1e-9 * i as f64 - 2e-8
                } else {
                    loaded[i]
                }
            })
            .collect();
        let rate: Vec<f64> = (0..40).map(|i| 0.01 * (i as f64 * 0.7).cos()).collect();
        for force in [ForceLaw::Tangent, ForceLaw::Secant] {
            for law in [
                Support::pad(&t, Law::Nonlinear, force),
                Support::ballast(&t, Law::Nonlinear, force),
                Support::pad(&t, Law::Linear, force),
            ] {
                for z in [&loaded, &mixed] {
                    for first in [0, 3, 17, 24] {
                        check_lanes::<1>(&law, z, &rate, first);
                        check_lanes::<4>(&law, z, &rate, first);
                        check_lanes::<16>(&law, z, &rate, first);
                    }
                }
            }
        }
    }

    /// The pad forces from the first stage's kept exponentials equal the direct ones to rounding, by
    /// the short series for small moves and by the fallback for large ones (and NaN stays NaN).
    #[test]
    fn kept_exponentials_give_the_direct_forces() {
        let t = TrackParams::thesis_4_1();
        for force in [ForceLaw::Tangent, ForceLaw::Secant] {
            let Support::Pad(pad) = Support::pad(&t, Law::Nonlinear, force) else {
                unreachable!()
            };
            // |b dz / 2| up to 0.0075 (series) and 0.75 (fallback), unloaded pads among them.
            for dz_scale in [2e-6, 2e-4] {
                let z1: [f64; 16] = std::array::from_fn(|i| 3e-4 * (i as f64 * 0.9).sin());
                let dz: [f64; 16] = std::array::from_fn(|i| dz_scale * (i as f64 * 1.7).cos());
                let z: [f64; 16] = std::array::from_fn(|i| z1[i] + dz[i]);
                let rate: [f64; 16] = std::array::from_fn(|i| 0.05 * (i as f64 * 0.3).cos());
                let (f1, kept) = pad.force_lanes_keep(z1, rate);
                assert_eq!(f1, pad.force_lanes(z1, rate));
                let (got, direct) = (
                    pad.force_lanes_kept(z, rate, dz, kept),
                    pad.force_lanes(z, rate),
                );
                for j in 0..16 {
                    // The tangent law's e^{bz} − 1 cancels near z = 0: an absolute floor there.
                    let tol = 1e-14 * direct[j].abs() + 1e-9;
                    assert!(
                        (got[j] - direct[j]).abs() <= tol,
                        "{force:?} z {} dz {}: {} vs {}",
                        z[j],
                        dz[j],
                        got[j],
                        direct[j]
                    );
                }
            }
            let nan = pad.force_lanes_kept([f64::NAN; 4], [0.0; 4], [f64::NAN; 4], [1.0; 4]);
            assert!(nan.iter().all(|f| f.is_nan()));
        }
    }

    fn check_lanes<const N: usize>(law: &Support, z: &[f64], rate: &[f64], first: usize) {
        use crate::numerics::simd::lanes_at;
        let (zl, zdl): ([f64; N], [f64; N]) = (lanes_at(z, first), lanes_at(rate, first));
        let ((f, k), f1) = (
            law.force_and_stiffness_lanes(zl, zdl),
            law.force_lanes(zl, zdl),
        );
        for j in 0..N {
            let (fs, ks) = law.force_and_stiffness(zl[j], zdl[j]);
            let bits = [f[j], k[j], f1[j]].map(f64::to_bits);
            assert_eq!(bits, [fs, ks, fs].map(f64::to_bits), "{law:?} z {}", zl[j]);
        }
    }
}
