//! Parameter tables: one row per parameter of a parameter set ([`crate::vehicle::VehicleParams`],
//! [`crate::track::TrackParams`]) with its name, SI unit, bounds, description and accessor. The table is
//! the single source from which scenario overrides, validation, the FMU variables and their
//! model-description types are all derived.
use crate::error::InputError;

/// One parameter of the set `T`.
pub struct Param<T> {
    /// Field name (the scenario key and the FMU variable name).
    pub name: &'static str,
    /// SI unit (`"-"` for dimensionless, `"1"` for a count).
    pub unit: &'static str,
    /// Inclusive bounds (SI).
    pub min: f64,
    pub max: f64,
    /// One-line description.
    pub doc: &'static str,
    pub get: fn(&T) -> f64,
    pub set: fn(&mut T, f64),
}

impl<T> Param<T> {
    /// Whether the parameter is a count (set as a whole number).
    pub fn is_count(&self) -> bool {
        self.unit == "1"
    }

    /// Checks `value` for this parameter; `prefix` qualifies the name in the error (e.g. `track.`).
    pub fn check(&self, prefix: &str, value: f64) -> Result<f64, InputError> {
        let field = || format!("{prefix}{}", self.name);
        if !value.is_finite() {
            return Err(InputError::NotFinite {
                field: field(),
                value,
            });
        }
        if value < self.min || value > self.max {
            return Err(InputError::OutOfRange {
                field: field(),
                value,
                min: self.min,
                max: self.max,
                unit: self.unit,
            });
        }
        if self.is_count() && value.fract() != 0.0 {
            return Err(InputError::Invalid {
                field: field(),
                reason: format!("must be a whole number, got {value}"),
            });
        }
        Ok(value)
    }
}

/// A parameter set described by a table.
pub trait Table: Sized + 'static {
    /// Every parameter, in a fixed order (the FMUs number their value references by it).
    const TABLE: &'static [Param<Self>];

    /// The row called `name`.
    fn param(name: &str) -> Option<&'static Param<Self>> {
        Self::TABLE.iter().find(|p| p.name == name)
    }

    /// Checks every parameter against its row; `prefix` qualifies the names in errors.
    fn check_table(&self, prefix: &str) -> Result<(), InputError> {
        for p in Self::TABLE {
            p.check(prefix, (p.get)(self))?;
        }
        Ok(())
    }

    /// Sets `name` to `value` after checking it against its row.
    fn set_param(&mut self, prefix: &str, name: &str, value: f64) -> Result<(), InputError> {
        let p = Self::param(name).ok_or_else(|| InputError::Invalid {
            field: format!("{prefix}{name}"),
            reason: format!(
                "unknown key; known: {}",
                Self::TABLE
                    .iter()
                    .map(|p| p.name)
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        })?;
        (p.set)(self, p.check(prefix, value)?);
        Ok(())
    }
}

/// A table row for the `f64` field `$field` of `$t`.
macro_rules! param {
    ($t:ty, $field:ident, $unit:expr, $min:expr, $max:expr, $doc:expr) => {
        $crate::input::table::Param::<$t> {
            name: stringify!($field),
            unit: $unit,
            min: $min,
            max: $max,
            doc: $doc,
            get: |p| p.$field,
            set: |p, v| p.$field = v,
        }
    };
}
pub(crate) use param;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::track::TrackParams;
    use crate::vehicle::VehicleParams;

    #[test]
    fn presets_lie_inside_their_tables_and_accessors_round_trip() {
        for t in TrackParams::PRESETS {
            TrackParams::preset(t)
                .unwrap()
                .check_table("track.")
                .unwrap();
        }
        for v in VehicleParams::PRESETS {
            VehicleParams::preset(v)
                .unwrap()
                .check_table("vehicle.")
                .unwrap();
        }
        let mut t = TrackParams::thesis_4_1();
        for p in TrackParams::TABLE {
            let v = 0.5 * (p.min + p.max);
            let v = if p.is_count() { v.round() } else { v };
            (p.set)(&mut t, v);
            assert_eq!((p.get)(&t), v, "{}", p.name);
        }
    }

    #[test]
    fn bad_values_name_the_field_and_the_range() {
        let mut t = TrackParams::thesis_4_1();
        let e = t
            .set_param("track.", "sleepers", 1e12)
            .unwrap_err()
            .to_string();
        assert!(e.contains("track.sleepers") && e.contains("2000"), "{e}");
        let e = t
            .set_param("track.", "sleepers", 10.5)
            .unwrap_err()
            .to_string();
        assert!(e.contains("whole number"), "{e}");
        let e = t
            .set_param("track.", "rail_area_m2", f64::NAN)
            .unwrap_err()
            .to_string();
        assert!(e.contains("track.rail_area_m2"), "{e}");
        let e = t
            .set_param("track.", "colour", 1.0)
            .unwrap_err()
            .to_string();
        assert!(e.contains("unknown key"), "{e}");
    }
}
