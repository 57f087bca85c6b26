//! The 17-DOF freight car of thesis sec. 3.2: a car body (bounce, pitch, roll), two bogies (bounce, pitch,
//! roll) and four wheelsets (bounce, roll), joined by linear spring–damper suspensions.
//!
//! The matrices are assembled spring by spring (`K = Σ k aᵀa`, `C = Σ c aᵀa` with `a` the spring's
//! compression per unit generalised displacement), so they are symmetric and positive semi-definite by
//! construction. This corrects three errors of the printed equations (see `validation/INTERPRETATIONS.md`):
//! eq. 3.20/3.24 carry the wrong sign on the bogie-pitch coupling of the leading wheelset, eq. 3.7–3.10 drop
//! the car-pitch coupling of bogie bounce that eq. 3.3–3.4 keep, and the printed `K_v`, `C_v` (eq. 3.69) are
//! the negatives of the stiffness and damping matrices.
//!
//! Sign convention: vertical displacements positive **downwards** (so a positive wheel–rail overlap
//! compresses the Hertz spring), pitch positive when the front goes down, roll positive when the right side
//! goes down.
use crate::error::InputError;
use crate::input::table::{param, Param, Table};
use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

/// Number of vehicle degrees of freedom.
pub const NDOF: usize = 17;
/// Number of wheels (4 wheelsets × 2 sides).
pub const NWHEELS: usize = 8;

/// Generalised coordinates in the thesis' order (eq. 3.70).
pub mod dof {
    pub const ZC: usize = 0;
    pub const THETA_C: usize = 1;
    pub const PHI_C: usize = 2;
    /// Bogie bounce, bogie `b` = 0 (front) or 1 (rear).
    pub const fn zb(b: usize) -> usize {
        3 + b
    }
    pub const fn theta_b(b: usize) -> usize {
        5 + b
    }
    pub const fn phi_b(b: usize) -> usize {
        7 + b
    }
    /// Wheelset bounce, wheelset `w` = 0..4 (0 leads the front bogie).
    pub const fn zw(w: usize) -> usize {
        9 + w
    }
    pub const fn phi_w(w: usize) -> usize {
        13 + w
    }
    /// Names of the 17 coordinates, for tables and CSV headers.
    pub const NAMES: [&str; 17] = [
        "car_bounce",
        "car_pitch",
        "car_roll",
        "bogie1_bounce",
        "bogie2_bounce",
        "bogie1_pitch",
        "bogie2_pitch",
        "bogie1_roll",
        "bogie2_roll",
        "wheelset1_bounce",
        "wheelset2_bounce",
        "wheelset3_bounce",
        "wheelset4_bounce",
        "wheelset1_roll",
        "wheelset2_roll",
        "wheelset3_roll",
        "wheelset4_roll",
    ];
}

/// Wheel names, index = 2·wheelset + side (side 0 = left, 1 = right).
pub const WHEEL_NAMES: [&str; NWHEELS] = ["1L", "1R", "2L", "2R", "3L", "3R", "4L", "4R"];

/// Parses a wheel name (`1L` … `4R`, case-insensitive) into its index.
pub fn wheel_index(name: &str) -> Result<usize, InputError> {
    WHEEL_NAMES
        .iter()
        .position(|w| w.eq_ignore_ascii_case(name.trim()))
        .ok_or_else(|| InputError::UnknownWheel(name.to_string()))
}

/// Lateral sign of a wheel: −1 left, +1 right (eq. 3.62, 3.68).
pub fn side_sign(wheel: usize) -> f64 {
    if wheel.is_multiple_of(2) {
        -1.0
    } else {
        1.0
    }
}

/// Vehicle parameters, SI units.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VehicleParams {
    /// Car body mass M_c (kg).
    pub car_mass_kg: f64,
    /// Bogie frame mass M_b (kg).
    pub bogie_mass_kg: f64,
    /// Wheelset mass M_w (kg).
    pub wheelset_mass_kg: f64,
    /// Car body roll inertia J_cx (kg m²).
    pub car_roll_inertia_kg_m2: f64,
    /// Car body pitch inertia J_cy (kg m²).
    pub car_pitch_inertia_kg_m2: f64,
    /// Bogie roll inertia J_bx (kg m²).
    pub bogie_roll_inertia_kg_m2: f64,
    /// Bogie pitch inertia J_by (kg m²).
    pub bogie_pitch_inertia_kg_m2: f64,
    /// Wheelset roll inertia J_wx (kg m²).
    pub wheelset_roll_inertia_kg_m2: f64,
    /// Primary suspension stiffness K_p per spring (one per wheelset side) (N/m).
    pub primary_stiffness_n_m: f64,
    /// Primary suspension damping C_p per damper (N s/m).
    pub primary_damping_n_s_m: f64,
    /// Secondary suspension stiffness K_s per spring (one per bogie side) (N/m).
    pub secondary_stiffness_n_m: f64,
    /// Secondary suspension damping C_s per damper (N s/m).
    pub secondary_damping_n_s_m: f64,
    /// Half distance between bogie centres l_c (m).
    pub half_bogie_spacing_m: f64,
    /// Half wheelbase of a bogie l_b (m).
    pub half_wheelbase_m: f64,
    /// Half lateral spacing of the secondary springs l_s (m).
    pub half_secondary_gauge_m: f64,
    /// Half lateral spacing of the primary springs l_p (m); also the wheel–rail contact arm (eq. 3.62).
    pub half_primary_gauge_m: f64,
    /// Nominal wheel radius R (m).
    pub wheel_radius_m: f64,
}

impl VehicleParams {
    /// The loaded freight car of Tables 3.1 / 4.2 / 7.1 (103 kN static wheel load).
    pub fn freight() -> Self {
        Self {
            car_mass_kg: 76_150.0,
            bogie_mass_kg: 1_700.0,
            wheelset_mass_kg: 1_120.0,
            car_roll_inertia_kg_m2: 95_576.0,
            car_pitch_inertia_kg_m2: 726_462.0,
            bogie_roll_inertia_kg_m2: 1_600.0,
            bogie_pitch_inertia_kg_m2: 760.0,
            wheelset_roll_inertia_kg_m2: 420.1,
            primary_stiffness_n_m: 7.88e8,
            primary_damping_n_s_m: 3.5e3,
            secondary_stiffness_n_m: 5.32e6,
            secondary_damping_n_s_m: 70e3,
            half_bogie_spacing_m: 5.18,
            half_wheelbase_m: 1.25,
            half_secondary_gauge_m: 0.80,
            half_primary_gauge_m: 0.80,
            wheel_radius_m: 0.475,
        }
    }

    /// The validation vehicle of Table 4.1 (Sun & Dhanasekar 2002; 82 kN static wheel load).
    pub fn sun_dhanasekar() -> Self {
        Self {
            car_mass_kg: 58_400.0,
            bogie_mass_kg: 3_600.0,
            wheelset_mass_kg: 1_900.0,
            bogie_pitch_inertia_kg_m2: 1_801.0,
            ..Self::freight()
        }
    }

    /// Preset names accepted by [`VehicleParams::preset`].
    pub const PRESETS: [&'static str; 2] = ["freight", "sun-dhanasekar"];

    /// Looks up a preset by name.
    pub fn preset(name: &str) -> Result<Self, InputError> {
        match name {
            "freight" => Ok(Self::freight()),
            "sun-dhanasekar" => Ok(Self::sun_dhanasekar()),
            _ => Err(InputError::UnknownPreset {
                field: "vehicle".into(),
                name: name.into(),
                known: Self::PRESETS.join(", "),
            }),
        }
    }

    /// Checks every parameter against [`VehicleParams::TABLE`] and that the bogies do not overlap.
    pub fn validate(&self) -> Result<(), InputError> {
        self.check_table("vehicle.")?;
        if self.half_wheelbase_m >= self.half_bogie_spacing_m {
            return Err(InputError::Invalid {
                field: "vehicle.half_wheelbase_m".into(),
                reason:
                    "the bogies overlap: half wheelbase must be smaller than half bogie spacing"
                        .into(),
            });
        }
        Ok(())
    }

    /// Total mass of the car (kg).
    pub fn total_mass_kg(&self) -> f64 {
        self.car_mass_kg + 2.0 * self.bogie_mass_kg + 4.0 * self.wheelset_mass_kg
    }

    /// Longitudinal offset of wheelset `w` from the car centre (m), positive forwards.
    pub fn wheelset_offset_m(&self, w: usize) -> f64 {
        let bogie = if w < 2 {
            self.half_bogie_spacing_m
        } else {
            -self.half_bogie_spacing_m
        };
        let axle = if w.is_multiple_of(2) {
            self.half_wheelbase_m
        } else {
            -self.half_wheelbase_m
        };
        bogie + axle
    }

    /// The suspension elements as (stiffness, damping, compression vector `a`).
    fn springs(&self) -> Vec<(f64, f64, [f64; NDOF])> {
        let mut out = Vec::with_capacity(12);
        for b in 0..2 {
            let xb = if b == 0 {
                self.half_bogie_spacing_m
            } else {
                -self.half_bogie_spacing_m
            };
            for s in [-1.0, 1.0] {
                // Secondary: car point above bogie b, side s, minus bogie point (eq. 3.1, 3.3, 3.5).
                let mut a = [0.0; NDOF];
                a[dof::ZC] = 1.0;
                a[dof::THETA_C] = xb;
                a[dof::PHI_C] = s * self.half_secondary_gauge_m;
                a[dof::zb(b)] = -1.0;
                a[dof::phi_b(b)] = -s * self.half_secondary_gauge_m;
                out.push((
                    self.secondary_stiffness_n_m,
                    self.secondary_damping_n_s_m,
                    a,
                ));
            }
        }
        for w in 0..4 {
            let b = w / 2;
            let xw = if w % 2 == 0 {
                self.half_wheelbase_m
            } else {
                -self.half_wheelbase_m
            };
            for s in [-1.0, 1.0] {
                // Primary: bogie point above wheelset w, side s, minus axle-box point (eq. 3.7, 3.11, 3.15).
                let mut a = [0.0; NDOF];
                a[dof::zb(b)] = 1.0;
                a[dof::theta_b(b)] = xw;
                a[dof::phi_b(b)] = s * self.half_primary_gauge_m;
                a[dof::zw(w)] = -1.0;
                a[dof::phi_w(w)] = -s * self.half_primary_gauge_m;
                out.push((self.primary_stiffness_n_m, self.primary_damping_n_s_m, a));
            }
        }
        out
    }

    /// Diagonal mass matrix entries (kg or kg m²).
    pub fn mass_diagonal(&self) -> [f64; NDOF] {
        let mut m = [0.0; NDOF];
        m[dof::ZC] = self.car_mass_kg;
        m[dof::THETA_C] = self.car_pitch_inertia_kg_m2;
        m[dof::PHI_C] = self.car_roll_inertia_kg_m2;
        for b in 0..2 {
            m[dof::zb(b)] = self.bogie_mass_kg;
            m[dof::theta_b(b)] = self.bogie_pitch_inertia_kg_m2;
            m[dof::phi_b(b)] = self.bogie_roll_inertia_kg_m2;
        }
        for w in 0..4 {
            m[dof::zw(w)] = self.wheelset_mass_kg;
            m[dof::phi_w(w)] = self.wheelset_roll_inertia_kg_m2;
        }
        m
    }

    /// Stiffness and damping matrices of the suspension (N/m, N s/m and their rotational equivalents).
    pub fn stiffness_damping(&self) -> (DMatrix<f64>, DMatrix<f64>) {
        let mut k = DMatrix::zeros(NDOF, NDOF);
        let mut c = DMatrix::zeros(NDOF, NDOF);
        for (ks, cs, a) in self.springs() {
            let a = DVector::from_row_slice(&a);
            k += ks * &a * a.transpose();
            c += cs * &a * a.transpose();
        }
        (k, c)
    }

    /// Gravity load vector with the acceleration `g_m_s2` on every translational mass (N).
    pub fn gravity_load(&self, g_m_s2: f64) -> [f64; NDOF] {
        let m = self.mass_diagonal();
        let mut f = [0.0; NDOF];
        for i in [
            dof::ZC,
            dof::zb(0),
            dof::zb(1),
            dof::zw(0),
            dof::zw(1),
            dof::zw(2),
            dof::zw(3),
        ] {
            f[i] = m[i] * g_m_s2;
        }
        f
    }

    /// Contact-point kinematics: vertical displacement of wheel `i` = `Σ_d B[i][d] q_d` (eq. 3.62, 3.68).
    #[inline(always)]
    pub fn contact_row(&self, wheel: usize) -> [(usize, f64); 2] {
        let w = wheel / 2;
        [
            (dof::zw(w), 1.0),
            (dof::phi_w(w), side_sign(wheel) * self.half_primary_gauge_m),
        ]
    }

    /// B x: the contact point of `wheel` (z_w ± l_p φ_w, eq. 3.62) from the vehicle coordinates `x`
    /// (displacements, velocities or accelerations alike).
    #[inline(always)]
    pub fn contact_point(&self, wheel: usize, x: &[f64]) -> f64 {
        let [(a, ca), (b, cb)] = self.contact_row(wheel);
        ca * x[a] + cb * x[b]
    }

    /// Bᵀ P: adds the generalised loads of the contact force `force_n` on `wheel` to `load`.
    #[inline(always)]
    pub fn add_contact_load(&self, wheel: usize, force_n: f64, load: &mut [f64]) {
        for (d, c) in self.contact_row(wheel) {
            load[d] += c * force_n;
        }
    }
}

impl Table for VehicleParams {
    #[rustfmt::skip]
    const TABLE: &'static [Param<Self>] = &[
        param!(VehicleParams, car_mass_kg, "kg", 100.0, 1e6, "car body mass M_c"),
        param!(VehicleParams, bogie_mass_kg, "kg", 10.0, 1e5, "bogie frame mass M_b"),
        param!(VehicleParams, wheelset_mass_kg, "kg", 10.0, 1e5, "wheelset mass M_w"),
        param!(VehicleParams, car_roll_inertia_kg_m2, "kg.m2", 0.1, 1e8, "car body roll inertia J_cx"),
        param!(VehicleParams, car_pitch_inertia_kg_m2, "kg.m2", 0.1, 1e8, "car body pitch inertia J_cy"),
        param!(VehicleParams, bogie_roll_inertia_kg_m2, "kg.m2", 0.1, 1e7, "bogie roll inertia J_bx"),
        param!(VehicleParams, bogie_pitch_inertia_kg_m2, "kg.m2", 0.1, 1e7, "bogie pitch inertia J_by"),
        param!(VehicleParams, wheelset_roll_inertia_kg_m2, "kg.m2", 0.1, 1e6, "wheelset roll inertia J_wx"),
        param!(VehicleParams, primary_stiffness_n_m, "N/m", 1e3, 1e11, "primary suspension stiffness K_p per spring"),
        param!(VehicleParams, primary_damping_n_s_m, "N.s/m", 0.0, 1e8, "primary suspension damping C_p per damper"),
        param!(VehicleParams, secondary_stiffness_n_m, "N/m", 1e3, 1e11, "secondary suspension stiffness K_s per spring"),
        param!(VehicleParams, secondary_damping_n_s_m, "N.s/m", 0.0, 1e8, "secondary suspension damping C_s per damper"),
        param!(VehicleParams, half_bogie_spacing_m, "m", 0.5, 50.0, "half distance between bogie centres l_c"),
        param!(VehicleParams, half_wheelbase_m, "m", 0.2, 10.0, "half wheelbase of a bogie l_b"),
        param!(VehicleParams, half_secondary_gauge_m, "m", 0.1, 2.0, "half lateral spacing of the secondary springs l_s"),
        param!(VehicleParams, half_primary_gauge_m, "m", 0.1, 2.0, "half lateral spacing of the primary springs l_p, the contact arm (eq. 3.62)"),
        param!(VehicleParams, wheel_radius_m, "m", 0.1, 2.0, "nominal wheel radius R"),
    ];
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matrices_are_symmetric_positive_semidefinite() {
        for p in [VehicleParams::freight(), VehicleParams::sun_dhanasekar()] {
            let (k, c) = p.stiffness_damping();
            for m in [&k, &c] {
                assert!((m - m.transpose()).amax() <= 1e-9 * m.amax());
                let eig = m.clone().symmetric_eigen().eigenvalues;
                assert!(
                    eig.min() >= -1e-6 * eig.max(),
                    "min eigenvalue {}",
                    eig.min()
                );
            }
            // Without the contact springs the suspension alone leaves 5 mechanisms: bounce, pitch and
            // roll of the whole car, and each bogie pitching with its two wheelsets (the secondary acts
            // at the bogie centre).
            let eig = k.symmetric_eigen().eigenvalues;
            let zero = eig.iter().filter(|e| e.abs() < 1e-6 * eig.max()).count();
            assert_eq!(
                zero, 5,
                "mechanisms of the unsupported car; eigenvalues {eig:?}"
            );
        }
    }

    #[test]
    fn corrected_couplings_match_spring_derivation() {
        let p = VehicleParams::freight();
        let (k, _) = p.stiffness_damping();
        let (kp, ks, lb, lc) = (
            p.primary_stiffness_n_m,
            p.secondary_stiffness_n_m,
            p.half_wheelbase_m,
            p.half_bogie_spacing_m,
        );
        // Eq. 3.19 expanded: leading wheelset couples to bogie pitch with −2 K_p l_b (eq. 3.20 prints +).
        assert!((k[(dof::zw(0), dof::theta_b(0))] + 2.0 * kp * lb).abs() < 1e-3);
        assert!((k[(dof::zw(1), dof::theta_b(0))] - 2.0 * kp * lb).abs() < 1e-3);
        // Bogie bounce couples to car pitch (dropped in eq. 3.8, kept in eq. 3.4).
        assert!((k[(dof::zb(0), dof::THETA_C)] + 2.0 * ks * lc).abs() < 1e-3);
        assert!((k[(dof::zb(1), dof::THETA_C)] - 2.0 * ks * lc).abs() < 1e-3);
        assert!((k[(dof::ZC, dof::ZC)] - 4.0 * ks).abs() < 1e-3);
    }

    #[test]
    fn wheel_names_round_trip() {
        for (i, n) in WHEEL_NAMES.iter().enumerate() {
            assert_eq!(wheel_index(n).unwrap(), i);
        }
        assert!(matches!(
            wheel_index("5L"),
            Err(InputError::UnknownWheel(_))
        ));
    }

    #[test]
    fn validation_names_the_field() {
        let mut p = VehicleParams::freight();
        p.car_mass_kg = -1.0;
        let e = p.validate().unwrap_err().to_string();
        assert!(e.contains("vehicle.car_mass_kg"), "{e}");
    }
}
