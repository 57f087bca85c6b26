//! `fmi3Get*` / `fmi3Set*`: every value checked (type, causality and variability against the state,
//! bounds, the model's own checks) before anything is applied.
#![allow(clippy::missing_safety_doc)]
use super::*;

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
