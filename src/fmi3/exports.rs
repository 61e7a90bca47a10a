//! The 75 functions of the FMI 3.0 API for any [`FmuModel`], with the standard's C arguments.
//! An FMU's library exports them under the standard's names with [`crate::export_fmi3`],
//! which calls these. What FMI 2.0 does alike is written once in [`crate::exports`]; what is
//! FMI 3.0's own is here: instantiation with its flags, fmi3EnterInitializationMode with the
//! experiment's times, Get and Set with `nValues` and the one-byte Boolean, fmi3DoStep and
//! the Model Exchange functions with their output arguments, and the functions of the
//! interfaces and capabilities this FMU does not have, each answering fmi3Error with a message
//! that says so.
//!
//! See [`crate::exports`] for the safety contract.
#![allow(clippy::missing_safety_doc)]

use super::*;
use crate::exports as shared;
use crate::handles::new_component;
use crate::instance::FmuModel;
use crate::logger::{Category, Logger};
use crate::standard::Fmi3;
use crate::state::{Call, Interface};
use libc::size_t;
use std::ffi::CStr;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// The instance type of the FMI 3.0 exports.
type Instance<M> = crate::instance::Instance<M, Fmi3>;

/// `const char* fmi3GetVersion(void)`.
pub fn get_version() -> *const libc::c_char {
    c"3.0".as_ptr()
}

/// `fmi3SetDebugLogging`.
pub unsafe fn set_debug_logging<M: FmuModel>(
    c: Fmi3Instance,
    logging_on: Fmi3Boolean,
    n_categories: size_t,
    categories: *const Fmi3String,
) -> Fmi3Status {
    shared::set_debug_logging::<M, Fmi3>(c, logging_on, n_categories, categories)
}

/// The arguments of `fmi3InstantiateCoSimulation` that this FMU checks.
pub struct CoSimulationRequest {
    pub instance_name: Fmi3String,
    pub instantiation_token: Fmi3String,
    pub logging_on: bool,
    pub event_mode_used: bool,
    pub n_required_intermediate_variables: size_t,
    pub instance_environment: Fmi3InstanceEnvironment,
    pub log_message: Option<Fmi3LogMessageCallback>,
}

/// `fmi3InstantiateCoSimulation`: a new instance of `M`, or NULL (after logging why) for a
/// NULL or empty instance name, a NULL or wrong instantiation token, `eventModeUsed` (this FMU
/// has no Event Mode) or intermediate variables (it provides no intermediate update). The
/// resource path is not used (the FMU has no resources); early return is never taken.
pub unsafe fn instantiate_co_simulation<M: FmuModel>(r: CoSimulationRequest) -> Fmi3Instance {
    let result = catch_unwind(AssertUnwindSafe(|| {
        let name = shared::instance_name(r.instance_name);
        let logger = Logger::fmi3(
            r.log_message,
            r.instance_environment,
            name.unwrap_or("?"),
            r.logging_on,
            M::description().log_categories,
        );
        let fail = |msg: String| {
            logger.log_always(
                Fmi3Status::Error,
                Category::Error,
                &format!("fmi3InstantiateCoSimulation: {msg}"),
            );
            std::ptr::null_mut()
        };
        match name {
            None => return fail("instanceName is NULL or not UTF-8".into()),
            Some(n) if n.trim().is_empty() => return fail("instanceName is empty".into()),
            _ => {}
        }
        if r.instantiation_token.is_null() {
            return fail("instantiationToken is NULL".into());
        }
        let token = CStr::from_ptr(r.instantiation_token).to_string_lossy();
        let ours = M::description();
        if token != ours.instantiation_token {
            return fail(format!(
                "wrong instantiationToken '{token}': this binary is {} {} (the modelDescription.xml and the binary do not belong together)",
                ours.model_identifier, ours.instantiation_token
            ));
        }
        if r.event_mode_used {
            return fail(
                "eventModeUsed is true, but this FMU has no Event Mode (hasEventMode=\"false\")"
                    .into(),
            );
        }
        if r.n_required_intermediate_variables > 0 {
            return fail(format!(
                "{} required intermediate variables requested, but this FMU provides no intermediate update (providesIntermediateUpdate=\"false\")",
                r.n_required_intermediate_variables
            ));
        }
        new_component(Instance::<M>::new(logger, Interface::CoSimulation))
    }));
    result.unwrap_or(std::ptr::null_mut())
}

/// The arguments of `fmi3InstantiateModelExchange` that this FMU checks.
pub struct ModelExchangeRequest {
    pub instance_name: Fmi3String,
    pub instantiation_token: Fmi3String,
    pub logging_on: bool,
    pub instance_environment: Fmi3InstanceEnvironment,
    pub log_message: Option<Fmi3LogMessageCallback>,
}

/// `fmi3InstantiateModelExchange`: a new Model Exchange instance of `M`, or NULL (after logging
/// why) for a NULL or empty instance name, a NULL or wrong instantiation token, or a model
/// without Model Exchange.
pub unsafe fn instantiate_model_exchange<M: FmuModel>(r: ModelExchangeRequest) -> Fmi3Instance {
    const F: &str = "fmi3InstantiateModelExchange";
    if !M::description().model_exchange() {
        return instantiate_other::<M>(F, r.instance_name, r.instance_environment, r.log_message);
    }
    let result = catch_unwind(AssertUnwindSafe(|| {
        let name = shared::instance_name(r.instance_name);
        let logger = Logger::fmi3(
            r.log_message,
            r.instance_environment,
            name.unwrap_or("?"),
            r.logging_on,
            M::description().log_categories,
        );
        let fail = |msg: String| {
            logger.log_always(Fmi3Status::Error, Category::Error, &format!("{F}: {msg}"));
            std::ptr::null_mut()
        };
        match name {
            None => return fail("instanceName is NULL or not UTF-8".into()),
            Some(n) if n.trim().is_empty() => return fail("instanceName is empty".into()),
            _ => {}
        }
        if r.instantiation_token.is_null() {
            return fail("instantiationToken is NULL".into());
        }
        let token = CStr::from_ptr(r.instantiation_token).to_string_lossy();
        let ours = M::description();
        if token != ours.instantiation_token {
            return fail(format!(
                "wrong instantiationToken '{token}': this binary is {} {} (the modelDescription.xml and the binary do not belong together)",
                ours.model_identifier, ours.instantiation_token
            ));
        }
        new_component(Instance::<M>::new(logger, Interface::ModelExchange))
    }));
    result.unwrap_or(std::ptr::null_mut())
}

/// `fmi3InstantiateModelExchange` (for a model without it), `fmi3InstantiateScheduledExecution`:
/// NULL, after logging that this FMU does not implement the interface.
pub unsafe fn instantiate_other<M: FmuModel>(
    function: &str,
    instance_name: Fmi3String,
    instance_environment: Fmi3InstanceEnvironment,
    log_message: Option<Fmi3LogMessageCallback>,
) -> Fmi3Instance {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        let name = shared::instance_name(instance_name).unwrap_or("?");
        Logger::fmi3(
            log_message,
            instance_environment,
            name,
            true,
            &crate::logger::GENERIC_CATEGORIES,
        )
        .log_always(
            Fmi3Status::Error,
            Category::Error,
            &format!(
                "{function}: not supported: this FMU implements FMI 3.0 {}",
                if M::description().model_exchange() {
                    "Co-Simulation and Model Exchange only (use fmi3InstantiateCoSimulation or fmi3InstantiateModelExchange)"
                } else {
                    "Co-Simulation only (use fmi3InstantiateCoSimulation)"
                }
            ),
        );
    }));
    std::ptr::null_mut()
}

/// `fmi3FreeInstance`: a NULL instance is ignored.
pub unsafe fn free_instance<M: FmuModel>(c: Fmi3Instance) {
    shared::free_instance::<M, Fmi3>(c)
}

/// `fmi3EnterInitializationMode`: the experiment's times (the tolerance is checked, not used),
/// then Initialization Mode.
pub unsafe fn enter_initialization_mode<M: FmuModel>(
    c: Fmi3Instance,
    tolerance_defined: Fmi3Boolean,
    tolerance: Fmi3Float64,
    start_time: Fmi3Float64,
    stop_time_defined: Fmi3Boolean,
    stop_time: Fmi3Float64,
) -> Fmi3Status {
    let tolerance = tolerance_defined.then_some(tolerance);
    let stop_time = stop_time_defined.then_some(stop_time);
    shared::with_instance::<M, Fmi3>(c, "fmi3EnterInitializationMode", |s| {
        s.enter_initialization_mode_with(tolerance, start_time, stop_time)
    })
}

pub unsafe fn exit_initialization_mode<M: FmuModel>(c: Fmi3Instance) -> Fmi3Status {
    shared::exit_initialization_mode::<M, Fmi3>(c)
}

pub unsafe fn terminate<M: FmuModel>(c: Fmi3Instance) -> Fmi3Status {
    shared::terminate::<M, Fmi3>(c)
}

pub unsafe fn reset<M: FmuModel>(c: Fmi3Instance) -> Fmi3Status {
    shared::reset::<M, Fmi3>(c)
}

/// `fmi3GetFloat64`.
pub unsafe fn get_float64<M: FmuModel>(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: size_t,
    values: *mut Fmi3Float64,
    n_values: size_t,
) -> Fmi3Status {
    let get = Instance::<M>::get_real;
    shared::get_values(c, Call::GetReal, vr, nvr, values, Some(n_values), get)
}

/// `fmi3GetInt32`.
pub unsafe fn get_int32<M: FmuModel>(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: size_t,
    values: *mut Fmi3Int32,
    n_values: size_t,
) -> Fmi3Status {
    let get = Instance::<M>::get_integer;
    shared::get_values(c, Call::GetInteger, vr, nvr, values, Some(n_values), get)
}

/// `fmi3GetBoolean`: one-byte C `bool` values.
pub unsafe fn get_boolean<M: FmuModel>(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: size_t,
    values: *mut Fmi3Boolean,
    n_values: size_t,
) -> Fmi3Status {
    let get = Instance::<M>::get_boolean::<bool>;
    shared::get_values(c, Call::GetBoolean, vr, nvr, values, Some(n_values), get)
}

/// `fmi3SetFloat64`.
pub unsafe fn set_float64<M: FmuModel>(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: size_t,
    values: *const Fmi3Float64,
    n_values: size_t,
) -> Fmi3Status {
    let set = Instance::<M>::set_real;
    shared::set_values(c, Call::SetReal, vr, nvr, values, Some(n_values), set)
}

/// `fmi3SetInt32`.
pub unsafe fn set_int32<M: FmuModel>(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: size_t,
    values: *const Fmi3Int32,
    n_values: size_t,
) -> Fmi3Status {
    let set = Instance::<M>::set_integer;
    shared::set_values(c, Call::SetInteger, vr, nvr, values, Some(n_values), set)
}

/// `fmi3SetBoolean`: the values are read as bytes (any byte but 0 is true), so that a caller's
/// `bool` array with other bytes than 0 and 1 is well defined.
pub unsafe fn set_boolean<M: FmuModel>(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: size_t,
    values: *const Fmi3Boolean,
    n_values: size_t,
) -> Fmi3Status {
    let set = Instance::<M>::set_boolean::<u8>;
    let bytes = values as *const u8;
    shared::set_values(c, Call::SetBoolean, vr, nvr, bytes, Some(n_values), set)
}

/// Get or Set of a type this FMU has no variables of (`values_given`: the values array is not
/// NULL; `n_values`: None for the Clock functions, which have no such argument).
#[allow(clippy::too_many_arguments)]
pub unsafe fn no_variables_of_type<M: FmuModel>(
    c: Fmi3Instance,
    function: &'static str,
    type_name: &'static str,
    set: bool,
    vr: *const Fmi3ValueReference,
    nvr: size_t,
    values_given: bool,
    n_values: Option<size_t>,
) -> Fmi3Status {
    let call = if set { Call::Set } else { Call::Get };
    shared::no_variables_of_type::<M, Fmi3>(
        c,
        function,
        type_name,
        call,
        vr,
        nvr,
        values_given,
        n_values,
    )
}

/// A function of an interface or capability this FMU does not have.
pub unsafe fn unsupported<M: FmuModel>(
    c: Fmi3Instance,
    function: &'static str,
    reason: &str,
) -> Fmi3Status {
    shared::unsupported::<M, Fmi3>(c, function, Call::Unsupported, reason)
}

/// `fmi3GetFMUState`.
pub unsafe fn get_fmu_state<M: FmuModel>(c: Fmi3Instance, state: *mut Fmi3FmuState) -> Fmi3Status {
    shared::get_fmu_state::<M, Fmi3>(c, state)
}

/// `fmi3SetFMUState`.
pub unsafe fn set_fmu_state<M: FmuModel>(c: Fmi3Instance, state: Fmi3FmuState) -> Fmi3Status {
    shared::set_fmu_state::<M, Fmi3>(c, state)
}

/// `fmi3FreeFMUState`.
pub unsafe fn free_fmu_state<M: FmuModel>(c: Fmi3Instance, state: *mut Fmi3FmuState) -> Fmi3Status {
    shared::free_fmu_state::<M, Fmi3>(c, state)
}

/// `fmi3SerializedFMUStateSize`.
pub unsafe fn serialized_fmu_state_size<M: FmuModel>(
    c: Fmi3Instance,
    state: Fmi3FmuState,
    size: *mut size_t,
) -> Fmi3Status {
    shared::serialized_fmu_state_size::<M, Fmi3>(c, state, size)
}

/// `fmi3SerializeFMUState`.
pub unsafe fn serialize_fmu_state<M: FmuModel>(
    c: Fmi3Instance,
    state: Fmi3FmuState,
    bytes: *mut Fmi3Byte,
    size: size_t,
) -> Fmi3Status {
    shared::serialize_fmu_state::<M, Fmi3>(c, state, bytes, size)
}

/// `fmi3DeserializeFMUState`.
pub unsafe fn deserialize_fmu_state<M: FmuModel>(
    c: Fmi3Instance,
    bytes: *const Fmi3Byte,
    size: size_t,
    state: *mut Fmi3FmuState,
) -> Fmi3Status {
    shared::deserialize_fmu_state::<M, Fmi3>(c, bytes, size, state)
}

/// The output arguments of `fmi3DoStep`.
pub struct StepOutputs {
    pub event_handling_needed: *mut Fmi3Boolean,
    pub terminate_simulation: *mut Fmi3Boolean,
    pub early_return: *mut Fmi3Boolean,
    pub last_successful_time: *mut Fmi3Float64,
}

/// `fmi3DoStep`: the step of the generic instance, then its outputs: no event and no early
/// return (this FMU has neither), `terminateSimulation` true after a discarded step (the state
/// could not be advanced finitely; the FMU asks the importer to stop), `lastSuccessfulTime`
/// the time reached (the start of the step if it was not taken).
pub unsafe fn do_step<M: FmuModel>(
    c: Fmi3Instance,
    current_communication_point: Fmi3Float64,
    communication_step_size: Fmi3Float64,
    outputs: StepOutputs,
) -> Fmi3Status {
    const F: &str = "fmi3DoStep";
    shared::with_instance::<M, Fmi3>(c, F, |s| {
        for (name, null) in [
            (
                "eventHandlingNeeded",
                outputs.event_handling_needed.is_null(),
            ),
            (
                "terminateSimulation",
                outputs.terminate_simulation.is_null(),
            ),
            ("earlyReturn", outputs.early_return.is_null()),
            ("lastSuccessfulTime", outputs.last_successful_time.is_null()),
        ] {
            if null {
                return s.refuse_call(Fmi3Status::Error, F, &format!("argument {name} is NULL"));
            }
        }
        let status = s.do_step(current_communication_point, communication_step_size);
        *outputs.event_handling_needed = false;
        *outputs.early_return = false;
        *outputs.terminate_simulation = status == Fmi3Status::Discard;
        *outputs.last_successful_time = s.last_successful_time();
        status
    })
}

// ---------------------------------------------------------------------------------------------
// Model Exchange functions
// ---------------------------------------------------------------------------------------------

/// What a Co-Simulation instance answers to fmi3EnterEventMode and fmi3UpdateDiscreteStates.
const NO_EVENT_MODE: &str =
    "hasEventMode is false for <CoSimulation>: a Co-Simulation instance has no Event Mode";

/// Whether `c` is a live Co-Simulation instance (the functions of Event Mode belong to both
/// interfaces, and Co-Simulation does not have them here).
unsafe fn co_simulation<M: FmuModel>(c: Fmi3Instance) -> bool {
    crate::handles::component::<M, Fmi3>(c)
        .is_some_and(|comp| comp.instance.interface() == Interface::CoSimulation)
}

/// `fmi3EnterEventMode`: Model Exchange; not supported for a Co-Simulation instance.
pub unsafe fn enter_event_mode<M: FmuModel>(c: Fmi3Instance) -> Fmi3Status {
    if co_simulation::<M>(c) {
        return unsupported::<M>(c, "fmi3EnterEventMode", NO_EVENT_MODE);
    }
    shared::enter_event_mode::<M, Fmi3>(c)
}

/// The output arguments of `fmi3UpdateDiscreteStates`.
pub struct UpdateOutputs {
    pub discrete_states_need_update: *mut Fmi3Boolean,
    pub terminate_simulation: *mut Fmi3Boolean,
    pub nominals_changed: *mut Fmi3Boolean,
    pub values_changed: *mut Fmi3Boolean,
    pub next_event_time_defined: *mut Fmi3Boolean,
    pub next_event_time: *mut Fmi3Float64,
}

/// `fmi3UpdateDiscreteStates`: Model Exchange; not supported for a Co-Simulation instance.
pub unsafe fn update_discrete_states<M: FmuModel>(c: Fmi3Instance, o: UpdateOutputs) -> Fmi3Status {
    if co_simulation::<M>(c) {
        return unsupported::<M>(c, "fmi3UpdateDiscreteStates", NO_EVENT_MODE);
    }
    let null = [
        (
            "discreteStatesNeedUpdate",
            o.discrete_states_need_update.is_null(),
        ),
        ("terminateSimulation", o.terminate_simulation.is_null()),
        (
            "nominalsOfContinuousStatesChanged",
            o.nominals_changed.is_null(),
        ),
        (
            "valuesOfContinuousStatesChanged",
            o.values_changed.is_null(),
        ),
        ("nextEventTimeDefined", o.next_event_time_defined.is_null()),
        ("nextEventTime", o.next_event_time.is_null()),
    ]
    .into_iter()
    .find_map(|(name, null)| null.then_some(name));
    shared::update_discrete_states::<M, Fmi3>(c, null, |u| {
        *o.discrete_states_need_update = u.discrete_states_need_update;
        *o.terminate_simulation = u.terminate_simulation;
        *o.nominals_changed = u.nominals_changed;
        *o.values_changed = u.values_changed;
        *o.next_event_time_defined = u.next_event_time.is_some();
        *o.next_event_time = u.next_event_time.unwrap_or(0.0);
    })
}

/// `fmi3EnterContinuousTimeMode`.
pub unsafe fn enter_continuous_time_mode<M: FmuModel>(c: Fmi3Instance) -> Fmi3Status {
    shared::enter_continuous_time_mode::<M, Fmi3>(c)
}

/// `fmi3CompletedIntegratorStep`.
pub unsafe fn completed_integrator_step<M: FmuModel>(
    c: Fmi3Instance,
    _no_set_fmu_state_prior_to_current_point: Fmi3Boolean,
    enter_event_mode: *mut Fmi3Boolean,
    terminate_simulation: *mut Fmi3Boolean,
) -> Fmi3Status {
    let null = if enter_event_mode.is_null() {
        Some("enterEventMode")
    } else if terminate_simulation.is_null() {
        Some("terminateSimulation")
    } else {
        None
    };
    shared::completed_integrator_step::<M, Fmi3>(c, null, |event, terminate| {
        *enter_event_mode = event;
        *terminate_simulation = terminate;
    })
}

/// `fmi3SetTime`.
pub unsafe fn set_time<M: FmuModel>(c: Fmi3Instance, time: Fmi3Float64) -> Fmi3Status {
    shared::set_time::<M, Fmi3>(c, time)
}

/// `fmi3SetContinuousStates`.
pub unsafe fn set_continuous_states<M: FmuModel>(
    c: Fmi3Instance,
    continuous_states: *const Fmi3Float64,
    n_continuous_states: size_t,
) -> Fmi3Status {
    shared::set_continuous_states::<M, Fmi3>(
        c,
        continuous_states,
        n_continuous_states,
        "continuousStates",
    )
}

/// `fmi3GetContinuousStateDerivatives`.
pub unsafe fn get_continuous_state_derivatives<M: FmuModel>(
    c: Fmi3Instance,
    derivatives: *mut Fmi3Float64,
    n_continuous_states: size_t,
) -> Fmi3Status {
    let get = Instance::<M>::get_derivatives;
    shared::get_vector(
        c,
        Call::GetDerivatives,
        derivatives,
        n_continuous_states,
        "derivatives",
        get,
    )
}

/// `fmi3GetEventIndicators`.
pub unsafe fn get_event_indicators<M: FmuModel>(
    c: Fmi3Instance,
    event_indicators: *mut Fmi3Float64,
    n_event_indicators: size_t,
) -> Fmi3Status {
    let get = Instance::<M>::get_event_indicators;
    shared::get_vector(
        c,
        Call::GetEventIndicators,
        event_indicators,
        n_event_indicators,
        "eventIndicators",
        get,
    )
}

/// `fmi3GetContinuousStates`.
pub unsafe fn get_continuous_states<M: FmuModel>(
    c: Fmi3Instance,
    continuous_states: *mut Fmi3Float64,
    n_continuous_states: size_t,
) -> Fmi3Status {
    let get = Instance::<M>::get_continuous_states;
    shared::get_vector(
        c,
        Call::GetContinuousStates,
        continuous_states,
        n_continuous_states,
        "continuousStates",
        get,
    )
}

/// `fmi3GetNominalsOfContinuousStates`.
pub unsafe fn get_nominals_of_continuous_states<M: FmuModel>(
    c: Fmi3Instance,
    nominals: *mut Fmi3Float64,
    n_continuous_states: size_t,
) -> Fmi3Status {
    let get = Instance::<M>::get_nominals;
    shared::get_vector(
        c,
        Call::GetNominalsOfContinuousStates,
        nominals,
        n_continuous_states,
        "nominals",
        get,
    )
}

/// `fmi3GetNumberOfContinuousStates`, `fmi3GetNumberOfEventIndicators` (`call` says which).
unsafe fn number_of<M: FmuModel>(c: Fmi3Instance, call: Call, n: *mut size_t) -> Fmi3Status {
    let f = <Fmi3 as crate::standard::Standard>::name(call);
    shared::with_instance::<M, Fmi3>(c, f, |s| {
        if n.is_null() {
            let status = s.check_call(call, f);
            if status != Fmi3Status::Ok {
                return status;
            }
            return s.refuse_call(Fmi3Status::Error, f, "the output argument is NULL");
        }
        match s.number_of(call) {
            Ok(count) => {
                *n = count;
                Fmi3Status::Ok
            }
            Err(status) => status,
        }
    })
}

/// `fmi3GetNumberOfContinuousStates`.
pub unsafe fn get_number_of_continuous_states<M: FmuModel>(
    c: Fmi3Instance,
    n_continuous_states: *mut size_t,
) -> Fmi3Status {
    number_of::<M>(c, Call::GetNumberOfContinuousStates, n_continuous_states)
}

/// `fmi3GetNumberOfEventIndicators`.
pub unsafe fn get_number_of_event_indicators<M: FmuModel>(
    c: Fmi3Instance,
    n_event_indicators: *mut size_t,
) -> Fmi3Status {
    number_of::<M>(c, Call::GetNumberOfEventIndicators, n_event_indicators)
}

/// `fmi3GetDirectionalDerivative`: of the outputs and state derivatives with respect to the
/// states and inputs (Model Exchange); not supported in Co-Simulation.
#[allow(clippy::too_many_arguments)]
pub unsafe fn get_directional_derivative<M: FmuModel>(
    c: Fmi3Instance,
    unknowns: *const Fmi3ValueReference,
    n_unknowns: size_t,
    knowns: *const Fmi3ValueReference,
    n_knowns: size_t,
    seed: *const Fmi3Float64,
    n_seed: size_t,
    sensitivity: *mut Fmi3Float64,
    n_sensitivity: size_t,
) -> Fmi3Status {
    shared::directional_derivative::<M, Fmi3>(
        c,
        shared::DirectionalArrays {
            unknowns,
            n_unknowns,
            knowns,
            n_knowns,
            seed,
            n_seed: Some(n_seed),
            sensitivity,
            n_sensitivity: Some(n_sensitivity),
        },
        "providesDirectionalDerivatives is false for <CoSimulation>",
    )
}
