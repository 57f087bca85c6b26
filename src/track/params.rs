//! The 3-D track of thesis sec. 3.3: two simply supported Timoshenko rails on discrete railpads, rigid
//! sleepers with bounce and roll, and a ballast spring–damper under each rail seat.
use crate::error::InputError;
use crate::input::table::{param, Param, Table};
use serde::{Deserialize, Serialize};

/// Track parameters, SI units.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrackParams {
    /// Rail mass per unit length m_r (kg/m).
    pub rail_mass_kg_m: f64,
    /// Rail Young's modulus E (Pa).
    pub rail_youngs_modulus_pa: f64,
    /// Rail second moment of area I (m⁴).
    pub rail_second_moment_m4: f64,
    /// Rail cross-section area A (m²).
    pub rail_area_m2: f64,
    /// Rail shear modulus G (Pa). Printed 8.1e9; steel is 8.1e10.
    pub rail_shear_modulus_pa: f64,
    /// Timoshenko shear coefficient κ (–).
    pub rail_shear_coefficient: f64,
    /// Pasternak shear-layer parameter k₁ under each rail (N).
    pub foundation_shear_n: f64,
    /// Sleeper mass M_s (kg).
    pub sleeper_mass_kg: f64,
    /// Sleeper roll inertia J_s (kg m²).
    pub sleeper_roll_inertia_kg_m2: f64,
    /// Linear railpad stiffness (N/m).
    pub pad_stiffness_n_m: f64,
    /// Linear railpad damping (N s/m).
    pub pad_damping_n_s_m: f64,
    /// Linear ballast stiffness per rail seat (N/m).
    pub ballast_stiffness_n_m: f64,
    /// Linear ballast damping per rail seat (N s/m).
    pub ballast_damping_n_s_m: f64,
    /// Unloaded pad stiffness k₀ of eq. 3.40 (N/m).
    pub pad_k0_n_m: f64,
    /// Exponent b of eq. 3.40 (1/m).
    pub pad_exponent_1_m: f64,
    /// Pad loss factor η₁ (eq. 3.41).
    pub pad_loss_factor: f64,
    /// Constant term of eq. 3.43 (N/m).
    pub ballast_k0_n_m: f64,
    /// Quadratic coefficient of eq. 3.43 (N/m³).
    pub ballast_k2_n_m3: f64,
    /// Ballast loss factor η₂ (eq. 3.44).
    pub ballast_loss_factor: f64,
    /// Rail length L between the simple supports (m).
    pub length_m: f64,
    /// Number of sleepers N.
    pub sleepers: usize,
    /// Sleeper spacing (m).
    pub sleeper_spacing_m: f64,
    /// Position of the first sleeper (m).
    pub first_sleeper_m: f64,
    /// Half distance between the left and right railpads L_s (m).
    pub half_pad_gauge_m: f64,
}

impl TrackParams {
    /// Table 4.1 (Sun & Dhanasekar validation track).
    pub fn thesis_4_1() -> Self {
        Self {
            rail_mass_kg_m: 60.64,
            rail_youngs_modulus_pa: 207e9,
            rail_second_moment_m4: 2.94e-5,
            rail_area_m2: 7.77e-3,
            rail_shear_modulus_pa: 8.1e9,
            rail_shear_coefficient: 0.34,
            foundation_shear_n: 666_870.0,
            sleeper_mass_kg: 270.0,
            sleeper_roll_inertia_kg_m2: 90.0,
            pad_stiffness_n_m: 140e6,
            pad_damping_n_s_m: 45e3,
            ballast_stiffness_n_m: 40e6,
            ballast_damping_n_s_m: 50e3,
            pad_k0_n_m: 115.2e6,
            pad_exponent_1_m: 7.49e3,
            pad_loss_factor: 0.25,
            ballast_k0_n_m: 22.75e6,
            ballast_k2_n_m3: 2.6e14,
            ballast_loss_factor: 1.0,
            length_m: 60.0,
            sleepers: 100,
            sleeper_spacing_m: 0.6,
            first_sleeper_m: 0.3,
            half_pad_gauge_m: 0.80,
        }
    }

    /// Table 4.3 (sec. 4.3 response track): Table 4.1 with a 250 kg sleeper. Table 4.3 gives no sleeper
    /// roll inertia, L_s or linear pad/ballast values; those of Table 4.1 are used.
    pub fn thesis_4_3() -> Self {
        Self {
            sleeper_mass_kg: 250.0,
            ..Self::thesis_4_1()
        }
    }

    /// Preset names accepted by [`TrackParams::preset`].
    pub const PRESETS: [&'static str; 2] = ["thesis-4.1", "thesis-4.3"];

    /// Looks up a preset by name.
    pub fn preset(name: &str) -> Result<Self, InputError> {
        match name {
            "thesis-4.1" => Ok(Self::thesis_4_1()),
            "thesis-4.3" => Ok(Self::thesis_4_3()),
            _ => Err(InputError::UnknownPreset {
                field: "track".into(),
                name: name.into(),
                known: Self::PRESETS.join(", "),
            }),
        }
    }

    /// Checks every parameter against [`TrackParams::TABLE`] and that the sleepers lie on the rail.
    pub fn validate(&self) -> Result<(), InputError> {
        self.check_table("track.")?;
        let last = self.sleeper_position_m(self.sleepers - 1);
        if last >= self.length_m {
            return Err(InputError::Invalid {
                field: "track.sleepers".into(),
                reason: format!(
                    "sleepers span {:.3}..{last:.3} m, which must lie strictly inside the rail (0, {}) m",
                    self.first_sleeper_m, self.length_m
                ),
            });
        }
        Ok(())
    }

    /// Position of sleeper `i` (0-based) along the rail (m).
    pub fn sleeper_position_m(&self, i: usize) -> f64 {
        self.first_sleeper_m + self.sleeper_spacing_m * i as f64
    }

    /// Rail density ρ = m_r / A (kg/m³).
    pub fn rail_density_kg_m3(&self) -> f64 {
        self.rail_mass_kg_m / self.rail_area_m2
    }

    /// Rail mass in one sleeper bay M_r (kg), used by eq. 3.42 and 3.45.
    pub fn bay_rail_mass_kg(&self) -> f64 {
        self.rail_mass_kg_m * self.sleeper_spacing_m
    }
}

impl Table for TrackParams {
    #[rustfmt::skip]
    const TABLE: &'static [Param<Self>] = &[
        param!(TrackParams, rail_mass_kg_m, "kg/m", 1.0, 500.0, "rail mass per unit length m_r"),
        param!(TrackParams, rail_youngs_modulus_pa, "Pa", 1e9, 1e12, "rail Young's modulus E"),
        param!(TrackParams, rail_second_moment_m4, "m4", 1e-7, 1e-2, "rail second moment of area I"),
        param!(TrackParams, rail_area_m2, "m2", 1e-4, 0.1, "rail cross-section area A"),
        param!(TrackParams, rail_shear_modulus_pa, "Pa", 1e8, 1e12, "rail shear modulus G (printed 8.1e9; steel 8.1e10)"),
        param!(TrackParams, rail_shear_coefficient, "-", 0.01, 1.0, "Timoshenko shear coefficient kappa"),
        param!(TrackParams, foundation_shear_n, "N", 0.0, 1e9, "Pasternak shear-layer parameter k_1 under each rail"),
        param!(TrackParams, sleeper_mass_kg, "kg", 1.0, 5000.0, "sleeper mass M_s"),
        param!(TrackParams, sleeper_roll_inertia_kg_m2, "kg.m2", 0.1, 1e4, "sleeper roll inertia J_s"),
        param!(TrackParams, pad_stiffness_n_m, "N/m", 1e5, 1e11, "linear railpad stiffness"),
        param!(TrackParams, pad_damping_n_s_m, "N.s/m", 0.0, 1e8, "linear railpad damping"),
        param!(TrackParams, ballast_stiffness_n_m, "N/m", 1e5, 1e11, "linear ballast stiffness per rail seat"),
        param!(TrackParams, ballast_damping_n_s_m, "N.s/m", 0.0, 1e8, "linear ballast damping per rail seat"),
        param!(TrackParams, pad_k0_n_m, "N/m", 1e5, 1e11, "unloaded railpad stiffness k_0 (eq. 3.40)"),
        param!(TrackParams, pad_exponent_1_m, "1/m", 0.0, 1e6, "railpad stiffening exponent b (eq. 3.40)"),
        param!(TrackParams, pad_loss_factor, "-", 0.0, 10.0, "railpad loss factor eta_1 (eq. 3.41)"),
        param!(TrackParams, ballast_k0_n_m, "N/m", 1e5, 1e11, "ballast stiffness constant term (eq. 3.43)"),
        param!(TrackParams, ballast_k2_n_m3, "N/m3", 0.0, 1e20, "ballast stiffness quadratic coefficient (eq. 3.43)"),
        param!(TrackParams, ballast_loss_factor, "-", 0.0, 10.0, "ballast loss factor eta_2 (eq. 3.44)"),
        param!(TrackParams, length_m, "m", 1.0, 1000.0, "rail length L between the simple supports"),
        Param {
            name: "sleepers",
            unit: "1",
            min: 1.0,
            max: 2000.0,
            doc: "number of sleepers N",
            get: |p| p.sleepers as f64,
            set: |p, v| p.sleepers = v as usize,
        },
        param!(TrackParams, sleeper_spacing_m, "m", 0.1, 5.0, "sleeper spacing"),
        param!(TrackParams, first_sleeper_m, "m", 1e-3, 100.0, "position of the first sleeper"),
        param!(TrackParams, half_pad_gauge_m, "m", 0.1, 2.0, "half distance between the left and right railpads L_s"),
    ];
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_sleepers_fit_the_rail() {
        let t = TrackParams::thesis_4_1();
        t.validate().unwrap();
        assert!((t.sleeper_position_m(99) - 59.7).abs() < 1e-12);
        assert!(
            (t.sleeper_position_m(49) - 29.7).abs() < 1e-12
                && (t.sleeper_position_m(50) - 30.3).abs() < 1e-12
        );
    }
}
