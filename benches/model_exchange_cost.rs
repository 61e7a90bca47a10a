//! The cost per call of the plant FMU's Model Exchange functions through their exported C ABIs,
//! FMI 2.0 and 3.0 timed in alternating batches (the host's load falls on both alike), at a
//! point of the Fig. 3 run (0.5 s into it, the arm moving), logging off: what an importer's
//! solver pays per right-hand side (fmiGetDerivatives), per root-function evaluation
//! (fmiGetEventIndicators), per trial point (fmiSetTime, fmiSetContinuousStates), per accepted
//! step (fmiCompletedIntegratorStep), per event (enter Event Mode, set u, update the discrete
//! states, enter Continuous-Time Mode) and per column of the Jacobian of the derivatives
//! (fmiGetDirectionalDerivative of the 8 derivatives w.r.t. one state). Prints the machine.
//!
//! cargo bench --bench model_exchange_cost

include!("../tests/apis/plant.rs");
#[path = "../tests/common/mod.rs"]
mod common;
#[path = "../tests/common3/mod.rs"]
mod common3;
#[path = "../tests/me/mod.rs"]
mod me;
#[path = "timing.rs"]
mod timing;

use api::md::vr;
use flexible_joint_fmu::Status;
use me::{Fmi2Me, Fmi3Me, Me, NX, NZ};
use std::ffi::c_void;
use std::time::Instant;
use timing::{alternate, report};

/// The CPU this runs on: the model name and the clock of /proc/cpuinfo (what lscpu shows), the
/// number of CPUs, and the load at the start (other jobs on the host show in the figures).
fn machine() -> String {
    let info = std::fs::read_to_string("/proc/cpuinfo").unwrap_or_default();
    let field = |key: &str| {
        info.lines()
            .find(|l| l.starts_with(key))
            .and_then(|l| l.split(':').nth(1))
            .map(|v| v.trim().to_string())
            .unwrap_or_else(|| "?".into())
    };
    let cpus = info.lines().filter(|l| l.starts_with("processor")).count();
    format!(
        "{} ({} MHz), {cpus} CPUs",
        field("model name"),
        field("cpu MHz")
    )
}

/// A Model Exchange instance 0.5 s into the Fig. 3 torque profile, logging off.
fn instance<A: Me>() -> *mut c_void {
    let log: &'static common::Log = Box::leak(Box::new(std::sync::Mutex::new(Vec::new())));
    let c = A::instantiate_logging(log, false);
    unsafe {
        me::start::<A>(c, &[(vr::DISTURBANCE_ATAN_GAIN, 0.01)], None);
        for k in 0..500 {
            let t = k as f64 * 0.001;
            me::event::<A>(c, me::torque(t));
            me::rk4_step::<A>(c, t, 0.001);
        }
    }
    c
}

/// The calls timed together (the clock's own cost spread over them).
const INNER: usize = 50;

/// The seconds per call of `call` on the instance, over [`INNER`] calls.
fn timed<A: Me>(c: *mut c_void, call: &impl Fn(*mut c_void) -> Status) -> f64 {
    let start = Instant::now();
    for _ in 0..INNER {
        let status = call(std::hint::black_box(c));
        assert_eq!(status, Status::Ok);
    }
    start.elapsed().as_secs_f64() / INNER as f64
}

fn both<F2: Fn(*mut c_void) -> Status, F3: Fn(*mut c_void) -> Status>(
    name: &str,
    c2: *mut c_void,
    f2: F2,
    c3: *mut c_void,
    f3: F3,
) {
    let (a, b) = alternate(|| timed::<Fmi2Me>(c2, &f2), || timed::<Fmi3Me>(c3, &f3));
    report(&format!("{name}, FMI 2.0"), a);
    report(&format!("{name}, FMI 3.0"), b);
}

fn main() {
    if !std::env::args().any(|a| a == "--bench") {
        println!("model_exchange_cost: run with `cargo bench --bench model_exchange_cost`");
        return;
    }
    println!("machine: {}", machine());
    let (c2, c3) = (instance::<Fmi2Me>(), instance::<Fmi3Me>());
    let x2 = unsafe { me::states::<Fmi2Me>(c2) };
    let x3 = unsafe { me::states::<Fmi3Me>(c3) };
    let t = 0.5;
    unsafe {
        both(
            "fmiGetDerivatives (8 values)",
            c2,
            |c| Fmi2Me::get_derivatives(c, [0.0; NX].as_mut_ptr(), NX),
            c3,
            |c| Fmi3Me::get_derivatives(c, [0.0; NX].as_mut_ptr(), NX),
        );
        both(
            "fmiGetEventIndicators (8 values)",
            c2,
            |c| Fmi2Me::get_event_indicators(c, [0.0; NZ].as_mut_ptr(), NZ),
            c3,
            |c| Fmi3Me::get_event_indicators(c, [0.0; NZ].as_mut_ptr(), NZ),
        );
        both(
            "fmiSetContinuousStates (8 values)",
            c2,
            |c| Fmi2Me::set_continuous_states(c, x2.as_ptr(), NX),
            c3,
            |c| Fmi3Me::set_continuous_states(c, x3.as_ptr(), NX),
        );
        both(
            "fmiSetTime",
            c2,
            |c| Fmi2Me::set_time(c, t),
            c3,
            |c| Fmi3Me::set_time(c, t),
        );
        both(
            "fmiCompletedIntegratorStep",
            c2,
            |c| Fmi2Me::completed_integrator_step(c, false).0,
            c3,
            |c| Fmi3Me::completed_integrator_step(c, false).0,
        );
        let derivatives: Vec<u32> = (vr::DER_THETA1..=vr::DER_DTHETA6).collect();
        both(
            "fmiGetDirectionalDerivative (8 derivatives, 1 state)",
            c2,
            |c| {
                Fmi2Me::directional_derivative(
                    c,
                    &derivatives,
                    &[vr::THETA2],
                    &[1.0],
                    &mut [0.0; NX],
                )
            },
            c3,
            |c| {
                Fmi3Me::directional_derivative(
                    c,
                    &derivatives,
                    &[vr::THETA2],
                    &[1.0],
                    &mut [0.0; NX],
                )
            },
        );
        let event = |c: *mut c_void, version: u8| -> Status {
            if version == 2 {
                me::event::<Fmi2Me>(c, [0.3, -0.2]);
            } else {
                me::event::<Fmi3Me>(c, [0.3, -0.2]);
            }
            Status::Ok
        };
        both(
            "an event (Event Mode, u set, update, Continuous-Time Mode)",
            c2,
            |c| event(c, 2),
            c3,
            |c| event(c, 3),
        );
        Fmi2Me::free(c2);
        Fmi3Me::free(c3);
    }
}
