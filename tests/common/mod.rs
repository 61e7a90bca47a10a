//! What the C-API tests and the benchmarks share: a logger that collects messages, the callback
//! struct, instantiation and initialization through the exported functions.
//!
//! Each test binary drives one FMU crate (each exports the same `fmi2*` symbols, so two cannot
//! be linked into one binary) and names it in a module `api`:
//! `mod api { pub use plant_fmi2::fmi2_api::*; pub use flexible_joint_fmu::md::flexible_joint_plant as md; }`.
#![allow(dead_code)] // each test crate uses a part

use crate::api::*;
use flexible_joint_fmu::fmi2::*;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::sync::Mutex;

/// Collected log messages: (status, category, text).
pub type Log = Mutex<Vec<(i32, String, String)>>;

/// The logger callback. FMI declares it variadic; defining a C-variadic function is not stable
/// Rust, so this non-variadic function takes the one argument the FMU passes after the format
/// (always "%s"). On x86-64 System V (and AArch64 Linux for pointer arguments) a non-variadic
/// callee receives the same registers, so the call is well defined on the platforms the tests
/// run on.
pub unsafe extern "C" fn logger(
    env: *mut c_void,
    _name: *const c_char,
    status: c_int,
    category: *const c_char,
    format: *const c_char,
    text: *const c_char,
) {
    assert_eq!(CStr::from_ptr(format).to_str().unwrap(), "%s");
    let log = &*(env as *const Log);
    log.lock().unwrap().push((
        status,
        CStr::from_ptr(category).to_string_lossy().into_owned(),
        CStr::from_ptr(text).to_string_lossy().into_owned(),
    ));
}

/// The callbacks with [`logger`] and `log` as the component environment.
pub fn callbacks(log: &Log) -> Fmi2CallbackFunctions {
    type Fixed = unsafe extern "C" fn(
        *mut c_void,
        *const c_char,
        c_int,
        *const c_char,
        *const c_char,
        *const c_char,
    );
    Fmi2CallbackFunctions {
        // SAFETY: see `logger`.
        logger: Some(unsafe { std::mem::transmute::<Fixed, Fmi2CallbackLogger>(logger) }),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: log as *const Log as *mut c_void,
    }
}

/// A new Co-Simulation instance of the FMU of `api`, logging into `log`.
pub fn instantiate(log: &Log) -> Fmi2Component {
    instantiate_with_guid(md::GUID, log)
}

/// [`instantiate`] with the GUID `guid`.
pub fn instantiate_with_guid(guid: &str, log: &Log) -> Fmi2Component {
    let c = try_instantiate(guid, log);
    assert!(!c.is_null());
    c
}

/// fmi2Instantiate with the GUID `guid`: NULL if it refuses.
pub fn try_instantiate(guid: &str, log: &Log) -> Fmi2Component {
    let cb = callbacks(log);
    let guid = CString::new(guid).unwrap();
    unsafe {
        fmi2Instantiate(
            c"test".as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            std::ptr::null(),
            &cb,
            FMI2_FALSE,
            FMI2_FALSE,
        )
    }
}

/// One sample of a controller in plain Rust (the other side of a loop whose plant is the FMU
/// under test) at `t` with the link angles `y`: its u.
pub fn control(
    controller: &mut flexible_joint_controller::SampledController,
    t: f64,
    y: [f64; 2],
) -> [f64; 2] {
    let m = flexible_joint_controller::Measurement {
        y,
        command: [0.0; 2],
    };
    controller.advance(t, 0.001, &m).expect("the loop runs");
    controller.state.output
}

/// Sets `parameters` (Real value references and values), then sets up the experiment at t = 0
/// and leaves initialization mode.
pub fn initialize(c: Fmi2Component, parameters: &[(u32, f64)]) {
    unsafe {
        for &(vr, value) in parameters {
            assert_eq!(
                fmi2SetReal(c, [vr].as_ptr(), 1, [value].as_ptr()),
                Fmi2Status::Ok
            );
        }
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), Fmi2Status::Ok);
        assert_eq!(fmi2EnterInitializationMode(c), Fmi2Status::Ok);
        assert_eq!(fmi2ExitInitializationMode(c), Fmi2Status::Ok);
    }
}
