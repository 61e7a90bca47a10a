//! The error and fatal states through the exported functions, with models that fail or panic.

use super::exports::*;
use super::*;
use crate::handles::{component, new_component};
use crate::instance::{FmuModel, Instance};
use crate::logger::Logger;
use crate::standard::Fmi2;
use crate::state::State;
use std::ffi::{c_char, c_int, CStr};
use std::sync::Mutex;

static LOG: Mutex<Vec<(i32, String)>> = Mutex::new(Vec::new());

/// Non-variadic stand-in for the variadic logger (see tests/c_api.rs for why this is sound
/// on the platforms the tests run on).
unsafe extern "C" fn logger(
    _env: *mut std::ffi::c_void,
    _name: *const c_char,
    status: c_int,
    _category: *const c_char,
    _format: *const c_char,
    text: *const c_char,
) {
    let text = CStr::from_ptr(text).to_string_lossy().into_owned();
    LOG.lock().unwrap().push((status, text));
}

use crate::test_models::{Failing, Panicky};

fn test_logger() -> Logger {
    type Fixed = unsafe extern "C" fn(
        *mut std::ffi::c_void,
        *const c_char,
        c_int,
        *const c_char,
        *const c_char,
        *const c_char,
    );
    // SAFETY: see `logger`.
    let callback = unsafe { std::mem::transmute::<Fixed, Fmi2CallbackLogger>(logger) };
    Logger::new(
        callback,
        std::ptr::null_mut(),
        "test",
        false,
        &crate::logger::GENERIC_CATEGORIES,
    )
}

/// A component of `M`, initialized (in stepComplete at t = 0).
fn initialized<M: FmuModel>() -> Fmi2Component {
    let c = new_component(Instance::<M, Fmi2>::new(
        test_logger(),
        crate::state::Interface::CoSimulation,
    ));
    unsafe {
        assert_eq!(enter_initialization_mode::<M>(c), Fmi2Status::Ok);
        assert_eq!(exit_initialization_mode::<M>(c), Fmi2Status::Ok);
    }
    c
}

#[test]
fn the_error_state_allows_what_the_standard_allows_and_nothing_else() {
    type M = Failing;
    let c = initialized::<M>();
    unsafe {
        let mut state: Fmi2FmuState = std::ptr::null_mut();
        assert_eq!(get_fmu_state::<M>(c, &mut state), Fmi2Status::Ok);
        assert_eq!(do_step::<M>(c, 0.0, 0.001), Fmi2Status::Error);
        assert_eq!(
            component::<M, Fmi2>(c).unwrap().instance.state(),
            State::Error
        );
        // Forbidden in the error state.
        assert_eq!(do_step::<M>(c, 0.0, 0.001), Fmi2Status::Error);
        assert_eq!(terminate::<M>(c), Fmi2Status::Error);
        assert_eq!(
            set_real::<M>(c, [1u32].as_ptr(), 1, [1.0].as_ptr()),
            Fmi2Status::Error
        );
        let mut t = 0.0;
        assert_eq!(
            get_real_status::<M>(c, FMI2_LAST_SUCCESSFUL_TIME, &mut t),
            Fmi2Status::Error
        );
        // Allowed: debug reads, logging, FMU state, reset, free.
        let mut y = [1.0];
        assert_eq!(
            get_real::<M>(c, [1u32].as_ptr(), 1, y.as_mut_ptr()),
            Fmi2Status::Ok
        );
        assert_eq!(
            set_debug_logging::<M>(c, 1, 0, std::ptr::null()),
            Fmi2Status::Ok
        );
        let mut other: Fmi2FmuState = std::ptr::null_mut();
        assert_eq!(get_fmu_state::<M>(c, &mut other), Fmi2Status::Ok);
        // Restoring the state taken before the failure leaves the error state.
        assert_eq!(set_fmu_state::<M>(c, state), Fmi2Status::Ok);
        assert_eq!(
            component::<M, Fmi2>(c).unwrap().instance.state(),
            State::StepComplete
        );
        assert_eq!(do_step::<M>(c, 0.0, 0.001), Fmi2Status::Error);
        assert_eq!(reset::<M>(c), Fmi2Status::Ok);
        assert_eq!(
            component::<M, Fmi2>(c).unwrap().instance.state(),
            State::Instantiated
        );
        assert_eq!(free_fmu_state::<M>(c, &mut state), Fmi2Status::Ok);
        assert_eq!(free_fmu_state::<M>(c, &mut other), Fmi2Status::Ok);
        assert_eq!(do_step::<M>(c, 0.0, 0.001), Fmi2Status::Error);
        free_instance::<M>(c);
    }
    let log = LOG.lock().unwrap();
    assert!(log
        .iter()
        .any(|(_, text)| text.contains("deliberate failure")));
}

#[test]
fn a_panic_is_caught_logged_and_answered_with_fatal() {
    type M = Panicky;
    let c = initialized::<M>();
    unsafe {
        assert_eq!(do_step::<M>(c, 0.0, 0.001), Fmi2Status::Fatal);
        assert_eq!(
            component::<M, Fmi2>(c).unwrap().instance.state(),
            State::Fatal
        );
        // Poisoned: nothing but fmi2FreeInstance is accepted.
        assert_eq!(reset::<M>(c), Fmi2Status::Error);
        let mut y = [0.0];
        assert_eq!(
            get_real::<M>(c, [1u32].as_ptr(), 1, y.as_mut_ptr()),
            Fmi2Status::Error
        );
        free_instance::<M>(c);
    }
    let log = LOG.lock().unwrap();
    assert!(log
        .iter()
        .any(|(status, text)| *status == Fmi2Status::Fatal as i32
            && text.contains("fmi2DoStep")
            && text.contains("deliberate panic")));
}
