//! The state machines of FMI 2.0 (2.0.4: Co-Simulation, section 4.2.4, "State Machine of
//! Calling Sequence from Master to Slave", and Model Exchange, section 3.2.3, "State Machine of
//! Calling Sequence", error and fatal states included) and FMI 3.0 (3.0.2: sections 2.3, 3.2 and
//! 4.2, without Configuration and Intermediate Update Mode, and without the Event Mode of
//! Co-Simulation, which this FMU does not have): the states, the calls, and the tables of which
//! call each state allows, for each interface.

/// The interface an instance was instantiated for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interface {
    CoSimulation,
    ModelExchange,
}

impl Interface {
    pub fn name(self) -> &'static str {
        match self {
            Interface::CoSimulation => "Co-Simulation",
            Interface::ModelExchange => "Model Exchange",
        }
    }

    pub(crate) fn code(self) -> u32 {
        match self {
            Interface::CoSimulation => 1,
            Interface::ModelExchange => 0,
        }
    }

    pub(crate) fn from_code(code: u32) -> Option<Interface> {
        match code {
            1 => Some(Interface::CoSimulation),
            0 => Some(Interface::ModelExchange),
            _ => None,
        }
    }
}

/// The states an instance can be in. An FMI 2.0 Co-Simulation instance enters all of the first
/// nine but `StepInProgress` and `StepCanceled` (`fmi2DoStep` never returns fmi2Pending), a
/// Model Exchange instance `Instantiated`, `InitializationMode`, `EventMode`,
/// `ContinuousTimeMode`, `Terminated`, `Error` and `Fatal`. FMI 3.0 enters `Instantiated`,
/// `InitializationMode`, `StepComplete` (its Step Mode) or `EventMode` and
/// `ContinuousTimeMode`, `Terminated` and, after a caught panic, `Fatal`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u16)]
pub enum State {
    Instantiated = 1 << 0,
    InitializationMode = 1 << 1,
    StepComplete = 1 << 2,
    StepInProgress = 1 << 3,
    StepFailed = 1 << 4,
    StepCanceled = 1 << 5,
    Terminated = 1 << 6,
    Error = 1 << 7,
    Fatal = 1 << 8,
    /// Model Exchange: the discrete equations active, time events and input changes handled.
    EventMode = 1 << 9,
    /// Model Exchange: the importer's solver integrates the continuous states.
    ContinuousTimeMode = 1 << 10,
}

impl State {
    pub const ALL: [State; 11] = [
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
        State::StepInProgress,
        State::StepFailed,
        State::StepCanceled,
        State::Terminated,
        State::Error,
        State::Fatal,
        State::EventMode,
        State::ContinuousTimeMode,
    ];
}

const INST: u16 = State::Instantiated as u16;
const INIT: u16 = State::InitializationMode as u16;
const DONE: u16 = State::StepComplete as u16;
const PROG: u16 = State::StepInProgress as u16;
const FAIL: u16 = State::StepFailed as u16;
const CANC: u16 = State::StepCanceled as u16;
const TERM: u16 = State::Terminated as u16;
const ERR: u16 = State::Error as u16;
const FATAL: u16 = State::Fatal as u16;
const EVENT: u16 = State::EventMode as u16;
const CONT: u16 = State::ContinuousTimeMode as u16;

/// The functions of the standards that the generic instance knows: the key of the state tables
/// ([`fmi2_allowed`], [`fmi3_allowed`]) and of each version's function names
/// ([`crate::Standard::name`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Call {
    SetDebugLogging,
    /// fmi2Instantiate, fmi3InstantiateCoSimulation: no instance yet, so no state to check.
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
    /// A getter of a type this FMU has no variables of (named by its caller).
    Get,
    SetReal,
    SetInteger,
    SetBoolean,
    /// A setter of a type this FMU has no variables of (named by its caller).
    Set,
    GetFmuState,
    SetFmuState,
    FreeFmuState,
    SerializedFmuStateSize,
    SerializeFmuState,
    DeserializeFmuState,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    // Model Exchange.
    EnterEventMode,
    /// fmi2NewDiscreteStates, fmi3UpdateDiscreteStates.
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    /// fmi2GetDerivatives, fmi3GetContinuousStateDerivatives.
    GetDerivatives,
    GetEventIndicators,
    GetContinuousStates,
    GetNominalsOfContinuousStates,
    /// FMI 3.0 only.
    GetNumberOfContinuousStates,
    /// FMI 3.0 only.
    GetNumberOfEventIndicators,
    /// An FMI 3.0 function of an interface or capability this FMU does not have (Model Exchange,
    /// Scheduled Execution, Event Mode, clocks, configuration, derivatives, dependencies): refused
    /// with fmi3Error in every state of the super state FMU State Setable.
    Unsupported,
}

impl Call {
    /// The interface a function belongs to, if only one: the functions of Model Exchange are
    /// refused for a Co-Simulation instance and those of Co-Simulation for a Model Exchange one.
    pub const fn interface(self) -> Option<Interface> {
        match self {
            Call::DoStep
            | Call::CancelStep
            | Call::GetStatus
            | Call::SetRealInputDerivatives
            | Call::GetRealOutputDerivatives => Some(Interface::CoSimulation),
            Call::EnterEventMode
            | Call::NewDiscreteStates
            | Call::EnterContinuousTimeMode
            | Call::CompletedIntegratorStep
            | Call::SetTime
            | Call::SetContinuousStates
            | Call::GetDerivatives
            | Call::GetEventIndicators
            | Call::GetContinuousStates
            | Call::GetNominalsOfContinuousStates
            | Call::GetNumberOfContinuousStates
            | Call::GetNumberOfEventIndicators => Some(Interface::ModelExchange),
            _ => None,
        }
    }
}

/// FMI 2.0.4, the tables of sections 4.2.4 (Co-Simulation) and 3.2.3 (Model Exchange): the
/// allowed states of every function for an instance of `interface`.
pub const fn fmi2_allowed(call: Call, interface: Interface) -> u16 {
    match interface {
        Interface::CoSimulation => fmi2_co_simulation(call),
        Interface::ModelExchange => fmi2_model_exchange(call),
    }
}

/// FMI 2.0.4, table of section 4.2.4.
const fn fmi2_co_simulation(call: Call) -> u16 {
    match call {
        Call::SetDebugLogging => INST | INIT | DONE | PROG | FAIL | CANC | TERM | ERR,
        // The table forbids fmi2FreeInstance only in stepInProgress (never entered here) and
        // fatal; in fatal, freeing is still the only way to release the memory, so it is
        // accepted there too.
        Call::FreeInstance => INST | INIT | DONE | FAIL | CANC | TERM | ERR | FATAL,
        Call::Instantiate => 0,
        Call::SetupExperiment | Call::EnterInitializationMode => INST,
        Call::ExitInitializationMode => INIT,
        Call::Terminate => DONE | FAIL,
        Call::Reset => INST | INIT | DONE | FAIL | CANC | TERM | ERR,
        Call::GetReal | Call::GetInteger | Call::GetBoolean | Call::Get => {
            INIT | DONE | FAIL | CANC | TERM | ERR
        }
        Call::SetReal | Call::SetInteger | Call::SetBoolean | Call::Set => INST | INIT | DONE,
        Call::GetFmuState
        | Call::SetFmuState
        | Call::FreeFmuState
        | Call::SerializedFmuStateSize
        | Call::SerializeFmuState
        | Call::DeserializeFmuState => INST | INIT | DONE | FAIL | CANC | TERM | ERR,
        Call::GetDirectionalDerivative => INIT | DONE | FAIL | CANC | TERM | ERR,
        Call::SetRealInputDerivatives => INST | INIT | DONE,
        Call::GetRealOutputDerivatives => DONE | FAIL | CANC | TERM | ERR,
        Call::DoStep => DONE,
        Call::CancelStep => PROG,
        Call::GetStatus => DONE | PROG | FAIL | TERM,
        _ => 0,
    }
}

/// FMI 2.0.4, table of section 3.2.3. `fmi2SetTime` in Event Mode is for pure discrete-time
/// FMUs only (condition 8), which this one is not.
const fn fmi2_model_exchange(call: Call) -> u16 {
    const ANY: u16 = INST | INIT | EVENT | CONT | TERM | ERR;
    match call {
        Call::SetDebugLogging | Call::Reset => ANY,
        Call::FreeInstance => ANY | FATAL,
        Call::SetupExperiment | Call::EnterInitializationMode => INST,
        Call::ExitInitializationMode => INIT,
        Call::Terminate => EVENT | CONT,
        Call::GetReal | Call::GetInteger | Call::GetBoolean | Call::Get => {
            INIT | EVENT | CONT | TERM | ERR
        }
        // Which variables in which state (conditions 1, 3, 4, 5): Instance::check_settable.
        Call::SetReal => INST | INIT | EVENT | CONT,
        Call::SetInteger | Call::SetBoolean | Call::Set => INST | INIT | EVENT,
        Call::GetFmuState
        | Call::SetFmuState
        | Call::FreeFmuState
        | Call::SerializedFmuStateSize
        | Call::SerializeFmuState
        | Call::DeserializeFmuState => ANY,
        Call::GetDirectionalDerivative => INIT | EVENT | CONT | TERM | ERR,
        Call::EnterEventMode => EVENT | CONT,
        Call::NewDiscreteStates | Call::EnterContinuousTimeMode => EVENT,
        Call::CompletedIntegratorStep | Call::SetTime | Call::SetContinuousStates => CONT,
        Call::GetEventIndicators | Call::GetContinuousStates | Call::GetDerivatives => {
            INIT | EVENT | CONT | TERM | ERR
        }
        Call::GetNominalsOfContinuousStates => ANY,
        _ => 0,
    }
}

/// FMI 3.0.2, sections 2.3, 3.2 and 4.2, for an instance of `interface` without Configuration
/// Mode (no structural parameters) and, in Co-Simulation, without Event Mode. The super state
/// FMU State Settable is Instantiated, Initialization Mode, Step Mode (Co-Simulation) or Event
/// and Continuous-Time Mode (Model Exchange), and Terminated; after fmi3Fatal only
/// fmi3FreeInstance is accepted.
pub const fn fmi3_allowed(call: Call, interface: Interface) -> u16 {
    let model_exchange = matches!(interface, Interface::ModelExchange);
    // Step Mode, or Event and Continuous-Time Mode: the super state Initialized, without
    // Terminated.
    let running = if model_exchange { EVENT | CONT } else { DONE };
    let settable = INST | INIT | TERM | running;
    match call {
        Call::SetDebugLogging
        | Call::Reset
        | Call::GetFmuState
        | Call::SetFmuState
        | Call::FreeFmuState
        | Call::SerializedFmuStateSize
        | Call::SerializeFmuState
        | Call::DeserializeFmuState => settable,
        Call::FreeInstance => settable | FATAL,
        Call::Instantiate => 0,
        Call::SetupExperiment | Call::EnterInitializationMode => INST,
        Call::ExitInitializationMode => INIT,
        // Allowed in the super state Initialized.
        Call::Terminate => running,
        // Start values can be read in Instantiated (2.3, state Instantiated).
        Call::GetReal | Call::GetInteger | Call::GetBoolean | Call::Get => settable,
        // Continuous-Time Mode: continuous inputs and states only (Instance::check_settable).
        Call::SetReal => INST | INIT | running,
        Call::SetInteger | Call::SetBoolean | Call::Set => INST | INIT | (running & !CONT),
        Call::DoStep if !model_exchange => DONE,
        Call::Unsupported | Call::GetRealOutputDerivatives if !model_exchange => settable,
        Call::GetDirectionalDerivative if !model_exchange => settable,
        Call::GetDirectionalDerivative => INIT | EVENT | CONT | TERM,
        Call::Unsupported => settable,
        Call::EnterEventMode => CONT,
        Call::NewDiscreteStates | Call::EnterContinuousTimeMode => EVENT,
        Call::CompletedIntegratorStep | Call::SetTime | Call::SetContinuousStates => CONT,
        Call::GetDerivatives
        | Call::GetEventIndicators
        | Call::GetContinuousStates
        | Call::GetNominalsOfContinuousStates => INIT | EVENT | CONT | TERM,
        // Constants of the model description: every state of FMU State Settable, as the
        // Reference FMUs do (the standard lists Instantiated and Event Mode).
        Call::GetNumberOfContinuousStates | Call::GetNumberOfEventIndicators => settable,
        // FMI 2.0 only, or Co-Simulation only.
        _ => 0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::standard::{Fmi2, Fmi3, Standard};

    const CS: Interface = Interface::CoSimulation;
    const ME: Interface = Interface::ModelExchange;

    #[test]
    fn nothing_but_free_instance_is_allowed_after_fatal() {
        for call in [
            Call::SetDebugLogging,
            Call::Reset,
            Call::Get,
            Call::Set,
            Call::DoStep,
            Call::Terminate,
            Call::GetStatus,
        ] {
            assert!(
                !Fmi2::is_allowed(call, State::Fatal, CS)
                    && !Fmi3::is_allowed(call, State::Fatal, CS),
                "{call:?}"
            );
        }
        assert!(Fmi2::is_allowed(Call::FreeInstance, State::Fatal, CS));
        assert!(Fmi3::is_allowed(Call::FreeInstance, State::Fatal, CS));
    }

    #[test]
    fn do_step_only_in_step_complete() {
        for s in State::ALL {
            assert_eq!(
                (
                    Fmi2::is_allowed(Call::DoStep, s, CS),
                    Fmi3::is_allowed(Call::DoStep, s, CS)
                ),
                (s == State::StepComplete, s == State::StepComplete),
                "{s:?}"
            );
        }
    }

    #[test]
    fn set_is_forbidden_after_a_failed_step_and_in_error() {
        for s in [State::StepFailed, State::Terminated, State::Error] {
            assert!(!Fmi2::is_allowed(Call::Set, s, CS));
            assert!(Fmi2::is_allowed(Call::Get, s, CS));
        }
        assert!(!Fmi3::is_allowed(Call::Set, State::Terminated, CS));
        assert!(Fmi3::is_allowed(Call::Get, State::Terminated, CS));
        // FMI 2.0 reads nothing before initialization; FMI 3.0 reads start values there.
        assert!(!Fmi2::is_allowed(Call::Get, State::Instantiated, CS));
        assert!(Fmi3::is_allowed(Call::Get, State::Instantiated, CS));
    }

    #[test]
    fn each_interface_has_its_own_functions() {
        for s in State::ALL {
            for v in [Fmi2::is_allowed, Fmi3::is_allowed] {
                assert!(!v(Call::DoStep, s, ME), "{s:?}");
                for call in [
                    Call::SetTime,
                    Call::GetDerivatives,
                    Call::NewDiscreteStates,
                    Call::EnterContinuousTimeMode,
                    Call::CompletedIntegratorStep,
                    Call::SetContinuousStates,
                ] {
                    // A Co-Simulation instance never enters the states these are allowed in.
                    assert!(
                        !v(call, s, ME)
                            || matches!(s, State::EventMode | State::ContinuousTimeMode)
                            || [Call::GetDerivatives].contains(&call),
                        "{call:?} in {s:?}"
                    );
                }
            }
        }
        // Model Exchange: ExitInitializationMode leads to Event Mode, where the discrete states
        // are updated and continuous time is entered; the solver's calls are Continuous-Time
        // Mode's.
        for v in [Fmi2::is_allowed, Fmi3::is_allowed] {
            assert!(v(Call::NewDiscreteStates, State::EventMode, ME));
            assert!(v(Call::EnterContinuousTimeMode, State::EventMode, ME));
            assert!(!v(
                Call::EnterContinuousTimeMode,
                State::ContinuousTimeMode,
                ME
            ));
            for call in [
                Call::SetTime,
                Call::SetContinuousStates,
                Call::CompletedIntegratorStep,
            ] {
                assert!(v(call, State::ContinuousTimeMode, ME), "{call:?}");
                assert!(!v(call, State::EventMode, ME), "{call:?}");
            }
            assert!(v(Call::Terminate, State::ContinuousTimeMode, ME));
            assert!(!v(Call::SetInteger, State::ContinuousTimeMode, ME));
            assert!(v(Call::SetReal, State::ContinuousTimeMode, ME));
        }
        // FMI 2.0 enters Event Mode again from Event Mode, FMI 3.0 only from Continuous-Time Mode.
        assert!(Fmi2::is_allowed(Call::EnterEventMode, State::EventMode, ME));
        assert!(!Fmi3::is_allowed(
            Call::EnterEventMode,
            State::EventMode,
            ME
        ));
        // FMI 2.0 gives the nominals of the states before initialization.
        assert!(Fmi2::is_allowed(
            Call::GetNominalsOfContinuousStates,
            State::Instantiated,
            ME
        ));
        assert!(!Fmi3::is_allowed(
            Call::GetNominalsOfContinuousStates,
            State::Instantiated,
            ME
        ));
    }
}
