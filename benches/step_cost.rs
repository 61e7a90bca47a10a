//! Per-step costs: one controller sample and one 1 ms plant step in plain Rust, and the
//! controller FMU's `fmi2DoStep` and `fmi3DoStep` through their exported C ABIs, in the Fig. 3
//! closed loop (the plant in plain Rust; the plant FMU's step is `benches/plant_step_cost.rs`),
//! the two versions measured in alternating batches so that the host's load falls on both
//! alike. Prints the median, the interquartile range and the extremes of the time per call over
//! batches of calls.
//!
//! cargo bench --bench step_cost

include!("../tests/apis/controller.rs");
#[path = "../tests/common/mod.rs"]
mod common;
#[path = "../tests/common3/mod.rs"]
mod common3;
#[path = "timing.rs"]
mod timing;

use api::md::vr;
use api::*;
use flexible_joint_controller::{ControlLaw, ControllerParams, Measurement, SampledController};
use flexible_joint_plant::{Plant, PlantParams};
use std::hint::black_box;
use std::time::Instant;
use timing::{alternate, measure, report, BATCHES, PER_BATCH};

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

/// One closed loop around a controller FMU behind its C ABI: `set_y`, `step` (timed) and
/// `get_u` are that version's calls.
struct Loop<S, D, G> {
    plant: Plant,
    t: f64,
    set_y: S,
    step: D,
    get_u: G,
}

impl<S: FnMut([f64; 2]), D: FnMut(f64), G: FnMut() -> [f64; 2]> Loop<S, D, G> {
    /// One closed-loop step; returns the time of the controller's step (its sample is
    /// computed there).
    fn run(&mut self) -> f64 {
        let x = self.plant.state();
        (self.set_y)([x[0], x[1]]);
        let start = Instant::now();
        (self.step)(self.t);
        let elapsed = start.elapsed().as_secs_f64();
        self.plant.set_input((self.get_u)());
        self.plant.step(0.001).expect("the plant steps");
        self.t += 0.001;
        elapsed
    }
}

fn through_the_c_abi() {
    let mut pp = PlantParams::paper();
    pp.disturbance.atan_gain = 0.01;
    let log: &'static common::Log = Box::leak(Box::new(std::sync::Mutex::new(Vec::new())));
    let c = common::instantiate(log);
    common::initialize(c, &[]);
    let mut v2 = Loop {
        plant: Plant::new(pp.clone()),
        t: 0.0,
        set_y: |y: [f64; 2]| unsafe {
            fmi2SetReal(c, [vr::Y1, vr::Y2].as_ptr(), 2, y.as_ptr());
        },
        step: |t| unsafe {
            fmi2DoStep(c, t, 0.001, 1);
        },
        get_u: || unsafe {
            let mut u = [0.0; 2];
            fmi2GetReal(c, [vr::U1, vr::U2].as_ptr(), 2, u.as_mut_ptr());
            u
        },
    };
    let log3: &'static common3::Log = Box::leak(Box::new(std::sync::Mutex::new(Vec::new())));
    let c3 = common3::instantiate(log3);
    common3::initialize(c3, &[]);
    let mut v3 = Loop {
        plant: Plant::new(pp),
        t: 0.0,
        set_y: |y: [f64; 2]| unsafe {
            api3::fmi3SetFloat64(c3, [vr::Y1, vr::Y2].as_ptr(), 2, y.as_ptr(), 2);
        },
        step: |t| {
            common3::do_step(c3, t, 0.001);
        },
        get_u: || unsafe {
            let mut u = [0.0; 2];
            api3::fmi3GetFloat64(c3, [vr::U1, vr::U2].as_ptr(), 2, u.as_mut_ptr(), 2);
            u
        },
    };
    let (s2, s3) = alternate(|| v2.run(), || v3.run());
    report("fmi2DoStep, controller (one 1 ms sample, C ABI)", s2);
    report("fmi3DoStep, controller (one 1 ms sample, C ABI)", s3);
    // Per-call latency of the controller's step over 40 s of the loop (40 000 calls): the tail
    // matters in a real-time loop, not only the median.
    let mut calls: Vec<f64> = (0..40_000).map(|_| v2.run() * 1e6).collect();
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
        fmi2FreeInstance(c);
        api3::fmi3FreeInstance(c3);
    }
}

/// How the cost grows: with the plant's RK4 substeps per 1 ms step, and with the number of
/// controller samples in one communication step (the HODNN law, 1 ms samples; 4 ms is the
/// longest step the FMU serves, `max_communication_step`).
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
    for samples in [1u32, 2, 4] {
        let h = 0.001 * samples as f64;
        let start = SampledController::new(ControllerParams::default_configuration());
        let mut c = start.clone();
        let mut t = 0.0f64;
        let mut k = 0u64;
        measure(
            &format!("controller advance of {samples} ms (one control period)"),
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
