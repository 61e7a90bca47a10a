//! The FMU-state functions of FMI 2.0 (get, set, free, serialize, deserialize) for any
//! [`FmuModel`]: an `fmi2FMUstate` is a handle tagged with its model's number.
#![allow(clippy::missing_safety_doc)]

use super::super::*;
use super::{with_instance, Instance};
use crate::handles::{array, array_mut, null_array};
use crate::instance::FmuModel;
use crate::standard::Fmi2;
use crate::state::Call;
use libc::size_t;

unsafe fn state_handle<'a, M: FmuModel>(
    state: Fmi2FmuState,
) -> Option<&'a mut crate::handles::StateHandle<M, Fmi2>> {
    crate::handles::state_handle::<M, Fmi2>(state)
}

fn bad_state<M: FmuModel>(s: &Instance<M>, function: &str) -> Fmi2Status {
    s.refuse_call(
        Fmi2Status::Error,
        function,
        &format!(
            "argument FMUstate is NULL or not an FMU state of {} (or was freed)",
            M::description().model_identifier
        ),
    )
}

/// [`with_instance`] for the FMU-state functions that share the allowed states of
/// fmi2SetFMUstate: the state-machine check first.
fn with_state_call<M: FmuModel>(
    c: Fmi2Component,
    function: &'static str,
    f: impl FnOnce(&mut Instance<M>) -> Fmi2Status,
) -> Fmi2Status {
    with_instance::<M>(c, function, |s| {
        match s.check_call(Call::SetFmuState, function) {
            Fmi2Status::Ok => f(s),
            status => status,
        }
    })
}

/// `fmi2GetFMUstate`: a new state in `*state` if it is NULL, else the state there is
/// overwritten.
pub unsafe fn get_fmu_state<M: FmuModel>(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    const F: &str = "fmi2GetFMUstate";
    with_instance::<M>(c, F, |s| {
        if state.is_null() {
            return s.refuse_call(Fmi2Status::Error, F, "argument FMUstate* is NULL");
        }
        if !(*state).is_null() && state_handle::<M>(*state).is_none() {
            return bad_state(s, F);
        }
        match s.get_fmu_state() {
            Ok(snapshot) => {
                crate::handles::store_state::<M, Fmi2>(state, snapshot);
                Fmi2Status::Ok
            }
            Err(status) => status,
        }
    })
}

/// `fmi2SetFMUstate`.
pub unsafe fn set_fmu_state<M: FmuModel>(c: Fmi2Component, state: Fmi2FmuState) -> Fmi2Status {
    const F: &str = "fmi2SetFMUstate";
    with_state_call::<M>(c, F, |s| match state_handle::<M>(state) {
        Some(h) => s.set_fmu_state(&h.snapshot),
        None => bad_state(s, F),
    })
}

/// `fmi2FreeFMUstate`: frees `*state` and sets it to NULL; a NULL `*state` is nothing to free.
pub unsafe fn free_fmu_state<M: FmuModel>(
    c: Fmi2Component,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    const F: &str = "fmi2FreeFMUstate";
    with_state_call::<M>(c, F, |s| {
        if state.is_null() {
            return s.refuse_call(Fmi2Status::Error, F, "argument FMUstate* is NULL");
        }
        if (*state).is_null() {
            return Fmi2Status::Ok;
        }
        if state_handle::<M>(*state).is_none() {
            return bad_state(s, F);
        }
        crate::handles::free_state::<M, Fmi2>(*state);
        *state = std::ptr::null_mut();
        Fmi2Status::Ok
    })
}

/// `fmi2SerializedFMUstateSize`.
pub unsafe fn serialized_fmu_state_size<M: FmuModel>(
    c: Fmi2Component,
    state: Fmi2FmuState,
    size: *mut size_t,
) -> Fmi2Status {
    const F: &str = "fmi2SerializedFMUstateSize";
    with_state_call::<M>(c, F, |s| {
        let Some(h) = state_handle::<M>(state) else {
            return bad_state(s, F);
        };
        if size.is_null() {
            return s.refuse_call(Fmi2Status::Error, F, "argument size is NULL");
        }
        match s.serialize_fmu_state(F, &h.snapshot) {
            Ok(bytes) => {
                *size = bytes.len();
                Fmi2Status::Ok
            }
            Err(status) => status,
        }
    })
}

/// `fmi2SerializeFMUstate`.
pub unsafe fn serialize_fmu_state<M: FmuModel>(
    c: Fmi2Component,
    state: Fmi2FmuState,
    bytes: *mut Fmi2Byte,
    size: size_t,
) -> Fmi2Status {
    const F: &str = "fmi2SerializeFMUstate";
    with_state_call::<M>(c, F, |s| {
        let Some(h) = state_handle::<M>(state) else {
            return bad_state(s, F);
        };
        let data = match s.serialize_fmu_state(F, &h.snapshot) {
            Ok(d) => d,
            Err(status) => return status,
        };
        if size < data.len() {
            return s.refuse_call(
                Fmi2Status::Error,
                F,
                &format!(
                    "the buffer holds {size} bytes, the state needs {} (ask fmi2SerializedFMUstateSize)",
                    data.len()
                ),
            );
        }
        let Some(out) = array_mut(bytes, data.len()) else {
            return null_array(s, F, "serializedState", size);
        };
        for (o, d) in out.iter_mut().zip(&data) {
            *o = *d as Fmi2Byte;
        }
        Fmi2Status::Ok
    })
}

/// `fmi2DeSerializeFMUstate`.
pub unsafe fn deserialize_fmu_state<M: FmuModel>(
    c: Fmi2Component,
    bytes: *const Fmi2Byte,
    size: size_t,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    const F: &str = "fmi2DeSerializeFMUstate";
    with_state_call::<M>(c, F, |s| {
        if state.is_null() {
            return s.refuse_call(Fmi2Status::Error, F, "argument FMUstate* is NULL");
        }
        if !(*state).is_null() && state_handle::<M>(*state).is_none() {
            return bad_state(s, F);
        }
        let Some(data) = array(bytes as *const u8, size) else {
            return null_array(s, F, "serializedState", size);
        };
        match s.deserialize_fmu_state(data) {
            Ok(snapshot) => {
                crate::handles::store_state::<M, Fmi2>(state, snapshot);
                Fmi2Status::Ok
            }
            Err(status) => status,
        }
    })
}
