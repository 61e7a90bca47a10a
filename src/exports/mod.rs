//! The exported functions' bodies that FMI 2.0 and FMI 3.0 share, for any [`FmuModel`]: the
//! instance pointer, every array pointer and length, the debug-logging categories, the Get and
//! Set value arrays, the FMU-state functions. Each version's module ([`crate::fmi2::exports`],
//! [`crate::fmi3::exports`]) adds what is its own (instantiation, initialization, the step and
//! its outputs, the functions it does not support) and calls these with its C types.
//!
//! # Safety
//!
//! The functions are `unsafe` because they take raw pointers. Their contract is the
//! standard's: an instance is NULL or a pointer returned by the instantiation function and not
//! yet freed, and each array holds at least the length passed with it. Within that contract no
//! call can cause undefined behaviour; NULL pointers and a NULL or foreign instance are
//! detected and answered with the Error status.
#![allow(clippy::missing_safety_doc)]

use crate::handles::{array, array_mut, component, free_component, null_array, Handle};
use crate::instance::{FmuModel, Instance};
use crate::standard::Standard;
use crate::state::Call;
use crate::status::Status;
use libc::{c_char, size_t};
use std::ffi::CStr;
use std::panic::{catch_unwind, AssertUnwindSafe};

mod fmu_state;
mod model_exchange;
pub use fmu_state::*;
pub use model_exchange::*;

pub(crate) use crate::handles::with_instance;

/// SetDebugLogging: the categories named (all when there are none) switched on or off.
pub unsafe fn set_debug_logging<M: FmuModel, V: Standard>(
    c: Handle,
    logging_on: bool,
    n_categories: size_t,
    categories: *const *const c_char,
) -> Status {
    let f = V::name(Call::SetDebugLogging);
    with_instance::<M, V>(c, f, |s| {
        let Some(list) = array(categories, n_categories) else {
            return null_array(s, f, "categories", n_categories);
        };
        let mut names = Vec::with_capacity(list.len());
        for (i, &p) in list.iter().enumerate() {
            if p.is_null() {
                return s.refuse_call(Status::Error, f, &format!("categories[{i}] is NULL"));
            }
            match CStr::from_ptr(p).to_str() {
                Ok(name) => names.push(name),
                Err(_) => {
                    return s.refuse_call(
                        Status::Error,
                        f,
                        &format!("categories[{i}] is not UTF-8"),
                    )
                }
            }
        }
        s.set_debug_logging(logging_on, &names)
    })
}

/// The instance name passed to an instantiation function, if it is a string.
pub unsafe fn instance_name<'a>(name: *const c_char) -> Option<&'a str> {
    if name.is_null() {
        None
    } else {
        CStr::from_ptr(name).to_str().ok()
    }
}

/// FreeInstance: a NULL or foreign instance is ignored.
pub unsafe fn free_instance<M: FmuModel, V: Standard>(c: Handle) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        let Some(comp) = component::<M, V>(c) else {
            return;
        };
        if comp
            .instance
            .check_call(Call::FreeInstance, V::name(Call::FreeInstance))
            != Status::Ok
        {
            return;
        }
        free_component::<M, V>(c);
    }));
}

pub unsafe fn exit_initialization_mode<M: FmuModel, V: Standard>(c: Handle) -> Status {
    with_instance::<M, V>(c, V::name(Call::ExitInitializationMode), |s| {
        s.exit_initialization_mode()
    })
}

pub unsafe fn terminate<M: FmuModel, V: Standard>(c: Handle) -> Status {
    with_instance::<M, V>(c, V::name(Call::Terminate), |s| s.terminate())
}

pub unsafe fn reset<M: FmuModel, V: Standard>(c: Handle) -> Status {
    with_instance::<M, V>(c, V::name(Call::Reset), |s| s.reset())
}

/// The typed Get of the generic instance (`Instance::get_real` and the others).
pub type Getter<M, V, T> = fn(&mut Instance<M, V>, &[u32], &mut [T]) -> Status;
/// The typed Set of the generic instance.
pub type Setter<M, V, T> = fn(&mut Instance<M, V>, &[u32], &[T]) -> Status;

/// The number of values a Get or Set call of FMI 3.0 passes (`nValues`), checked against the
/// number of value references: every variable of these FMUs is a scalar.
fn check_n_values<M: FmuModel, V: Standard>(
    s: &Instance<M, V>,
    function: &str,
    nvr: size_t,
    n_values: Option<size_t>,
) -> Result<(), Status> {
    match n_values {
        Some(n) if n != nvr => Err(s.refuse_call(
            Status::Error,
            function,
            &format!(
                "nValues = {n}, but the {nvr} value references are all scalars: expected nValues = {nvr}"
            ),
        )),
        _ => Ok(()),
    }
}

/// A Get or Set call on a live instance in a state that allows it: `nValues` (FMI 3.0) and the
/// value references checked, then `then` with the instance, the function's name and the
/// references.
unsafe fn with_references<M: FmuModel, V: Standard>(
    c: Handle,
    function: Call,
    vr: *const u32,
    nvr: size_t,
    n_values: Option<size_t>,
    then: impl FnOnce(&mut Instance<M, V>, &'static str, &[u32]) -> Status,
) -> Status {
    let f = V::name(function);
    with_instance::<M, V>(c, f, |s| {
        if let Err(status) = check_n_values(s, f, nvr, n_values) {
            return status;
        }
        match array(vr, nvr) {
            Some(vrs) => then(s, f, vrs),
            None => null_array(s, f, "valueReferences", nvr),
        }
    })
}

/// The common part of the Get functions: the pointers and lengths, then `getter`. `T` is the
/// C element type of the values array.
pub unsafe fn get_values<M: FmuModel, V: Standard, T>(
    c: Handle,
    function: Call,
    vr: *const u32,
    nvr: size_t,
    value: *mut T,
    n_values: Option<size_t>,
    getter: Getter<M, V, T>,
) -> Status {
    with_references::<M, V>(
        c,
        function,
        vr,
        nvr,
        n_values,
        |s, f, vrs| match array_mut(value, nvr) {
            Some(values) => getter(s, vrs, values),
            None => null_array(s, f, "values", nvr),
        },
    )
}

/// The common part of the Set functions: the pointers and lengths, then `setter`.
pub unsafe fn set_values<M: FmuModel, V: Standard, T>(
    c: Handle,
    function: Call,
    vr: *const u32,
    nvr: size_t,
    value: *const T,
    n_values: Option<size_t>,
    setter: Setter<M, V, T>,
) -> Status {
    with_references::<M, V>(c, function, vr, nvr, n_values, |s, f, vrs| {
        match array(value, nvr) {
            Some(values) => setter(s, vrs, values),
            None => null_array(s, f, "values", nvr),
        }
    })
}

/// Get and Set functions of a type this FMU has no variables of (String; in FMI 3.0 also
/// Float32, the 8-, 16- and 64-bit and unsigned integers, Binary, Clock): the state check, then
/// every value reference refused with its variable's real type (none is OK).
#[allow(clippy::too_many_arguments)]
pub unsafe fn no_variables_of_type<M: FmuModel, V: Standard>(
    c: Handle,
    function: &'static str,
    type_name: &'static str,
    call: Call,
    vr: *const u32,
    nvr: size_t,
    values_given: bool,
    n_values: Option<size_t>,
) -> Status {
    with_instance::<M, V>(c, function, |s| {
        if let Err(status) = check_n_values(s, function, nvr, n_values) {
            return status;
        }
        let Some(vrs) = array(vr, nvr) else {
            return null_array(s, function, "valueReferences", nvr);
        };
        if nvr > 0 && !values_given {
            return null_array(s, function, "values", nvr);
        }
        s.no_variables_of_type(function, type_name, call, vrs)
    })
}

/// A function whose interface or capability this FMU does not have: the state check, then the
/// Error status with `reason`.
pub unsafe fn unsupported<M: FmuModel, V: Standard>(
    c: Handle,
    function: &'static str,
    call: Call,
    reason: &str,
) -> Status {
    with_instance::<M, V>(c, function, |s| s.unsupported(function, call, reason))
}
