//! `MemsAccelerometer`: the dynamic MEMS sensor of `railfmu::mems` as an FMI 3.0 Co-Simulation FMU.
#![allow(non_snake_case)]
pub mod model;
pub use model::Mems;
railfmu_fmi3::export_fmi3!(Mems);
#[cfg(test)]
mod step_accuracy;

#[cfg(test)]
mod tests {
    /// The committed XML is what the variable table generates.
    #[test]
    fn committed_model_description_is_current() {
        railfmu_fmu_table::check_committed_xml::<super::Mems>(env!("CARGO_MANIFEST_DIR")).unwrap();
    }

    /// The reference result: at 35 m/s (126 km/h), a 50 g, 1 ms half-sine strike once per revolution
    /// from t = 10 ms, sampled at h = 1e-4 s (the largest step), 0.13 s (the first two windows close);
    /// matches the committed `MemsAccelerometer_ref.csv` (`UPDATE_REF=1` rewrites it). Its `accel_m_s2`
    /// and `speed_m_s` columns are the inputs, so another master can replay it.
    #[test]
    fn reference_result() {
        use railfmu::input::units::STANDARD_GRAVITY_M_S2 as G;
        use railfmu_fmi3::Slave;
        use std::f64::consts::PI;
        let (speed, h, steps) = (35.0, 1e-4, 1300);
        let rev = 2.0 * PI * 0.475 / speed;
        let accel = |t: f64| {
            let s = (t - 0.01).rem_euclid(rev);
            if s < 1e-3 {
                50.0 * G * (PI * s / 1e-3).sin()
            } else {
                0.0
            }
        };
        let mut m = <super::Mems as Slave>::new();
        m.set_f64(8, speed).unwrap();
        m.initialize(0.0).unwrap();
        let cols = [
            ("accel_m_s2", 2),
            ("speed_m_s", 8),
            ("output_v", 6),
            ("peak_accel_g", 12),
            ("velocity_change_m_s", 15),
            ("flat_length_estimate_mm", 13),
        ];
        let names: Vec<&str> = cols.iter().map(|c| c.0).collect();
        let mut csv = format!("time,{},flat_length_estimate_status\n", names.join(","));
        for k in 0..=steps {
            let t = k as f64 * h;
            if k > 0 {
                m.step(t - h, h).unwrap();
            }
            // The input at this communication point, as a master sets it before the next step.
            m.set_f64(2, accel(t)).unwrap();
            csv += &format!("{t:.4}");
            for (_, vr) in cols {
                csv += &format!(",{:.6e}", m.get_f64(vr).unwrap());
            }
            csv += &format!(",{}\n", m.get_i64(16).unwrap());
        }
        railfmu_fmi3::conformance::check_reference_csv(
            env!("CARGO_MANIFEST_DIR"),
            "MemsAccelerometer_ref.csv",
            &csv,
        );
        let last: Vec<f64> = csv
            .lines()
            .last()
            .unwrap()
            .split(',')
            .map(|x| x.parse().unwrap())
            .collect();
        assert_eq!(last[7], 4.0, "an estimate: {last:?}");
    }
}

/// The exported C functions called through their C signatures, as a master would.
#[cfg(test)]
mod abi {
    use super::fmi3_exports::*;
    use railfmu_fmi3::sys::*;
    use std::ffi::CString;
    use std::ptr::{null, null_mut};

    fn instantiate(token: &str) -> fmi3Instance {
        let (name, tok) = (CString::new("mems").unwrap(), CString::new(token).unwrap());
        unsafe {
            fmi3InstantiateCoSimulation(
                name.as_ptr(),
                tok.as_ptr(),
                null(),
                0,
                0,
                0,
                0,
                null(),
                0,
                null_mut(),
                None,
                None,
            )
        }
    }

    fn step(i: fmi3Instance, t: f64, h: f64) -> fmi3Status {
        let (mut a, mut b, mut c, mut d) = (false, false, false, 0.0);
        unsafe { fmi3DoStep(i, t, h, 0, &mut a, &mut b, &mut c, &mut d) }
    }

    fn set(i: fmi3Instance, vr: u32, v: f64) -> fmi3Status {
        unsafe { fmi3SetFloat64(i, &vr, 1, &v, 1) }
    }

    fn get(i: fmi3Instance, vr: u32) -> f64 {
        let mut v = f64::NAN;
        assert_eq!(
            unsafe { fmi3GetFloat64(i, &vr, 1, &mut v, 1) },
            fmi3Status_fmi3OK
        );
        v
    }

    #[test]
    fn conformance() {
        railfmu_fmi3::conformance::check::<super::Mems>(&|_| {}, 1e-5);
    }

    /// Feature windows and the indicator of each load: a one-cycle sine pulse per revolution whose height
    /// is the committed calibration's peak, and whose positive lobe integrates to the calibration's
    /// velocity change, for a 60 mm flat at 80 km/h, is read back as about 60 mm.
    #[test]
    fn indicator_outputs_estimate_the_flat() {
        use railfmu::indicator::{Feature, LoadCase};
        let fits = railfmu::indicator::Fits::committed().unwrap();
        for (load, full_load) in [(LoadCase::Full, true), (LoadCase::Empty, false)] {
            let a_g = fits.get(Feature::PeakAccel, load).value(80.0, 60.0);
            let dv = fits.get(Feature::VelocityChange, load).value(80.0, 60.0);
            // Velocity pulse dv·sin⁴(πt/T): smooth (no ringing of the Q = 35 sensor), peak-to-peak dv,
            // peak acceleration (4π/T) max(sin³x cos x) = 4.0818 dv/T.
            let pulse_s = 4.0818 * dv / (a_g * 9.80665);
            let i = instantiate(<super::Mems as railfmu_fmi3::Slave>::INFO.instantiation_token);
            assert_eq!(
                unsafe { fmi3SetBoolean(i, &10, 1, &full_load, 1) },
                fmi3Status_fmi3OK
            );
            unsafe {
                assert_eq!(
                    fmi3EnterInitializationMode(i, 0, 0.0, 0.0, 0, 0.0),
                    fmi3Status_fmi3OK
                );
                assert_eq!(fmi3ExitInitializationMode(i), fmi3Status_fmi3OK);
            }
            let (v, h) = (80.0 / 3.6, 1e-5);
            assert_eq!(set(i, 8, v), fmi3Status_fmi3OK);
            let rev = 2.0 * std::f64::consts::PI * 0.475 / v;
            let n = (2.5 * rev / h) as usize;
            for k in 0..n {
                let phase = (k as f64 * h) % rev;
                let x = std::f64::consts::PI * phase / pulse_s;
                let a = if phase < pulse_s {
                    4.0 * std::f64::consts::PI * dv / pulse_s * x.sin().powi(3) * x.cos()
                } else {
                    0.0
                };
                assert_eq!(set(i, 2, a), fmi3Status_fmi3OK);
                assert_eq!(step(i, k as f64 * h, h), fmi3Status_fmi3OK);
            }
            let (peak, est, dv_out) = (get(i, 12), get(i, 13), get(i, 15));
            assert!(
                (peak / a_g - 1.0).abs() < 0.05,
                "peak-hold {peak} g vs pulse {a_g} g"
            );
            assert!(
                (dv_out / dv - 1.0).abs() < 0.05,
                "velocity change {dv_out} m/s vs pulse {dv} m/s"
            );
            assert!((est - 60.0).abs() < 5.0, "{load:?}: estimate {est} mm");
            let mut alarm = false;
            assert_eq!(
                unsafe { fmi3GetBoolean(i, &14, 1, &mut alarm, 1) },
                fmi3Status_fmi3OK
            );
            assert!(alarm, "60 mm exceeds the AAR 50.8 mm default");
            let mut status = 0i64;
            assert_eq!(
                unsafe { fmi3GetInt64(i, &16, 1, &mut status, 1) },
                fmi3Status_fmi3OK
            );
            assert_eq!(status, 4, "an estimate inside the calibrated range");
            unsafe { fmi3FreeInstance(i) };
        }
    }
}
