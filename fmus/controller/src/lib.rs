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
use flexible_joint_controller::backstepping::{CrossTerm, DerivativeMode};
use flexible_joint_controller::observer::ObserverMode;
use flexible_joint_controller::reference::ReferenceSource;
use flexible_joint_controller::{
    ControlLaw, ControllerParams, ControllerState, Measurement, SampledController,
};
use flexible_joint_fmu::description::ModelDescription;
use flexible_joint_fmu::md::flexible_joint_controller::{vr, DESCRIPTION};
use flexible_joint_fmu::{FmuModel, ModelFailure};

flexible_joint_fmu::export_fmi2!(ControllerFmu);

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

/// The Real parameters, by value reference.
fn real_parameter(p: &mut ControllerParams, vr: u32) -> Option<&mut f64> {
    let h = &mut p.hodnn;
    Some(match vr {
        vr::SAMPLE_PERIOD => &mut p.sample_period,
        vr::U_MAX => &mut p.u_max,
        vr::REFERENCE_AMPLITUDE => &mut p.reference.amplitude,
        vr::REFERENCE_PERIOD => &mut p.reference.period,
        vr::REFERENCE_POLE => &mut p.reference.pole,
        vr::ERROR_THRESHOLD => &mut p.error_threshold,
        vr::PD_KP1 => &mut p.pd.kp[0],
        vr::PD_KP2 => &mut p.pd.kp[1],
        vr::PD_KD1 => &mut p.pd.kd[0],
        vr::PD_KD2 => &mut p.pd.kd[1],
        vr::PD_DERIVATIVE_TIME_CONSTANT => &mut p.pd.derivative_time_constant,
        vr::VSC_K_MAX => &mut h.adaptation.vsc_k_max,
        vr::G_PROJECTION_FRACTION => &mut h.adaptation.g_projection_fraction,
        vr::G_PROJECTION_DET_RATIO => &mut h.adaptation.g_projection_det_ratio,
        vr::A11 => &mut h.identifier.a[0][0],
        vr::A12 => &mut h.identifier.a[0][1],
        vr::A21 => &mut h.identifier.a[1][0],
        vr::A22 => &mut h.identifier.a[1][1],
        vr::A31 => &mut h.identifier.a[2][0],
        vr::A32 => &mut h.identifier.a[2][1],
        vr::A41 => &mut h.identifier.a[3][0],
        vr::A42 => &mut h.identifier.a[3][1],
        vr::KAPPA1 => &mut h.identifier.kappa[0],
        vr::KAPPA2 => &mut h.identifier.kappa[1],
        vr::KAPPA3 => &mut h.identifier.kappa[2],
        vr::KAPPA4 => &mut h.identifier.kappa[3],
        vr::THETA_H11 => &mut h.identifier.theta_h1[0],
        vr::THETA_H12 => &mut h.identifier.theta_h1[1],
        vr::THETA_H31 => &mut h.identifier.theta_h3[0],
        vr::THETA_H32 => &mut h.identifier.theta_h3[1],
        vr::THETA_H21_1 => &mut h.identifier.theta_h2[0][0],
        vr::THETA_H21_2 => &mut h.identifier.theta_h2[0][1],
        vr::THETA_H21_3 => &mut h.identifier.theta_h2[0][2],
        vr::THETA_H21_4 => &mut h.identifier.theta_h2[0][3],
        vr::THETA_H21_5 => &mut h.identifier.theta_h2[0][4],
        vr::THETA_H21_6 => &mut h.identifier.theta_h2[0][5],
        vr::THETA_H21_7 => &mut h.identifier.theta_h2[0][6],
        vr::THETA_H21_8 => &mut h.identifier.theta_h2[0][7],
        vr::THETA_H21_9 => &mut h.identifier.theta_h2[0][8],
        vr::THETA_H22_1 => &mut h.identifier.theta_h2[1][0],
        vr::THETA_H22_2 => &mut h.identifier.theta_h2[1][1],
        vr::THETA_H22_3 => &mut h.identifier.theta_h2[1][2],
        vr::THETA_H22_4 => &mut h.identifier.theta_h2[1][3],
        vr::THETA_H22_5 => &mut h.identifier.theta_h2[1][4],
        vr::THETA_H22_6 => &mut h.identifier.theta_h2[1][5],
        vr::THETA_H22_7 => &mut h.identifier.theta_h2[1][6],
        vr::THETA_H22_8 => &mut h.identifier.theta_h2[1][7],
        vr::THETA_H22_9 => &mut h.identifier.theta_h2[1][8],
        vr::THETA_H41_1 => &mut h.identifier.theta_h4[0][0],
        vr::THETA_H41_2 => &mut h.identifier.theta_h4[0][1],
        vr::THETA_H41_3 => &mut h.identifier.theta_h4[0][2],
        vr::THETA_H41_4 => &mut h.identifier.theta_h4[0][3],
        vr::THETA_H42_1 => &mut h.identifier.theta_h4[1][0],
        vr::THETA_H42_2 => &mut h.identifier.theta_h4[1][1],
        vr::THETA_H42_3 => &mut h.identifier.theta_h4[1][2],
        vr::THETA_H42_4 => &mut h.identifier.theta_h4[1][3],
        vr::THETA_G111 => &mut h.identifier.theta_g[0][0][0],
        vr::THETA_G112 => &mut h.identifier.theta_g[0][0][1],
        vr::THETA_G121 => &mut h.identifier.theta_g[0][1][0],
        vr::THETA_G122 => &mut h.identifier.theta_g[0][1][1],
        vr::THETA_G211 => &mut h.identifier.theta_g[1][0][0],
        vr::THETA_G212 => &mut h.identifier.theta_g[1][0][1],
        vr::THETA_G221 => &mut h.identifier.theta_g[1][1][0],
        vr::THETA_G222 => &mut h.identifier.theta_g[1][1][1],
        vr::THETA_G311 => &mut h.identifier.theta_g[2][0][0],
        vr::THETA_G312 => &mut h.identifier.theta_g[2][0][1],
        vr::THETA_G321 => &mut h.identifier.theta_g[2][1][0],
        vr::THETA_G322 => &mut h.identifier.theta_g[2][1][1],
        vr::THETA_G411 => &mut h.identifier.theta_g[3][0][0],
        vr::THETA_G412 => &mut h.identifier.theta_g[3][0][1],
        vr::THETA_G421 => &mut h.identifier.theta_g[3][1][0],
        vr::THETA_G422 => &mut h.identifier.theta_g[3][1][1],
        vr::L1 => &mut h.observer.l[0],
        vr::L2 => &mut h.observer.l[1],
        vr::L3 => &mut h.observer.l[2],
        vr::L4 => &mut h.observer.l[3],
        vr::ETA => &mut h.observer.eta,
        vr::OBSERVER_POLE1 => &mut h.observer.poles[0],
        vr::OBSERVER_POLE2 => &mut h.observer.poles[1],
        vr::OBSERVER_POLE3 => &mut h.observer.poles[2],
        vr::OBSERVER_POLE4 => &mut h.observer.poles[3],
        vr::C1 => &mut h.backstepping.c[0],
        vr::C2 => &mut h.backstepping.c[1],
        vr::C3 => &mut h.backstepping.c[2],
        vr::C4 => &mut h.backstepping.c[3],
        vr::MU1 => &mut h.backstepping.mu[0],
        vr::MU2 => &mut h.backstepping.mu[1],
        vr::MU3 => &mut h.backstepping.mu[2],
        vr::MU4 => &mut h.backstepping.mu[3],
        vr::G111U => &mut h.backstepping.g_upper[0][0][0],
        vr::G112U => &mut h.backstepping.g_upper[0][0][1],
        vr::G121U => &mut h.backstepping.g_upper[0][1][0],
        vr::G122U => &mut h.backstepping.g_upper[0][1][1],
        vr::G211U => &mut h.backstepping.g_upper[1][0][0],
        vr::G212U => &mut h.backstepping.g_upper[1][0][1],
        vr::G221U => &mut h.backstepping.g_upper[1][1][0],
        vr::G222U => &mut h.backstepping.g_upper[1][1][1],
        vr::G311U => &mut h.backstepping.g_upper[2][0][0],
        vr::G312U => &mut h.backstepping.g_upper[2][0][1],
        vr::G321U => &mut h.backstepping.g_upper[2][1][0],
        vr::G322U => &mut h.backstepping.g_upper[2][1][1],
        vr::JACOBIAN_STEP => &mut h.observer.jacobian_step,
        vr::GAMMA_K => &mut h.adaptation.gamma_k,
        vr::SIGMA_K => &mut h.adaptation.sigma_k,
        vr::GAMMA_H => &mut h.adaptation.gamma_h,
        vr::SIGMA_H => &mut h.adaptation.sigma_h,
        vr::GAMMA_G => &mut h.adaptation.gamma_g,
        vr::SIGMA_G => &mut h.adaptation.sigma_g,
        vr::ADAPT_DEADBAND => &mut h.adaptation.deadband,
        vr::REFERENCE_JERK_TAU => &mut h.backstepping.reference_jerk_tau,
        vr::U_FILTER_TAU => &mut h.u_filter_tau,
        _ => return None,
    })
}

/// The Boolean parameters, by value reference.
fn boolean_parameter(p: &mut ControllerParams, vr: u32) -> Option<&mut bool> {
    let h = &mut p.hodnn;
    Some(match vr {
        vr::G_PROJECTION => &mut h.adaptation.g_projection,
        vr::OBSERVER_INIT_FROM_Y => &mut h.observer.init_from_y,
        vr::F2_MOTOR_RATE_TERMS => &mut h.identifier.f2_motor_rate_terms,
        vr::ADAPT_KINEMATIC_ROWS => &mut h.adaptation.kinematic_rows,
        vr::VSC_ENABLED => &mut h.backstepping.vsc_enabled,
        vr::LEAK_TO_INITIAL => &mut h.adaptation.leak_to_initial,
        _ => return None,
    })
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

    fn set_measurement(&mut self, update: impl FnOnce(&mut Measurement)) {
        self.fresh = true;
        let before = self.measurement;
        update(&mut self.measurement);
        if self.measurement != before {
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

    fn get_real(&mut self, vr: u32) -> Option<f64> {
        let m = self.measurement;
        if let Some(v) = match vr {
            vr::Y1 => Some(m.y[0]),
            vr::Y2 => Some(m.y[1]),
            vr::R1 => Some(m.command[0]),
            vr::R2 => Some(m.command[1]),
            _ => None,
        } {
            return Some(v);
        }
        if let Some(slot) = real_parameter(&mut self.controller.params, vr) {
            return Some(*slot);
        }
        // θd at the present time is the prefilter's state now (it depends on no input), and
        // the tracking error is the present y against it.
        let theta_d = |i: usize| self.controller.state.reference[i].derivatives()[0];
        match vr {
            vr::THETA_D1 => return Some(theta_d(0)),
            vr::THETA_D2 => return Some(theta_d(1)),
            vr::TRACKING_ERROR1 => return Some(m.y[0] - theta_d(0)),
            vr::TRACKING_ERROR2 => return Some(m.y[1] - theta_d(1)),
            _ => {}
        }
        let s = self.view();
        let h = &s.hodnn;
        Some(match vr {
            vr::U1 => s.output[0],
            vr::U2 => s.output[1],
            vr::XHAT11 => h.x_hat[0],
            vr::XHAT12 => h.x_hat[1],
            vr::XHAT21 => h.x_hat[2],
            vr::XHAT22 => h.x_hat[3],
            vr::XHAT31 => h.x_hat[4],
            vr::XHAT32 => h.x_hat[5],
            vr::XHAT41 => h.x_hat[6],
            vr::XHAT42 => h.x_hat[7],
            vr::ZETA1 => h.xi[0],
            vr::ZETA2 => h.xi[1],
            vr::F21_HAT => h.diag.f2_hat[0],
            vr::F22_HAT => h.diag.f2_hat[1],
            vr::E11 => h.diag.e[0][0],
            vr::E12 => h.diag.e[0][1],
            vr::E21 => h.diag.e[1][0],
            vr::E22 => h.diag.e[1][1],
            vr::E31 => h.diag.e[2][0],
            vr::E32 => h.diag.e[2][1],
            vr::E41 => h.diag.e[3][0],
            vr::E42 => h.diag.e[3][1],
            vr::DET_G2_HAT => h.diag.det_g2,
            vr::DET_G4_HAT => h.diag.det_g4,
            vr::THETA_H_NORM => h.weight_norms().0,
            vr::THETA_G_NORM => h.weight_norms().1,
            vr::VSC_GAIN_MAX => h.vsc_gain_max(),
            vr::SATURATION_FRACTION => s.saturation_fraction(),
            _ => return None,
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
        let p = &self.controller.params;
        Some(match vr {
            vr::CONTROL_LAW => i32::from(p.law),
            vr::REFERENCE_SOURCE => i32::from(p.reference.source),
            vr::OBSERVER_MODE => i32::from(p.hodnn.observer.mode),
            vr::CROSS_TERM => i32::from(p.hodnn.backstepping.cross_term),
            vr::DERIVATIVE_MODE => i32::from(p.hodnn.backstepping.derivative_mode),
            vr::JACOBIAN_PERIOD => {
                i32::try_from(p.hodnn.observer.jacobian_period).unwrap_or(i32::MAX)
            }
            _ => return None,
        })
    }

    fn set_integer(&mut self, vr: u32, value: i32) -> bool {
        // The XML's min/max restrict the values; the layer checked them.
        let p = &mut self.controller.params;
        match vr {
            vr::CONTROL_LAW => p.law = ControlLaw::try_from(value).unwrap_or(ControlLaw::Hodnn),
            vr::REFERENCE_SOURCE => {
                p.reference.source =
                    ReferenceSource::try_from(value).unwrap_or(ReferenceSource::SquareWave)
            }
            vr::OBSERVER_MODE => {
                p.hodnn.observer.mode =
                    ObserverMode::try_from(value).unwrap_or(ObserverMode::Continuous)
            }
            vr::CROSS_TERM => {
                p.hodnn.backstepping.cross_term =
                    CrossTerm::try_from(value).unwrap_or(CrossTerm::PaperBound)
            }
            // The XML's min (1) keeps the value positive.
            vr::JACOBIAN_PERIOD => p.hodnn.observer.jacobian_period = value.max(1) as u64,
            vr::DERIVATIVE_MODE => {
                p.hodnn.backstepping.derivative_mode =
                    DerivativeMode::try_from(value).unwrap_or(DerivativeMode::ModelFlowPrevU)
            }
            _ => return false,
        }
        self.parameters_changed();
        true
    }

    fn get_boolean(&mut self, vr: u32) -> Option<bool> {
        if let Some(b) = boolean_parameter(&mut self.controller.params, vr) {
            return Some(*b);
        }
        match vr {
            vr::SATURATED => Some(self.view().saturated),
            vr::TRACKING_ALARM => Some(self.view().alarm),
            _ => None,
        }
    }

    fn set_boolean(&mut self, vr: u32, value: bool) -> bool {
        match boolean_parameter(&mut self.controller.params, vr) {
            Some(slot) => {
                *slot = value;
                self.parameters_changed();
                true
            }
            None => false,
        }
    }

    fn exit_initialization(&mut self, start_time: f64) -> Result<(), ModelFailure> {
        if let Err((name, value, reason)) = self.controller.params.validate() {
            return Err(ModelFailure::error(format!(
                "parameter '{name}' = {value}: {reason}"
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
