//! The recommended (converged) settings against the K → ∞, dt → 0 values of the same model (steel's
//! rail shear modulus, full rotary inertia): impact factor and peak acceleration of the flat wheel
//! within 1 % for the Sun–Dhanasekar linear and nonlinear cases and sec. 4.3.
//!
//! The reference values were computed by brute force with this code: each case's scenario at thesis
//! settings with `[track] rail_shear_modulus_pa = 8.1e10` and `modes`, `dt_s` overridden (so no static
//! correction and every rotation mode dynamic), at K = 1600, 3200 and 6400 modes per rail with dt = 5e-6, 2.5e-6 and 1.25e-6 s (ω_max·dt ≈ 2.16; halving dt at 1600 modes
//! moves nothing beyond 0.01 %). The error decays like 1/K (successive differences halve: ratio 2.0–2.5),
//! so the value at K → ∞ is the Richardson extrapolation 2·X(6400) − X(3200):
//!
//! | case | quantity | 1600 | 3200 | 6400 | K → ∞ |
//! |---|---|---|---|---|---|
//! | sun-dhanasekar/nonlinear | impact factor | 3.95875 | 3.93904 | 3.92938 | 3.91972 |
//! | sun-dhanasekar/nonlinear | peak accel 1L (g) | 43.3276 | 43.0583 | 42.9267 | 42.7951 |
//! | sun-dhanasekar/linear | impact factor | 3.62208 | 3.60901 | 3.60265 | 3.59629 |
//! | sun-dhanasekar/linear | peak accel 1L (g) | 49.1333 | 48.8779 | 48.7514 | 48.6249 |
//! | single-flat-100kmh | impact factor | 1.51010 | 1.50738 | 1.50628 | 1.50518 |
//! | single-flat-100kmh | peak accel 1L (g) | 23.8036 | 23.7991 | 23.7936 | 23.7881 |
use railfmu::input::scenario::Settings;
use validation::cases::{registry, run_case};

/// (case, impact factor, peak acceleration of the flat wheel in g) at K → ∞.
const REFERENCE: [(&str, f64, f64); 3] = [
    ("sun-dhanasekar/nonlinear", 3.91972, 42.7951),
    ("sun-dhanasekar/linear", 3.59629, 48.6249),
    ("single-flat-100kmh", 1.50518, 23.7881),
];

#[test]
fn converged_settings_are_within_one_percent_of_the_extrapolated_values() {
    let cases = registry();
    let mut failures = Vec::new();
    for (name, if_ref, acc_ref) in REFERENCE {
        let case = cases
            .iter()
            .find(|c| c.name == name)
            .expect("built-in case");
        let r = run_case(case, Settings::Converged).expect("converged run");
        let s = &r.summary;
        let acc = s.peak_wheel_accel_g[&s.defective_wheel];
        for (what, ours, reference) in [
            ("impact factor", s.impact_factor, if_ref),
            ("peak wheel accel (g)", acc, acc_ref),
        ] {
            let err = 100.0 * (ours / reference - 1.0);
            println!("{name}: {what} {ours:.5} vs K → ∞ {reference:.5}: {err:+.2} %");
            if err.abs() > 1.0 {
                failures.push(format!("{name} {what}: {err:+.2} %"));
            }
        }
    }
    assert!(failures.is_empty(), "beyond 1 %: {failures:?}");
}
