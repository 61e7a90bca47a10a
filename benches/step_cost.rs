//! Per-step costs: one controller sample and one 1 ms plant step in plain Rust, and the
//! controller FMU's `fmi2DoStep` through its exported C ABI, in the Fig. 3 closed loop (the
//! plant in plain Rust; the plant FMU's `fmi2DoStep` is `benches/plant_step_cost.rs`).
//! Prints the median, the interquartile range and the extremes of the time per call over
//! batches of calls.
//!
//! cargo bench --bench step_cost

mod api {
    pub use controller_fmi2::fmi2_api::*;
    pub use flexible_joint_fmu::md::flexible_joint_controller as md;
}
#[path = "../tests/common/mod.rs"]
mod common;
#[path = "timing.rs"]
mod timing;

use api::md::vr;
use api::*;
use flexible_joint_controller::{ControlLaw, ControllerParams, Measurement, SampledController};
use flexible_joint_plant::{Plant, PlantParams};
use std::hint::black_box;
use std::time::Instant;
use timing::{measure, report, BATCHES, PER_BATCH};

/// The closed loop in plain Rust: the plant moves, so every sample is a real one.
fn models() {
    let mut pp = PlantParams::paper();
    pp.disturbance.atan_gain = 0.01;
    for (law, label) in [(ControlLaw::Hodnn, "HODNN"), (ControlLaw::Pd, "PD")] {
        let mut p = Plant::new(pp.clone());
        let mut cp = ControllerParams::default_configuration();
        cp.law = law;
        let mut c = SampledController::new(cp);
        let mut t = 0.0;
        measure(
            &format!("closed-loop step: {label} sample + plant step (Rust)"),
            || {
                let x = p.state();
                let m = Measurement {
                    y: [x[0], x[1]],
                    command: [0.0; 2],
                };
                c.advance(t, 0.001, &m).expect("the loop runs");
                p.set_input(c.state.output);
                p.step(0.001).expect("the plant steps");
                t += 0.001;
            },
        );
    }
    let mut p = Plant::new(pp);
    p.set_input([0.4, -0.3]);
    measure("plant step of 1 ms, RK4 (plain Rust)", || {
        p.step(black_box(0.001)).expect("the plant steps");
    });
}

fn through_the_c_abi() {
    let log: &'static common::Log = Box::leak(Box::new(std::sync::Mutex::new(Vec::new())));
    let c = common::instantiate(log);
    common::initialize(c, &[]);
    let mut pp = PlantParams::paper();
    pp.disturbance.atan_gain = 0.01;
    let mut plant = Plant::new(pp);
    let mut t = 0.0;
    let mut u = [0.0; 2];
    // One closed-loop step; returns the time of the controller's fmi2DoStep (its sample is
    // computed there: u is read after it).
    let mut step = || -> f64 {
        unsafe {
            let x = plant.state();
            let y = [x[0], x[1]];
            fmi2SetReal(c, [vr::Y1, vr::Y2].as_ptr(), 2, y.as_ptr());
            let start = Instant::now();
            fmi2DoStep(c, t, 0.001, 1);
            let end = Instant::now();
            fmi2GetReal(c, [vr::U1, vr::U2].as_ptr(), 2, u.as_mut_ptr());
            plant.set_input(u);
            plant.step(0.001).expect("the plant steps");
            t += 0.001;
            (end - start).as_secs_f64()
        }
    };
    let mut samples: Vec<f64> = Vec::with_capacity(BATCHES);
    for _ in 0..PER_BATCH {
        step();
    }
    for _ in 0..BATCHES {
        let total: f64 = (0..PER_BATCH).map(|_| step()).sum();
        samples.push(total / PER_BATCH as f64 * 1e6);
    }
    report("fmi2DoStep, controller (one 1 ms sample, C ABI)", samples);
    // Per-call latency of the controller's step over 40 s of the loop (40 000 calls): the tail
    // matters in a real-time loop, not only the median.
    let mut calls: Vec<f64> = (0..40_000).map(|_| step() * 1e6).collect();
    calls.sort_by(|a, b| a.total_cmp(b));
    let q = |p: f64| calls[((calls.len() - 1) as f64 * p).round() as usize];
    println!(
        "{:<52} p50 {:>7.3} us   p99 {:>7.3}   p99.9 {:>7.3}   max {:>7.3}",
        "fmi2DoStep, controller, per call (40 000 calls)",
        q(0.5),
        q(0.99),
        q(0.999),
        calls[calls.len() - 1]
    );
    unsafe { fmi2FreeInstance(c) };
}

/// How the cost grows: with the plant's RK4 substeps per 1 ms step, and with the number of
/// controller samples in one communication step (the HODNN law, 1 ms samples).
fn growth() {
    let mut pp = PlantParams::paper();
    pp.disturbance.atan_gain = 0.01;
    for substeps in [1u32, 2, 4, 8] {
        let mut q = pp.clone();
        q.max_substep = 0.001 / substeps as f64;
        let mut p = Plant::new(q);
        p.set_input([0.4, -0.3]);
        measure(
            &format!("plant step of 1 ms, {substeps} RK4 substep(s)"),
            || {
                p.step(black_box(0.001)).expect("the plant steps");
            },
        );
    }
    for samples in [1u32, 2, 5, 10] {
        let h = 0.001 * samples as f64;
        let start = SampledController::new(ControllerParams::default_configuration());
        let mut c = start.clone();
        let mut t = 0.0f64;
        let mut k = 0u64;
        measure(
            &format!("controller advance of {samples} ms ({samples} sample(s))"),
            || {
                // A slow sine as the measurement, no plant: every sample does real work; the
                // controller starts again every 2 s (open loop, it would drift away).
                if t >= 2.0 {
                    c = start.clone();
                    k = 0;
                    t = 0.0;
                }
                let y = 0.5 * (0.3 * t).sin();
                let m = Measurement {
                    y: [y, -y],
                    command: [0.0; 2],
                };
                c.advance(t, h, &m).expect("the controller samples");
                k += 1;
                t = k as f64 * h;
            },
        );
    }
}

fn main() {
    // `cargo test --benches` runs bench targets with --bench absent: keep that quick.
    if !std::env::args().any(|a| a == "--bench") {
        println!("step_cost: run with `cargo bench --bench step_cost`");
        return;
    }
    println!("time per call, {BATCHES} batches of {PER_BATCH} calls, Fig. 3 closed loop");
    models();
    through_the_c_abi();
    growth();
}
