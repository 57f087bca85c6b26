//! The committed evidence: the indicator calibration sweeps in `validation/indicator/`.
use railfmu::indicator::{read_sweep, Feature, Fits, LoadSamples};
use railfmu::Result;

/// The committed calibration sweeps (`validation/indicator/`): name, description, CSV text. The first
/// (the recommended model, `calibration.toml`) is the one the shipped calibration
/// `src/indicator/fit.json` is fitted to; the others are the same grid at thesis settings (fitted in
/// `fit-thesis.json`) and in the converged numerics with the printed rail shear modulus (T11, I6).
pub const COMMITTED_SWEEPS: [(&str, &str, &str); 3] = [
    (
        "sweep.csv",
        "recommended model (shipped)",
        include_str!("../indicator/sweep.csv"),
    ),
    (
        "sweep-thesis.csv",
        "thesis settings",
        include_str!("../indicator/sweep-thesis.csv"),
    ),
    (
        "sweep-converged.csv",
        "converged, printed G = 8.1e9 Pa",
        include_str!("../indicator/sweep-converged.csv"),
    ),
];

/// The thesis-settings fit, kept as evidence (`validation/indicator/fit-thesis.json`).
pub fn thesis_fits() -> Result<Fits> {
    Fits::from_json(include_str!("../indicator/fit-thesis.json"))
}

/// The samples of `feature` in the committed sweep `index` of [`COMMITTED_SWEEPS`].
pub fn committed_samples(index: usize, feature: Feature) -> Result<LoadSamples> {
    let (name, _, csv) = COMMITTED_SWEEPS[index];
    read_sweep(csv, name, feature)
}
