//! The 34 functions of the FMI 2.0 common and Co-Simulation APIs, and the 10 of Model Exchange,
//! for any [`FmuModel`], with the standard's C arguments. An FMU's library exports them under the standard's names with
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
use crate::state::{Call, Interface, State};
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
/// GUID, fmi2ModelExchange for a model without it, a NULL instance name, or missing callbacks.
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
        let model_exchange = M::description().model_exchange();
        let interface = match fmu_type {
            FMI2_CO_SIMULATION => Interface::CoSimulation,
            FMI2_MODEL_EXCHANGE if model_exchange => Interface::ModelExchange,
            _ if model_exchange => {
                return fail(format!(
                    "fmuType {fmu_type} requested, but this FMU supports fmi2ModelExchange ({FMI2_MODEL_EXCHANGE}) and fmi2CoSimulation ({FMI2_CO_SIMULATION})"
                ))
            }
            _ => {
                return fail(format!(
                    "fmuType {fmu_type} requested, but this FMU supports fmi2CoSimulation ({FMI2_CO_SIMULATION}) only"
                ))
            }
        };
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
        new_component(Instance::<M>::new(logger, interface))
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

/// `fmi2GetDirectionalDerivative`: of the outputs and state derivatives with respect to the
/// states and inputs (Model Exchange); not supported in Co-Simulation.
pub unsafe fn get_directional_derivative<M: FmuModel>(
    c: Fmi2Component,
    unknowns: *const Fmi2ValueReference,
    n_unknowns: size_t,
    knowns: *const Fmi2ValueReference,
    n_knowns: size_t,
    dv_known: *const Fmi2Real,
    dv_unknown: *mut Fmi2Real,
) -> Fmi2Status {
    shared::directional_derivative::<M, Fmi2>(
        c,
        shared::DirectionalArrays {
            unknowns,
            n_unknowns,
            knowns,
            n_knowns,
            seed: dv_known,
            n_seed: None,
            sensitivity: dv_unknown,
            n_sensitivity: None,
        },
        "providesDirectionalDerivative is false for <CoSimulation> in modelDescription.xml",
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

// ---------------------------------------------------------------------------------------------
// Model Exchange functions
// ---------------------------------------------------------------------------------------------

/// `fmi2EnterEventMode`.
pub unsafe fn enter_event_mode<M: FmuModel>(c: Fmi2Component) -> Fmi2Status {
    shared::enter_event_mode::<M, Fmi2>(c)
}

/// `fmi2NewDiscreteStates`: one update per event; `nextEventTime` the next time event.
pub unsafe fn new_discrete_states<M: FmuModel>(
    c: Fmi2Component,
    info: *mut Fmi2EventInfo,
) -> Fmi2Status {
    let null = info.is_null().then_some("fmi2eventInfo");
    shared::update_discrete_states::<M, Fmi2>(c, null, |u| {
        let b = |x: bool| if x { FMI2_TRUE } else { FMI2_FALSE };
        *info = Fmi2EventInfo {
            new_discrete_states_needed: b(u.discrete_states_need_update),
            terminate_simulation: b(u.terminate_simulation),
            nominals_of_continuous_states_changed: b(u.nominals_changed),
            values_of_continuous_states_changed: b(u.values_changed),
            next_event_time_defined: b(u.next_event_time.is_some()),
            next_event_time: u.next_event_time.unwrap_or(0.0),
        };
    })
}

/// `fmi2EnterContinuousTimeMode`.
pub unsafe fn enter_continuous_time_mode<M: FmuModel>(c: Fmi2Component) -> Fmi2Status {
    shared::enter_continuous_time_mode::<M, Fmi2>(c)
}

/// `fmi2CompletedIntegratorStep`.
pub unsafe fn completed_integrator_step<M: FmuModel>(
    c: Fmi2Component,
    enter_event_mode: *mut Fmi2Boolean,
    terminate_simulation: *mut Fmi2Boolean,
) -> Fmi2Status {
    let null = if enter_event_mode.is_null() {
        Some("enterEventMode")
    } else if terminate_simulation.is_null() {
        Some("terminateSimulation")
    } else {
        None
    };
    shared::completed_integrator_step::<M, Fmi2>(c, null, |event, terminate| {
        *enter_event_mode = if event { FMI2_TRUE } else { FMI2_FALSE };
        *terminate_simulation = if terminate { FMI2_TRUE } else { FMI2_FALSE };
    })
}

/// `fmi2SetTime`.
pub unsafe fn set_time<M: FmuModel>(c: Fmi2Component, time: Fmi2Real) -> Fmi2Status {
    shared::set_time::<M, Fmi2>(c, time)
}

/// `fmi2SetContinuousStates`.
pub unsafe fn set_continuous_states<M: FmuModel>(
    c: Fmi2Component,
    x: *const Fmi2Real,
    nx: size_t,
) -> Fmi2Status {
    shared::set_continuous_states::<M, Fmi2>(c, x, nx, "x")
}

/// `fmi2GetDerivatives`.
pub unsafe fn get_derivatives<M: FmuModel>(
    c: Fmi2Component,
    derivatives: *mut Fmi2Real,
    nx: size_t,
) -> Fmi2Status {
    let get = Instance::<M>::get_derivatives;
    shared::get_vector(c, Call::GetDerivatives, derivatives, nx, "derivatives", get)
}

/// `fmi2GetEventIndicators`.
pub unsafe fn get_event_indicators<M: FmuModel>(
    c: Fmi2Component,
    indicators: *mut Fmi2Real,
    ni: size_t,
) -> Fmi2Status {
    let get = Instance::<M>::get_event_indicators;
    shared::get_vector(
        c,
        Call::GetEventIndicators,
        indicators,
        ni,
        "eventIndicators",
        get,
    )
}

/// `fmi2GetContinuousStates`.
pub unsafe fn get_continuous_states<M: FmuModel>(
    c: Fmi2Component,
    x: *mut Fmi2Real,
    nx: size_t,
) -> Fmi2Status {
    let get = Instance::<M>::get_continuous_states;
    shared::get_vector(c, Call::GetContinuousStates, x, nx, "x", get)
}

/// `fmi2GetNominalsOfContinuousStates`.
pub unsafe fn get_nominals_of_continuous_states<M: FmuModel>(
    c: Fmi2Component,
    x_nominal: *mut Fmi2Real,
    nx: size_t,
) -> Fmi2Status {
    let get = Instance::<M>::get_nominals;
    shared::get_vector(
        c,
        Call::GetNominalsOfContinuousStates,
        x_nominal,
        nx,
        "x_nominal",
        get,
    )
}
