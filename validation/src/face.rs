//! The faces of the model every case is evaluated with: the thesis' procedure, the recommended model,
//! and the converged numerics with the printed rail shear modulus (the evidence for erratum T11).
use railfmu::input::scenario::{PresetOr, Scenario, Settings};
use serde::Serialize;

/// Rail shear modulus printed in Tables 4.1 / 7.2 (Pa): a likely typo (T11).
pub const PRINTED_SHEAR_MODULUS_PA: f64 = 8.1e9;
/// Steel's rail shear modulus (Pa), used by the recommended model (erratum T11).
pub const STEEL_SHEAR_MODULUS_PA: f64 = 8.1e10;

/// One face of the model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Face {
    /// `settings = "thesis"`: 100 modes, the thesis' step, the printed G and readings.
    Thesis,
    /// The default scenario: `Settings::Converged` with steel's G.
    Recommended,
    /// `Settings::Converged` with the printed G = 8.1e9 Pa (T11).
    PrintedG,
}

impl Face {
    pub const ALL: [Face; 3] = [Face::Thesis, Face::Recommended, Face::PrintedG];

    /// The numerical settings of this face.
    pub fn settings(self) -> Settings {
        match self {
            Face::Thesis => Settings::Thesis,
            Face::Recommended | Face::PrintedG => Settings::Converged,
        }
    }

    /// Short name (snapshot and file names).
    pub fn tag(self) -> &'static str {
        match self {
            Face::Thesis => "thesis",
            Face::Recommended => "recommended",
            Face::PrintedG => "printed_g",
        }
    }

    /// Column heading in the report.
    pub fn heading(self) -> &'static str {
        match self {
            Face::Thesis => "ours (thesis settings)",
            Face::Recommended => "ours (recommended)",
            Face::PrintedG => "converged, printed G",
        }
    }

    /// `sc` run with this face: its settings and, for the converged faces, the rail shear modulus.
    pub fn apply(self, sc: &Scenario) -> Scenario {
        let mut sc = sc.clone();
        sc.settings = self.settings();
        match self {
            Face::Thesis => {}
            Face::Recommended => {
                set_shear_modulus(&mut sc, STEEL_SHEAR_MODULUS_PA);
                interim_step(&mut sc);
            }
            Face::PrintedG => set_shear_modulus(&mut sc, PRINTED_SHEAR_MODULUS_PA),
        }
        sc
    }
}

/// Sets the rail shear modulus of `sc`'s track explicitly (a `[track]` table over its preset).
pub fn set_shear_modulus(sc: &mut Scenario, g_pa: f64) {
    let mut t = match &sc.track {
        PresetOr::Table(t) => t.clone(),
        PresetOr::Name(n) => {
            let mut t = toml::Table::new();
            t.insert("preset".into(), toml::Value::String(n.clone()));
            t
        }
    };
    t.insert("rail_shear_modulus_pa".into(), toml::Value::Float(g_pa));
    sc.track = PresetOr::Table(t);
}

/// The pre-issue-14 converged numerics (1600 modes, dt 2e-5 s, rotation condensed above 5 kHz) are
/// unstable with steel's G (the highest retained mode needs dt ≤ 1.53e-5 s); while
/// `Settings::Converged` is that configuration the recommended face runs it at dt 1.5e-5 s. Any
/// other `Settings::Converged` (issue 14 item 4) is used as it is.
fn interim_step(sc: &mut Scenario) {
    if Settings::Converged.numerics() == (1600, 2e-5, Some(5_000.0)) && sc.dt_s.is_none() {
        sc.dt_s = Some(1.5e-5);
    }
}
