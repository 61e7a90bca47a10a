//! The exported C API of the plant FMU driven directly (through its rlib): the generic
//! layer's state machine against the standard's table in every reachable state, FMU states,
//! and instances on threads.

include!("apis/plant.rs");

use api::md::vr;
use api::*;
use flexible_joint_fmu::fmi2::*;
use flexible_joint_fmu::state::{Call, Interface, State};
use flexible_joint_fmu::{Fmi2, Status};
use std::ffi::{c_char, CStr};
use std::sync::Mutex;

mod common;
#[path = "shared/sequence.rs"]
mod sequence;
use common::{instantiate, Log};

/// Drives a fresh instance into `state`.
unsafe fn reach(c: Fmi2Component, state: State) {
    use flexible_joint_fmu::Status::*;
    if state == State::Instantiated {
        return;
    }
    assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), Ok);
    assert_eq!(fmi2EnterInitializationMode(c), Ok);
    if state == State::InitializationMode {
        return;
    }
    assert_eq!(fmi2ExitInitializationMode(c), Ok);
    assert_eq!(fmi2DoStep(c, 0.0, 0.001, 1), Ok);
    match state {
        State::StepComplete => {}
        State::Terminated => assert_eq!(fmi2Terminate(c), Ok),
        State::StepFailed => {
            // An enormous torque makes the state non-finite within the step.
            let u = [1e307];
            assert_eq!(fmi2SetReal(c, [vr::U1].as_ptr(), 1, u.as_ptr()), Ok);
            assert_eq!(fmi2DoStep(c, 0.001, 0.001, 1), Discard);
        }
        s => panic!("{s:?} is not reachable"),
    }
}

/// Calls the function behind `call` with harmless arguments and returns its status.
unsafe fn invoke(c: Fmi2Component, call: Call, time: f64) -> Fmi2Status {
    let vrs = [vr::THETA1];
    let mut value = [0.0];
    let mut real = 0.0;
    let mut state: Fmi2FmuState = std::ptr::null_mut();
    let (mut integer, mut size, mut bytes) = (0, 0, [0 as c_char; 1]);
    match call {
        Call::SetDebugLogging => fmi2SetDebugLogging(c, FMI2_FALSE, 0, std::ptr::null()),
        Call::SetupExperiment => fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
        Call::EnterInitializationMode => fmi2EnterInitializationMode(c),
        Call::ExitInitializationMode => fmi2ExitInitializationMode(c),
        Call::Terminate => fmi2Terminate(c),
        Call::Reset => fmi2Reset(c),
        Call::GetReal => fmi2GetReal(c, vrs.as_ptr(), 1, value.as_mut_ptr()),
        Call::GetInteger => fmi2GetInteger(c, [vr::NOISE_SEED].as_ptr(), 1, &mut integer),
        Call::GetBoolean => fmi2GetBoolean(c, [vr::DEADZONE_ENABLED].as_ptr(), 1, &mut integer),
        Call::Get => fmi2GetString(c, std::ptr::null(), 0, std::ptr::null_mut()),
        Call::SetReal => fmi2SetReal(c, [vr::U2].as_ptr(), 1, [0.0].as_ptr()),
        Call::SetInteger => fmi2SetInteger(c, [vr::NOISE_SEED].as_ptr(), 1, [1].as_ptr()),
        Call::SetBoolean => fmi2SetBoolean(c, [vr::DEADZONE_ENABLED].as_ptr(), 1, [1].as_ptr()),
        Call::Set => fmi2SetString(c, std::ptr::null(), 0, std::ptr::null()),
        Call::GetFmuState => fmi2GetFMUstate(c, &mut state),
        Call::SetFmuState => fmi2SetFMUstate(c, state),
        Call::FreeFmuState => fmi2FreeFMUstate(c, &mut state),
        Call::SerializedFmuStateSize => fmi2SerializedFMUstateSize(c, state, &mut size),
        Call::SerializeFmuState => fmi2SerializeFMUstate(c, state, bytes.as_mut_ptr(), 1),
        Call::DeserializeFmuState => fmi2DeSerializeFMUstate(c, bytes.as_ptr(), 1, &mut state),
        Call::GetDirectionalDerivative => fmi2GetDirectionalDerivative(
            c,
            std::ptr::null(),
            0,
            std::ptr::null(),
            0,
            std::ptr::null(),
            std::ptr::null_mut(),
        ),
        Call::SetRealInputDerivatives => {
            fmi2SetRealInputDerivatives(c, std::ptr::null(), 0, std::ptr::null(), std::ptr::null())
        }
        Call::GetRealOutputDerivatives => fmi2GetRealOutputDerivatives(
            c,
            std::ptr::null(),
            0,
            std::ptr::null(),
            std::ptr::null_mut(),
        ),
        Call::DoStep => fmi2DoStep(c, time, 0.001, 1),
        Call::CancelStep => fmi2CancelStep(c),
        Call::GetStatus => fmi2GetRealStatus(c, FMI2_LAST_SUCCESSFUL_TIME, &mut real),
        _ => unreachable!(),
    }
}

/// The calls of FMI 2.0 tested in every reachable state besides [`sequence::CALLS_OF_BOTH`].
const CALLS_OF_FMI2: [Call; 6] = [
    Call::SetupExperiment,
    Call::GetDirectionalDerivative,
    Call::SetRealInputDerivatives,
    Call::GetRealOutputDerivatives,
    Call::CancelStep,
    Call::GetStatus,
];

#[test]
fn every_call_in_every_reachable_state_follows_the_standards_table() {
    let reachable = [
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
        State::StepFailed,
        State::Terminated,
    ];
    for state in reachable {
        for call in sequence::CALLS_OF_BOTH.into_iter().chain(CALLS_OF_FMI2) {
            let log: Log = Mutex::new(Vec::new());
            let c = instantiate(&log);
            unsafe { reach(c, state) };
            let time = match state {
                State::StepComplete | State::Terminated | State::StepFailed => 0.001,
                _ => 0.0,
            };
            log.lock().unwrap().clear();
            let status = unsafe { invoke(c, call, time) };
            let messages = log.lock().unwrap().clone();
            sequence::judge::<Fmi2>(
                call,
                state,
                Interface::CoSimulation,
                Status::from_c(status as i32).unwrap(),
                &messages,
            );
            unsafe { fmi2FreeInstance(c) };
        }
    }
}

#[test]
fn reset_works_from_every_state_it_is_allowed_in() {
    for state in [
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
        State::StepFailed,
        State::Terminated,
    ] {
        let log: Log = Mutex::new(Vec::new());
        let c = instantiate(&log);
        unsafe {
            reach(c, state);
            assert_eq!(fmi2Reset(c), Fmi2Status::Ok, "{state:?}");
            reach(c, State::StepComplete);
            let mut y = [f64::NAN];
            assert_eq!(
                fmi2GetReal(c, [vr::U1].as_ptr(), 1, y.as_mut_ptr()),
                Fmi2Status::Ok
            );
            assert_eq!(y[0], 0.0, "reset restores the start value of u1");
            fmi2FreeInstance(c);
        }
    }
}

/// The Fig. 3 closed loop for 2 s with noise seed `seed`, the plant through its C API, the
/// default controller in plain Rust: the link angles and the torques at every step.
fn closed_run(seed: i32) -> Vec<f64> {
    use flexible_joint_controller::{ControllerParams, SampledController};
    let log: Log = Mutex::new(Vec::new());
    let p = instantiate(&log);
    let mut controller = SampledController::new(ControllerParams::default_configuration());
    let mut out = Vec::new();
    unsafe {
        assert_eq!(
            fmi2SetInteger(p, [vr::NOISE_SEED].as_ptr(), 1, [seed].as_ptr()),
            Fmi2Status::Ok
        );
        common::initialize(p, &[(vr::DISTURBANCE_ATAN_GAIN, 0.01)]);
        let mut t = 0.0;
        for _ in 0..2000 {
            let mut y = [0.0; 2];
            assert_eq!(
                fmi2GetReal(p, [vr::THETA1, vr::THETA2].as_ptr(), 2, y.as_mut_ptr()),
                Fmi2Status::Ok
            );
            let u = common::control(&mut controller, t, y);
            fmi2SetReal(p, [vr::U1, vr::U2].as_ptr(), 2, u.as_ptr());
            assert_eq!(fmi2DoStep(p, t, 0.001, 1), Fmi2Status::Ok);
            t += 0.001;
            out.extend(y);
            out.extend(u);
        }
        fmi2FreeInstance(p);
    }
    out
}

#[test]
fn four_instances_on_four_threads_equal_four_sequential_runs() {
    let sequential: Vec<Vec<f64>> = (1..=4).map(closed_run).collect();
    let threaded: Vec<Vec<f64>> = std::thread::scope(|s| {
        let handles: Vec<_> = (1..=4)
            .map(|seed| s.spawn(move || closed_run(seed)))
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(sequential, threaded);
    assert_ne!(sequential[0], sequential[1]);
}

#[test]
fn get_types_platform_and_version() {
    unsafe {
        assert_eq!(
            CStr::from_ptr(fmi2GetTypesPlatform()).to_str(),
            Ok("default")
        );
        assert_eq!(CStr::from_ptr(fmi2GetVersion()).to_str(), Ok("2.0"));
    }
}

#[test]
fn a_freed_or_foreign_component_is_refused() {
    let mut not_a_component = [0u64; 4];
    let c = not_a_component.as_mut_ptr() as Fmi2Component;
    unsafe {
        assert_eq!(fmi2Terminate(c), Fmi2Status::Error);
        assert_eq!(
            fmi2DoStep(std::ptr::null_mut(), 0.0, 0.001, 1),
            Fmi2Status::Error
        );
        fmi2FreeInstance(std::ptr::null_mut());
        fmi2FreeInstance(c);
    }
}

#[test]
fn a_component_or_state_of_another_model_is_refused() {
    // A live instance of the plant FMU's library, and buffers laid out as another model's
    // component or state would be (a different magic number in the first word).
    let log: Log = Mutex::new(Vec::new());
    let c = instantiate(&log);
    let mut foreign = [0x464A_2D46_4D55_0001u64 ^ 1, 0, 0, 0];
    let other = foreign.as_mut_ptr() as Fmi2Component;
    unsafe {
        assert_eq!(fmi2Terminate(other), Fmi2Status::Error);
        reach(c, State::StepComplete);
        log.lock().unwrap().clear();
        assert_eq!(fmi2SetFMUstate(c, other), Fmi2Status::Error);
        let messages = log.lock().unwrap().clone();
        assert!(
            messages
                .iter()
                .any(|m| m.2.contains("not an FMU state of FlexibleJointPlant")),
            "{messages:?}"
        );
        fmi2FreeInstance(c);
    }
}

#[test]
fn the_compiled_guid_is_the_one_in_the_packed_model_description() {
    assert!(api::md::MODEL_DESCRIPTION_XML.contains(api::md::GUID));
    assert!(!api::md::MODEL_DESCRIPTION_XML.contains("@GUID@"));
    let log: Log = Mutex::new(Vec::new());
    let other = flexible_joint_fmu::md::flexible_joint_controller::GUID;
    let c = common::try_instantiate(other, &log);
    assert!(
        c.is_null(),
        "the controller's GUID does not instantiate the plant"
    );
    let messages = log.lock().unwrap().clone();
    assert!(
        messages
            .iter()
            .any(|m| m.2.contains("this binary is FlexibleJointPlant")),
        "{messages:?}"
    );
}

/// Steps `n` times from `t` with a torque that varies with time, returns the link angles.
unsafe fn run_for(c: Fmi2Component, t: &mut f64, n: usize) -> Vec<f64> {
    let mut out = Vec::new();
    for _ in 0..n {
        let u = [0.5 * (3.0 * *t).sin(), 0.3];
        assert_eq!(
            fmi2SetReal(c, [vr::U1, vr::U2].as_ptr(), 2, u.as_ptr()),
            Fmi2Status::Ok
        );
        assert_eq!(fmi2DoStep(c, *t, 0.001, 1), Fmi2Status::Ok);
        *t += 0.001;
        let mut y = [0.0; 2];
        fmi2GetReal(c, [vr::THETA1, vr::DTHETA2].as_ptr(), 2, y.as_mut_ptr());
        out.extend(y);
    }
    out
}

unsafe fn serialize(c: Fmi2Component, state: Fmi2FmuState) -> Vec<u8> {
    let mut size = 0;
    assert_eq!(
        fmi2SerializedFMUstateSize(c, state, &mut size),
        Fmi2Status::Ok
    );
    let mut bytes = vec![0 as c_char; size];
    assert_eq!(
        fmi2SerializeFMUstate(c, state, bytes.as_mut_ptr(), size),
        Fmi2Status::Ok
    );
    bytes.into_iter().map(|b| b as u8).collect()
}

#[test]
fn a_restored_state_continues_bit_identically_also_through_bytes_and_another_instance() {
    let log: Log = Mutex::new(Vec::new());
    let (a, b) = (instantiate(&log), instantiate(&log));
    unsafe {
        for c in [a, b] {
            reach(c, State::InitializationMode);
            assert_eq!(fmi2ExitInitializationMode(c), Fmi2Status::Ok);
        }
        let mut t = 0.0;
        run_for(a, &mut t, 300);
        let mut state: Fmi2FmuState = std::ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(a, &mut state), Fmi2Status::Ok);
        let t_saved = t;
        let first = run_for(a, &mut t, 500);
        // Back in time, same instance.
        assert_eq!(fmi2SetFMUstate(a, state), Fmi2Status::Ok);
        t = t_saved;
        assert_eq!(run_for(a, &mut t, 500), first);
        // Through bytes into the other instance.
        let bytes = serialize(a, state);
        let mut restored: Fmi2FmuState = std::ptr::null_mut();
        assert_eq!(
            fmi2DeSerializeFMUstate(
                b,
                bytes.as_ptr() as *const c_char,
                bytes.len(),
                &mut restored
            ),
            Fmi2Status::Ok
        );
        assert_eq!(fmi2SetFMUstate(b, restored), Fmi2Status::Ok);
        t = t_saved;
        assert_eq!(run_for(b, &mut t, 500), first);
        for mut s in [state, restored] {
            assert_eq!(fmi2FreeFMUstate(a, &mut s), Fmi2Status::Ok);
            assert!(s.is_null());
        }
        fmi2FreeInstance(a);
        fmi2FreeInstance(b);
    }
}

#[test]
fn bad_serialized_states_are_refused_and_change_nothing() {
    let log: Log = Mutex::new(Vec::new());
    let c = instantiate(&log);
    unsafe {
        reach(c, State::StepComplete);
        let mut state: Fmi2FmuState = std::ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut state), Fmi2Status::Ok);
        let good = serialize(c, state);
        let mut cases: Vec<(&str, Vec<u8>)> = vec![
            ("truncated", good[..good.len() - 3].to_vec()),
            ("magic", [b"XX".to_vec(), good[2..].to_vec()].concat()),
            ("0 bytes: truncated", Vec::new()),
        ];
        let mut corrupted = good.clone();
        let last = corrupted.len() - 1;
        corrupted[last] ^= 0x40;
        cases.push(("checksum", corrupted));
        let mut version = good.clone();
        version[8] = 99;
        cases.push(("format version 99", version));
        let mut padded = good.clone();
        padded.push(0);
        cases.push(("follow", padded));
        let mut other_guid = good.clone();
        other_guid[13] ^= 1; // inside the GUID text
        cases.push(("belongs to the FMU with GUID", other_guid));
        for (expected, bytes) in cases {
            log.lock().unwrap().clear();
            let mut out: Fmi2FmuState = std::ptr::null_mut();
            let status =
                fmi2DeSerializeFMUstate(c, bytes.as_ptr() as *const c_char, bytes.len(), &mut out);
            assert_eq!(status, Fmi2Status::Error, "{expected}");
            assert!(out.is_null(), "{expected}");
            let messages = log.lock().unwrap().clone();
            assert!(
                messages
                    .iter()
                    .any(|m| m.2.contains(expected) && m.2.contains("not changed")),
                "{expected}: {messages:?}"
            );
        }
        // The instance went on as if nothing had happened.
        let mut t = 0.001;
        run_for(c, &mut t, 10);
        assert_eq!(fmi2FreeFMUstate(c, &mut state), Fmi2Status::Ok);
        fmi2FreeInstance(c);
    }
}
