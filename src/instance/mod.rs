//! The generic FMI 2.0 Co-Simulation instance, written once for every model.
//!
//! [`Instance`] owns a model, the state machine, the logger and the experiment's times. It
//! checks every call against the state machine and every argument against the variable table
//! generated from the model description, and answers refused calls with fmi2Error and a log
//! message naming the function, the variable and the value. A refused call changes nothing:
//! the instance stays in the state it was in, with the values it had.

use crate::description::ModelDescription;
use crate::fmi2::Fmi2Status;
use crate::logger::{Category, Logger};
use crate::state::{Call, State};
use flexible_joint_common::codec::Codec;

mod snapshot;
mod values;

pub use snapshot::{Snapshot, SERIALIZED_STATE_MAGIC, SERIALIZED_STATE_VERSION};

/// Why a model could not do what it was asked.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelFailure {
    /// fmi2Discard (the step was not taken, the instance can still be read, terminated or
    /// reset) or fmi2Error.
    pub status: Fmi2Status,
    pub message: String,
}

impl ModelFailure {
    pub fn discard(message: String) -> Self {
        ModelFailure {
            status: Fmi2Status::Discard,
            message,
        }
    }

    pub fn error(message: String) -> Self {
        ModelFailure {
            status: Fmi2Status::Error,
            message,
        }
    }
}

/// What a model provides to the FMI layer. Value references passed in are known to exist and
/// to be of the method's base type; `None`/`false` means "not implemented" (a defect, reported
/// as fmi2Error; a test of each model checks that every variable is implemented).
pub trait FmuModel: Send + Clone + Codec + 'static {
    fn description() -> &'static ModelDescription;
    /// A model with every variable at its start value.
    fn new() -> Self;
    fn get_real(&mut self, vr: u32) -> Option<f64>;
    fn set_real(&mut self, vr: u32, value: f64) -> bool;
    fn get_integer(&mut self, vr: u32) -> Option<i32>;
    fn set_integer(&mut self, vr: u32, value: i32) -> bool;
    fn get_boolean(&mut self, vr: u32) -> Option<bool>;
    fn set_boolean(&mut self, vr: u32, value: bool) -> bool;
    /// Checks the parameters and sets the initial state at `start_time`.
    fn exit_initialization(&mut self, start_time: f64) -> Result<(), ModelFailure>;
    /// Advances from `t` (the FMU's time) by `h` with the inputs held.
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), ModelFailure>;
    /// Checks, before anything is computed, that a step of `h` is one the model can take (for
    /// example not so long that its internal steps would not finish in reasonable time). An
    /// `Err` refuses the step with fmi2Error and changes nothing.
    fn check_step(&self, _h: f64) -> Result<(), String> {
        Ok(())
    }
    /// A warning raised by the last step (logged, and `fmi2DoStep` answers fmi2Warning).
    fn take_warning(&mut self) -> Option<String> {
        None
    }
}

/// The tolerance for `currentCommunicationPoint` against the FMU's own time: a master that adds
/// step sizes in floating point drifts by a few ulps per step.
fn same_time(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1.0)
}

/// One FMU instance.
pub struct Instance<M: FmuModel> {
    logger: Logger,
    state: State,
    start_time: f64,
    stop_time: Option<f64>,
    time: f64,
    model: M,
}

impl<M: FmuModel> Instance<M> {
    pub fn new(logger: Logger) -> Self {
        Instance {
            logger,
            state: State::Instantiated,
            start_time: 0.0,
            stop_time: None,
            time: 0.0,
            model: M::new(),
        }
    }
    pub fn model(&self) -> &M {
        &self.model
    }
    pub(crate) fn description(&self) -> &'static ModelDescription {
        M::description()
    }
    /// Logs `message` prefixed by the function name and returns `status`.
    pub(crate) fn refuse(
        &self,
        status: Fmi2Status,
        function: &str,
        message: std::fmt::Arguments,
    ) -> Fmi2Status {
        if self.logger.is_enabled(Category::for_status(status)) {
            self.logger.log(
                status,
                Category::for_status(status),
                &format!("{function}: {message}"),
            );
        }
        status
    }
    /// The state-machine check of every function.
    pub(crate) fn check(&self, call: Call, function: &str) -> Result<(), Fmi2Status> {
        if call.is_allowed_in(self.state) {
            return Ok(());
        }
        let allowed: Vec<&str> = State::ALL
            .iter()
            .filter(|s| call.is_allowed_in(**s))
            .map(|s| s.name())
            .collect();
        Err(self.refuse(
            Fmi2Status::Error,
            function,
            format_args!(
                "illegal call sequence: not allowed in state {} (allowed in: {})",
                self.state.name(),
                if allowed.is_empty() {
                    "no state this FMU enters".to_string()
                } else {
                    allowed.join(", ")
                }
            ),
        ))
    }
    /// The importer's logger and its switches.
    pub fn logger(&self) -> &Logger {
        &self.logger
    }
    /// The state-machine state.
    pub fn state(&self) -> State {
        self.state
    }
    pub fn model_identifier(&self) -> &'static str {
        self.description().model_identifier
    }
    /// After a caught panic: only fmi2FreeInstance is accepted from now on.
    pub fn poison(&mut self) {
        self.state = State::Fatal;
    }
    /// Logs a refusal decided by the export layer (bad pointers) and returns `status`.
    pub fn refuse_call(&self, status: Fmi2Status, function: &str, message: &str) -> Fmi2Status {
        self.refuse(status, function, format_args!("{message}"))
    }
    /// The state-machine check of a function the export layer answers itself.
    pub fn check_call(&self, call: Call, function: &str) -> Fmi2Status {
        match self.check(call, function) {
            Ok(()) => Fmi2Status::Ok,
            Err(s) => s,
        }
    }
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Fmi2Status {
        const F: &str = "fmi2SetDebugLogging";
        if let Err(s) = self.check(Call::SetDebugLogging, F) {
            return s;
        }
        match self.logger.set_debug_logging(on, categories) {
            Ok(()) => Fmi2Status::Ok,
            Err(unknown) => {
                let known: Vec<&str> = Category::ALL.iter().map(|c| c.name()).collect();
                self.refuse(
                    Fmi2Status::Error,
                    F,
                    format_args!(
                        "unknown log category '{unknown}' (this FMU declares: {})",
                        known.join(", ")
                    ),
                )
            }
        }
    }
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Fmi2Status {
        const F: &str = "fmi2SetupExperiment";
        if let Err(s) = self.check(Call::SetupExperiment, F) {
            return s;
        }
        if let Some(tol) = tolerance {
            if !(tol.is_finite() && tol > 0.0) {
                return self.refuse(
                    Fmi2Status::Error,
                    F,
                    format_args!("tolerance {tol} is not finite and positive"),
                );
            }
        }
        if !start.is_finite() {
            return self.refuse(
                Fmi2Status::Error,
                F,
                format_args!("startTime {start} is not finite"),
            );
        }
        if let Some(stop) = stop {
            if !stop.is_finite() || stop < start {
                return self.refuse(
                    Fmi2Status::Error,
                    F,
                    format_args!("stopTime {stop} is not finite or before startTime {start}"),
                );
            }
        }
        self.start_time = start;
        self.stop_time = stop;
        self.time = start;
        Fmi2Status::Ok
    }
    pub fn enter_initialization_mode(&mut self) -> Fmi2Status {
        if let Err(s) = self.check(Call::EnterInitializationMode, "fmi2EnterInitializationMode") {
            return s;
        }
        self.state = State::InitializationMode;
        Fmi2Status::Ok
    }
    pub fn exit_initialization_mode(&mut self) -> Fmi2Status {
        const F: &str = "fmi2ExitInitializationMode";
        if let Err(s) = self.check(Call::ExitInitializationMode, F) {
            return s;
        }
        match self.model.exit_initialization(self.start_time) {
            Ok(()) => {
                self.time = self.start_time;
                self.state = State::StepComplete;
                if self.logger.is_enabled(Category::Events) {
                    self.logger.log(
                        Fmi2Status::Ok,
                        Category::Events,
                        &format!("{F}: initialized at t = {}", self.start_time),
                    );
                }
                Fmi2Status::Ok
            }
            // The parameters can still be corrected in initialization mode.
            Err(f) => self.refuse(
                f.status.max(Fmi2Status::Error),
                F,
                format_args!("{}", f.message),
            ),
        }
    }
    pub fn terminate(&mut self) -> Fmi2Status {
        if let Err(s) = self.check(Call::Terminate, "fmi2Terminate") {
            return s;
        }
        self.state = State::Terminated;
        Fmi2Status::Ok
    }
    pub fn reset(&mut self) -> Fmi2Status {
        if let Err(s) = self.check(Call::Reset, "fmi2Reset") {
            return s;
        }
        self.model = M::new();
        self.state = State::Instantiated;
        self.start_time = 0.0;
        self.stop_time = None;
        self.time = 0.0;
        Fmi2Status::Ok
    }
    pub fn do_step(&mut self, current: f64, step: f64) -> Fmi2Status {
        const F: &str = "fmi2DoStep";
        if let Err(s) = self.check(Call::DoStep, F) {
            return s;
        }
        if !(step.is_finite() && step > 0.0) {
            return self.refuse(
                Fmi2Status::Error,
                F,
                format_args!("communicationStepSize {step} is not finite and positive"),
            );
        }
        if !current.is_finite() || !same_time(current, self.time) {
            return self.refuse(
                Fmi2Status::Error,
                F,
                format_args!(
                    "currentCommunicationPoint {current} is not the FMU's time {} (the previous step ended there)",
                    self.time
                ),
            );
        }
        if let Some(stop) = self.stop_time {
            if current + step > stop && !same_time(current + step, stop) {
                return self.refuse(
                    Fmi2Status::Error,
                    F,
                    format_args!(
                        "a step of {step} from t = {current} passes the stop time {stop} given to fmi2SetupExperiment"
                    ),
                );
            }
        }
        if let Err(why) = self.model.check_step(step) {
            return self.refuse(
                Fmi2Status::Error,
                F,
                format_args!("communicationStepSize {step}: {why}; nothing was computed"),
            );
        }
        match self.model.do_step(current, step) {
            Ok(()) => {
                self.time = current + step;
                match self.model.take_warning() {
                    None => Fmi2Status::Ok,
                    Some(w) => self.refuse(Fmi2Status::Warning, F, format_args!("{w}")),
                }
            }
            Err(failure) => {
                self.state = if failure.status == Fmi2Status::Discard {
                    State::StepFailed
                } else {
                    State::Error
                };
                self.refuse(failure.status, F, format_args!("{}", failure.message))
            }
        }
    }
    /// The time the last successful step reached.
    pub fn last_successful_time(&self) -> f64 {
        self.time
    }
    /// A function whose capability flag is false: state check, then fmi2Error with the reason.
    pub fn unsupported(&mut self, function: &str, call: Call, reason: &str) -> Fmi2Status {
        if let Err(s) = self.check(call, function) {
            return s;
        }
        self.refuse(
            Fmi2Status::Error,
            function,
            format_args!("not supported: {reason}"),
        )
    }
}
