//! The controller FMU's model: its binding, its timing as a master sees it, its reports.

use super::*;
use flexible_joint_fmu::md::flexible_joint_controller::vr;

/// What the last step reports, with the report category on.
fn reported(m: &mut ControllerFmu) -> Vec<String> {
    let mut out = Vec::new();
    m.report(Some(&mut |text: &str| out.push(text.to_string())));
    out
}

fn initialized() -> ControllerFmu {
    let mut m = ControllerFmu::new();
    m.exit_initialization(0.0).unwrap();
    m
}

#[test]
fn every_variable_is_bound_to_the_model_description() {
    flexible_joint_fmu::bindings_check::check_bindings::<ControllerFmu>();
}

#[test]
fn u_read_before_or_after_the_measurement_is_set_is_the_same() {
    // The Gauss-Seidel and the Jacobi order differ only in whether u is read before or after y
    // is set: both read the same u, so both give the same loop.
    let mut m = initialized();
    m.set_real(vr::Y1, -1.0);
    m.do_step(0.0, 0.001).unwrap();
    let before = [m.get_real(vr::U1), m.get_real(vr::U2)];
    m.set_real(vr::Y1, 0.7);
    m.set_real(vr::Y2, -0.4);
    let after = [m.get_real(vr::U1), m.get_real(vr::U2)];
    assert_eq!(before, after);
    assert!(
        before[0].unwrap() > 0.0,
        "a negative link angle asks for positive torque"
    );
}

#[test]
fn u_is_zero_until_the_first_step() {
    let mut m = initialized();
    m.set_real(vr::Y1, -1.0);
    assert_eq!(m.get_real(vr::U1), Some(0.0));
}

#[test]
fn a_step_beyond_the_longest_served_is_refused_before_anything_is_computed() {
    let m = initialized();
    assert!(m.check_step(0.004).is_ok());
    let why = m.check_step(0.005).unwrap_err();
    assert!(
        why.contains("the largest step this controller serves is 0.004 s"),
        "{why}"
    );
}

#[test]
fn every_field_the_validation_can_name_is_a_parameter() {
    type Spoil = fn(&mut ControllerParams);
    let cases: [(&str, Spoil); 6] = [
        ("sample_period", |p| p.sample_period = 0.0),
        ("max_communication_step", |p| p.max_communication_step = 0.0),
        ("u_max", |p| p.u_max = 0.0),
        ("reference.pole", |p| p.reference.pole = 0.0),
        ("reference.period", |p| p.reference.period = 0.0),
        ("pd.derivative_time_constant", |p| {
            p.pd.derivative_time_constant = -1.0
        }),
    ];
    for (name, spoil) in cases {
        assert!(DESCRIPTION.by_name(name).is_some(), "{name}");
        let mut m = ControllerFmu::new();
        spoil(&mut m.controller.params);
        let failure = m.exit_initialization(0.0).unwrap_err();
        assert!(
            failure.message.starts_with(&format!("parameter '{name}'")),
            "{name}: {}",
            failure.message
        );
    }
}

#[test]
fn the_alarm_is_reported_once_with_the_time() {
    let mut m = ControllerFmu::new();
    m.set_real(vr::ERROR_THRESHOLD, 0.5);
    m.set_real(vr::SUPERVISOR_ERROR_LIMIT, 0.0);
    m.exit_initialization(0.0).unwrap();
    m.do_step(0.0, 0.002).unwrap();
    m.set_real(vr::Y2, 2.0);
    m.do_step(0.002, 0.002).unwrap();
    let w = reported(&mut m);
    assert!(
        w[0].starts_with("tracking error passed error_threshold = 0.5 rad at t = 0.002"),
        "{w:?}"
    );
    m.do_step(0.004, 0.001).unwrap();
    assert!(reported(&mut m).is_empty());
    assert_eq!(m.get_boolean(vr::TRACKING_ALARM), Some(true));
}

#[test]
fn a_report_nobody_listens_to_is_forgotten() {
    let mut m = initialized();
    m.do_step(0.0, 0.001).unwrap();
    m.controller.state.hodnn.x_hat[0] = 10.0;
    m.do_step(0.001, 0.001).unwrap();
    m.report(None);
    assert!(reported(&mut m).is_empty());
    // Counted all the same.
    assert_eq!(m.get_integer(vr::SUPERVISOR_ACTIONS), Some(1));
}

#[test]
fn a_supervisor_action_is_reported_with_its_time_and_counted() {
    let mut m = initialized();
    m.do_step(0.0, 0.001).unwrap();
    reported(&mut m);
    m.controller.state.hodnn.x_hat[0] = 10.0; // far from y = 0: the innovation limit
    m.do_step(0.001, 0.001).unwrap();
    let w = reported(&mut m).join("; ");
    assert!(
        w.starts_with("supervisor action 1 at t = 0.001: observer innovation"),
        "{w}"
    );
    assert_eq!(m.get_integer(vr::SUPERVISOR_ACTIONS), Some(1));
    assert_eq!(m.get_real(vr::SUPERVISOR_LAST_TIME), Some(0.001));
    // The log stops after SUPERVISOR_LOG_LIMIT actions; the count goes on.
    for k in 2..=SUPERVISOR_LOG_LIMIT + 5 {
        m.controller.state.hodnn.x_hat[0] = 10.0;
        let t = k as f64 * 0.001;
        m.do_step(t, 0.001).unwrap();
        let w = reported(&mut m);
        assert_eq!(w.len() == 1, k <= SUPERVISOR_LOG_LIMIT, "{k}: {w:?}");
    }
    assert_eq!(
        m.get_integer(vr::SUPERVISOR_ACTIONS),
        Some(SUPERVISOR_LOG_LIMIT as i32 + 5)
    );
}
