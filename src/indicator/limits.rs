//! Wheel-removal limits for flat length (AAR, Transport Canada, Swedish).
use crate::error::{InputError, Result};
use serde::Serialize;

/// A wheel-removal limit for a single flat.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct RemovalLimit {
    pub name: &'static str,
    pub length_mm: f64,
    pub source: &'static str,
}

/// Removal limits quoted in sec. 6.2.
pub const REMOVAL_LIMITS: [RemovalLimit; 3] = [
    RemovalLimit { name: "aar", length_mm: 50.8, source: "AAR Field Manual of the Interchange Rules, Rule 41: single flat 2 in (50.8 mm) [thesis ref. 144]" },
    RemovalLimit { name: "transport-canada", length_mm: 63.5, source: "Transport Canada Railway Freight Car Inspection and Safety Rules: slid flat > 2.5 in (63.5 mm) [thesis ref. 145]" },
    RemovalLimit { name: "swedish", length_mm: 40.0, source: "Swedish railway condemning limit 40 mm / 0.35 mm deep [thesis ref. 17]" },
];

/// Looks up a removal limit by name.
pub fn removal_limit(name: &str) -> Result<RemovalLimit, InputError> {
    REMOVAL_LIMITS
        .iter()
        .copied()
        .find(|l| l.name == name)
        .ok_or_else(|| InputError::Invalid {
            field: "limit".into(),
            reason: format!("unknown limit `{name}`; known: aar, transport-canada, swedish"),
        })
}
