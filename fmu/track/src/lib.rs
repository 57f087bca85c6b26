//! `RailTrack`: the two-rail track with the Hertz contact as an FMI 3.0 Co-Simulation FMU.
#![allow(non_snake_case)]
pub use railfmu_rail_fmus::Track;
railfmu_fmi3::export_fmi3!(Track);

#[cfg(test)]
mod tests {
    /// The committed XML is what the variable table generates.
    #[test]
    fn committed_model_description_is_current() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../modelDescription/RailTrack.xml");
        railfmu_fmi3::xml::check_committed(
            &path,
            &railfmu_fmi3::xml::model_description::<super::Track>(),
        )
        .unwrap();
    }

    /// Puts the freight car's wheelsets on the track around x = 30 m.
    fn place_wheels(i: railfmu_fmi3::sys::fmi3Instance) {
        for (k, x) in [36.43, 36.43, 33.93, 33.93, 26.07, 26.07, 23.57, 23.57]
            .iter()
            .enumerate()
        {
            let vr = 100 + k as u32;
            assert_eq!(
                unsafe { super::fmi3_exports::fmi3SetFloat64(i, &vr, 1, x, 1) },
                railfmu_fmi3::sys::fmi3Status_fmi3OK
            );
        }
    }

    #[test]
    fn conformance() {
        railfmu_fmi3::conformance::check::<super::Track>(&place_wheels, 2e-5);
    }
}
