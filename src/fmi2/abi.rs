//! The C signature of every function of the FMI 2.0 common and Co-Simulation APIs
//! (fmi2FunctionTypes.h), as function-pointer types, one per function, named after it. [`crate::export_fmi2`] checks at compile
//! time that each exported function has exactly its type here; the C header that fmu-pack
//! writes from this file with cbindgen is compiled against the standard's header in the tests,
//! so both ends are checked.

use super::*;
use libc::{c_char, size_t};

pub type Fmi2GetTypesPlatformFn = unsafe extern "C" fn() -> *const c_char;
pub type Fmi2GetVersionFn = unsafe extern "C" fn() -> *const c_char;
pub type Fmi2SetDebugLoggingFn = unsafe extern "C" fn(
    c: Fmi2Component,
    logging_on: Fmi2Boolean,
    n_categories: size_t,
    categories: *const Fmi2String,
) -> Fmi2Status;
pub type Fmi2InstantiateFn = unsafe extern "C" fn(
    instance_name: Fmi2String,
    fmu_type: Fmi2Type,
    fmu_guid: Fmi2String,
    fmu_resource_location: Fmi2String,
    functions: *const Fmi2CallbackFunctions,
    visible: Fmi2Boolean,
    logging_on: Fmi2Boolean,
) -> Fmi2Component;
pub type Fmi2FreeInstanceFn = unsafe extern "C" fn(c: Fmi2Component);
pub type Fmi2SetupExperimentFn = unsafe extern "C" fn(
    c: Fmi2Component,
    tolerance_defined: Fmi2Boolean,
    tolerance: Fmi2Real,
    start_time: Fmi2Real,
    stop_time_defined: Fmi2Boolean,
    stop_time: Fmi2Real,
) -> Fmi2Status;
pub type Fmi2EnterInitializationModeFn = unsafe extern "C" fn(c: Fmi2Component) -> Fmi2Status;
pub type Fmi2ExitInitializationModeFn = unsafe extern "C" fn(c: Fmi2Component) -> Fmi2Status;
pub type Fmi2TerminateFn = unsafe extern "C" fn(c: Fmi2Component) -> Fmi2Status;
pub type Fmi2ResetFn = unsafe extern "C" fn(c: Fmi2Component) -> Fmi2Status;
pub type Fmi2GetRealFn = unsafe extern "C" fn(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: size_t,
    value: *mut Fmi2Real,
) -> Fmi2Status;
pub type Fmi2GetIntegerFn = unsafe extern "C" fn(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: size_t,
    value: *mut Fmi2Integer,
) -> Fmi2Status;
pub type Fmi2GetBooleanFn = unsafe extern "C" fn(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: size_t,
    value: *mut Fmi2Boolean,
) -> Fmi2Status;
pub type Fmi2GetStringFn = unsafe extern "C" fn(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: size_t,
    value: *mut Fmi2String,
) -> Fmi2Status;
pub type Fmi2SetRealFn = unsafe extern "C" fn(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: size_t,
    value: *const Fmi2Real,
) -> Fmi2Status;
pub type Fmi2SetIntegerFn = unsafe extern "C" fn(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: size_t,
    value: *const Fmi2Integer,
) -> Fmi2Status;
pub type Fmi2SetBooleanFn = unsafe extern "C" fn(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: size_t,
    value: *const Fmi2Boolean,
) -> Fmi2Status;
pub type Fmi2SetStringFn = unsafe extern "C" fn(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: size_t,
    value: *const Fmi2String,
) -> Fmi2Status;
pub type Fmi2GetFmuStateFn =
    unsafe extern "C" fn(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status;
pub type Fmi2SetFmuStateFn =
    unsafe extern "C" fn(c: Fmi2Component, state: Fmi2FmuState) -> Fmi2Status;
pub type Fmi2FreeFmuStateFn =
    unsafe extern "C" fn(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status;
pub type Fmi2SerializedFmuStateSizeFn =
    unsafe extern "C" fn(c: Fmi2Component, state: Fmi2FmuState, size: *mut size_t) -> Fmi2Status;
pub type Fmi2SerializeFmuStateFn = unsafe extern "C" fn(
    c: Fmi2Component,
    state: Fmi2FmuState,
    serialized_state: *mut Fmi2Byte,
    size: size_t,
) -> Fmi2Status;
pub type Fmi2DeSerializeFmuStateFn = unsafe extern "C" fn(
    c: Fmi2Component,
    serialized_state: *const Fmi2Byte,
    size: size_t,
    state: *mut Fmi2FmuState,
) -> Fmi2Status;
pub type Fmi2GetDirectionalDerivativeFn = unsafe extern "C" fn(
    c: Fmi2Component,
    unknown: *const Fmi2ValueReference,
    n_unknown: size_t,
    known: *const Fmi2ValueReference,
    n_known: size_t,
    dv_known: *const Fmi2Real,
    dv_unknown: *mut Fmi2Real,
) -> Fmi2Status;
pub type Fmi2SetRealInputDerivativesFn = unsafe extern "C" fn(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: size_t,
    order: *const Fmi2Integer,
    value: *const Fmi2Real,
) -> Fmi2Status;
pub type Fmi2GetRealOutputDerivativesFn = unsafe extern "C" fn(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: size_t,
    order: *const Fmi2Integer,
    value: *mut Fmi2Real,
) -> Fmi2Status;
pub type Fmi2DoStepFn = unsafe extern "C" fn(
    c: Fmi2Component,
    current_communication_point: Fmi2Real,
    communication_step_size: Fmi2Real,
    no_set_fmu_state_prior_to_current_point: Fmi2Boolean,
) -> Fmi2Status;
pub type Fmi2CancelStepFn = unsafe extern "C" fn(c: Fmi2Component) -> Fmi2Status;
pub type Fmi2GetStatusFn = unsafe extern "C" fn(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Status,
) -> Fmi2Status;
pub type Fmi2GetRealStatusFn = unsafe extern "C" fn(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Real,
) -> Fmi2Status;
pub type Fmi2GetIntegerStatusFn = unsafe extern "C" fn(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Integer,
) -> Fmi2Status;
pub type Fmi2GetBooleanStatusFn = unsafe extern "C" fn(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Boolean,
) -> Fmi2Status;
pub type Fmi2GetStringStatusFn = unsafe extern "C" fn(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2String,
) -> Fmi2Status;
