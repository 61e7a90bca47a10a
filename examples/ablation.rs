//! The measurement behind each deviation from Section IV (docs/paper-notes.md): the default
//! configuration with that one deviation reverted to the paper (or, for a mechanism the default
//! no longer uses, switched on), on the Fig. 3 scenario (40 s, deadzone, backlash, noise, payload
//! ×3 windows) for both readings of the arctan term, on the four cases of the whole workspace
//! (crates/closed-loop/src/study.rs: a step command of (3, −3) rad, the square wave of amplitude
//! 24, θ1 up two turns and back, 8 sin / −6 sin then 0; each judged over its last 10 s), and, with
//! `--study`, on the robustness study's draws (docs/figures/robustness.csv: the 500 runs of seed
//! 2026, plant constants ±30 %, payload, disturbances, references, 0.25–4 ms and random steps).
//! Plain-Rust closed loop; the controller's outputs depend on no input of the same instant, so
//! the master order does not change the loop.
//!
//! cargo run --release --example ablation [-- --stop 40] [--study [N]] [--write]
//!
//! With `--write`, the table replaces the one between the markers `<!-- ablation: begin -->`
//! and `<!-- ablation: end -->` of docs/paper-notes.md.

use flexible_joint_common::rk4::Stepper;
use flexible_joint_controller::backstepping::DerivativeMode;
use flexible_joint_controller::observer::ObserverMode;
use flexible_joint_controller::{ControllerParams, OutputTiming, SampledController};
use flexible_joint_loop::closed_loop::{simulate, Judged, BARS};
use flexible_joint_loop::fit::fit;
use flexible_joint_loop::study::{self, Steps};
use flexible_joint_plant::{Plant, PlantParams};
use std::fmt::Write as _;

type Change = fn(&mut ControllerParams);

fn run(change: Change, atan_gain: f64, stop: f64, start: [f64; 2]) -> Judged {
    let mut pp = PlantParams::paper();
    pp.disturbance.atan_gain = atan_gain;
    pp.initial_state[0] = start[0];
    pp.initial_state[1] = start[1];
    pp.initial_state[4] = start[0];
    pp.initial_state[5] = start[1];
    let mut plant = Plant::new(pp);
    let mut cp = ControllerParams::default_configuration();
    change(&mut cp);
    let mut c = SampledController::new(cp);
    simulate(&mut plant, &mut c, stop, 0.0)
}

fn cell(m: &Judged) -> String {
    if m.diverged() {
        return format!(
            "**diverges** (t = {:.2} s{})",
            m.end_time,
            if m.finished { ", error > 2π" } else { "" }
        );
    }
    let moved = if m.reference_moved() {
        format!("; θd moved {:.2} / {:.2}", m.stray[0], m.stray[1])
    } else {
        String::new()
    };
    format!(
        "{:.4} / {:.4}; {:.3} / {:.3}; {:.1} / {:.1} %; {:.3} / {:.3}{moved}",
        m.rms[0],
        m.rms[1],
        m.max_after_settle[0],
        m.max_after_settle[1],
        100.0 * m.saturated[0],
        100.0 * m.saturated[1],
        m.mean_du[0],
        m.mean_du[1]
    )
}

/// 1×, 2× (within the bars, twice the bars), out, or div for each workspace case.
fn verdict(m: &Judged) -> &'static str {
    if m.diverged() {
        "**div**"
    } else if m.within(&BARS, 1.0) {
        "1×"
    } else if m.within(&BARS, 2.0) {
        "2×"
    } else {
        "out"
    }
}

fn workspace_cell(params: &ControllerParams) -> String {
    study::workspace()
        .iter()
        .map(|c| verdict(&study::run_workspace(c, params, Steps::Fixed(1e-3))))
        .collect::<Vec<_>>()
        .join(" / ")
}

fn study_cell(params: &ControllerParams, cases: &[study::Case]) -> String {
    let results = study::run_cases(cases, params, 2);
    let within = results.iter().filter(|m| m.within(&BARS, 2.0)).count();
    let diverged = results.iter().filter(|m| m.diverged()).count();
    format!(
        "{within} / {} within 2×, {diverged} diverged",
        results.len()
    )
}

/// The identifier refitted for its structure, as the default's weights were (fit.rs, 4000
/// states, seed 7, M and V ×1.49).
fn refit(p: &mut ControllerParams) {
    fit(&mut p.hodnn, &PlantParams::paper(), 4000, 7, 1.49, false);
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let stop: f64 = args
        .iter()
        .skip_while(|a| *a != "--stop")
        .nth(1)
        .map(|s| s.parse().expect("--stop SECONDS"))
        .unwrap_or(40.0);
    let study_runs: Option<usize> = args.iter().position(|a| a == "--study").map(|i| {
        args.get(i + 1)
            .and_then(|n| n.parse().ok())
            .unwrap_or(usize::MAX)
    });
    let cases = study_runs.map(|n| {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/figures/robustness.csv");
        let text = std::fs::read_to_string(path).expect("docs/figures/robustness.csv");
        let mut cases = study::read_csv(&text).expect("the study's draws");
        cases.truncate(n);
        cases
    });
    let rows: Vec<(&str, &str, &str, Change)> = vec![
        ("none (the default configuration)", "", "", |_| {}),
        (
            "D1",
            "a1o = a3o = 15, θh1, θh3, ĝ1, ĝ3 adaptive (from ĝ1 = ĝ3 = I: 0 is singular)",
            "4, 5, 7, 8",
            |p| {
                p.hodnn.identifier.a[0] = [15.0; 2];
                p.hodnn.identifier.a[2] = [15.0; 2];
                p.hodnn.adaptation.kinematic_rows = true;
            },
        ),
        ("D2", "a2o = a4o = 15", "5", |p| {
            p.hodnn.identifier.a[1] = [15.0; 2];
            p.hodnn.identifier.a[3] = [15.0; 2];
        }),
        (
            "D3",
            "θg2(0) = [[6, −5], [2, 20]] (and its cos θ2 terms 0), θg4(0) = diag(60, 70), θh4(0) = 0.5",
            "5",
            |p| {
                p.hodnn.identifier.theta_g[1] = [[6.0, -5.0], [2.0, 20.0]];
                p.hodnn.identifier.theta_g2c = [[0.0; 2]; 2];
                p.hodnn.identifier.theta_g2cc = [[0.0; 2]; 2];
                p.hodnn.identifier.theta_g[3] = [[60.0, 0.0], [0.0, 70.0]];
                p.hodnn.identifier.theta_h4 = [[0.5; 4]; 2];
            },
        ),
        ("D4", "logistic input scale κ = 1", "5", |p| {
            p.hodnn.identifier.kappa = [1.0; 4]
        }),
        (
            "D5",
            "observer (7) as printed: continuous, l = (113, 3332, 9220, 6000), η = 0.1",
            "7",
            |p| p.hodnn.observer.mode = ObserverMode::Continuous,
        ),
        ("D6", "c_i = 50", "8", |p| {
            p.hodnn.backstepping.c = [50.0; 4]
        }),
        ("D7", "smooth VSC on, K unbounded", "8, 9", |p| {
            p.hodnn.backstepping.vsc_enabled = true
        }),
        ("D8", "reference jerk unfiltered (τj = 0)", "8", |p| {
            p.hodnn.backstepping.reference_jerk_tau = 0.0
        }),
        ("D9", "σg = 0, leakage σθ", "9", |p| {
            p.hodnn.adaptation.sigma_g = 0.0;
            p.hodnn.adaptation.leak_to_initial = false;
        }),
        (
            "D11",
            "u from the corrected x̂(t), put out at t + h (no prediction)",
            "7, 8",
            |p| p.output_timing = OutputTiming::Delayed,
        ),
        ("D13", "no supervisor", "4, 7, 8", |p| {
            p.hodnn.supervisor.enabled = false
        }),
        (
            "D14",
            "tracking restart switched on (0.1 rad, the default before the design for the whole workspace)",
            "9",
            |p| p.hodnn.supervisor.error_limit = 0.1,
        ),
        ("D15", "no projection of θh", "9", |p| {
            p.hodnn.adaptation.theta_h_bound = 0.0
        }),
        ("D16", "adaptation while u is saturated", "9", |p| {
            p.hodnn.adaptation.pause_saturated = false
        }),
        (
            "D17",
            "reference limit switched on (2 rad, the default before the design for the whole workspace)",
            "IV",
            |p| p.reference.limit = 2.0,
        ),
        (
            "D19",
            "loop-gain governor switched on (the default before the design for the whole workspace)",
            "5, 8",
            |p| p.hodnn.governor.enabled = true,
        ),
        ("D20", "re-initialisation with rates 0", "7", |p| {
            p.hodnn.supervisor.reinit_rates = false
        }),
        (
            "D21",
            "no spring deflection: ĝ2 on ξ3, no k4, b4, β, γ (the identifier refitted)",
            "4, 5, 7",
            |p| {
                p.hodnn.identifier.spring_deflection = false;
                refit(p);
            },
        ),
        (
            "D22",
            "the Section IV inputs of the angles, ĝ2 = θg2·z2, no Coriolis terms (refitted)",
            "5",
            |p| {
                p.hodnn.identifier.periodic_regressors = false;
                refit(p);
            },
        ),
        (
            "D21 and D22",
            "the Section IV regressors (refitted)",
            "4, 5, 7",
            |p| {
                p.hodnn.identifier.spring_deflection = false;
                p.hodnn.identifier.periodic_regressors = false;
                refit(p);
            },
        ),
        (
            "D23",
            "extended state switched on (its pole at 20 /s)",
            "7, 8",
            |p| p.hodnn.observer.disturbance_pole = 20.0,
        ),
        ("D24", "no slew limit", "8", |p| p.u_slew_rate = 0.0),
        (
            "D25",
            "step 3's feedback bounded (b3 = 100 rad/s)",
            "8",
            |p| p.hodnn.backstepping.bound[2] = 100.0,
        ),
        (
            "D26",
            "no programme after a read ((8)'s u throughout)",
            "8",
            |p| p.edge.programme = false,
        ),
        (
            "D27",
            "no re-run from the edge read",
            "7",
            |p| p.edge.rerun = false,
        ),
        (
            "D28",
            "no read of the payload's edges (ĝ2 adapted as (9) has it; D26, D27 with it)",
            "5, 9",
            |p| p.edge.read = false,
        ),
        (
            "D28",
            "the read at every sample instant in steps of at most 1 ms, its threshold 600 (`edge.read_period` = 0)",
            "5, 9",
            |p| {
                p.edge.read_period = 0.0;
                p.edge.threshold = 600.0;
            },
        ),
        (
            "D29",
            "ξ of (4)–(5) integrated by classical RK4 (`identifier.integrator` = 0)",
            "4, 5",
            |p| p.hodnn.identifier.integrator = Stepper::Rk4,
        ),
        (
            "D30",
            "x̂ predicted by classical RK4 (`observer.predictor` = 0)",
            "7",
            |p| p.hodnn.observer.predictor = Stepper::Rk4,
        ),
        (
            "D31",
            "the Jacobian of Ĥ at every sample (`observer.jacobian_period` = 1)",
            "7",
            |p| p.hodnn.observer.jacobian_period = 1,
        ),
        (
            "C3",
            "the u of the previous sample in the model flow of (8) (`derivative_mode` = 0)",
            "8",
            |p| p.hodnn.backstepping.derivative_mode = DerivativeMode::ModelFlowPrevU,
        ),
        (
            "C3",
            "the Jacobian of that Newton step at every sample (`newton_period` = 1)",
            "8",
            |p| p.hodnn.backstepping.newton_period = 1,
        ),
    ];
    let write = args.iter().any(|a| a == "--write");
    let study_head = match &cases {
        Some(c) => format!(" robustness study ({} runs of seed 2026) |", c.len()),
        None => String::new(),
    };
    let mut table = format!(
        "| reverted | paper value | eq. | arctan ×0.01 | arctan as printed | workspace: step (3, −3) / square ±3 rad / two turns / sine |{study_head}\n|---|---|---|---|---|---|{}\n",
        if cases.is_some() { "---|" } else { "" }
    );
    for (name, paper, eq, change) in &rows {
        let a = run(*change, 0.01, stop, [0.0; 2]);
        let b = run(*change, 1.0, stop, [0.0; 2]);
        let mut params = ControllerParams::default_configuration();
        change(&mut params);
        let study = match &cases {
            Some(c) => format!(" {} |", study_cell(&params, c)),
            None => String::new(),
        };
        let _ = writeln!(
            table,
            "| {name} | {paper} | {eq} | {} | {} | {} |{study}",
            cell(&a),
            cell(&b),
            workspace_cell(&params)
        );
        eprintln!("{name} done");
    }
    // D10 and D18 change nothing when the arm starts at θ = 0: measured from θ(0) = (0.1, −0.2)
    // (the motors aligned with the links).
    let start = [0.1, -0.2];
    let on = run(|_| {}, 0.01, stop, start);
    for (name, paper, eq, change) in [
        (
            "D10",
            "x̂(0) = 0",
            "7",
            (|p| p.hodnn.observer.init_from_y = false) as Change,
        ),
        ("D18", "θd(0) = 0", "IV", |p| {
            p.reference.init_from_y = false
        }),
    ] {
        let off = run(change, 0.01, stop, start);
        let _ = writeln!(
            table,
            "| {name} | {paper} (arm starting at θ = (0.1, −0.2) rad) | {eq} | {} (default, from θ = (0.1, −0.2): {}) | | |{}",
            cell(&off),
            cell(&on),
            if cases.is_some() { " |" } else { "" }
        );
    }
    println!("Fig. 3 scenario, {stop} s. Each cell: RMS e1 / e2 (rad); max |e| after 2 s (rad); samples at ±u_max; mean |u_k − u_(k−1)| (N·m)\n");
    print!("{table}");
    if write {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/paper-notes.md");
        let text = std::fs::read_to_string(path).expect("docs/paper-notes.md");
        let (begin, end) = ("<!-- ablation: begin -->\n", "<!-- ablation: end -->");
        let (head, rest) = text.split_once(begin).expect("the begin marker");
        let (_, tail) = rest.split_once(end).expect("the end marker");
        std::fs::write(path, format!("{head}{begin}{table}{end}{tail}")).expect("written");
        println!("\nwrote {path}");
    }
}
