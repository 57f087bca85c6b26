//! A conformance check every FMU runs in its tests, through the same functions its C exports call:
//! wrong call order, non-finite and out-of-range values, a multi-value set refused whole, Boolean
//! bytes, every parameter and input just outside its bounds, unknown log categories, outputs in
//! Initialization Mode, bad steps (NaN/time discontinuity), wrong token, NULL logger, unsupported
//! functions, two instances bit-identical, rollback by FMU state and by a serialized FMU state.
use crate::api::*;
use crate::sys::*;
use crate::{Causality, Kind, Slave};
use std::ffi::CString;
use std::ptr::{null, null_mut};

const OK: fmi3Status = fmi3Status_fmi3OK;
const ERROR: fmi3Status = fmi3Status_fmi3Error;

unsafe extern "C" fn quiet(
    _: fmi3InstanceEnvironment,
    _: fmi3Status,
    _: fmi3String,
    _: fmi3String,
) {
}

fn new<M: Slave>(token: &str) -> fmi3Instance {
    let (name, tok) = (
        CString::new("conformance").unwrap(),
        CString::new(token).unwrap(),
    );
    unsafe { instantiate::<M>(name.as_ptr(), tok.as_ptr(), 0, 0, null_mut(), Some(quiet)) }
}

/// An initialised instance; `prepare` sets what initialisation needs (e.g. wheel positions).
fn ready<M: Slave>(prepare: &dyn Fn(fmi3Instance)) -> fmi3Instance {
    let i = new::<M>(M::INFO.instantiation_token);
    assert!(!i.is_null(), "instantiation with the right token");
    prepare(i);
    unsafe {
        assert_eq!(enter_initialization::<M>(i, 0.0, 0, 0.0), OK);
        let init = outputs::<M>(i);
        assert!(
            init.iter().all(|b| f64::from_bits(*b).is_finite()),
            "outputs readable and finite in Initialization Mode"
        );
        assert_eq!(
            exit_initialization::<M>(i),
            OK,
            "initialisation with the defaults"
        );
    }
    i
}

fn step<M: Slave>(i: fmi3Instance, t: f64, h: f64) -> fmi3Status {
    let (mut a, mut b, mut c, mut d) = (false, false, false, 0.0);
    unsafe { do_step::<M>(i, t, h, &mut a, &mut b, &mut c, &mut d) }
}

fn set<M: Slave>(i: fmi3Instance, vr: u32, v: f64) -> fmi3Status {
    unsafe { set_float64::<M>(i, &vr, 1, &v, 1) }
}

fn get<M: Slave>(i: fmi3Instance, vr: u32) -> f64 {
    let mut x = f64::NAN;
    assert_eq!(unsafe { get_float64::<M>(i, &vr, 1, &mut x, 1) }, OK);
    x
}

fn outputs<M: Slave>(i: fmi3Instance) -> Vec<u64> {
    M::variables()
        .iter()
        .filter(|v| v.causality == Causality::Output && matches!(v.kind, Kind::Float64 { .. }))
        .map(|v| {
            let mut x = f64::NAN;
            assert_eq!(unsafe { get_float64::<M>(i, &v.vr, 1, &mut x, 1) }, OK);
            x.to_bits()
        })
        .collect()
}

/// Every parameter and input is refused just outside its `min`/`max` (and an Enumeration off its
/// items), before initialization, leaving the start value in place.
fn outside_bounds_refused<M: Slave>(i: fmi3Instance) {
    let settable = |v: &&crate::Var| matches!(v.causality, Causality::Parameter | Causality::Input);
    for v in M::variables().iter().filter(settable) {
        let refused = |status: fmi3Status, what: &str| {
            assert_eq!(status, ERROR, "`{}`: {what} accepted", v.name);
        };
        match v.kind {
            Kind::Float64 { min, max, .. } => {
                for (bound, dir) in [(min, -1.0), (max, 1.0)] {
                    if let Some(b) = bound {
                        let x = b + dir * (b.abs() * 1e-6).max(f64::MIN_POSITIVE);
                        refused(set::<M>(i, v.vr, x), "a value outside [min, max]");
                    }
                }
            }
            Kind::Int32 { min, max, .. } => {
                for x in [
                    min.and_then(|m| m.checked_sub(1)),
                    max.and_then(|m| m.checked_add(1)),
                ]
                .into_iter()
                .flatten()
                {
                    refused(
                        unsafe { set_int32::<M>(i, &v.vr, 1, &x, 1) },
                        "an Int32 outside [min, max]",
                    );
                }
            }
            Kind::Enumeration { ty, .. } => {
                let off = ty.items.iter().map(|(_, k, _)| *k).max().unwrap_or(0) + 1;
                refused(
                    unsafe { set_int64::<M>(i, &v.vr, 1, &off, 1) },
                    "a value that is not an item",
                );
            }
            Kind::Boolean { .. } => {}
        }
    }
}

/// Runs every check; `h` is a communication step the model accepts.
pub fn check<M: Slave>(prepare: &dyn Fn(fmi3Instance), h: f64) {
    assert!(new::<M>("{wrong token}").is_null(), "wrong token refused");
    let (name, tok) = (
        CString::new("n").unwrap(),
        CString::new(M::INFO.instantiation_token).unwrap(),
    );
    let i = unsafe { instantiate::<M>(name.as_ptr(), tok.as_ptr(), 0, 0, null_mut(), None) };
    assert!(!i.is_null(), "NULL logger tolerated");
    assert_eq!(step::<M>(i, 0.0, h), ERROR, "doStep before initialisation");
    assert_eq!(
        unsafe { exit_initialization::<M>(i) },
        ERROR,
        "exit before enter"
    );
    let (bad, good) = (
        CString::new("logNoSuchThing").unwrap(),
        CString::new("logEvents").unwrap(),
    );
    unsafe {
        assert_eq!(
            set_debug_logging::<M>(i, 1, 1, &bad.as_ptr()),
            ERROR,
            "unknown log category"
        );
        assert_eq!(
            set_debug_logging::<M>(i, 1, 1, &good.as_ptr()),
            OK,
            "known log category"
        );
        assert_eq!(
            set_debug_logging::<M>(i, 2, 0, null()),
            OK,
            "all categories, byte 2 = true"
        );
    }
    if let Some(b) = M::variables()
        .iter()
        .find(|v| v.causality == Causality::Parameter && matches!(v.kind, Kind::Boolean { .. }))
    {
        let (two, zero) = (2u8, 0u8);
        let mut back = false;
        unsafe {
            assert_eq!(set_boolean::<M>(i, &b.vr, 1, &two, 1), OK, "Boolean byte 2");
            assert_eq!(get_boolean::<M>(i, &b.vr, 1, &mut back, 1), OK);
            assert!(back, "a non-zero byte is true");
            assert_eq!(set_boolean::<M>(i, &b.vr, 1, &zero, 1), OK);
            assert_eq!(get_boolean::<M>(i, &b.vr, 1, &mut back, 1), OK);
            assert!(!back, "byte 0 is false");
            let start = matches!(b.kind, Kind::Boolean { start: Some(true) }) as u8;
            assert_eq!(set_boolean::<M>(i, &b.vr, 1, &start, 1), OK);
        }
    }
    outside_bounds_refused::<M>(i);
    unsafe { free_instance::<M>(i) };

    let i = ready::<M>(prepare);
    let input = M::variables()
        .iter()
        .find(|v| v.causality == Causality::Input && matches!(v.kind, Kind::Float64 { .. }));
    if let Some(v) = input {
        assert_eq!(set::<M>(i, v.vr, f64::NAN), ERROR, "NaN input");
        assert_eq!(set::<M>(i, v.vr, f64::INFINITY), ERROR, "+inf input");
        assert_eq!(set::<M>(i, v.vr, f64::NEG_INFINITY), ERROR, "-inf input");
        let before = get::<M>(i, v.vr);
        let (vrs, vals) = ([v.vr, v.vr], [before + 1.0, f64::NAN]);
        assert_eq!(
            unsafe { set_float64::<M>(i, vrs.as_ptr(), 2, vals.as_ptr(), 2) },
            ERROR,
            "a multi-value set with one NaN"
        );
        assert_eq!(
            get::<M>(i, v.vr).to_bits(),
            before.to_bits(),
            "nothing of a refused multi-value set is applied"
        );
    }
    if let Some(p) = M::variables()
        .iter()
        .find(|v| v.causality == Causality::Parameter && matches!(v.kind, Kind::Float64 { .. }))
    {
        assert_eq!(
            set::<M>(i, p.vr, 1.0),
            ERROR,
            "fixed parameter after initialisation"
        );
    }
    assert_eq!(step::<M>(i, 0.0, -h), ERROR, "negative step");
    assert_eq!(step::<M>(i, 0.0, 0.0), ERROR, "zero step");
    assert_eq!(step::<M>(i, 1.0, h), ERROR, "time discontinuity");
    assert_eq!(step::<M>(i, f64::NAN, h), ERROR, "NaN communication point");
    assert_eq!(step::<M>(i, 0.0, f64::NAN), ERROR, "NaN step");
    assert_eq!(step::<M>(i, 0.0, f64::INFINITY), ERROR, "infinite step");
    assert_eq!(
        unsafe { unsupported::<M>(i, "fmi3GetContinuousStates") },
        ERROR,
        "Model Exchange function"
    );
    assert_eq!(
        unsafe { get_float64::<M>(i, null(), 1, null_mut(), 1) },
        ERROR,
        "NULL arrays"
    );
    unsafe { free_instance::<M>(i) };

    // Two instances interleaved give bit-identical outputs to each other, and a rollback repeats a step.
    let (a, b) = (ready::<M>(prepare), ready::<M>(prepare));
    for k in 0..5 {
        let t = k as f64 * h;
        assert_eq!(step::<M>(a, t, h), OK);
        assert_eq!(step::<M>(b, t, h), OK);
    }
    assert_eq!(
        outputs::<M>(a),
        outputs::<M>(b),
        "two instances agree bit for bit"
    );
    let mut saved: fmi3FMUState = null_mut();
    assert_eq!(unsafe { get_fmu_state::<M>(a, &mut saved) }, OK);
    assert_eq!(step::<M>(a, 5.0 * h, h), OK);
    let after = outputs::<M>(a);
    assert_eq!(unsafe { set_fmu_state::<M>(a, saved) }, OK);
    assert_eq!(step::<M>(a, 5.0 * h, h), OK);
    assert_eq!(outputs::<M>(a), after, "rollback reproduces the step");
    // Serialized and deserialized, the state continues identically in the other instance.
    let mut size = 0;
    assert_eq!(
        unsafe { serialized_fmu_state_size::<M>(a, saved, &mut size) },
        OK
    );
    let mut buf = vec![0u8; size];
    assert_eq!(
        unsafe { serialize_fmu_state::<M>(a, saved, buf.as_mut_ptr(), size) },
        OK
    );
    let mut copy: fmi3FMUState = null_mut();
    assert_eq!(
        unsafe { deserialize_fmu_state::<M>(b, buf.as_ptr(), size, &mut copy) },
        OK
    );
    assert_eq!(unsafe { set_fmu_state::<M>(b, copy) }, OK);
    assert_eq!(step::<M>(b, 5.0 * h, h), OK);
    assert_eq!(
        outputs::<M>(b),
        after,
        "serialize -> deserialize -> identical continuation"
    );
    for cut in [0, 8, size / 2, size - 1] {
        let mut junk: fmi3FMUState = null_mut();
        assert_eq!(
            unsafe { deserialize_fmu_state::<M>(b, buf.as_ptr(), cut, &mut junk) },
            ERROR,
            "truncated serialized state"
        );
    }
    unsafe {
        assert_eq!(free_fmu_state::<M>(b, &mut copy), OK);
        assert_eq!(free_fmu_state::<M>(a, &mut saved), OK);
        assert_eq!(terminate::<M>(a), OK);
        assert_eq!(step::<M>(a, 6.0 * h, h), ERROR, "doStep after terminate");
        assert_eq!(reset::<M>(a), OK);
        free_instance::<M>(a);
        free_instance::<M>(b);
    }
}

/// Checks an FMU's reference result: `csv` (a header line, then numbers) matches the committed
/// `dir/file` to a relative 1e-5, line by line; with `UPDATE_REF` set it rewrites the file first.
pub fn check_reference_csv(dir: &str, file: &str, csv: &str) {
    let path = std::path::Path::new(dir).join(file);
    if std::env::var_os("UPDATE_REF").is_some() {
        std::fs::write(&path, csv).unwrap();
    }
    let committed = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("{file}: {e} (UPDATE_REF=1 writes it)"));
    assert_eq!(
        committed.lines().count(),
        csv.lines().count(),
        "{file}: line count"
    );
    for (a, b) in committed.lines().zip(csv.lines()).skip(1) {
        for (x, y) in a.split(',').zip(b.split(',')) {
            let (x, y): (f64, f64) = (x.parse().unwrap(), y.parse().unwrap());
            assert!((x - y).abs() <= 1e-5 * x.abs().max(1e-9), "{a}\n{b}");
        }
    }
}
