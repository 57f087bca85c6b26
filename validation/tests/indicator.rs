//! The committed indicator calibration (`validation/indicator/`): the shipped fit (recommended model)
//! and the thesis-settings fit are reproducible from their sweeps, and the round trip simulated with
//! the recommended model (v, L_f) → feature → estimated L_f has the accuracy the README states.
use railfmu::coupled::model::Model;
use railfmu::coupled::simulate::run;
use railfmu::indicator::{Feature, Fit, Fits, LoadCase, Sample};
use railfmu::input::scenario::Scenario;
use rayon::prelude::*;
use validation::evidence::{committed_samples, thesis_fits};
use validation::face::Face;

/// The samples of the shipped calibration's sweep.
fn samples(feature: Feature, load: LoadCase) -> Vec<Sample> {
    committed_samples(0, feature)
        .unwrap()
        .for_load(load)
        .to_vec()
}

fn committed() -> Fits {
    Fits::committed().unwrap()
}

const LOADS: [(LoadCase, f64); 2] = [(LoadCase::Full, 103.0), (LoadCase::Empty, 5.0)];

#[test]
fn committed_fits_are_reproducible_and_current() {
    for (fits, sweep, how) in [
        (committed(), 0, "`railfmu indicator calibrate validation/indicator/calibration.toml --out validation/indicator --fit-out src/indicator/fit.json`"),
        (thesis_fits().unwrap(), 1, "calibration-thesis.toml (fit-thesis.json)"),
    ] {
        for feature in Feature::ALL {
            for (load, _) in LOADS {
                let data = committed_samples(sweep, feature).unwrap();
                let fresh = Fit::calibrate(feature, load, data.for_load(load)).unwrap();
                for (a, b) in fresh
                    .coefficients
                    .iter()
                    .zip(&fits.get(feature, load).coefficients)
                {
                    assert!((a - b).abs() <= 1e-9 * a.abs().max(1e-12), "{feature:?} {load:?}: {a} vs {b}: rerun {how}");
                }
            }
        }
    }
}

/// Both features ([`Feature::ALL`] order) of one run of the recommended model.
fn simulate(v: f64, l: f64, kn: f64) -> [f64; 2] {
    let text = format!("vehicle = \"freight\"\ntrack = \"thesis-4.3\"\nspeed_kmh = {v}\nstatic_wheel_load_kn = {kn}\n[[flat]]\nwheel = \"1L\"\nlength_mm = {l}\n");
    let sc = Scenario::from_toml(&text, "off-grid").unwrap();
    let (cfg, opts) = Face::Recommended.apply(&sc).build().unwrap();
    let s = run(&mut Model::new(cfg), &opts).unwrap().summary;
    [
        s.peak_wheel_accel_g["1L"],
        s.wheel_velocity_change_m_s["1L"],
    ]
}

/// Round trip on the calibration grid and on 20 simulated off-grid points (v ≥ 60 km/h). The
/// recommended feature of each load meets the 5 mm target on every point; the other is held to a
/// little under its measured share (README).
#[test]
fn round_trip_accuracy_is_as_documented() {
    let fits = committed();
    let minimum = |feature, load| match (feature, load) {
        (Feature::PeakAccel, LoadCase::Full) => (0.9, 0.95),
        (Feature::PeakAccel, LoadCase::Empty) => (0.95, 1.0),
        (Feature::VelocityChange, LoadCase::Full) => (0.95, 1.0),
        (Feature::VelocityChange, LoadCase::Empty) => (0.5, 0.35),
    };
    let off: Vec<(f64, f64)> = (0..20)
        .map(|i| (63.0 + 3.7 * i as f64, 33.0 + (i as f64 * 7.3) % 45.0))
        .collect();
    let mut failures = Vec::new();
    for (load, kn) in LOADS {
        let off_values: Vec<[f64; 2]> = off.par_iter().map(|&(v, l)| simulate(v, l, kn)).collect();
        for (k, feature) in Feature::ALL.into_iter().enumerate() {
            let fit = fits.get(feature, load);
            let off_grid: Vec<Sample> = off
                .iter()
                .zip(&off_values)
                .map(|(&(v, l), x)| Sample {
                    speed_kmh: v,
                    flat_length_mm: l,
                    value: x[k],
                })
                .collect();
            let (g, o) = (
                fit.round_trip(&samples(feature, load)).unwrap(),
                fit.round_trip(&off_grid).unwrap(),
            );
            eprintln!(
                "{feature:?} {load:?}: within 5 mm on the grid {:.0} % (beyond the range {:.0} %), off the grid {:.0} % (beyond {:.0} %)",
                100.0 * g.within_5mm,
                100.0 * g.beyond_range,
                100.0 * o.within_5mm,
                100.0 * o.beyond_range
            );
            let (gmin, omin) = minimum(feature, load);
            if g.within_5mm < gmin || o.within_5mm < omin {
                failures.push(format!("{feature:?} {load:?}"));
            }
            if feature == load.recommended_feature() {
                assert!(
                    g.within_5mm >= 0.95 && o.within_5mm >= 0.95,
                    "{load:?}: the recommended indicator lost its accuracy"
                );
            }
        }
    }
    assert!(
        failures.is_empty(),
        "accuracy fell below the README's statement: {failures:?}"
    );
}
