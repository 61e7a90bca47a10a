//! The timing of the sampled controller, and each bound its supervisor keeps.

use super::*;
use flexible_joint_common::math;

fn still(y: [f64; 2]) -> Measurement {
    Measurement {
        y,
        command: [0.0; 2],
    }
}

fn default_controller() -> SampledController {
    SampledController::new(ControllerParams::default_configuration())
}

#[test]
fn steps_shorter_than_the_sample_period_hold_u_between_samples() {
    let mut a = default_controller();
    let mut b = a.clone();
    let m = still([0.1, -0.2]);
    for k in 0..100 {
        a.advance(k as f64 * 0.001, 0.001, &m).unwrap();
    }
    let mut last = b.state.output;
    for k in 0..400 {
        b.advance(k as f64 * 0.00025, 0.00025, &m).unwrap();
        // u changes only when a sample instant is reached, at the end of every 4th step.
        if k % 4 != 3 {
            assert_eq!(b.state.output, last, "step {k}");
        }
        last = b.state.output;
    }
    assert_eq!((a.state.samples, b.state.samples), (100, 100));
    // The same samples, each predicted in one go over its period (intervals summed from four
    // steps differ in their last bits): rounding level.
    for i in 0..2 {
        assert!((a.state.output[i] - b.state.output[i]).abs() < 1e-9);
    }
}

#[test]
fn a_step_of_several_sample_periods_is_one_control_period() {
    let mut c = default_controller();
    let m = still([0.1, -0.2]);
    for k in 0..10 {
        c.advance(k as f64 * 0.004, 0.004, &m).unwrap();
    }
    assert_eq!(c.state.samples, 10, "one u per step, held over it");
    assert!(c.step_is_served(0.004));
    assert!(!c.step_is_served(0.0041));
    assert_eq!(c.longest_step(), 0.004);
}

#[test]
fn u_is_computed_for_the_end_of_the_step_and_u_at_the_start_is_zero() {
    let mut c = default_controller();
    assert_eq!(c.state.output, [0.0; 2]);
    c.advance(0.0, 0.001, &still([-1.0, 0.0])).unwrap();
    assert!(
        c.state.output[0] > 0.0,
        "a negative link angle asks for positive torque"
    );
    assert_eq!(c.state.last_update, 0.001);
}

#[test]
fn the_u_put_out_at_an_instant_is_fixed_before_its_measurement_arrives() {
    // u(t + h) is computed at the end of the step from t: whatever y(t + h) turns out to be,
    // the u the plant holds from t + h on is the same, so the master's call order cannot
    // change the loop. The measurement at t + h acts on u(t + 2h).
    let mut a = default_controller();
    let mut b = a.clone();
    a.advance(0.0, 0.001, &still([0.1, 0.0])).unwrap();
    b.advance(0.0, 0.001, &still([0.1, 0.0])).unwrap();
    assert_eq!(a.state.output, b.state.output);
    a.advance(0.001, 0.001, &still([0.1, 0.0])).unwrap();
    b.advance(0.001, 0.001, &still([0.3, -0.2])).unwrap();
    assert_ne!(a.state.output, b.state.output);
}

/// A controller after one step, its supervisor on.
fn started() -> (SampledController, Measurement) {
    started_with(ControllerParams::default_configuration())
}

fn started_with(p: ControllerParams) -> (SampledController, Measurement) {
    let mut c = SampledController::new(p);
    let m = still([0.1, -0.2]);
    c.advance(0.0, 0.001, &m).unwrap();
    (c, m)
}

#[test]
fn a_non_finite_observer_state_is_reinitialised_from_y() {
    let (mut c, m) = started();
    c.state.hodnn.x_hat[2] = f64::NAN;
    let r = c.advance(0.001, 0.001, &m).unwrap();
    assert_eq!(r.actions, 1);
    assert!(matches!(
        r.first,
        Some((t, SupervisorCause::NonFinite)) if t == 0.001
    ));
    assert!(c.state.hodnn.x_hat.iter().all(|v| v.is_finite()));
    assert!(c.state.output.iter().all(|v| v.is_finite()));
    assert_eq!(c.state.supervisor_actions, 1);
    assert_eq!(c.state.supervisor_last_time, Some(0.001));
}

#[test]
fn the_innovation_stays_within_its_limit() {
    let (mut c, m) = started();
    let limit = c.params.hodnn.supervisor.innovation_limit;
    c.state.hodnn.x_hat[0] = m.y[0] + 1.5 * limit;
    let r = c.advance(0.001, 0.001, &m).unwrap();
    assert!(matches!(r.first, Some((_, SupervisorCause::Innovation(v))) if v > limit));
    assert!((c.state.hodnn.x_hat[0] - m.y[0]).abs() < limit);
    // A small innovation corrects the observer, and the supervisor leaves it (a large one
    // inside the limit moves the estimated rates: the high-gain correction of (7)).
    let (mut c, m) = started();
    c.state.hodnn.x_hat[0] = m.y[0] + 2e-5 * limit;
    let r = c.advance(0.001, 0.001, &m).unwrap();
    assert_eq!(r.actions, 0, "{r:?}");
}

#[test]
fn the_estimated_rates_stay_within_their_limit() {
    let (mut c, m) = started();
    let limit = c.params.hodnn.supervisor.rate_limit;
    c.state.hodnn.x_hat[6] = 2.0 * limit; // a motor rate
    let r = c.advance(0.001, 0.001, &m).unwrap();
    assert!(matches!(r.first, Some((_, SupervisorCause::Rate(v))) if v > limit));
    let rates = [2, 3, 6, 7].map(|k| c.state.hodnn.x_hat[k].abs());
    assert!(rates.iter().all(|r| *r < limit), "{rates:?}");
}

#[test]
fn a_singular_observer_jacobian_reinitialises_the_observer() {
    // The Jacobian renewed at every sample (the default holds it over two): the correction
    // meets the singular ĝ1 before the control law does.
    let mut p = ControllerParams::default_configuration();
    p.hodnn.observer.jacobian_period = 1;
    let (mut c, m) = started_with(p);
    // ĝ1 singular makes the ζ̇ block of ∂Ĥ/∂x̂ singular.
    c.state.hodnn.identifier.theta_g[0] = [[1.0, 2.0], [0.5, 1.0]];
    let r = c.advance(0.001, 0.001, &m).unwrap();
    assert!(r.actions >= 1);
    assert_eq!(
        r.first.map(|f| f.1),
        Some(SupervisorCause::SingularJacobian)
    );
    assert!(c.state.hodnn.x_hat.iter().all(|v| v.is_finite()));
}

#[test]
fn no_finite_control_falls_back_to_the_initial_weights_then_to_zero_torque() {
    let (mut c, m) = started();
    // Adapted weights that make the law blow up: the fallbacks restore θ(0).
    c.state.hodnn.identifier.theta_g[3] = [[f64::NAN, 0.0], [0.0, f64::NAN]];
    let r = c.advance(0.001, 0.001, &m).unwrap();
    assert!(r.actions >= 1, "{r:?}");
    assert!(c.state.output.iter().all(|v| v.is_finite()));
    // θg4 back at θg4(0), moved only by this control's own adaptation step.
    let (g, g0) = (
        c.state.hodnn.identifier.theta_g[3],
        c.params.hodnn.identifier.theta_g[3],
    );
    for o in 0..2 {
        for q in 0..2 {
            assert!((g[o][q] - g0[o][q]).abs() < 1e-3, "{g:?}");
        }
    }
    // A law with no finite value even at θ(0): u = 0, never a non-finite output.
    let mut p = ControllerParams::default_configuration();
    p.hodnn.identifier.theta_g[3] = [[0.0; 2]; 2]; // ĝ4 singular: u = -ĝ4⁻¹(...) has no value
    let mut c = SampledController::new(p);
    let r = c.advance(0.0, 0.001, &still([0.1, -0.2])).unwrap();
    assert_eq!(r.actions, 3, "{r:?}");
    assert_eq!(c.state.output, [0.0; 2]);
}

#[test]
fn without_the_supervisor_a_failure_is_reported_and_nothing_changes() {
    let mut p = ControllerParams::default_configuration();
    p.hodnn.supervisor.enabled = false;
    p.hodnn.identifier.theta_g[3] = [[0.0; 2]; 2];
    p.edge.read = true; // the answer to an edge on: its state must not change either
    let mut c = SampledController::new(p);
    let before = c.state.clone();
    let edge_before = c.edge_state().clone();
    let f = c.advance(0.0, 0.001, &still([0.1, -0.2])).unwrap_err();
    assert!(f.cause.contains("g^4 is singular"), "{}", f.cause);
    assert_eq!(f.time, 0.001);
    assert_eq!(c.state, before);
    assert_eq!(*c.edge_state(), edge_before);
}

#[test]
fn with_the_supervisor_a_step_cannot_fail_and_puts_out_a_finite_torque() {
    // The step is computed on the committed state (no copy) only because it cannot fail: a
    // singular ĝ4 gives the law's last fallback u = 0; a non-finite torque after the governor's
    // factor (which no law can produce) gives zero torque too, with the action reported.
    let mut p = ControllerParams::default_configuration();
    assert!(p.hodnn.supervisor.enabled);
    p.hodnn.identifier.theta_g[3] = [[0.0; 2]; 2];
    let mut c = SampledController::new(p);
    let r = c.advance(0.0, 0.001, &still([0.1, -0.2])).unwrap();
    assert!(r.actions > 0);
    assert_eq!(c.state.output, [0.0; 2]);
    let mut c = default_controller();
    c.advance(0.0, 0.001, &still([0.0; 2])).unwrap();
    c.state.hodnn.governor.factor = [0.0, 1.0]; // u / λ = 0 / 0
    let r = c.advance(0.001, 0.001, &still([0.0; 2])).unwrap();
    assert!(
        matches!(r.first, Some((_, SupervisorCause::ZeroTorque))),
        "{r:?}"
    );
    assert_eq!(c.state.output[0], 0.0);
    assert!(c.state.output[1].is_finite());
    assert_eq!(c.state.supervisor_actions, r.actions as u64);
}

#[test]
fn the_tracking_error_stays_within_its_limit_through_restarts() {
    // The tracking restart (D14) is off by default: switched on here.
    let mut p = ControllerParams::default_configuration();
    assert_eq!(p.hodnn.supervisor.error_limit, 0.0);
    p.hodnn.supervisor.error_limit = 0.1;
    let (mut c, _) = started_with(p);
    let limit = c.params.hodnn.supervisor.error_limit;
    c.state.hodnn.identifier.theta_h2[0][0] += 3.0; // adapted weights the restart undoes
                                                    // The arm and the observer agree (no innovation); only the reference is far away.
    let m = still([0.1 + 2.0 * limit, -0.2]);
    c.state.hodnn.x_hat[0] = m.y[0];
    let r = c.advance(0.001, 0.001, &m).unwrap();
    assert!(matches!(r.first, Some((_, SupervisorCause::Tracking(e))) if e > limit));
    // θh back at θh(0) (moved only by this control's own adaptation step).
    let w = c.state.hodnn.identifier.theta_h2[0][0];
    assert!(w.abs() < 1e-3, "{w}");
    // The reference restarted from the arm: the error is inside the limit again.
    assert!((m.y[0] - c.state.theta_d[0]).abs() < limit);
    // The holdoff: no second restart within it.
    let m = still([0.1 + 4.0 * limit, -0.2]);
    c.state.hodnn.x_hat[0] = m.y[0];
    let r = c.advance(0.002, 0.001, &m).unwrap();
    assert!(!matches!(r.first, Some((_, SupervisorCause::Tracking(_)))));
}

#[test]
fn the_theta_h_weights_stay_within_their_box() {
    let mut c = default_controller();
    let bound = c.params.hodnn.adaptation.theta_h_bound;
    assert!(bound > 0.0);
    c.params.hodnn.adaptation.gamma_h = 1e6; // adaptation that would run far out
    c.params.hodnn.supervisor.error_limit = 0.0;
    c.params.hodnn.adaptation.pause_saturated = false;
    c.initialize(0.0);
    for k in 0..50 {
        let m = still([0.3 * math::sin(k as f64 * 0.1), -0.2]);
        c.advance(k as f64 * 0.001, 0.001, &m).unwrap();
    }
    let id = &c.state.hodnn.identifier;
    let id0 = &c.params.hodnn.identifier;
    for o in 0..2 {
        for k in 0..9 {
            assert!((id.theta_h2[o][k] - id0.theta_h2[o][k]).abs() <= bound + 1e-12);
        }
        for k in 0..4 {
            assert!((id.theta_h4[o][k] - id0.theta_h4[o][k]).abs() <= bound + 1e-12);
        }
    }
    assert!(
        id.theta_h2.iter().flatten().any(|w| w.abs() > 0.5 * bound),
        "the test drives the weights to the box"
    );
}

#[test]
fn the_identifier_output_stays_near_the_measurement() {
    let (mut c, m) = started();
    let limit = c.params.hodnn.supervisor.innovation_limit;
    c.state.hodnn.xi[0] = m.y[0] + 3.0 * limit;
    let resyncs = c.state.hodnn.xi_resets;
    c.advance(0.001, 0.001, &m).unwrap();
    assert_eq!(c.state.hodnn.xi_resets, resyncs + 1);
    assert!((c.state.hodnn.xi[0] - m.y[0]).abs() < limit);
}

#[test]
fn the_reference_stays_within_its_limit_and_starts_at_the_arm() {
    // The reference limit (D17) is off by default: switched on here.
    let mut p = ControllerParams::default_configuration();
    assert_eq!(p.reference.limit, 0.0);
    p.reference.limit = 2.0;
    p.reference.source = ReferenceSource::External;
    let limit = p.reference.limit;
    let mut c = SampledController::new(p);
    let m = Measurement {
        y: [0.5, -0.3],
        command: [8.0, -6.0],
    };
    c.advance(0.0, 0.001, &m).unwrap();
    assert!(
        (c.state.theta_d[0] - 0.5).abs() < 1e-3,
        "{:?}",
        c.state.theta_d
    );
    assert_eq!(c.state.reference_clamped_time, Some(0.0));
    for k in 1..10_000 {
        let y = c.state.theta_d;
        c.advance(k as f64 * 0.001, 0.001, &Measurement { y, ..m })
            .unwrap();
    }
    assert!(c.state.theta_d[0] <= limit + 1e-12 && c.state.theta_d[1] >= -limit - 1e-12);
    assert!(
        (c.state.theta_d[0] - limit).abs() < 1e-2,
        "{:?}",
        c.state.theta_d
    );
}

#[test]
fn output_is_saturated_at_u_max() {
    let mut p = ControllerParams::default_configuration();
    p.u_max = 0.5;
    p.hodnn.supervisor.error_limit = 0.0;
    p.reference.init_from_y = false;
    let mut c = SampledController::new(p);
    c.advance(0.0, 0.001, &still([-5.0, 5.0])).unwrap();
    assert_eq!(c.state.output, [0.5, -0.5]);
    assert!(c.state.saturated);
    assert_eq!(c.saturation_fraction(), 1.0);
}

#[test]
fn the_alarm_is_raised_once_with_its_time() {
    let mut p = ControllerParams::default_configuration();
    p.error_threshold = 0.5;
    p.hodnn.supervisor.error_limit = 0.0;
    let mut c = SampledController::new(p);
    c.advance(0.0, 0.003, &still([0.0, 0.0])).unwrap();
    assert!(!c.state.alarm);
    c.advance(0.003, 0.002, &still([0.0, 2.0])).unwrap();
    assert!(c.state.alarm);
    assert_eq!(c.state.alarm_time, Some(0.003));
}

#[test]
fn external_command_is_tracked_with_unit_gain() {
    let mut p = ControllerParams::default_configuration();
    p.reference.source = ReferenceSource::External;
    p.hodnn.supervisor.error_limit = 0.0;
    let mut c = SampledController::new(p);
    let m = Measurement {
        y: [0.0; 2],
        command: [0.7, -0.2],
    };
    for k in 0..2500 {
        c.advance(k as f64 * 0.004, 0.004, &m).unwrap();
    }
    assert!((c.state.theta_d[0] - 0.7).abs() < 1e-4);
    assert!((c.state.theta_d[1] + 0.2).abs() < 1e-4);
}

#[test]
fn a_reinitialisation_takes_the_rates_from_the_difference_of_y() {
    let run = |reinit_rates: bool, second: [f64; 2]| {
        let mut p = ControllerParams::default_configuration();
        p.hodnn.supervisor.reinit_rates = reinit_rates;
        let mut c = SampledController::new(p);
        c.advance(0.0, 0.001, &still([0.1, -0.2])).unwrap();
        c.advance(0.001, 0.001, &still(second)).unwrap();
        c.state.hodnn.reinitialize_from(second);
        c.state.hodnn.x_hat
    };
    // y moved by (0.0005, −0.0010) rad in 1 ms: link and motor rates 0.5 and −1.0 rad/s.
    let second = [0.1005, -0.2010];
    let x = run(true, second);
    let want = [0.1005, -0.2010, 0.5, -1.0, 0.1005, -0.2010, 0.5, -1.0];
    for k in 0..8 {
        assert!((x[k] - want[k]).abs() < 1e-9, "{x:?}");
    }
    // Rates 0 without the option, and across a jump of y beyond the innovation limit.
    for x in [run(false, second), run(true, [0.1 + 0.6, -0.2])] {
        assert_eq!([x[2], x[3], x[6], x[7]], [0.0; 4]);
    }
}

#[test]
fn the_governor_divides_the_torque_by_its_factor_and_keeps_the_full_range() {
    let m = still([0.1, -0.2]);
    // The governor (D19) on, the slew limit (D24) off: the factor alone divides the torque.
    let mut p = ControllerParams::default_configuration();
    p.hodnn.governor.enabled = true;
    p.u_slew_rate = 0.0;
    let (mut a, _) = started_with(p);
    let mut b = a.clone();
    b.state.hodnn.governor.factor = [2.0, 4.0];
    a.advance(0.001, 0.001, &m).unwrap();
    b.advance(0.001, 0.001, &m).unwrap();
    let (ua, ub) = (a.state.output, b.state.output);
    assert!(
        ua.iter().all(|u| u.abs() > 1e-3 && u.abs() < 15.0),
        "{ua:?}"
    );
    assert_eq!(ub, [ua[0] / 2.0, ua[1] / 4.0]);
    // The observer is told the torque put out.
    assert_eq!(
        b.state.hodnn.u_applied,
        nalgebra::Vector2::new(ub[0], ub[1])
    );
    // Far from the reference the law saturates at ±λ·u_max: the arm still gets ±u_max.
    // (The reference at 0, not restarted at the arm.)
    let mut p = ControllerParams::default_configuration();
    p.hodnn.governor.enabled = true;
    p.hodnn.supervisor.error_limit = 0.0;
    p.reference.init_from_y = false;
    let mut c = SampledController::new(p);
    c.state.hodnn.governor.factor = [2.0, 4.0];
    c.advance(0.0, 0.001, &still([-5.0, 2.5])).unwrap();
    // Joint 1: the law asks for more than 2 × 15 N·m, the arm gets 15 N·m.
    assert_eq!(c.state.output[0], 15.0);
    assert!(c.state.saturated);
}

#[test]
fn a_chattering_torque_starts_a_governor_episode_logged_as_a_supervisor_action() {
    // The governor (D19) is off by default: switched on here, and the slew limit (D24), which
    // keeps a torque from chattering at all, off.
    let mut p = ControllerParams::default_configuration();
    assert!(!p.hodnn.governor.enabled);
    p.hodnn.governor.enabled = true;
    p.u_slew_rate = 0.0;
    p.hodnn.supervisor.error_limit = 0.0;
    let mut c = SampledController::new(p.clone());
    c.advance(0.0, 0.001, &still([0.0, 0.0])).unwrap();
    let mut episodes = vec![];
    for k in 1..300 {
        // u alternating between ±15 N·m: 30 000 N·m/s of chatter.
        c.state.output = if k % 2 == 0 {
            [15.0, -15.0]
        } else {
            [-15.0, 15.0]
        };
        let t = k as f64 * 0.001;
        let r = c.advance(t, 0.001, &still(c.state.theta_d)).unwrap();
        if let Some((t, SupervisorCause::Governor(o, level))) = r.first {
            episodes.push((t, o, level));
        }
    }
    assert_eq!(episodes.len(), 1, "{episodes:?}");
    let (t, _, level) = episodes[0];
    assert!(
        level > p.hodnn.governor.threshold && t < 0.02,
        "{episodes:?}"
    );
    assert_eq!(c.state.supervisor_actions, 1);
    let factor = c.state.hodnn.governor.factor;
    assert!(
        factor
            .iter()
            .all(|l| *l > 1.5 && *l <= p.hodnn.governor.max_factor),
        "{factor:?}"
    );
    // Off: the factor stays 1 whatever u does.
    p.hodnn.governor.enabled = false;
    let mut off = SampledController::new(p);
    for k in 0..300 {
        off.state.output = if k % 2 == 0 {
            [15.0, -15.0]
        } else {
            [-15.0, 15.0]
        };
        off.advance(k as f64 * 0.001, 0.001, &still([0.0, 0.0]))
            .unwrap();
    }
    assert_eq!(off.state.hodnn.governor.factor, [1.0; 2]);
    assert_eq!(off.state.supervisor_actions, 0);
}

#[test]
fn a_square_wave_edge_inside_a_step_is_taken_at_its_time() {
    // Steps of 1.5 ms put the edge at 10 s inside the step [9.999, 10.0005): θd at the end of
    // every step is the same as with 0.5 ms steps, which land on the edge.
    let params = ControllerParams {
        law: ControlLaw::Pd,
        ..ControllerParams::default_configuration()
    };
    let run = |h: f64, stop: f64| {
        let mut c = SampledController::new(params.clone());
        let n = (stop / h).round() as u64;
        for k in 0..n {
            c.advance(k as f64 * h, h, &still([0.0; 2])).unwrap();
        }
        c.state.theta_d
    };
    let coarse = run(0.0015, 10.5);
    let fine = run(0.0005, 10.5);
    for j in 0..2 {
        assert!(
            (coarse[j] - fine[j]).abs() < 1e-12,
            "{coarse:?} vs {fine:?}"
        );
    }
}

#[test]
fn the_torque_put_out_changes_at_most_by_the_slew_rate_and_the_observer_is_told() {
    let p = ControllerParams::default_configuration();
    let slew = p.u_slew_rate;
    assert!(slew > 0.0);
    // The arm at rest at the reference (an external command of 0), then its measured angles
    // jump by 0.05 rad: the law answers with a jump of u.
    let run = |slew: f64| {
        let mut q = p.clone();
        q.u_slew_rate = slew;
        q.reference.source = crate::reference::ReferenceSource::External;
        let mut c = SampledController::new(q);
        let mut out = vec![];
        for k in 0..20 {
            let y = if k < 5 { [0.0, 0.0] } else { [0.05, -0.05] };
            c.advance(k as f64 * 0.002, 0.002, &still(y)).unwrap();
            out.push(c.state.output);
            assert_eq!(
                c.state.hodnn.u_applied,
                nalgebra::Vector2::new(c.state.output[0], c.state.output[1])
            );
        }
        out
    };
    let limited = run(slew);
    for w in limited.windows(2) {
        for (now, before) in w[1].iter().zip(&w[0]) {
            assert!((now - before).abs() <= slew * 0.002 * (1.0 + 1e-12) + 1e-12);
        }
    }
    // Without the limit the same law jumps by more than the limit allows at some step.
    let free = run(0.0);
    assert!(
        free.windows(2)
            .any(|w| (0..2).any(|j| (w[1][j] - w[0][j]).abs() > 2.0 * slew * 0.002)),
        "{free:?}"
    );
}

/// The default controller on a plant that is its identifier's own model (the fit's ĝ2 until
/// `edge`, ĝ2's factor `after` from it), 1 ms steps from `from` to `to`; the plant's state is
/// carried in `x`.
fn on_own_model(
    c: &mut SampledController,
    x: &mut crate::hodnn::Vec8,
    from: f64,
    to: f64,
    edge: f64,
    after: f64,
) {
    let fit = c.params.hodnn.identifier.clone();
    let mut plant = fit.clone();
    let n = ((to - from) / 1e-3).round() as usize;
    for k in 0..n {
        let t = from + k as f64 * 1e-3;
        c.advance(t, 1e-3, &still([x[0], x[1]])).unwrap();
        set_g2_factor(&mut plant, &fit, if t >= edge { after } else { 1.0 });
        let u = c.state.output;
        *x = crate::edge_read::model_step(&plant, x, &nalgebra::Vector2::new(u[0], u[1]), 1e-3);
    }
}

#[test]
fn an_edge_is_read_the_controller_re_run_and_the_programme_solved_and_all_of_it_is_fmu_state() {
    use flexible_joint_common::codec::{Codec, Reader};
    // The square wave's second edge at 2 s: the arm accelerates, and the payload comes 50 ms
    // later (ĝ2 acts on the spring's deflection: at rest an edge does not show).
    let mut p = ControllerParams::default_configuration();
    p.edge.read = true;
    assert!(p.edge.rerun && p.edge.programme);
    p.reference.period = 4.0;
    let mut c = SampledController::new(p);
    let mut x = crate::hodnn::Vec8::zeros();
    on_own_model(&mut c, &mut x, 0.0, 2.2, 2.05, 0.5);
    let [reads, reruns, solves, _] = c.edge_counts();
    assert_eq!((reads, reruns), (1, 1), "the edge at 2.05 s read once");
    assert!(solves > 0);
    assert!(c
        .edge_state()
        .read_time
        .is_some_and(|t| t > 2.05 && t < 2.08));
    // Mid-programme: the state encoded, decoded, and both run on give the same bits.
    let mut bytes = vec![];
    c.encode(&mut bytes);
    let mut d = SampledController::decode(&mut Reader::new(&bytes)).unwrap();
    let mut xd = x;
    on_own_model(&mut c, &mut x, 2.2, 2.6, 2.05, 0.5);
    on_own_model(&mut d, &mut xd, 2.2, 2.6, 2.05, 0.5);
    assert_eq!(c.state, d.state);
    assert_eq!(c.edge_state(), d.edge_state());
    assert!(c.edge_counts()[2] > solves, "the programme went on");
    // The read's hold is over: ĝ2 is the fit's again (set at each sample instant, then one
    // step of the adaptation (9)).
    assert_eq!(c.edge_state().read_time, None);
    let (now, fit) = (
        c.state.hodnn.identifier.theta_g[1],
        c.params.hodnn.identifier.theta_g[1],
    );
    for o in 0..2 {
        for q in 0..2 {
            assert!(
                (now[o][q] / fit[o][q] - 1.0).abs() < 1e-5,
                "{now:?} {fit:?}"
            );
        }
    }
}

#[test]
fn a_re_run_with_the_factors_the_steps_had_gives_back_the_same_state() {
    let mut p = ControllerParams::default_configuration();
    p.edge.read = true;
    let mut c = SampledController::new(p);
    let mut x = crate::hodnn::Vec8::zeros();
    on_own_model(&mut c, &mut x, 0.0, 2.5, 100.0, 1.0);
    assert_eq!(c.edge_counts(), [0; 4]);
    let before = c.state.clone();
    c.rerun(2.5 - 0.033, 1.0);
    assert_eq!(c.edge_counts()[1], 1, "re-run from a snapshot");
    assert_eq!(*c.state, *before);
    // Another factor from the onset on changes the state.
    c.rerun(2.5 - 0.033, 0.5);
    assert_ne!(c.state.hodnn.x_hat, before.hodnn.x_hat);
}
