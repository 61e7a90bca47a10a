//! The exported `extern "C"` symbols: all 34 functions of the FMI 2.0 common and
//! Co-Simulation APIs, with the standard's exact C signatures.
//!
//! Every function catches panics (a caught panic logs, poisons the instance and answers
//! fmi2Fatal), checks the component and every pointer and length, then hands safe Rust values
//! to the generic [`Slave`]. One library serves every model of [`MODELS`]; `fmi2Instantiate`
//! picks the model by the GUID it is given.
//!
//! # Safety
//!
//! The functions are `unsafe` because they take raw pointers. Their contract is the FMI 2.0
//! standard's: a component is NULL or a pointer returned by `fmi2Instantiate` and not yet
//! freed, and each array holds at least the length passed with it. Within that contract no
//! call can cause undefined behaviour; NULL pointers and a NULL or foreign component are
//! detected and answered with fmi2Error.
#![allow(clippy::missing_safety_doc)]

use crate::fmi::instance::{Instance, Slave};
use crate::fmi::logger::{Category, Logger};
use crate::fmi::state::Call;
use crate::fmi::types::*;
use crate::fmus::{controller::ControllerFmu, pass_through::PassThroughFmu, plant::PlantFmu};
use libc::{c_char, size_t};
use std::ffi::CStr;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// One model this library can instantiate.
pub struct ModelEntry {
    pub model_identifier: &'static str,
    pub guid: &'static str,
    /// The final modelDescription.xml (GUID filled in), for fmu-pack.
    pub model_description_xml: &'static str,
    /// A model for measurements only (fmu-pack puts it in `dist/bench/`).
    pub bench_only: bool,
    /// The variable table (for the documentation fmu-pack writes into the FMU).
    pub description: &'static crate::fmi::description::ModelDescription,
    create: fn(Logger) -> Box<dyn Slave>,
}

/// One [`ModelEntry`] from its generated model-description module and its model type, so
/// that the GUID, the XML and the variable table always come from the same description.
macro_rules! model_entry {
    ($md:ident, $model:ty, bench_only: $bench:expr) => {
        ModelEntry {
            model_identifier: crate::md::$md::MODEL_IDENTIFIER,
            guid: crate::md::$md::GUID,
            model_description_xml: crate::md::$md::MODEL_DESCRIPTION_XML,
            description: &crate::md::$md::DESCRIPTION,
            bench_only: $bench,
            create: |logger| Box::new(Instance::<$model>::new(logger)),
        }
    };
}

/// The models of this library (immutable data, no global state).
pub static MODELS: &[ModelEntry] = &[
    model_entry!(flexible_joint_plant, PlantFmu, bench_only: false),
    model_entry!(flexible_joint_controller, ControllerFmu, bench_only: false),
    model_entry!(pass_through, PassThroughFmu, bench_only: true),
];

/// Marks a live component ("FJ-FMU" + version); cleared when the instance is freed.
const MAGIC: u64 = 0x464A_2D46_4D55_0001;

/// What an `fmi2Component` points to (`repr(C)`: the magic number comes first).
#[repr(C)]
struct Component {
    magic: u64,
    slave: Box<dyn Slave>,
}

/// The component behind `c`, or None for NULL or a pointer that is not a live component of
/// this library.
///
/// # Safety
/// `c` must be NULL or a pointer returned by `fmi2Instantiate` (the standard's contract);
/// the magic check catches the commonest violations (a freed instance whose memory was not
/// reused, another FMU's component) but cannot make arbitrary pointers safe.
unsafe fn component<'a>(c: Fmi2Component) -> Option<&'a mut Component> {
    if c.is_null() || !(c as usize).is_multiple_of(std::mem::align_of::<Component>()) {
        return None;
    }
    let comp = &mut *(c as *mut Component);
    (comp.magic == MAGIC).then_some(comp)
}

fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic".to_string()
    }
}

/// Runs `f` on the component behind `c`, turning a NULL or foreign component into fmi2Error
/// and a panic into fmi2Fatal.
fn with_slave(
    c: Fmi2Component,
    function: &'static str,
    f: impl FnOnce(&mut dyn Slave) -> Fmi2Status,
) -> Fmi2Status {
    let Some(comp) = (unsafe { component(c) }) else {
        // No instance, so no logger: nothing to log to.
        return Fmi2Status::Error;
    };
    let slave: *mut dyn Slave = &mut *comp.slave;
    match catch_unwind(AssertUnwindSafe(|| f(unsafe { &mut *slave }))) {
        Ok(status) => status,
        Err(payload) => {
            let slave = unsafe { &mut *slave };
            slave.poison();
            let text = format!(
                "{function}: internal error ({}); the instance is unusable, free it",
                panic_text(&*payload)
            );
            let _ = catch_unwind(AssertUnwindSafe(|| {
                slave
                    .logger()
                    .log(Fmi2Status::Fatal, Category::Fatal, &text)
            }));
            Fmi2Status::Fatal
        }
    }
}

/// A slice from a C array, checked: NULL is accepted only with length 0.
unsafe fn array<'a, T>(ptr: *const T, n: size_t) -> Option<&'a [T]> {
    if n == 0 {
        return Some(&[]);
    }
    if ptr.is_null() || n > (isize::MAX as usize) / std::mem::size_of::<T>().max(1) {
        return None;
    }
    Some(std::slice::from_raw_parts(ptr, n))
}

unsafe fn array_mut<'a, T>(ptr: *mut T, n: size_t) -> Option<&'a mut [T]> {
    if n == 0 {
        return Some(&mut []);
    }
    if ptr.is_null() || n > (isize::MAX as usize) / std::mem::size_of::<T>().max(1) {
        return None;
    }
    Some(std::slice::from_raw_parts_mut(ptr, n))
}

fn null_array(slave: &dyn Slave, function: &str, what: &str, n: size_t) -> Fmi2Status {
    slave.refuse_call(
        Fmi2Status::Error,
        function,
        &format!("argument {what} is NULL (or too long) with a length of {n}"),
    )
}

// ---------------------------------------------------------------------------------------------
// Common functions
// ---------------------------------------------------------------------------------------------

/// `const char* fmi2GetTypesPlatform(void)`.
#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

/// `const char* fmi2GetVersion(void)`.
#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2Status fmi2SetDebugLogging(fmi2Component, fmi2Boolean, size_t, const fmi2String[])`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: Fmi2Component,
    logging_on: Fmi2Boolean,
    n_categories: size_t,
    categories: *const Fmi2String,
) -> Fmi2Status {
    const F: &str = "fmi2SetDebugLogging";
    with_slave(c, F, |s| {
        let Some(list) = array(categories, n_categories) else {
            return null_array(s, F, "categories", n_categories);
        };
        let mut names = Vec::with_capacity(list.len());
        for (i, &p) in list.iter().enumerate() {
            if p.is_null() {
                return s.refuse_call(Fmi2Status::Error, F, &format!("categories[{i}] is NULL"));
            }
            match CStr::from_ptr(p).to_str() {
                Ok(name) => names.push(name),
                Err(_) => {
                    return s.refuse_call(
                        Fmi2Status::Error,
                        F,
                        &format!("categories[{i}] is not UTF-8"),
                    )
                }
            }
        }
        s.set_debug_logging(logging_on != FMI2_FALSE, &names)
    })
}

/// `fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String
/// fmuGUID, fmi2String fmuResourceLocation, const fmi2CallbackFunctions* functions,
/// fmi2Boolean visible, fmi2Boolean loggingOn)`.
#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: Fmi2String,
    fmu_type: Fmi2Type,
    fmu_guid: Fmi2String,
    _fmu_resource_location: Fmi2String,
    functions: *const Fmi2CallbackFunctions,
    _visible: Fmi2Boolean,
    logging_on: Fmi2Boolean,
) -> Fmi2Component {
    let result = catch_unwind(AssertUnwindSafe(|| {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        // Copy what is needed now: the caller's struct is only valid during this call.
        let callbacks = *functions;
        let Some(callback) = callbacks.logger else {
            return std::ptr::null_mut();
        };
        let name = if instance_name.is_null() {
            None
        } else {
            CStr::from_ptr(instance_name).to_str().ok()
        };
        let logger = Logger::new(
            callback,
            callbacks.component_environment,
            name.unwrap_or("?"),
            logging_on != FMI2_FALSE,
        );
        const F: &str = "fmi2Instantiate";
        let fail = |msg: String| {
            logger.log(Fmi2Status::Error, Category::Error, &format!("{F}: {msg}"));
            std::ptr::null_mut()
        };
        match name {
            None => return fail("instanceName is NULL or not UTF-8".into()),
            Some("") => return fail("instanceName is empty".into()),
            _ => {}
        }
        if fmu_type != FMI2_CO_SIMULATION {
            return fail(format!(
                "fmuType {fmu_type} requested, but this FMU supports fmi2CoSimulation ({FMI2_CO_SIMULATION}) only"
            ));
        }
        if fmu_guid.is_null() {
            return fail("fmuGUID is NULL".into());
        }
        let guid = CStr::from_ptr(fmu_guid).to_string_lossy();
        let Some(entry) = MODELS.iter().find(|m| m.guid == guid) else {
            let known: Vec<String> = MODELS
                .iter()
                .map(|m| format!("{} {}", m.model_identifier, m.guid))
                .collect();
            return fail(format!(
                "wrong fmuGUID '{guid}': this binary serves {} (the modelDescription.xml and the binary do not belong together)",
                known.join(", ")
            ));
        };
        let comp = Box::new(Component {
            magic: MAGIC,
            slave: (entry.create)(logger),
        });
        Box::into_raw(comp) as Fmi2Component
    }));
    result.unwrap_or(std::ptr::null_mut())
}

/// `void fmi2FreeInstance(fmi2Component c)`.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: Fmi2Component) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        let Some(comp) = component(c) else {
            return;
        };
        if comp
            .slave
            .check_call(Call::FreeInstance, "fmi2FreeInstance")
            != Fmi2Status::Ok
        {
            return;
        }
        comp.magic = 0;
        drop(Box::from_raw(c as *mut Component));
    }));
}

/// `fmi2Status fmi2SetupExperiment(fmi2Component, fmi2Boolean toleranceDefined, fmi2Real
/// tolerance, fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime)`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: Fmi2Component,
    tolerance_defined: Fmi2Boolean,
    tolerance: Fmi2Real,
    start_time: Fmi2Real,
    stop_time_defined: Fmi2Boolean,
    stop_time: Fmi2Real,
) -> Fmi2Status {
    with_slave(c, "fmi2SetupExperiment", |s| {
        s.setup_experiment(
            (tolerance_defined != FMI2_FALSE).then_some(tolerance),
            start_time,
            (stop_time_defined != FMI2_FALSE).then_some(stop_time),
        )
    })
}

/// `fmi2Status fmi2EnterInitializationMode(fmi2Component)`.
#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Fmi2Component) -> Fmi2Status {
    with_slave(c, "fmi2EnterInitializationMode", |s| {
        s.enter_initialization_mode()
    })
}

/// `fmi2Status fmi2ExitInitializationMode(fmi2Component)`.
#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Fmi2Component) -> Fmi2Status {
    with_slave(c, "fmi2ExitInitializationMode", |s| {
        s.exit_initialization_mode()
    })
}

/// `fmi2Status fmi2Terminate(fmi2Component)`.
#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: Fmi2Component) -> Fmi2Status {
    with_slave(c, "fmi2Terminate", |s| s.terminate())
}

/// `fmi2Status fmi2Reset(fmi2Component)`.
#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: Fmi2Component) -> Fmi2Status {
    with_slave(c, "fmi2Reset", |s| s.reset())
}

/// The common part of the fmi2GetXxx functions: pointer and length checks.
unsafe fn get_values<T>(
    c: Fmi2Component,
    function: &'static str,
    vr: *const Fmi2ValueReference,
    nvr: size_t,
    value: *mut T,
    getter: fn(&mut dyn Slave, &[u32], &mut [T]) -> Fmi2Status,
) -> Fmi2Status {
    with_slave(c, function, |s| {
        let Some(vrs) = array(vr, nvr) else {
            return null_array(s, function, "vr", nvr);
        };
        let Some(values) = array_mut(value, nvr) else {
            return null_array(s, function, "value", nvr);
        };
        getter(s, vrs, values)
    })
}

/// The common part of the fmi2SetXxx functions: pointer and length checks.
unsafe fn set_values<T>(
    c: Fmi2Component,
    function: &'static str,
    vr: *const Fmi2ValueReference,
    nvr: size_t,
    value: *const T,
    setter: fn(&mut dyn Slave, &[u32], &[T]) -> Fmi2Status,
) -> Fmi2Status {
    with_slave(c, function, |s| {
        let Some(vrs) = array(vr, nvr) else {
            return null_array(s, function, "vr", nvr);
        };
        let Some(values) = array(value, nvr) else {
            return null_array(s, function, "value", nvr);
        };
        setter(s, vrs, values)
    })
}

/// `fmi2Status fmi2GetReal(fmi2Component, const fmi2ValueReference[], size_t, fmi2Real[])`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: size_t,
    value: *mut Fmi2Real,
) -> Fmi2Status {
    get_values(c, "fmi2GetReal", vr, nvr, value, |s, r, v| s.get_real(r, v))
}

/// `fmi2Status fmi2GetInteger(fmi2Component, const fmi2ValueReference[], size_t, fmi2Integer[])`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: size_t,
    value: *mut Fmi2Integer,
) -> Fmi2Status {
    get_values(c, "fmi2GetInteger", vr, nvr, value, |s, r, v| {
        s.get_integer(r, v)
    })
}

/// `fmi2Status fmi2GetBoolean(fmi2Component, const fmi2ValueReference[], size_t, fmi2Boolean[])`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: size_t,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    get_values(c, "fmi2GetBoolean", vr, nvr, value, |s, r, v| {
        s.get_boolean(r, v)
    })
}

/// `fmi2Status fmi2SetReal(fmi2Component, const fmi2ValueReference[], size_t, const fmi2Real[])`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: size_t,
    value: *const Fmi2Real,
) -> Fmi2Status {
    set_values(c, "fmi2SetReal", vr, nvr, value, |s, r, v| s.set_real(r, v))
}

/// `fmi2Status fmi2SetInteger(fmi2Component, const fmi2ValueReference[], size_t, const fmi2Integer[])`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: size_t,
    value: *const Fmi2Integer,
) -> Fmi2Status {
    set_values(c, "fmi2SetInteger", vr, nvr, value, |s, r, v| {
        s.set_integer(r, v)
    })
}

/// `fmi2Status fmi2SetBoolean(fmi2Component, const fmi2ValueReference[], size_t, const fmi2Boolean[])`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: size_t,
    value: *const Fmi2Boolean,
) -> Fmi2Status {
    set_values(c, "fmi2SetBoolean", vr, nvr, value, |s, r, v| {
        s.set_boolean(r, v)
    })
}

/// `fmi2Status fmi2GetString(fmi2Component, const fmi2ValueReference[], size_t, fmi2String[])`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: size_t,
    value: *mut Fmi2String,
) -> Fmi2Status {
    const F: &str = "fmi2GetString";
    with_slave(c, F, |s| {
        let Some(vrs) = array(vr, nvr) else {
            return null_array(s, F, "vr", nvr);
        };
        if nvr > 0 && value.is_null() {
            return null_array(s, F, "value", nvr);
        }
        s.string_access(F, Call::Get, vrs)
    })
}

/// `fmi2Status fmi2SetString(fmi2Component, const fmi2ValueReference[], size_t, const fmi2String[])`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: size_t,
    value: *const Fmi2String,
) -> Fmi2Status {
    const F: &str = "fmi2SetString";
    with_slave(c, F, |s| {
        let Some(vrs) = array(vr, nvr) else {
            return null_array(s, F, "vr", nvr);
        };
        if nvr > 0 && value.is_null() {
            return null_array(s, F, "value", nvr);
        }
        s.string_access(F, Call::Set, vrs)
    })
}

/// What an `fmi2FMUstate` points to (`repr(C)`: the magic number comes first).
#[repr(C)]
struct StateHandle {
    magic: u64,
    snapshot: Box<dyn std::any::Any + Send>,
}

/// Marks a live FMU state; cleared when it is freed.
const STATE_MAGIC: u64 = 0x464A_2D53_5441_5445;

/// The handle behind `state`, or None for NULL or a pointer that is not a live FMU state.
///
/// # Safety
/// As for [`component`]: NULL or a pointer this library returned and did not free.
unsafe fn state_handle<'a>(state: Fmi2FmuState) -> Option<&'a mut StateHandle> {
    if state.is_null() || !(state as usize).is_multiple_of(std::mem::align_of::<StateHandle>()) {
        return None;
    }
    let h = &mut *(state as *mut StateHandle);
    (h.magic == STATE_MAGIC).then_some(h)
}

/// Stores `snapshot` in `*slot`: in the handle already there, or in a new one.
unsafe fn store_state(slot: *mut Fmi2FmuState, snapshot: Box<dyn std::any::Any + Send>) {
    match state_handle(*slot) {
        Some(h) => h.snapshot = snapshot,
        None => {
            *slot = Box::into_raw(Box::new(StateHandle {
                magic: STATE_MAGIC,
                snapshot,
            })) as Fmi2FmuState;
        }
    }
}

fn bad_state(s: &dyn Slave, function: &str) -> Fmi2Status {
    s.refuse_call(
        Fmi2Status::Error,
        function,
        "argument FMUstate is NULL or not an FMU state of this library (or was freed)",
    )
}

/// [`with_slave`] for the FMU-state functions that share the allowed states of
/// fmi2SetFMUstate: the state-machine check first.
fn with_state_call(
    c: Fmi2Component,
    function: &'static str,
    f: impl FnOnce(&mut dyn Slave) -> Fmi2Status,
) -> Fmi2Status {
    with_slave(c, function, |s| {
        match s.check_call(Call::SetFmuState, function) {
            Fmi2Status::Ok => f(s),
            status => status,
        }
    })
}

/// `fmi2Status fmi2GetFMUstate(fmi2Component, fmi2FMUstate*)`: a new state in `*state` if it
/// is NULL, else the state there is overwritten.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    const F: &str = "fmi2GetFMUstate";
    with_slave(c, F, |s| {
        if state.is_null() {
            return s.refuse_call(Fmi2Status::Error, F, "argument FMUstate* is NULL");
        }
        if !(*state).is_null() {
            match state_handle(*state) {
                Some(h) if s.check_fmu_state(F, &*h.snapshot) == Fmi2Status::Ok => {}
                Some(_) => return Fmi2Status::Error,
                None => return bad_state(s, F),
            }
        }
        match s.get_fmu_state() {
            Ok(snapshot) => {
                store_state(state, snapshot);
                Fmi2Status::Ok
            }
            Err(status) => status,
        }
    })
}

/// `fmi2Status fmi2SetFMUstate(fmi2Component, fmi2FMUstate)`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: Fmi2Component, state: Fmi2FmuState) -> Fmi2Status {
    const F: &str = "fmi2SetFMUstate";
    with_state_call(c, F, |s| match state_handle(state) {
        Some(h) => s.set_fmu_state(&*h.snapshot),
        None => bad_state(s, F),
    })
}

/// `fmi2Status fmi2FreeFMUstate(fmi2Component, fmi2FMUstate*)`: frees `*state` and sets it to
/// NULL; a NULL `*state` is nothing to free.
#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: Fmi2Component,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    const F: &str = "fmi2FreeFMUstate";
    with_state_call(c, F, |s| {
        if state.is_null() {
            return s.refuse_call(Fmi2Status::Error, F, "argument FMUstate* is NULL");
        }
        if (*state).is_null() {
            return Fmi2Status::Ok;
        }
        match state_handle(*state) {
            Some(h) => {
                h.magic = 0;
                drop(Box::from_raw(*state as *mut StateHandle));
                *state = std::ptr::null_mut();
                Fmi2Status::Ok
            }
            None => bad_state(s, F),
        }
    })
}

/// `fmi2Status fmi2SerializedFMUstateSize(fmi2Component, fmi2FMUstate, size_t*)`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: Fmi2Component,
    state: Fmi2FmuState,
    size: *mut size_t,
) -> Fmi2Status {
    const F: &str = "fmi2SerializedFMUstateSize";
    with_state_call(c, F, |s| {
        let Some(h) = state_handle(state) else {
            return bad_state(s, F);
        };
        if size.is_null() {
            return s.refuse_call(Fmi2Status::Error, F, "argument size is NULL");
        }
        match s.serialize_fmu_state(F, &*h.snapshot) {
            Ok(bytes) => {
                *size = bytes.len();
                Fmi2Status::Ok
            }
            Err(status) => status,
        }
    })
}

/// `fmi2Status fmi2SerializeFMUstate(fmi2Component, fmi2FMUstate, fmi2Byte[], size_t)`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: Fmi2Component,
    state: Fmi2FmuState,
    bytes: *mut Fmi2Byte,
    size: size_t,
) -> Fmi2Status {
    const F: &str = "fmi2SerializeFMUstate";
    with_state_call(c, F, |s| {
        let Some(h) = state_handle(state) else {
            return bad_state(s, F);
        };
        let data = match s.serialize_fmu_state(F, &*h.snapshot) {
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

/// `fmi2Status fmi2DeSerializeFMUstate(fmi2Component, const fmi2Byte[], size_t, fmi2FMUstate*)`.
#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: Fmi2Component,
    bytes: *const Fmi2Byte,
    size: size_t,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    const F: &str = "fmi2DeSerializeFMUstate";
    with_state_call(c, F, |s| {
        if state.is_null() {
            return s.refuse_call(Fmi2Status::Error, F, "argument FMUstate* is NULL");
        }
        if !(*state).is_null() && state_handle(*state).is_none() {
            return bad_state(s, F);
        }
        let Some(data) = array(bytes as *const u8, size) else {
            return null_array(s, F, "serializedState", size);
        };
        match s.deserialize_fmu_state(data) {
            Ok(snapshot) => {
                store_state(state, snapshot);
                Fmi2Status::Ok
            }
            Err(status) => status,
        }
    })
}

/// `fmi2Status fmi2GetDirectionalDerivative(fmi2Component, const fmi2ValueReference[], size_t,
/// const fmi2ValueReference[], size_t, const fmi2Real[], fmi2Real[])`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: Fmi2Component,
    _unknown: *const Fmi2ValueReference,
    _n_unknown: size_t,
    _known: *const Fmi2ValueReference,
    _n_known: size_t,
    _dv_known: *const Fmi2Real,
    _dv_unknown: *mut Fmi2Real,
) -> Fmi2Status {
    with_slave(c, "fmi2GetDirectionalDerivative", |s| {
        s.unsupported(
            "fmi2GetDirectionalDerivative",
            Call::GetDirectionalDerivative,
            "providesDirectionalDerivative is false in modelDescription.xml",
        )
    })
}

// ---------------------------------------------------------------------------------------------
// Co-Simulation functions
// ---------------------------------------------------------------------------------------------

/// `fmi2Status fmi2SetRealInputDerivatives(fmi2Component, const fmi2ValueReference[], size_t,
/// const fmi2Integer[], const fmi2Real[])`.
#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    _nvr: size_t,
    _order: *const Fmi2Integer,
    _value: *const Fmi2Real,
) -> Fmi2Status {
    with_slave(c, "fmi2SetRealInputDerivatives", |s| {
        s.unsupported(
            "fmi2SetRealInputDerivatives",
            Call::SetRealInputDerivatives,
            "canInterpolateInputs is false: inputs are held over each step",
        )
    })
}

/// `fmi2Status fmi2GetRealOutputDerivatives(fmi2Component, const fmi2ValueReference[], size_t,
/// const fmi2Integer[], fmi2Real[])`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    _nvr: size_t,
    _order: *const Fmi2Integer,
    _value: *mut Fmi2Real,
) -> Fmi2Status {
    with_slave(c, "fmi2GetRealOutputDerivatives", |s| {
        s.unsupported(
            "fmi2GetRealOutputDerivatives",
            Call::GetRealOutputDerivatives,
            "maxOutputDerivativeOrder is 0",
        )
    })
}

/// `fmi2Status fmi2DoStep(fmi2Component, fmi2Real currentCommunicationPoint, fmi2Real
/// communicationStepSize, fmi2Boolean noSetFMUStatePriorToCurrentPoint)`.
#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: Fmi2Component,
    current_communication_point: Fmi2Real,
    communication_step_size: Fmi2Real,
    _no_set_fmu_state_prior_to_current_point: Fmi2Boolean,
) -> Fmi2Status {
    with_slave(c, "fmi2DoStep", |s| {
        s.do_step(current_communication_point, communication_step_size)
    })
}

/// `fmi2Status fmi2CancelStep(fmi2Component)`.
#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: Fmi2Component) -> Fmi2Status {
    with_slave(c, "fmi2CancelStep", |s| {
        s.unsupported(
            "fmi2CancelStep",
            Call::CancelStep,
            "fmi2DoStep never returns fmi2Pending, so there is no step to cancel",
        )
    })
}

/// The common part of the fmi2Get*Status functions: state check, kind check, NULL check.
fn status_query(
    s: &mut dyn Slave,
    function: &'static str,
    kind: Fmi2StatusKind,
    supported: Option<Fmi2StatusKind>,
    value_is_null: bool,
) -> Result<(), Fmi2Status> {
    let status = s.check_call(Call::GetStatus, function);
    if status != Fmi2Status::Ok {
        return Err(status);
    }
    if value_is_null {
        return Err(s.refuse_call(Fmi2Status::Error, function, "argument value is NULL"));
    }
    if Some(kind) != supported {
        return Err(s.refuse_call(
            Fmi2Status::Discard,
            function,
            &format!("status kind {kind} is not provided by this function"),
        ));
    }
    Ok(())
}

/// `fmi2Status fmi2GetStatus(fmi2Component, const fmi2StatusKind, fmi2Status*)`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Status,
) -> Fmi2Status {
    const F: &str = "fmi2GetStatus";
    with_slave(c, F, |s| {
        match status_query(s, F, kind, Some(FMI2_DO_STEP_STATUS), value.is_null()) {
            Err(status) => status,
            Ok(()) => s.refuse_call(
                Fmi2Status::Discard,
                F,
                "fmi2DoStepStatus: no asynchronous step is running (fmi2DoStep never returns fmi2Pending)",
            ),
        }
    })
}

/// `fmi2Status fmi2GetRealStatus(fmi2Component, const fmi2StatusKind, fmi2Real*)`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Real,
) -> Fmi2Status {
    const F: &str = "fmi2GetRealStatus";
    with_slave(c, F, |s| {
        match status_query(s, F, kind, Some(FMI2_LAST_SUCCESSFUL_TIME), value.is_null()) {
            Err(status) => status,
            Ok(()) => {
                *value = s.last_successful_time();
                Fmi2Status::Ok
            }
        }
    })
}

/// `fmi2Status fmi2GetIntegerStatus(fmi2Component, const fmi2StatusKind, fmi2Integer*)`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Integer,
) -> Fmi2Status {
    const F: &str = "fmi2GetIntegerStatus";
    with_slave(c, F, |s| {
        // The standard defines no Integer status kind: every kind is refused.
        match status_query(s, F, kind, None, value.is_null()) {
            Err(status) => status,
            Ok(()) => unreachable!("no kind is supported"),
        }
    })
}

/// `fmi2Status fmi2GetBooleanStatus(fmi2Component, const fmi2StatusKind, fmi2Boolean*)`.
///
/// fmi2Terminated is true after a step that failed (fmi2Discard): the slave cannot go on
/// from there, and a master such as fmpy's stops instead of retrying the same step.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    const F: &str = "fmi2GetBooleanStatus";
    with_slave(c, F, |s| {
        match status_query(s, F, kind, Some(FMI2_TERMINATED), value.is_null()) {
            Err(status) => status,
            Ok(()) => {
                let failed = s.state() == crate::fmi::state::State::StepFailed;
                *value = if failed { FMI2_TRUE } else { FMI2_FALSE };
                Fmi2Status::Ok
            }
        }
    })
}

/// `fmi2Status fmi2GetStringStatus(fmi2Component, const fmi2StatusKind, fmi2String*)`.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2String,
) -> Fmi2Status {
    const F: &str = "fmi2GetStringStatus";
    with_slave(c, F, |s| {
        match status_query(s, F, kind, Some(FMI2_PENDING_STATUS), value.is_null()) {
            Err(status) => status,
            Ok(()) => s.refuse_call(
                Fmi2Status::Discard,
                F,
                "fmi2PendingStatus: no asynchronous step is running",
            ),
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::description::ModelDescription;
    use crate::fmi::instance::{FmuModel, ModelFailure};
    use crate::fmi::state::State;
    use std::ffi::c_int;
    use std::sync::Mutex;

    static LOG: Mutex<Vec<(i32, String)>> = Mutex::new(Vec::new());

    /// Non-variadic stand-in for the variadic logger (see tests/c_api.rs for why this is sound
    /// on the platforms the tests run on).
    unsafe extern "C" fn logger(
        _env: *mut std::ffi::c_void,
        _name: *const c_char,
        status: c_int,
        _category: *const c_char,
        _format: *const c_char,
        text: *const c_char,
    ) {
        let text = CStr::from_ptr(text).to_string_lossy().into_owned();
        LOG.lock().unwrap().push((status, text));
    }

    /// A model whose step breaks: it panics (`PANIC`), or fails with fmi2Error.
    #[derive(Clone)]
    struct Broken<const PANIC: bool>;

    impl<const PANIC: bool> crate::codec::Codec for Broken<PANIC> {
        fn encode(&self, _out: &mut Vec<u8>) {}
        fn decode(_r: &mut crate::codec::Reader) -> Result<Self, crate::codec::DecodeError> {
            Ok(Broken)
        }
    }

    impl<const PANIC: bool> FmuModel for Broken<PANIC> {
        fn description() -> &'static ModelDescription {
            &crate::md::flexible_joint_plant::DESCRIPTION
        }
        fn new() -> Self {
            Broken
        }
        fn get_real(&mut self, _vr: u32) -> Option<f64> {
            Some(0.0)
        }
        fn set_real(&mut self, _vr: u32, _value: f64) -> bool {
            true
        }
        fn get_integer(&mut self, _vr: u32) -> Option<i32> {
            Some(0)
        }
        fn set_integer(&mut self, _vr: u32, _value: i32) -> bool {
            true
        }
        fn get_boolean(&mut self, _vr: u32) -> Option<bool> {
            Some(false)
        }
        fn set_boolean(&mut self, _vr: u32, _value: bool) -> bool {
            true
        }
        fn exit_initialization(&mut self, _start_time: f64) -> Result<(), ModelFailure> {
            Ok(())
        }
        fn do_step(&mut self, _t: f64, _h: f64) -> Result<(), ModelFailure> {
            if PANIC {
                panic!("deliberate panic in do_step");
            }
            Err(ModelFailure::error("deliberate failure".into()))
        }
    }

    type Panicky = Broken<true>;
    type Failing = Broken<false>;

    fn test_logger() -> Logger {
        type Fixed = unsafe extern "C" fn(
            *mut std::ffi::c_void,
            *const c_char,
            c_int,
            *const c_char,
            *const c_char,
            *const c_char,
        );
        // SAFETY: see `logger`.
        let callback = unsafe { std::mem::transmute::<Fixed, Fmi2CallbackLogger>(logger) };
        Logger::new(callback, std::ptr::null_mut(), "test", false)
    }

    #[test]
    fn the_error_state_allows_what_the_standard_allows_and_nothing_else() {
        let c = Box::into_raw(Box::new(Component {
            magic: MAGIC,
            slave: Box::new(Instance::<Failing>::new(test_logger())),
        })) as Fmi2Component;
        unsafe {
            assert_eq!(fmi2EnterInitializationMode(c), Fmi2Status::Ok);
            assert_eq!(fmi2ExitInitializationMode(c), Fmi2Status::Ok);
            let mut state: Fmi2FmuState = std::ptr::null_mut();
            assert_eq!(fmi2GetFMUstate(c, &mut state), Fmi2Status::Ok);
            assert_eq!(fmi2DoStep(c, 0.0, 0.001, 1), Fmi2Status::Error);
            assert_eq!(component(c).unwrap().slave.state(), State::Error);
            // Forbidden in the error state.
            assert_eq!(fmi2DoStep(c, 0.0, 0.001, 1), Fmi2Status::Error);
            assert_eq!(fmi2Terminate(c), Fmi2Status::Error);
            assert_eq!(
                fmi2SetReal(c, [0u32].as_ptr(), 1, [1.0].as_ptr()),
                Fmi2Status::Error
            );
            let mut t = 0.0;
            assert_eq!(
                fmi2GetRealStatus(c, FMI2_LAST_SUCCESSFUL_TIME, &mut t),
                Fmi2Status::Error
            );
            // Allowed: debug reads, logging, FMU state, reset, free.
            let mut y = [1.0];
            assert_eq!(
                fmi2GetReal(c, [0u32].as_ptr(), 1, y.as_mut_ptr()),
                Fmi2Status::Ok
            );
            assert_eq!(
                fmi2SetDebugLogging(c, 1, 0, std::ptr::null()),
                Fmi2Status::Ok
            );
            let mut other: Fmi2FmuState = std::ptr::null_mut();
            assert_eq!(fmi2GetFMUstate(c, &mut other), Fmi2Status::Ok);
            // Restoring the state taken before the failure leaves the error state.
            assert_eq!(fmi2SetFMUstate(c, state), Fmi2Status::Ok);
            assert_eq!(component(c).unwrap().slave.state(), State::StepComplete);
            assert_eq!(fmi2DoStep(c, 0.0, 0.001, 1), Fmi2Status::Error);
            assert_eq!(fmi2Reset(c), Fmi2Status::Ok);
            assert_eq!(component(c).unwrap().slave.state(), State::Instantiated);
            assert_eq!(fmi2FreeFMUstate(c, &mut state), Fmi2Status::Ok);
            assert_eq!(fmi2FreeFMUstate(c, &mut other), Fmi2Status::Ok);
            assert_eq!(fmi2DoStep(c, 0.0, 0.001, 1), Fmi2Status::Error);
            fmi2FreeInstance(c);
        }
        let log = LOG.lock().unwrap();
        assert!(log
            .iter()
            .any(|(_, text)| text.contains("deliberate failure")));
    }

    #[test]
    fn a_panic_is_caught_logged_and_answered_with_fatal() {
        let c = Box::into_raw(Box::new(Component {
            magic: MAGIC,
            slave: Box::new(Instance::<Panicky>::new(test_logger())),
        })) as Fmi2Component;
        unsafe {
            assert_eq!(fmi2EnterInitializationMode(c), Fmi2Status::Ok);
            assert_eq!(fmi2ExitInitializationMode(c), Fmi2Status::Ok);
            assert_eq!(fmi2DoStep(c, 0.0, 0.001, 1), Fmi2Status::Fatal);
            assert_eq!(component(c).unwrap().slave.state(), State::Fatal);
            // Poisoned: nothing but fmi2FreeInstance is accepted.
            assert_eq!(fmi2Reset(c), Fmi2Status::Error);
            let mut y = [0.0];
            assert_eq!(
                fmi2GetReal(c, [0u32].as_ptr(), 1, y.as_mut_ptr()),
                Fmi2Status::Error
            );
            fmi2FreeInstance(c);
        }
        let log = LOG.lock().unwrap();
        assert!(log
            .iter()
            .any(|(status, text)| *status == Fmi2Status::Fatal as i32
                && text.contains("fmi2DoStep")
                && text.contains("deliberate panic")));
    }
}
