//! `RailTrack`: the two-rail track with the Hertz contact as an FMI 3.0 Co-Simulation FMU.
#![allow(non_snake_case)]
pub use railfmu_rail_fmus::Track;
railfmu_fmi3::export_fmi3!(Track);

#[cfg(test)]
mod tests {
    /// The committed XML is what the variable table generates.
    #[test]
    fn committed_model_description_is_current() {
        let fresh = railfmu_fmi3::xml::model_description::<super::Track>();
        let committed = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../modelDescription/RailTrack.xml")).unwrap_or_default();
        assert!(fresh == committed, "modelDescription/RailTrack.xml is stale: run `cargo xtask fmu`");
    }
}
