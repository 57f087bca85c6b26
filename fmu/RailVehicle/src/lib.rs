//! `RailVehicle`: the 17-DOF car with any number of wheel flats as an FMI 3.0 Co-Simulation FMU,
//! coupled with RailTrack through the contact interface of `fmu/INTERFACE.md` (shipped in the FMU's
//! `documentation/`). [`model`] is the model, [`variables`] its one variable table.
#![allow(non_snake_case)]
pub mod model;
pub mod variables;

use model::Vehicle;
use railfmu_fmi3::bytes::{Reader, Writer};
use railfmu_fmi3::{Info, Result, Slave};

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

    railfmu_fmu_table::table_slave_access!(variables::rows);
    fn new() -> Self {
        let mut v = Vehicle::new();
        variables::rows().apply_input_starts(&mut v);
        Self(v)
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

    /// The reference result: a short default run (the FMU alone, inputs at their start values: the
    /// rest loads) matches the committed `RailVehicle_ref.csv` (`UPDATE_REF=1` rewrites it).
    #[test]
    fn reference_result() {
        use railfmu_fmi3::Slave;
        let rows = super::variables::rows();
        let mut v = <RailVehicle as Slave>::new();
        v.initialize(0.0).unwrap();
        let cols = ["z_1L_m", "axlebox_accel_1L_m_s2", "car_bounce_m"];
        let vrs: Vec<u32> = cols.iter().map(|c| rows.vr(c).unwrap()).collect();
        let mut csv = format!("time,{}\n", cols.join(","));
        let h = 1e-4;
        for s in 0..=100 {
            let t = s as f64 * h;
            if s > 0 {
                v.step(t - h, h).unwrap();
            }
            csv += &format!("{t:.4}");
            for &r in &vrs {
                csv += &format!(",{:.6e}", v.get_f64(r).unwrap());
            }
            csv.push('\n');
        }
        railfmu_fmi3::conformance::check_reference_csv(
            env!("CARGO_MANIFEST_DIR"),
            "RailVehicle_ref.csv",
            &csv,
        );
    }
}
