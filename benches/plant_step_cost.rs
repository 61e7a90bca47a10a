//! The plant FMU's `fmi2DoStep` of 1 ms through its exported C ABI, in the Fig. 3 closed loop
//! (the controller in plain Rust).
//!
//! cargo bench --bench plant_step_cost

mod api {
    pub use flexible_joint_fmu::md::flexible_joint_plant as md;
    pub use plant_fmi2::fmi2_api::*;
}
#[path = "../tests/common/mod.rs"]
mod common;
#[path = "timing.rs"]
mod timing;

use api::md::vr;
use api::*;
use flexible_joint_controller::{ControllerParams, SampledController};
use std::time::Instant;
use timing::{report, BATCHES, PER_BATCH};

fn main() {
    if !std::env::args().any(|a| a == "--bench") {
        println!("plant_step_cost: run with `cargo bench --bench plant_step_cost`");
        return;
    }
    let log: &'static common::Log = Box::leak(Box::new(std::sync::Mutex::new(Vec::new())));
    let p = common::instantiate(log);
    common::initialize(p, &[(vr::DISTURBANCE_ATAN_GAIN, 0.01)]);
    let mut controller = SampledController::new(ControllerParams::default_configuration());
    let mut t = 0.0;
    // One closed-loop step; returns the time of the plant's fmi2DoStep.
    let mut step = || -> f64 {
        unsafe {
            let mut y = [0.0; 2];
            fmi2GetReal(p, [vr::THETA1, vr::THETA2].as_ptr(), 2, y.as_mut_ptr());
            let u = common::control(&mut controller, t, y);
            fmi2SetReal(p, [vr::U1, vr::U2].as_ptr(), 2, u.as_ptr());
            let start = Instant::now();
            fmi2DoStep(p, t, 0.001, 1);
            let elapsed = start.elapsed().as_secs_f64();
            t += 0.001;
            elapsed
        }
    };
    for _ in 0..PER_BATCH {
        step();
    }
    let samples: Vec<f64> = (0..BATCHES)
        .map(|_| (0..PER_BATCH).map(|_| step()).sum::<f64>() / PER_BATCH as f64 * 1e6)
        .collect();
    report("fmi2DoStep, plant (1 ms, C ABI)", samples);
    unsafe { fmi2FreeInstance(p) };
}
