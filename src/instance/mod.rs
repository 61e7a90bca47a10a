//! The generic instance, written once for every model, for both FMI 2.0 and FMI 3.0 and for
//! both interfaces, Co-Simulation and Model Exchange ([`model_exchange`]).
//!
//! [`Instance`] owns a model, the state machine, the logger and the experiment's times. It
//! checks every call against the state machine of its [`Standard`] and every argument against
//! the variable table generated from the model description, and answers refused calls with
//! the Error status and a log message naming the function, the variable and the value. A
//! refused call changes no value; the instance stays in the state it was in (FMI 2.0), or moves
//! to Terminated where FMI 3.0 says every fmi3Error does.

use crate::description::ModelDescription;
use crate::logger::{Category, Logger};
use crate::standard::Standard;
use crate::state::{Call, Interface, State};
use crate::status::Status;
use flexible_joint_common::codec::Codec;
use std::cell::Cell;
use std::marker::PhantomData;

pub mod model_exchange;
mod snapshot;
mod values;

pub use model_exchange::DiscreteUpdate;

pub use snapshot::{Snapshot, SERIALIZED_STATE_MAGIC, SERIALIZED_STATE_VERSION};

/// Why a model could not do what it was asked.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelFailure {
    /// Discard (the step was not taken, the instance can still be read, terminated or reset)
    /// or Error.
    pub status: Status,
    pub message: String,
}

impl ModelFailure {
    pub fn discard(message: String) -> Self {
        ModelFailure {
            status: Status::Discard,
            message,
        }
    }

    pub fn error(message: String) -> Self {
        ModelFailure {
            status: Status::Error,
            message,
        }
    }
}

/// What a model provides to the FMI layer. Value references passed in are known to exist and
/// to be of the method's base type; `None`/`false` means "not implemented" (a defect, reported
/// as an error; a test of each model checks that every variable is implemented). The model
/// knows nothing of the version of the standard it is exported with.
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
    /// `Err` refuses the step with the Error status and changes nothing.
    fn check_step(&self, _h: f64) -> Result<(), String> {
        Ok(())
    }
    /// The category, declared in the model's `<LogCategories>`, of what a step that did its
    /// work reports while it goes on (an action of the model's own, a limit it met): the step
    /// answers OK, and the report reaches the importer only where that category is on.
    const REPORT_CATEGORY: Option<&'static str> = None;
    /// Hands what the last step has to report to `log`, one message at a time, or, with
    /// `None` (the category is off), only forgets it: the model keeps a report as plain data and
    /// formats it only when asked, so a step nobody listens to formats nothing. Called after
    /// every step that did its work.
    fn report(&mut self, _log: Option<&mut dyn FnMut(&str)>) {}

    // Model Exchange, for a model whose description declares continuous states (the defaults
    // are never called for one that does not: it cannot be instantiated for Model Exchange).
    // The vectors are in the order of `description().states`; their lengths are checked.

    /// From now on the model answers as the hybrid system an importer's solver integrates (its
    /// discrete states held between events). Called after `new` for a Model Exchange instance.
    fn use_model_exchange(&mut self) {}
    /// The time an importer set (fmiSetTime, the start, an event's time).
    fn set_time(&mut self, _t: f64) {}
    /// The continuous states.
    fn continuous_states(&self, _x: &mut [f64]) {}
    /// Sets the continuous states (checked finite).
    fn set_continuous_states(&mut self, _x: &[f64]) {}
    /// The state derivatives at the present time, states and inputs.
    fn state_derivatives(&mut self, _dx: &mut [f64]) {}
    /// The event indicators at the present time, states and inputs.
    fn event_indicators(&mut self, _z: &mut [f64]) {}
    /// The nominal values of the continuous states; 1 where the model knows none.
    fn nominal_states(&self, nominals: &mut [f64]) {
        nominals.fill(1.0);
    }
    /// An event at the present time: the discrete states taken anew. Returns the time of the
    /// next time event, if one is known.
    fn update_discrete_states(&mut self) -> Option<f64> {
        None
    }
    /// Continuous time is entered: what the model compares the inputs and states with (its
    /// relations) is taken anew.
    fn enter_continuous_time(&mut self) {}
    /// An integrator step was accepted at the present time (its buffers are taken); `true` asks
    /// the importer for an event (a step event).
    fn completed_integrator_step(&mut self) -> bool {
        false
    }
    /// `out[i] = Σₖ ∂unknowns[i]/∂knowns[k] · seed[k]` at the present point. The value
    /// references are checked: each unknown an output or a state derivative, each known a state
    /// or an input.
    fn directional_derivative(
        &mut self,
        _unknowns: &[u32],
        _knowns: &[u32],
        _seed: &[f64],
        _out: &mut [f64],
    ) {
    }
}

/// The tolerance for `currentCommunicationPoint` against the FMU's own time: a master that adds
/// step sizes in floating point drifts by a few ulps per step.
fn same_time(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1.0)
}

/// One FMU instance of model `M` under the standard `V`.
pub struct Instance<M: FmuModel, V: Standard> {
    logger: Logger,
    /// A `Cell`, so that a refusal (which only reads the instance otherwise) can move an FMI 3.0
    /// instance to Terminated.
    state: Cell<State>,
    interface: Interface,
    start_time: f64,
    stop_time: Option<f64>,
    time: f64,
    /// Model Exchange: the time of the last event (fmiEnterEventMode, or the start), which
    /// fmiSetTime may not go back over.
    event_time: f64,
    /// Model Exchange: the times of the last and the second last fmiCompletedIntegratorStep
    /// (or of the last event): fmiSetTime may go back into the last step, not over the one
    /// before it.
    accepted: [f64; 2],
    model: M,
    standard: PhantomData<V>,
}

impl<M: FmuModel, V: Standard> Instance<M, V> {
    /// A new instance for `interface` (Model Exchange only for a model that declares it).
    pub fn new(logger: Logger, interface: Interface) -> Self {
        let mut model = M::new();
        if interface == Interface::ModelExchange {
            model.use_model_exchange();
        }
        Instance {
            logger,
            state: Cell::new(State::Instantiated),
            interface,
            start_time: 0.0,
            stop_time: None,
            time: 0.0,
            event_time: 0.0,
            accepted: [0.0; 2],
            model,
            standard: PhantomData,
        }
    }
    /// The interface the instance was instantiated for.
    pub fn interface(&self) -> Interface {
        self.interface
    }
    /// The name of `f` in this standard.
    pub(crate) fn name(&self, f: Call) -> &'static str {
        V::name(f)
    }
    pub fn model(&self) -> &M {
        &self.model
    }
    pub(crate) fn description(&self) -> &'static ModelDescription {
        M::description()
    }
    /// Logs `message` prefixed by the function name and returns `status`; an Error moves an
    /// FMI 3.0 instance to Terminated ([`Standard::ERROR_TERMINATES`]).
    pub(crate) fn refuse(
        &self,
        status: Status,
        function: &str,
        message: std::fmt::Arguments,
    ) -> Status {
        if V::ERROR_TERMINATES && status == Status::Error && self.state.get() != State::Fatal {
            self.state.set(State::Terminated);
        }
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
    pub(crate) fn check(&self, call: Call, function: &str) -> Result<(), Status> {
        let state = self.state.get();
        if V::is_allowed(call, state, self.interface) {
            return Ok(());
        }
        if let Some(other) = call.interface().filter(|&i| i != self.interface) {
            return Err(self.wrong_interface(function, other));
        }
        let allowed: Vec<&str> = State::ALL
            .iter()
            .filter(|s| V::is_allowed(call, **s, self.interface))
            .map(|s| V::state_name(*s))
            .collect();
        Err(self.refuse(
            Status::Error,
            function,
            format_args!(
                "illegal call sequence: not allowed in state {} (allowed in: {})",
                V::state_name(state),
                if allowed.is_empty() {
                    "no state this FMU enters".to_string()
                } else {
                    allowed.join(", ")
                }
            ),
        ))
    }
    /// The refusal of a function of the `other` interface.
    pub(crate) fn wrong_interface(&self, function: &str, other: Interface) -> Status {
        self.refuse(
            Status::Error,
            function,
            format_args!(
                "not available: a function of {}, and this instance was instantiated for {}",
                other.name(),
                self.interface.name()
            ),
        )
    }
    /// The importer's logger and its switches.
    pub fn logger(&self) -> &Logger {
        &self.logger
    }
    /// The state-machine state.
    pub fn state(&self) -> State {
        self.state.get()
    }
    fn set_state(&mut self, state: State) {
        self.state.set(state);
    }
    pub fn model_identifier(&self) -> &'static str {
        self.description().model_identifier
    }
    /// After a caught panic: only fmiFreeInstance is accepted from now on.
    pub fn poison(&mut self) {
        self.set_state(State::Fatal);
    }
    /// Logs a refusal decided by the export layer (bad pointers) and returns `status`.
    pub fn refuse_call(&self, status: Status, function: &str, message: &str) -> Status {
        self.refuse(status, function, format_args!("{message}"))
    }
    /// The state-machine check of a function the export layer answers itself.
    pub fn check_call(&self, call: Call, function: &str) -> Status {
        match self.check(call, function) {
            Ok(()) => Status::Ok,
            Err(s) => s,
        }
    }
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Status {
        let f = self.name(Call::SetDebugLogging);
        if let Err(s) = self.check(Call::SetDebugLogging, f) {
            return s;
        }
        match self.logger.set_debug_logging(on, categories) {
            Ok(()) => Status::Ok,
            Err(unknown) => {
                let known = self.logger.categories();
                self.refuse(
                    Status::Error,
                    f,
                    format_args!(
                        "unknown log category '{unknown}' (this FMU declares: {})",
                        known.join(", ")
                    ),
                )
            }
        }
    }
    /// Checks and applies the experiment's times: fmi2SetupExperiment, or the arguments of
    /// fmi3EnterInitializationMode.
    fn apply_experiment(
        &mut self,
        function: &str,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<(), Status> {
        if let Some(tol) = tolerance {
            if !(tol.is_finite() && tol > 0.0) {
                return Err(self.refuse(
                    Status::Error,
                    function,
                    format_args!("tolerance {tol} is not finite and positive"),
                ));
            }
        }
        if !start.is_finite() {
            return Err(self.refuse(
                Status::Error,
                function,
                format_args!("startTime {start} is not finite"),
            ));
        }
        if let Some(stop) = stop {
            if !stop.is_finite() || stop < start {
                return Err(self.refuse(
                    Status::Error,
                    function,
                    format_args!("stopTime {stop} is not finite or before startTime {start}"),
                ));
            }
        }
        self.start_time = start;
        self.stop_time = stop;
        self.time = start;
        self.event_time = start;
        self.accepted = [start; 2];
        if self.interface == Interface::ModelExchange {
            self.model.set_time(start);
        }
        Ok(())
    }
    /// fmi2SetupExperiment.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Status {
        let f = self.name(Call::SetupExperiment);
        if let Err(s) = self.check(Call::SetupExperiment, f) {
            return s;
        }
        match self.apply_experiment(f, tolerance, start, stop) {
            Ok(()) => Status::Ok,
            Err(s) => s,
        }
    }
    /// fmi2EnterInitializationMode (the experiment set up before).
    pub fn enter_initialization_mode(&mut self) -> Status {
        let f = self.name(Call::EnterInitializationMode);
        if let Err(s) = self.check(Call::EnterInitializationMode, f) {
            return s;
        }
        self.set_state(State::InitializationMode);
        Status::Ok
    }
    /// fmi3EnterInitializationMode: the experiment's times, then Initialization Mode.
    pub fn enter_initialization_mode_with(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Status {
        let f = self.name(Call::EnterInitializationMode);
        if let Err(s) = self.check(Call::EnterInitializationMode, f) {
            return s;
        }
        if let Err(s) = self.apply_experiment(f, tolerance, start, stop) {
            return s;
        }
        self.set_state(State::InitializationMode);
        Status::Ok
    }
    pub fn exit_initialization_mode(&mut self) -> Status {
        let f = self.name(Call::ExitInitializationMode);
        if let Err(s) = self.check(Call::ExitInitializationMode, f) {
            return s;
        }
        match self.model.exit_initialization(self.start_time) {
            Ok(()) => {
                self.time = self.start_time;
                let next = match self.interface {
                    Interface::CoSimulation => State::StepComplete,
                    // The initial event: the importer updates the discrete states next.
                    Interface::ModelExchange => {
                        self.event_time = self.start_time;
                        self.accepted = [self.start_time; 2];
                        self.model.set_time(self.start_time);
                        State::EventMode
                    }
                };
                self.set_state(next);
                if self.logger.is_enabled(Category::Events) {
                    self.logger.log(
                        Status::Ok,
                        Category::Events,
                        &format!("{f}: initialized at t = {}", self.start_time),
                    );
                }
                Status::Ok
            }
            // The parameters can still be corrected in initialization mode (FMI 2.0).
            Err(failure) => self.refuse(
                failure.status.max(Status::Error),
                f,
                format_args!("{}", failure.message),
            ),
        }
    }
    pub fn terminate(&mut self) -> Status {
        if let Err(s) = self.check(Call::Terminate, self.name(Call::Terminate)) {
            return s;
        }
        self.set_state(State::Terminated);
        Status::Ok
    }
    pub fn reset(&mut self) -> Status {
        if let Err(s) = self.check(Call::Reset, self.name(Call::Reset)) {
            return s;
        }
        self.model = M::new();
        if self.interface == Interface::ModelExchange {
            self.model.use_model_exchange();
        }
        self.set_state(State::Instantiated);
        self.start_time = 0.0;
        self.stop_time = None;
        self.time = 0.0;
        self.event_time = 0.0;
        self.accepted = [0.0; 2];
        Status::Ok
    }
    pub fn do_step(&mut self, current: f64, step: f64) -> Status {
        let f = self.name(Call::DoStep);
        if let Err(s) = self.check(Call::DoStep, f) {
            return s;
        }
        if !(step.is_finite() && step > 0.0) {
            return self.refuse(
                Status::Error,
                f,
                format_args!("communicationStepSize {step} is not finite and positive"),
            );
        }
        if !current.is_finite() || !same_time(current, self.time) {
            return self.refuse(
                Status::Error,
                f,
                format_args!(
                    "currentCommunicationPoint {current} is not the FMU's time {} (the previous step ended there)",
                    self.time
                ),
            );
        }
        if let Some(stop) = self.stop_time {
            if current + step > stop && !same_time(current + step, stop) {
                return self.refuse(
                    Status::Error,
                    f,
                    format_args!(
                        "a step of {step} from t = {current} passes the stop time {stop} given at initialization"
                    ),
                );
            }
        }
        if let Err(why) = self.model.check_step(step) {
            return self.refuse(
                Status::Error,
                f,
                format_args!("communicationStepSize {step}: {why}; nothing was computed"),
            );
        }
        match self.model.do_step(current, step) {
            Ok(()) => {
                self.time = current + step;
                if let Some(name) = M::REPORT_CATEGORY {
                    let category = Category::Model(name);
                    if self.logger.is_enabled(category) {
                        let logger = &self.logger;
                        self.model.report(Some(&mut |text: &str| {
                            logger.log(Status::Ok, category, &format!("{f}: {text}"))
                        }));
                    } else {
                        self.model.report(None);
                    }
                }
                Status::Ok
            }
            Err(failure) => {
                self.set_state(V::after_failed_step(failure.status));
                self.refuse(failure.status, f, format_args!("{}", failure.message))
            }
        }
    }
    /// The time the last successful step reached.
    pub fn last_successful_time(&self) -> f64 {
        self.time
    }
    /// A function whose capability flag is false: state check, then Error with the reason.
    pub fn unsupported(&mut self, function: &str, call: Call, reason: &str) -> Status {
        if let Err(s) = self.check(call, function) {
            return s;
        }
        self.refuse(
            Status::Error,
            function,
            format_args!("not supported: {reason}"),
        )
    }
}
