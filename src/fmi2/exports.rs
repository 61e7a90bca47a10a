//! The 34 functions of the FMI 2.0 common and Co-Simulation APIs for any [`FmuModel`], with
//! the standard's C arguments. An FMU's library exports them under the standard's names with
//! [`crate::export_fmi2`], which calls these. What FMI 3.0 does alike is written once in
//! [`crate::exports`]; what is FMI 2.0's own is here.
//!
//! Every function catches panics (a caught panic logs, poisons the instance and answers
//! fmi2Fatal), checks the component and every pointer and length, then hands safe Rust values
//! to the generic [`crate::Instance`]. See [`crate::exports`] for the safety contract.
#![allow(clippy::missing_safety_doc)]

use super::*;
use crate::exports as shared;
use crate::handles::new_component;
use crate::instance::FmuModel;
use crate::logger::{Category, Logger};
use crate::standard::Fmi2;
use crate::state::{Call, State};
use libc::{c_char, size_t};
use std::ffi::CStr;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// The instance type of the FMI 2.0 exports.
type Instance<M> = crate::instance::Instance<M, Fmi2>;

/// [`crate::exports::with_instance`] for an FMI 2.0 component.
fn with_instance<M: FmuModel>(
    c: Fmi2Component,
    function: &'static str,
    f: impl FnOnce(&mut Instance<M>) -> Fmi2Status,
) -> Fmi2Status {
    shared::with_instance::<M, Fmi2>(c, function, f)
}

// ---------------------------------------------------------------------------------------------
// Common functions
// ---------------------------------------------------------------------------------------------

/// `const char* fmi2GetTypesPlatform(void)`.
pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

/// `const char* fmi2GetVersion(void)`.
pub fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2SetDebugLogging`.
pub unsafe fn set_debug_logging<M: FmuModel>(
    c: Fmi2Component,
    logging_on: Fmi2Boolean,
    n_categories: size_t,
    categories: *const Fmi2String,
) -> Fmi2Status {
    shared::set_debug_logging::<M, Fmi2>(c, logging_on != FMI2_FALSE, n_categories, categories)
}

/// `fmi2Instantiate`: a new instance of `M`, or NULL (after logging why) for a NULL or wrong
/// GUID, fmi2ModelExchange, a NULL instance name, or missing callbacks.
pub unsafe fn instantiate<M: FmuModel>(
    instance_name: Fmi2String,
    fmu_type: Fmi2Type,
    fmu_guid: Fmi2String,
    functions: *const Fmi2CallbackFunctions,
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
        let name = shared::instance_name(instance_name);
        let logger = Logger::new(
            callback,
            callbacks.component_environment,
            name.unwrap_or("?"),
            logging_on != FMI2_FALSE,
            M::description().log_categories,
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
        let ours = M::description();
        if guid != ours.guid {
            return fail(format!(
                "wrong fmuGUID '{guid}': this binary is {} {} (the modelDescription.xml and the binary do not belong together)",
                ours.model_identifier, ours.guid
            ));
        }
        new_component(Instance::<M>::new(logger))
    }));
    result.unwrap_or(std::ptr::null_mut())
}

/// `fmi2FreeInstance`.
pub unsafe fn free_instance<M: FmuModel>(c: Fmi2Component) {
    shared::free_instance::<M, Fmi2>(c)
}

/// `fmi2SetupExperiment`, the tolerance and the stop time given if defined.
pub unsafe fn setup_experiment<M: FmuModel>(
    c: Fmi2Component,
    tolerance: Option<Fmi2Real>,
    start_time: Fmi2Real,
    stop_time: Option<Fmi2Real>,
) -> Fmi2Status {
    with_instance::<M>(c, "fmi2SetupExperiment", |s| {
        s.setup_experiment(tolerance, start_time, stop_time)
    })
}

/// `fmi2EnterInitializationMode`.
pub unsafe fn enter_initialization_mode<M: FmuModel>(c: Fmi2Component) -> Fmi2Status {
    with_instance::<M>(c, "fmi2EnterInitializationMode", |s| {
        s.enter_initialization_mode()
    })
}

/// `fmi2ExitInitializationMode`.
pub unsafe fn exit_initialization_mode<M: FmuModel>(c: Fmi2Component) -> Fmi2Status {
    shared::exit_initialization_mode::<M, Fmi2>(c)
}

/// `fmi2Terminate`.
pub unsafe fn terminate<M: FmuModel>(c: Fmi2Component) -> Fmi2Status {
    shared::terminate::<M, Fmi2>(c)
}

/// `fmi2Reset`.
pub unsafe fn reset<M: FmuModel>(c: Fmi2Component) -> Fmi2Status {
    shared::reset::<M, Fmi2>(c)
}

/// `fmi2GetReal`.
pub unsafe fn get_real<M: FmuModel>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: size_t,
    value: *mut Fmi2Real,
) -> Fmi2Status {
    shared::get_values(
        c,
        Call::GetReal,
        vr,
        nvr,
        value,
        None,
        Instance::<M>::get_real,
    )
}

/// `fmi2GetInteger`.
pub unsafe fn get_integer<M: FmuModel>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: size_t,
    value: *mut Fmi2Integer,
) -> Fmi2Status {
    shared::get_values(
        c,
        Call::GetInteger,
        vr,
        nvr,
        value,
        None,
        Instance::<M>::get_integer,
    )
}

/// `fmi2GetBoolean`.
pub unsafe fn get_boolean<M: FmuModel>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: size_t,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    shared::get_values(
        c,
        Call::GetBoolean,
        vr,
        nvr,
        value,
        None,
        Instance::<M>::get_boolean,
    )
}

/// `fmi2SetReal`.
pub unsafe fn set_real<M: FmuModel>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: size_t,
    value: *const Fmi2Real,
) -> Fmi2Status {
    shared::set_values(
        c,
        Call::SetReal,
        vr,
        nvr,
        value,
        None,
        Instance::<M>::set_real,
    )
}

/// `fmi2SetInteger`.
pub unsafe fn set_integer<M: FmuModel>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: size_t,
    value: *const Fmi2Integer,
) -> Fmi2Status {
    shared::set_values(
        c,
        Call::SetInteger,
        vr,
        nvr,
        value,
        None,
        Instance::<M>::set_integer,
    )
}

/// `fmi2SetBoolean`.
pub unsafe fn set_boolean<M: FmuModel>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: size_t,
    value: *const Fmi2Boolean,
) -> Fmi2Status {
    shared::set_values(
        c,
        Call::SetBoolean,
        vr,
        nvr,
        value,
        None,
        Instance::<M>::set_boolean,
    )
}

/// `fmi2GetString`: this FMU has no String variables.
pub unsafe fn get_string<M: FmuModel>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: size_t,
    value: *mut Fmi2String,
) -> Fmi2Status {
    shared::no_variables_of_type::<M, Fmi2>(
        c,
        "fmi2GetString",
        "String",
        Call::Get,
        vr,
        nvr,
        !value.is_null(),
        None,
    )
}

/// `fmi2SetString`: this FMU has no String variables.
pub unsafe fn set_string<M: FmuModel>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: size_t,
    value: *const Fmi2String,
) -> Fmi2Status {
    shared::no_variables_of_type::<M, Fmi2>(
        c,
        "fmi2SetString",
        "String",
        Call::Set,
        vr,
        nvr,
        !value.is_null(),
        None,
    )
}

// ---------------------------------------------------------------------------------------------
// FMU state
// ---------------------------------------------------------------------------------------------

/// `fmi2GetFMUstate`.
pub unsafe fn get_fmu_state<M: FmuModel>(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    shared::get_fmu_state::<M, Fmi2>(c, state)
}

/// `fmi2SetFMUstate`.
pub unsafe fn set_fmu_state<M: FmuModel>(c: Fmi2Component, state: Fmi2FmuState) -> Fmi2Status {
    shared::set_fmu_state::<M, Fmi2>(c, state)
}

/// `fmi2FreeFMUstate`.
pub unsafe fn free_fmu_state<M: FmuModel>(
    c: Fmi2Component,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    shared::free_fmu_state::<M, Fmi2>(c, state)
}

/// `fmi2SerializedFMUstateSize`.
pub unsafe fn serialized_fmu_state_size<M: FmuModel>(
    c: Fmi2Component,
    state: Fmi2FmuState,
    size: *mut size_t,
) -> Fmi2Status {
    shared::serialized_fmu_state_size::<M, Fmi2>(c, state, size)
}

/// `fmi2SerializeFMUstate`.
pub unsafe fn serialize_fmu_state<M: FmuModel>(
    c: Fmi2Component,
    state: Fmi2FmuState,
    bytes: *mut Fmi2Byte,
    size: size_t,
) -> Fmi2Status {
    shared::serialize_fmu_state::<M, Fmi2>(c, state, bytes as *mut u8, size)
}

/// `fmi2DeSerializeFMUstate`.
pub unsafe fn deserialize_fmu_state<M: FmuModel>(
    c: Fmi2Component,
    bytes: *const Fmi2Byte,
    size: size_t,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    shared::deserialize_fmu_state::<M, Fmi2>(c, bytes as *const u8, size, state)
}

/// `fmi2GetDirectionalDerivative`: not supported.
pub unsafe fn get_directional_derivative<M: FmuModel>(c: Fmi2Component) -> Fmi2Status {
    shared::unsupported::<M, Fmi2>(
        c,
        "fmi2GetDirectionalDerivative",
        Call::GetDirectionalDerivative,
        "providesDirectionalDerivative is false in modelDescription.xml",
    )
}

// ---------------------------------------------------------------------------------------------
// Co-Simulation functions
// ---------------------------------------------------------------------------------------------

/// `fmi2SetRealInputDerivatives`: not supported.
pub unsafe fn set_real_input_derivatives<M: FmuModel>(c: Fmi2Component) -> Fmi2Status {
    shared::unsupported::<M, Fmi2>(
        c,
        "fmi2SetRealInputDerivatives",
        Call::SetRealInputDerivatives,
        "canInterpolateInputs is false: inputs are held over each step",
    )
}

/// `fmi2GetRealOutputDerivatives`: not supported.
pub unsafe fn get_real_output_derivatives<M: FmuModel>(c: Fmi2Component) -> Fmi2Status {
    shared::unsupported::<M, Fmi2>(
        c,
        "fmi2GetRealOutputDerivatives",
        Call::GetRealOutputDerivatives,
        "maxOutputDerivativeOrder is 0",
    )
}

/// `fmi2DoStep`.
pub unsafe fn do_step<M: FmuModel>(
    c: Fmi2Component,
    current_communication_point: Fmi2Real,
    communication_step_size: Fmi2Real,
) -> Fmi2Status {
    with_instance::<M>(c, "fmi2DoStep", |s| {
        s.do_step(current_communication_point, communication_step_size)
    })
}

/// `fmi2CancelStep`: not supported.
pub unsafe fn cancel_step<M: FmuModel>(c: Fmi2Component) -> Fmi2Status {
    shared::unsupported::<M, Fmi2>(
        c,
        "fmi2CancelStep",
        Call::CancelStep,
        "fmi2DoStep never returns fmi2Pending, so there is no step to cancel",
    )
}

/// The common part of the fmi2Get*Status functions: state check, kind check, NULL check.
fn status_query<M: FmuModel>(
    s: &mut Instance<M>,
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

/// `fmi2GetStatus`.
pub unsafe fn get_status<M: FmuModel>(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Status,
) -> Fmi2Status {
    const F: &str = "fmi2GetStatus";
    with_instance::<M>(c, F, |s| {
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

/// `fmi2GetRealStatus`.
pub unsafe fn get_real_status<M: FmuModel>(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Real,
) -> Fmi2Status {
    const F: &str = "fmi2GetRealStatus";
    with_instance::<M>(c, F, |s| {
        match status_query(s, F, kind, Some(FMI2_LAST_SUCCESSFUL_TIME), value.is_null()) {
            Err(status) => status,
            Ok(()) => {
                *value = s.last_successful_time();
                Fmi2Status::Ok
            }
        }
    })
}

/// `fmi2GetIntegerStatus`: the standard defines no Integer status kind, every kind is refused.
pub unsafe fn get_integer_status<M: FmuModel>(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Integer,
) -> Fmi2Status {
    const F: &str = "fmi2GetIntegerStatus";
    with_instance::<M>(c, F, |s| {
        match status_query(s, F, kind, None, value.is_null()) {
            Err(status) => status,
            Ok(()) => unreachable!("no kind is supported"),
        }
    })
}

/// `fmi2GetBooleanStatus`: fmi2Terminated is true after a step that failed (fmi2Discard): the
/// slave cannot go on from there, and a master such as fmpy's stops instead of retrying the
/// same step.
pub unsafe fn get_boolean_status<M: FmuModel>(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    const F: &str = "fmi2GetBooleanStatus";
    with_instance::<M>(c, F, |s| {
        match status_query(s, F, kind, Some(FMI2_TERMINATED), value.is_null()) {
            Err(status) => status,
            Ok(()) => {
                let failed = s.state() == State::StepFailed;
                *value = if failed { FMI2_TRUE } else { FMI2_FALSE };
                Fmi2Status::Ok
            }
        }
    })
}

/// `fmi2GetStringStatus`.
pub unsafe fn get_string_status<M: FmuModel>(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2String,
) -> Fmi2Status {
    const F: &str = "fmi2GetStringStatus";
    with_instance::<M>(c, F, |s| {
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
