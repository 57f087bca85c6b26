//! `RailVehicle`: the 17-DOF car with its wheel flats as an FMI 3.0 Co-Simulation FMU.
#![allow(non_snake_case)]
pub use railfmu_rail_fmus::Vehicle;
railfmu_fmi3::export_fmi3!(Vehicle);

#[cfg(test)]
mod tests {
    /// The committed XML is what the variable table generates.
    #[test]
    fn committed_model_description_is_current() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../modelDescription/RailVehicle.xml");
        railfmu_fmi3::xml::check_committed(
            &path,
            &railfmu_fmi3::xml::model_description::<super::Vehicle>(),
        )
        .unwrap();
    }

    /// Invalid parameters fail initialisation with an error status (and a log line), not a crash.
    #[test]
    fn invalid_parameters_are_refused_at_initialisation() {
        use super::fmi3_exports::*;
        use railfmu_fmi3::sys::*;
        use std::ffi::CString;
        use std::ptr::{null, null_mut};
        let (name, tok) = (
            CString::new("v").unwrap(),
            CString::new(<super::Vehicle as railfmu_fmi3::Slave>::INFO.instantiation_token)
                .unwrap(),
        );
        let car_mass = <super::Vehicle as railfmu_fmi3::Slave>::variables()
            .iter()
            .find(|v| v.name == "car_mass_kg")
            .expect("vehicle table exposed")
            .vr;
        for (vr, v, settable) in [
            (10u32, 5.0, true),
            (car_mass, -76_150.0, true),
            (1, -3.0, false),
            (2, f64::NAN, false),
        ] {
            let i = unsafe {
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
            };
            assert!(!i.is_null());
            let set = unsafe { fmi3SetFloat64(i, &vr, 1, &v, 1) };
            if settable {
                assert_eq!(set, fmi3Status_fmi3OK);
                unsafe {
                    assert_eq!(
                        fmi3EnterInitializationMode(i, 0, 0.0, 0.0, 0, 0.0),
                        fmi3Status_fmi3OK
                    );
                    assert_eq!(
                        fmi3ExitInitializationMode(i),
                        fmi3Status_fmi3Error,
                        "a 5 m flat or a negative mass is refused"
                    );
                }
            } else {
                assert_eq!(
                    set, fmi3Status_fmi3Error,
                    "out of range or NaN: refused at set"
                );
            }
            unsafe { fmi3FreeInstance(i) };
        }
    }

    #[test]
    fn conformance() {
        railfmu_fmi3::conformance::check::<super::Vehicle>(&|_| {}, 2e-5);
    }
}
