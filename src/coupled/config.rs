//! Validation of a [`ModelConfig`] and [`RunOptions`] in SI, in one place: the scenario parser and the
//! FMUs fill these structs directly and call [`ModelConfig::validate`] before building a model.
use crate::coupled::model::ModelConfig;
use crate::coupled::simulate::RunOptions;
use crate::error::{finite, positive, InputError};
use crate::vehicle::NWHEELS;

/// Largest mode count per rail accepted.
pub const MAX_MODES: usize = 20_000;
/// Largest product of modes and sleepers (the pad basis holds 2 × modes × sleepers numbers).
pub const MAX_MODE_SLEEPER_PRODUCT: usize = 4_000_000;
/// Largest forward speed accepted (m/s).
pub const MAX_SPEED_M_S: f64 = 150.0;
/// Largest static wheel load accepted (N).
pub const MAX_WHEEL_LOAD_N: f64 = 1e6;
/// Most integration steps a run may take (about two days at 19 µs per step): a bound on every loop.
pub const MAX_STEPS: f64 = 1e10;

impl ModelConfig {
    /// Checks that the configuration describes a physical model of a size this machine can hold.
    pub fn validate(&self) -> Result<(), InputError> {
        self.vehicle.validate()?;
        self.track.validate()?;
        if self.modes == 0 || self.modes > MAX_MODES {
            return Err(InputError::OutOfRange {
                field: "modes".into(),
                value: self.modes as f64,
                min: 1.0,
                max: MAX_MODES as f64,
                unit: "1",
            });
        }
        if self.modes * self.track.sleepers > MAX_MODE_SLEEPER_PRODUCT {
            return Err(InputError::Invalid {
                field: "modes".into(),
                reason: format!(
                    "{} modes × {} sleepers exceeds {MAX_MODE_SLEEPER_PRODUCT}",
                    self.modes, self.track.sleepers
                ),
            });
        }
        if self.residual_flexibility && self.modes < self.track.sleepers {
            // Measured (sec. 4.3, recommended settings): the static state leaves a dynamic residual of
            // 0.24 N at 40 modes, 99 N at 30, 5.7 kN at 24 and 39 kN at 20 per 100 sleepers.
            return Err(InputError::Invalid {
                field: "modes".into(),
                reason: format!(
                    "{} modes per rail with the static correction of the truncated modes needs at least one mode per sleeper ({}): below that the truncated modes are not quasi-static and the static state is no equilibrium of the dynamic model (use more modes, or settings = \"thesis\" without the correction)",
                    self.modes, self.track.sleepers
                ),
            });
        }
        if let Some(c) = self.rotary_cutoff_hz {
            positive("rotary_cutoff_hz", c)?;
        }
        positive("hertz_n_m15", self.hertz_n_m15)?;
        in_range("speed_m_s", self.speed_m_s, MAX_SPEED_M_S, "m/s")?;
        in_range(
            "static_wheel_load_n",
            self.static_wheel_load_n,
            MAX_WHEEL_LOAD_N,
            "N",
        )?;
        positive("lead_in_m", self.lead_in_m)?;
        let len = self.track.length_m;
        let x = finite("impact_position_m", self.impact_position_m)?;
        if x <= 0.0 || x >= len {
            return Err(InputError::OutOfRange {
                field: "impact_position_m".into(),
                value: self.impact_position_m,
                min: 0.0,
                max: len,
                unit: "m",
            });
        }
        if self.reference_wheel >= NWHEELS {
            return Err(InputError::Invalid {
                field: "reference_wheel".into(),
                reason: format!("wheel index {} is not in 0..8", self.reference_wheel),
            });
        }
        for (i, f) in self.flats.iter().enumerate() {
            if f.wheel >= NWHEELS {
                return Err(InputError::Invalid {
                    field: format!("flat[{i}].wheel"),
                    reason: format!("wheel index {} is not in 0..8", f.wheel),
                });
            }
        }
        Ok(())
    }
}

impl RunOptions {
    /// Checks the run options against the model configuration `cfg`.
    pub fn validate(&self, cfg: &ModelConfig) -> Result<(), InputError> {
        positive("dt_s", self.dt_s)?;
        positive("duration_s", self.duration_s)?;
        if self.duration_s / self.dt_s > MAX_STEPS {
            return Err(InputError::Invalid {
                field: "duration_s".into(),
                reason: format!(
                    "{:.3e} steps of {:.3e} s exceed the limit of {MAX_STEPS:e} steps",
                    self.duration_s / self.dt_s,
                    self.dt_s
                ),
            });
        }
        if self.record_every == 0 {
            return Err(InputError::NotPositive {
                field: "record_every".into(),
                value: 0.0,
            });
        }
        let n = cfg.track.sleepers;
        if let Some(&s) = self.observe_sleepers.iter().find(|&&s| s >= n) {
            return Err(InputError::Invalid {
                field: "observe_sleepers".into(),
                reason: format!("sleeper {} is not in 1..={n}", s + 1),
            });
        }
        let len = cfg.track.length_m;
        let x = finite("observe_x_m", self.observe_x_m)?;
        if !(0.0..=len).contains(&x) {
            return Err(InputError::OutOfRange {
                field: "observe_x_m".into(),
                value: x,
                min: 0.0,
                max: len,
                unit: "m",
            });
        }
        Ok(())
    }
}

/// Checks `0 < value <= max`.
fn in_range(field: &str, value: f64, max: f64, unit: &'static str) -> Result<f64, InputError> {
    if positive(field, value)? > max {
        return Err(InputError::OutOfRange {
            field: field.into(),
            value,
            min: 0.0,
            max,
            unit,
        });
    }
    Ok(value)
}
