//! `RailVehicle`: the 17-DOF car with any number of wheel flats as an FMI 3.0 Co-Simulation FMU,
//! coupled with RailTrack through the contact interface of `fmu/INTERFACE.md` (shipped in the FMU's
//! `documentation/`). [`model`] is the model, [`variables`] its one variable table.
#![allow(non_snake_case)]
pub mod model;
pub mod variables;

use model::Vehicle;
use railfmu_fmi3::bytes::{Reader, Writer};
use railfmu_fmi3::{Info, Result, Slave, Var};

/// The FMU: the model behind the variable table.
#[derive(Clone)]
pub struct RailVehicle(pub Vehicle);

impl Slave for RailVehicle {
    const INFO: Info = Info {
        model_identifier: "RailVehicle",
        instantiation_token: "{0b6f8a3e-2c1d-4e5f-9a7b-3c4d5e6f7a82}",
        description: "17-DOF freight car with any number of wheel flats (thesis 3.2, 3.4); couples to RailTrack through the contact-point displacement, its free acceleration and mobility, and the contact force. Contract: documentation/INTERFACE.md",
        stop_time_s: 0.02,
        step_s: 1e-4,
    };

    fn variables() -> &'static [Var] {
        variables::rows().vars()
    }
    fn new() -> Self {
        let mut v = Vehicle::new();
        variables::rows().apply_input_starts(&mut v);
        Self(v)
    }
    fn get_f64(&self, vr: u32) -> Result<f64> {
        variables::rows().get_f64(&self.0, vr)
    }
    fn set_f64(&mut self, vr: u32, v: f64) -> Result<()> {
        variables::rows().set_f64(&mut self.0, vr, v)
    }
    fn get_i64(&self, vr: u32) -> Result<i64> {
        variables::rows().get_i64(&self.0, vr)
    }
    fn set_i64(&mut self, vr: u32, v: i64) -> Result<()> {
        variables::rows().set_i64(&mut self.0, vr, v)
    }
    fn get_bool(&self, vr: u32) -> Result<bool> {
        variables::rows().get_bool(&self.0, vr)
    }
    fn set_bool(&mut self, vr: u32, v: bool) -> Result<()> {
        variables::rows().set_bool(&mut self.0, vr, v)
    }
    fn outputs_in_initialization(&mut self, start: f64) -> Result<()> {
        self.0.outputs_in_initialization(start)
    }
    fn initialize(&mut self, start: f64) -> Result<()> {
        self.0.initialize(start)
    }
    fn step(&mut self, t: f64, h: f64) -> Result<()> {
        self.0.step(t, h)
    }
    fn save(&self, out: &mut Vec<u8>) {
        let mut w = Writer(out);
        variables::rows().save(&self.0, &mut w);
        self.0.save_state(&mut w);
    }
    fn load(&mut self, bytes: &[u8]) -> Result<()> {
        let mut r = Reader(bytes);
        variables::rows().load(&mut self.0, &mut r)?;
        self.0.load_state(&mut r)?;
        r.finish()
    }
}

railfmu_fmi3::export_fmi3!(RailVehicle);

#[cfg(test)]
mod tests {
    use super::RailVehicle;

    /// The committed XML is what the variable table generates.
    #[test]
    fn committed_model_description_is_current() {
        railfmu_fmu_table::check_committed_xml::<RailVehicle>(env!("CARGO_MANIFEST_DIR")).unwrap();
    }

    #[test]
    fn conformance() {
        railfmu_fmi3::conformance::check::<RailVehicle>(&|_| {}, 1e-4);
    }
}
