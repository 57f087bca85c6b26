//! Chapter 7 cases: the accelerometer design numbers.
use super::{Case, Compute, Quantity};
use crate::face::Face;
use railfmu::error::Result;
use railfmu::mems::MemsParams;

pub fn case() -> Case {
    let q = Quantity::value;
    Case {
        name: "mems-design",
        source: "Sec. 7.4-7.6, Table 7.3, eq. 7.4-7.17",
        compute: Compute::Direct(design),
        tolerance_pct: 1.0,
        quantities: vec![
            q("total spring constant 2K_c", "N/m", 1.1545, 0, "eq. 7.4 with E = 120 GPa, the modulus that reproduces it (M1)"),
            q("proof mass", "kg", 2.924e-10, 1, "plate + 104 fingers from Table 7.3; the printed value is 2K_c/ω₀² at exactly 10 kHz (M2)"),
            q("central plate mass", "kg", 1.2167e-10, 2, "624 × 42.11 × 2 µm³ × 2330 kg/m³ = 1.2245e-10: printed product off by 0.6 % (M2)"),
            q("finger mass (104)", "kg", 1.7077e-10, 3, "104 × 2 × 176 × 2 µm³ × 2330 kg/m³ = 1.7059e-10 (M2)"),
            q("resonance", "Hz", 10e3, 4, "eq. 7.5 with 2K_c and the geometric mass"),
            q("displacement at 50 g", "m", 1.242e-7, 5, "eq. 7.10 with 2K_c (the printed F = K_c x would double it: M5)"),
            q("displacement at 150 g", "m", 3.73e-7, 6, "eq. 7.10 with 2K_c"),
            q("sensing capacitance (80 fingers)", "F", 100e-15, 7, "eq. 7.6, one overlap per finger"),
            q("self-test voltage at 50 g", "V", 4.37, 8, "eq. 7.9 on the 24 self-test fingers, force = m·a"),
            q("self-test voltage at 150 g", "V", 7.58, 9, "eq. 7.9 as above"),
            q("pull-in voltage", "V", 33.1, 10, "eq. 7.16: thesis settings = area of ONE finger (the reading that gives 33.1 V); converged = the 24 self-test fingers that carry the voltage, 6.76 V < 7.58 V: the 150 g self-test would pull in (M3)"),
            q("sensitivity", "V/g", 7.2e-3, 11, "eq. 7.17 at V_s = 5 V; the supply is not printed, 7.2 mV/g implies V_s = 5.78 V (M4)"),
            q("output at 50 g", "V", 0.36, 12, "eq. 7.15 at V_s = 5 V (M4)"),
            q("max stress at 150 g", "Pa", 9.87e6, 13, "thesis: COMSOL at the anchor; ours: guided-end beam theory at the spring roots, no stress concentration (M6)"),
            q("COMSOL displacement at 50 g", "m", 1.26e-7, 5, "FE value of the thesis vs our eq. 7.10: the thesis quotes 1.5 %"),
            q("COMSOL displacement at 150 g", "m", 3.76e-7, 6, "FE value of the thesis vs our eq. 7.10: the thesis quotes ~1 %"),
        ],
    }
}

fn design(face: Face) -> Result<Vec<f64>> {
    let d = MemsParams::default().design()?;
    let pull_in = if face == Face::Thesis {
        d.pull_in_voltage_one_finger_v
    } else {
        d.pull_in_voltage_v
    };
    Ok(vec![
        d.spring_constant_total_n_m,
        d.proof_mass_kg,
        d.plate_mass_kg,
        d.fingers_mass_kg,
        d.resonance_hz,
        d.displacement_50g_m,
        d.displacement_150g_m,
        d.capacitance_f,
        d.selftest_voltage_50g_v,
        d.selftest_voltage_150g_v,
        pull_in,
        d.sensitivity_v_per_g,
        d.output_50g_v,
        d.spring_stress_150g_pa,
    ])
}
