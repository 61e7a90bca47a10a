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

/// The arguments of fmi3InstantiateCoSimulation that the tests vary; [`CoSimulation::of`] gives
/// the ones of a plain instantiation.
pub struct CoSimulation {
    pub name: *const c_char,
    pub token: *const c_char,
    pub logging_on: bool,
    pub event_mode_used: bool,
    pub early_return_allowed: bool,
    pub required_intermediate_variables: Vec<u32>,
    pub environment: *mut c_void,
    pub log_message: Option<Fmi3LogMessageCallback>,
}

impl CoSimulation {
    /// Name "test", `token`, logging on, into `log`.
    pub fn of(token: &CStr, log: &Log) -> Self {
        CoSimulation {
            name: c"test".as_ptr(),
            token: token.as_ptr(),
            logging_on: true,
            event_mode_used: false,
            early_return_allowed: false,
            required_intermediate_variables: Vec::new(),
            environment: log as *const Log as *mut c_void,
            log_message: Some(log_message),
        }
    }

    /// fmi3InstantiateCoSimulation with these arguments: NULL if it refuses.
    pub fn instantiate(&self) -> Fmi3Instance {
        let required = &self.required_intermediate_variables;
        unsafe {
            fmi3InstantiateCoSimulation(
                self.name,
                self.token,
                std::ptr::null(),
                false,
                self.logging_on,
                self.event_mode_used,
                self.early_return_allowed,
                if required.is_empty() {
                    std::ptr::null()
                } else {
                    required.as_ptr()
                },
                required.len(),
                self.environment,
                self.log_message,
                None,
            )
        }
    }
}

/// fmi3InstantiateCoSimulation with `token`, logging on or off into `log`: NULL if it refuses.
pub fn try_instantiate(token: &str, logging_on: bool, log: &Log) -> Fmi3Instance {
    let token = CString::new(token).unwrap();
    CoSimulation {
        logging_on,
        ..CoSimulation::of(&token, log)
    }
    .instantiate()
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

/// The text of the last message in `log` (empty when there is none).
pub fn last_message(log: &Log) -> String {
    log.lock()
        .unwrap()
        .last()
        .map_or(String::new(), |m| m.2.clone())
}
