//! The generic FMI 2.0 Co-Simulation instance, written once for every model.
//!
//! [`Instance`] owns a model, the state machine, the logger and the experiment's times. It
//! checks every call against the state machine and every argument against the variable table
//! generated from the model description, and answers refused calls with fmi2Error and a log
//! message naming the function, the variable and the value. A refused call changes nothing:
//! the instance stays in the state it was in, with the values it had.

use super::description::{BaseType, Causality, Initial, ModelDescription, Variability, Variable};
use super::logger::{Category, Logger};
use super::state::{Call, State};
use super::types::Fmi2Status;
use crate::codec::{fnv1a64, Codec, DecodeError, Reader};
use std::any::Any;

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

/// A saved FMU state: everything of the instance that a simulation depends on (the logger,
/// which belongs to the importer, is not part of it).
#[derive(Clone)]
struct Snapshot<M> {
    state: State,
    start_time: f64,
    stop_time: Option<f64>,
    time: f64,
    model: M,
}

impl<M: FmuModel> Codec for Snapshot<M> {
    fn encode(&self, out: &mut Vec<u8>) {
        (self.state as u16 as u32).encode(out);
        self.start_time.encode(out);
        self.stop_time.encode(out);
        self.time.encode(out);
        self.model.encode(out);
    }
    fn decode(r: &mut Reader) -> Result<Self, DecodeError> {
        let bits = u32::decode(r)?;
        let state = State::ALL
            .into_iter()
            .find(|s| *s as u16 as u32 == bits)
            .ok_or_else(|| DecodeError(format!("bad state-machine state {bits}")))?;
        Ok(Snapshot {
            state,
            start_time: Codec::decode(r)?,
            stop_time: Codec::decode(r)?,
            time: Codec::decode(r)?,
            model: Codec::decode(r)?,
        })
    }
}

/// The first bytes of every serialized FMU state.
pub const SERIALIZED_STATE_MAGIC: &[u8; 8] = b"FJ-FMUst";
/// The version of the serialized format; bytes of another version are refused.
pub const SERIALIZED_STATE_VERSION: u32 = 1;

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

    fn description(&self) -> &'static ModelDescription {
        M::description()
    }

    /// Logs `message` prefixed by the function name and returns `status`.
    fn refuse(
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
    fn check(&self, call: Call, function: &str) -> Result<(), Fmi2Status> {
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

    /// The variable behind `vr`, checked to exist and to be of `base`.
    fn lookup(
        &self,
        function: &str,
        vr: u32,
        base: BaseType,
    ) -> Result<&'static Variable, Fmi2Status> {
        match self.description().variable(vr) {
            Some(v) if v.base == base => Ok(v),
            Some(v) => Err(self.refuse(
                Fmi2Status::Error,
                function,
                format_args!(
                    "value reference {vr} is variable '{}' of type {}, not {}",
                    v.name,
                    v.base.name(),
                    base.name()
                ),
            )),
            None => Err(self.refuse(
                Fmi2Status::Error,
                function,
                format_args!(
                    "unknown value reference {vr} (this FMU has value references 0 to {})",
                    self.description().variables.len() - 1
                ),
            )),
        }
    }

    /// Whether `var` may be set in the present state (the standard's conditions 1, 3 and 6).
    fn check_settable(&self, function: &str, var: &Variable) -> Result<(), Fmi2Status> {
        let configurable = var.causality == Causality::Input
            || (var.causality == Causality::Parameter && var.initial == Initial::Exact);
        let ok = match self.state {
            State::Instantiated | State::InitializationMode => configurable,
            State::StepComplete => {
                var.causality == Causality::Input
                    || (var.causality == Causality::Parameter
                        && var.variability == Variability::Tunable)
            }
            _ => false,
        };
        if ok {
            return Ok(());
        }
        let why = match (var.causality, var.variability) {
            (Causality::Parameter, Variability::Fixed) => {
                "is a fixed parameter: it can only be set before fmi2ExitInitializationMode"
            }
            (Causality::Output, _) => "is an output: it cannot be set",
            _ => "cannot be set in this state",
        };
        Err(self.refuse(
            Fmi2Status::Error,
            function,
            format_args!("variable '{}' (value reference {}) {why}", var.name, var.vr),
        ))
    }

    fn check_range(&self, function: &str, var: &Variable, value: f64) -> Result<(), Fmi2Status> {
        let below = var.min.is_some_and(|lo| value < lo);
        let above = var.max.is_some_and(|hi| value > hi);
        if below || above {
            return Err(self.refuse(
                Fmi2Status::Error,
                function,
                format_args!(
                    "variable '{}' (value reference {}): value {value} is outside [{}, {}]",
                    var.name,
                    var.vr,
                    var.min.map_or("-inf".into(), |x| x.to_string()),
                    var.max.map_or("inf".into(), |x| x.to_string()),
                ),
            ));
        }
        Ok(())
    }

    /// The common part of the fmi2GetXxx functions: state, value references, types, then
    /// each value read and `validate`d.
    fn get_values<T: Copy>(
        &mut self,
        function: &'static str,
        base: BaseType,
        vrs: &[u32],
        values: &mut [T],
        read: impl Fn(&mut M, u32) -> Option<T>,
        validate: impl Fn(&Self, &Variable, T) -> Result<(), Fmi2Status>,
    ) -> Fmi2Status {
        if let Err(s) = self.check(Call::Get, function) {
            return s;
        }
        for (&vr, out) in vrs.iter().zip(values.iter_mut()) {
            let var = match self.lookup(function, vr, base) {
                Ok(v) => v,
                Err(s) => return s,
            };
            let Some(x) = read(&mut self.model, vr) else {
                return self.not_implemented(function, var);
            };
            if let Err(s) = validate(self, var, x) {
                return s;
            }
            *out = x;
        }
        Fmi2Status::Ok
    }

    /// The common part of the fmi2SetXxx functions: everything is checked (state, value
    /// reference, type, settable in this state, `validate`) before anything is written, so that
    /// a refused call sets nothing.
    fn set_values<T: Copy>(
        &mut self,
        function: &'static str,
        base: BaseType,
        vrs: &[u32],
        values: &[T],
        write: impl Fn(&mut M, u32, T) -> bool,
        validate: impl Fn(&Self, &Variable, T) -> Result<(), Fmi2Status>,
    ) -> Fmi2Status {
        if let Err(s) = self.check(Call::Set, function) {
            return s;
        }
        for (&vr, &x) in vrs.iter().zip(values) {
            let var = match self.lookup(function, vr, base) {
                Ok(v) => v,
                Err(s) => return s,
            };
            if let Err(s) = self.check_settable(function, var) {
                return s;
            }
            if let Err(s) = validate(self, var, x) {
                return s;
            }
        }
        for (&vr, &x) in vrs.iter().zip(values) {
            if !write(&mut self.model, vr, x) {
                return self.not_implemented(function, &self.description().variables[vr as usize]);
            }
        }
        Fmi2Status::Ok
    }

    fn not_implemented(&self, function: &str, var: &Variable) -> Fmi2Status {
        self.refuse(
            Fmi2Status::Error,
            function,
            format_args!(
                "variable '{}' (value reference {}) is not implemented by the model",
                var.name, var.vr
            ),
        )
    }
}

/// The object-safe face of an instance, used by the exported C functions.
pub trait Slave: Send {
    fn logger(&self) -> &Logger;
    fn state(&self) -> State;
    fn model_identifier(&self) -> &'static str;
    /// After a caught panic: only fmi2FreeInstance is accepted from now on.
    fn poison(&mut self);
    /// Logs a refusal decided by the export layer (bad pointers) and returns `status`.
    fn refuse_call(&self, status: Fmi2Status, function: &str, message: &str) -> Fmi2Status;
    /// Checks the state machine for functions the export layer answers itself.
    fn check_call(&self, call: Call, function: &str) -> Fmi2Status;
    fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Fmi2Status;
    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Fmi2Status;
    fn enter_initialization_mode(&mut self) -> Fmi2Status;
    fn exit_initialization_mode(&mut self) -> Fmi2Status;
    fn terminate(&mut self) -> Fmi2Status;
    fn reset(&mut self) -> Fmi2Status;
    fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Fmi2Status;
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Fmi2Status;
    fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Fmi2Status;
    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Fmi2Status;
    fn get_boolean(&mut self, vrs: &[u32], values: &mut [i32]) -> Fmi2Status;
    fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> Fmi2Status;
    /// No String variables exist: any value reference is unknown.
    fn string_access(&mut self, function: &str, call: Call, vrs: &[u32]) -> Fmi2Status;
    fn do_step(&mut self, current: f64, step: f64) -> Fmi2Status;
    fn last_successful_time(&self) -> f64;
    /// Functions whose capability flag is false: state check, then fmi2Error with the reason.
    fn unsupported(&mut self, function: &str, call: Call, reason: &str) -> Fmi2Status;
    /// fmi2GetFMUstate: a copy of everything the simulation depends on.
    fn get_fmu_state(&mut self) -> Result<Box<dyn Any + Send>, Fmi2Status>;
    /// fmi2SetFMUstate: restores a state taken from an instance of the same model.
    fn set_fmu_state(&mut self, state: &(dyn Any + Send)) -> Fmi2Status;
    /// Checks that `state` was taken from an instance of this model.
    fn check_fmu_state(&self, function: &str, state: &(dyn Any + Send)) -> Fmi2Status;
    /// fmi2SerializeFMUstate: the versioned, checksummed bytes of `state`.
    fn serialize_fmu_state(
        &self,
        function: &str,
        state: &(dyn Any + Send),
    ) -> Result<Vec<u8>, Fmi2Status>;
    /// fmi2DeSerializeFMUstate: a state from bytes; the instance itself is not changed.
    fn deserialize_fmu_state(&self, bytes: &[u8]) -> Result<Box<dyn Any + Send>, Fmi2Status>;
}

impl<M: FmuModel> Slave for Instance<M> {
    fn logger(&self) -> &Logger {
        &self.logger
    }

    fn state(&self) -> State {
        self.state
    }

    fn model_identifier(&self) -> &'static str {
        self.description().model_identifier
    }

    fn poison(&mut self) {
        self.state = State::Fatal;
    }

    fn refuse_call(&self, status: Fmi2Status, function: &str, message: &str) -> Fmi2Status {
        self.refuse(status, function, format_args!("{message}"))
    }

    fn check_call(&self, call: Call, function: &str) -> Fmi2Status {
        match self.check(call, function) {
            Ok(()) => Fmi2Status::Ok,
            Err(s) => s,
        }
    }

    fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Fmi2Status {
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

    fn setup_experiment(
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

    fn enter_initialization_mode(&mut self) -> Fmi2Status {
        if let Err(s) = self.check(Call::EnterInitializationMode, "fmi2EnterInitializationMode") {
            return s;
        }
        self.state = State::InitializationMode;
        Fmi2Status::Ok
    }

    fn exit_initialization_mode(&mut self) -> Fmi2Status {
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

    fn terminate(&mut self) -> Fmi2Status {
        if let Err(s) = self.check(Call::Terminate, "fmi2Terminate") {
            return s;
        }
        self.state = State::Terminated;
        Fmi2Status::Ok
    }

    fn reset(&mut self) -> Fmi2Status {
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

    fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Fmi2Status {
        self.get_values(
            "fmi2GetReal",
            BaseType::Real,
            vrs,
            values,
            M::get_real,
            |me, var, x| {
                if x.is_finite() {
                    return Ok(());
                }
                Err(me.refuse(
                    Fmi2Status::Error,
                    "fmi2GetReal",
                    format_args!(
                        "variable '{}' (value reference {}) has the non-finite value {x} at t = {}",
                        var.name, var.vr, me.time
                    ),
                ))
            },
        )
    }

    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Fmi2Status {
        const F: &str = "fmi2SetReal";
        self.set_values(F, BaseType::Real, vrs, values, M::set_real, |me, var, x| {
            if !x.is_finite() {
                return Err(me.refuse(
                    Fmi2Status::Error,
                    F,
                    format_args!(
                        "variable '{}' (value reference {}): value {x} is not finite; the value was not set",
                        var.name, var.vr
                    ),
                ));
            }
            me.check_range(F, var, x)
        })
    }

    fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Fmi2Status {
        self.get_values(
            "fmi2GetInteger",
            BaseType::Integer,
            vrs,
            values,
            M::get_integer,
            |_, _, _| Ok(()),
        )
    }

    fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Fmi2Status {
        self.set_values(
            "fmi2SetInteger",
            BaseType::Integer,
            vrs,
            values,
            M::set_integer,
            |me, var, x| me.check_range("fmi2SetInteger", var, x as f64),
        )
    }

    fn get_boolean(&mut self, vrs: &[u32], values: &mut [i32]) -> Fmi2Status {
        let read = |m: &mut M, vr| m.get_boolean(vr).map(i32::from);
        self.get_values(
            "fmi2GetBoolean",
            BaseType::Boolean,
            vrs,
            values,
            read,
            |_, _, _| Ok(()),
        )
    }

    fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> Fmi2Status {
        // C truth: any non-zero fmi2Boolean is fmi2True.
        let write = |m: &mut M, vr, x: i32| m.set_boolean(vr, x != 0);
        self.set_values(
            "fmi2SetBoolean",
            BaseType::Boolean,
            vrs,
            values,
            write,
            |_, _, _| Ok(()),
        )
    }

    fn string_access(&mut self, function: &str, call: Call, vrs: &[u32]) -> Fmi2Status {
        if let Err(s) = self.check(call, function) {
            return s;
        }
        match vrs.first() {
            None => Fmi2Status::Ok,
            Some(&vr) => match self.description().variable(vr) {
                Some(v) => self.refuse(
                    Fmi2Status::Error,
                    function,
                    format_args!(
                        "value reference {vr} is variable '{}' of type {}, not String (this FMU has no String variables)",
                        v.name,
                        v.base.name()
                    ),
                ),
                None => self.refuse(
                    Fmi2Status::Error,
                    function,
                    format_args!("unknown value reference {vr} (this FMU has no String variables)"),
                ),
            },
        }
    }

    fn do_step(&mut self, current: f64, step: f64) -> Fmi2Status {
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

    fn last_successful_time(&self) -> f64 {
        self.time
    }

    fn unsupported(&mut self, function: &str, call: Call, reason: &str) -> Fmi2Status {
        if let Err(s) = self.check(call, function) {
            return s;
        }
        self.refuse(
            Fmi2Status::Error,
            function,
            format_args!("not supported: {reason}"),
        )
    }

    fn get_fmu_state(&mut self) -> Result<Box<dyn Any + Send>, Fmi2Status> {
        self.check(Call::GetFmuState, "fmi2GetFMUstate")?;
        Ok(Box::new(Snapshot {
            state: self.state,
            start_time: self.start_time,
            stop_time: self.stop_time,
            time: self.time,
            model: self.model.clone(),
        }))
    }

    fn set_fmu_state(&mut self, state: &(dyn Any + Send)) -> Fmi2Status {
        const F: &str = "fmi2SetFMUstate";
        if let Err(s) = self.check(Call::SetFmuState, F) {
            return s;
        }
        let Some(snapshot) = state.downcast_ref::<Snapshot<M>>() else {
            return self.check_fmu_state(F, state);
        };
        let snapshot = snapshot.clone();
        self.state = snapshot.state;
        self.start_time = snapshot.start_time;
        self.stop_time = snapshot.stop_time;
        self.time = snapshot.time;
        self.model = snapshot.model;
        Fmi2Status::Ok
    }

    fn check_fmu_state(&self, function: &str, state: &(dyn Any + Send)) -> Fmi2Status {
        if state.is::<Snapshot<M>>() {
            return Fmi2Status::Ok;
        }
        self.refuse(
            Fmi2Status::Error,
            function,
            format_args!(
                "the FMU state was not taken from a {} instance",
                self.description().model_identifier
            ),
        )
    }

    fn serialize_fmu_state(
        &self,
        function: &str,
        state: &(dyn Any + Send),
    ) -> Result<Vec<u8>, Fmi2Status> {
        self.check(Call::SetFmuState, function)?;
        let Some(snapshot) = state.downcast_ref::<Snapshot<M>>() else {
            return Err(self.check_fmu_state(function, state));
        };
        let mut payload = Vec::new();
        snapshot.encode(&mut payload);
        let guid = self.description().guid.as_bytes();
        let mut out = Vec::with_capacity(payload.len() + 64);
        out.extend_from_slice(SERIALIZED_STATE_MAGIC);
        SERIALIZED_STATE_VERSION.encode(&mut out);
        (guid.len() as u32).encode(&mut out);
        out.extend_from_slice(guid);
        (payload.len() as u64).encode(&mut out);
        fnv1a64(&payload).encode(&mut out);
        out.extend_from_slice(&payload);
        Ok(out)
    }

    fn deserialize_fmu_state(&self, bytes: &[u8]) -> Result<Box<dyn Any + Send>, Fmi2Status> {
        const F: &str = "fmi2DeSerializeFMUstate";
        self.check(Call::SetFmuState, F)?;
        let fail = |why: String| {
            self.refuse(
                Fmi2Status::Error,
                F,
                format_args!("{why}; the instance was not changed"),
            )
        };
        let mut r = Reader::new(bytes);
        let header = (|| -> Result<(u32, Vec<u8>, u64, u64), DecodeError> {
            let magic = r.take(8)?;
            if magic != SERIALIZED_STATE_MAGIC {
                return Err(DecodeError(
                    "not a serialized state of this library (bad magic bytes)".into(),
                ));
            }
            let version = u32::decode(&mut r)?;
            let guid_len = u32::decode(&mut r)? as usize;
            let guid = r.take(guid_len.min(256))?.to_vec();
            Ok((version, guid, u64::decode(&mut r)?, u64::decode(&mut r)?))
        })();
        let (version, guid, length, checksum) = match header {
            Ok(h) => h,
            Err(e) => return Err(fail(format!("{} bytes: {}", bytes.len(), e.0))),
        };
        if version != SERIALIZED_STATE_VERSION {
            return Err(fail(format!(
                "format version {version}, this FMU reads version {SERIALIZED_STATE_VERSION}"
            )));
        }
        let ours = self.description().guid;
        if guid != ours.as_bytes() {
            return Err(fail(format!(
                "the state belongs to the FMU with GUID {}, this is {} {ours}",
                String::from_utf8_lossy(&guid),
                self.description().model_identifier
            )));
        }
        if length != r.remaining() as u64 {
            return Err(fail(format!(
                "the header announces {length} bytes of state, {} follow (truncated or padded)",
                r.remaining()
            )));
        }
        let payload = r.take(r.remaining()).expect("length checked");
        if fnv1a64(payload) != checksum {
            return Err(fail("checksum mismatch: the bytes are corrupted".into()));
        }
        let mut pr = Reader::new(payload);
        match Snapshot::<M>::decode(&mut pr) {
            Ok(s) if pr.remaining() == 0 => Ok(Box::new(s)),
            Ok(_) => Err(fail(format!(
                "{} unexpected bytes after the state",
                pr.remaining()
            ))),
            Err(e) => Err(fail(format!("cannot decode the state: {}", e.0))),
        }
    }
}
