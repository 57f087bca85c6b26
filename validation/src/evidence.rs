//! The committed evidence: the indicator calibration sweeps in `validation/indicator/`.
use railfmu::indicator::{read_sweep, Feature, LoadSamples};
use railfmu::Result;

/// The committed calibration sweeps (`validation/indicator/`): name, description, CSV text. The first
/// (thesis settings) is the one the shipped calibration `src/indicator/fit.json` is fitted to; the others
/// are the same grid in the converged
/// model, with the printed and with steel's rail shear modulus (INTERPRETATIONS T11, I6).
pub const COMMITTED_SWEEPS: [(&str, &str, &str); 3] = [
    (
        "sweep.csv",
        "thesis settings",
        include_str!("../indicator/sweep.csv"),
    ),
    (
        "sweep-converged.csv",
        "converged, printed G = 8.1e9 Pa",
        include_str!("../indicator/sweep-converged.csv"),
    ),
    (
        "sweep-converged-steel.csv",
        "converged, steel G = 8.1e10 Pa",
        include_str!("../indicator/sweep-converged-steel.csv"),
    ),
];

/// The samples of `feature` in the committed calibration sweep of `fit.json`.
pub fn committed_samples(feature: Feature) -> Result<LoadSamples> {
    let (name, _, csv) = COMMITTED_SWEEPS[0];
    read_sweep(csv, name, feature)
}
