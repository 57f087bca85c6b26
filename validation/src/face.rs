//! The faces of the model every case is evaluated with: the thesis' procedure, the recommended model,
//! and the converged numerics with the printed rail shear modulus (the evidence for erratum T11).
use railfmu::input::scenario::{PresetOr, Scenario, Settings};
use serde::Serialize;

/// Rail shear modulus printed in Tables 4.1 / 7.2 (Pa): a likely typo (T11).
pub const PRINTED_SHEAR_MODULUS_PA: f64 = 8.1e9;
pub use railfmu::input::scenario::STEEL_SHEAR_MODULUS_PA;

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

    /// `sc` run with this face: its settings (the recommended settings bring steel's G themselves,
    /// `Numerics::track`) and, for the printed-G face, the printed rail shear modulus.
    pub fn apply(self, sc: &Scenario) -> Scenario {
        let mut sc = sc.clone();
        sc.settings = self.settings();
        if self == Face::PrintedG {
            set_shear_modulus(&mut sc, PRINTED_SHEAR_MODULUS_PA);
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
