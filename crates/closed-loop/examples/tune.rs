//! A scratch harness for tuning (not part of the deliverable): runs named scenarios of the plain
//! Rust loop with any communication step and an external command, judged by the yardstick.
//!
//! cargo run --release -p flexible-joint-loop --example tune -- SCENARIO... [--trace T0:T1]

#[path = "tune/mpc.rs"]
mod mpc;
#[path = "tune/wread.rs"]
mod wread;

use flexible_joint_common::rng::SplitMix64;
use flexible_joint_controller::reference::ReferenceSource;
use flexible_joint_controller::{ControllerParams, Measurement, SampledController};
use flexible_joint_loop::closed_loop::{reference_spec, Judged, BARS};
use flexible_joint_loop::study;
use flexible_joint_plant::{Plant, PlantParams};
use flexible_joint_yardstick::{Figures, UserReference};

type Command = Box<dyn Fn(f64) -> [f64; 2]>;

#[derive(Clone, Copy)]
enum Steps {
    Fixed(f64),
    Random(f64, f64, u64),
}

struct Scenario {
    plant: PlantParams,
    controller: ControllerParams,
    stop: f64,
    since: f64,
    steps: Steps,
    command: Option<Command>,
}

fn knob(name: &str) -> Option<String> {
    std::env::var(name).ok()
}

/// The number of the knob `name`, `default` without it.
fn number(name: &str, default: f64) -> f64 {
    knob(name).map_or(default, |v| v.parse().unwrap())
}

/// T0:T1.
fn interval(v: &str) -> (f64, f64) {
    let (a, b) = v.split_once(':').unwrap();
    (a.parse().unwrap(), b.parse().unwrap())
}

fn knobs(c: &mut ControllerParams) {
    // Overrides from the environment, for quick experiments: CSET="a=1;b=2" by the struct path.
    if let Some(s) = knob("CSET") {
        for kv in s.split(';').filter(|s| !s.is_empty()) {
            let (k, v) = kv.split_once('=').expect("k=v");
            let f = |i: usize| -> f64 { v.split(',').nth(i).unwrap().parse().unwrap() };
            let b = v == "true" || v == "1";
            let h = &mut c.hodnn;
            match k {
                "c" => h.backstepping.c = [f(0), f(1), f(2), f(3)],
                "poles" => h.observer.poles = [f(0), f(1), f(2), f(3)],
                "gov" => h.governor.enabled = b,
                "err" => h.supervisor.error_limit = f(0),
                "limit" => c.reference.limit = f(0),
                "gamma_h" => h.adaptation.gamma_h = f(0),
                "sigma_h" => h.adaptation.sigma_h = f(0),
                "gamma_g" => h.adaptation.gamma_g = f(0),
                "sigma_g" => h.adaptation.sigma_g = f(0),
                "jerk" => h.backstepping.reference_jerk_tau = f(0),
                "ufilt" => h.u_filter_tau = f(0),
                "jac" => h.observer.jacobian_step = f(0),
                "newton" => h.backstepping.newton_period = f(0) as u64,
                "jacp" => h.observer.jacobian_period = f(0) as u64,
                "cross" => {
                    h.backstepping.cross_term = match f(0) as i32 {
                        0 => flexible_joint_controller::backstepping::CrossTerm::PaperBound,
                        1 => flexible_joint_controller::backstepping::CrossTerm::ModelTranspose,
                        _ => flexible_joint_controller::backstepping::CrossTerm::None,
                    }
                }
                "pscale" => h.observer.poles = h.observer.poles.map(|p| p * f(0)),
                "deriv" => {
                    h.backstepping.derivative_mode = if f(0) > 0.5 {
                        flexible_joint_controller::backstepping::DerivativeMode::ModelFlowSolve
                    } else {
                        flexible_joint_controller::backstepping::DerivativeMode::ModelFlowPrevU
                    }
                }
                "poles_abs" => h.observer.poles = [f(0), f(1), f(2), f(3)],
                "slew" => c.u_slew_rate = f(0),
                "edge" => c.edge.read = b,
                "edge_rerun" => c.edge.rerun = b,
                "edge_programme" => c.edge.programme = b,
                "edge_abort" => c.edge.programme_abort = f(0),
                "edge_threshold" => c.edge.threshold = f(0),
                "read_period" => c.edge.read_period = f(0),
                "bound" => h.backstepping.bound = [f(0), f(1), f(2), f(3)],
                "umax" => c.u_max = f(0),
                "dpole" => h.observer.disturbance_pole = f(0),
                "spring" => h.identifier.spring_deflection = b,
                "periodic" => h.identifier.periodic_regressors = b,
                "fit" => {
                    // fit=PAYLOAD[,FIT_H]: refit the identifier for its structure.
                    let fit_h = v.split(',').nth(1).is_some_and(|x| x == "1");
                    let r = flexible_joint_loop::fit::fit(
                        h,
                        &PlantParams::paper(),
                        4000,
                        7,
                        f(0),
                        fit_h,
                    );
                    if knob("SHOWFIT").is_some() {
                        eprintln!(
                            "fit residuals {:?}\n{:?}",
                            r.relative_residual, h.identifier
                        );
                    }
                }
                _ => panic!("unknown knob {k}"),
            }
        }
    }
}

fn base(atan: f64) -> (PlantParams, ControllerParams) {
    let mut p = PlantParams::paper();
    p.disturbance.atan_gain = atan;
    let mut c = ControllerParams::default_configuration();
    // The harness's own reads and programme (its knobs) stand in for the product's.
    if ["WREAD", "MPC", "ORACLE", "READ", "INNOV", "REPLAY"]
        .iter()
        .any(|k| knob(k).is_some())
    {
        c.edge.read = false;
    }
    knobs(&mut c);
    (p, c)
}

fn scenario(name: &str) -> Scenario {
    let (plant, controller) = base(0.01);
    let (head, tail) = name.split_once('@').unwrap_or((name, ""));
    let steps = match tail {
        "" => Steps::Fixed(1e-3),
        "r" => Steps::Random(5e-4, 2e-3, 1),
        t => Steps::Fixed(t.parse::<f64>().unwrap() * 1e-3),
    };
    let mut s = Scenario {
        plant,
        controller,
        stop: 40.0,
        since: 0.0,
        steps,
        command: None,
    };
    let external = |s: &mut Scenario, stop: f64, since: f64, f: Command| {
        s.controller.reference.source = ReferenceSource::External;
        s.stop = stop;
        s.since = since;
        s.command = Some(f);
    };
    if let Some(v) = knob("PAYLOAD") {
        s.plant.payload.factor = v.parse().unwrap();
    }
    if let Some(v) = knob("NOISESEED") {
        s.plant.noise.seed = v.parse().unwrap();
    }
    if let Some(v) = knob("ATAN") {
        s.plant.disturbance.atan_gain = v.parse().unwrap();
    }
    match head {
        "headline" => {}
        "printed" => s.plant.disturbance.atan_gain = 1.0,
        "sq24" => {
            s.controller.reference.amplitude = 24.0;
            s.stop = 42.0;
            s.since = 32.0;
        }
        "step3" => external(&mut s, 20.0, 10.0, Box::new(study::step_3)),
        h if h.starts_with("step") => {
            let a: f64 = h[4..].parse().unwrap();
            external(&mut s, 20.0, 10.0, Box::new(move |_| [a, -a]))
        }
        "ramp" => external(&mut s, 32.0, 22.0, Box::new(study::two_turns)),
        "sine" => external(&mut s, 30.0, 20.0, Box::new(study::sine_then_zero)),
        _ => panic!("unknown scenario {head}"),
    }
    s
}

/// A line of a --cases file of fmu-cosim (the robustness study's draws).
fn case_line(line: &str) -> Scenario {
    let (plant, controller) = base(0.01);
    let mut s = Scenario {
        plant,
        controller,
        stop: 40.0,
        since: 0.0,
        steps: Steps::Fixed(1e-3),
        command: None,
    };
    let w: Vec<&str> = line.split_whitespace().collect();
    let mut step = String::new();
    let mut seed = 1u64;
    let mut i = 0;
    while i < w.len() {
        match w[i] {
            "--order" => {}
            "--step" => step = w[i + 1].to_string(),
            "--step-seed" => seed = w[i + 1].parse().unwrap(),
            "--set" => {
                let (k, v) = w[i + 1].split_once('=').unwrap();
                let x: f64 = v.parse().unwrap();
                match k {
                    "controller.reference.amplitude" => s.controller.reference.amplitude = x,
                    "controller.reference.period" => s.controller.reference.period = x,
                    k => {
                        let name = k.strip_prefix("plant.");
                        let known = name.is_some_and(|n| study::set_plant(&mut s.plant, n, x));
                        assert!(known, "unknown --set {k}");
                    }
                }
            }
            o => panic!("unknown option {o}"),
        }
        i += 2;
    }
    s.steps = match step.split_once(':') {
        Some((a, b)) => Steps::Random(a.parse().unwrap(), b.parse().unwrap(), seed),
        None => Steps::Fixed(step.parse().unwrap()),
    };
    s
}

/// Every line of a cases file on two threads: the counts and the runs outside.
fn study(file: &str, verbose: bool) {
    let text = std::fs::read_to_string(file).unwrap();
    let lines: Vec<String> = text.lines().map(String::from).collect();
    let limit: usize = knob("LIMIT").map_or(lines.len(), |v| v.parse().unwrap());
    let lines = &lines[..limit.min(lines.len())];
    let threads: usize = knob("THREADS").map_or(2, |v| v.parse().unwrap());
    let results: Vec<(usize, (Judged, Extra))> = std::thread::scope(|sc| {
        let handles: Vec<_> = (0..threads)
            .map(|k| {
                sc.spawn(move || {
                    (k..lines.len())
                        .step_by(threads)
                        .map(|i| (i, run_x(&case_line(&lines[i]), None)))
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        let mut all: Vec<_> = handles
            .into_iter()
            .flat_map(|h| h.join().unwrap())
            .collect();
        all.sort_by_key(|r| r.0);
        all
    });
    let (mut w1, mut w2, mut div, mut moved) = (0, 0, 0, 0);
    let mut why = [0usize; 5];
    let (mut se, mut st, mut s0, mut runs_edge_only) = (0, 0, 0, 0);
    for (i, (m, x)) in &results {
        se += x.sat_edge;
        st += x.sat_total;
        s0 += x.sat_start;
        if x.sat_total > 0 && x.sat_total == x.sat_edge {
            runs_edge_only += 1;
        }
        w1 += m.within(&BARS, 1.0) as usize;
        w2 += m.within(&BARS, 2.0) as usize;
        div += m.diverged() as usize;
        moved += m.reference_moved() as usize;
        if !m.within(&BARS, 2.0) {
            let mx = |a: [f64; 2]| a[0].max(a[1]);
            why[0] += (mx(m.saturated) > 0.0) as usize;
            why[1] += (mx(m.du_per_ms) > 0.04) as usize;
            why[2] += (mx(m.rms) > 0.01) as usize;
            why[3] += (mx(m.max_after_settle) > 0.04) as usize;
            why[4] += m.reference_moved() as usize;
            if verbose {
                show(&format!("run {i}"), m);
                println!("    {x:?}");
            }
        }
    }
    println!("saturated points {st}, within 0.1 s after a payload edge {se}, before 2 s {s0}; runs saturated only there {runs_edge_only}");
    println!(
        "{} runs: within bars {w1}, within 2x {w2}, diverged {div}, moved {moved}; outside by sat {} du {} rms {} max {} moved {}",
        results.len(),
        why[0],
        why[1],
        why[2],
        why[3],
        why[4]
    );
}

/// The loop of fmu-cosim (Gauss-Seidel; the controller's outputs depend on no input of the
/// same instant), any steps, an external command held over each step.
fn run(s: &Scenario, trace: Option<(f64, f64)>) -> Judged {
    run_x(s, trace).0
}

#[derive(Default, Clone, Copy, Debug)]
struct Extra {
    sat_total: u32,
    sat_edge: u32,
    sat_start: u32,
}

fn run_x(s: &Scenario, trace: Option<(f64, f64)>) -> (Judged, Extra) {
    let mut extra = Extra::default();
    let oracle = knob("ORACLE").is_some();
    // ORACLE_DELAY=S: the oracle tells the payload of S seconds ago (how fast it must be read).
    let late: f64 = number("ORACLE_DELAY", 0.0);
    let base_fit: f64 = knob("ORACLE").map_or(1.3, |v| v.parse().unwrap_or(1.3));
    // FITTRUE=1: the identifier fitted to the run's own plant (its constants, the fit's payload
    // ×1.49 of D2) instead of Section IV's: what a perfect identification of the ±30 % buys.
    let mut controller = s.controller.clone();
    if knob("FITTRUE").is_some() {
        let mut p = s.plant.clone();
        p.payload.enabled = false;
        flexible_joint_loop::fit::fit(&mut controller.hodnn, &p, 4000, 7, 1.49, false);
    }
    // ĝ2 (and its periodic weights) of the fit times f.
    let fit_id = controller.hodnn.identifier.clone();
    let told_g2 = |id: &mut flexible_joint_controller::identifier::Identifier, f: f64| {
        flexible_joint_controller::sampled::set_g2_factor(id, &fit_id, f)
    };
    let mut last_scale = 1.0;
    let mut edge = -1.0;
    // ORACLE_TAU=S: the told factor reaches the payload's through a first-order lag of S seconds.
    let tau: f64 = number("ORACLE_TAU", 0.0);
    let mut told = f64::NAN;
    // READ=BASE: instead of the oracle, the payload read from y alone (`EdgeRead`).
    let read = knob("READ").map(|v| v.parse::<f64>().unwrap());
    let mut reader = EdgeRead::from_knobs();
    let read_log = knob("READ_LOG").is_some();
    // EDGE_GAIN=F1,F2,F3,F4,S: the gains c_i times F_i for S seconds after each payload edge (the
    // plant's own edges: an oracle of when, for what transient gains would buy).
    let edge_gain: Option<Vec<f64>> =
        knob("EDGE_GAIN").map(|v| v.split(',').map(|x| x.parse().unwrap()).collect());
    let c_base = s.controller.hodnn.backstepping.c;
    // INNOV=BASE: the payload read from the observer's innovation instead (`InnovationRead`).
    let innov = knob("INNOV").map(|v| v.parse::<f64>().unwrap());
    let mut innov_read = InnovationRead::from_knobs();
    // WREAD_REVERT=1: the payload read holds for the MPC's time only, then ĝ2 is the fit's again
    // (the default's compromise, also before any read).
    let revert = knob("WREAD_REVERT").is_some();
    let mut s_hat = 1.0;
    // MPC=T: for T s after each of the plant's payload edges, the u of `mpc::EdgeMpc` in place of
    // (8)'s (the oracle of when; ORACLE for what).
    let mpc_for: f64 = number("MPC", 0.0);
    let mut edge_mpc = mpc::EdgeMpc::from_knobs(number);
    let mpc_log = knob("MPC_LOG").is_some();
    // MPC_GUARD=E: the programme hands back to (8) on its error, not its clock: past MPC's T it
    // keeps the arm, solved at every sample, while max |y − r| > E rad, up to MPC_GUARD_MAX s
    // after its start.
    let guard_e = number("MPC_GUARD", 0.0);
    let guard_max = number("MPC_GUARD_MAX", 2.0);
    let guard_ltv = knob("MPC_GUARD_LTV").is_some();
    let mut guard_on = false;
    // MPC_ABORT=E: the programme gives the arm back to (8) at once when max |y − r| > E rad
    // (a programme whose error grows is failing; (8) then has the arm before it is lost).
    let abort_e = number("MPC_ABORT", 0.0);
    let mut aborted_at = -1.0f64;
    let mut aborts = 0u64;
    let mut guard_samples = 0u64;
    // REPLAY=1 (with ORACLE_DELAY): when the payload is told, the controller is put back to its
    // state at the edge and re-run over the samples since with the payload told (the torques it
    // put out kept): what a read that finds the edge's time afterwards can give the observer.
    // WREAD=BASE: the payload read over a window (`wread::WindowRead`), the controller re-run
    // from the edge it finds with the payload read, and the MPC started there.
    let wread_base = knob("WREAD").map(|v| v.parse::<f64>().unwrap());
    let mut wr = wread::WindowRead::from_knobs(number);
    let mut window: std::collections::VecDeque<wread::Sample> = Default::default();
    // WREAD_INC=1: the product's incremental read (`edge_read::EdgeRead`, D28) instead, in the
    // harness's loop (its threshold WREAD_K, 300 unless set).
    let inc_on = knob("WREAD_INC").is_some();
    let mut inc = flexible_joint_controller::edge_read::EdgeRead::new(&controller.hodnn.identifier);
    let inc_rule = wread::rule_from_knobs(number, 300.0);
    let mut mpc_start = -1.0f64;
    let replay = knob("REPLAY").is_some() || wread_base.is_some();
    if revert {
        s_hat = wread_base.unwrap_or(1.0);
    }
    // ORACLE_ERR=E: the told payload (1 + E) times the true one (a read that far off).
    let oracle_err = number("ORACLE_ERR", 0.0);
    // WREAD_DRY=1: log the reads, act on none. WREAD_RATIO=1: the read taken as a ratio of
    // inertias across the edge, the edge either picking a payload up onto the bare arm (ratio
    // > 1: the payload is the ratio) or releasing it (the bare arm).
    let dry = knob("WREAD_DRY").is_some();
    let ratio_mode = knob("WREAD_RATIO").is_some();
    let mut ring: std::collections::VecDeque<(f64, f64, Measurement, SampledController, [f64; 2])> =
        Default::default();
    let mut replayed = -1.0;
    // CMD_EPS=E: the command times (1 + E) (a last-bit change of it).
    let cmd_eps = number("CMD_EPS", 0.0);
    let mut plant = Plant::new(s.plant.clone());
    let mut c = SampledController::new(controller.clone());
    let mut figures = Figures::new(c.params.u_max).since(s.since);
    let y0 = *plant.state();
    let mut reference =
        UserReference::new(reference_spec(&c.params.reference), 0.0, [y0[0], y0[1]]);
    let mut rng = match s.steps {
        Steps::Random(_, _, seed) => SplitMix64::new(seed),
        _ => SplitMix64::new(0),
    };
    let mut t = 0.0;
    let mut k = 0u64;
    loop {
        let x = *plant.state();
        let y = [x[0], x[1]];
        let command = s
            .command
            .as_ref()
            .map_or([0.0; 2], |f| f(t).map(|v| v * (1.0 + cmd_eps)));
        let u = c.state.output;
        let r = reference.at(t);
        reference.hold(command);
        let scale = plant.params.payload.scale(t);
        if scale != last_scale {
            edge = t;
            last_scale = scale;
        }
        if u.iter().any(|v| v.abs() >= c.params.u_max) {
            extra.sat_total += 1;
            if edge >= 0.0 && t - edge < 0.1 {
                extra.sat_edge += 1;
            }
            if t < 2.0 {
                extra.sat_start += 1;
            }
        }
        figures.add(t, y, u, c.state.theta_d, r);
        if let Some((a, b)) = trace {
            if t >= a && t <= b {
                let h = &c.state.hodnn;
                println!(
                    "{t:.4} e {:+.5} {:+.5} u {:+8.3} {:+8.3} w {:+7.3} {:+7.3} xh {:.3?} x {:.3?} lam {:.2?}",
                    y[0] - r[0],
                    y[1] - r[1],
                    u[0],
                    u[1],
                    h.w_hat[0],
                    h.w_hat[1],
                    h.x_hat.as_slice(),
                    x.as_slice(),
                    h.governor.factor
                );
            }
        }
        if s.stop - t <= 1e-12 * s.stop.max(1.0) {
            break;
        }
        let h = match s.steps {
            Steps::Fixed(h) => h,
            Steps::Random(lo, hi, _) => lo + (hi - lo) * rng.uniform(),
        };
        let h = if t + h > s.stop - 1e-9 { s.stop - t } else { h };
        if let Some(base) = read {
            if let Some(r) = reader.push(t, y, |t1| plant.params.payload.scale(t1)) {
                s_hat = payload_of(r);
                if read_log {
                    log_read(t, r, s_hat, plant.params.payload.scale(t), edge);
                }
            }
            let f = base / s_hat;
            told_g2(&mut c.state.hodnn.identifier, f);
        }
        if oracle {
            let target = base_fit / (plant.params.payload.scale(t - late) * (1.0 + oracle_err));
            told = if told.is_nan() || tau <= 0.0 {
                target
            } else {
                told + (target - told) * (1.0 - flexible_joint_common::math::exp(-h / tau))
            };
            let f = told;
            told_g2(&mut c.state.hodnn.identifier, f);
        }
        if let Some(g) = &edge_gain {
            let on = edge >= 0.0 && t - edge < g[4];
            let gains = &mut c.state.hodnn.params.backstepping.c;
            for i in 0..4 {
                gains[i] = if on { c_base[i] * g[i] } else { c_base[i] };
            }
        }
        if replay {
            // The controller put back to its state at `from` and re-run to now, ĝ2's factor
            // given by `factor` at each step, the torques it put out kept.
            let rerun = |ring: &std::collections::VecDeque<(
                f64,
                f64,
                Measurement,
                SampledController,
                [f64; 2],
            )>,
                         from: f64,
                         factor: &dyn Fn(f64) -> f64|
             -> Option<SampledController> {
                let i = ring.iter().position(|r| r.0 >= from - 1e-12)?;
                let mut cc = ring[i].3.clone();
                for r in ring.iter().skip(i) {
                    told_g2(&mut cc.state.hodnn.identifier, factor(r.0));
                    let _ = cc.advance(r.0, r.1, &r.2);
                    cc.state.output = r.4;
                    cc.state.hodnn.hold(r.4);
                }
                Some(cc)
            };
            if oracle && edge >= 0.0 && t - late >= edge && replayed != edge {
                replayed = edge;
                let payload = &plant.params.payload;
                let told_at = |t1: f64| base_fit / (payload.scale(t1) * (1.0 + oracle_err));
                if let Some(mut cc) = rerun(&ring, edge, &told_at) {
                    told_g2(&mut cc.state.hodnn.identifier, told);
                    c = cc;
                }
            }
            if let Some(base) = wread_base {
                if c.state.correction_due {
                    window.push_back(wread::Sample {
                        t,
                        y,
                        x_hat: c.state.hodnn.x_hat,
                        u,
                    });
                    while window.len() > 8
                        && window.front().is_some_and(|w| w.t < t - wr.window - 1e-9)
                    {
                        window.pop_front();
                    }
                    let f_now = base / s_hat;
                    let model = |f: f64| {
                        let mut id = c.state.hodnn.identifier.clone();
                        told_g2(&mut id, f);
                        id
                    };
                    let w: Vec<wread::Sample> = window.iter().copied().collect();
                    let read = if inc_on {
                        let sample = *window.back().unwrap();
                        inc.push(sample, f_now, &inc_rule, |id, f| *id = model(f))
                    } else {
                        wr.test(&w, f_now, model)
                    };
                    if let (true, Some((t_on, f_star))) = (dry, read) {
                        eprintln!(
                            "DRY {t:.4} onset {t_on:.4} f* {f_star:.3} s* {:.3} true {}",
                            base / f_star,
                            plant.params.payload.scale(t)
                        );
                    }
                    let read = if ratio_mode {
                        read.and_then(|(t_on, f_star)| {
                            let r = f_now / f_star;
                            let s_new = if r > 1.0 { r } else { 1.0 };
                            (r > 0.2 && r < 5.0).then_some((t_on, base / s_new))
                        })
                    } else {
                        read.filter(|r| r.1 >= base / 5.0 && r.1 <= base / 0.8)
                    };
                    if let (false, Some((t_on, f_star))) = (dry, read) {
                        let s_new = base / f_star;
                        if read_log {
                            log_read(t, 1.0 / s_new, s_new, plant.params.payload.scale(t), edge);
                        }
                        s_hat = s_new;
                        if let Some(mut cc) = rerun(&ring, t_on, &|_| f_star) {
                            told_g2(&mut cc.state.hodnn.identifier, f_star);
                            c = cc;
                        }
                        mpc_start = t;
                        window.clear();
                        inc.clear();
                    }
                    if revert && mpc_start >= 0.0 && t - mpc_start >= mpc_for && !guard_on {
                        s_hat = base;
                        mpc_start = -1.0;
                    }
                    told_g2(&mut c.state.hodnn.identifier, base / s_hat);
                }
            }
            ring.push_back((t, h, Measurement { y, command }, c.clone(), [0.0; 2]));
            while ring
                .front()
                .is_some_and(|r| r.0 < t - late.max(wr.window) - 0.05)
            {
                ring.pop_front();
            }
        }
        let sampled_before = c.state.next_sample;
        let reads_before = c.edge_counts()[0];
        if c.advance(t, h, &Measurement { y, command }).is_err() {
            return (figures.judged(false), extra);
        }
        if read_log && c.edge_counts()[0] != reads_before {
            let e = c.edge_state();
            eprintln!(
                "PRODUCT READ t {t:.4} payload {:.3} true {} last edge {edge:.4}",
                e.payload,
                plant.params.payload.scale(t)
            );
        }
        if mpc_for > 0.0 && c.state.next_sample != sampled_before {
            let t1 = t + h;
            let e0 = if wread_base.is_some() {
                mpc_start
            } else {
                edge + late
            };
            let err = (y[0] - r[0]).abs().max((y[1] - r[1]).abs());
            let mut on_clock = e0 >= 0.0 && t1 - e0 < mpc_for && t1 >= e0 && aborted_at != e0;
            if on_clock && abort_e > 0.0 && err > abort_e {
                aborted_at = e0;
                aborts += 1;
                on_clock = false;
            }
            let was_on = guard_on || (e0 >= 0.0 && t - e0 < mpc_for && t >= e0);
            guard_on = !on_clock
                && guard_e > 0.0
                && was_on
                && e0 >= 0.0
                && t1 - e0 < guard_max
                && err > guard_e;
            if guard_on {
                guard_samples += 1;
            }
            if on_clock || guard_on {
                let n = edge_mpc.n;
                let d = edge_mpc.dt;
                let mut fut = reference.clone();
                let p: Vec<[f64; 2]> = (0..=n + 1).map(|k| fut.at(t1 + k as f64 * d)).collect();
                let refs: Vec<[f64; 4]> = (0..=n)
                    .map(|k| {
                        let (a, b) = if k == 0 { (0, 1) } else { (k - 1, k + 1) };
                        let dd = (b - a) as f64 * d;
                        [
                            p[k][0],
                            p[k][1],
                            (p[b][0] - p[a][0]) / dd,
                            (p[b][1] - p[a][1]) / dd,
                        ]
                    })
                    .collect();
                let hs = &c.state.hodnn;
                let w = [hs.w_hat[0], hs.w_hat[1]];
                let lti = edge_mpc.lti;
                if guard_on && guard_ltv {
                    edge_mpc.lti = false;
                }
                let planned = if guard_on { None } else { edge_mpc.planned(t1) };
                let um = match planned {
                    Some(um) => um,
                    None => {
                        let clock = std::time::Instant::now();
                        let um = edge_mpc.solve(&hs.identifier, t1, &hs.x_hat, u, w, &refs);
                        edge_mpc.nanos += clock.elapsed().as_nanos();
                        um
                    }
                };
                edge_mpc.lti = lti;
                if mpc_log {
                    eprintln!(
                        "MPC {t1:.4} law {:+.3} {:+.3} mpc {:+.3} {:+.3}",
                        c.state.output[0], c.state.output[1], um[0], um[1]
                    );
                }
                c.state.output = um;
                c.state.hodnn.hold(um);
            } else {
                edge_mpc.reset();
            }
        }
        if let Some(base) = innov {
            if c.state.next_sample != sampled_before {
                if let Some(r) = innov_read.sample(t, y) {
                    s_hat = payload_of(r);
                    if read_log {
                        log_read(t, r, s_hat, plant.params.payload.scale(t), edge);
                    }
                }
            }
            let f = base / s_hat;
            told_g2(&mut c.state.hodnn.identifier, f);
            if c.state.next_sample != sampled_before {
                innov_read.store(t, h, &c.state.hodnn);
            }
        }
        if replay {
            ring.back_mut().unwrap().4 = c.state.output;
        }
        plant.set_input(u);
        if plant.step(h).is_err() {
            return (figures.judged(false), extra);
        }
        k += 1;
        t = match s.steps {
            Steps::Fixed(h0) if t + h < s.stop - 1e-9 => k as f64 * h0,
            _ => t + h,
        };
    }
    if trace.is_some() {
        eprintln!(
            "product edge: reads, re-runs, solves, aborts {:?}; supervisor actions {} (last {:?})",
            c.edge_counts(),
            c.state.supervisor_actions,
            c.state.supervisor_last_time
        );
    }
    if mpc_for > 0.0 && trace.is_some() {
        eprintln!(
            "MPC solves {}, mean {:.1} µs, guard samples {guard_samples}, aborts {aborts}",
            edge_mpc.solves,
            edge_mpc.nanos as f64 / edge_mpc.solves.max(1) as f64 / 1e3
        );
    }
    (figures.judged(true), extra)
}

/// The payload a read ratio r of ÿ means, the windows alternating: r > 1 the arm's own inertia,
/// r < 1 a payload of 1/r.
fn payload_of(r: f64) -> f64 {
    if r > 1.0 {
        1.0
    } else {
        1.0 / r
    }
}

/// One line per read (READ_LOG): whether it came within 30 ms of an edge and was within 25 %.
fn log_read(t: f64, r: f64, s_hat: f64, true_s: f64, edge: f64) {
    let near = edge >= 0.0 && t - edge < 0.03;
    let right = (s_hat - true_s).abs() < 0.25 * true_s;
    eprintln!(
        "READ t {t:.4} r {r:.3} s_hat {s_hat:.3} true {true_s:.3} edge_near {near} right {right}"
    );
}

/// A read of the payload from the link angles alone (a prototype; READ=BASE): second differences
/// of y give ÿ; a payload edge multiplies the ÿ of the spring's torque by a ratio r common to both
/// joints (M and V scale together, the torque is continuous). Against a line fitted to the four
/// second differences before it, two samples skipped (they may straddle the edge), the two after
/// must lie on r times the line, off it by more than the line's scatter. With the payload windows
/// alternating, r > 1 reads the arm's own inertia and r < 1 a payload of 1/r.
struct EdgeRead {
    ys: std::collections::VecDeque<(f64, [f64; 2])>,
    acc: std::collections::VecDeque<(f64, [f64; 2])>,
    holdoff: u32,
    /// READ_REL: the relative tolerance of the samples after on r times the line.
    rel: f64,
    /// READ_AMIN: the least ÿ (rad/s²) of the line at the first sample after, on a joint.
    amin: f64,
    /// READ_JUMP: the least jump (rad/s²) off the line, on a joint.
    jump: f64,
    /// READ_TRACE=T0:T1: print ÿ there.
    trace: Option<(f64, f64)>,
}

impl EdgeRead {
    fn from_knobs() -> Self {
        EdgeRead {
            ys: Default::default(),
            acc: Default::default(),
            holdoff: 0,
            rel: number("READ_REL", 0.15),
            amin: number("READ_AMIN", 0.5),
            jump: number("READ_JUMP", 0.4),
            trace: knob("READ_TRACE").as_deref().map(interval),
        }
    }

    /// Takes the sample y(t); the ratio r when it reads an edge.
    fn push(&mut self, t: f64, y: [f64; 2], scale: impl Fn(f64) -> f64) -> Option<f64> {
        self.ys.push_back((t, y));
        if self.ys.len() > 3 {
            self.ys.pop_front();
        }
        if self.ys.len() == 3 {
            let [(t0, y0), (t1, y1), (t2, y2)] = [self.ys[0], self.ys[1], self.ys[2]];
            let a = [0, 1].map(|o| {
                2.0 * ((y2[o] - y1[o]) / (t2 - t1) - (y1[o] - y0[o]) / (t1 - t0)) / (t2 - t0)
            });
            if self.trace.is_some_and(|(x0, x1)| t1 >= x0 && t1 <= x1) {
                eprintln!("acc {t1:.5} {:+.4} {:+.4} scale {}", a[0], a[1], scale(t1));
            }
            self.acc.push_back((t1, a));
            if self.acc.len() > 8 {
                self.acc.pop_front();
            }
        }
        self.holdoff = self.holdoff.saturating_sub(1);
        if self.acc.len() < 8 || self.holdoff > 0 {
            return None;
        }
        let acc = &self.acc;
        let tm = (0..4).map(|i| acc[i].0).sum::<f64>() / 4.0;
        let line = |o: usize| {
            let am = (0..4).map(|i| acc[i].1[o]).sum::<f64>() / 4.0;
            let sxy: f64 = (0..4).map(|i| (acc[i].0 - tm) * (acc[i].1[o] - am)).sum();
            let sxx: f64 = (0..4).map(|i| (acc[i].0 - tm).powi(2)).sum();
            (am, sxy / sxx)
        };
        let l = [line(0), line(1)];
        let scatter = (0..4)
            .flat_map(|i| (0..2).map(move |o| (i, o)))
            .map(|(i, o)| (acc[i].1[o] - l[o].0 - l[o].1 * (acc[i].0 - tm)).abs())
            .fold(0.02, f64::max);
        let ext = |t: f64| [0, 1].map(|o| l[o].0 + l[o].1 * (t - tm));
        let after = [acc[6], acc[7]];
        let p = after.map(|(t, _)| ext(t));
        let (mut num, mut den) = (0.0, 0.0);
        for ((_, a), p) in after.iter().zip(&p) {
            for (a, p) in a.iter().zip(p) {
                num += a * p;
                den += p * p;
            }
        }
        let r = num / den;
        let off = |o: usize| (after[0].1[o] - p[0][o]).abs();
        let big = (0..2).any(|o| p[0][o].abs() > self.amin);
        let jump = (0..2).any(|o| off(o) > self.jump);
        let clear = (0..2).any(|o| off(o) > 4.0 * scatter);
        let fits = (0..2).all(|o| {
            (0..2).all(|k| {
                let a = after[k].1[o];
                (a - r * p[k][o]).abs() < self.rel * a.abs() + 2.0 * scatter
            })
        });
        if big && jump && clear && fits && (r - 1.0).abs() > 0.2 && r > 0.2 && r < 5.0 {
            self.holdoff = 8;
            return Some(r);
        }
        None
    }
}

/// A read of the payload from the observer's innovation (a prototype; INNOV=BASE): at each sample
/// the controller's x̂1 predicted at the last sample to this one (a copy of its state) against y;
/// the innovation as an acceleration, 2(y − ŷ)/Δt², carries what the model misses,
/// the process noise and, at a payload edge, the jump of ÿ. A sample whose innovation exceeds
/// INNOV_K times its running RMS (and INNOV_FLOOR rad/s²) reads an edge: r = the measured ÿ (the
/// model's plus the innovation) over the model's, projected on the model's; r > 1 the arm's own
/// inertia, r < 1 a payload of 1/r (the windows alternate).
struct InnovationRead {
    last: Option<(f64, f64, Box<flexible_joint_controller::HodnnController>)>,
    mean_square: f64,
    previous: [f64; 2],
    holdoff: u32,
    k: f64,
    floor: f64,
    trace: Option<(f64, f64)>,
}

impl InnovationRead {
    fn from_knobs() -> Self {
        InnovationRead {
            last: None,
            mean_square: f64::NAN,
            previous: [0.0; 2],
            holdoff: 0,
            k: number("INNOV_K", 6.0),
            floor: number("INNOV_FLOOR", 0.1),
            trace: knob("INNOV_TRACE").as_deref().map(interval),
        }
    }

    /// At a sample of the controller at `t` (after it): the ratio r when it reads an edge.
    fn sample(&mut self, t: f64, y: [f64; 2]) -> Option<f64> {
        let mut found = None;
        if let Some((t0, h0, mut probe)) = self.last.take() {
            // The controller's x̂ after its sample at t0 is already predicted over the step h0
            // after it (`output_timing` = 0, the default), then on to this sample with its u.
            let dt = t - t0;
            if t - (t0 + h0) > 1e-12 {
                probe.predict(t - (t0 + h0), 1e-3);
            }
            let a = [0, 1].map(|o| 2.0 * (y[o] - probe.x_hat[o]) / (dt * dt));
            let u = probe.u_applied + probe.w_hat;
            let model = probe.identifier.flow(&probe.x_hat, &u);
            let m = [model[2], model[3]];
            if self.trace.is_some_and(|(x0, x1)| t >= x0 && t <= x1) {
                eprintln!(
                    "innov {t:.5} dt {dt:.5} a {:+.4} {:+.4} rms {:.4} model {:+.4} {:+.4}",
                    a[0],
                    a[1],
                    self.mean_square.sqrt(),
                    m[0],
                    m[1]
                );
            }
            self.holdoff = self.holdoff.saturating_sub(1);
            // The change of the innovation from the last sample: a payload edge steps it.
            let d = [a[0] - self.previous[0], a[1] - self.previous[1]];
            self.previous = a;
            let norm2 = d[0] * d[0] + d[1] * d[1];
            let big = d.iter().any(|v| v.abs() > self.floor)
                && norm2 > self.k * self.k * self.mean_square;
            if big && self.holdoff == 0 && self.mean_square.is_finite() {
                let den = m[0] * m[0] + m[1] * m[1];
                let r = ((m[0] + a[0]) * m[0] + (m[1] + a[1]) * m[1]) / den;
                if den > 0.0 && (r - 1.0).abs() > 0.2 && r > 0.2 && r < 5.0 {
                    found = Some(r);
                    self.holdoff = 8;
                }
            }
            if found.is_none() {
                self.mean_square = if self.mean_square.is_finite() {
                    0.98 * self.mean_square + 0.02 * norm2
                } else {
                    norm2
                };
            }
        }
        found
    }

    /// The controller's state after its sample at `t` and the step `h` it was predicted over,
    /// which the next sample's prediction starts from.
    fn store(&mut self, t: f64, h: f64, now: &flexible_joint_controller::HodnnController) {
        self.last = Some((t, h, Box::new(now.clone())));
    }
}

fn show(name: &str, m: &Judged) {
    let v = if m.within(&BARS, 1.0) {
        "1x"
    } else if m.within(&BARS, 2.0) {
        "2x"
    } else if m.diverged() {
        "DIV"
    } else {
        "out"
    };
    println!(
        "{name:14} {v:3} rms {:.4}/{:.4} max {:.4}/{:.4} sat {:.4}/{:.4} du {:.4}/{:.4} stray {:.2e}/{:.2e}",
        m.rms[0],
        m.rms[1],
        m.max_after_settle[0],
        m.max_after_settle[1],
        m.saturated[0],
        m.saturated[1],
        m.du_per_ms[0],
        m.du_per_ms[1],
        m.stray[0],
        m.stray[1]
    );
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut trace = None;
    let mut names = vec![];
    let mut it = args.iter();
    while let Some(a) = it.next() {
        if a == "--trace" {
            trace = Some(interval(it.next().unwrap()));
        } else {
            names.push(a.clone());
        }
    }
    if names.first().map(String::as_str) == Some("study") {
        study(&names[1], names.len() > 2);
        return;
    }
    if let Some(idx) = names.first().and_then(|n| n.strip_prefix("csvcase:")) {
        let text = std::fs::read_to_string("docs/figures/robustness.csv").unwrap();
        let cases = study::read_csv(&text).unwrap();
        let case = &cases[idx.parse::<usize>().unwrap()];
        let (_, c) = base(0.01);
        let p = study::case_params(case, &c);
        let s = Scenario {
            plant: case.plant.clone(),
            controller: p,
            stop: 40.0,
            since: 0.0,
            steps: match case.steps {
                study::Steps::Fixed(h) => Steps::Fixed(h),
                study::Steps::Random { low, high, seed } => Steps::Random(low, high, seed),
            },
            command: None,
        };
        let m = run(&s, trace);
        show(idx, &m);
        println!(
            "payload factor {} first_on {} duration {} period {}; amplitude {} period {}",
            case.plant.payload.factor,
            case.plant.payload.first_on,
            case.plant.payload.duration,
            case.plant.payload.period,
            case.amplitude,
            case.period
        );
        return;
    }
    if let Some(spec) = names.first().and_then(|n| n.strip_prefix("case:")) {
        let (file, i) = spec.rsplit_once(':').unwrap();
        let line = std::fs::read_to_string(file)
            .unwrap()
            .lines()
            .nth(i.parse().unwrap())
            .unwrap()
            .to_string();
        let m = run(&case_line(&line), trace);
        show(spec, &m);
        return;
    }
    if names.first().map(String::as_str) == Some("fitres") {
        for (label, b1, v, f1) in [
            ("all", 1.0, 1.0, 1.0),
            ("no B1", 0.0, 1.0, 1.0),
            ("no V", 1.0, 0.0, 1.0),
            ("no B1,V,F1", 0.0, 0.0, 0.0),
        ] {
            let mut pp = PlantParams::paper();
            pp.b1 = pp.b1.map(|x| x * b1);
            pp.b2 = pp.b2.map(|x| x * b1);
            pp.v_coeff *= v;
            pp.f1 = pp.f1.map(|x| x * f1);
            for fit_h in [false, true] {
                let mut c = ControllerParams::default_configuration();
                c.hodnn.identifier.spring_deflection = true;
                c.hodnn.identifier.periodic_regressors = true;
                let r = flexible_joint_loop::fit::fit(&mut c.hodnn, &pp, 4000, 7, 1.3, fit_h);
                println!("{label:12} fit_h {fit_h}: {:?}", r.relative_residual);
            }
        }
        return;
    }
    if names.first().map(String::as_str) == Some("csvstudy") {
        let text = std::fs::read_to_string(&names[1]).unwrap();
        let cases = study::read_csv(&text).unwrap();
        let n: usize = knob("LIMIT").map_or(cases.len(), |v| v.parse().unwrap());
        let (_, c) = base(0.01);
        let res = study::run_cases(&cases[..n], &c, 2);
        let w2 = res.iter().filter(|m| m.within(&BARS, 2.0)).count();
        let div = res.iter().filter(|m| m.diverged()).count();
        println!("{n} runs: within 2x {w2}, diverged {div}");
        return;
    }
    if names.first().map(String::as_str) == Some("score") {
        score(&names[1..]);
        return;
    }
    if names.first().map(String::as_str) == Some("printfit") {
        let (_, c) = base(0.01);
        let id = &c.hodnn.identifier;
        let j = |v: &[f64]| {
            v.iter()
                .map(|x| format!("{x:?}"))
                .collect::<Vec<_>>()
                .join(" ")
        };
        println!("identifier.a {}", j(&id.a.concat()));
        println!("identifier.theta_g2 {}", j(&id.theta_g[1].concat()));
        println!("identifier.theta_g2c {}", j(&id.theta_g2c.concat()));
        println!("identifier.theta_g2cc {}", j(&id.theta_g2cc.concat()));
        println!("identifier.theta_g4 {}", j(&id.theta_g[3].concat()));
        println!("identifier.k4 {}", j(&id.k4));
        println!("identifier.beta2 {}", j(&id.beta2));
        println!("identifier.gamma2 {}", j(&id.gamma2));
        println!("identifier.b4 {}", j(&id.b4));
        println!("identifier.theta_v {}", j(&id.theta_v.concat()));
        println!("identifier.theta_h2 {}", j(&id.theta_h2.concat()));
        println!("identifier.theta_h4 {}", j(&id.theta_h4.concat()));
        return;
    }
    if names.first().map(String::as_str) == Some("compare") {
        compare();
        return;
    }
    if names.is_empty() {
        names = [
            "headline",
            "headline@4",
            "headline@r",
            "printed",
            "sq24",
            "step3",
            "ramp",
            "sine",
        ]
        .map(String::from)
        .to_vec();
    }
    for n in &names {
        let s = scenario(n);
        let m = run(&s, trace);
        show(n, &m);
    }
}

/// How far a run is from the bars: the largest of its figures over its bar (1 = at the bar),
/// 10 + for a sample at ±u_max, 100 for a moved reference or a divergence.
fn badness(m: &Judged) -> f64 {
    if m.diverged() || m.reference_moved() {
        return 100.0;
    }
    let mut b: f64 = 0.0;
    for j in 0..2 {
        b = b
            .max(m.rms[j] / BARS.rms)
            .max(m.max_after_settle[j] / BARS.max_after_settle)
            .max(m.du_per_ms[j] / BARS.du_per_ms);
        if m.saturated[j] > 0.0 {
            b = b.max(10.0 + 1000.0 * m.saturated[j]);
        }
    }
    if b.is_nan() {
        100.0
    } else {
        b
    }
}

/// score SCENARIO,... CASES_FILE N: one line, the named scenarios' badness and the first N
/// cases of the file, on two threads.
fn score(args: &[String]) {
    let scen: Vec<String> = args[0].split(',').map(String::from).collect();
    let file = &args[1];
    let n: usize = args[2].parse().unwrap();
    let lines: Vec<String> = std::fs::read_to_string(file)
        .unwrap()
        .lines()
        .take(n)
        .map(String::from)
        .collect();
    let jobs: Vec<Result<String, String>> = scen
        .iter()
        .cloned()
        .map(Ok)
        .chain(lines.iter().cloned().map(Err))
        .collect();
    let threads = 2;
    let jobs = &jobs;
    let mut results: Vec<(usize, f64)> = std::thread::scope(|sc| {
        let hs: Vec<_> = (0..threads)
            .map(|k| {
                sc.spawn(move || {
                    (k..jobs.len())
                        .step_by(threads)
                        .map(|i| {
                            let s = match &jobs[i] {
                                Ok(name) => scenario(name),
                                Err(line) => case_line(line),
                            };
                            (i, badness(&run(&s, None)))
                        })
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        hs.into_iter().flat_map(|h| h.join().unwrap()).collect()
    });
    results.sort_by_key(|r| r.0);
    let b: Vec<f64> = results.iter().map(|r| r.1).collect();
    let ns = scen.len();
    let within = |v: &[f64]| v.iter().filter(|b| **b <= 2.0).count();
    let cost: f64 = b.iter().map(|x| (x - 1.0).max(0.0).powi(2) + 0.1 * x).sum();
    let named: Vec<String> = scen
        .iter()
        .zip(&b)
        .map(|(n, v)| format!("{n}={v:.2}"))
        .collect();
    println!(
        "cost {cost:.2} scen2x {}/{} cases2x {}/{} | {}",
        within(&b[..ns]),
        ns,
        within(&b[ns..]),
        b.len() - ns,
        named.join(" ")
    );
}

#[allow(dead_code)]
fn compare() {
    let s = scenario("headline");
    let m = flexible_joint_loop::closed_loop::simulate(
        &mut Plant::new(s.plant.clone()),
        &mut SampledController::new(s.controller.clone()),
        40.0,
        0.0,
    );
    show("simulate()", &m);
}
