//! `RailTrack`: the two-rail track with the Hertz contact of up to eight wheels as an FMI 3.0
//! Co-Simulation FMU, usable with any vehicle through the contact interface of `fmu/INTERFACE.md`
//! (shipped in the FMU's `documentation/`). [`model`] is the model, [`variables`] its one variable
//! table.
#![allow(non_snake_case)]
pub mod model;
pub mod variables;

use model::Track;
use railfmu_fmi3::bytes::{Reader, Writer};
use railfmu_fmi3::{Info, Result, Slave, Value, Var};

/// The FMU: the model behind the variable table.
#[derive(Clone)]
pub struct RailTrack(pub Track);

impl Slave for RailTrack {
    const INFO: Info = Info {
        model_identifier: "RailTrack",
        instantiation_token: "{5d2e7c91-8a4b-4f3e-b6d0-1e2f3a4b5c63}",
        description: "Two Timoshenko rails on discrete pads, sleepers and ballast with the nonlinear Hertz contact of up to eight wheels (thesis 3.3-3.5): inputs per wheel position, contact-point displacement and rate (and optionally its free acceleration and mobility); outputs the step-averaged contact force and the rest z each wheel must send. Contract: documentation/INTERFACE.md",
        stop_time_s: 0.02,
        step_s: 1e-4,
    };

    railfmu_fmu_table::table_slave_access!(variables::rows);
    fn new() -> Self {
        let mut t = Track::new();
        variables::rows().apply_input_starts(&mut t);
        Self(t)
    }
    fn check(&self, var: &Var, value: Value) -> Result<()> {
        let Value::Float64(v) = value else {
            return Ok(());
        };
        if let Some(i) = var
            .name
            .strip_prefix("x_")
            .and_then(|w| railfmu::vehicle::wheel_index(w.trim_end_matches("_m")).ok())
        {
            self.0.check_position(i, v)?;
        }
        Ok(())
    }
    fn outputs_in_initialization(&mut self, _start: f64) -> Result<()> {
        self.0.outputs_in_initialization()
    }
    fn initialize(&mut self, _start: f64) -> Result<()> {
        self.0.initialize()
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

railfmu_fmi3::export_fmi3!(RailTrack);

#[cfg(test)]
mod tests;
