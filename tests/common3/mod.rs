//! What the FMI 3.0 C-API tests share: a `logMessage` callback that collects messages, and
//! instantiation and initialization through the exported functions. Each test binary names the
//! FMU crate it drives in a module `api3`:
//! `mod api3 { pub use plant_fmi3::fmi3_api::*; pub use flexible_joint_fmu::md::flexible_joint_plant as md; }`.
#![allow(dead_code)] // each test crate uses a part

use crate::api3::*;
use flexible_joint_fmu::fmi3::*;
use std::ffi::{c_char, c_void, CStr, CString};
use std::sync::Mutex;

/// Collected log messages: (status, category, text).
pub type Log = Mutex<Vec<(i32, String, String)>>;

/// The `logMessage` callback: the instance environment is the [`Log`].
pub unsafe extern "C" fn log_message(
    env: *mut c_void,
    status: Fmi3Status,
    category: *const c_char,
    message: *const c_char,
) {
    let log = &*(env as *const Log);
    let category = if category.is_null() {
        String::new()
    } else {
        CStr::from_ptr(category).to_string_lossy().into_owned()
    };
    log.lock().unwrap().push((
        status as i32,
        category,
        CStr::from_ptr(message).to_string_lossy().into_owned(),
    ));
}

/// fmi3InstantiateCoSimulation with `token`, logging on or off into `log`: NULL if it refuses.
pub fn try_instantiate(token: &str, logging_on: bool, log: &Log) -> Fmi3Instance {
    let token = CString::new(token).unwrap();
    unsafe {
        fmi3InstantiateCoSimulation(
            c"test".as_ptr(),
            token.as_ptr(),
            std::ptr::null(),
            false,
            logging_on,
            false,
            false,
            std::ptr::null(),
            0,
            log as *const Log as *mut c_void,
            Some(log_message),
            None,
        )
    }
}

/// A new instance of the FMU of `api3` with logging on.
pub fn instantiate(log: &Log) -> Fmi3Instance {
    let c = try_instantiate(md::INSTANTIATION_TOKEN, true, log);
    assert!(!c.is_null(), "{:?}", log.lock().unwrap());
    c
}

/// Sets `parameters` (Float64 value references and values), then initialization mode at t = 0
/// (no stop time) and Step Mode.
pub fn initialize(c: Fmi3Instance, parameters: &[(u32, f64)]) {
    unsafe {
        for &(vr, value) in parameters {
            assert_eq!(
                fmi3SetFloat64(c, [vr].as_ptr(), 1, [value].as_ptr(), 1),
                Fmi3Status::Ok
            );
        }
        assert_eq!(
            fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
            Fmi3Status::Ok
        );
        assert_eq!(fmi3ExitInitializationMode(c), Fmi3Status::Ok);
    }
}

/// fmi3DoStep with all its output arguments; returns the status and the outputs
/// (eventHandlingNeeded, terminateSimulation, earlyReturn, lastSuccessfulTime).
pub fn do_step(c: Fmi3Instance, t: f64, h: f64) -> (Fmi3Status, (bool, bool, bool, f64)) {
    let (mut event, mut terminate, mut early, mut last) = (true, true, true, f64::NAN);
    let status = unsafe {
        fmi3DoStep(
            c,
            t,
            h,
            true,
            &mut event,
            &mut terminate,
            &mut early,
            &mut last,
        )
    };
    (status, (event, terminate, early, last))
}
