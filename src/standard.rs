//! What differs between FMI 2.0 and FMI 3.0 for the generic instance: the names of the
//! functions and states in messages, which state allows which call, and what a refused call
//! does to the state. Everything else (the checks of pointers, value references, types, ranges
//! and numbers, the time and stop-time rules, FMU state) is written once in
//! [`crate::instance`] and holds for both.

use crate::description::{BaseType, ModelDescription};
use crate::state::{Call, State};
use crate::status::Status;

/// The functions the generic instance names in its messages.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Function {
    SetDebugLogging,
    Instantiate,
    FreeInstance,
    /// fmi2SetupExperiment; in FMI 3.0 its arguments belong to fmi3EnterInitializationMode.
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    SetReal,
    SetInteger,
    SetBoolean,
    GetFmuState,
    SetFmuState,
    FreeFmuState,
    SerializedFmuStateSize,
    SerializeFmuState,
    DeserializeFmuState,
    DoStep,
}

/// One version of the standard.
pub trait Standard: Send + 'static {
    /// `fmi2` or `fmi3`: the prefix of every function and status name.
    const PREFIX: &'static str;
    /// Mixed into the marks of live instances and FMU states, so that a handle of the other
    /// version's library is refused too.
    const HANDLE_TAG: u64;
    /// Whether the model description declares the independent variable `time`, with the value
    /// reference after the model's variables (required in FMI 3.0, 2.4.7.4: "Exactly one
    /// variable of an FMU must be defined as independent"; implicit in FMI 2.0).
    const INDEPENDENT_TIME: bool;
    /// Whether every fmiError answer moves the instance to Terminated. FMI 3.0, 2.3: "If any
    /// function called in super state FMU State Setable returns fmi3Error, the FMU enters state
    /// Terminated." FMI 2.0 has no such rule for a refused call, and this FMU leaves the state
    /// as it was (docs/reliability.md, "Conformance choices").
    const ERROR_TERMINATES: bool;
    /// The name of a function.
    fn name(f: Function) -> &'static str;
    /// The name of a state-machine state, as the standard writes it.
    fn state_name(s: State) -> &'static str;
    /// The states (bits of [`State`]) in which `call` is allowed.
    fn allowed(call: Call) -> u16;

    fn is_allowed(call: Call, state: State) -> bool {
        Self::allowed(call) & state as u16 != 0
    }

    /// `fmi2OK`, `fmi3Error`, …
    fn status_name(s: Status) -> &'static str;

    /// The name of a variable type: Real, Integer, Boolean (2.0); Float64, Int32, Boolean (3.0).
    fn type_name(b: BaseType) -> &'static str;

    /// What identifies the model description of this version: the GUID (2.0) or the
    /// instantiation token (3.0), checked at instantiation and written into serialized states.
    fn identity(md: &ModelDescription) -> &'static str;

    /// The state after a step that failed with `status` (Discard or Error; the step was not
    /// taken).
    fn after_failed_step(status: Status) -> State;
}

/// FMI 2.0 (2.0.4).
pub struct Fmi2;
/// FMI 3.0 (3.0.2).
pub struct Fmi3;

impl Standard for Fmi2 {
    const PREFIX: &'static str = "fmi2";
    const HANDLE_TAG: u64 = 0x0200;
    const INDEPENDENT_TIME: bool = false;
    const ERROR_TERMINATES: bool = false;

    fn name(f: Function) -> &'static str {
        match f {
            Function::SetDebugLogging => "fmi2SetDebugLogging",
            Function::Instantiate => "fmi2Instantiate",
            Function::FreeInstance => "fmi2FreeInstance",
            Function::SetupExperiment => "fmi2SetupExperiment",
            Function::EnterInitializationMode => "fmi2EnterInitializationMode",
            Function::ExitInitializationMode => "fmi2ExitInitializationMode",
            Function::Terminate => "fmi2Terminate",
            Function::Reset => "fmi2Reset",
            Function::GetReal => "fmi2GetReal",
            Function::GetInteger => "fmi2GetInteger",
            Function::GetBoolean => "fmi2GetBoolean",
            Function::SetReal => "fmi2SetReal",
            Function::SetInteger => "fmi2SetInteger",
            Function::SetBoolean => "fmi2SetBoolean",
            Function::GetFmuState => "fmi2GetFMUstate",
            Function::SetFmuState => "fmi2SetFMUstate",
            Function::FreeFmuState => "fmi2FreeFMUstate",
            Function::SerializedFmuStateSize => "fmi2SerializedFMUstateSize",
            Function::SerializeFmuState => "fmi2SerializeFMUstate",
            Function::DeserializeFmuState => "fmi2DeSerializeFMUstate",
            Function::DoStep => "fmi2DoStep",
        }
    }

    fn state_name(s: State) -> &'static str {
        match s {
            State::Instantiated => "instantiated",
            State::InitializationMode => "initializationMode",
            State::StepComplete => "stepComplete",
            State::StepInProgress => "stepInProgress",
            State::StepFailed => "stepFailed",
            State::StepCanceled => "stepCanceled",
            State::Terminated => "terminated",
            State::Error => "error",
            State::Fatal => "fatal",
        }
    }

    fn allowed(call: Call) -> u16 {
        crate::state::fmi2_allowed(call)
    }

    /// fmi2Discard: stepFailed (the master may read, terminate or reset); fmi2Error: error.
    fn after_failed_step(status: Status) -> State {
        if status == Status::Discard {
            State::StepFailed
        } else {
            State::Error
        }
    }

    fn status_name(s: Status) -> &'static str {
        match s {
            Status::Ok => "fmi2OK",
            Status::Warning => "fmi2Warning",
            Status::Discard => "fmi2Discard",
            Status::Error => "fmi2Error",
            Status::Fatal => "fmi2Fatal",
            Status::Pending => "fmi2Pending",
        }
    }

    fn type_name(b: BaseType) -> &'static str {
        b.name()
    }

    fn identity(md: &ModelDescription) -> &'static str {
        md.guid
    }
}

impl Standard for Fmi3 {
    const PREFIX: &'static str = "fmi3";
    const HANDLE_TAG: u64 = 0x0300;
    const INDEPENDENT_TIME: bool = true;
    const ERROR_TERMINATES: bool = true;

    fn name(f: Function) -> &'static str {
        match f {
            Function::SetDebugLogging => "fmi3SetDebugLogging",
            Function::Instantiate => "fmi3InstantiateCoSimulation",
            Function::FreeInstance => "fmi3FreeInstance",
            Function::SetupExperiment | Function::EnterInitializationMode => {
                "fmi3EnterInitializationMode"
            }
            Function::ExitInitializationMode => "fmi3ExitInitializationMode",
            Function::Terminate => "fmi3Terminate",
            Function::Reset => "fmi3Reset",
            Function::GetReal => "fmi3GetFloat64",
            Function::GetInteger => "fmi3GetInt32",
            Function::GetBoolean => "fmi3GetBoolean",
            Function::SetReal => "fmi3SetFloat64",
            Function::SetInteger => "fmi3SetInt32",
            Function::SetBoolean => "fmi3SetBoolean",
            Function::GetFmuState => "fmi3GetFMUState",
            Function::SetFmuState => "fmi3SetFMUState",
            Function::FreeFmuState => "fmi3FreeFMUState",
            Function::SerializedFmuStateSize => "fmi3SerializedFMUStateSize",
            Function::SerializeFmuState => "fmi3SerializeFMUState",
            Function::DeserializeFmuState => "fmi3DeserializeFMUState",
            Function::DoStep => "fmi3DoStep",
        }
    }

    fn state_name(s: State) -> &'static str {
        match s {
            State::Instantiated => "Instantiated",
            State::InitializationMode => "Initialization Mode",
            State::StepComplete => "Step Mode",
            State::Terminated => "Terminated",
            State::Fatal => "fatal (after fmi3Fatal)",
            // Never entered by an FMI 3.0 instance.
            State::StepInProgress => "(step in progress)",
            State::StepFailed => "(step failed)",
            State::StepCanceled => "(step canceled)",
            State::Error => "(error)",
        }
    }

    fn allowed(call: Call) -> u16 {
        crate::state::fmi3_allowed(call)
    }

    /// fmi3Discard leaves the FMU in Step Mode, its state unchanged (4.2, fmi3DoStep: "the
    /// function can return with fmi3Discard, if the FMU is in the same state as before the
    /// call"); fmi3Error moves it to Terminated.
    fn after_failed_step(status: Status) -> State {
        if status == Status::Discard {
            State::StepComplete
        } else {
            State::Terminated
        }
    }

    fn status_name(s: Status) -> &'static str {
        match s {
            Status::Ok => "fmi3OK",
            Status::Warning => "fmi3Warning",
            Status::Discard => "fmi3Discard",
            Status::Error => "fmi3Error",
            Status::Fatal => "fmi3Fatal",
            Status::Pending => "(no fmi3 status)",
        }
    }

    fn type_name(b: BaseType) -> &'static str {
        match b {
            BaseType::Real => "Float64",
            BaseType::Integer => "Int32",
            BaseType::Boolean => "Boolean",
        }
    }

    fn identity(md: &ModelDescription) -> &'static str {
        md.instantiation_token
    }
}
