//! The FMI 3.0 exports with models that fail or panic: a panic is caught, logged and answered
//! with fmi3Fatal (the instance poisoned); a step that fails with fmi3Error terminates it.

use super::exports::*;
use super::*;
use crate::handles::{component, new_component};
use crate::instance::{FmuModel, Instance};
use crate::logger::Logger;
use crate::standard::Fmi3;
use crate::state::State;
use crate::test_models::{Failing, Panicky};
use std::ffi::{c_char, c_void, CStr};
use std::sync::Mutex;

static LOG: Mutex<Vec<(i32, String)>> = Mutex::new(Vec::new());

unsafe extern "C" fn log_message(
    _env: *mut c_void,
    status: Fmi3Status,
    _category: *const c_char,
    message: *const c_char,
) {
    let text = CStr::from_ptr(message).to_string_lossy().into_owned();
    LOG.lock().unwrap().push((status as i32, text));
}

/// An instance of `M` in Step Mode at t = 0.
fn initialized<M: FmuModel>() -> Fmi3Instance {
    let logger = Logger::fmi3(
        Some(log_message),
        std::ptr::null_mut(),
        "test",
        true,
        &crate::logger::GENERIC_CATEGORIES,
    );
    let c = new_component(Instance::<M, Fmi3>::new(
        logger,
        crate::state::Interface::CoSimulation,
    ));
    unsafe {
        assert_eq!(
            enter_initialization_mode::<M>(c, false, 0.0, 0.0, false, 0.0),
            Fmi3Status::Ok
        );
        assert_eq!(exit_initialization_mode::<M>(c), Fmi3Status::Ok);
    }
    c
}

fn step<M: FmuModel>(c: Fmi3Instance) -> Fmi3Status {
    let (mut e, mut t, mut r, mut l) = (false, false, false, 0.0);
    let outputs = StepOutputs {
        event_handling_needed: &mut e,
        terminate_simulation: &mut t,
        early_return: &mut r,
        last_successful_time: &mut l,
    };
    unsafe { do_step::<M>(c, 0.0, 0.001, outputs) }
}

#[test]
fn a_panic_is_caught_logged_and_answered_with_fatal() {
    type M = Panicky;
    let c = initialized::<M>();
    assert_eq!(step::<M>(c), Fmi3Status::Fatal);
    unsafe {
        assert_eq!(
            component::<M, Fmi3>(c).unwrap().instance.state(),
            State::Fatal
        );
        // Poisoned: nothing but fmi3FreeInstance is accepted.
        assert_eq!(reset::<M>(c), Fmi3Status::Error);
        free_instance::<M>(c);
    }
    let log = LOG.lock().unwrap();
    assert!(log
        .iter()
        .any(|(status, text)| *status == Fmi3Status::Fatal as i32
            && text.contains("fmi3DoStep")
            && text.contains("deliberate panic")));
}

#[test]
fn a_step_that_fails_with_error_terminates_the_instance() {
    type M = Failing;
    let c = initialized::<M>();
    unsafe {
        let mut state: Fmi3FmuState = std::ptr::null_mut();
        assert_eq!(get_fmu_state::<M>(c, &mut state), Fmi3Status::Ok);
        assert_eq!(step::<M>(c), Fmi3Status::Error);
        assert_eq!(
            component::<M, Fmi3>(c).unwrap().instance.state(),
            State::Terminated
        );
        assert_eq!(step::<M>(c), Fmi3Status::Error);
        // From Terminated: an earlier FMU state or a reset brings it back.
        assert_eq!(set_fmu_state::<M>(c, state), Fmi3Status::Ok);
        assert_eq!(
            component::<M, Fmi3>(c).unwrap().instance.state(),
            State::StepComplete
        );
        assert_eq!(reset::<M>(c), Fmi3Status::Ok);
        assert_eq!(free_fmu_state::<M>(c, &mut state), Fmi3Status::Ok);
        free_instance::<M>(c);
    }
    assert!(LOG
        .lock()
        .unwrap()
        .iter()
        .any(|(_, text)| text.contains("deliberate failure")));
}
