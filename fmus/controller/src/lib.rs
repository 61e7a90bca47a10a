//! The FlexibleJointController FMU: the [`SampledController`] behind the variables of
//! `modelDescription/FlexibleJointController.xml`, and the FMI functions of its library. It
//! depends on the controller's model only: the plant's code is out of its reach.
//!
//! The controller's outputs at a sample instant depend on the measurement of that instant
//! (direct feedthrough, declared in `<ModelStructure>`): a master that sets y1, y2 and then reads
//! u1, u2 (Gauss-Seidel order) gets u_k computed from y_k, without a sample of delay. The sample
//! is computed on that read into a tentative state, and `fmi2DoStep` commits it (or computes it,
//! if no output was read). Until the master has set the measurement of the present instant, the
//! outputs are those of the last committed sample: a master that reads all outputs before it
//! sets any input (Jacobi order, e.g. libcosim) gets u_(k−1), a plain sample of delay, and never
//! a u computed from a stale y that the controller would then not apply. A sample whose u is not
//! finite is never shown: the outputs keep the last good sample and `fmi2DoStep` answers
//! fmi2Discard naming the cause and the time.

use flexible_joint_common::codec::{Codec, DecodeError, Reader};
use flexible_joint_controller::{
    ControllerParams, ControllerState, Measurement, SampledController,
};
use flexible_joint_fmu::description::ModelDescription;
use flexible_joint_fmu::md::flexible_joint_controller::DESCRIPTION;
use flexible_joint_fmu::{FmuModel, ModelFailure};

#[derive(Clone)]
pub struct ControllerFmu {
    controller: SampledController,
    measurement: Measurement,
    /// Whether the master has set the measurement since the last step.
    fresh: bool,
    time: f64,
    initialized: bool,
    warning: Option<String>,
    /// Whether the warning about communication steps longer than a sample was given.
    long_step_warned: bool,
}

/// The FMU state: everything but a pending warning (already logged when the state is taken).
impl Codec for ControllerFmu {
    fn encode(&self, out: &mut Vec<u8>) {
        self.controller.encode(out);
        self.measurement.encode(out);
        // The tentative sample (kept by the controller, not part of its own encoding).
        self.controller.prepared().cloned().encode(out);
        self.fresh.encode(out);
        self.time.encode(out);
        self.initialized.encode(out);
    }
    fn decode(r: &mut Reader) -> Result<Self, DecodeError> {
        let mut controller: SampledController = Codec::decode(r)?;
        let measurement = Codec::decode(r)?;
        controller.restore_prepared(Codec::decode(r)?);
        Ok(ControllerFmu {
            controller,
            measurement,
            fresh: Codec::decode(r)?,
            time: Codec::decode(r)?,
            initialized: Codec::decode(r)?,
            warning: None,
            long_step_warned: true,
        })
    }
}

impl ControllerFmu {
    /// The state whose outputs are visible now: the tentative sample if one is due at the
    /// present time, the measurement of the present time has been set, and its u is finite;
    /// else the last committed state.
    fn view(&mut self) -> &ControllerState {
        let due = self.fresh && self.controller.sample_due_at(self.time);
        if due && self.controller.prepared().is_none() {
            self.controller.prepare(&self.measurement);
        }
        match self.controller.prepared() {
            Some(s) if due && s.output.iter().all(|u| u.is_finite()) => s,
            _ => &self.controller.state,
        }
    }

    fn parameters_changed(&mut self) {
        self.controller.discard_prepared();
        if !self.initialized {
            self.controller.initialize(self.time);
        }
    }

    /// After y or r was set: the measurement of the present instant is there, and a tentative
    /// sample made for another one is dropped.
    fn input_set(&mut self, changed: bool) {
        self.fresh = true;
        if changed {
            self.controller.discard_prepared();
        }
    }
}

impl FmuModel for ControllerFmu {
    fn description() -> &'static ModelDescription {
        &DESCRIPTION
    }

    fn new() -> Self {
        ControllerFmu {
            controller: SampledController::new(ControllerParams::default_configuration()),
            measurement: Measurement {
                y: [0.0; 2],
                command: [0.0; 2],
            },
            fresh: false,
            time: 0.0,
            initialized: false,
            warning: None,
            long_step_warned: false,
        }
    }

    flexible_joint_fmu::flexible_joint_controller_binding!();

    fn exit_initialization(&mut self, start_time: f64) -> Result<(), ModelFailure> {
        if let Err((field, value, reason)) = self.controller.params.validate() {
            return Err(ModelFailure::error(format!(
                "parameter '{}' = {value}: {reason}",
                DESCRIPTION.parameter_name(field)
            )));
        }
        self.time = start_time;
        self.controller.initialize(start_time);
        self.controller.discard_prepared();
        self.initialized = true;
        Ok(())
    }

    fn check_step(&self, h: f64) -> Result<(), String> {
        if self.controller.step_is_tractable(h) {
            return Ok(());
        }
        Err(format!(
            "it spans more than {} sample instants of sample_period = {} s",
            SampledController::MAX_SAMPLES_PER_STEP,
            self.controller.params.sample_period
        ))
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), ModelFailure> {
        self.time = t;
        let alarm_before = self.controller.state.alarm;
        let prepared = self.controller.sample_due_at(t);
        self.fresh = false;
        if let Err(f) = self.controller.advance(t, h, &self.measurement, prepared) {
            return Err(ModelFailure::discard(format!(
                "the control law failed at t = {}: {}; the outputs keep the last finite sample",
                f.time, f.cause
            )));
        }
        self.time = t + h;
        let ts = self.controller.params.sample_period;
        if h > ts * (1.0 + 1e-6) && !self.long_step_warned {
            self.long_step_warned = true;
            self.warning = Some(format!(
                "the communication step {h} s spans {:.0} samples of sample_period = {ts} s: the plant receives only the u of the first, while the observer assumes every sample's u was applied; set sample_period to the communication step (the loop measured here diverges at 2 ms steps with 1 ms samples, and tracks at 2 ms with 2 ms)",
                (h / ts).ceil()
            ));
        }
        let s = &self.controller.state;
        if s.alarm && !alarm_before {
            self.warning = Some(format!(
                "tracking error passed error_threshold = {} rad at t = {} (joint 1: {:.4} rad, joint 2: {:.4} rad)",
                self.controller.params.error_threshold,
                s.alarm_time.unwrap_or(t),
                s.tracking_error[0],
                s.tracking_error[1]
            ));
        }
        Ok(())
    }

    fn take_warning(&mut self) -> Option<String> {
        self.warning.take()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use flexible_joint_fmu::md::flexible_joint_controller::vr;

    #[test]
    fn every_variable_is_bound_to_the_model_description() {
        flexible_joint_fmu::bindings_check::check_bindings::<ControllerFmu>();
    }

    #[test]
    fn u_responds_to_the_present_measurement_and_the_step_commits_it() {
        let mut m = ControllerFmu::new();
        m.exit_initialization(0.0).unwrap();
        m.set_real(vr::Y1, -1.0);
        let u_read = m.get_real(vr::U1).unwrap();
        assert!(
            u_read > 0.0,
            "a negative link angle asks for positive torque"
        );
        m.do_step(0.0, 0.001).unwrap();
        assert_eq!(m.controller.state.output[0], u_read);
        // Same as a controller that was never read before the step.
        let mut other = ControllerFmu::new();
        other.exit_initialization(0.0).unwrap();
        other.set_real(vr::Y1, -1.0);
        other.do_step(0.0, 0.001).unwrap();
        assert_eq!(other.controller.state, m.controller.state);
    }

    #[test]
    fn every_field_the_validation_can_name_is_a_parameter() {
        type Spoil = fn(&mut ControllerParams);
        let cases: [(&str, Spoil); 5] = [
            ("sample_period", |p| p.sample_period = 0.0),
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
    fn the_alarm_warns_once_with_the_time() {
        let mut m = ControllerFmu::new();
        m.set_real(vr::ERROR_THRESHOLD, 0.5);
        m.exit_initialization(0.0).unwrap();
        m.set_real(vr::Y2, 2.0);
        m.do_step(0.0, 0.002).unwrap();
        let w = m.take_warning().expect("a warning");
        assert!(w.contains("t = 0") && w.contains("0.5 rad"), "{w}");
        m.do_step(0.002, 0.001).unwrap();
        assert!(m.take_warning().is_none());
        assert_eq!(m.get_boolean(vr::TRACKING_ALARM), Some(true));
    }
}
