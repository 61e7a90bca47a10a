//! The FMU-state functions (get, set, free, serialize, deserialize), the same in FMI 2.0 and
//! 3.0 but for the names, for any [`FmuModel`]: an FMU state is a handle tagged with its model's
//! and its standard's numbers.
#![allow(clippy::missing_safety_doc)]

use super::with_instance;
use crate::handles::{array, array_mut, free_state, null_array, state_handle, store_state, Handle};
use crate::instance::{FmuModel, Instance};
use crate::standard::Standard;
use crate::state::Call;
use crate::status::Status;
use libc::size_t;

fn bad_state<M: FmuModel, V: Standard>(s: &Instance<M, V>, function: &str) -> Status {
    s.refuse_call(
        Status::Error,
        function,
        &format!(
            "argument FMUstate is NULL or not an FMU state of {} (or was freed)",
            M::description().model_identifier
        ),
    )
}

/// [`with_instance`] for the FMU-state functions that share the allowed states of
/// SetFMUState: the state-machine check first.
fn with_state_call<M: FmuModel, V: Standard>(
    c: Handle,
    function: &'static str,
    f: impl FnOnce(&mut Instance<M, V>) -> Status,
) -> Status {
    with_instance::<M, V>(c, function, |s| {
        match s.check_call(Call::SetFmuState, function) {
            Status::Ok => f(s),
            status => status,
        }
    })
}

/// GetFMUState: a new state in `*state` if it is NULL, else the state there is overwritten.
pub unsafe fn get_fmu_state<M: FmuModel, V: Standard>(c: Handle, state: *mut Handle) -> Status {
    let f = V::name(Call::GetFmuState);
    with_instance::<M, V>(c, f, |s| {
        if state.is_null() {
            return s.refuse_call(Status::Error, f, "argument FMUstate* is NULL");
        }
        if !(*state).is_null() && state_handle::<M, V>(*state).is_none() {
            return bad_state(s, f);
        }
        match s.get_fmu_state() {
            Ok(snapshot) => {
                store_state::<M, V>(state, snapshot);
                Status::Ok
            }
            Err(status) => status,
        }
    })
}

/// SetFMUState.
pub unsafe fn set_fmu_state<M: FmuModel, V: Standard>(c: Handle, state: Handle) -> Status {
    let f = V::name(Call::SetFmuState);
    with_state_call::<M, V>(c, f, |s| match state_handle::<M, V>(state) {
        Some(h) => s.set_fmu_state(&h.snapshot),
        None => bad_state(s, f),
    })
}

/// FreeFMUState: frees `*state` and sets it to NULL; a NULL `*state` is nothing to free.
pub unsafe fn free_fmu_state<M: FmuModel, V: Standard>(c: Handle, state: *mut Handle) -> Status {
    let f = V::name(Call::FreeFmuState);
    with_state_call::<M, V>(c, f, |s| {
        if state.is_null() {
            return s.refuse_call(Status::Error, f, "argument FMUstate* is NULL");
        }
        if (*state).is_null() {
            return Status::Ok;
        }
        if state_handle::<M, V>(*state).is_none() {
            return bad_state(s, f);
        }
        free_state::<M, V>(*state);
        *state = std::ptr::null_mut();
        Status::Ok
    })
}

/// SerializedFMUStateSize.
pub unsafe fn serialized_fmu_state_size<M: FmuModel, V: Standard>(
    c: Handle,
    state: Handle,
    size: *mut size_t,
) -> Status {
    let f = V::name(Call::SerializedFmuStateSize);
    with_state_call::<M, V>(c, f, |s| {
        let Some(h) = state_handle::<M, V>(state) else {
            return bad_state(s, f);
        };
        if size.is_null() {
            return s.refuse_call(Status::Error, f, "argument size is NULL");
        }
        match s.serialize_fmu_state(f, &h.snapshot) {
            Ok(bytes) => {
                *size = bytes.len();
                Status::Ok
            }
            Err(status) => status,
        }
    })
}

/// SerializeFMUState.
pub unsafe fn serialize_fmu_state<M: FmuModel, V: Standard>(
    c: Handle,
    state: Handle,
    bytes: *mut u8,
    size: size_t,
) -> Status {
    let f = V::name(Call::SerializeFmuState);
    with_state_call::<M, V>(c, f, |s| {
        let Some(h) = state_handle::<M, V>(state) else {
            return bad_state(s, f);
        };
        let data = match s.serialize_fmu_state(f, &h.snapshot) {
            Ok(d) => d,
            Err(status) => return status,
        };
        if size < data.len() {
            return s.refuse_call(
                Status::Error,
                f,
                &format!(
                    "the buffer holds {size} bytes, the state needs {} (ask {})",
                    data.len(),
                    V::name(Call::SerializedFmuStateSize)
                ),
            );
        }
        let Some(out) = array_mut(bytes, data.len()) else {
            return null_array(s, f, "serializedState", size);
        };
        for (o, d) in out.iter_mut().zip(&data) {
            *o = *d;
        }
        Status::Ok
    })
}

/// DeserializeFMUState.
pub unsafe fn deserialize_fmu_state<M: FmuModel, V: Standard>(
    c: Handle,
    bytes: *const u8,
    size: size_t,
    state: *mut Handle,
) -> Status {
    let f = V::name(Call::DeserializeFmuState);
    with_state_call::<M, V>(c, f, |s| {
        if state.is_null() {
            return s.refuse_call(Status::Error, f, "argument FMUstate* is NULL");
        }
        if !(*state).is_null() && state_handle::<M, V>(*state).is_none() {
            return bad_state(s, f);
        }
        let Some(data) = array(bytes, size) else {
            return null_array(s, f, "serializedState", size);
        };
        match s.deserialize_fmu_state(data) {
            Ok(snapshot) => {
                store_state::<M, V>(state, snapshot);
                Status::Ok
            }
            Err(status) => status,
        }
    })
}
