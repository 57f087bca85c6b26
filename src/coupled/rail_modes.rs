//! Per-mode constants of the two Timoshenko rails (thesis sec. 3.5, corrected; see
//! [`crate::coupled::model`]): deflection and rotation stiffnesses per unit modal mass, the condensed
//! deflection stiffness, the modal load scale and the residual compliance of the truncated modes.
use crate::numerics::aligned::Buffer;
use crate::track::TrackParams;
use std::f64::consts::PI;

/// Per-mode constants of the rail (divided by ρA or ρI).
#[derive(Debug, Clone)]
pub(super) struct RailModes {
    pub(super) alpha: Buffer,
    pub(super) a_qq: Buffer,
    pub(super) a_qp: Buffer,
    pub(super) b_pp: Buffer,
    pub(super) b_pq: Buffer,
    /// Deflection stiffness with the rotation condensed statically.
    pub(super) a_eff: Buffer,
    /// 2 / (ρ A L).
    pub(super) load_scale: f64,
    /// Residual compliance of the modes above K under a wheel (m/N); 0 without the static correction.
    pub(super) residual_m_n: f64,
}

impl RailModes {
    pub(super) fn new(t: &TrackParams, modes: usize, residual: bool) -> Self {
        let ka = t.rail_shear_coefficient * t.rail_shear_modulus_pa * t.rail_area_m2;
        let ei = t.rail_youngs_modulus_pa * t.rail_second_moment_m4;
        let rho_i = t.rail_density_kg_m3() * t.rail_second_moment_m4;
        let m = t.rail_mass_kg_m;
        let load_scale = 2.0 / (m * t.length_m);
        // Deflection stiffness with the rotation condensed, per unit modal mass.
        let a_eff_of = |a: f64| {
            (ka + t.foundation_shear_n) * a * a / m
                - (ka * a / m) * (ka * a / rho_i) / ((ka + ei * a * a) / rho_i)
        };
        let residual_m_n = if residual {
            crate::coupled::residual::residual_compliance_m_n(
                modes,
                t.length_m,
                load_scale,
                a_eff_of,
                ka + t.foundation_shear_n,
                m,
            )
        } else {
            0.0
        };
        let alpha: Buffer = (1..=modes).map(|k| k as f64 * PI / t.length_m).collect();
        let a_qq: Buffer = alpha
            .iter()
            .map(|a| (ka + t.foundation_shear_n) * a * a / m)
            .collect();
        let a_qp: Buffer = alpha.iter().map(|a| ka * a / m).collect();
        let b_pp: Buffer = alpha.iter().map(|a| (ka + ei * a * a) / rho_i).collect();
        let b_pq: Buffer = alpha.iter().map(|a| ka * a / rho_i).collect();
        let a_eff = (0..modes)
            .map(|k| a_qq[k] - a_qp[k] * b_pq[k] / b_pp[k])
            .collect();
        Self {
            alpha,
            a_qq,
            a_qp,
            b_pp,
            b_pq,
            a_eff,
            load_scale,
            residual_m_n,
        }
    }
}
