//! The committed indicator calibration (`validation/indicator/`): the fit is reproducible and current,
//! and the round trip simulated (v, L_f) → peak → estimated L_f has the accuracy the README states.
use railfmu::indicator::{Fit, LoadCase, Sample};
use railfmu::model::Model;
use railfmu::scenario::Scenario;
use railfmu::simulate::run;
use rayon::prelude::*;

fn dir() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("validation/indicator")
}

fn samples(load_kn: f64) -> Vec<Sample> {
    let text = std::fs::read_to_string(dir().join("sweep.csv")).unwrap();
    let mut lines = text.lines();
    let h: Vec<&str> = lines.next().unwrap().split(',').collect();
    let c = |n: &str| h.iter().position(|x| *x == n).unwrap();
    let (iv, il, ip, ia) = (
        c("speed_kmh"),
        c("flat_length_mm"),
        c("load_kn"),
        c("peak_wheel_accel_g"),
    );
    lines
        .map(|l| l.split(',').collect::<Vec<_>>())
        .filter(|f| f[ip].parse::<f64>().unwrap() == load_kn)
        .map(|f| Sample {
            speed_kmh: f[iv].parse().unwrap(),
            flat_length_mm: f[il].parse().unwrap(),
            peak_accel_g: f[ia].parse().unwrap(),
        })
        .collect()
}

fn committed(load: &str) -> Fit {
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir().join("fit.json")).unwrap()).unwrap();
    serde_json::from_value(v[load].clone()).unwrap()
}

#[test]
fn committed_fit_is_reproducible_and_current() {
    for (load, kn, key) in [
        (LoadCase::Full, 103.0, "full"),
        (LoadCase::Empty, 5.0, "empty"),
    ] {
        let fresh = Fit::calibrate(load, &samples(kn)).unwrap();
        let old = committed(key);
        for (a, b) in fresh.coefficients.iter().zip(&old.coefficients) {
            assert!(
                (a - b).abs() <= 1e-9 * a.abs().max(1e-12),
                "{key}: {a} vs {b}: rerun `railfmu indicator fit validation/indicator`"
            );
        }
    }
}

/// Share of estimates within 5 mm, and the share with no root, over (v, L_f, peak) points at v ≥ 60 km/h.
fn accuracy(fit: &Fit, points: &[(f64, f64, f64)]) -> (f64, f64) {
    let pts: Vec<_> = points.iter().filter(|p| p.0 >= 60.0).collect();
    let (mut ok, mut none) = (0, 0);
    for &&(v, l, a) in &pts {
        match fit.estimate(a, v) {
            Ok(e) if (e.flat_length_mm - l).abs() <= 5.0 => ok += 1,
            Ok(_) => {}
            Err(_) => none += 1,
        }
    }
    (ok as f64 / pts.len() as f64, none as f64 / pts.len() as f64)
}

fn simulate(v: f64, l: f64, kn: f64) -> f64 {
    let text = format!("vehicle = \"freight\"\ntrack = \"thesis-4.3\"\nspeed_kmh = {v}\nstatic_wheel_load_kn = {kn}\n[[flat]]\nwheel = \"1L\"\nlength_mm = {l}\n");
    let (cfg, opts) = Scenario::from_toml(&text, "off-grid")
        .unwrap()
        .build()
        .unwrap();
    run(&mut Model::new(cfg), &opts)
        .unwrap()
        .summary
        .peak_wheel_accel_g["1L"]
}

#[test]
fn round_trip_accuracy_is_as_documented() {
    // Thresholds a little under the measured 43 % / 55 % (full) and 81 % / 100 % (empty), see the README.
    for (kn, key, on_grid_min, off_grid_min) in
        [(103.0, "full", 0.40, 0.50), (5.0, "empty", 0.75, 0.90)]
    {
        let fit = committed(key);
        let grid: Vec<(f64, f64, f64)> = samples(kn)
            .iter()
            .map(|s| (s.speed_kmh, s.flat_length_mm, s.peak_accel_g))
            .collect();
        let off: Vec<(f64, f64)> = (0..20)
            .map(|i| (63.0 + 3.7 * i as f64, 33.0 + (i as f64 * 7.3) % 45.0))
            .collect();
        let off: Vec<(f64, f64, f64)> = off
            .par_iter()
            .map(|&(v, l)| (v, l, simulate(v, l, kn)))
            .collect();
        let (g, gn) = accuracy(&fit, &grid);
        let (o, on) = accuracy(&fit, &off);
        eprintln!("{key}: within 5 mm on the grid {:.0} % (no root {:.0} %), off the grid {:.0} % (no root {:.0} %)", 100.0 * g, 100.0 * gn, 100.0 * o, 100.0 * on);
        assert!(
            g >= on_grid_min && o >= off_grid_min,
            "{key}: accuracy fell below the README's statement"
        );
    }
}
