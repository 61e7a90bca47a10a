//! The plant FMU's `fmi2DoStep` and `fmi3DoStep` of 1 ms through their exported C ABIs, each in
//! its own Fig. 3 closed loop (the controller in plain Rust), timed in alternating batches so that
//! the host's load falls on both versions alike.
//!
//! cargo bench --bench plant_step_cost

include!("../tests/apis/plant.rs");
#[path = "../tests/common/mod.rs"]
mod common;
#[path = "../tests/common3/mod.rs"]
mod common3;
#[path = "timing.rs"]
mod timing;

use api::md::vr;
use api::*;
use flexible_joint_controller::{ControllerParams, SampledController};
use std::time::Instant;
use timing::{alternate, report};

/// One closed loop around a plant FMU behind its C ABI: `get_y`, `set_u` and `step` (timed) are
/// that version's calls.
struct Loop<G, S, D> {
    controller: SampledController,
    t: f64,
    get_y: G,
    set_u: S,
    step: D,
}

impl<G: FnMut() -> [f64; 2], S: FnMut([f64; 2]), D: FnMut(f64)> Loop<G, S, D> {
    /// One closed-loop step; returns the time of the plant's step.
    fn run(&mut self) -> f64 {
        let y = (self.get_y)();
        let u = common::control(&mut self.controller, self.t, y);
        (self.set_u)(u);
        let start = Instant::now();
        (self.step)(self.t);
        let elapsed = start.elapsed().as_secs_f64();
        self.t += 0.001;
        elapsed
    }
}

fn main() {
    if !std::env::args().any(|a| a == "--bench") {
        println!("plant_step_cost: run with `cargo bench --bench plant_step_cost`");
        return;
    }
    let log: &'static common::Log = Box::leak(Box::new(std::sync::Mutex::new(Vec::new())));
    let p = common::instantiate(log);
    common::initialize(p, &[(vr::DISTURBANCE_ATAN_GAIN, 0.01)]);
    let mut v2 = Loop {
        controller: SampledController::new(ControllerParams::default_configuration()),
        t: 0.0,
        get_y: || unsafe {
            let mut y = [0.0; 2];
            fmi2GetReal(p, [vr::THETA1, vr::THETA2].as_ptr(), 2, y.as_mut_ptr());
            y
        },
        set_u: |u: [f64; 2]| unsafe {
            fmi2SetReal(p, [vr::U1, vr::U2].as_ptr(), 2, u.as_ptr());
        },
        step: |t| unsafe {
            fmi2DoStep(p, t, 0.001, 1);
        },
    };
    let log3: &'static common3::Log = Box::leak(Box::new(std::sync::Mutex::new(Vec::new())));
    let p3 = common3::instantiate(log3);
    common3::initialize(p3, &[(vr::DISTURBANCE_ATAN_GAIN, 0.01)]);
    let mut v3 = Loop {
        controller: SampledController::new(ControllerParams::default_configuration()),
        t: 0.0,
        get_y: || unsafe {
            let mut y = [0.0; 2];
            api3::fmi3GetFloat64(p3, [vr::THETA1, vr::THETA2].as_ptr(), 2, y.as_mut_ptr(), 2);
            y
        },
        set_u: |u: [f64; 2]| unsafe {
            api3::fmi3SetFloat64(p3, [vr::U1, vr::U2].as_ptr(), 2, u.as_ptr(), 2);
        },
        step: |t| {
            common3::do_step(p3, t, 0.001);
        },
    };
    let (s2, s3) = alternate(|| v2.run(), || v3.run());
    report("fmi2DoStep, plant (1 ms, C ABI)", s2);
    report("fmi3DoStep, plant (1 ms, C ABI)", s3);
    unsafe {
        fmi2FreeInstance(p);
        api3::fmi3FreeInstance(p3);
    }
}
