//! Generic implementations of the exported functions: the instance, its state machine, logging, and
//! panic containment.
use crate::sys::*;
use crate::{var, Causality, Kind, Slave, Variability};
use std::ffi::{CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

const OK: fmi3Status = fmi3Status_fmi3OK;
const ERROR: fmi3Status = fmi3Status_fmi3Error;
const FATAL: fmi3Status = fmi3Status_fmi3Fatal;

/// FMI 3.0 Co-Simulation states used here.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum State {
    Instantiated,
    Initialization,
    Step,
    Terminated,
    /// After an error: only get, reset, free are allowed.
    Failed,
}

/// One FMU instance.
pub struct Instance<M: Slave> {
    pub model: M,
    pub state: State,
    pub time_s: f64,
    stop_time_s: Option<f64>,
    name: CString,
    env: fmi3InstanceEnvironment,
    log: fmi3LogMessageCallback,
    logging_on: bool,
}

impl<M: Slave> Instance<M> {
    fn log(&self, status: fmi3Status, category: &str, message: &str) {
        if let Some(cb) = self.log {
            if self.logging_on || status != OK {
                let (c, m) = (
                    CString::new(category).unwrap_or_default(),
                    CString::new(format!("{}: {message}", self.name.to_string_lossy()))
                        .unwrap_or_default(),
                );
                // SAFETY: the callback was given by the master for this instance.
                unsafe { cb(self.env, status, c.as_ptr(), m.as_ptr()) };
            }
        }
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

pub unsafe fn instantiate<M: Slave>(
    name: fmi3String,
    token: fmi3String,
    event_mode_used: fmi3Boolean,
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
        if event_mode_used {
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
            name: CString::new(c_str(name)).unwrap_or_default(),
            env,
            log,
            logging_on: false,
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
    if instance.is_null() {
        return ERROR;
    }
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

pub unsafe fn set_debug_logging<M: Slave>(instance: fmi3Instance, on: fmi3Boolean) -> fmi3Status {
    with::<M>(instance, "fmi3SetDebugLogging", |i| {
        i.logging_on = on;
        OK
    })
}

pub unsafe fn enter_initialization<M: Slave>(
    instance: fmi3Instance,
    start: f64,
    stop_defined: fmi3Boolean,
    stop: f64,
) -> fmi3Status {
    with::<M>(instance, "fmi3EnterInitializationMode", |i| {
        if let Err(s) = i.require(&[State::Instantiated], "fmi3EnterInitializationMode") {
            return s;
        }
        if !start.is_finite() || (stop_defined && !(stop.is_finite() && stop >= start)) {
            return i.error(&format!("invalid start/stop time {start} / {stop}"));
        }
        i.time_s = start;
        i.stop_time_s = stop_defined.then_some(stop);
        i.state = State::Initialization;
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
        OK
    })
}

/// Setting is allowed for parameters before initialization ends, inputs at any live state.
fn may_set(state: State, c: Causality, v: Variability) -> bool {
    match (c, state) {
        (Causality::Input, State::Instantiated | State::Initialization | State::Step) => true,
        (Causality::Parameter, State::Instantiated | State::Initialization) => true,
        (Causality::Parameter, State::Step) => v == Variability::Tunable,
        _ => false,
    }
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
    if n_vr > 0 && (vrs.is_null() || values.is_null()) {
        return Err("NULL value reference or value array".into());
    }
    if n_vr == 0 {
        return Ok((&[], &[]));
    }
    Ok((
        std::slice::from_raw_parts(vrs, n_vr),
        std::slice::from_raw_parts(values, n_values),
    ))
}

/// `fmi3Get*`: `read(model, vr)` for every value reference (vr 0 is the time for Float64).
unsafe fn get_values<M: Slave, T: Copy>(
    instance: fmi3Instance,
    function: &str,
    vrs: *const fmi3ValueReference,
    n_vr: usize,
    values: *mut T,
    n_values: usize,
    read: impl Fn(&Instance<M>, u32) -> Result<T, String>,
) -> fmi3Status {
    with::<M>(instance, function, |i| {
        let (vr, _) = match slices(vrs, n_vr, values as *const T, n_values) {
            Ok(s) => s,
            Err(e) => return i.error(&e),
        };
        let out = if n_values == 0 {
            &mut [][..]
        } else {
            std::slice::from_raw_parts_mut(values, n_values)
        };
        for (k, &r) in vr.iter().enumerate() {
            match read(i, r) {
                Ok(v) => out[k] = v,
                Err(e) => return i.error(&format!("{function}: {e}")),
            }
        }
        OK
    })
}

/// `fmi3Set*`: checks the variable's type (`is_kind`), causality and state, then `check` and `write`.
#[allow(clippy::too_many_arguments)]
unsafe fn set_values<M: Slave, T: Copy>(
    instance: fmi3Instance,
    function: &str,
    vrs: *const fmi3ValueReference,
    n_vr: usize,
    values: *const T,
    n_values: usize,
    is_kind: fn(&Kind) -> bool,
    check: impl Fn(&crate::Var, T) -> Result<(), String>,
    write: impl Fn(&mut M, u32, T) -> Result<(), String>,
) -> fmi3Status {
    with::<M>(instance, function, |i| {
        let (vr, val) = match slices(vrs, n_vr, values, n_values) {
            Ok(s) => s,
            Err(e) => return i.error(&e),
        };
        for (&r, &v) in vr.iter().zip(val) {
            let Some(d) = var::<M>(r).filter(|d| is_kind(&d.kind)) else {
                return i.error(&format!(
                    "{function}: no variable of this type with value reference {r}"
                ));
            };
            if !may_set(i.state, d.causality, d.variability) {
                let s = i.state;
                return i.error(&format!("`{}` cannot be set in state {s:?}", d.name));
            }
            if let Err(e) = check(d, v).and_then(|()| write(&mut i.model, r, v)) {
                return i.error(&format!("`{}`: {e}", d.name));
            }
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
        "fmi3GetFloat64",
        vrs,
        n_vr,
        values,
        n_values,
        |i, r| {
            if r == 0 {
                Ok(i.time_s)
            } else {
                i.model.get_f64(r)
            }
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
    let check = |d: &crate::Var, v: f64| {
        if !v.is_finite() {
            return Err(format!("{v}: inputs and parameters must be finite"));
        }
        if let Kind::Float64 { min, max, .. } = d.kind {
            if min.is_some_and(|m| v < m) || max.is_some_and(|m| v > m) {
                return Err(format!(
                    "{v} is outside [{}, {}]",
                    min.unwrap_or(f64::NEG_INFINITY),
                    max.unwrap_or(f64::INFINITY)
                ));
            }
        }
        Ok(())
    };
    set_values::<M, f64>(
        instance,
        "fmi3SetFloat64",
        vrs,
        n_vr,
        values,
        n_values,
        |k| matches!(k, Kind::Float64 { .. }),
        check,
        |m, r, v| m.set_f64(r, v),
    )
}

pub unsafe fn get_boolean<M: Slave>(
    instance: fmi3Instance,
    vrs: *const fmi3ValueReference,
    n_vr: usize,
    values: *mut bool,
    n_values: usize,
) -> fmi3Status {
    get_values::<M, bool>(
        instance,
        "fmi3GetBoolean",
        vrs,
        n_vr,
        values,
        n_values,
        |i, r| i.model.get_bool(r),
    )
}

pub unsafe fn set_boolean<M: Slave>(
    instance: fmi3Instance,
    vrs: *const fmi3ValueReference,
    n_vr: usize,
    values: *const bool,
    n_values: usize,
) -> fmi3Status {
    set_values::<M, bool>(
        instance,
        "fmi3SetBoolean",
        vrs,
        n_vr,
        values,
        n_values,
        |k| matches!(k, Kind::Boolean { .. }),
        |_, _| Ok(()),
        |m, r, v| m.set_bool(r, v),
    )
}

/// A saved instance: the model and the time.
struct Saved<M> {
    model: M,
    time_s: f64,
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
        let saved = Saved {
            model: i.model.clone(),
            time_s: i.time_s,
        };
        if !(*state).is_null() {
            drop(Box::from_raw(*state as *mut Saved<M>));
        }
        *state = Box::into_raw(Box::new(saved)) as fmi3FMUState;
        OK
    })
}

pub unsafe fn set_fmu_state<M: Slave>(instance: fmi3Instance, state: fmi3FMUState) -> fmi3Status {
    with::<M>(instance, "fmi3SetFMUState", |i| {
        if state.is_null() {
            return i.error("fmi3SetFMUState: NULL state");
        }
        if let Err(s) = i.require(
            &[
                State::Instantiated,
                State::Initialization,
                State::Step,
                State::Terminated,
            ],
            "fmi3SetFMUState",
        ) {
            return s;
        }
        let saved = &*(state as *const Saved<M>);
        i.model = saved.model.clone();
        i.time_s = saved.time_s;
        OK
    })
}

pub unsafe fn free_fmu_state<M: Slave>(
    instance: fmi3Instance,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    with::<M>(instance, "fmi3FreeFMUState", |_| {
        if !state.is_null() && !(*state).is_null() {
            drop(Box::from_raw(*state as *mut Saved<M>));
            *state = std::ptr::null_mut();
        }
        OK
    })
}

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
        if !(h > 0.0) || !h.is_finite() {
            return i.error(&format!("communication step {h} must be > 0"));
        }
        let tol = 1e-9 * h.max(i.time_s.abs() * 1e-6);
        if (t - i.time_s).abs() > tol.max(1e-12) {
            let now = i.time_s;
            return i.error(&format!(
                "time discontinuity: currentCommunicationPoint {t} but the FMU is at {now}"
            ));
        }
        if i.stop_time_s.is_some_and(|s| t + h > s + 1e-9 * h) {
            return i.error(&format!(
                "step to {} passes the stop time {}",
                t + h,
                i.stop_time_s.unwrap_or_default()
            ));
        }
        match i.model.step(i.time_s, h) {
            Ok(()) => {
                i.time_s += h;
                if !last_successful.is_null() {
                    *last_successful = i.time_s;
                }
                OK
            }
            Err(e) => {
                i.state = State::Failed;
                i.error(&format!("step failed at t = {t}: {e}"))
            }
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Info, Var};

    /// A model that panics when stepped.
    #[derive(Clone)]
    struct Boom;

    static VARS: [Var; 0] = [];

    impl Slave for Boom {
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
            Boom
        }
        fn get_f64(&self, _: u32) -> Result<f64, String> {
            Ok(0.0)
        }
        fn set_f64(&mut self, _: u32, _: f64) -> Result<(), String> {
            Ok(())
        }
        fn initialize(&mut self, _: f64) -> Result<(), String> {
            Ok(())
        }
        fn step(&mut self, _: f64, _: f64) -> Result<(), String> {
            panic!("model bug")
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
                false,
                std::ptr::null_mut(),
                Some(record),
            );
            assert!(!i.is_null());
            assert_eq!(enter_initialization::<Boom>(i, 0.0, false, 0.0), OK);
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
