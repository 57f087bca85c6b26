//! Inversion of a fitted feature for the flat length, with bounds beyond the calibrated range.
use super::*;
use crate::error::{finite, positive, InputError, Result};
use serde::Serialize;

/// Result of an inversion.
#[derive(Debug, Clone, Serialize)]
pub struct Estimate {
    /// The smallest root in the calibrated range (mm), or the range end the measurement lies beyond.
    pub flat_length_mm: f64,
    /// Every root in the range (more than one: the feature is not monotone in L_f there).
    pub roots_mm: Vec<f64>,
    pub ambiguous: bool,
    /// Set when no length in the range explains the measurement: the flat is at most the shortest
    /// or at least the longest calibrated length (the model is non-decreasing in L_f).
    pub bound: Option<Bound>,
}

/// Which side of the calibrated range a measurement lies beyond.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Bound {
    /// Below the model at the shortest length: L_f ≤ 30 mm.
    AtMost,
    /// Above the model at the longest length: L_f ≥ 80 mm.
    AtLeast,
}

/// Roots in [30, 80] mm of `model(L) = measured` (a value of `feature`), by scanning and bisection;
/// beyond the model's values at the range ends, that end as a bound.
pub fn estimate_with(
    model: impl Fn(f64) -> f64,
    feature: Feature,
    measured: f64,
    v_kmh: f64,
    speeds: (f64, f64),
) -> Result<Estimate> {
    finite(feature.sweep_column(), measured)?;
    positive("speed_kmh", v_kmh)?;
    if v_kmh < speeds.0 - 1e-9 || v_kmh > speeds.1 + 1e-9 {
        return Err(InputError::Invalid {
            field: "speed_kmh".into(),
            reason: format!(
                "{v_kmh} km/h is outside the calibrated {}–{} km/h",
                speeds.0, speeds.1
            ),
        }
        .into());
    }
    let (l0, l1) = FLAT_RANGE_MM;
    let f = |l: f64| model(l) - measured;
    let n = 1000;
    let mut roots = Vec::new();
    let mut prev = (l0, f(l0));
    for i in 1..=n {
        let l = l0 + (l1 - l0) * i as f64 / n as f64;
        let cur = (l, f(l));
        if prev.1 == 0.0 {
            roots.push(prev.0);
        } else if prev.1 * cur.1 < 0.0 {
            let (mut a, mut b) = (prev.0, cur.0);
            for _ in 0..60 {
                let m = 0.5 * (a + b);
                if f(a) * f(m) <= 0.0 {
                    b = m
                } else {
                    a = m
                }
            }
            roots.push(0.5 * (a + b));
        }
        prev = cur;
    }
    if prev.1 == 0.0 {
        roots.push(l1);
    }
    if let Some(&l) = roots.first() {
        return Ok(Estimate {
            flat_length_mm: l,
            ambiguous: roots.len() > 1,
            roots_mm: roots,
            bound: None,
        });
    }
    // No root: the measurement lies wholly below or above the model over the range.
    let (length, bound) = if measured < model(l0) {
        (l0, Bound::AtMost)
    } else {
        (l1, Bound::AtLeast)
    };
    Ok(Estimate {
        flat_length_mm: length,
        roots_mm: Vec::new(),
        ambiguous: false,
        bound: Some(bound),
    })
}
