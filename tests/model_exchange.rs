//! The plant FMU as Model Exchange through its C API, FMI 2.0 and 3.0 (tests/me: one master for
//! both): its right-hand side is the one the Co-Simulation RK4 integrates (bit for bit under the
//! same RK4), every call in every reachable state against the standard's tables, the answers to
//! hostile arguments, the FMU state in Model Exchange, and the directional derivatives against
//! finite differences.

include!("apis/plant.rs");

use flexible_joint_fmu::md::flexible_joint_plant::vr;
use flexible_joint_fmu::state::{Call, Interface, State};
use flexible_joint_fmu::{Fmi2, Fmi3, Standard, Status};
use std::ffi::c_void;
use std::sync::Mutex;

mod common;
mod common3;
mod me;
#[path = "shared/sequence.rs"]
mod sequence;

use common::Log;
use me::{Fmi2Me, Fmi3Me, Me, NX, NZ};

fn new_log() -> Log {
    Mutex::new(Vec::new())
}

fn messages(log: &Log) -> Vec<(i32, String, String)> {
    log.lock().unwrap().clone()
}

fn last(log: &Log) -> String {
    log.lock()
        .unwrap()
        .last()
        .map_or(String::new(), |m| m.2.clone())
}

const HEADLINE: [(u32, f64); 1] = [(vr::DISTURBANCE_ATAN_GAIN, 0.01)];

// -- the same physics as Co-Simulation -----------------------------------------------------------

/// 2 s of the torque profile with the payload window moved to 0.5 to 1.5 s: the Co-Simulation
/// FMU's steps of 1 ms, and the Model Exchange FMU under the same RK4 at the same points with an
/// event at every step (the new input, the noise sample).
fn same_rk4_gives_the_co_simulation_bits<A: Me>() {
    let parameters = [
        (vr::DISTURBANCE_ATAN_GAIN, 0.01),
        (vr::PAYLOAD_FIRST_ON, 0.5),
        (vr::PAYLOAD_DURATION, 1.0),
    ];
    let log = new_log();
    let (me, cs) = (A::instantiate(&log), A::instantiate_cs(&log));
    let h = 0.001;
    unsafe {
        for &(v, x) in &parameters {
            assert_eq!(A::set_real(cs, &[v], &[x]), Status::Ok);
        }
        assert_eq!(A::enter_initialization(cs, None), Status::Ok);
        assert_eq!(A::exit_initialization(cs), Status::Ok);
        me::start::<A>(me, &parameters, None);
        let states: Vec<u32> = (vr::THETA1..=vr::DTHETA6).collect();
        for k in 0..2000 {
            let t = k as f64 * h;
            let u = me::torque(t);
            assert_eq!(A::set_real(cs, &[vr::U1, vr::U2], &u), Status::Ok);
            assert_eq!(A::do_step(cs, t, h), Status::Ok);
            let next = me::event::<A>(me, u).expect("the next noise sample");
            assert!(
                (next - (t + h)).abs() < 1e-12,
                "a time event per millisecond: {next}"
            );
            me::rk4_step::<A>(me, t, h);
            let (mut a, mut b) = ([0.0; 8], [0.0; 8]);
            assert_eq!(A::get_real(cs, &states, &mut a), Status::Ok);
            assert_eq!(A::get_real(me, &states, &mut b), Status::Ok);
            assert_eq!(a, b, "FMI {}.0, t = {}", A::VERSION, t + h);
        }
        let mut scale = [0.0];
        assert_eq!(
            A::get_real(me, &[vr::PAYLOAD_SCALE], &mut scale),
            Status::Ok
        );
        assert_eq!(scale[0], 1.0, "the window is over at 1.5 s");
        A::free(me);
        A::free(cs);
    }
    assert!(
        messages(&log).iter().all(|m| m.0 == 0),
        "{:?}",
        messages(&log)
    );
}

#[test]
fn under_the_same_rk4_model_exchange_gives_the_co_simulation_bits() {
    same_rk4_gives_the_co_simulation_bits::<Fmi2Me>();
    same_rk4_gives_the_co_simulation_bits::<Fmi3Me>();
}

// -- the state machine ---------------------------------------------------------------------------

/// Brings a fresh Model Exchange instance into `state`.
unsafe fn reach<A: Me>(c: *mut c_void, state: State) {
    match state {
        State::Instantiated => {}
        State::InitializationMode => assert_eq!(A::enter_initialization(c, None), Status::Ok),
        _ => {
            assert_eq!(A::enter_initialization(c, None), Status::Ok);
            assert_eq!(A::exit_initialization(c), Status::Ok);
            if state == State::EventMode {
                return;
            }
            assert_eq!(A::update(c, false).0, Status::Ok);
            assert_eq!(A::enter_continuous_time_mode(c), Status::Ok);
            if state == State::Terminated {
                assert_eq!(A::terminate(c), Status::Ok);
            }
        }
    }
}

/// The Model Exchange calls of both versions.
const ME_CALLS: [Call; 10] = [
    Call::EnterEventMode,
    Call::NewDiscreteStates,
    Call::EnterContinuousTimeMode,
    Call::CompletedIntegratorStep,
    Call::SetTime,
    Call::SetContinuousStates,
    Call::GetDerivatives,
    Call::GetEventIndicators,
    Call::GetContinuousStates,
    Call::GetNominalsOfContinuousStates,
];

/// Calls the function behind `call` with harmless arguments (the present time, the present
/// states) and returns its status; None for a call this version does not have.
unsafe fn invoke<A: Me>(c: *mut c_void, call: Call) -> Option<Status> {
    let mut x = [0.0; NX];
    let mut state: *mut c_void = std::ptr::null_mut();
    Some(match call {
        Call::EnterInitializationMode => A::enter_initialization(c, None),
        Call::ExitInitializationMode => A::exit_initialization(c),
        Call::Terminate => A::terminate(c),
        Call::Reset => A::reset(c),
        Call::GetReal => A::get_real(c, &[vr::THETA1], &mut [0.0]),
        Call::SetReal => A::set_real(c, &[vr::U2], &[0.0]),
        Call::SetInteger => A::set_integer(c, &[vr::NOISE_SEED], &[1]),
        Call::GetFmuState => {
            let s = A::get_state(c, &mut state);
            if !state.is_null() {
                assert_eq!(A::free_state(c, &mut state), Status::Ok);
            }
            s
        }
        Call::SetFmuState => A::set_state(c, state),
        Call::FreeFmuState => A::free_state(c, &mut state),
        Call::DoStep => A::do_step(c, 0.0, 0.001),
        Call::EnterEventMode => A::enter_event_mode(c),
        Call::NewDiscreteStates => A::update(c, false).0,
        Call::EnterContinuousTimeMode => A::enter_continuous_time_mode(c),
        Call::CompletedIntegratorStep => A::completed_integrator_step(c, false).0,
        Call::SetTime => A::set_time(c, 0.0),
        Call::SetContinuousStates => A::set_continuous_states(c, x.as_ptr(), NX),
        Call::GetDerivatives => A::get_derivatives(c, x.as_mut_ptr(), NX),
        Call::GetEventIndicators => A::get_event_indicators(c, x.as_mut_ptr(), NZ),
        Call::GetContinuousStates => A::get_continuous_states(c, x.as_mut_ptr(), NX),
        Call::GetNominalsOfContinuousStates => A::get_nominals(c, x.as_mut_ptr(), NX),
        Call::GetDirectionalDerivative => {
            A::directional_derivative(c, &[vr::DER_DTHETA5], &[vr::U1], &[1.0], &mut [0.0])
        }
        _ => return None,
    })
}

fn every_call_in_every_reachable_model_exchange_state<A: Me, V: Standard>() {
    let reachable = [
        State::Instantiated,
        State::InitializationMode,
        State::EventMode,
        State::ContinuousTimeMode,
        State::Terminated,
    ];
    let calls = [
        Call::EnterInitializationMode,
        Call::ExitInitializationMode,
        Call::Terminate,
        Call::Reset,
        Call::GetReal,
        Call::SetReal,
        Call::SetInteger,
        Call::GetFmuState,
        Call::SetFmuState,
        Call::FreeFmuState,
        Call::DoStep,
        Call::GetDirectionalDerivative,
    ];
    let mut refused = 0;
    for state in reachable {
        for call in calls.into_iter().chain(ME_CALLS) {
            let log = new_log();
            let c = A::instantiate(&log);
            unsafe { reach::<A>(c, state) };
            log.lock().unwrap().clear();
            let status = unsafe { invoke::<A>(c, call) }.expect("a call of both versions");
            let forbidden = sequence::judge::<V>(
                call,
                state,
                Interface::ModelExchange,
                status,
                &messages(&log),
            );
            if forbidden {
                refused += 1;
                if V::ERROR_TERMINATES {
                    // FMI 3.0, 2.3: the fmi3Error moved the instance to Terminated.
                    log.lock().unwrap().clear();
                    assert_eq!(unsafe { A::set_time(c, 0.0) }, Status::Error);
                    assert!(
                        last(&log).contains("not allowed in state Terminated"),
                        "{call:?} in {state:?}"
                    );
                }
            } else if status != Status::Ok && (ME_CALLS.contains(&call) || call == Call::SetReal) {
                // Their arguments are valid: an allowed call does its work.
                panic!(
                    "{call:?} in {state:?} is allowed and was refused: {:?}",
                    messages(&log)
                );
            }
            unsafe { A::free(c) };
        }
    }
    assert!(
        refused > 40,
        "the table forbids most calls somewhere: {refused}"
    );
}

#[test]
fn every_call_in_every_reachable_model_exchange_state_follows_the_standards_tables() {
    every_call_in_every_reachable_model_exchange_state::<Fmi2Me, Fmi2>();
    every_call_in_every_reachable_model_exchange_state::<Fmi3Me, Fmi3>();
}

fn a_co_simulation_instance_has_no_model_exchange_function_and_back<A: Me>() {
    let log = new_log();
    let cs = A::instantiate_cs(&log);
    let me = A::instantiate(&log);
    unsafe {
        assert_eq!(A::enter_initialization(cs, None), Status::Ok);
        for call in [
            Call::GetDerivatives,
            Call::GetContinuousStates,
            Call::GetEventIndicators,
        ] {
            log.lock().unwrap().clear();
            assert_eq!(invoke::<A>(cs, call), Some(Status::Error), "{call:?}");
            assert!(
                last(&log).contains("not available: a function of Model Exchange, and this instance was instantiated for Co-Simulation"),
                "{}",
                last(&log)
            );
            if A::VERSION == 3 {
                assert_eq!(A::reset(cs), Status::Ok);
                assert_eq!(A::enter_initialization(cs, None), Status::Ok);
            }
        }
        reach::<A>(me, State::ContinuousTimeMode);
        log.lock().unwrap().clear();
        assert_eq!(A::do_step(me, 0.0, 0.001), Status::Error);
        assert!(last(&log).contains(
            "a function of Co-Simulation, and this instance was instantiated for Model Exchange"
        ));
        A::free(cs);
        A::free(me);
    }
}

#[test]
fn a_co_simulation_instance_has_no_model_exchange_function_and_back_again() {
    a_co_simulation_instance_has_no_model_exchange_function_and_back::<Fmi2Me>();
    a_co_simulation_instance_has_no_model_exchange_function_and_back::<Fmi3Me>();
}

// -- hostile arguments ---------------------------------------------------------------------------

/// Each refusal: Error (or Discard), a message with `expected` in it, and the instance
/// unchanged (FMI 2.0) or Terminated (FMI 3.0). Runs `bad` on a fresh instance in
/// Continuous-Time Mode after 10 ms of the torque profile.
fn refused<A: Me>(
    what: &str,
    expected: &str,
    status: Status,
    bad: unsafe fn(*mut c_void) -> Status,
) {
    let log = new_log();
    let c = A::instantiate(&log);
    unsafe {
        me::start::<A>(c, &HEADLINE, Some(1.0));
        for k in 0..10 {
            let t = k as f64 * 0.001;
            me::event::<A>(c, me::torque(t));
            me::rk4_step::<A>(c, t, 0.001);
        }
        let x = me::states::<A>(c);
        log.lock().unwrap().clear();
        assert_eq!(bad(c), status, "FMI {}.0: {what}", A::VERSION);
        let m = messages(&log);
        assert!(
            m.iter().any(|m| m.2.contains(expected)
                && m.1
                    == if status == Status::Error {
                        "logStatusError"
                    } else {
                        "logStatusDiscard"
                    }),
            "FMI {}.0: {what}: {m:?}",
            A::VERSION
        );
        if A::VERSION == 2 || status == Status::Discard {
            // Nothing changed: the states are those before, and the instance goes on.
            assert_eq!(me::states::<A>(c), x, "{what}");
            me::rk4_step::<A>(c, 0.01, 0.001);
        } else {
            assert_eq!(A::set_time(c, 0.011), Status::Error, "{what}: Terminated");
        }
        A::free(c);
    }
}

fn hostile_arguments_are_refused_naming_what_is_wrong<A: Me>() {
    use Status::{Discard, Error};
    refused::<A>(
        "a NaN state",
        "continuous state 0 ('theta1') = NaN is not finite; no state was set",
        Error,
        |c| unsafe {
            let mut x = [0.1; NX];
            x[0] = f64::NAN;
            A::set_continuous_states(c, x.as_ptr(), NX)
        },
    );
    refused::<A>(
        "seven states",
        "= 7, but this FMU has 8 continuous states",
        Error,
        |c| unsafe { A::set_continuous_states(c, [0.0; 7].as_ptr(), 7) },
    );
    refused::<A>(
        "nine derivatives",
        "= 9, but this FMU has 8 continuous states",
        Error,
        |c| unsafe { A::get_derivatives(c, [0.0; 9].as_mut_ptr(), 9) },
    );
    refused::<A>(
        "no indicators",
        "= 0, but this FMU has 8 event indicators",
        Error,
        |c| unsafe { A::get_event_indicators(c, std::ptr::null_mut(), 0) },
    );
    refused::<A>(
        "a NULL state vector",
        "is NULL (or too long) with a length of 8",
        Error,
        |c| unsafe { A::get_continuous_states(c, std::ptr::null_mut(), NX) },
    );
    refused::<A>(
        "a NULL nominal vector",
        "is NULL (or too long) with a length of 8",
        Error,
        |c| unsafe { A::get_nominals(c, std::ptr::null_mut(), NX) },
    );
    refused::<A>(
        "a time that is not finite",
        "time inf is not finite",
        Error,
        |c| unsafe { A::set_time(c, f64::INFINITY) },
    );
    refused::<A>(
        "back over the integrator step before the last",
        "the FMU cannot go back over it",
        Error,
        |c| unsafe { A::set_time(c, 0.0085) },
    );
    refused::<A>(
        "a NULL output argument of the step",
        "is NULL",
        Error,
        |c| unsafe { A::completed_integrator_step(c, true).0 },
    );
    refused::<A>(
        "a parameter as a known",
        "is variable 'K1[1]', not a state or an input",
        Error,
        |c| unsafe {
            A::directional_derivative(c, &[vr::DER_DTHETA1], &[vr::K1_1], &[1.0], &mut [0.0])
        },
    );
    refused::<A>(
        "an event indicator as an unknown",
        "not an output or a state derivative",
        Error,
        |c| unsafe {
            A::directional_derivative(
                c,
                &[vr::INDICATOR_BACKLASH_PUSH1],
                &[vr::U1],
                &[1.0],
                &mut [0.0],
            )
        },
    );
    refused::<A>(
        "a NaN seed",
        "seed 0 (of 'u1') = NaN is not finite",
        Error,
        |c| unsafe {
            A::directional_derivative(c, &[vr::DER_DTHETA5], &[vr::U1], &[f64::NAN], &mut [0.0])
        },
    );
    refused::<A>(
        "an Integer set in Continuous-Time Mode",
        "illegal call sequence",
        Error,
        |c| unsafe { A::set_integer(c, &[vr::NOISE_SEED], &[2]) },
    );
    refused::<A>(
        "a fixed parameter set in Continuous-Time Mode",
        "is a fixed parameter",
        Error,
        |c| unsafe { A::set_real(c, &[vr::K1_1], &[0.5]) },
    );
    // States far beyond the plant's range: the derivatives overflow; Discard naming the first
    // non-finite one, nothing written, the instance goes on (not Terminated in 3.0).
    let log = new_log();
    let c = A::instantiate(&log);
    unsafe {
        me::start::<A>(c, &HEADLINE, None);
        let x = [1e300; NX];
        assert_eq!(A::set_continuous_states(c, x.as_ptr(), NX), Status::Ok);
        let mut dx = [7.0; NX];
        assert_eq!(A::get_derivatives(c, dx.as_mut_ptr(), NX), Discard);
        assert_eq!(dx, [7.0; NX], "nothing written");
        assert!(
            last(&log).contains("non-finite value") && last(&log).contains("der("),
            "{}",
            last(&log)
        );
        let back = [0.0; NX];
        assert_eq!(A::set_continuous_states(c, back.as_ptr(), NX), Status::Ok);
        assert_eq!(A::get_derivatives(c, dx.as_mut_ptr(), NX), Status::Ok);
        A::free(c);
    }
}

#[test]
fn hostile_arguments_are_refused_naming_the_function_the_argument_and_the_value() {
    hostile_arguments_are_refused_naming_what_is_wrong::<Fmi2Me>();
    hostile_arguments_are_refused_naming_what_is_wrong::<Fmi3Me>();
}

fn set_time_may_go_back_into_the_last_step_only<A: Me>() {
    let log = new_log();
    let c = A::instantiate(&log);
    unsafe {
        me::start::<A>(c, &HEADLINE, None);
        me::rk4_step::<A>(c, 0.0, 0.001);
        me::rk4_step::<A>(c, 0.001, 0.001);
        // Inside the last accepted step: allowed (an importer interpolating an output point).
        assert_eq!(A::set_time(c, 0.0015), Status::Ok);
        // Before it: refused.
        assert_eq!(A::set_time(c, 0.0005), Status::Error);
        assert!(
            last(&log).contains("time 0.0005 is before t = 0.001"),
            "{}",
            last(&log)
        );
        if A::VERSION == 2 {
            // After an event, not even into the step before it.
            assert_eq!(A::set_time(c, 0.002), Status::Ok);
            me::event::<A>(c, [0.5, 0.5]);
            assert_eq!(A::set_time(c, 0.0019), Status::Error);
            assert!(last(&log).contains("before t = 0.002"));
        }
        A::free(c);
    }
}

#[test]
fn set_time_goes_back_into_the_last_integrator_step_and_no_further() {
    set_time_may_go_back_into_the_last_step_only::<Fmi2Me>();
    set_time_may_go_back_into_the_last_step_only::<Fmi3Me>();
}

// -- FMU state -----------------------------------------------------------------------------------

/// `n` steps of 1 ms from `t` with an event per step: the link angles after each.
unsafe fn run<A: Me>(c: *mut c_void, t: &mut f64, n: usize) -> Vec<f64> {
    let mut out = Vec::new();
    for _ in 0..n {
        me::event::<A>(c, me::torque(*t));
        me::rk4_step::<A>(c, *t, 0.001);
        *t += 0.001;
        let mut y = [0.0; 4];
        assert_eq!(
            A::get_real(c, &[vr::THETA1, vr::THETA2, vr::T1, vr::T2], &mut y),
            Status::Ok
        );
        out.extend(y);
    }
    out
}

fn a_model_exchange_state_restores_bit_identically_also_through_bytes<A: Me>() {
    let log = new_log();
    let (a, b) = (A::instantiate(&log), A::instantiate(&log));
    unsafe {
        me::start::<A>(a, &HEADLINE, None);
        me::start::<A>(b, &HEADLINE, None);
        let mut t = 0.0;
        run::<A>(a, &mut t, 300);
        // Saved in the middle of an event (Event Mode, a new input set): the backlash memory,
        // the held noise and payload, the time and the mode are all in it.
        assert_eq!(A::enter_event_mode(a), Status::Ok);
        assert_eq!(
            A::set_real(a, &[vr::U1, vr::U2], &me::torque(t)),
            Status::Ok
        );
        let mut state: *mut c_void = std::ptr::null_mut();
        assert_eq!(A::get_state(a, &mut state), Status::Ok);
        let finish = |c: *mut c_void, t: &mut f64| {
            assert_eq!(A::update(c, false).0, Status::Ok);
            assert_eq!(A::enter_continuous_time_mode(c), Status::Ok);
            me::rk4_step::<A>(c, *t, 0.001);
            *t += 0.001;
            run::<A>(c, t, 500)
        };
        let saved = t;
        let first = finish(a, &mut t);
        assert_eq!(A::set_state(a, state), Status::Ok);
        t = saved;
        assert_eq!(
            finish(a, &mut t),
            first,
            "FMI {}.0: restored in place",
            A::VERSION
        );
        let bytes = A::serialize(a, state);
        let mut restored: *mut c_void = std::ptr::null_mut();
        assert_eq!(A::deserialize(b, &bytes, &mut restored), Status::Ok);
        assert_eq!(A::set_state(b, restored), Status::Ok);
        t = saved;
        assert_eq!(
            finish(b, &mut t),
            first,
            "FMI {}.0: restored through bytes",
            A::VERSION
        );
        // A Model Exchange state does not go into a Co-Simulation instance.
        let cs = A::instantiate_cs(&log);
        let mut foreign: *mut c_void = std::ptr::null_mut();
        assert_eq!(A::deserialize(cs, &bytes, &mut foreign), Status::Ok);
        log.lock().unwrap().clear();
        assert_eq!(A::set_state(cs, foreign), Status::Error);
        assert!(last(&log)
            .contains("taken from a Model Exchange instance, this instance is Co-Simulation"));
        for (c, mut s) in [(a, state), (b, restored), (cs, foreign)] {
            assert_eq!(A::free_state(c, &mut s), Status::Ok);
        }
        A::free(cs);
        A::free(a);
        A::free(b);
    }
}

#[test]
fn a_model_exchange_state_restores_bit_identically_in_place_and_through_bytes() {
    a_model_exchange_state_restores_bit_identically_also_through_bytes::<Fmi2Me>();
    a_model_exchange_state_restores_bit_identically_also_through_bytes::<Fmi3Me>();
}

// -- directional derivatives ---------------------------------------------------------------------

fn directional_derivatives_agree_with_finite_differences<A: Me>() {
    let log = new_log();
    let c = A::instantiate(&log);
    let states: Vec<u32> = (vr::THETA1..=vr::DTHETA6).collect();
    let derivatives: Vec<u32> = (vr::DER_THETA1..=vr::DER_DTHETA6).collect();
    let mut unknowns = derivatives.clone();
    unknowns.extend([
        vr::F21,
        vr::F22,
        vr::T1,
        vr::T2,
        vr::TAU1,
        vr::TAU2,
        vr::THETA2,
        vr::PAYLOAD_SCALE,
    ]);
    let mut knowns = states.clone();
    knowns.extend([vr::U1, vr::U2]);
    unsafe {
        me::start::<A>(
            c,
            &[
                (vr::DISTURBANCE_ATAN_GAIN, 0.7),
                (vr::PAYLOAD_FIRST_ON, 0.0),
            ],
            None,
        );
        // A point away from every kink: the arm moving, u beyond the deadzone, T on an edge it is
        // pushed along for joint 1, in the gap for joint 2.
        let x = [0.3, -0.7, 1.1, -0.4, 0.25, -0.6, 0.9, 0.3];
        assert_eq!(A::set_continuous_states(c, x.as_ptr(), NX), Status::Ok);
        me::event::<A>(c, [0.8, -0.12]);
        assert_eq!(A::set_real(c, &[vr::U1], &[0.85]), Status::Ok);
        let value = |c: *mut c_void| -> Vec<f64> {
            let mut v = vec![0.0; unknowns.len()];
            assert_eq!(A::get_real(c, &unknowns, &mut v), Status::Ok);
            v
        };
        let mut worst: f64 = 0.0;
        for (k, &known) in knowns.iter().enumerate() {
            // The column of ∂unknowns/∂known, by the FMU.
            let mut column = vec![0.0; unknowns.len()];
            assert_eq!(
                A::directional_derivative(c, &unknowns, &[known], &[1.0], &mut column),
                Status::Ok
            );
            // Central differences, Richardson-extrapolated.
            let at = |h: f64| -> Vec<f64> {
                let mut base = [0.0];
                assert_eq!(A::get_real(c, &[known], &mut base), Status::Ok);
                let shifted = |d: f64| {
                    if k < NX {
                        let mut y = x;
                        y[k] += d;
                        assert_eq!(A::set_continuous_states(c, y.as_ptr(), NX), Status::Ok);
                    } else {
                        assert_eq!(A::set_real(c, &[known], &[base[0] + d]), Status::Ok);
                    }
                    let v = value(c);
                    if k < NX {
                        assert_eq!(A::set_continuous_states(c, x.as_ptr(), NX), Status::Ok);
                    } else {
                        assert_eq!(A::set_real(c, &[known], &[base[0]]), Status::Ok);
                    }
                    v
                };
                let (plus, minus) = (shifted(h), shifted(-h));
                plus.iter()
                    .zip(&minus)
                    .map(|(p, m)| (p - m) / (2.0 * h))
                    .collect()
            };
            let (coarse, fine) = (at(1e-4), at(5e-5));
            for (i, &unknown) in unknowns.iter().enumerate() {
                let fd = (4.0 * fine[i] - coarse[i]) / 3.0;
                let err = (column[i] - fd).abs() / fd.abs().max(1.0);
                assert!(
                    err < 1e-7,
                    "FMI {}.0: d{}/d{}: {} by the FMU, {fd} by differences",
                    A::VERSION,
                    unknown,
                    known,
                    column[i]
                );
                worst = worst.max(err);
            }
        }
        // A seed of several knowns is the sum of their columns times the seed.
        let seed = [0.5, -2.0];
        let mut both = vec![0.0; unknowns.len()];
        assert_eq!(
            A::directional_derivative(c, &unknowns, &[vr::THETA2, vr::U1], &seed, &mut both),
            Status::Ok
        );
        let (mut a, mut b) = (vec![0.0; unknowns.len()], vec![0.0; unknowns.len()]);
        A::directional_derivative(c, &unknowns, &[vr::THETA2], &[1.0], &mut a);
        A::directional_derivative(c, &unknowns, &[vr::U1], &[1.0], &mut b);
        for i in 0..unknowns.len() {
            assert!(
                (both[i] - (seed[0] * a[i] + seed[1] * b[i])).abs()
                    <= 1e-12 * both[i].abs().max(1.0)
            );
        }
        // The motor of joint 1 is driven by u1 through the engaged backlash: not zero.
        let i = unknowns.iter().position(|&u| u == vr::DER_DTHETA5).unwrap();
        assert!(b[i] > 10.0, "{}", b[i]);
        println!("FMI {}.0: directional derivatives against differences: largest relative difference {worst:.1e}", A::VERSION);
        A::free(c);
    }
}

#[test]
fn directional_derivatives_agree_with_finite_differences_through_the_c_api() {
    directional_derivatives_agree_with_finite_differences::<Fmi2Me>();
    directional_derivatives_agree_with_finite_differences::<Fmi3Me>();
}

// -- the solver's vectors ------------------------------------------------------------------------

fn the_solver_sees_the_states_their_derivatives_and_the_indicators<A: Me>() {
    let log = new_log();
    let c = A::instantiate(&log);
    unsafe {
        // Before initialization (FMI 2.0 allows the nominals there): one each.
        if A::VERSION == 2 {
            let mut nominals = [0.0; NX];
            assert_eq!(A::get_nominals(c, nominals.as_mut_ptr(), NX), Status::Ok);
            assert_eq!(nominals, [1.0; NX]);
        }
        let initial = [(vr::INITIAL_THETA1, 0.4), (vr::INITIAL_DTHETA2, -1.5)];
        me::start::<A>(c, &initial, None);
        let x = me::states::<A>(c);
        assert_eq!(x, [0.4, 0.0, 0.0, -1.5, 0.0, 0.0, 0.0, 0.0]);
        // der(theta2) = dtheta2 + atan_gain atan(theta1 dtheta2), atan_gain = 1 as printed.
        let dx = me::derivatives_at::<A>(c, 0.0, &x);
        assert!(
            (dx[1] - (-1.5 + (0.4f64 * -1.5).atan())).abs() < 1e-15,
            "{dx:?}"
        );
        let mut der = [0.0];
        assert_eq!(A::get_real(c, &[vr::DER_THETA2], &mut der), Status::Ok);
        assert_eq!(
            der[0], dx[1],
            "the derivative variables are the derivatives"
        );
        // u = 0 inside the deadzone, T(0) = 0 in the gap: the backlash's indicators positive, u
        // below d+ (negative) and above d- (positive), half the zone's width from each.
        let mut z = [0.0; NZ];
        assert_eq!(A::get_event_indicators(c, z.as_mut_ptr(), NZ), Status::Ok);
        assert!(z[..4].iter().all(|&z| z > 0.0), "{z:?}");
        assert!(
            (z[4] + 0.5).abs() < 1e-8 && (z[6] - 0.5).abs() < 1e-8,
            "{z:?}"
        );
        // u1 past d+ and the pushed edge, set in Continuous-Time Mode (a continuous input): the
        // deadzone's and the backlash's indicators of joint 1 change sign.
        assert_eq!(A::set_real(c, &[vr::U1], &[0.5]), Status::Ok);
        assert_eq!(A::get_event_indicators(c, z.as_mut_ptr(), NZ), Status::Ok);
        assert!(
            z[0] < 0.0 && z[4] > 0.0 && z[2] > 0.0 && z[1] > 0.0,
            "{z:?}"
        );
        // The event that follows takes the relations: no indicator is zero after it, the pushed
        // edge's is just below zero (T rests on it).
        me::event::<A>(c, [0.5, 0.0]);
        assert_eq!(A::get_event_indicators(c, z.as_mut_ptr(), NZ), Status::Ok);
        assert!(
            z.iter().all(|&z| z != 0.0) && z[0] < 0.0 && z[0] > -1e-8,
            "{z:?}"
        );
        let mut t = [0.0];
        assert_eq!(A::get_real(c, &[vr::T1], &mut t), Status::Ok);
        assert!(
            (t[0] - 0.3).abs() < 1e-15,
            "T1 = m(tau1 - d+) = 0.4 - 0.1: {}",
            t[0]
        );
        A::free(c);
    }
}

#[test]
fn the_solver_sees_the_states_their_derivatives_and_the_event_indicators() {
    the_solver_sees_the_states_their_derivatives_and_the_indicators::<Fmi2Me>();
    the_solver_sees_the_states_their_derivatives_and_the_indicators::<Fmi3Me>();
}

#[test]
fn fmi3_counts_the_states_and_the_indicators() {
    let log = new_log();
    let c = Fmi3Me::instantiate(&log);
    let cs = Fmi3Me::instantiate_cs(&log);
    unsafe {
        let (mut nx, mut nz) = (0, 0);
        assert_eq!(
            api3::fmi3GetNumberOfContinuousStates(c, &mut nx),
            Status::Ok
        );
        assert_eq!(api3::fmi3GetNumberOfEventIndicators(c, &mut nz), Status::Ok);
        assert_eq!((nx, nz), (NX, NZ));
        assert_eq!(
            api3::fmi3GetNumberOfContinuousStates(c, std::ptr::null_mut()),
            Status::Error
        );
        assert_eq!(
            api3::fmi3GetNumberOfEventIndicators(cs, &mut nz),
            Status::Error
        );
        assert!(last(&log).contains("fmi3GetNumberOfEventIndicators: not available"));
        Fmi3Me::free(c);
        Fmi3Me::free(cs);
    }
}
