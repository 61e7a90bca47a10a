//! The measurement behind each deviation from Section IV (docs/paper-notes.md): the default
//! configuration with that one deviation reverted to the paper, on the Fig. 3 scenario (40 s,
//! deadzone, backlash, noise, payload x3 windows), for both readings of the arctan term.
//! Plain Rust closed loop (crates/closed-loop/src/closed_loop.rs), the master order of the FMU masters.
//!
//! cargo run --release --example ablation [-- --stop 40] [--write]
//!
//! With `--write`, the table replaces the one between the markers `<!-- ablation: begin -->`
//! and `<!-- ablation: end -->` of docs/paper-notes.md.

use flexible_joint_controller::observer::ObserverMode;
use flexible_joint_controller::{ControllerParams, OutputTiming, SampledController};
use flexible_joint_loop::closed_loop::{simulate, Judged};
use flexible_joint_plant::{Plant, PlantParams};
use std::fmt::Write as _;

type Revert = fn(&mut ControllerParams);

fn run(revert: Revert, atan_gain: f64, stop: f64, start: [f64; 2]) -> Judged {
    let mut pp = PlantParams::paper();
    pp.disturbance.atan_gain = atan_gain;
    pp.initial_state[0] = start[0];
    pp.initial_state[1] = start[1];
    let mut plant = Plant::new(pp);
    let mut cp = ControllerParams::default_configuration();
    revert(&mut cp);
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

fn main() {
    let stop: f64 = std::env::args()
        .skip_while(|a| a != "--stop")
        .nth(1)
        .map(|s| s.parse().expect("--stop SECONDS"))
        .unwrap_or(40.0);
    let rows: Vec<(&str, &str, &str, Revert)> = vec![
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
            "θg2(0) = [[6, −5], [2, 20]], θg4(0) = diag(60, 70), θh4(0) = 0.5",
            "5",
            |p| {
                p.hodnn.identifier.theta_g[1] = [[6.0, -5.0], [2.0, 20.0]];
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
        (
            "D13",
            "no supervisor (nor the tracking restart)",
            "4, 7, 8",
            |p| p.hodnn.supervisor.enabled = false,
        ),
        ("D14", "no tracking restart", "9", |p| {
            p.hodnn.supervisor.error_limit = 0.0
        }),
        ("D15", "no projection of θh", "9", |p| {
            p.hodnn.adaptation.theta_h_bound = 0.0
        }),
        ("D16", "adaptation while u is saturated", "9", |p| {
            p.hodnn.adaptation.pause_saturated = false
        }),
        ("D17", "no reference limit", "IV", |p| {
            p.reference.limit = 0.0
        }),
        ("D19", "no loop-gain governor", "5, 8", |p| {
            p.hodnn.governor.enabled = false
        }),
        ("D20", "re-initialisation with rates 0", "7", |p| {
            p.hodnn.supervisor.reinit_rates = false
        }),
    ];
    let write = std::env::args().any(|a| a == "--write");
    let mut table = String::from(
        "| reverted | paper value | eq. | arctan ×0.01 | arctan as printed |\n|---|---|---|---|---|\n",
    );
    for (name, paper, eq, revert) in &rows {
        let a = run(*revert, 0.01, stop, [0.0; 2]);
        let b = run(*revert, 1.0, stop, [0.0; 2]);
        let _ = writeln!(
            table,
            "| {name} | {paper} | {eq} | {} | {} |",
            cell(&a),
            cell(&b)
        );
    }
    // D10 and D18 change nothing when the arm starts at θ = 0: measured from θ(0) = (0.1, −0.2).
    let start = [0.1, -0.2];
    let on = run(|_| {}, 0.01, stop, start);
    for (name, paper, eq, revert) in [
        (
            "D10",
            "x̂(0) = 0",
            "7",
            (|p| p.hodnn.observer.init_from_y = false) as Revert,
        ),
        ("D18", "θd(0) = 0", "IV", |p| {
            p.reference.init_from_y = false
        }),
    ] {
        let off = run(revert, 0.01, stop, start);
        let _ = writeln!(
            table,
            "| {name} | {paper} (arm starting at θ = (0.1, −0.2) rad) | {eq} | {} (default, from θ = (0.1, −0.2): {}) | |",
            cell(&off),
            cell(&on)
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
