//! FMU states: get, set, free, and their serialised form (tagged with the model, checked on load).
#![allow(clippy::missing_safety_doc)]
use super::*;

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
