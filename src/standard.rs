//! What differs between FMI 2.0 and FMI 3.0 for the generic instance: the names of the
//! functions and states in messages, which state allows which call, and what a refused call
//! does to the state. Everything else (the checks of pointers, value references, types, ranges
//! and numbers, the time and stop-time rules, FMU state) is written once in
//! [`crate::instance`] and holds for both.

use crate::description::{BaseType, ModelDescription};
use crate::state::{Call, Interface, State};
use crate::status::Status;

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
    fn name(f: Call) -> &'static str;
    /// The name of a state-machine state, as the standard writes it.
    fn state_name(s: State) -> &'static str;
    /// Whether continuous-time states may be set (fmiSetReal, fmi3SetFloat64) in Event Mode:
    /// FMI 3.0, 2.3 Event Mode: "continuous-time states with reinit = false"; FMI 2.0 (condition
    /// 4) allows inputs and tunable parameters only.
    const STATES_SETTABLE_IN_EVENT_MODE: bool;
    /// The names of the arguments that give the length of the state vector and of the event
    /// indicators: `nx`, `ni` (2.0); `nContinuousStates`, `nEventIndicators` (3.0).
    const STATE_COUNT: &'static str;
    const INDICATOR_COUNT: &'static str;
    /// The states (bits of [`State`]) in which `call` is allowed for an instance of `interface`.
    fn allowed(call: Call, interface: Interface) -> u16;

    /// Whether `call` is allowed in `state` of an instance of `interface`: never for a function
    /// of the other interface.
    fn is_allowed(call: Call, state: State, interface: Interface) -> bool {
        call.interface().is_none_or(|i| i == interface)
            && Self::allowed(call, interface) & state as u16 != 0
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
    const STATES_SETTABLE_IN_EVENT_MODE: bool = false;
    const STATE_COUNT: &'static str = "nx";
    const INDICATOR_COUNT: &'static str = "ni";

    fn name(f: Call) -> &'static str {
        match f {
            Call::SetDebugLogging => "fmi2SetDebugLogging",
            Call::Instantiate => "fmi2Instantiate",
            Call::FreeInstance => "fmi2FreeInstance",
            Call::SetupExperiment => "fmi2SetupExperiment",
            Call::EnterInitializationMode => "fmi2EnterInitializationMode",
            Call::ExitInitializationMode => "fmi2ExitInitializationMode",
            Call::Terminate => "fmi2Terminate",
            Call::Reset => "fmi2Reset",
            Call::GetReal => "fmi2GetReal",
            Call::GetInteger => "fmi2GetInteger",
            Call::GetBoolean => "fmi2GetBoolean",
            Call::SetReal => "fmi2SetReal",
            Call::SetInteger => "fmi2SetInteger",
            Call::SetBoolean => "fmi2SetBoolean",
            Call::GetFmuState => "fmi2GetFMUstate",
            Call::SetFmuState => "fmi2SetFMUstate",
            Call::FreeFmuState => "fmi2FreeFMUstate",
            Call::SerializedFmuStateSize => "fmi2SerializedFMUstateSize",
            Call::SerializeFmuState => "fmi2SerializeFMUstate",
            Call::DeserializeFmuState => "fmi2DeSerializeFMUstate",
            Call::DoStep => "fmi2DoStep",
            Call::Get => "fmi2GetString",
            Call::Set => "fmi2SetString",
            Call::GetDirectionalDerivative => "fmi2GetDirectionalDerivative",
            Call::SetRealInputDerivatives => "fmi2SetRealInputDerivatives",
            Call::GetRealOutputDerivatives => "fmi2GetRealOutputDerivatives",
            Call::CancelStep => "fmi2CancelStep",
            Call::GetStatus => "fmi2GetStatus",
            Call::EnterEventMode => "fmi2EnterEventMode",
            Call::NewDiscreteStates => "fmi2NewDiscreteStates",
            Call::EnterContinuousTimeMode => "fmi2EnterContinuousTimeMode",
            Call::CompletedIntegratorStep => "fmi2CompletedIntegratorStep",
            Call::SetTime => "fmi2SetTime",
            Call::SetContinuousStates => "fmi2SetContinuousStates",
            Call::GetDerivatives => "fmi2GetDerivatives",
            Call::GetEventIndicators => "fmi2GetEventIndicators",
            Call::GetContinuousStates => "fmi2GetContinuousStates",
            Call::GetNominalsOfContinuousStates => "fmi2GetNominalsOfContinuousStates",
            Call::GetNumberOfContinuousStates | Call::GetNumberOfEventIndicators => {
                "a function of FMI 3.0 only"
            }
            Call::Unsupported => "an FMI 2.0 function this FMU does not implement",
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
            State::EventMode => "eventMode",
            State::ContinuousTimeMode => "continuousTimeMode",
        }
    }

    fn allowed(call: Call, interface: Interface) -> u16 {
        crate::state::fmi2_allowed(call, interface)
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
    const STATES_SETTABLE_IN_EVENT_MODE: bool = true;
    const STATE_COUNT: &'static str = "nContinuousStates";
    const INDICATOR_COUNT: &'static str = "nEventIndicators";

    fn name(f: Call) -> &'static str {
        match f {
            Call::SetDebugLogging => "fmi3SetDebugLogging",
            Call::Instantiate => "fmi3InstantiateCoSimulation",
            Call::FreeInstance => "fmi3FreeInstance",
            Call::SetupExperiment | Call::EnterInitializationMode => "fmi3EnterInitializationMode",
            Call::ExitInitializationMode => "fmi3ExitInitializationMode",
            Call::Terminate => "fmi3Terminate",
            Call::Reset => "fmi3Reset",
            Call::GetReal => "fmi3GetFloat64",
            Call::GetInteger => "fmi3GetInt32",
            Call::GetBoolean => "fmi3GetBoolean",
            Call::SetReal => "fmi3SetFloat64",
            Call::SetInteger => "fmi3SetInt32",
            Call::SetBoolean => "fmi3SetBoolean",
            Call::GetFmuState => "fmi3GetFMUState",
            Call::SetFmuState => "fmi3SetFMUState",
            Call::FreeFmuState => "fmi3FreeFMUState",
            Call::SerializedFmuStateSize => "fmi3SerializedFMUStateSize",
            Call::SerializeFmuState => "fmi3SerializeFMUState",
            Call::DeserializeFmuState => "fmi3DeserializeFMUState",
            Call::DoStep => "fmi3DoStep",
            Call::Get => "an fmi3Get function of a type without variables",
            Call::Set => "an fmi3Set function of a type without variables",
            Call::GetDirectionalDerivative => "fmi3GetDirectionalDerivative",
            Call::GetRealOutputDerivatives => "fmi3GetOutputDerivatives",
            Call::SetRealInputDerivatives | Call::CancelStep | Call::GetStatus => {
                "a function of FMI 2.0 only"
            }
            Call::EnterEventMode => "fmi3EnterEventMode",
            Call::NewDiscreteStates => "fmi3UpdateDiscreteStates",
            Call::EnterContinuousTimeMode => "fmi3EnterContinuousTimeMode",
            Call::CompletedIntegratorStep => "fmi3CompletedIntegratorStep",
            Call::SetTime => "fmi3SetTime",
            Call::SetContinuousStates => "fmi3SetContinuousStates",
            Call::GetDerivatives => "fmi3GetContinuousStateDerivatives",
            Call::GetEventIndicators => "fmi3GetEventIndicators",
            Call::GetContinuousStates => "fmi3GetContinuousStates",
            Call::GetNominalsOfContinuousStates => "fmi3GetNominalsOfContinuousStates",
            Call::GetNumberOfContinuousStates => "fmi3GetNumberOfContinuousStates",
            Call::GetNumberOfEventIndicators => "fmi3GetNumberOfEventIndicators",
            Call::Unsupported => "an FMI 3.0 function this FMU does not implement",
        }
    }

    fn state_name(s: State) -> &'static str {
        match s {
            State::Instantiated => "Instantiated",
            State::InitializationMode => "Initialization Mode",
            State::StepComplete => "Step Mode",
            State::Terminated => "Terminated",
            State::Fatal => "fatal (after fmi3Fatal)",
            State::EventMode => "Event Mode",
            State::ContinuousTimeMode => "Continuous-Time Mode",
            // Never entered by an FMI 3.0 instance.
            State::StepInProgress => "(step in progress)",
            State::StepFailed => "(step failed)",
            State::StepCanceled => "(step canceled)",
            State::Error => "(error)",
        }
    }

    fn allowed(call: Call, interface: Interface) -> u16 {
        crate::state::fmi3_allowed(call, interface)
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
