//! FlexibleJointController: the [`SampledController`] behind the variables of
//! `modelDescription/FlexibleJointController.xml`.
//!
//! The controller's outputs at a sample instant depend on the measurement of that instant
//! (direct feedthrough, declared in `<ModelStructure>`): a master that sets y1, y2 and then reads
//! u1, u2 gets u_k computed from y_k, without a sample of delay. The sample is computed on that
//! read into a tentative state, and `fmi2DoStep` commits it (or computes it, if no output was read).

use crate::codec::{Codec, DecodeError, Reader};
use crate::fmi::description::ModelDescription;
use crate::fmi::instance::{FmuModel, ModelFailure};
use crate::md::flexible_joint_controller::{vr, DESCRIPTION};
use crate::models::controller::{
    ControllerParams, ControllerState, Measurement, ReferenceSource, SampledController,
};

#[derive(Clone)]
pub struct ControllerFmu {
    controller: SampledController,
    measurement: Measurement,
    /// The sample due now, computed for `measurement` by an output read.
    tentative: Option<ControllerState>,
    time: f64,
    initialized: bool,
    warning: Option<String>,
}

/// The FMU state: everything but a pending warning (already logged when the state is taken).
impl Codec for ControllerFmu {
    fn encode(&self, out: &mut Vec<u8>) {
        self.controller.encode(out);
        self.measurement.encode(out);
        self.tentative.encode(out);
        self.time.encode(out);
        self.initialized.encode(out);
    }
    fn decode(r: &mut Reader) -> Result<Self, DecodeError> {
        Ok(ControllerFmu {
            controller: Codec::decode(r)?,
            measurement: Codec::decode(r)?,
            tentative: Codec::decode(r)?,
            time: Codec::decode(r)?,
            initialized: Codec::decode(r)?,
            warning: None,
        })
    }
}

fn real_parameter(p: &mut ControllerParams, vr: u32) -> Option<&mut f64> {
    Some(match vr {
        vr::SAMPLE_PERIOD => &mut p.sample_period,
        vr::U_MAX => &mut p.u_max,
        vr::REFERENCE_AMPLITUDE => &mut p.reference_amplitude,
        vr::REFERENCE_PERIOD => &mut p.reference_period,
        vr::REFERENCE_POLE => &mut p.reference_pole,
        vr::ERROR_THRESHOLD => &mut p.error_threshold,
        vr::PD_KP1 => &mut p.pd.kp[0],
        vr::PD_KP2 => &mut p.pd.kp[1],
        vr::PD_KD1 => &mut p.pd.kd[0],
        vr::PD_KD2 => &mut p.pd.kd[1],
        vr::PD_DERIVATIVE_TIME_CONSTANT => &mut p.pd.derivative_time_constant,
        _ => return None,
    })
}

impl ControllerFmu {
    /// The state whose outputs are visible now: the tentative sample if one is due at the
    /// present time, else the held state.
    fn view(&mut self) -> ControllerState {
        if !self.controller.sample_due_at(self.time) {
            return self.controller.state;
        }
        match self.tentative {
            Some(s) => s,
            None => {
                let s = self.controller.tentative(&self.measurement);
                self.tentative = Some(s);
                s
            }
        }
    }

    fn parameters_changed(&mut self) {
        self.tentative = None;
        if !self.initialized {
            self.controller.initialize(self.time);
        }
    }

    fn set_measurement(&mut self, update: impl FnOnce(&mut Measurement)) {
        let before = self.measurement;
        update(&mut self.measurement);
        if self.measurement != before {
            self.tentative = None;
        }
    }
}

impl FmuModel for ControllerFmu {
    fn description() -> &'static ModelDescription {
        &DESCRIPTION
    }

    fn new() -> Self {
        ControllerFmu {
            controller: SampledController::new(ControllerParams::paper()),
            measurement: Measurement {
                y: [0.0; 2],
                command: [0.0; 2],
            },
            tentative: None,
            time: 0.0,
            initialized: false,
            warning: None,
        }
    }

    fn get_real(&mut self, vr: u32) -> Option<f64> {
        let m = self.measurement;
        Some(match vr {
            vr::Y1 => m.y[0],
            vr::Y2 => m.y[1],
            vr::R1 => m.command[0],
            vr::R2 => m.command[1],
            vr::U1 => self.view().output[0],
            vr::U2 => self.view().output[1],
            vr::THETA_D1 => self.view().theta_d[0],
            vr::THETA_D2 => self.view().theta_d[1],
            vr::TRACKING_ERROR1 => self.view().tracking_error[0],
            vr::TRACKING_ERROR2 => self.view().tracking_error[1],
            vr::SATURATION_FRACTION => {
                let s = self.view();
                if s.samples == 0 {
                    0.0
                } else {
                    s.saturated_samples as f64 / s.samples as f64
                }
            }
            _ => return real_parameter(&mut self.controller.params, vr).map(|v| *v),
        })
    }

    fn set_real(&mut self, vr: u32, value: f64) -> bool {
        match vr {
            vr::Y1 => self.set_measurement(|m| m.y[0] = value),
            vr::Y2 => self.set_measurement(|m| m.y[1] = value),
            vr::R1 => self.set_measurement(|m| m.command[0] = value),
            vr::R2 => self.set_measurement(|m| m.command[1] = value),
            _ => match real_parameter(&mut self.controller.params, vr) {
                Some(slot) => {
                    *slot = value;
                    self.parameters_changed();
                }
                None => return false,
            },
        }
        true
    }

    fn get_integer(&mut self, vr: u32) -> Option<i32> {
        match vr {
            vr::CONTROL_LAW => Some(1),
            vr::REFERENCE_SOURCE => Some(match self.controller.params.reference_source {
                ReferenceSource::SquareWave => 0,
                ReferenceSource::External => 1,
            }),
            _ => None,
        }
    }

    fn set_integer(&mut self, vr: u32, value: i32) -> bool {
        match vr {
            // Only the PD baseline exists so far; the XML restricts the value to 1.
            vr::CONTROL_LAW => {}
            vr::REFERENCE_SOURCE => {
                self.controller.params.reference_source = if value == 1 {
                    ReferenceSource::External
                } else {
                    ReferenceSource::SquareWave
                }
            }
            _ => return false,
        }
        self.parameters_changed();
        true
    }

    fn get_boolean(&mut self, vr: u32) -> Option<bool> {
        match vr {
            vr::SATURATED => Some(self.view().saturated),
            vr::TRACKING_ALARM => Some(self.view().alarm),
            _ => None,
        }
    }

    fn set_boolean(&mut self, _vr: u32, _value: bool) -> bool {
        false
    }

    fn exit_initialization(&mut self, start_time: f64) -> Result<(), ModelFailure> {
        if let Err((name, value, reason)) = self.controller.params.validate() {
            return Err(ModelFailure::error(format!(
                "parameter '{name}' = {value}: {reason}"
            )));
        }
        self.time = start_time;
        self.controller.initialize(start_time);
        self.tentative = None;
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
        let pre = if self.controller.sample_due_at(t) {
            self.tentative.take()
        } else {
            None
        };
        self.controller.advance(t, h, &self.measurement, pre);
        self.tentative = None;
        self.time = t + h;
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
        if let Some(bad) = s.output.iter().position(|u| !u.is_finite()) {
            return Err(ModelFailure::error(format!(
                "u{} became non-finite at t = {t}",
                bad + 1
            )));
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

    #[test]
    fn every_variable_is_bound_to_the_model_description() {
        crate::fmus::check_bindings::<ControllerFmu>();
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
