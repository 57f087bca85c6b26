//! Smart-wheelset indicator (thesis ch. 6): a feature A(v, L_f) of the defective wheel's axle-box
//! motion as a compound polynomial (degree 3 in v for a full car, 4 for an empty one; coefficients cubic
//! in the flat length), fitted by constrained least squares with clarabel, and inverted for the flat
//! length. Two features ([`Feature`]): the thesis' peak acceleration, and the axle-box velocity change
//! across the strike (the integral of the same measured acceleration), which — unlike the peak — grows
//! monotonically with the flat length at every speed in our simulations (INTERPRETATIONS I6).
//!
//! Two bases for the same model space: the thesis' raw monomials v^a L_f^b (km/h, mm), and a
//! well-conditioned one, (v/140)^a · P_b((L_f − 55)/25) with Legendre P_b. The peak has no constant
//! in v (A(0) = 0, the thesis' form); the velocity change has one ([`Feature::lowest_speed_power`]).
//! The fit is solved in the scaled basis (the monomial normal matrix has a condition number ~1e20 and
//! an interior-point solve there loses milli-g) and converted exactly to the thesis' monomial form.
//! Constraints on a grid over the calibrated range: A ≥ 0 and A non-decreasing in L_f.

mod calibration;
mod estimate;
mod fit;
mod limits;
mod monitor;
pub mod thesis;

pub use calibration::*;
pub use estimate::*;
pub use fit::*;
pub use limits::*;
pub use monitor::*;

use crate::error::{InputError, Result};
use serde::{Deserialize, Serialize};

/// The committed calibration (`src/indicator/fit.json`, fitted to the committed sweep in `validation/indicator/`).
const DEFAULT_FITS: &str = include_str!("fit.json");

/// Every fit (feature × load case), as `railfmu indicator fit` writes them.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Fits {
    pub peak_accel: ByLoad<Fit>,
    pub velocity_change: ByLoad<Fit>,
}

/// One value per load case.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct ByLoad<T> {
    pub full: T,
    pub empty: T,
}

impl<T> ByLoad<T> {
    pub fn for_load(&self, load: LoadCase) -> &T {
        match load {
            LoadCase::Full => &self.full,
            LoadCase::Empty => &self.empty,
        }
    }
}

/// The measured quantity an indicator inverts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Feature {
    /// Peak |axle-box acceleration| of the defective wheel (g): the thesis' indicator.
    PeakAccel,
    /// Peak-to-peak vertical axle-box velocity across the strike (m/s), the integral of the measured
    /// acceleration over a window holding the whole strike (beyond the thesis).
    VelocityChange,
}

impl Feature {
    pub const ALL: [Feature; 2] = [Feature::PeakAccel, Feature::VelocityChange];

    /// Unit of the feature's values.
    pub fn unit(self) -> &'static str {
        match self {
            Feature::PeakAccel => "g",
            Feature::VelocityChange => "m/s",
        }
    }

    /// Column of a sweep CSV that holds the feature.
    pub fn sweep_column(self) -> &'static str {
        match self {
            Feature::PeakAccel => "peak_wheel_accel_g",
            Feature::VelocityChange => "wheel_velocity_change_m_s",
        }
    }

    /// Lowest power of v in the compound polynomial: the peak acceleration vanishes with the speed
    /// (the thesis' form has no constant), the velocity change does not (it is already 40–80 % of its
    /// high-speed value at 5–10 km/h, where the calibration starts).
    pub fn lowest_speed_power(self) -> usize {
        match self {
            Feature::PeakAccel => 1,
            Feature::VelocityChange => 0,
        }
    }

    /// Short name (file names, JSON).
    pub fn name(self) -> &'static str {
        match self {
            Feature::PeakAccel => "peak-accel",
            Feature::VelocityChange => "velocity-change",
        }
    }
}

impl Fits {
    /// The committed calibration.
    pub fn committed() -> Result<Fits> {
        Self::from_json(DEFAULT_FITS)
    }

    pub fn from_json(text: &str) -> Result<Fits> {
        serde_json::from_str(text).map_err(|e| {
            InputError::Invalid {
                field: "fit".into(),
                reason: e.to_string(),
            }
            .into()
        })
    }

    /// The fit of `feature` for `load`.
    pub fn get(&self, feature: Feature, load: LoadCase) -> &Fit {
        match feature {
            Feature::PeakAccel => self.peak_accel.for_load(load),
            Feature::VelocityChange => self.velocity_change.for_load(load),
        }
    }
}

/// Calibrated flat-length range (mm), sec. 6.2.
pub const FLAT_RANGE_MM: (f64, f64) = (30.0, 80.0);

/// Loading of the car.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum LoadCase {
    /// 103 kN static wheel load.
    Full,
    /// 5 kN static wheel load.
    Empty,
}

impl LoadCase {
    pub fn static_wheel_load_kn(self) -> f64 {
        match self {
            LoadCase::Full => 103.0,
            LoadCase::Empty => 5.0,
        }
    }
    /// Polynomial degree in speed (sec. 6.2–6.3).
    pub fn speed_degree(self) -> usize {
        match self {
            LoadCase::Full => 3,
            LoadCase::Empty => 4,
        }
    }
    /// The more accurate indicator for this load (round trip within 5 mm at v ≥ 60 km/h, calibration
    /// grid / off-grid points): full load, velocity change 100 % / 100 % against the peak's 59 % / 60 %;
    /// empty car, peak acceleration 98 % / 100 % against the velocity change's 78 % / 80 %.
    pub fn recommended_feature(self) -> Feature {
        match self {
            LoadCase::Full => Feature::VelocityChange,
            LoadCase::Empty => Feature::PeakAccel,
        }
    }
    pub fn parse(s: &str) -> Result<Self, InputError> {
        match s {
            "full" => Ok(LoadCase::Full),
            "empty" => Ok(LoadCase::Empty),
            _ => Err(InputError::Invalid {
                field: "load".into(),
                reason: format!("`{s}`: expected `full` or `empty`"),
            }),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::input::units::STANDARD_GRAVITY_M_S2;

    fn synthetic(load: LoadCase) -> Vec<Sample> {
        let mut s = Vec::new();
        for l in [30.0, 40.0, 50.0, 60.0, 70.0, 80.0] {
            for i in 0..15 {
                let v = 5.0 + 9.6 * i as f64;
                let a = (0.2 + 0.004 * l) * v + 1e-3 * l * v * v / 60.0 - 2e-6 * v.powi(3)
                    + if load == LoadCase::Empty {
                        1e-8 * v.powi(4)
                    } else {
                        0.0
                    };
                s.push(Sample {
                    speed_kmh: v,
                    flat_length_mm: l,
                    value: a,
                });
            }
        }
        s
    }

    /// Data inside the model space is recovered, the monomial form predicts the same, the inversion
    /// returns the length, and the fit is reproducible.
    #[test]
    fn fit_recovers_a_model_in_its_space_and_inverts() {
        for load in [LoadCase::Full, LoadCase::Empty] {
            let data = synthetic(load);
            let f = Fit::calibrate(Feature::PeakAccel, load, &data).unwrap();
            assert!(f.max_residual < 1e-6, "{load:?}: {}", f.max_residual);
            let again = Fit::calibrate(Feature::PeakAccel, load, &data).unwrap();
            assert_eq!(f.coefficients, again.coefficients);
            for (v, l) in [(20.0, 35.0), (77.0, 57.0), (140.0, 80.0)] {
                let (a, b) = (
                    f.value_in(Basis::ScaledLegendre, v, l),
                    f.value_in(Basis::ThesisMonomials, v, l),
                );
                assert!((a - b).abs() < 1e-9 * a.abs().max(1.0), "{a} vs {b}");
            }
            let e = f.estimate(f.value(77.0, 57.0), 77.0).unwrap();
            assert!((e.flat_length_mm - 57.0).abs() < 1e-3, "{e:?}");
            assert!(f.condition_number_monomial > 1e6 * f.condition_number_scaled);
        }
    }

    /// A half-sine strike of 5 ms once per revolution: the monitor reports its peak and velocity change
    /// wherever the strike falls relative to the window boundaries.
    #[test]
    fn revolution_monitor_sees_every_strike_whole() {
        let (rev, h, dur, amp) = (0.1, 1e-5, 5e-3, 100.0);
        let dv = amp * 2.0 * dur / std::f64::consts::PI; // ∫ of the positive half-sine
        for offset in [0.0, 0.0475, 0.0499, 0.05, 0.0725, 0.0975] {
            let mut m = RevolutionMonitor::default();
            let mut last = None;
            for i in 0..(1.0 / h) as usize {
                let t = i as f64 * h;
                let tau = (t - offset).rem_euclid(rev);
                let a = if tau < dur {
                    amp * (std::f64::consts::PI * tau / dur).sin()
                } else {
                    0.0
                };
                if let Some(f) = m.update(a, h, rev) {
                    last = Some(f);
                }
            }
            let f = last.unwrap();
            assert!(
                (f.peak_accel_g * STANDARD_GRAVITY_M_S2 / amp - 1.0).abs() < 1e-3,
                "offset {offset}: {f:?}"
            );
            assert!(
                (f.velocity_change_m_s / dv - 1.0).abs() < 1e-2,
                "offset {offset}: {f:?} vs {dv}"
            );
        }
    }

    #[test]
    fn out_of_range_inputs_are_clear_errors() {
        let f = Fit::calibrate(
            Feature::VelocityChange,
            LoadCase::Full,
            &synthetic(LoadCase::Full),
        )
        .unwrap();
        let above = f.estimate(1e4, 80.0).unwrap();
        assert_eq!(
            (above.flat_length_mm, above.bound),
            (80.0, Some(Bound::AtLeast))
        );
        let below = f.estimate(0.0, 80.0).unwrap();
        assert_eq!(
            (below.flat_length_mm, below.bound),
            (30.0, Some(Bound::AtMost))
        );
        assert!(f
            .estimate(10.0, 400.0)
            .unwrap_err()
            .to_string()
            .contains("outside"));
        assert!(f.estimate(f64::NAN, 80.0).is_err());
        assert!(removal_limit("nope").is_err());
    }
}
