//! The FMI 2.0 Co-Simulation state machine (FMI 2.0.4, section 4.2.4, "State Machine of
//! Calling Sequence from Master to Slave"), error and fatal states included.

/// The states an instance can be in. `StepInProgress` and `StepCanceled` exist in the standard
/// but are never entered: `fmi2DoStep` never returns fmi2Pending.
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

    pub fn name(self) -> &'static str {
        match self {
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

    fn bit(self) -> u16 {
        self as u16
    }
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

/// The functions that take an instance, with the states the standard allows each in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Call {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    Get,
    Set,
    GetFmuState,
    SetFmuState,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
}

impl Call {
    /// The allowed states, transcribed from the standard's table.
    pub const fn allowed(self) -> u16 {
        match self {
            Call::SetDebugLogging => INST | INIT | DONE | PROG | FAIL | CANC | TERM | ERR,
            // The table forbids fmi2FreeInstance only in stepInProgress (never entered here) and
            // fatal; in fatal, freeing is still the only way to release the memory, so it is
            // accepted there too.
            Call::FreeInstance => INST | INIT | DONE | FAIL | CANC | TERM | ERR | FATAL,
            Call::SetupExperiment | Call::EnterInitializationMode => INST,
            Call::ExitInitializationMode => INIT,
            Call::Terminate => DONE | FAIL,
            Call::Reset => INST | INIT | DONE | FAIL | CANC | TERM | ERR,
            Call::Get => INIT | DONE | FAIL | CANC | TERM | ERR,
            Call::Set => INST | INIT | DONE,
            Call::GetFmuState => INST | INIT | DONE | FAIL | CANC | TERM | ERR,
            Call::SetFmuState => INST | INIT | DONE | FAIL | CANC | TERM | ERR,
            Call::GetDirectionalDerivative => INIT | DONE | FAIL | CANC | TERM | ERR,
            Call::SetRealInputDerivatives => INST | INIT | DONE,
            Call::GetRealOutputDerivatives => DONE | FAIL | CANC | TERM | ERR,
            Call::DoStep => DONE,
            Call::CancelStep => PROG,
            Call::GetStatus => DONE | PROG | FAIL | TERM,
        }
    }

    pub fn is_allowed_in(self, state: State) -> bool {
        self.allowed() & state.bit() != 0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
            assert!(!call.is_allowed_in(State::Fatal), "{call:?}");
        }
        assert!(Call::FreeInstance.is_allowed_in(State::Fatal));
    }

    #[test]
    fn do_step_only_in_step_complete() {
        for s in State::ALL {
            assert_eq!(
                Call::DoStep.is_allowed_in(s),
                s == State::StepComplete,
                "{s:?}"
            );
        }
    }

    #[test]
    fn set_is_forbidden_after_a_failed_step_and_in_error() {
        for s in [State::StepFailed, State::Terminated, State::Error] {
            assert!(!Call::Set.is_allowed_in(s));
            assert!(Call::Get.is_allowed_in(s));
        }
        assert!(!Call::Get.is_allowed_in(State::Instantiated));
    }
}
