//! The FMI 3.0 Co-Simulation export layer of railfmu, on the bindgen types of `fmi-sys` (types only).
//!
//! A model implements [`Slave`]; `export_fmi3!(Model)` then exports all 75 `fmi3*` C symbols. Every
//! export catches panics (a panic becomes `fmi3Fatal` plus a log line, never an unwind across the C
//! boundary), checks the instance state as the FMI 3.0 state machine allows, tolerates NULL
//! callbacks and environment, and returns a proper `fmi3Status`. Unsupported functions (Model
//! Exchange, Scheduled Execution, clocks, other value types) log and return `fmi3Error`.
//!
//! One table of [`Var`]s per model drives get/set, the validation of every value set (type,
//! causality/variability against the state, finiteness, `min`/`max`, enumeration items; a
//! multi-value set is validated whole before anything is applied) and `modelDescription.xml`
//! ([`xml`]). Values are typed: `Float64`, `Int32` (counts), `Boolean` and FMI 3.0 `Enumeration`s
//! (accessed through `fmi3GetInt64`/`fmi3SetInt64`, items in an [`EnumType`]).
pub use fmi_sys::fmi3 as sys;

pub mod api;
pub mod bytes;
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

/// An FMI 3.0 `<EnumerationType>`: its items as (name, value, description).
#[derive(Debug, PartialEq, Eq)]
pub struct EnumType {
    pub name: &'static str,
    pub description: &'static str,
    pub items: &'static [(&'static str, i64, &'static str)],
}

impl EnumType {
    /// The item of `value`, if any.
    pub fn item(&self, value: i64) -> Option<&'static str> {
        self.items
            .iter()
            .find(|(_, v, _)| *v == value)
            .map(|(n, _, _)| *n)
    }
}

/// Value type and its attributes. `min`/`max` are written to the model description and enforced
/// by the layer on every set.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Kind {
    /// `declared_type` names a [`xml::QUANTITIES`] entry (its unit), or "" for dimensionless.
    Float64 {
        declared_type: &'static str,
        start: Option<f64>,
        min: Option<f64>,
        max: Option<f64>,
    },
    /// A count or index (`fmi3GetInt32`/`fmi3SetInt32`); the model sees it as `i64`.
    Int32 {
        start: Option<i32>,
        min: Option<i32>,
        max: Option<i32>,
    },
    Boolean {
        start: Option<bool>,
    },
    /// An FMI 3.0 Enumeration (`fmi3GetInt64`/`fmi3SetInt64`): only the items of `ty` (and within
    /// `min`/`max`, if given) are accepted.
    Enumeration {
        ty: &'static EnumType,
        start: Option<i64>,
        min: Option<i64>,
        max: Option<i64>,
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

/// A value as it is set (the model's view of Int32 and Enumeration values is `i64`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    Float64(f64),
    Int(i64),
    Boolean(bool),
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

/// Errors of the FMI layer and of the models behind it; each becomes `fmi3Error` (or `fmi3Fatal`
/// for a panic) with its message in the log.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// No variable of the requested type has this value reference.
    #[error("no {kind} variable with value reference {vr}")]
    UnknownVariable { vr: u32, kind: &'static str },
    /// A value or a parameter combination refused; `name` is the variable.
    #[error("`{name}`: {message}")]
    Invalid { name: &'static str, message: String },
    /// A variable that cannot be set now (causality, variability, state).
    #[error("`{name}` cannot be set {when}")]
    NotSettable { name: &'static str, when: String },
    /// A computed output that is not finite (never returned with `fmi3OK`).
    #[error("output `{name}` is not finite ({value})")]
    NonFinite { name: &'static str, value: f64 },
    /// A communication step the model refuses before doing any work: too much work (a bounded
    /// number of internal steps), a wheel carried off the track, a step the model is unstable for.
    #[error("step refused: {0}")]
    StepRefused(String),
    /// A serialized FMU state that cannot be read.
    #[error("serialized FMU state: {0}")]
    State(String),
    /// Any other model error (e.g. a configuration the core rejects), wrapped.
    #[error(transparent)]
    Model(Box<dyn std::error::Error + Send + Sync>),
}

impl Error {
    /// An invalid value of variable `name`.
    pub fn invalid(name: &'static str, message: impl Into<String>) -> Self {
        Self::Invalid {
            name,
            message: message.into(),
        }
    }

    /// Wraps a model error.
    pub fn model(e: impl Into<Box<dyn std::error::Error + Send + Sync>>) -> Self {
        Self::Model(e.into())
    }
}

pub type Result<T, E = Error> = std::result::Result<T, E>;

/// A model behind the FMI interface.
///
/// # Contract
/// - Values: the layer has already checked the type, causality/variability, state, finiteness,
///   `min`/`max` and enumeration items of every value it passes to `set_*`, for all values of a
///   call before the first `set_*`; model-specific checks of a single value go in
///   [`Slave::check`] (also run before anything is applied). `set_*` must then accept every
///   value; one that fails anyway leaves the instance in the error state.
/// - Initialization Mode: the master may read outputs between `fmi3EnterInitializationMode` and
///   `fmi3ExitInitializationMode`. Before such a read the layer calls
///   [`Slave::outputs_in_initialization`] whenever a value was set since the last call (and once
///   after entering the mode); it must compute valid outputs from the current parameters and
///   inputs. [`Slave::initialize`] is called once by `fmi3ExitInitializationMode`.
/// - Steps: [`Slave::step`] gets a finite `h_s > 0` from the instance's own time. Its work must be
///   bounded: a step the model cannot do in bounded time or that would leave the model's domain
///   (a wheel off the track, an unstable internal step) is refused with [`Error::StepRefused`]
///   before the state changes. Float64 outputs are checked for finiteness by the layer on every get.
/// - FMU state: [`Slave::save`] writes everything [`Slave::load`] needs to continue identically
///   (parameters, state vector, inputs, outputs); `load` is called on a fresh [`Slave::new`] and
///   must validate the bytes (never panic on garbage). Helpers: [`bytes`].
pub trait Slave: Clone + Sized + 'static {
    const INFO: Info;
    /// The variable table (value reference 0 must be the independent variable `time`).
    fn variables() -> &'static [Var];
    /// A fresh instance with every start value.
    fn new() -> Self;
    fn get_f64(&self, vr: u32) -> Result<f64>;
    fn set_f64(&mut self, vr: u32, value: f64) -> Result<()>;
    /// Int32 and Enumeration variables.
    fn get_i64(&self, vr: u32) -> Result<i64> {
        Err(Error::UnknownVariable {
            vr,
            kind: "integer",
        })
    }
    fn set_i64(&mut self, vr: u32, _value: i64) -> Result<()> {
        Err(Error::UnknownVariable {
            vr,
            kind: "integer",
        })
    }
    fn get_bool(&self, vr: u32) -> Result<bool> {
        Err(Error::UnknownVariable {
            vr,
            kind: "Boolean",
        })
    }
    fn set_bool(&mut self, vr: u32, _value: bool) -> Result<()> {
        Err(Error::UnknownVariable {
            vr,
            kind: "Boolean",
        })
    }
    /// Model-specific check of one value before it is set (the table's checks have passed).
    fn check(&self, _var: &Var, _value: Value) -> Result<()> {
        Ok(())
    }
    /// Computes the outputs in Initialization Mode from the current parameters and inputs.
    fn outputs_in_initialization(&mut self, start_time_s: f64) -> Result<()>;
    /// Called by `fmi3ExitInitializationMode`: validate the parameters and build the model.
    fn initialize(&mut self, start_time_s: f64) -> Result<()>;
    /// Advance from `t_s` by `h_s` (finite, > 0), sub-stepping internally as needed.
    fn step(&mut self, t_s: f64, h_s: f64) -> Result<()>;
    /// Appends the instance's state to `out`.
    fn save(&self, out: &mut Vec<u8>);
    /// Restores a state written by [`Slave::save`] (into a fresh instance).
    fn load(&mut self, bytes: &[u8]) -> Result<()>;
}

/// Looks up a variable by value reference.
pub fn var<M: Slave>(vr: u32) -> Option<&'static Var> {
    M::variables().iter().find(|v| v.vr == vr)
}
