//! The C signature of every function of the FMI 2.0 common, Co-Simulation and Model Exchange
//! APIs (fmi2FunctionTypes.h), as function-pointer types, one per function, named after it; the
//! parameters in the standard's order (their names are those of the standard's header).
//! [`crate::export_fmi2`] checks at compile time that each exported function has exactly its
//! type here; the C header that fmu-pack writes from this file with cbindgen is compiled
//! against the standard's header in the tests, so both ends are checked.

use super::*;
use libc::{c_char, size_t};

pub type Fmi2GetTypesPlatformFn = unsafe extern "C" fn() -> *const c_char;
pub type Fmi2GetVersionFn = unsafe extern "C" fn() -> *const c_char;
pub type Fmi2SetDebugLoggingFn =
    unsafe extern "C" fn(Fmi2Component, Fmi2Boolean, size_t, *const Fmi2String) -> Fmi2Status;
pub type Fmi2InstantiateFn = unsafe extern "C" fn(
    Fmi2String,
    Fmi2Type,
    Fmi2String,
    Fmi2String,
    *const Fmi2CallbackFunctions,
    Fmi2Boolean,
    Fmi2Boolean,
) -> Fmi2Component;
pub type Fmi2FreeInstanceFn = unsafe extern "C" fn(Fmi2Component);
pub type Fmi2SetupExperimentFn = unsafe extern "C" fn(
    Fmi2Component,
    Fmi2Boolean,
    Fmi2Real,
    Fmi2Real,
    Fmi2Boolean,
    Fmi2Real,
) -> Fmi2Status;
pub type Fmi2EnterInitializationModeFn = unsafe extern "C" fn(Fmi2Component) -> Fmi2Status;
pub type Fmi2ExitInitializationModeFn = unsafe extern "C" fn(Fmi2Component) -> Fmi2Status;
pub type Fmi2TerminateFn = unsafe extern "C" fn(Fmi2Component) -> Fmi2Status;
pub type Fmi2ResetFn = unsafe extern "C" fn(Fmi2Component) -> Fmi2Status;
pub type Fmi2GetRealFn = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    size_t,
    *mut Fmi2Real,
) -> Fmi2Status;
pub type Fmi2GetIntegerFn = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    size_t,
    *mut Fmi2Integer,
) -> Fmi2Status;
pub type Fmi2GetBooleanFn = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    size_t,
    *mut Fmi2Boolean,
) -> Fmi2Status;
pub type Fmi2GetStringFn = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    size_t,
    *mut Fmi2String,
) -> Fmi2Status;
pub type Fmi2SetRealFn = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    size_t,
    *const Fmi2Real,
) -> Fmi2Status;
pub type Fmi2SetIntegerFn = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    size_t,
    *const Fmi2Integer,
) -> Fmi2Status;
pub type Fmi2SetBooleanFn = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    size_t,
    *const Fmi2Boolean,
) -> Fmi2Status;
pub type Fmi2SetStringFn = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    size_t,
    *const Fmi2String,
) -> Fmi2Status;
pub type Fmi2GetFmuStateFn = unsafe extern "C" fn(Fmi2Component, *mut Fmi2FmuState) -> Fmi2Status;
pub type Fmi2SetFmuStateFn = unsafe extern "C" fn(Fmi2Component, Fmi2FmuState) -> Fmi2Status;
pub type Fmi2FreeFmuStateFn = unsafe extern "C" fn(Fmi2Component, *mut Fmi2FmuState) -> Fmi2Status;
pub type Fmi2SerializedFmuStateSizeFn =
    unsafe extern "C" fn(Fmi2Component, Fmi2FmuState, *mut size_t) -> Fmi2Status;
pub type Fmi2SerializeFmuStateFn =
    unsafe extern "C" fn(Fmi2Component, Fmi2FmuState, *mut Fmi2Byte, size_t) -> Fmi2Status;
pub type Fmi2DeSerializeFmuStateFn =
    unsafe extern "C" fn(Fmi2Component, *const Fmi2Byte, size_t, *mut Fmi2FmuState) -> Fmi2Status;
pub type Fmi2GetDirectionalDerivativeFn = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    size_t,
    *const Fmi2ValueReference,
    size_t,
    *const Fmi2Real,
    *mut Fmi2Real,
) -> Fmi2Status;
pub type Fmi2SetRealInputDerivativesFn = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    size_t,
    *const Fmi2Integer,
    *const Fmi2Real,
) -> Fmi2Status;
pub type Fmi2GetRealOutputDerivativesFn = unsafe extern "C" fn(
    Fmi2Component,
    *const Fmi2ValueReference,
    size_t,
    *const Fmi2Integer,
    *mut Fmi2Real,
) -> Fmi2Status;
pub type Fmi2DoStepFn =
    unsafe extern "C" fn(Fmi2Component, Fmi2Real, Fmi2Real, Fmi2Boolean) -> Fmi2Status;
pub type Fmi2CancelStepFn = unsafe extern "C" fn(Fmi2Component) -> Fmi2Status;
pub type Fmi2GetStatusFn =
    unsafe extern "C" fn(Fmi2Component, Fmi2StatusKind, *mut Fmi2Status) -> Fmi2Status;
pub type Fmi2GetRealStatusFn =
    unsafe extern "C" fn(Fmi2Component, Fmi2StatusKind, *mut Fmi2Real) -> Fmi2Status;
pub type Fmi2GetIntegerStatusFn =
    unsafe extern "C" fn(Fmi2Component, Fmi2StatusKind, *mut Fmi2Integer) -> Fmi2Status;
pub type Fmi2GetBooleanStatusFn =
    unsafe extern "C" fn(Fmi2Component, Fmi2StatusKind, *mut Fmi2Boolean) -> Fmi2Status;
pub type Fmi2GetStringStatusFn =
    unsafe extern "C" fn(Fmi2Component, Fmi2StatusKind, *mut Fmi2String) -> Fmi2Status;

// Model Exchange.
pub type Fmi2EnterEventModeFn = unsafe extern "C" fn(Fmi2Component) -> Fmi2Status;
pub type Fmi2NewDiscreteStatesFn =
    unsafe extern "C" fn(Fmi2Component, *mut Fmi2EventInfo) -> Fmi2Status;
pub type Fmi2EnterContinuousTimeModeFn = unsafe extern "C" fn(Fmi2Component) -> Fmi2Status;
pub type Fmi2CompletedIntegratorStepFn = unsafe extern "C" fn(
    Fmi2Component,
    Fmi2Boolean,
    *mut Fmi2Boolean,
    *mut Fmi2Boolean,
) -> Fmi2Status;
pub type Fmi2SetTimeFn = unsafe extern "C" fn(Fmi2Component, Fmi2Real) -> Fmi2Status;
pub type Fmi2SetContinuousStatesFn =
    unsafe extern "C" fn(Fmi2Component, *const Fmi2Real, size_t) -> Fmi2Status;
pub type Fmi2GetDerivativesFn =
    unsafe extern "C" fn(Fmi2Component, *mut Fmi2Real, size_t) -> Fmi2Status;
pub type Fmi2GetEventIndicatorsFn =
    unsafe extern "C" fn(Fmi2Component, *mut Fmi2Real, size_t) -> Fmi2Status;
pub type Fmi2GetContinuousStatesFn =
    unsafe extern "C" fn(Fmi2Component, *mut Fmi2Real, size_t) -> Fmi2Status;
pub type Fmi2GetNominalsOfContinuousStatesFn =
    unsafe extern "C" fn(Fmi2Component, *mut Fmi2Real, size_t) -> Fmi2Status;
