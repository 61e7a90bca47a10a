//! The exported FMI 3.0 API of the plant FMU driven directly (through its rlib): the 3.0 state
//! machine in every reachable state (and what an Error does to it), instantiation, logging,
//! value references, `nValues`, the independent variable, the one-byte Boolean, the outputs of
//! fmi3DoStep, FMU state, and the functions this FMU does not support.

include!("apis/plant.rs");

use api3::md::vr;
use api3::*;
use flexible_joint_fmu::fmi3::*;
use flexible_joint_fmu::state::{Call, Interface, State};
use flexible_joint_fmu::{Fmi3, Status};
use std::ffi::{c_void, CStr};
use std::sync::Mutex;

mod common3;
#[path = "shared/sequence.rs"]
mod sequence;
use common3::{do_step, initialize, instantiate, last_message, try_instantiate, CoSimulation, Log};

fn new_log() -> Log {
    Mutex::new(Vec::new())
}

/// Brings a fresh instance into `state`.
unsafe fn reach(c: Fmi3Instance, state: State) {
    match state {
        State::Instantiated => {}
        State::InitializationMode => {
            assert_eq!(
                fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
                Fmi3Status::Ok
            );
        }
        State::StepComplete => initialize(c, &[]),
        State::Terminated => {
            initialize(c, &[]);
            assert_eq!(do_step(c, 0.0, 0.001).0, Fmi3Status::Ok);
            assert_eq!(fmi3Terminate(c), Fmi3Status::Ok);
        }
        s => panic!("{s:?} is not an FMI 3.0 state of this FMU"),
    }
}

/// Calls the function behind `call` with harmless arguments and returns its status.
unsafe fn invoke(c: Fmi3Instance, call: Call, time: f64) -> Fmi3Status {
    let mut value = [0.0];
    let mut state: Fmi3FmuState = std::ptr::null_mut();
    let (mut integer, mut on, mut size, mut bytes) = (0, false, 0, [0u8; 1]);
    match call {
        Call::SetDebugLogging => fmi3SetDebugLogging(c, true, 0, std::ptr::null()),
        Call::EnterInitializationMode => {
            fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0)
        }
        Call::ExitInitializationMode => fmi3ExitInitializationMode(c),
        Call::Terminate => fmi3Terminate(c),
        Call::Reset => fmi3Reset(c),
        Call::GetReal => fmi3GetFloat64(c, [vr::THETA1].as_ptr(), 1, value.as_mut_ptr(), 1),
        Call::GetInteger => fmi3GetInt32(c, [vr::NOISE_SEED].as_ptr(), 1, &mut integer, 1),
        Call::GetBoolean => fmi3GetBoolean(c, [vr::DEADZONE_ENABLED].as_ptr(), 1, &mut on, 1),
        Call::Get => fmi3GetInt8(c, std::ptr::null(), 0, std::ptr::null_mut(), 0),
        Call::SetReal => fmi3SetFloat64(c, [vr::U2].as_ptr(), 1, [0.0].as_ptr(), 1),
        Call::SetInteger => fmi3SetInt32(c, [vr::NOISE_SEED].as_ptr(), 1, [1].as_ptr(), 1),
        Call::SetBoolean => {
            fmi3SetBoolean(c, [vr::DEADZONE_ENABLED].as_ptr(), 1, [true].as_ptr(), 1)
        }
        Call::Set => fmi3SetInt8(c, std::ptr::null(), 0, std::ptr::null(), 0),
        Call::GetFmuState => fmi3GetFMUState(c, &mut state),
        Call::SetFmuState => fmi3SetFMUState(c, state),
        Call::FreeFmuState => fmi3FreeFMUState(c, &mut state),
        Call::SerializedFmuStateSize => fmi3SerializedFMUStateSize(c, state, &mut size),
        Call::SerializeFmuState => fmi3SerializeFMUState(c, state, bytes.as_mut_ptr(), 1),
        Call::DeserializeFmuState => fmi3DeserializeFMUState(c, bytes.as_ptr(), 1, &mut state),
        Call::DoStep => do_step(c, time, 0.001).0,
        _ => unreachable!(),
    }
}

const REACHABLE: [State; 4] = [
    State::Instantiated,
    State::InitializationMode,
    State::StepComplete,
    State::Terminated,
];

#[test]
fn every_call_in_every_reachable_state_follows_the_fmi3_table() {
    for state in REACHABLE {
        for call in sequence::CALLS_OF_BOTH {
            let log = new_log();
            let c = instantiate(&log);
            unsafe { reach(c, state) };
            let time = if matches!(state, State::StepComplete | State::Terminated) {
                0.001
            } else {
                0.0
            };
            log.lock().unwrap().clear();
            let status = unsafe { invoke(c, call, time) };
            let messages = log.lock().unwrap().clone();
            let status = Status::from_c(status as i32).unwrap();
            if sequence::judge::<Fmi3>(call, state, Interface::CoSimulation, status, &messages) {
                // FMI 3.0, 2.3: any fmi3Error moves the instance to Terminated: a DoStep is
                // now refused for sequence, a Reset is still accepted.
                log.lock().unwrap().clear();
                assert_eq!(do_step(c, 0.0, 0.001).0, Fmi3Status::Error);
                assert!(log
                    .lock()
                    .unwrap()
                    .iter()
                    .any(|m| m.2.contains("not allowed in state Terminated")));
                assert_eq!(unsafe { fmi3Reset(c) }, Fmi3Status::Ok);
            }
            unsafe { fmi3FreeInstance(c) };
        }
    }
}

#[test]
fn a_refused_argument_changes_no_value_and_terminates_the_instance() {
    let log = new_log();
    let c = instantiate(&log);
    unsafe {
        initialize(c, &[]);
        let mut u = [f64::NAN];
        // A NaN input: refused, the value unchanged, the instance Terminated (3.0 rule).
        assert_eq!(
            fmi3SetFloat64(c, [vr::U1].as_ptr(), 1, [f64::NAN].as_ptr(), 1),
            Fmi3Status::Error
        );
        assert_eq!(
            fmi3GetFloat64(c, [vr::U1].as_ptr(), 1, u.as_mut_ptr(), 1),
            Fmi3Status::Ok
        );
        assert_eq!(u[0], 0.0);
        assert_eq!(do_step(c, 0.0, 0.001).0, Fmi3Status::Error);
        let messages = log.lock().unwrap().clone();
        assert!(
            messages.iter().any(|m| m.2.contains("fmi3SetFloat64")
                && m.2.contains("'u1'")
                && m.2.contains("NaN")),
            "{messages:?}"
        );
        fmi3FreeInstance(c);
    }
}

#[test]
fn version_and_instantiation_checks() {
    unsafe {
        assert_eq!(CStr::from_ptr(fmi3GetVersion()).to_str(), Ok("3.0"));
    }
    let log = new_log();
    assert!(try_instantiate("{not-the-token}", true, &log).is_null());
    assert!(log.lock().unwrap()[0]
        .2
        .contains("wrong instantiationToken"));
    // The 2.0 GUID is not the 3.0 token.
    assert!(try_instantiate(md::GUID, true, &log).is_null());
    let env = &log as *const Log as *mut c_void;
    let token = std::ffi::CString::new(md::INSTANTIATION_TOKEN).unwrap();
    unsafe {
        // Event Mode and intermediate variables are refused, with the reason.
        log.lock().unwrap().clear();
        let plain = || CoSimulation {
            name: c"x".as_ptr(),
            logging_on: false,
            ..CoSimulation::of(&token, &log)
        };
        let event_mode = CoSimulation {
            event_mode_used: true,
            ..plain()
        };
        assert!(event_mode.instantiate().is_null());
        assert!(log.lock().unwrap()[0].2.contains("no Event Mode"));
        let intermediate = CoSimulation {
            early_return_allowed: true,
            required_intermediate_variables: vec![0],
            ..plain()
        };
        assert!(intermediate.instantiate().is_null());
        // An empty name, a NULL token.
        for (name, token) in [
            (c"  ".as_ptr(), token.as_ptr()),
            (c"x".as_ptr(), std::ptr::null()),
        ] {
            let c = CoSimulation {
                name,
                token,
                ..plain()
            };
            assert!(c.instantiate().is_null());
        }
        // Model Exchange: an instance; a wrong token is refused as for Co-Simulation.
        let me = |token: *const std::ffi::c_char| {
            fmi3InstantiateModelExchange(
                c"x".as_ptr(),
                token,
                std::ptr::null(),
                false,
                true,
                env,
                Some(common3::log_message),
            )
        };
        let instance = me(token.as_ptr());
        assert!(!instance.is_null());
        fmi3FreeInstance(instance);
        log.lock().unwrap().clear();
        assert!(me(c"{not-the-token}".as_ptr()).is_null());
        assert!(log.lock().unwrap()[0]
            .2
            .contains("fmi3InstantiateModelExchange: wrong instantiationToken"));
        // Scheduled Execution: NULL, with the reason.
        log.lock().unwrap().clear();
        let se = fmi3InstantiateScheduledExecution(
            c"x".as_ptr(),
            token.as_ptr(),
            std::ptr::null(),
            false,
            true,
            env,
            Some(common3::log_message),
            None,
            None,
            None,
        );
        assert!(se.is_null());
        assert!(log.lock().unwrap()[0]
            .2
            .contains("Co-Simulation and Model Exchange only"));
        // A NULL logMessage is allowed: an instance that logs nothing.
        let quiet = CoSimulation {
            logging_on: true,
            environment: std::ptr::null_mut(),
            log_message: None,
            ..plain()
        }
        .instantiate();
        assert!(!quiet.is_null());
        assert_eq!(fmi3Terminate(quiet), Fmi3Status::Error); // no message, no crash
        fmi3FreeInstance(quiet);
        fmi3FreeInstance(std::ptr::null_mut());
    }
}

#[test]
fn with_logging_off_nothing_is_logged_and_set_debug_logging_switches_it_on() {
    let log = new_log();
    let c = try_instantiate(md::INSTANTIATION_TOKEN, false, &log);
    assert!(!c.is_null());
    unsafe {
        assert_eq!(fmi3Terminate(c), Fmi3Status::Error);
        assert!(
            log.lock().unwrap().is_empty(),
            "2.3: no logMessage call with loggingOn false"
        );
        assert_eq!(fmi3Reset(c), Fmi3Status::Ok);
        assert_eq!(
            fmi3SetDebugLogging(c, true, 1, [c"logStatusError".as_ptr()].as_ptr()),
            Fmi3Status::Ok
        );
        assert_eq!(fmi3Terminate(c), Fmi3Status::Error);
        let messages = log.lock().unwrap().clone();
        assert_eq!(messages.len(), 1, "{messages:?}");
        assert_eq!(messages[0].1, "logStatusError");
        fmi3FreeInstance(c);
    }
}

#[test]
fn start_values_read_in_instantiated_and_the_independent_variable() {
    let log = new_log();
    let c = instantiate(&log);
    unsafe {
        let mut v = [f64::NAN; 2];
        // 3.0 reads start values before initialization.
        assert_eq!(
            fmi3GetFloat64(
                c,
                [vr::DISTURBANCE_ATAN_GAIN, md::TIME].as_ptr(),
                2,
                v.as_mut_ptr(),
                2
            ),
            Fmi3Status::Ok
        );
        assert_eq!(v, [1.0, 0.0]);
        initialize(c, &[]);
        assert_eq!(do_step(c, 0.0, 0.25).0, Fmi3Status::Ok);
        assert_eq!(
            fmi3GetFloat64(c, [md::TIME].as_ptr(), 1, v.as_mut_ptr(), 1),
            Fmi3Status::Ok
        );
        assert_eq!(v[0], 0.25);
        // time cannot be set, nor read as another type.
        assert_eq!(
            fmi3SetFloat64(c, [md::TIME].as_ptr(), 1, [1.0].as_ptr(), 1),
            Fmi3Status::Error
        );
        assert!(last_message(&log).contains("independent variable 'time'"));
        fmi3FreeInstance(c);
    }
}

#[test]
fn n_values_must_count_every_value() {
    let log = new_log();
    let c = instantiate(&log);
    unsafe {
        let mut v = [0.0; 3];
        assert_eq!(
            fmi3GetFloat64(c, [vr::THETA1, vr::THETA2].as_ptr(), 2, v.as_mut_ptr(), 3),
            Fmi3Status::Error
        );
        assert!(last_message(&log).contains("expected nValues = 2"));
        fmi3FreeInstance(c);
    }
}

/// fmi3SetBoolean of raw bytes (what a C caller may pass as `bool`) to `vrs`.
unsafe fn set_boolean_bytes(c: Fmi3Instance, vrs: &[u32], bytes: &[u8]) -> Fmi3Status {
    fmi3SetBoolean(
        c,
        vrs.as_ptr(),
        vrs.len(),
        bytes.as_ptr() as *const bool,
        bytes.len(),
    )
}

/// fmi3GetBoolean of the two switches of the actuator.
unsafe fn get_switches(c: Fmi3Instance) -> [bool; 2] {
    let vrs = [vr::DEADZONE_ENABLED, vr::BACKLASH_ENABLED];
    let mut out = [false; 2];
    assert_eq!(
        fmi3GetBoolean(c, vrs.as_ptr(), 2, out.as_mut_ptr(), 2),
        Fmi3Status::Ok
    );
    out
}

#[test]
fn a_boolean_is_one_byte_and_any_byte_but_zero_is_true() {
    let log = new_log();
    let c = instantiate(&log);
    let switches = [vr::DEADZONE_ENABLED, vr::BACKLASH_ENABLED];
    unsafe {
        assert_eq!(
            set_boolean_bytes(c, &[vr::DEADZONE_ENABLED], &[2]),
            Fmi3Status::Ok
        );
        assert_eq!(get_switches(c), [true, true]);
        assert_eq!(set_boolean_bytes(c, &switches, &[0, 0]), Fmi3Status::Ok);
        assert_eq!(get_switches(c), [false, false]);
        fmi3FreeInstance(c);
    }
}

#[test]
fn do_step_reports_no_event_no_early_return_and_the_time_reached() {
    let log = new_log();
    let c = instantiate(&log);
    unsafe {
        initialize(c, &[]);
        assert_eq!(
            do_step(c, 0.0, 0.002),
            (Fmi3Status::Ok, (false, false, false, 0.002))
        );
        // A NULL output argument is refused (and terminates the instance).
        let (mut e, mut t, mut r) = (false, false, false);
        assert_eq!(
            fmi3DoStep(
                c,
                0.002,
                0.001,
                true,
                &mut e,
                &mut t,
                &mut r,
                std::ptr::null_mut()
            ),
            Fmi3Status::Error
        );
        assert!(last_message(&log).contains("lastSuccessfulTime is NULL"));
        fmi3FreeInstance(c);
    }
}

#[test]
fn a_state_restores_bit_identically_through_bytes_and_refuses_the_other_version() {
    let log = new_log();
    let c = instantiate(&log);
    unsafe {
        initialize(c, &[]);
        fmi3SetFloat64(c, [vr::U1, vr::U2].as_ptr(), 2, [0.5, -0.3].as_ptr(), 2);
        for k in 0..100 {
            do_step(c, k as f64 * 0.001, 0.001);
        }
        let mut state: Fmi3FmuState = std::ptr::null_mut();
        assert_eq!(fmi3GetFMUState(c, &mut state), Fmi3Status::Ok);
        let mut size = 0;
        assert_eq!(
            fmi3SerializedFMUStateSize(c, state, &mut size),
            Fmi3Status::Ok
        );
        let mut bytes = vec![0u8; size];
        assert_eq!(
            fmi3SerializeFMUState(c, state, bytes.as_mut_ptr(), size),
            Fmi3Status::Ok
        );
        let run = |c: Fmi3Instance| {
            let mut theta = Vec::new();
            for k in 100..200 {
                do_step(c, k as f64 * 0.001, 0.001);
                let mut v = [0.0; 2];
                fmi3GetFloat64(c, [vr::THETA1, vr::THETA2].as_ptr(), 2, v.as_mut_ptr(), 2);
                theta.extend(v);
            }
            theta
        };
        let first = run(c);
        let other = instantiate(&log);
        let mut restored: Fmi3FmuState = std::ptr::null_mut();
        assert_eq!(
            fmi3DeserializeFMUState(other, bytes.as_ptr(), size, &mut restored),
            Fmi3Status::Ok
        );
        assert_eq!(fmi3SetFMUState(other, restored), Fmi3Status::Ok);
        assert_eq!(run(other), first);
        // Bytes of the FMI 2.0 FMU name its GUID: refused here, the instance unchanged.
        let mut wrong = bytes.clone();
        let token = md::INSTANTIATION_TOKEN.as_bytes();
        let at = wrong
            .windows(token.len())
            .position(|w| w == token)
            .expect("the token is in the header");
        wrong[at..at + token.len()].copy_from_slice(md::GUID.as_bytes());
        let mut refused: Fmi3FmuState = std::ptr::null_mut();
        assert_eq!(
            fmi3DeserializeFMUState(other, wrong.as_ptr(), size, &mut refused),
            Fmi3Status::Error
        );
        assert!(refused.is_null());
        assert!(last_message(&log).contains("GUID or instantiation token"));
        assert_eq!(fmi3Reset(other), Fmi3Status::Ok);
        assert_eq!(fmi3FreeFMUState(other, &mut restored), Fmi3Status::Ok);
        assert_eq!(fmi3FreeFMUState(c, &mut state), Fmi3Status::Ok);
        fmi3FreeInstance(other);
        fmi3FreeInstance(c);
    }
}

#[test]
fn the_functions_of_other_interfaces_answer_error_with_the_reason() {
    type Unsupported = fn(Fmi3Instance) -> Fmi3Status;
    // On a Co-Simulation instance: what it does not have (not supported) and what is Model
    // Exchange's (not available).
    let cases: [(&str, &str, Unsupported); 9] = [
        ("fmi3EnterEventMode", "not supported: hasEventMode is false", |c| unsafe {
            fmi3EnterEventMode(c)
        }),
        ("fmi3UpdateDiscreteStates", "no Event Mode", |c| unsafe {
            let (mut a, mut b, mut c2, mut d, mut e, mut t) = (false, false, false, false, false, 0.0);
            fmi3UpdateDiscreteStates(c, &mut a, &mut b, &mut c2, &mut d, &mut e, &mut t)
        }),
        ("fmi3EnterStepMode", "not supported: hasEventMode is false", |c| unsafe {
            fmi3EnterStepMode(c)
        }),
        (
            "fmi3EnterConfigurationMode",
            "not supported: this FMU has no structural parameters",
            |c| unsafe { fmi3EnterConfigurationMode(c) },
        ),
        (
            "fmi3EnterContinuousTimeMode",
            "not available: a function of Model Exchange, and this instance was instantiated for Co-Simulation",
            |c| unsafe { fmi3EnterContinuousTimeMode(c) },
        ),
        ("fmi3SetTime", "not available: a function of Model Exchange", |c| unsafe {
            fmi3SetTime(c, 0.0)
        }),
        (
            "fmi3EvaluateDiscreteStates",
            "not supported: providesEvaluateDiscreteStates",
            |c| unsafe { fmi3EvaluateDiscreteStates(c) },
        ),
        (
            "fmi3ActivateModelPartition",
            "not supported: this FMU does not implement Scheduled Execution",
            |c| unsafe { fmi3ActivateModelPartition(c, 0, 0.0) },
        ),
        (
            "fmi3GetNumberOfContinuousStates",
            "not available: a function of Model Exchange",
            |c| {
                let mut n = 0;
                unsafe { fmi3GetNumberOfContinuousStates(c, &mut n) }
            },
        ),
    ];
    for (name, reason, call) in cases {
        let log = new_log();
        let c = instantiate(&log);
        unsafe {
            initialize(c, &[]);
            assert_eq!(call(c), Fmi3Status::Error, "{name}");
            let messages = log.lock().unwrap().clone();
            let last = &messages.last().unwrap().2;
            assert!(
                last.starts_with(&format!("{name}: ")) && last.contains(reason),
                "{name}: {last}"
            );
            fmi3FreeInstance(c);
        }
    }
    // A type this FMU has no variables of: refused with the variable's real type.
    let log = new_log();
    let c = instantiate(&log);
    unsafe {
        let mut v = [0i8];
        assert_eq!(
            fmi3GetInt8(c, [vr::THETA1].as_ptr(), 1, v.as_mut_ptr(), 1),
            Fmi3Status::Error
        );
        assert!(last_message(&log).contains("of type Float64, not Int8"));
        fmi3FreeInstance(c);
    }
}
