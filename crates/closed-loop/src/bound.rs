//! What any controller could do through a payload edge: the plant linearised along a closed-loop
//! run, for a lower bound on the largest tracking error that no controller with |T| ≤ u_max can
//! beat (`tools/torque_bound.py` solves the linear programme).
//!
//! For a payload edge at t_e of a study run, the window [t_e − pre, t_e + post] is cut out of
//! the run on a grid of `h`, with two scenarios that share everything up to t_e:
//!
//! - **A**, the run itself: the payload changes at t_e;
//! - **B**, the same run with the payload kept at its value before t_e over the whole window
//!   (another draw of the study's windows, a longer or later one).
//!
//! In each scenario the one-step map of eq. (1) with the driving torque T as the input (the
//! deadzone and the backlash left out: they can only take torque away, |T| ≤ |u| − 0.1 for the
//! Section IV numbers) is linearised about the closed loop's own step by central differences:
//! x_{k+1} ≈ x̄_{k+1} + A_k (x_k − x̄_k) + B_k (T_k − T̄_k). The nominal is the default
//! controller's run, but it only fixes where the plant is linearised: any input T on the grid
//! and any state at the window's start are candidates of the programme, which knows the plant,
//! its noise and its payload, the edge included. Scenario A alone bounds what a controller told
//! the edge in advance could reach; A and B with T shared before t_e bound what a controller that
//! cannot see the future can reach in both (it has the same measurements before t_e in both).

use crate::closed_loop::reference_spec;
use crate::study::Case;
use flexible_joint_controller::{ControllerParams, Measurement, SampledController};
use flexible_joint_plant::{PayloadSchedule, Plant, PlantParams, State};
use flexible_joint_yardstick::UserReference;

/// One scenario of a window: per grid point k = 0..=n the user's reference and the nominal
/// state, per step k = 0..n the nominal torque and the linearisation.
#[derive(Debug, Clone, Default)]
pub struct Scenario {
    pub reference: Vec<[f64; 2]>,
    pub state: Vec<[f64; 8]>,
    pub torque: Vec<[f64; 2]>,
    /// ∂x_{k+1}/∂x_k, row-major.
    pub a: Vec<[f64; 64]>,
    /// ∂x_{k+1}/∂T_k, row-major (8 × 2).
    pub b: Vec<[f64; 16]>,
}

/// A payload edge of a run and its two scenarios.
#[derive(Debug, Clone)]
pub struct Window {
    pub edge: f64,
    /// The grid's first time and step.
    pub start: f64,
    pub h: f64,
    /// The grid index of the first step after the edge: the scenarios share steps 0..shared.
    pub shared: usize,
    /// The payload factor before and after the edge.
    pub scale_before: f64,
    pub scale_after: f64,
    /// The backlash memory at the window's start (the torque of the step before).
    pub memory: [f64; 2],
    pub a: Scenario,
    pub b: Scenario,
}

/// The payload edges of `p` in [from, to] where the factor changes.
pub fn payload_edges(p: &PlantParams, from: f64, to: f64) -> Vec<f64> {
    let s = &p.payload;
    std::iter::successors(s.next_edge(0.0), |&t| s.next_edge(t))
        .take_while(|&t| t <= to)
        .filter(|&t| t >= from && s.scale(t - 1e-6) != s.scale(t + 1e-6))
        .collect()
}

/// The plant that takes T directly: the deadzone and the backlash off.
fn torque_plant(p: &PlantParams) -> Plant {
    let mut q = p.clone();
    q.deadzone.enabled = false;
    q.backlash.enabled = false;
    Plant::new(q)
}

/// One step of `h` of the plant `p` (T as its input) from `x` at `t`.
fn step_map(p: &mut Plant, t: f64, x: &[f64; 8], torque: [f64; 2], h: f64) -> [f64; 8] {
    p.set_state(State::from(*x));
    p.set_time(t);
    p.set_input(torque);
    match p.step(h) {
        Ok(()) => {
            let s = p.state();
            std::array::from_fn(|i| s[i])
        }
        Err(_) => [f64::NAN; 8],
    }
}

/// ∂x_{k+1}/∂x_k and ∂x_{k+1}/∂T_k of one step, by central differences.
pub fn linearise(
    p: &mut Plant,
    t: f64,
    x: &[f64; 8],
    torque: [f64; 2],
    h: f64,
) -> ([f64; 64], [f64; 16]) {
    let mut a = [0.0; 64];
    let mut b = [0.0; 16];
    for j in 0..8 {
        let d = 1e-6 * x[j].abs().max(1.0);
        let (mut lo, mut hi) = (*x, *x);
        lo[j] -= d;
        hi[j] += d;
        let (yl, yh) = (
            step_map(p, t, &lo, torque, h),
            step_map(p, t, &hi, torque, h),
        );
        for i in 0..8 {
            a[8 * i + j] = (yh[i] - yl[i]) / (2.0 * d);
        }
    }
    for j in 0..2 {
        let d = 1e-4;
        let (mut lo, mut hi) = (torque, torque);
        lo[j] -= d;
        hi[j] += d;
        let (yl, yh) = (step_map(p, t, x, lo, h), step_map(p, t, x, hi, h));
        for i in 0..8 {
            b[2 * i + j] = (yh[i] - yl[i]) / (2.0 * d);
        }
    }
    (a, b)
}

/// The closed loop (plant, controller, the user's reference) at a grid point.
#[derive(Clone)]
struct Loop {
    plant: Plant,
    controller: SampledController,
    reference: UserReference,
}

impl Loop {
    /// The reference, the state and the torque at `t`, then one step of `h`.
    fn step(&mut self, t: f64, h: f64) -> Option<([f64; 2], [f64; 8], [f64; 2])> {
        let x = *self.plant.state();
        let y = [x[0], x[1]];
        let r = self.reference.at(t);
        self.reference.hold([0.0; 2]);
        let u = self.controller.state.output;
        self.controller
            .advance(
                t,
                h,
                &Measurement {
                    y,
                    command: [0.0; 2],
                },
            )
            .ok()?;
        self.plant.set_input(u);
        let torque = self.plant.backlash_output();
        // On the grid's clock, as the linearisation's steps (the FMI layer does the same).
        self.plant.set_time(t);
        self.plant.step(h).ok()?;
        Some((r, std::array::from_fn(|i| x[i]), torque))
    }
}

/// Runs the scenario from `start` (grid index k0, `n` steps), linearising every step about it.
fn scenario(run: &mut Loop, k0: usize, n: usize, h: f64) -> Option<Scenario> {
    let mut s = Scenario::default();
    let mut lin = torque_plant(&run.plant.params);
    for k in k0..k0 + n {
        let t = k as f64 * h;
        let (r, x, torque) = run.step(t, h)?;
        let (a, b) = linearise(&mut lin, t, &x, torque, h);
        s.reference.push(r);
        s.state.push(x);
        s.torque.push(torque);
        s.a.push(a);
        s.b.push(b);
    }
    let t = (k0 + n) as f64 * h;
    let x = *run.plant.state();
    s.reference.push(run.reference.at(t));
    s.state.push(std::array::from_fn(|i| x[i]));
    Some(s)
}

/// The windows of every payload edge of `case` after `since`, each [edge − pre, edge + post]
/// on a grid of `h` (cut at the next and the last edge and at `stop`), the controller `params`
/// closing the nominal loop at that step. A run that fails before a window gives no more.
pub fn windows(
    case: &Case,
    params: &ControllerParams,
    h: f64,
    pre: f64,
    post: f64,
    since: f64,
    stop: f64,
) -> Vec<Window> {
    let p = crate::study::case_params(case, params);
    let plant = Plant::new(case.plant.clone());
    let y0 = *plant.state();
    let mut run = Loop {
        reference: UserReference::new(reference_spec(&p.reference), 0.0, [y0[0], y0[1]]),
        controller: SampledController::new(p),
        plant,
    };
    let edges = payload_edges(&case.plant, since + pre, stop);
    let index = |t: f64| (t / h).round() as usize;
    let (mut k, mut out) = (0usize, vec![]);
    for (i, &edge) in edges.iter().enumerate() {
        let earlier = if i > 0 { edges[i - 1] } else { 0.0 };
        let later = edges.get(i + 1).copied().unwrap_or(stop).min(stop);
        let k_start = index((edge - pre).max(earlier + h));
        let k_edge = (edge / h - 1e-9).ceil() as usize;
        let k_stop = index((edge + post).min(later - h).min(stop));
        if k_start < k || k_stop <= k_edge {
            continue;
        }
        while k < k_start {
            if run.step(k as f64 * h, h).is_none() {
                return out;
            }
            k += 1;
        }
        let (before, after) = (
            case.plant.payload.scale(edge - 1e-6),
            case.plant.payload.scale(edge + 1e-6),
        );
        let memory = run.plant.discrete_now().memory_before;
        let mut kept = run.clone();
        kept.plant.params.payload = constant_payload(before);
        let Some(b) = scenario(&mut kept, k_start, k_stop - k_start, h) else {
            return out;
        };
        let Some(a) = scenario(&mut run, k_start, k_stop - k_start, h) else {
            return out;
        };
        k = k_stop;
        out.push(Window {
            edge,
            start: k_start as f64 * h,
            h,
            shared: k_edge - k_start,
            scale_before: before,
            scale_after: after,
            memory,
            a,
            b,
        });
    }
    out
}

/// How a replay drives the plant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Drive {
    /// The inputs are the torques T (the deadzone and the backlash left out).
    Torque,
    /// The inputs are the commands u, through the deadzone (2) and the backlash (3) from the
    /// backlash memory given.
    Command([f64; 2]),
}

/// The states of the plant of `case` from `x0` at grid index `k0` (of the grid of step `h`)
/// under `inputs` held over each step, the payload kept at `kept` (scenario B) when given, with
/// the linearisation of every step about them when `linearised`: a linear programme's optimum,
/// replayed in eq. (1) itself.
pub fn replay(
    case: &Case,
    kept: Option<f64>,
    (k0, h): (usize, f64),
    x0: [f64; 8],
    inputs: &[[f64; 2]],
    drive: Drive,
    linearised: bool,
) -> Scenario {
    let mut p = case.plant.clone();
    if let Some(factor) = kept {
        p.payload = constant_payload(factor);
    }
    let mut lin = torque_plant(&p);
    let mut plant = match drive {
        Drive::Torque => torque_plant(&p),
        Drive::Command(memory) => {
            p.initial_backlash_output = memory;
            Plant::new(p)
        }
    };
    let mut s = Scenario::default();
    let mut x = x0;
    for (k, input) in inputs.iter().enumerate() {
        let t = (k0 + k) as f64 * h;
        s.state.push(x);
        plant.set_input(*input);
        let torque = plant.backlash_output();
        if linearised {
            let (a, b) = linearise(&mut lin, t, &x, torque, h);
            s.a.push(a);
            s.b.push(b);
        }
        s.torque.push(torque);
        x = step_map(&mut plant, t, &x, *input, h);
    }
    s.state.push(x);
    s
}

/// The payload factor `factor` at every time.
fn constant_payload(factor: f64) -> PayloadSchedule {
    PayloadSchedule {
        enabled: factor != 1.0,
        factor,
        first_on: 0.0,
        duration: f64::MAX,
        period: f64::MAX,
        count: 1,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn paper_case() -> Case {
        let mut plant = PlantParams::paper();
        plant.disturbance.atan_gain = 0.01;
        Case {
            run: 0,
            jacobi: false,
            steps: crate::study::Steps::Fixed(1e-3),
            plant,
            amplitude: 10.0,
            period: 20.0,
        }
    }

    #[test]
    fn the_torque_plant_steps_as_the_plant_with_its_actuator() {
        // The nominal is the closed loop's own step: the plant without its deadzone and
        // backlash, given the torque they put out, steps to the same bits, in both scenarios.
        let case = paper_case();
        let params = ControllerParams::default_configuration();
        let w = windows(&case, &params, 1e-3, 0.05, 0.05, 2.0, 10.0);
        let edges: Vec<f64> = w.iter().map(|w| w.edge).collect();
        assert_eq!(edges, [5.0, 9.0]);
        for w in &w {
            assert_eq!(
                (w.scale_before, w.scale_after),
                if w.edge == 5.0 {
                    (1.0, 3.0)
                } else {
                    (3.0, 1.0)
                }
            );
            assert_eq!(w.shared, 50);
            let kept = constant_payload(w.scale_before);
            for (s, schedule) in [(&w.a, case.plant.payload), (&w.b, kept)] {
                let mut p = case.plant.clone();
                p.payload = schedule;
                let mut lin = torque_plant(&p);
                for k in 0..s.torque.len() {
                    let t = ((w.start + k as f64 * w.h) / w.h).round() * w.h;
                    let next = step_map(&mut lin, t, &s.state[k], s.torque[k], w.h);
                    assert_eq!(next, s.state[k + 1], "edge {}, step {k}", w.edge);
                }
                // Before the edge the scenarios are one run.
                assert_eq!(w.a.state[..=w.shared], w.b.state[..=w.shared]);
            }
        }
    }

    #[test]
    fn the_linearisation_predicts_a_small_deviation() {
        // x̄ + A δx + B δT against the step from the deviated point: agreement to second order.
        let case = paper_case();
        let w = &windows(
            &case,
            &ControllerParams::default_configuration(),
            1e-3,
            0.02,
            0.02,
            2.0,
            6.0,
        )[0];
        let mut lin = torque_plant(&case.plant);
        let k = w.shared + 3;
        let t = ((w.start + k as f64 * w.h) / w.h).round() * w.h;
        let (x, torque) = (w.a.state[k], w.a.torque[k]);
        let dx = [1e-3, -2e-3, 1e-2, 3e-2, 0.2, -0.1, 1.0, -2.0];
        let dt = [0.5, -0.3];
        let moved: [f64; 8] = std::array::from_fn(|i| x[i] + dx[i]);
        let pushed = [torque[0] + dt[0], torque[1] + dt[1]];
        let exact = step_map(&mut lin, t, &moved, pushed, w.h);
        for (i, exact) in exact.iter().enumerate() {
            let predicted = w.a.state[k + 1][i]
                + (0..8).map(|j| w.a.a[k][8 * i + j] * dx[j]).sum::<f64>()
                + (0..2).map(|j| w.a.b[k][2 * i + j] * dt[j]).sum::<f64>();
            let change = (exact - w.a.state[k + 1][i]).abs();
            assert!(
                (predicted - exact).abs() <= 1e-3 * change.max(1e-6),
                "state {i}: predicted {predicted}, exact {exact}, change {change}"
            );
        }
    }

    #[test]
    fn a_replay_of_the_nominal_is_the_nominal() {
        // The programme's optimum is checked by a replay; the replay of the nominal's own start
        // and torques must give the nominal's states to the bit, in both scenarios, and its
        // linearisation the window's.
        let case = paper_case();
        let w = &windows(
            &case,
            &ControllerParams::default_configuration(),
            1e-3,
            0.03,
            0.03,
            2.0,
            10.0,
        )[1];
        let k0 = (w.start / w.h).round() as usize;
        for (s, kept) in [(&w.a, None), (&w.b, Some(w.scale_before))] {
            let r = replay(
                &case,
                kept,
                (k0, w.h),
                s.state[0],
                &s.torque,
                Drive::Torque,
                true,
            );
            assert_eq!(r.state, s.state);
            assert_eq!(r.torque, s.torque);
            assert_eq!(r.a, s.a);
            assert_eq!(r.b, s.b);
        }
        // Commands through the deadzone and the backlash: T = u − 0.2 pushing up from a memory
        // below, held inside the play.
        let r = replay(
            &case,
            None,
            (k0, w.h),
            w.a.state[0],
            &[[5.0, -5.0], [5.1, -5.1], [5.0, -5.0]],
            Drive::Command([0.0, 0.0]),
            false,
        );
        for (got, want) in r.torque.iter().zip([[4.8, -4.8], [4.9, -4.9], [4.9, -4.9]]) {
            assert!(
                (got[0] - want[0]).abs() < 1e-12 && (got[1] - want[1]).abs() < 1e-12,
                "{got:?}"
            );
        }
    }
}
