//! Generic implementations of the exported functions: the instance, its state machine, logging,
//! validation of every value set, FMU states, and panic containment.
//!
//! # Safety
//! Every `unsafe fn` here has the contract of the FMI 3.0 function it implements: `instance` is
//! NULL or was returned by [`instantiate`] for the same model type and not freed, and every array
//! and pointer argument is valid for the sizes passed (NULL where the standard allows it).
#![allow(clippy::missing_safety_doc)]
use crate::bytes::{Reader, Writer};
use crate::sys::*;
use crate::{var, Causality, Error, Kind, Slave, Value, Var, Variability};
use std::ffi::{CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

const OK: fmi3Status = fmi3Status_fmi3OK;
const ERROR: fmi3Status = fmi3Status_fmi3Error;
const FATAL: fmi3Status = fmi3Status_fmi3Fatal;

mod fmu_state;
mod values;

pub use fmu_state::*;
pub use values::*;

/// The log categories of every FMU (`<LogCategories>`): errors, fatal errors, and the debug
/// messages enabled by `fmi3SetDebugLogging`.
pub const LOG_CATEGORIES: [(&str, &str); 3] = [
    (
        "logEvents",
        "initialization, steps refused, FMU states (debug logging)",
    ),
    (
        "logStatusError",
        "errors: the message names the function and the variable",
    ),
    ("logStatusFatal", "internal errors (a contained panic)"),
];

/// FMI 3.0 Co-Simulation states used here.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum State {
    Instantiated,
    Initialization,
    Step,
    Terminated,
    /// After an error: only get, FMU-state restore, reset, free are allowed.
    Failed,
}

impl State {
    fn code(self) -> u64 {
        self as u64
    }
    fn from_code(c: u64) -> Option<Self> {
        [
            Self::Instantiated,
            Self::Initialization,
            Self::Step,
            Self::Terminated,
            Self::Failed,
        ]
        .get(c as usize)
        .copied()
    }
}

/// One FMU instance.
pub struct Instance<M: Slave> {
    pub model: M,
    pub state: State,
    pub time_s: f64,
    stop_time_s: Option<f64>,
    /// A value was set since the Initialization-Mode outputs were computed.
    init_outputs_stale: bool,
    name: CString,
    env: fmi3InstanceEnvironment,
    log: fmi3LogMessageCallback,
    logging_on: bool,
    /// Debug categories enabled (indices into [`LOG_CATEGORIES`]).
    categories: [bool; LOG_CATEGORIES.len()],
}

impl<M: Slave> Instance<M> {
    fn log(&self, status: fmi3Status, category: &str, message: &str) {
        let Some(cb) = self.log else { return };
        let enabled = status != OK
            || (self.logging_on
                && LOG_CATEGORIES
                    .iter()
                    .zip(self.categories)
                    .any(|((c, _), on)| on && *c == category));
        if enabled {
            let (c, m) = (
                CString::new(category).unwrap_or_default(),
                CString::new(format!("{}: {message}", self.name.to_string_lossy()))
                    .unwrap_or_default(),
            );
            // SAFETY: the callback was given by the master for this instance.
            unsafe { cb(self.env, status, c.as_ptr(), m.as_ptr()) };
        }
    }

    fn debug(&self, message: &str) {
        self.log(OK, "logEvents", message);
    }

    fn error(&mut self, message: &str) -> fmi3Status {
        self.log(ERROR, "logStatusError", message);
        ERROR
    }

    fn require(&mut self, allowed: &[State], function: &str) -> Result<(), fmi3Status> {
        if allowed.contains(&self.state) {
            Ok(())
        } else {
            let s = self.state;
            Err(self.error(&format!("{function} is not allowed in state {s:?}")))
        }
    }
}

/// Runs `f` on the instance behind `instance`, containing panics.
unsafe fn with<M: Slave>(
    instance: fmi3Instance,
    function: &str,
    f: impl FnOnce(&mut Instance<M>) -> fmi3Status,
) -> fmi3Status {
    if instance.is_null() {
        return ERROR;
    }
    // SAFETY: non-null instances were created by `instantiate` as Box<Instance<M>>.
    let inst = &mut *(instance as *mut Instance<M>);
    match catch_unwind(AssertUnwindSafe(|| f(&mut *inst))) {
        Ok(s) => s,
        Err(p) => {
            let msg = p
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| p.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".into());
            inst.state = State::Failed;
            inst.log(
                FATAL,
                "logStatusFatal",
                &format!("internal error in {function}: {msg}"),
            );
            FATAL
        }
    }
}

fn c_str(p: fmi3String) -> String {
    if p.is_null() {
        String::new()
    } else {
        // SAFETY: the master passes NUL-terminated strings.
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

fn log_without_instance(env: fmi3InstanceEnvironment, log: fmi3LogMessageCallback, message: &str) {
    if let Some(cb) = log {
        let (c, m) = (
            CString::new("logStatusError").unwrap_or_default(),
            CString::new(message).unwrap_or_default(),
        );
        // SAFETY: callback given by the master.
        unsafe { cb(env, ERROR, c.as_ptr(), m.as_ptr()) };
    }
}

/// `fmi3InstantiateCoSimulation`; Booleans by value arrive as bytes (any non-zero is true).
/// `logging_on` enables the debug messages of every category.
pub unsafe fn instantiate<M: Slave>(
    name: fmi3String,
    token: fmi3String,
    logging_on: u8,
    event_mode_used: u8,
    env: fmi3InstanceEnvironment,
    log: fmi3LogMessageCallback,
) -> fmi3Instance {
    let r = catch_unwind(AssertUnwindSafe(|| {
        let token = c_str(token);
        if token != M::INFO.instantiation_token {
            log_without_instance(
                env,
                log,
                &format!(
                    "{}: wrong instantiation token `{token}` (expected {})",
                    M::INFO.model_identifier,
                    M::INFO.instantiation_token
                ),
            );
            return std::ptr::null_mut();
        }
        if event_mode_used != 0 {
            log_without_instance(
                env,
                log,
                &format!("{}: event mode is not supported", M::INFO.model_identifier),
            );
            return std::ptr::null_mut();
        }
        let inst = Instance::<M> {
            model: M::new(),
            state: State::Instantiated,
            time_s: 0.0,
            stop_time_s: None,
            init_outputs_stale: true,
            name: CString::new(c_str(name)).unwrap_or_default(),
            env,
            log,
            logging_on: logging_on != 0,
            categories: [true; LOG_CATEGORIES.len()],
        };
        Box::into_raw(Box::new(inst)) as fmi3Instance
    }));
    r.unwrap_or(std::ptr::null_mut())
}

pub unsafe fn unsupported_instantiate<M: Slave>(
    env: fmi3InstanceEnvironment,
    log: fmi3LogMessageCallback,
    function: &str,
) -> fmi3Instance {
    log_without_instance(
        env,
        log,
        &format!(
            "{}: {function} is not supported (Co-Simulation only)",
            M::INFO.model_identifier
        ),
    );
    std::ptr::null_mut()
}

pub unsafe fn unsupported<M: Slave>(instance: fmi3Instance, function: &str) -> fmi3Status {
    with::<M>(instance, function, |i| {
        i.error(&format!("{function} is not supported by this FMU"))
    })
}

pub unsafe fn free_instance<M: Slave>(instance: fmi3Instance) {
    if !instance.is_null() {
        let _ = catch_unwind(AssertUnwindSafe(|| {
            drop(Box::from_raw(instance as *mut Instance<M>))
        }));
    }
}

/// `fmi3SetDebugLogging`: every category must be one of [`LOG_CATEGORIES`]; none given means all.
pub unsafe fn set_debug_logging<M: Slave>(
    instance: fmi3Instance,
    on: u8,
    n_categories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    with::<M>(instance, "fmi3SetDebugLogging", |i| {
        let mut enabled = [n_categories == 0; LOG_CATEGORIES.len()];
        if n_categories > 0 {
            if categories.is_null() {
                return i.error("fmi3SetDebugLogging: NULL category array");
            }
            for &c in std::slice::from_raw_parts(categories, n_categories) {
                let name = c_str(c);
                match LOG_CATEGORIES.iter().position(|(n, _)| *n == name) {
                    Some(k) => enabled[k] = true,
                    None => {
                        return i.error(&format!(
                            "fmi3SetDebugLogging: unknown log category `{name}` (known: {})",
                            LOG_CATEGORIES.map(|c| c.0).join(", ")
                        ))
                    }
                }
            }
        }
        i.logging_on = on != 0;
        i.categories = enabled;
        OK
    })
}

pub unsafe fn enter_initialization<M: Slave>(
    instance: fmi3Instance,
    start: f64,
    stop_defined: u8,
    stop: f64,
) -> fmi3Status {
    with::<M>(instance, "fmi3EnterInitializationMode", |i| {
        if let Err(s) = i.require(&[State::Instantiated], "fmi3EnterInitializationMode") {
            return s;
        }
        let stop_defined = stop_defined != 0;
        if !start.is_finite() || (stop_defined && !(stop.is_finite() && stop >= start)) {
            return i.error(&format!(
                "fmi3EnterInitializationMode: invalid start/stop time {start} / {stop}"
            ));
        }
        i.time_s = start;
        i.stop_time_s = stop_defined.then_some(stop);
        i.state = State::Initialization;
        i.init_outputs_stale = true;
        OK
    })
}

pub unsafe fn exit_initialization<M: Slave>(instance: fmi3Instance) -> fmi3Status {
    with::<M>(instance, "fmi3ExitInitializationMode", |i| {
        if let Err(s) = i.require(&[State::Initialization], "fmi3ExitInitializationMode") {
            return s;
        }
        match i.model.initialize(i.time_s) {
            Ok(()) => {
                i.state = State::Step;
                i.debug("initialized");
                OK
            }
            Err(e) => {
                i.state = State::Failed;
                i.error(&format!("initialization failed: {e}"))
            }
        }
    })
}

pub unsafe fn terminate<M: Slave>(instance: fmi3Instance) -> fmi3Status {
    with::<M>(instance, "fmi3Terminate", |i| {
        if let Err(s) = i.require(&[State::Step], "fmi3Terminate") {
            return s;
        }
        i.state = State::Terminated;
        OK
    })
}

pub unsafe fn reset<M: Slave>(instance: fmi3Instance) -> fmi3Status {
    with::<M>(instance, "fmi3Reset", |i| {
        i.model = M::new();
        i.state = State::Instantiated;
        i.time_s = 0.0;
        i.stop_time_s = None;
        i.init_outputs_stale = true;
        OK
    })
}

/// After a step: every Float64 output must be finite.
fn first_non_finite<M: Slave>(m: &M) -> Option<Error> {
    M::variables().iter().find_map(|v| {
        if v.causality != Causality::Output || !matches!(v.kind, Kind::Float64 { .. }) {
            return None;
        }
        match m.get_f64(v.vr) {
            Ok(x) if x.is_finite() => None,
            Ok(x) => Some(Error::NonFinite {
                name: v.name,
                value: x,
            }),
            Err(e) => Some(e),
        }
    })
}

/// `fmi3DoStep`: `t` must be finite and equal the instance's time within a relative 1e-9 (of the
/// time or the step, whichever is larger), and the step runs from `t`; the step finite and > 0, not
/// past the stop time (within a relative 1e-9).
#[allow(clippy::too_many_arguments)]
pub unsafe fn do_step<M: Slave>(
    instance: fmi3Instance,
    t: f64,
    h: f64,
    event_handling_needed: *mut bool,
    terminate: *mut bool,
    early_return: *mut bool,
    last_successful: *mut f64,
) -> fmi3Status {
    with::<M>(instance, "fmi3DoStep", |i| {
        for p in [event_handling_needed, terminate, early_return] {
            if !p.is_null() {
                *p = false;
            }
        }
        if !last_successful.is_null() {
            *last_successful = i.time_s;
        }
        if let Err(s) = i.require(&[State::Step], "fmi3DoStep") {
            return s;
        }
        if !(h.is_finite() && h > 0.0) {
            return i.error(&format!(
                "fmi3DoStep: communication step {h} must be finite and > 0"
            ));
        }
        if !t.is_finite() || (t - i.time_s).abs() > 1e-9 * i.time_s.abs().max(h) {
            return i.error(&format!(
                "fmi3DoStep: currentCommunicationPoint {t} but the FMU is at {}",
                i.time_s
            ));
        }
        // The master's clock, not a sum of steps: a master stepping t = k h reaches its stop time
        // without the instance's rounding drifting past it.
        let now = t;
        let end = now + h;
        if let Some(stop) = i.stop_time_s.filter(|s| end > s + 1e-9 * s.abs().max(h)) {
            return i.error(&format!(
                "fmi3DoStep: step to {end} passes the stop time {stop}"
            ));
        }
        match i.model.step(now, h) {
            Ok(()) => {
                if let Some(e) = first_non_finite(&i.model) {
                    i.state = State::Failed;
                    return i.error(&format!("fmi3DoStep: step to t = {end}: {e}"));
                }
                i.time_s = end;
                if !last_successful.is_null() {
                    *last_successful = end;
                }
                OK
            }
            Err(e @ Error::StepRefused(_)) => {
                i.debug(&format!("step from t = {now} refused"));
                i.error(&format!("fmi3DoStep: at t = {now}: {e}"))
            }
            Err(e) => {
                i.state = State::Failed;
                i.error(&format!("fmi3DoStep: step failed at t = {now}: {e}"))
            }
        }
    })
}

#[cfg(test)]
mod tests;
