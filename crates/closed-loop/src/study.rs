//! The robustness study's runs in the plain-Rust loop: the draws of a study (the CSV that
//! `tools/robustness_study.py --write` keeps in docs/figures/robustness.csv: per run the master
//! order, the communication steps, the plant's start values and the reference), each run with
//! the steps of `fmu-cosim` (fixed t_k = k·h with a shorter last step, or drawn anew every step
//! from [low, high] with SplitMix64), judged by the yardstick against the user's reference.
//! The controller's outputs depend on no input of the same instant, so the master order does
//! not change the loop; it is read and kept, not used.

use crate::closed_loop::reference_spec;
use flexible_joint_common::math;
use flexible_joint_common::rng::SplitMix64;
use flexible_joint_controller::{ControllerParams, Measurement, SampledController};
use flexible_joint_plant::{Plant, PlantParams};
use flexible_joint_yardstick::{Figures, Judged, UserReference};

/// The communication steps of a run (those of `fmu-cosim --step`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Steps {
    /// t_k = k·h, and one shorter last step when h does not divide the stop time.
    Fixed(f64),
    /// Each step uniform in [low, high] from SplitMix64(seed), the last one cut at the stop.
    Random { low: f64, high: f64, seed: u64 },
}

/// One run of a study: the plant, the reference's amplitude and period, the steps.
#[derive(Debug, Clone)]
pub struct Case {
    pub run: usize,
    pub jacobi: bool,
    pub steps: Steps,
    pub plant: PlantParams,
    pub amplitude: f64,
    pub period: f64,
}

/// Sets the plant's start value `name` (the FMU's name) to `value`; false if the name is not
/// one a study varies.
pub fn set_plant(p: &mut PlantParams, name: &str, value: f64) -> bool {
    let index = |name: &str| -> Option<usize> {
        let open = name.find('[')?;
        name[open + 1..name.len() - 1]
            .parse::<usize>()
            .ok()
            .map(|i| i - 1)
    };
    match name {
        "payload.factor" => p.payload.factor = value,
        "payload.first_on" => p.payload.first_on = value,
        "payload.duration" => p.payload.duration = value,
        "payload.period" => p.payload.period = value,
        "disturbance.sin_gain" => p.disturbance.sin_gain = value,
        "disturbance.atan_gain" => p.disturbance.atan_gain = value,
        "noise.seed" => p.noise.seed = value as i64,
        "M.m11_const" => p.m11_const = value,
        "M.m11_cos" => p.m11_cos = value,
        "M.m12_cos" => p.m12_cos = value,
        "M.m12_const" => p.m12_const = value,
        "M.m22" => p.m22 = value,
        "V.coefficient" => p.v_coeff = value,
        _ => {
            let Some(i) = index(name).filter(|i| *i < 2) else {
                return false;
            };
            let field = match &name[..name.find('[').unwrap()] {
                "K1" => &mut p.k1,
                "K2" => &mut p.k2,
                "J" => &mut p.j,
                "F1" => &mut p.f1,
                "F2" => &mut p.f2,
                "B1" => &mut p.b1,
                "B2" => &mut p.b2,
                _ => return false,
            };
            field[i] = value;
        }
    }
    true
}

/// The runs of a study CSV (docs/figures/robustness.csv): its draw columns, the plant's start
/// values on top of Section IV's (the arctan term as the study draws it).
pub fn read_csv(text: &str) -> Result<Vec<Case>, String> {
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().ok_or("empty study CSV")?.split(',').collect();
    let column = |name: &str| {
        header
            .iter()
            .position(|h| *h == name)
            .ok_or(format!("the study CSV has no column {name}"))
    };
    let (run, order, step, seed) = (
        column("run")?,
        column("order")?,
        column("step")?,
        column("step_seed")?,
    );
    let (amplitude, period) = (column("reference.amplitude")?, column("reference.period")?);
    let mut cases = vec![];
    for (n, line) in lines.enumerate() {
        let cells: Vec<&str> = line.split(',').collect();
        let number = |k: usize| -> Result<f64, String> {
            cells
                .get(k)
                .ok_or(format!("line {}: too few cells", n + 2))?
                .parse::<f64>()
                .map_err(|e| format!("line {}, column {}: {e}", n + 2, header[k]))
        };
        let mut plant = PlantParams::paper();
        for (k, name) in header.iter().enumerate() {
            if name.starts_with("reference.") || [run, order, step, seed].contains(&k) {
                continue;
            }
            if let Ok(v) = number(k) {
                set_plant(&mut plant, name, v);
            }
        }
        let step_text = cells.get(step).ok_or("no step")?;
        let steps = match step_text.split_once(':') {
            Some((low, high)) => Steps::Random {
                low: low.parse().map_err(|e| format!("step {step_text}: {e}"))?,
                high: high.parse().map_err(|e| format!("step {step_text}: {e}"))?,
                seed: number(seed)? as u64,
            },
            None => Steps::Fixed(
                step_text
                    .parse()
                    .map_err(|e| format!("step {step_text}: {e}"))?,
            ),
        };
        cases.push(Case {
            run: number(run)? as usize,
            jacobi: cells.get(order) == Some(&"jacobi"),
            steps,
            plant,
            amplitude: number(amplitude)?,
            period: number(period)?,
        });
    }
    Ok(cases)
}

/// Runs the plant and the controller `stop` seconds with `steps` and the external `command`
/// (held over each step as a master holds it; unused by the square wave), judged from `since`.
pub fn simulate_steps(
    plant: &mut Plant,
    controller: &mut SampledController,
    stop: f64,
    since: f64,
    steps: Steps,
    command: &dyn Fn(f64) -> [f64; 2],
) -> Judged {
    let mut figures = Figures::new(controller.params.u_max).since(since);
    let y0 = *plant.state();
    let mut reference = UserReference::new(
        reference_spec(&controller.params.reference),
        0.0,
        [y0[0], y0[1]],
    );
    let mut rng = match steps {
        Steps::Random { seed, .. } => SplitMix64::new(seed),
        Steps::Fixed(_) => SplitMix64::new(0),
    };
    let (mut t, mut k) = (0.0f64, 0u64);
    loop {
        let x = *plant.state();
        let y = [x[0], x[1]];
        let r = command(t);
        let u = controller.state.output;
        figures.add(t, y, u, controller.state.theta_d, reference.at(t));
        reference.hold(r);
        let left = stop - t;
        let h = match steps {
            Steps::Fixed(h) => {
                let n = (stop / h).round();
                let whole = if (n * h - stop).abs() <= 1e-9 * stop.max(h) {
                    n as u64
                } else {
                    (stop / h).floor() as u64
                };
                if k < whole {
                    h
                } else if left > 1e-9 * stop.max(h) {
                    left
                } else {
                    break;
                }
            }
            Steps::Random { low, high, .. } => {
                if left <= 1e-12 * stop.max(1.0) {
                    break;
                }
                (low + (high - low) * rng.uniform()).min(left)
            }
        };
        if controller
            .advance(t, h, &Measurement { y, command: r })
            .is_err()
        {
            return figures.judged(false);
        }
        plant.set_input(u);
        if plant.step(h).is_err() {
            return figures.judged(false);
        }
        k += 1;
        t = match steps {
            Steps::Fixed(h0) if (k as f64) * h0 < stop - 1e-9 * stop.max(h0) => k as f64 * h0,
            Steps::Fixed(_) => stop,
            Steps::Random { .. } => t + h,
        };
    }
    figures.judged(true)
}

/// The controller `params` with its reference's amplitude and period set from the case.
pub fn case_params(case: &Case, params: &ControllerParams) -> ControllerParams {
    let mut p = params.clone();
    p.reference.amplitude = case.amplitude;
    p.reference.period = case.period;
    p
}

/// One run of a study with the controller `params` (its reference from the case, see
/// [`case_params`]), 40 s.
pub fn run_case(case: &Case, params: &ControllerParams) -> Judged {
    let p = case_params(case, params);
    simulate_steps(
        &mut Plant::new(case.plant.clone()),
        &mut SampledController::new(p),
        40.0,
        0.0,
        case.steps,
        &|_| [0.0; 2],
    )
}

/// Every case on `threads` threads, in the order of `cases`.
pub fn run_cases(cases: &[Case], params: &ControllerParams, threads: usize) -> Vec<Judged> {
    let threads = threads.max(1);
    let mut out: Vec<(usize, Judged)> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..threads)
            .map(|k| {
                scope.spawn(move || {
                    (k..cases.len())
                        .step_by(threads)
                        .map(|i| (i, run_case(&cases[i], params)))
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().expect("a study thread"))
            .collect()
    });
    out.sort_by_key(|r| r.0);
    out.into_iter().map(|r| r.1).collect()
}

/// A case of the whole workspace (README, "The whole workspace"): the headline plant (the arctan term
/// ×0.01), a command far outside the Section IV envelope, judged over the last 10 s, from 2 s
/// after the command's last jump.
#[derive(Debug, Clone, Copy)]
pub struct WorkspaceCase {
    pub name: &'static str,
    /// The square wave's amplitude (rad/s³), or None for an external command.
    pub square_wave: Option<f64>,
    /// The external command of the master at t (rad).
    pub command: fn(f64) -> [f64; 2],
    pub stop: f64,
    pub since: f64,
}

/// The step command (3, −3) rad.
pub fn step_3(_: f64) -> [f64; 2] {
    [3.0, -3.0]
}

fn no_command(_: f64) -> [f64; 2] {
    [0.0; 2]
}

/// θ1 up a ramp of two turns in 10 s and back in 10 s, θ2 held at 0.
pub fn two_turns(t: f64) -> [f64; 2] {
    let top = 4.0 * std::f64::consts::PI;
    let r = if t < 10.0 {
        top * t / 10.0
    } else if t < 20.0 {
        top * (20.0 - t) / 10.0
    } else {
        0.0
    };
    [r, 0.0]
}

/// 8 sin(2πt/12), −6 sin(2πt/9) rad for 15 s, then 0 (python-tests/closed_loop.py's
/// `sine_then_zero`).
pub fn sine_then_zero(t: f64) -> [f64; 2] {
    use std::f64::consts::PI;
    if t < 15.0 {
        [
            8.0 * math::sin(2.0 * PI * t / 12.0),
            -6.0 * math::sin(2.0 * PI * t / 9.0),
        ]
    } else {
        [0.0, 0.0]
    }
}

/// The four cases of the whole workspace.
pub fn workspace() -> [WorkspaceCase; 4] {
    [
        WorkspaceCase {
            name: "step command (3, −3) rad",
            square_wave: None,
            command: step_3,
            stop: 12.0,
            since: 2.0,
        },
        WorkspaceCase {
            name: "square wave of amplitude 24 (±3 rad)",
            square_wave: Some(24.0),
            command: no_command,
            stop: 40.0,
            since: 32.0,
        },
        WorkspaceCase {
            name: "θ1 up two turns and back",
            square_wave: None,
            command: two_turns,
            stop: 32.0,
            since: 22.0,
        },
        WorkspaceCase {
            name: "8 sin / −6 sin for 15 s, then 0",
            square_wave: None,
            command: sine_then_zero,
            stop: 27.0,
            since: 17.0,
        },
    ]
}

/// Runs a workspace case with the controller `params` and the communication `steps` (the
/// headline plant: Section IV with the arctan term ×0.01).
pub fn run_workspace(case: &WorkspaceCase, params: &ControllerParams, steps: Steps) -> Judged {
    let mut plant = PlantParams::paper();
    plant.disturbance.atan_gain = 0.01;
    let mut p = params.clone();
    match case.square_wave {
        Some(amplitude) => p.reference.amplitude = amplitude,
        None => {
            p.reference.source = flexible_joint_controller::reference::ReferenceSource::External
        }
    }
    simulate_steps(
        &mut Plant::new(plant),
        &mut SampledController::new(p),
        case.stop,
        case.since,
        steps,
        &case.command,
    )
}
