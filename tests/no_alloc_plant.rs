//! The success paths of the plant FMU's fmi2DoStep, fmi2GetReal and fmi2SetReal allocate
//! nothing: a counting global allocator sees zero allocations over 2000 closed-loop steps
//! through its exported C API, the controller in plain Rust; nor do the calls of a Model
//! Exchange solver (SetTime, SetContinuousStates, GetDerivatives, GetEventIndicators,
//! CompletedIntegratorStep) in either version, over 2000 RK4 steps.

mod alloc_counter;
include!("apis/plant.rs");
mod common;
mod common3;
mod me;

use alloc_counter::{allocations_of, SERIAL};
use api::md::vr;
use api::*;
use flexible_joint_controller::{ControllerParams, SampledController};
use flexible_joint_fmu::fmi2::*;

fn instantiate() -> Fmi2Component {
    let log: &'static common::Log = Box::leak(Box::new(std::sync::Mutex::new(Vec::new())));
    let c = common::instantiate(log);
    common::initialize(c, &[]);
    c
}

#[test]
fn do_step_get_real_and_set_real_do_not_allocate() {
    let _serial = SERIAL.lock().unwrap();
    let p = instantiate();
    let mut controller = SampledController::new(ControllerParams::default_configuration());
    let outputs = [
        vr::THETA1,
        vr::DTHETA2,
        vr::TAU1,
        vr::T2,
        vr::F21,
        vr::PAYLOAD_SCALE,
    ];
    let mut t = 0.0;
    let (steps, allocations) = allocations_of(|| unsafe {
        let mut steps = 0;
        for _ in 0..2000 {
            let mut y = [0.0; 2];
            let mut other = [0.0; 6];
            assert_eq!(
                fmi2GetReal(p, [vr::THETA1, vr::THETA2].as_ptr(), 2, y.as_mut_ptr()),
                Fmi2Status::Ok
            );
            let u = common::control(&mut controller, t, y);
            assert_eq!(
                fmi2SetReal(p, [vr::U1, vr::U2].as_ptr(), 2, u.as_ptr()),
                Fmi2Status::Ok
            );
            fmi2GetReal(p, outputs.as_ptr(), 6, other.as_mut_ptr());
            assert_eq!(fmi2DoStep(p, t, 0.001, 1), Fmi2Status::Ok);
            t += 0.001;
            steps += 1;
        }
        steps
    });
    unsafe { fmi2FreeInstance(p) };
    assert_eq!(steps, 2000);
    assert_eq!(allocations, 0, "allocations on the success path");
}

/// 2000 steps of 1 ms of the Model Exchange master of tests/me (an event per step, outside the
/// count), each an RK4 step through fmiGetDerivatives and the event indicators read: the
/// solver's calls allocate nothing.
fn the_solver_calls_do_not_allocate<A: me::Me>() {
    let _serial = SERIAL.lock().unwrap();
    let log: &'static common::Log = Box::leak(Box::new(std::sync::Mutex::new(Vec::new())));
    let c = A::instantiate(log);
    let mut solver_allocations = 0;
    unsafe {
        me::start::<A>(c, &[(vr::DISTURBANCE_ATAN_GAIN, 0.01)], None);
        for k in 0..2000 {
            let t = k as f64 * 0.001;
            me::event::<A>(c, me::torque(t));
            let (status, n) = allocations_of(|| {
                me::rk4_step::<A>(c, t, 0.001);
                let mut z = [0.0; me::NZ];
                A::get_event_indicators(c, z.as_mut_ptr(), me::NZ)
            });
            assert_eq!(status, flexible_joint_fmu::Status::Ok);
            solver_allocations += n;
        }
        let x = me::states::<A>(c);
        assert!(x[0].abs() > 0.01, "the arm moved: {x:?}");
        A::free(c);
    }
    assert_eq!(
        solver_allocations,
        0,
        "FMI {}.0: allocations in the solver's calls",
        A::VERSION
    );
}

#[test]
fn the_calls_of_a_model_exchange_solver_do_not_allocate() {
    the_solver_calls_do_not_allocate::<me::Fmi2Me>();
    the_solver_calls_do_not_allocate::<me::Fmi3Me>();
}

#[test]
fn the_counter_sees_an_allocation() {
    // Negative control: the allocator really counts (an error path formats its message).
    let _serial = SERIAL.lock().unwrap();
    let p = instantiate();
    let (status, allocations) = allocations_of(|| unsafe {
        let mut y = [0.0];
        fmi2GetReal(p, [9999u32].as_ptr(), 1, y.as_mut_ptr())
    });
    assert_eq!(status, Fmi2Status::Error);
    assert!(allocations > 0);
    unsafe { fmi2FreeInstance(p) };
}
