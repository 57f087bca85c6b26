//! The FMI 3.0 Co-Simulation export layer of railfmu, on the bindgen types of `fmi-sys` (types only).
//!
//! A model implements [`Slave`]; `export_fmi3!(Model)` then exports all 75 `fmi3*` C symbols. Every
//! export catches panics (a panic becomes `fmi3Fatal` plus a log line, never an unwind across the C
//! boundary), checks the instance state as the FMI 3.0 state machine allows, tolerates NULL
//! callbacks and environment, and returns a proper `fmi3Status`. Unsupported functions (Model
//! Exchange, Scheduled Execution, clocks, other integer types) log and return `fmi3Error`.
//! One table of [`Var`]s per model drives get/set and generates `modelDescription.xml` ([`xml`]).
pub use fmi_sys::fmi3 as sys;

pub mod api;
pub mod conformance;
mod exports;
pub mod xml;

/// Causality of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Independent,
    Parameter,
    Input,
    Output,
    Local,
}

/// Variability of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// Value type and its attributes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Kind {
    /// `declared_type` names a [`xml::QUANTITIES`] entry (its unit), or "" for dimensionless.
    Float64 {
        declared_type: &'static str,
        start: Option<f64>,
        min: Option<f64>,
        max: Option<f64>,
    },
    Boolean {
        start: Option<bool>,
    },
}

/// One model variable.
#[derive(Debug, Clone, Copy)]
pub struct Var {
    pub name: &'static str,
    pub vr: u32,
    pub causality: Causality,
    pub variability: Variability,
    pub kind: Kind,
    pub description: &'static str,
}

/// Static facts of an FMU.
pub struct Info {
    pub model_identifier: &'static str,
    pub instantiation_token: &'static str,
    pub description: &'static str,
    /// Default experiment: stop time and communication step (s).
    pub stop_time_s: f64,
    pub step_s: f64,
}

/// A model behind the FMI interface. All errors are messages for the log.
pub trait Slave: Clone + Sized + 'static {
    const INFO: Info;
    /// The variable table (value reference 0 must be the independent variable `time`).
    fn variables() -> &'static [Var];
    /// A fresh instance with every start value.
    fn new() -> Self;
    fn get_f64(&self, vr: u32) -> Result<f64, String>;
    fn set_f64(&mut self, vr: u32, value: f64) -> Result<(), String>;
    fn get_bool(&self, vr: u32) -> Result<bool, String> {
        Err(format!("value reference {vr} is not a Boolean"))
    }
    fn set_bool(&mut self, vr: u32, _value: bool) -> Result<(), String> {
        Err(format!("value reference {vr} is not a settable Boolean"))
    }
    /// Called by `fmi3ExitInitializationMode`: validate the parameters and build the model.
    fn initialize(&mut self, start_time_s: f64) -> Result<(), String>;
    /// Advance from `t_s` by `h_s` (> 0), sub-stepping internally as needed.
    fn step(&mut self, t_s: f64, h_s: f64) -> Result<(), String>;
}

/// Looks up a variable by value reference.
pub fn var<M: Slave>(vr: u32) -> Option<&'static Var> {
    M::variables().iter().find(|v| v.vr == vr)
}
