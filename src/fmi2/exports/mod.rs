//! The 34 functions of the FMI 2.0 common and Co-Simulation APIs for any [`FmuModel`], with
//! the standard's C arguments. An FMU's library exports them under the standard's names with
//! [`crate::export_fmi2`], which calls these.
//!
//! Every function catches panics (a caught panic logs, poisons the instance and answers
//! fmi2Fatal), checks the component and every pointer and length, then hands safe Rust values
//! to the generic [`Instance`].
//!
//! # Safety
//!
//! The functions are `unsafe` because they take raw pointers. Their contract is the FMI 2.0
//! standard's: a component is NULL or a pointer returned by `fmi2Instantiate` and not yet
//! freed, and each array holds at least the length passed with it. Within that contract no
//! call can cause undefined behaviour; NULL pointers and a NULL or foreign component are
//! detected and answered with fmi2Error.
#![allow(clippy::missing_safety_doc)]

use super::*;
use crate::handles::{array, array_mut, component, free_component, new_component, null_array};
use crate::instance::FmuModel;
use crate::logger::{Category, Logger};
use crate::standard::Fmi2;
use crate::state::{Call, State};
use libc::{c_char, size_t};
use std::ffi::CStr;
use std::panic::{catch_unwind, AssertUnwindSafe};

mod fmu_state;
pub use fmu_state::*;

/// The instance type of the FMI 2.0 exports.
type Instance<M> = crate::instance::Instance<M, Fmi2>;

/// [`crate::handles::with_instance`] for an FMI 2.0 component.
fn with_instance<M: FmuModel>(
    c: Fmi2Component,
    function: &'static str,
    f: impl FnOnce(&mut Instance<M>) -> Fmi2Status,
) -> Fmi2Status {
    crate::handles::with_instance::<M, Fmi2>(c, function, f)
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
    const F: &str = "fmi2SetDebugLogging";
    with_instance::<M>(c, F, |s| {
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
    let _ = catch_unwind(AssertUnwindSafe(|| {
        let Some(comp) = component::<M, Fmi2>(c) else {
            return;
        };
        if comp
            .instance
            .check_call(Call::FreeInstance, "fmi2FreeInstance")
            != Fmi2Status::Ok
        {
            return;
        }
        free_component::<M, Fmi2>(c);
    }));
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
    with_instance::<M>(c, "fmi2ExitInitializationMode", |s| {
        s.exit_initialization_mode()
    })
}

/// `fmi2Terminate`.
pub unsafe fn terminate<M: FmuModel>(c: Fmi2Component) -> Fmi2Status {
    with_instance::<M>(c, "fmi2Terminate", |s| s.terminate())
}

/// `fmi2Reset`.
pub unsafe fn reset<M: FmuModel>(c: Fmi2Component) -> Fmi2Status {
    with_instance::<M>(c, "fmi2Reset", |s| s.reset())
}

/// The common part of the fmi2GetXxx functions: pointer and length checks.
unsafe fn get_values<M: FmuModel, T>(
    c: Fmi2Component,
    function: &'static str,
    vr: *const Fmi2ValueReference,
    nvr: size_t,
    value: *mut T,
    getter: fn(&mut Instance<M>, &[u32], &mut [T]) -> Fmi2Status,
) -> Fmi2Status {
    with_instance::<M>(c, function, |s| {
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
unsafe fn set_values<M: FmuModel, T>(
    c: Fmi2Component,
    function: &'static str,
    vr: *const Fmi2ValueReference,
    nvr: size_t,
    value: *const T,
    setter: fn(&mut Instance<M>, &[u32], &[T]) -> Fmi2Status,
) -> Fmi2Status {
    with_instance::<M>(c, function, |s| {
        let Some(vrs) = array(vr, nvr) else {
            return null_array(s, function, "vr", nvr);
        };
        let Some(values) = array(value, nvr) else {
            return null_array(s, function, "value", nvr);
        };
        setter(s, vrs, values)
    })
}

/// `fmi2GetReal`.
pub unsafe fn get_real<M: FmuModel>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: size_t,
    value: *mut Fmi2Real,
) -> Fmi2Status {
    get_values(c, "fmi2GetReal", vr, nvr, value, Instance::<M>::get_real)
}

/// `fmi2GetInteger`.
pub unsafe fn get_integer<M: FmuModel>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: size_t,
    value: *mut Fmi2Integer,
) -> Fmi2Status {
    get_values(
        c,
        "fmi2GetInteger",
        vr,
        nvr,
        value,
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
    get_values(
        c,
        "fmi2GetBoolean",
        vr,
        nvr,
        value,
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
    set_values(c, "fmi2SetReal", vr, nvr, value, Instance::<M>::set_real)
}

/// `fmi2SetInteger`.
pub unsafe fn set_integer<M: FmuModel>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: size_t,
    value: *const Fmi2Integer,
) -> Fmi2Status {
    set_values(
        c,
        "fmi2SetInteger",
        vr,
        nvr,
        value,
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
    set_values(
        c,
        "fmi2SetBoolean",
        vr,
        nvr,
        value,
        Instance::<M>::set_boolean,
    )
}

/// The fmi2GetString and fmi2SetString functions: this FMU has no String variables.
unsafe fn string_access<M: FmuModel, T>(
    c: Fmi2Component,
    function: &'static str,
    call: Call,
    vr: *const Fmi2ValueReference,
    nvr: size_t,
    value: *const T,
) -> Fmi2Status {
    with_instance::<M>(c, function, |s| {
        let Some(vrs) = array(vr, nvr) else {
            return null_array(s, function, "vr", nvr);
        };
        if nvr > 0 && value.is_null() {
            return null_array(s, function, "value", nvr);
        }
        s.string_access(function, call, vrs)
    })
}

/// `fmi2GetString`.
pub unsafe fn get_string<M: FmuModel>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: size_t,
    value: *mut Fmi2String,
) -> Fmi2Status {
    string_access::<M, _>(
        c,
        "fmi2GetString",
        Call::Get,
        vr,
        nvr,
        value as *const Fmi2String,
    )
}

/// `fmi2SetString`.
pub unsafe fn set_string<M: FmuModel>(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: size_t,
    value: *const Fmi2String,
) -> Fmi2Status {
    string_access::<M, _>(c, "fmi2SetString", Call::Set, vr, nvr, value)
}

/// `fmi2GetDirectionalDerivative`: not supported.
pub unsafe fn get_directional_derivative<M: FmuModel>(c: Fmi2Component) -> Fmi2Status {
    with_instance::<M>(c, "fmi2GetDirectionalDerivative", |s| {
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

/// `fmi2SetRealInputDerivatives`: not supported.
pub unsafe fn set_real_input_derivatives<M: FmuModel>(c: Fmi2Component) -> Fmi2Status {
    with_instance::<M>(c, "fmi2SetRealInputDerivatives", |s| {
        s.unsupported(
            "fmi2SetRealInputDerivatives",
            Call::SetRealInputDerivatives,
            "canInterpolateInputs is false: inputs are held over each step",
        )
    })
}

/// `fmi2GetRealOutputDerivatives`: not supported.
pub unsafe fn get_real_output_derivatives<M: FmuModel>(c: Fmi2Component) -> Fmi2Status {
    with_instance::<M>(c, "fmi2GetRealOutputDerivatives", |s| {
        s.unsupported(
            "fmi2GetRealOutputDerivatives",
            Call::GetRealOutputDerivatives,
            "maxOutputDerivativeOrder is 0",
        )
    })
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
    with_instance::<M>(c, "fmi2CancelStep", |s| {
        s.unsupported(
            "fmi2CancelStep",
            Call::CancelStep,
            "fmi2DoStep never returns fmi2Pending, so there is no step to cancel",
        )
    })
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
