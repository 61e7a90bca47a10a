//! An FMI 3.0 Co-Simulation FMU behind the FMI 2.0 function table the master calls: the master's
//! loop (set start values, initialise, get/set Float64, step, terminate, reset) is the same for
//! both versions, so an FMI 3.0 instance is handed to it as an [`Adapter`] whose address is the
//! "component" of the FMI 2.0 functions below, each of which makes the one FMI 3.0 call it stands
//! for. `fmi2SetupExperiment` has no FMI 3.0 counterpart: its arguments are kept and given to
//! `fmi3EnterInitializationMode`.

use crate::fmu::{Functions, LoggerEnv};
use flexible_joint_fmu::fmi2::*;
use flexible_joint_fmu::fmi3::abi::*;
use flexible_joint_fmu::fmi3::*;
use flexible_joint_fmu::Status;
use std::cell::Cell;
use std::ffi::{c_void, CStr, CString};

/// The FMI 3.0 functions the adapter calls.
struct Fmi3Functions {
    free_instance: Fmi3FreeInstanceFn,
    enter_initialization_mode: Fmi3EnterInitializationModeFn,
    exit_initialization_mode: Fmi3ExitInitializationModeFn,
    terminate: Fmi3TerminateFn,
    reset: Fmi3ResetFn,
    get_float64: Fmi3GetFloat64Fn,
    get_int32: Fmi3GetInt32Fn,
    set_float64: Fmi3SetFloat64Fn,
    set_int32: Fmi3SetInt32Fn,
    set_boolean: Fmi3SetBooleanFn,
    do_step: Fmi3DoStepFn,
}

/// What `fmi2SetupExperiment` said, for `fmi3EnterInitializationMode`.
#[derive(Clone, Copy)]
struct Experiment {
    tolerance: Option<f64>,
    start: f64,
    stop: Option<f64>,
}

/// One FMI 3.0 instance and its functions.
pub struct Adapter {
    instance: Fmi3Instance,
    functions: Fmi3Functions,
    experiment: Cell<Experiment>,
}

/// The adapter whose address is `c`.
///
/// # Safety
/// `c` is the component [`bind`] returned, and its adapter is alive.
unsafe fn adapter<'a>(c: Fmi2Component) -> &'a Adapter {
    &*(c as *const Adapter)
}

/// The FMI 3.0 logger: the message is already formatted, so no C shim is needed; it goes to the
/// same sink as the FMI 2.0 logger's.
unsafe extern "C" fn log_message(
    env: Fmi3InstanceEnvironment,
    status: Fmi3Status,
    category: Fmi3String,
    message: Fmi3String,
) {
    let env = &*(env as *const LoggerEnv);
    let empty = c"".as_ptr();
    let text = if message.is_null() { empty } else { message };
    let category = if category.is_null() { empty } else { category };
    (env.sink)(env.user, empty, status as i32, category, text);
}

unsafe extern "C" fn setup_experiment(
    c: Fmi2Component,
    tolerance_defined: Fmi2Boolean,
    tolerance: Fmi2Real,
    start: Fmi2Real,
    stop_defined: Fmi2Boolean,
    stop: Fmi2Real,
) -> Fmi2Status {
    adapter(c).experiment.set(Experiment {
        tolerance: (tolerance_defined != 0).then_some(tolerance),
        start,
        stop: (stop_defined != 0).then_some(stop),
    });
    Status::Ok
}

unsafe extern "C" fn enter_initialization_mode(c: Fmi2Component) -> Fmi2Status {
    let a = adapter(c);
    let e = a.experiment.get();
    (a.functions.enter_initialization_mode)(
        a.instance,
        e.tolerance.is_some(),
        e.tolerance.unwrap_or(0.0),
        e.start,
        e.stop.is_some(),
        e.stop.unwrap_or(0.0),
    )
}

unsafe extern "C" fn exit_initialization_mode(c: Fmi2Component) -> Fmi2Status {
    let a = adapter(c);
    (a.functions.exit_initialization_mode)(a.instance)
}

unsafe extern "C" fn terminate(c: Fmi2Component) -> Fmi2Status {
    let a = adapter(c);
    (a.functions.terminate)(a.instance)
}

unsafe extern "C" fn reset(c: Fmi2Component) -> Fmi2Status {
    let a = adapter(c);
    (a.functions.reset)(a.instance)
}

unsafe extern "C" fn free_instance(c: Fmi2Component) {
    let a = adapter(c);
    (a.functions.free_instance)(a.instance)
}

/// An FMI 2.0 get or set of values whose FMI 3.0 counterpart takes the same values: the one
/// call, with as many values as value references.
macro_rules! forward_values {
    ($name:ident, $pointer:ty, $fmi3:ident) => {
        unsafe extern "C" fn $name(
            c: Fmi2Component,
            vr: *const Fmi2ValueReference,
            n: usize,
            values: $pointer,
        ) -> Fmi2Status {
            let a = adapter(c);
            (a.functions.$fmi3)(a.instance, vr, n, values, n)
        }
    };
}

forward_values!(get_real, *mut Fmi2Real, get_float64);
forward_values!(get_integer, *mut Fmi2Integer, get_int32);
forward_values!(set_real, *const Fmi2Real, set_float64);
forward_values!(set_integer, *const Fmi2Integer, set_int32);

unsafe extern "C" fn set_boolean(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    values: *const Fmi2Boolean,
) -> Fmi2Status {
    let a = adapter(c);
    // fmi3Boolean is a C bool, fmi2Boolean an int (set at initialisation only: a Vec is fine).
    let values: Vec<Fmi3Boolean> = (0..n).map(|k| *values.add(k) != 0).collect();
    (a.functions.set_boolean)(a.instance, vr, n, values.as_ptr(), n)
}

unsafe extern "C" fn do_step(
    c: Fmi2Component,
    t: Fmi2Real,
    h: Fmi2Real,
    no_set_prior: Fmi2Boolean,
) -> Fmi2Status {
    let a = adapter(c);
    let (mut event, mut terminate, mut early, mut last) = (false, false, false, t);
    let status = (a.functions.do_step)(
        a.instance,
        t,
        h,
        no_set_prior != 0,
        &mut event,
        &mut terminate,
        &mut early,
        &mut last,
    );
    // The FMU declares no event mode and no early return; one that asks to terminate has not
    // done the step the master goes on from.
    if status <= Status::Warning && terminate {
        return Status::Error;
    }
    status
}

/// Looks up the FMI 3.0 functions in `library`, instantiates the FMU for co-simulation and
/// returns the FMI 2.0 table that drives it, its component and the adapter behind it.
///
/// # Safety
/// `library` is an FMI 3.0 FMU's binary; `env` outlives the instance.
pub unsafe fn bind(
    library: &libloading::Library,
    file: &std::path::Path,
    instance_name: &CStr,
    token: &str,
    resource_path: &str,
    env: *mut LoggerEnv,
) -> Result<(Functions, Box<Adapter>), String> {
    macro_rules! symbol {
        ($name:literal, $type:ty) => {
            // SAFETY: the FMI 3.0 standard fixes the symbol's C signature.
            crate::fmu::lookup::<$type>(library, file, $name)?
        };
    }
    let instantiate = symbol!("fmi3InstantiateCoSimulation", Fmi3InstantiateCoSimulationFn);
    let functions = Fmi3Functions {
        free_instance: symbol!("fmi3FreeInstance", Fmi3FreeInstanceFn),
        enter_initialization_mode: symbol!(
            "fmi3EnterInitializationMode",
            Fmi3EnterInitializationModeFn
        ),
        exit_initialization_mode: symbol!(
            "fmi3ExitInitializationMode",
            Fmi3ExitInitializationModeFn
        ),
        terminate: symbol!("fmi3Terminate", Fmi3TerminateFn),
        reset: symbol!("fmi3Reset", Fmi3ResetFn),
        get_float64: symbol!("fmi3GetFloat64", Fmi3GetFloat64Fn),
        get_int32: symbol!("fmi3GetInt32", Fmi3GetInt32Fn),
        set_float64: symbol!("fmi3SetFloat64", Fmi3SetFloat64Fn),
        set_int32: symbol!("fmi3SetInt32", Fmi3SetInt32Fn),
        set_boolean: symbol!("fmi3SetBoolean", Fmi3SetBooleanFn),
        do_step: symbol!("fmi3DoStep", Fmi3DoStepFn),
    };
    let token = CString::new(token).map_err(|e| e.to_string())?;
    let resources = CString::new(resource_path).map_err(|e| e.to_string())?;
    let set_debug_logging = symbol!("fmi3SetDebugLogging", Fmi3SetDebugLoggingFn);
    // Logging on (FMI 3.0 delivers only what is switched on), then only the categories of a
    // status other than OK: what an FMI 2.0 FMU always delivers, so that a refused call or a
    // discarded step says why under either version.
    let instance = instantiate(
        instance_name.as_ptr(),
        token.as_ptr(),
        resources.as_ptr(),
        false,
        true,
        false,
        false,
        std::ptr::null(),
        0,
        env as *mut c_void,
        Some(log_message),
        None,
    );
    if instance.is_null() {
        return Err(format!(
            "{}: fmi3InstantiateCoSimulation failed: {:?}",
            file.display(),
            (*(*env).user.cast::<crate::fmu::Messages>()).borrow()
        ));
    }
    let statuses = [
        c"logStatusWarning".as_ptr(),
        c"logStatusDiscard".as_ptr(),
        c"logStatusError".as_ptr(),
        c"logStatusFatal".as_ptr(),
    ];
    for (on, categories) in [(false, &statuses[..0]), (true, &statuses[..])] {
        let status = set_debug_logging(instance, on, categories.len(), categories.as_ptr());
        if status != Status::Ok {
            return Err(format!(
                "{}: fmi3SetDebugLogging failed: {:?}",
                file.display(),
                (*(*env).user.cast::<crate::fmu::Messages>()).borrow()
            ));
        }
    }
    let adapter = Box::new(Adapter {
        instance,
        functions,
        experiment: Cell::new(Experiment {
            tolerance: None,
            start: 0.0,
            stop: None,
        }),
    });
    let table = Functions {
        setup_experiment,
        enter_initialization_mode,
        exit_initialization_mode,
        terminate,
        free_instance,
        get_real,
        get_integer,
        reset,
        set_real,
        set_integer,
        set_boolean,
        do_step,
    };
    Ok((table, adapter))
}

/// The component the FMI 2.0 table's functions take: the adapter's address.
pub fn component(adapter: &Adapter) -> Fmi2Component {
    adapter as *const Adapter as *mut c_void
}
