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

/// Why `v` cannot be set in `state`, if it cannot: parameters before initialization ends (tunable
/// ones also in Step Mode), inputs in every live state, never outputs, locals or the time.
fn set_refusal(state: State, v: &Var) -> Option<String> {
    let live = matches!(
        state,
        State::Instantiated | State::Initialization | State::Step
    );
    match v.causality {
        Causality::Independent => Some("(it is the independent variable)".into()),
        Causality::Output => Some("(it is an output)".into()),
        Causality::Local => Some("(it is a local variable)".into()),
        Causality::Input if live => None,
        Causality::Parameter
            if matches!(state, State::Instantiated | State::Initialization)
                || (state == State::Step && v.variability == Variability::Tunable) =>
        {
            None
        }
        Causality::Parameter if state == State::Step => {
            Some("after initialization (a fixed parameter)".into())
        }
        _ => Some(format!("in state {state:?}")),
    }
}

/// The table's check of one value: finiteness, `min`/`max`, enumeration items.
fn check_value(v: &Var, value: Value) -> Result<(), Error> {
    let outside = |x: String, min: Option<String>, max: Option<String>| {
        Error::invalid(
            v.name,
            format!(
                "{x} is outside [{}, {}]",
                min.unwrap_or_else(|| "-inf".into()),
                max.unwrap_or_else(|| "inf".into())
            ),
        )
    };
    match (v.kind, value) {
        (Kind::Float64 { min, max, .. }, Value::Float64(x)) => {
            if !x.is_finite() {
                return Err(Error::invalid(
                    v.name,
                    format!("{x}: values must be finite"),
                ));
            }
            if min.is_some_and(|m| x < m) || max.is_some_and(|m| x > m) {
                return Err(outside(
                    format!("{x:?}"),
                    min.map(|m| format!("{m:?}")),
                    max.map(|m| format!("{m:?}")),
                ));
            }
        }
        (Kind::Int32 { min, max, .. }, Value::Int(x)) => {
            if min.is_some_and(|m| x < m as i64) || max.is_some_and(|m| x > m as i64) {
                return Err(outside(
                    x.to_string(),
                    min.map(|m| m.to_string()),
                    max.map(|m| m.to_string()),
                ));
            }
        }
        (Kind::Enumeration { ty, min, max, .. }, Value::Int(x)) => {
            if ty.item(x).is_none() {
                return Err(Error::invalid(
                    v.name,
                    format!(
                        "{x} is not an item of {} ({})",
                        ty.name,
                        ty.items
                            .iter()
                            .map(|(n, k, _)| format!("{k} = {n}"))
                            .collect::<Vec<_>>()
                            .join(", ")
                    ),
                ));
            }
            if min.is_some_and(|m| x < m) || max.is_some_and(|m| x > m) {
                return Err(outside(
                    x.to_string(),
                    min.map(|m| m.to_string()),
                    max.map(|m| m.to_string()),
                ));
            }
        }
        (Kind::Boolean { .. }, Value::Boolean(_)) => {}
        _ => {
            return Err(Error::invalid(
                v.name,
                "value of the wrong type (layer bug)",
            ))
        }
    }
    Ok(())
}

unsafe fn slices<'a, T>(
    vrs: *const fmi3ValueReference,
    n_vr: usize,
    values: *const T,
    n_values: usize,
) -> Result<(&'a [u32], &'a [T]), String> {
    if n_vr != n_values {
        return Err(format!(
            "{n_vr} value references but {n_values} values (arrays are not used)"
        ));
    }
    if n_vr == 0 {
        return Ok((&[], &[]));
    }
    if vrs.is_null() || values.is_null() {
        return Err("NULL value reference or value array".into());
    }
    Ok((
        std::slice::from_raw_parts(vrs, n_vr),
        std::slice::from_raw_parts(values, n_values),
    ))
}

/// The value types of the get/set functions.
#[derive(Clone, Copy)]
enum Type {
    Float64,
    Int32,
    /// `fmi3GetInt64`/`fmi3SetInt64`: the Enumerations.
    Int64,
    Boolean,
}

impl Type {
    fn matches(self, k: &Kind) -> bool {
        matches!(
            (self, k),
            (Type::Float64, Kind::Float64 { .. })
                | (Type::Int32, Kind::Int32 { .. })
                | (Type::Int64, Kind::Enumeration { .. })
                | (Type::Boolean, Kind::Boolean { .. })
        )
    }
    fn name(self) -> &'static str {
        match self {
            Type::Float64 => "Float64",
            Type::Int32 => "Int32",
            Type::Int64 => "Int64 (Enumeration)",
            Type::Boolean => "Boolean",
        }
    }
}

fn lookup<M: Slave>(ty: Type, vr: u32) -> Result<&'static Var, Error> {
    var::<M>(vr)
        .filter(|d| ty.matches(&d.kind))
        .ok_or(Error::UnknownVariable {
            vr,
            kind: ty.name(),
        })
}

/// One value read from the model: outputs only once they exist, computed in Initialization Mode
/// on demand; Float64 values must be finite.
fn read<M: Slave>(i: &mut Instance<M>, ty: Type, vr: u32) -> Result<Value, Error> {
    let d = lookup::<M>(ty, vr)?;
    let computed = matches!(d.causality, Causality::Output | Causality::Local);
    if computed && i.state == State::Instantiated {
        return Err(Error::invalid(
            d.name,
            "outputs are computed from fmi3EnterInitializationMode on",
        ));
    }
    if computed && i.state == State::Failed {
        return Err(Error::invalid(
            d.name,
            "no valid value: the instance failed (see the log); fmi3Reset or fmi3FreeInstance",
        ));
    }
    if computed && i.state == State::Initialization && i.init_outputs_stale {
        i.model.outputs_in_initialization(i.time_s)?;
        i.init_outputs_stale = false;
    }
    Ok(match ty {
        Type::Float64 => {
            let x = if d.causality == Causality::Independent {
                i.time_s
            } else {
                i.model.get_f64(vr)?
            };
            if !x.is_finite() {
                return Err(Error::NonFinite {
                    name: d.name,
                    value: x,
                });
            }
            Value::Float64(x)
        }
        Type::Int32 => {
            let x = i.model.get_i64(vr)?;
            if i32::try_from(x).is_err() {
                return Err(Error::invalid(d.name, format!("{x} exceeds Int32")));
            }
            Value::Int(x)
        }
        Type::Int64 => Value::Int(i.model.get_i64(vr)?),
        Type::Boolean => Value::Boolean(i.model.get_bool(vr)?),
    })
}

/// `fmi3Get*`: reads every value reference into `values` via `store`.
unsafe fn get_values<M: Slave, T>(
    instance: fmi3Instance,
    ty: Type,
    vrs: *const fmi3ValueReference,
    n_vr: usize,
    values: *mut T,
    n_values: usize,
    store: impl Fn(Value) -> T,
) -> fmi3Status {
    let function = format!("fmi3Get{}", ty.name());
    with::<M>(instance, &function, |i| {
        let (vr, _) = match slices(vrs, n_vr, values as *const T, n_values) {
            Ok(s) => s,
            Err(e) => return i.error(&format!("{function}: {e}")),
        };
        for (k, &r) in vr.iter().enumerate() {
            match read(i, ty, r) {
                // SAFETY: `values` holds n_values == n_vr elements.
                Ok(v) => values.add(k).write(store(v)),
                Err(e) => return i.error(&format!("{function}: {e}")),
            }
        }
        OK
    })
}

/// `fmi3Set*`: all values are validated (type, causality/variability against the state, the table's
/// checks, [`Slave::check`]) before the first is applied.
unsafe fn set_values<M: Slave, T: Copy>(
    instance: fmi3Instance,
    ty: Type,
    vrs: *const fmi3ValueReference,
    n_vr: usize,
    values: *const T,
    n_values: usize,
    load: impl Fn(T) -> Value,
) -> fmi3Status {
    let function = format!("fmi3Set{}", ty.name());
    with::<M>(instance, &function, |i| {
        let (vr, val) = match slices(vrs, n_vr, values, n_values) {
            Ok(s) => s,
            Err(e) => return i.error(&format!("{function}: {e}")),
        };
        for (&r, &v) in vr.iter().zip(val) {
            let checked = lookup::<M>(ty, r).and_then(|d| {
                if let Some(when) = set_refusal(i.state, d) {
                    return Err(Error::NotSettable { name: d.name, when });
                }
                let value = load(v);
                check_value(d, value)?;
                i.model.check(d, value)
            });
            if let Err(e) = checked {
                return i.error(&format!("{function}: {e} (nothing was set)"));
            }
        }
        for (&r, &v) in vr.iter().zip(val) {
            let applied = match load(v) {
                Value::Float64(x) => i.model.set_f64(r, x),
                Value::Int(x) => i.model.set_i64(r, x),
                Value::Boolean(x) => i.model.set_bool(r, x),
            };
            if let Err(e) = applied {
                i.state = State::Failed;
                return i.error(&format!(
                    "{function}: {e} (after validation; instance failed)"
                ));
            }
        }
        if n_vr > 0 {
            i.init_outputs_stale = true;
        }
        OK
    })
}

pub unsafe fn get_float64<M: Slave>(
    instance: fmi3Instance,
    vrs: *const fmi3ValueReference,
    n_vr: usize,
    values: *mut f64,
    n_values: usize,
) -> fmi3Status {
    get_values::<M, f64>(
        instance,
        Type::Float64,
        vrs,
        n_vr,
        values,
        n_values,
        |v| match v {
            Value::Float64(x) => x,
            _ => f64::NAN,
        },
    )
}

pub unsafe fn set_float64<M: Slave>(
    instance: fmi3Instance,
    vrs: *const fmi3ValueReference,
    n_vr: usize,
    values: *const f64,
    n_values: usize,
) -> fmi3Status {
    set_values::<M, f64>(
        instance,
        Type::Float64,
        vrs,
        n_vr,
        values,
        n_values,
        Value::Float64,
    )
}

pub unsafe fn get_int32<M: Slave>(
    instance: fmi3Instance,
    vrs: *const fmi3ValueReference,
    n_vr: usize,
    values: *mut i32,
    n_values: usize,
) -> fmi3Status {
    get_values::<M, i32>(
        instance,
        Type::Int32,
        vrs,
        n_vr,
        values,
        n_values,
        |v| match v {
            Value::Int(x) => x as i32,
            _ => 0,
        },
    )
}

pub unsafe fn set_int32<M: Slave>(
    instance: fmi3Instance,
    vrs: *const fmi3ValueReference,
    n_vr: usize,
    values: *const i32,
    n_values: usize,
) -> fmi3Status {
    set_values::<M, i32>(instance, Type::Int32, vrs, n_vr, values, n_values, |x| {
        Value::Int(x as i64)
    })
}

pub unsafe fn get_int64<M: Slave>(
    instance: fmi3Instance,
    vrs: *const fmi3ValueReference,
    n_vr: usize,
    values: *mut i64,
    n_values: usize,
) -> fmi3Status {
    get_values::<M, i64>(
        instance,
        Type::Int64,
        vrs,
        n_vr,
        values,
        n_values,
        |v| match v {
            Value::Int(x) => x,
            _ => 0,
        },
    )
}

pub unsafe fn set_int64<M: Slave>(
    instance: fmi3Instance,
    vrs: *const fmi3ValueReference,
    n_vr: usize,
    values: *const i64,
    n_values: usize,
) -> fmi3Status {
    set_values::<M, i64>(
        instance,
        Type::Int64,
        vrs,
        n_vr,
        values,
        n_values,
        Value::Int,
    )
}

pub unsafe fn get_boolean<M: Slave>(
    instance: fmi3Instance,
    vrs: *const fmi3ValueReference,
    n_vr: usize,
    values: *mut bool,
    n_values: usize,
) -> fmi3Status {
    get_values::<M, bool>(instance, Type::Boolean, vrs, n_vr, values, n_values, |v| {
        v == Value::Boolean(true)
    })
}

/// `fmi3SetBoolean`: the master's array is read as bytes (C `bool`), any non-zero byte is true.
pub unsafe fn set_boolean<M: Slave>(
    instance: fmi3Instance,
    vrs: *const fmi3ValueReference,
    n_vr: usize,
    values: *const u8,
    n_values: usize,
) -> fmi3Status {
    set_values::<M, u8>(instance, Type::Boolean, vrs, n_vr, values, n_values, |b| {
        Value::Boolean(b != 0)
    })
}

/// FNV-1a 64 of `bytes`.
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325_u64, |h, b| {
        (h ^ *b as u64).wrapping_mul(0x100_0000_01b3)
    })
}

/// Identifies an [`Saved`] of this model type (a pointer from another FMU is refused).
fn tag<M: Slave>() -> u64 {
    fnv1a(M::INFO.instantiation_token.as_bytes())
}

/// A saved instance: the model, the time and the state-machine state. `repr(C)` with the tag
/// first, so that a state of another model type is recognised by its first 8 bytes.
#[repr(C)]
struct Saved<M> {
    tag: u64,
    model: M,
    state: State,
    time_s: f64,
    stop_time_s: Option<f64>,
    /// The serialized form, computed on first request.
    bytes: Option<Vec<u8>>,
}

const MAGIC: &[u8; 8] = b"RFMUST01";

impl<M: Slave> Saved<M> {
    fn serialize(&self) -> Vec<u8> {
        let mut out = MAGIC.to_vec();
        Writer(&mut out)
            .str(M::INFO.instantiation_token)
            .u64(self.state.code())
            .f64(self.time_s)
            .bool(self.stop_time_s.is_some())
            .f64(self.stop_time_s.unwrap_or(0.0));
        let mut model = Vec::new();
        self.model.save(&mut model);
        Writer(&mut out).u64(model.len() as u64);
        out.extend_from_slice(&model);
        let sum = fnv1a(&out);
        Writer(&mut out).u64(sum);
        out
    }

    /// Reads a state from [`Saved::serialize`]: magic, token, checksum (FNV-1a 64 of all before it)
    /// and lengths are checked before the model sees its bytes.
    fn deserialize(b: &[u8]) -> Result<Self, Error> {
        let (content, sum) = b
            .split_last_chunk::<8>()
            .ok_or_else(|| Error::State("too short".into()))?;
        if fnv1a(content) != u64::from_le_bytes(*sum) {
            return Err(Error::State(
                "checksum mismatch (corrupted or truncated)".into(),
            ));
        }
        let body = content
            .strip_prefix(MAGIC)
            .ok_or_else(|| Error::State("not a railfmu FMU state".into()))?;
        let mut r = Reader(body);
        let token = r.str()?;
        if token != M::INFO.instantiation_token {
            return Err(Error::State(format!(
                "state of another FMU (token {token})"
            )));
        }
        let state = State::from_code(r.u64()?)
            .ok_or_else(|| Error::State("unknown instance state".into()))?;
        let time_s = r.f64()?;
        let (stop_defined, stop) = (r.bool()?, r.f64()?);
        if !time_s.is_finite() || !stop.is_finite() {
            return Err(Error::State("non-finite time".into()));
        }
        let n = r.u64()?;
        if n != r.0.len() as u64 {
            return Err(Error::State(format!(
                "model part of {n} bytes, {} present",
                r.0.len()
            )));
        }
        let mut model = M::new();
        model.load(r.0)?;
        Ok(Self {
            tag: tag::<M>(),
            model,
            state,
            time_s,
            stop_time_s: stop_defined.then_some(stop),
            bytes: Some(b.to_vec()),
        })
    }
}

/// The saved state behind `state`, if it is one of this model type.
unsafe fn saved<'a, M: Slave>(state: fmi3FMUState) -> Option<&'a mut Saved<M>> {
    if state.is_null() {
        return None;
    }
    let s = &mut *(state as *mut Saved<M>);
    (s.tag == tag::<M>()).then_some(s)
}

/// Stores `new` at `*state`, freeing what was there.
unsafe fn store_state<M: Slave>(state: *mut fmi3FMUState, new: Saved<M>) {
    if saved::<M>(*state).is_some() {
        drop(Box::from_raw(*state as *mut Saved<M>));
    }
    *state = Box::into_raw(Box::new(new)) as fmi3FMUState;
}

pub unsafe fn get_fmu_state<M: Slave>(
    instance: fmi3Instance,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    with::<M>(instance, "fmi3GetFMUState", |i| {
        if state.is_null() {
            return i.error("fmi3GetFMUState: NULL state pointer");
        }
        if let Err(s) = i.require(
            &[
                State::Instantiated,
                State::Initialization,
                State::Step,
                State::Terminated,
            ],
            "fmi3GetFMUState",
        ) {
            return s;
        }
        let new = Saved {
            tag: tag::<M>(),
            model: i.model.clone(),
            state: i.state,
            time_s: i.time_s,
            stop_time_s: i.stop_time_s,
            bytes: None,
        };
        store_state(state, new);
        OK
    })
}

pub unsafe fn set_fmu_state<M: Slave>(instance: fmi3Instance, state: fmi3FMUState) -> fmi3Status {
    with::<M>(instance, "fmi3SetFMUState", |i| {
        let Some(s) = saved::<M>(state) else {
            return i.error("fmi3SetFMUState: NULL or foreign FMU state");
        };
        i.model = s.model.clone();
        i.state = s.state;
        i.time_s = s.time_s;
        i.stop_time_s = s.stop_time_s;
        i.init_outputs_stale = true;
        i.debug(&format!("FMU state restored at t = {}", s.time_s));
        OK
    })
}

pub unsafe fn free_fmu_state<M: Slave>(
    instance: fmi3Instance,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    with::<M>(instance, "fmi3FreeFMUState", |i| {
        if state.is_null() || (*state).is_null() {
            return OK;
        }
        if saved::<M>(*state).is_none() {
            return i.error("fmi3FreeFMUState: foreign FMU state");
        }
        drop(Box::from_raw(*state as *mut Saved<M>));
        *state = std::ptr::null_mut();
        OK
    })
}

/// The serialized bytes of `state` (computed once).
unsafe fn serialized<'a, M: Slave>(state: fmi3FMUState) -> Option<&'a [u8]> {
    let s = saved::<M>(state)?;
    if s.bytes.is_none() {
        s.bytes = Some(s.serialize());
    }
    s.bytes.as_deref()
}

pub unsafe fn serialized_fmu_state_size<M: Slave>(
    instance: fmi3Instance,
    state: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    with::<M>(instance, "fmi3SerializedFMUStateSize", |i| {
        if size.is_null() {
            return i.error("fmi3SerializedFMUStateSize: NULL size pointer");
        }
        match serialized::<M>(state) {
            Some(b) => {
                *size = b.len();
                OK
            }
            None => i.error("fmi3SerializedFMUStateSize: NULL or foreign FMU state"),
        }
    })
}

pub unsafe fn serialize_fmu_state<M: Slave>(
    instance: fmi3Instance,
    state: fmi3FMUState,
    out: *mut u8,
    size: usize,
) -> fmi3Status {
    with::<M>(instance, "fmi3SerializeFMUState", |i| {
        let Some(b) = serialized::<M>(state) else {
            return i.error("fmi3SerializeFMUState: NULL or foreign FMU state");
        };
        if out.is_null() || size != b.len() {
            let n = b.len();
            return i.error(&format!(
                "fmi3SerializeFMUState: buffer of {size} bytes, the state has {n} (fmi3SerializedFMUStateSize)"
            ));
        }
        std::ptr::copy_nonoverlapping(b.as_ptr(), out, size);
        OK
    })
}

pub unsafe fn deserialize_fmu_state<M: Slave>(
    instance: fmi3Instance,
    bytes: *const u8,
    size: usize,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    with::<M>(instance, "fmi3DeserializeFMUState", |i| {
        if state.is_null() || (bytes.is_null() && size > 0) {
            return i.error("fmi3DeserializeFMUState: NULL pointer");
        }
        let b = if size == 0 {
            &[][..]
        } else {
            std::slice::from_raw_parts(bytes, size)
        };
        match Saved::<M>::deserialize(b) {
            Ok(s) => {
                store_state(state, s);
                OK
            }
            Err(e) => i.error(&format!("fmi3DeserializeFMUState: {e}")),
        }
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
mod tests {
    use super::*;
    use crate::{Info, Var};

    /// A model that panics when stepped (`PANIC`), or steps doing nothing.
    #[derive(Clone)]
    struct Test<const PANIC: bool>;
    type Boom = Test<true>;

    static VARS: [Var; 0] = [];

    impl<const PANIC: bool> Slave for Test<PANIC> {
        const INFO: Info = Info {
            model_identifier: "Boom",
            instantiation_token: "{boom}",
            description: "",
            stop_time_s: 1.0,
            step_s: 0.1,
        };
        fn variables() -> &'static [Var] {
            &VARS
        }
        fn new() -> Self {
            Test
        }
        fn get_f64(&self, vr: u32) -> crate::Result<f64> {
            Err(Error::UnknownVariable {
                vr,
                kind: "Float64",
            })
        }
        fn set_f64(&mut self, vr: u32, _: f64) -> crate::Result<()> {
            Err(Error::UnknownVariable {
                vr,
                kind: "Float64",
            })
        }
        fn outputs_in_initialization(&mut self, _: f64) -> crate::Result<()> {
            Ok(())
        }
        fn initialize(&mut self, _: f64) -> crate::Result<()> {
            Ok(())
        }
        fn step(&mut self, _: f64, _: f64) -> crate::Result<()> {
            if PANIC {
                panic!("model bug")
            }
            Ok(())
        }
        fn save(&self, _: &mut Vec<u8>) {}
        fn load(&mut self, _: &[u8]) -> crate::Result<()> {
            Ok(())
        }
    }

    static LOGGED: std::sync::Mutex<Vec<(fmi3Status, String)>> = std::sync::Mutex::new(Vec::new());

    unsafe extern "C" fn record(
        _: fmi3InstanceEnvironment,
        status: fmi3Status,
        _: fmi3String,
        message: fmi3String,
    ) {
        LOGGED.lock().unwrap().push((
            status,
            CStr::from_ptr(message).to_string_lossy().into_owned(),
        ));
    }

    /// A master stepping t = k h reaches its stop time: the instance follows the master's clock, so
    /// the rounding of a sum of 17 500 steps does not carry the last step past the stop time.
    #[test]
    fn a_constant_step_master_reaches_its_stop_time() {
        let (name, tok) = (CString::new("q").unwrap(), CString::new("{boom}").unwrap());
        let h = 2e-5;
        unsafe {
            let i = instantiate::<Test<false>>(
                name.as_ptr(),
                tok.as_ptr(),
                0,
                0,
                std::ptr::null_mut(),
                Some(record),
            );
            assert_eq!(enter_initialization::<Test<false>>(i, 0.0, 1, 0.35), OK);
            assert_eq!(exit_initialization::<Test<false>>(i), OK);
            let (mut a, mut b, mut c, mut d) = (false, false, false, 0.0);
            for k in 0..17_500 {
                let t = k as f64 * h;
                let st = do_step::<Test<false>>(i, t, h, &mut a, &mut b, &mut c, &mut d);
                assert_eq!(st, OK, "step {k} from {t}");
            }
            let st = do_step::<Test<false>>(i, 0.35, h, &mut a, &mut b, &mut c, &mut d);
            assert_eq!(st, ERROR, "a step past the stop time");
            free_instance::<Test<false>>(i);
        }
    }

    /// The panic test runs in a child process, so that a failure to contain the panic (an abort)
    /// cannot take the test runner down with it.
    #[test]
    fn a_panic_in_the_model_is_contained_in_a_subprocess() {
        let out = std::process::Command::new(std::env::current_exe().unwrap())
            .args([
                "api::tests::child_panic_flow",
                "--exact",
                "--ignored",
                "--nocapture",
            ])
            .output()
            .expect("child runs");
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(
            out.status.success(),
            "child failed: {text}{}",
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(text.contains("1 passed"), "{text}");
    }

    /// A panic inside the model becomes fmi3Fatal with a log line; afterwards only free is useful and
    /// stepping returns an error instead of touching the broken model.
    #[test]
    #[ignore = "run by a_panic_in_the_model_is_contained_in_a_subprocess"]
    fn child_panic_flow() {
        let prev = std::panic::take_hook();
        std::panic::set_hook(Box::new(|_| {}));
        let (name, tok) = (CString::new("b").unwrap(), CString::new("{boom}").unwrap());
        unsafe {
            let i = instantiate::<Boom>(
                name.as_ptr(),
                tok.as_ptr(),
                0,
                0,
                std::ptr::null_mut(),
                Some(record),
            );
            assert!(!i.is_null());
            assert_eq!(enter_initialization::<Boom>(i, 0.0, 0, 0.0), OK);
            assert_eq!(exit_initialization::<Boom>(i), OK);
            let (mut a, mut b, mut c, mut d) = (false, false, false, 0.0);
            assert_eq!(
                do_step::<Boom>(i, 0.0, 0.1, &mut a, &mut b, &mut c, &mut d),
                FATAL
            );
            assert_eq!(
                do_step::<Boom>(i, 0.0, 0.1, &mut a, &mut b, &mut c, &mut d),
                ERROR
            );
            free_instance::<Boom>(i);
        }
        std::panic::set_hook(prev);
        let log = LOGGED.lock().unwrap();
        assert!(
            log.iter()
                .any(|(s, m)| *s == FATAL && m.contains("model bug")),
            "{log:?}"
        );
    }
}
