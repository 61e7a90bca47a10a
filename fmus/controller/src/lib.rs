//! The FlexibleJointController FMU: the [`SampledController`] behind the variables of
//! `modelDescription/FlexibleJointController.xml` (the crates `controller-fmi2` and
//! `controller-fmi3` export it with the FMI 2.0 and FMI 3.0 functions). It depends on the
//! controller's model only: the plant's code is out of its reach.
//!
//! No output depends on an input of the same instant but the tracking errors y − θd
//! (`dependencies` in `<ModelStructure>`): a step from t corrects the observer with the y set
//! at t, predicts it to t + h with the u held, and puts out u for t + h
//! ([`SampledController::advance`]). A master that sets y before it reads u and one that reads
//! every output first give the same loop. Every supervisor action is counted
//! (`supervisor_actions`); the step that took it answers OK (it did its work) and reports the
//! action with its time and cause under the log category `logSupervisor` (the first
//! [`SUPERVISOR_LOG_LIMIT`]), as it reports the reference passing `reference.limit` and the
//! tracking alarm: plain data until the importer, having switched the category on, is handed
//! the text. With the supervisor off, a step whose u is not finite is not taken: the outputs
//! keep the last good sample and the step answers Discard naming the cause and the time.

use flexible_joint_common::codec::{Codec, DecodeError, Reader};
use flexible_joint_controller::supervisor::SupervisorCause;
use flexible_joint_controller::{ControllerParams, Measurement, SampledController};
use flexible_joint_fmu::description::ModelDescription;
use flexible_joint_fmu::md::flexible_joint_controller::DESCRIPTION;
use flexible_joint_fmu::{FmuModel, ModelFailure};

#[derive(Clone)]
pub struct ControllerFmu {
    controller: SampledController,
    measurement: Measurement,
    time: f64,
    initialized: bool,
    /// What the last step has to report (see [`FmuModel::report`]).
    pending: Report,
    /// Supervisor actions logged so far (the log stops at [`SUPERVISOR_LOG_LIMIT`]; the count
    /// goes on).
    supervisor_logged: u64,
}

/// The most supervisor actions logged one by one.
pub const SUPERVISOR_LOG_LIMIT: u64 = 100;

/// The log category of the controller's reports (declared in its `<LogCategories>`).
pub const REPORT_CATEGORY: &str = "logSupervisor";

/// What one step has to report, as plain data (formatted only when the importer listens).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Report {
    /// The time the reference first passed `reference.limit`.
    clamped: Option<f64>,
    /// The tracking alarm: its time and the errors of both joints.
    alarm: Option<(f64, [f64; 2])>,
    /// The first supervisor action of the step: its number, time, cause, the measurement, and
    /// how many actions the step took.
    action: Option<(u64, f64, SupervisorCause, [f64; 2], u32)>,
}

/// A time for a message: at most nine decimals, no trailing zeros (0.059, not
/// 0.059000000000000004).
fn time_text(t: f64) -> String {
    let s = format!("{t:.9}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// A count as an FMI Integer (it saturates instead of wrapping).
fn saturating_i32(n: u64) -> i32 {
    i32::try_from(n).unwrap_or(i32::MAX)
}

/// The FMU state: everything but a pending report (every step hands its report on before it
/// returns, so none is pending when the state is taken).
impl Codec for ControllerFmu {
    fn encode(&self, out: &mut Vec<u8>) {
        self.controller.encode(out);
        self.measurement.encode(out);
        self.time.encode(out);
        self.initialized.encode(out);
        self.supervisor_logged.encode(out);
    }
    fn decode(r: &mut Reader) -> Result<Self, DecodeError> {
        Ok(ControllerFmu {
            controller: Codec::decode(r)?,
            measurement: Codec::decode(r)?,
            time: Codec::decode(r)?,
            initialized: Codec::decode(r)?,
            supervisor_logged: Codec::decode(r)?,
            pending: Report::default(),
        })
    }
}

impl ControllerFmu {
    fn parameters_changed(&mut self) {
        if !self.initialized {
            self.controller.initialize(self.time);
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
            time: 0.0,
            initialized: false,
            pending: Report::default(),
            supervisor_logged: 0,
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
        self.initialized = true;
        Ok(())
    }

    fn check_step(&self, h: f64) -> Result<(), String> {
        if self.controller.step_is_served(h) {
            return Ok(());
        }
        Err(format!(
            "the largest step this controller serves is {} s (max_communication_step = {} s, sample_period = {} s)",
            self.controller.longest_step(),
            self.controller.params.max_communication_step,
            self.controller.params.sample_period
        ))
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), ModelFailure> {
        self.time = t;
        let alarm_before = self.controller.state.alarm;
        let clamped_before = self.controller.state.reference_clamped_time.is_some();
        let report = self
            .controller
            .advance(t, h, &self.measurement)
            .map_err(|f| {
                ModelFailure::discard(format!(
                    "the control law failed at t = {}: {}; the outputs keep the last finite sample",
                    time_text(f.time),
                    f.cause
                ))
            })?;
        self.time = t + h;
        let s = &self.controller.state;
        self.pending = Report {
            clamped: s.reference_clamped_time.filter(|_| !clamped_before),
            alarm: (s.alarm && !alarm_before)
                .then(|| (s.alarm_time.unwrap_or(t), s.tracking_error)),
            // The number of the step's first action: the count before the step, plus one.
            action: report.first.map(|(time, cause)| {
                let first = s.supervisor_actions + 1 - u64::from(report.actions);
                (first, time, cause, s.y_sampled, report.actions)
            }),
        };
        Ok(())
    }

    const REPORT_CATEGORY: Option<&'static str> = Some(REPORT_CATEGORY);

    fn report(&mut self, log: Option<&mut dyn FnMut(&str)>) {
        let pending = std::mem::take(&mut self.pending);
        let Some(log) = log else {
            return;
        };
        let p = &self.controller.params;
        if let Some(at) = pending.clamped {
            let limit = p.reference.limit;
            log(&format!(
                "the reference passed reference.limit = {limit} rad at t = {}: theta_d is held within +-{limit} rad, the envelope the identifier's model serves",
                time_text(at)
            ));
        }
        if let Some((at, e)) = pending.alarm {
            log(&format!(
                "tracking error passed error_threshold = {} rad at t = {} (joint 1: {:.4} rad, joint 2: {:.4} rad)",
                p.error_threshold,
                time_text(at),
                e[0],
                e[1]
            ));
        }
        if let Some((number, time, cause, y, actions)) = pending.action {
            if self.supervisor_logged < SUPERVISOR_LOG_LIMIT {
                self.supervisor_logged += 1;
                let more = if actions > 1 {
                    format!(" ({actions} actions in this step)")
                } else {
                    String::new()
                };
                let last = if self.supervisor_logged == SUPERVISOR_LOG_LIMIT {
                    "; further actions are only counted (supervisor_actions)"
                } else {
                    ""
                };
                log(&format!(
                    "supervisor action {number} at t = {}: {cause} (y = [{:.4}, {:.4}]){more}{last}",
                    time_text(time),
                    y[0],
                    y[1]
                ));
            }
        }
    }
}

#[cfg(test)]
mod tests;
