//! Per-step costs: one controller sample and one 1 ms plant step in plain Rust, and
//! `fmi2DoStep` of each FMU through the exported C ABI, in the Fig. 3 closed loop.
//! Prints the median, the interquartile range and the extremes of the time per call over
//! batches of calls.
//!
//! cargo bench --bench step_cost

use flexible_joint_fmu::export::*;
use flexible_joint_fmu::fmi::types::*;
use flexible_joint_fmu::md::{flexible_joint_controller as ctrl, flexible_joint_plant as plant};
use flexible_joint_fmu::models::controller::{
    ControlLaw, ControllerParams, Measurement, SampledController,
};
use flexible_joint_fmu::models::plant::{Plant, PlantParams};
use std::hint::black_box;
use std::time::Instant;

const BATCHES: usize = 40;
const PER_BATCH: usize = 500;

/// Runs `f` in batches after a warm-up and prints the statistics of the time per call.
fn measure(name: &str, mut f: impl FnMut()) {
    for _ in 0..PER_BATCH {
        f();
    }
    let per_call: Vec<f64> = (0..BATCHES)
        .map(|_| {
            let start = Instant::now();
            for _ in 0..PER_BATCH {
                f();
            }
            start.elapsed().as_secs_f64() / PER_BATCH as f64 * 1e6
        })
        .collect();
    report(name, per_call);
}

/// Prints the median, the interquartile range and the extremes of per-call times (µs).
fn report(name: &str, mut per_call: Vec<f64>) {
    per_call.sort_by(|a, b| a.total_cmp(b));
    let q = |p: f64| per_call[((per_call.len() - 1) as f64 * p).round() as usize];
    println!(
        "{name:<52} median {:>8.3} us   IQR {:>7.3} .. {:>7.3}   min {:>7.3}   max {:>7.3}",
        q(0.5),
        q(0.25),
        q(0.75),
        per_call[0],
        per_call[per_call.len() - 1]
    );
}

/// The closed loop in plain Rust: the plant moves, so every sample is a real one.
fn models() {
    let mut pp = PlantParams::paper();
    pp.disturbance_atan_gain = 0.01;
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
                c.advance(t, 0.001, &m, false).expect("the loop runs");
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

#[path = "../tests/common/mod.rs"]
mod common;

fn instantiate(guid: &str, parameters: &[(u32, f64)]) -> Fmi2Component {
    let log: &'static common::Log = Box::leak(Box::new(std::sync::Mutex::new(Vec::new())));
    let c = common::instantiate(guid, log);
    common::initialize(c, parameters);
    c
}

fn through_the_c_abi() {
    let p = instantiate(plant::GUID, &[(plant::vr::DISTURBANCE_ATAN_GAIN, 0.01)]);
    let c = instantiate(ctrl::GUID, &[]);
    let mut t = 0.0;
    let mut y = [0.0; 2];
    let mut u = [0.0; 2];
    let mut step = |time_controller: bool, time_plant: bool| -> f64 {
        unsafe {
            fmi2GetReal(
                p,
                [plant::vr::THETA1, plant::vr::THETA2].as_ptr(),
                2,
                y.as_mut_ptr(),
            );
            fmi2SetReal(c, [ctrl::vr::Y1, ctrl::vr::Y2].as_ptr(), 2, y.as_ptr());
            let start = Instant::now();
            if time_controller {
                fmi2DoStep(c, t, 0.001, 1);
            }
            let mid = Instant::now();
            fmi2GetReal(c, [ctrl::vr::U1, ctrl::vr::U2].as_ptr(), 2, u.as_mut_ptr());
            fmi2SetReal(p, [plant::vr::U1, plant::vr::U2].as_ptr(), 2, u.as_ptr());
            if !time_controller {
                fmi2DoStep(c, t, 0.001, 1);
            }
            let mid2 = Instant::now();
            if time_plant {
                fmi2DoStep(p, t, 0.001, 1);
            }
            let end = Instant::now();
            if !time_plant {
                fmi2DoStep(p, t, 0.001, 1);
            }
            t += 0.001;
            (mid - start).as_secs_f64() + (end - mid2).as_secs_f64()
        }
    };
    // The controller's sample is computed inside fmi2DoStep here (u is read after it).
    let mut timings = |label: &str, ctl: bool, pl: bool| {
        let mut samples: Vec<f64> = Vec::with_capacity(BATCHES);
        for _ in 0..PER_BATCH {
            step(ctl, pl);
        }
        for _ in 0..BATCHES {
            let mut total = 0.0;
            for _ in 0..PER_BATCH {
                total += step(ctl, pl);
            }
            samples.push(total / PER_BATCH as f64 * 1e6);
        }
        report(label, samples);
    };
    timings(
        "fmi2DoStep, controller (one 1 ms sample, C ABI)",
        true,
        false,
    );
    timings("fmi2DoStep, plant (1 ms, C ABI)", false, true);
    // Per-call latency of the controller's step over 40 s of the loop (40 000 calls): the tail
    // matters in a real-time loop, not only the median.
    let mut calls: Vec<f64> = (0..40_000).map(|_| step(true, false) * 1e6).collect();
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
    unsafe {
        fmi2FreeInstance(p);
        fmi2FreeInstance(c);
    }
}

/// How the cost grows: with the plant's RK4 substeps per 1 ms step, and with the number of
/// controller samples in one communication step (the HODNN law, 1 ms samples).
fn growth() {
    let mut pp = PlantParams::paper();
    pp.disturbance_atan_gain = 0.01;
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
                c.advance(t, h, &m, false).expect("the controller samples");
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
