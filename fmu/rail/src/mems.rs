//! `MemsAccelerometer`: the dynamic MEMS sensor of `railfmu::mems` for its FMI 3.0 Co-Simulation FMU.
//! Input: axle-box acceleration (m/s²), held over each communication step (the sensor is discretised
//! exactly for a held input, so any step is stable). Outputs: proof-mass displacement, sense
//! capacitances, bridge output voltage, stop contact.
use railfmu::mems::{MemsParams, MemsSensor};
use railfmu_fmi3::{Causality::*, Info, Kind, Slave, Var, Variability::*};

const fn f64v(name: &'static str, vr: u32, causality: railfmu_fmi3::Causality, variability: railfmu_fmi3::Variability, declared_type: &'static str, start: Option<f64>, min: Option<f64>, description: &'static str) -> Var {
    Var { name, vr, causality, variability, kind: Kind::Float64 { declared_type, start, min, max: None }, description }
}

/// The variable table: drives get/set and `modelDescription/MemsAccelerometer.xml`.
pub static VARIABLES: [Var; 8] = [
    f64v("time", 0, Independent, Continuous, "Time", None, None, "simulation time"),
    f64v("supply_v", 1, Parameter, Fixed, "Voltage", Some(5.0), Some(0.0), "half-bridge bias V_s (eq. 7.11)"),
    f64v("accel_m_s2", 2, Input, Continuous, "Acceleration", Some(0.0), None, "axle-box acceleration along the sense axis"),
    f64v("displacement_m", 3, Output, Continuous, "Length", None, None, "proof-mass displacement relative to the frame"),
    f64v("c1_f", 4, Output, Continuous, "Capacitance", None, None, "sense capacitance C1 (gap closing)"),
    f64v("c2_f", 5, Output, Continuous, "Capacitance", None, None, "sense capacitance C2 (gap opening)"),
    f64v("output_v", 6, Output, Continuous, "Voltage", None, None, "bridge output (C1 - C2)/(C1 + C2) V_s, clipped to the supply"),
    Var { name: "on_stop", vr: 7, causality: Output, variability: Discrete, kind: Kind::Boolean { start: None }, description: "proof mass on a mechanical stop" },
];

#[derive(Clone)]
pub struct Mems {
    params: MemsParams,
    sensor: Option<MemsSensor>,
    accel: f64,
    out: [f64; 4],
    on_stop: bool,
}

impl Slave for Mems {
    const INFO: Info = Info {
        model_identifier: "MemsAccelerometer",
        instantiation_token: "{6c1f0a52-3b7e-4d8a-9a41-7d2b5c0e1f01}",
        description: "Capacitive MEMS accelerometer of the smart wheelset (thesis ch. 7), dynamic model",
        stop_time_s: 0.01,
        step_s: 1e-5,
    };

    fn variables() -> &'static [Var] {
        &VARIABLES
    }

    fn new() -> Self {
        Self { params: MemsParams::default(), sensor: None, accel: 0.0, out: [0.0; 4], on_stop: false }
    }

    fn get_f64(&self, vr: u32) -> Result<f64, String> {
        match vr {
            1 => Ok(self.params.supply_v),
            2 => Ok(self.accel),
            3..=6 => Ok(self.out[vr as usize - 3]),
            _ => Err(format!("no Float64 variable with value reference {vr}")),
        }
    }

    fn set_f64(&mut self, vr: u32, value: f64) -> Result<(), String> {
        match vr {
            1 => self.params.supply_v = value,
            2 => self.accel = value,
            _ => return Err(format!("value reference {vr} is not settable")),
        }
        Ok(())
    }

    fn get_bool(&self, vr: u32) -> Result<bool, String> {
        if vr == 7 { Ok(self.on_stop) } else { Err(format!("no Boolean variable with value reference {vr}")) }
    }

    fn initialize(&mut self, _start_time_s: f64) -> Result<(), String> {
        let s = MemsSensor::new(&self.params).map_err(|e| e.to_string())?;
        let c = self.params.design().map_err(|e| e.to_string())?.capacitance_f;
        self.out = [0.0, c, c, 0.0];
        self.sensor = Some(s);
        Ok(())
    }

    fn step(&mut self, _t_s: f64, h_s: f64) -> Result<(), String> {
        let s = self.sensor.as_mut().ok_or("not initialised")?;
        let r = s.step(self.accel, h_s).map_err(|e| e.to_string())?;
        self.out = [r.displacement_m, r.c1_f, r.c2_f, r.output_v];
        self.on_stop = r.on_stop;
        Ok(())
    }
}

