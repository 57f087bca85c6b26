//! Typed errors. Numerical outcomes (a step that is too large, a static solve that does not converge) and
//! malformed input are kept apart so callers can tell a bad scenario from a hard physics case.
use thiserror::Error;

/// Bad input: a parameter or scenario field that cannot describe a physical system.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum InputError {
    #[error("`{field}` must be a finite number, got {value}")]
    NotFinite { field: String, value: f64 },
    #[error("`{field}` must be > 0, got {value}")]
    NotPositive { field: String, value: f64 },
    #[error("`{field}` must be >= 0, got {value}")]
    Negative { field: String, value: f64 },
    #[error("`{field}` = {value} is outside [{min}, {max}] {unit}")]
    OutOfRange {
        field: String,
        value: f64,
        min: f64,
        max: f64,
        unit: &'static str,
    },
    #[error("`{field}`: {reason}")]
    Invalid { field: String, reason: String },
    #[error("unknown wheel `{0}`: wheels are named 1L, 1R, 2L, 2R, 3L, 3R, 4L, 4R")]
    UnknownWheel(String),
    #[error("unknown preset `{name}` for `{field}`; known: {known}")]
    UnknownPreset {
        field: String,
        name: String,
        known: String,
    },
}

impl InputError {
    /// The same error with its field renamed by `f` (a face's own names, e.g. `track.sleepers` →
    /// `track_sleepers`).
    pub fn map_field(self, f: impl Fn(&str) -> String) -> Self {
        match self {
            InputError::NotFinite { field, value } => InputError::NotFinite {
                field: f(&field),
                value,
            },
            InputError::NotPositive { field, value } => InputError::NotPositive {
                field: f(&field),
                value,
            },
            InputError::Negative { field, value } => InputError::Negative {
                field: f(&field),
                value,
            },
            InputError::Invalid { field, reason } => InputError::Invalid {
                field: f(&field),
                reason,
            },
            InputError::OutOfRange {
                field,
                value,
                min,
                max,
                unit,
            } => InputError::OutOfRange {
                field: f(&field),
                value,
                min,
                max,
                unit,
            },
            InputError::UnknownPreset { field, name, known } => InputError::UnknownPreset {
                field: f(&field),
                name,
                known,
            },
            e @ InputError::UnknownWheel(_) => e,
        }
    }

    /// The same error in a face's own names and units: a field named `from` (SI) becomes `to`, its
    /// value multiplied by `scale` (e.g. `flat.length_m` → `flat[2].length_mm`, × 1e3).
    pub fn renamed(self, from: &str, to: &str, scale: f64) -> Self {
        let own = |f: &str| f == from;
        match self {
            InputError::NotFinite { field, value } if own(&field) => InputError::NotFinite {
                field: to.into(),
                value: value * scale,
            },
            InputError::NotPositive { field, value } if own(&field) => InputError::NotPositive {
                field: to.into(),
                value: value * scale,
            },
            InputError::Negative { field, value } if own(&field) => InputError::Negative {
                field: to.into(),
                value: value * scale,
            },
            e => e.map_field(|f| if f == from { to.into() } else { f.into() }),
        }
    }
}

/// Everything that can stop a railfmu computation.
#[derive(Debug, Error)]
pub enum Error {
    #[error("invalid input: {0}")]
    Input(#[from] InputError),
    #[error(
        "time step dt = {dt_s:.4e} s is unstable for this model: its highest modal frequency is \
         {f_max_hz:.0} Hz (omega*dt = {omega_dt:.2} > {limit:.2}); use dt <= {dt_max_s:.3e} s or fewer modes"
    )]
    UnstableStep {
        dt_s: f64,
        f_max_hz: f64,
        omega_dt: f64,
        limit: f64,
        dt_max_s: f64,
    },
    #[error("static equilibrium did not converge after {iterations} Newton iterations (residual {residual_n:.3e} N): the track does not carry the wheel loads with these support laws; check the static wheel load and the pad and ballast laws and their constants")]
    StaticNotConverged { iterations: usize, residual_n: f64 },
    #[error(
        "the state became non-finite at t = {time_s:.6} s (step too large or input out of range)"
    )]
    NonFinite { time_s: f64 },
    #[error("wheel {wheel} leaves the track (x = {x_m:.3} m outside [{min_m:.2}, {max_m:.2}] m): shorten the run or lengthen the track")]
    OffTrack {
        wheel: String,
        x_m: f64,
        min_m: f64,
        max_m: f64,
    },
    #[error("scenario file `{path}`: {message}")]
    Scenario { path: String, message: String },
    #[error("{context}: {source}")]
    Io {
        context: String,
        #[source]
        source: std::io::Error,
    },
}

pub type Result<T, E = Error> = std::result::Result<T, E>;

/// Checks that `value` is finite and strictly positive.
pub fn positive(field: &str, value: f64) -> Result<f64, InputError> {
    finite(field, value)?;
    if value <= 0.0 {
        return Err(InputError::NotPositive {
            field: field.into(),
            value,
        });
    }
    Ok(value)
}

/// Checks that `value` is finite and not negative.
pub fn non_negative(field: &str, value: f64) -> Result<f64, InputError> {
    finite(field, value)?;
    if value < 0.0 {
        return Err(InputError::Negative {
            field: field.into(),
            value,
        });
    }
    Ok(value)
}

/// Checks that `value` is finite.
pub fn finite(field: &str, value: f64) -> Result<f64, InputError> {
    if !value.is_finite() {
        return Err(InputError::NotFinite {
            field: field.into(),
            value,
        });
    }
    Ok(value)
}
