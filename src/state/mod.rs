//! The Co-Simulation state machines of FMI 2.0 (2.0.4, section 4.2.4, "State Machine of Calling
//! Sequence from Master to Slave", error and fatal states included) and FMI 3.0 (3.0.2,
//! sections 2.3 and 4.2, without Event, Configuration and Intermediate Update Mode, which this
//! FMU does not have): the states, the calls, and the table of which call each state allows.

/// The states an instance can be in. FMI 2.0 enters all but `StepInProgress` and
/// `StepCanceled` (`fmi2DoStep` never returns fmi2Pending). FMI 3.0 enters `Instantiated`,
/// `InitializationMode`, `StepComplete` (its Step Mode), `Terminated` and, after a caught panic,
/// `Fatal`.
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
}

impl State {
    pub const ALL: [State; 9] = [
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
        State::StepInProgress,
        State::StepFailed,
        State::StepCanceled,
        State::Terminated,
        State::Error,
        State::Fatal,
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
    /// An FMI 3.0 function of an interface or capability this FMU does not have (Model Exchange,
    /// Scheduled Execution, Event Mode, clocks, configuration, derivatives, dependencies): refused
    /// with fmi3Error in every state of the super state FMU State Setable.
    Unsupported,
}

/// FMI 2.0.4, table of section 4.2.4: the allowed states of every function.
pub const fn fmi2_allowed(call: Call) -> u16 {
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
        Call::Unsupported => 0,
    }
}

/// FMI 3.0.2, sections 2.3 and 4.2, for a Co-Simulation FMU without Event Mode and structural
/// parameters. The super state FMU State Setable is Instantiated, Initialization Mode, Step
/// Mode and Terminated; after fmi3Fatal only fmi3FreeInstance is accepted.
pub const fn fmi3_allowed(call: Call) -> u16 {
    const SETTABLE: u16 = INST | INIT | DONE | TERM;
    match call {
        Call::SetDebugLogging
        | Call::Reset
        | Call::GetFmuState
        | Call::SetFmuState
        | Call::FreeFmuState
        | Call::SerializedFmuStateSize
        | Call::SerializeFmuState
        | Call::DeserializeFmuState => SETTABLE,
        Call::FreeInstance => SETTABLE | FATAL,
        Call::Instantiate => 0,
        Call::SetupExperiment | Call::EnterInitializationMode => INST,
        Call::ExitInitializationMode => INIT,
        // Allowed in the super state Initialized: here, Step Mode.
        Call::Terminate => DONE,
        // Start values can be read in Instantiated (2.3, state Instantiated).
        Call::GetReal | Call::GetInteger | Call::GetBoolean | Call::Get => SETTABLE,
        Call::SetReal | Call::SetInteger | Call::SetBoolean | Call::Set => INST | INIT | DONE,
        Call::DoStep => DONE,
        Call::Unsupported | Call::GetDirectionalDerivative | Call::GetRealOutputDerivatives => {
            SETTABLE
        }
        // FMI 2.0 only.
        Call::SetRealInputDerivatives | Call::CancelStep | Call::GetStatus => 0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::standard::{Fmi2, Fmi3, Standard};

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
                !Fmi2::is_allowed(call, State::Fatal) && !Fmi3::is_allowed(call, State::Fatal),
                "{call:?}"
            );
        }
        assert!(Fmi2::is_allowed(Call::FreeInstance, State::Fatal));
        assert!(Fmi3::is_allowed(Call::FreeInstance, State::Fatal));
    }

    #[test]
    fn do_step_only_in_step_complete() {
        for s in State::ALL {
            assert_eq!(
                (
                    Fmi2::is_allowed(Call::DoStep, s),
                    Fmi3::is_allowed(Call::DoStep, s)
                ),
                (s == State::StepComplete, s == State::StepComplete),
                "{s:?}"
            );
        }
    }

    #[test]
    fn set_is_forbidden_after_a_failed_step_and_in_error() {
        for s in [State::StepFailed, State::Terminated, State::Error] {
            assert!(!Fmi2::is_allowed(Call::Set, s));
            assert!(Fmi2::is_allowed(Call::Get, s));
        }
        assert!(!Fmi3::is_allowed(Call::Set, State::Terminated));
        assert!(Fmi3::is_allowed(Call::Get, State::Terminated));
        // FMI 2.0 reads nothing before initialization; FMI 3.0 reads start values there.
        assert!(!Fmi2::is_allowed(Call::Get, State::Instantiated));
        assert!(Fmi3::is_allowed(Call::Get, State::Instantiated));
    }
}
