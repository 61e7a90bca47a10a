//! The verdict of the state-machine tests of both versions on one call in one state: an allowed
//! call is not refused for its sequence; a forbidden one answers Error with a message that says
//! "illegal call sequence" and names the state, in the category logStatusError.

use flexible_joint_fmu::state::{Call, State};
use flexible_joint_fmu::{Standard, Status};

/// The calls both versions have, tested in every reachable state.
pub const CALLS_OF_BOTH: [Call; 20] = [
    Call::SetDebugLogging,
    Call::EnterInitializationMode,
    Call::ExitInitializationMode,
    Call::Terminate,
    Call::Reset,
    Call::GetReal,
    Call::GetInteger,
    Call::GetBoolean,
    Call::Get,
    Call::SetReal,
    Call::SetInteger,
    Call::SetBoolean,
    Call::Set,
    Call::GetFmuState,
    Call::SetFmuState,
    Call::FreeFmuState,
    Call::SerializedFmuStateSize,
    Call::SerializeFmuState,
    Call::DeserializeFmuState,
    Call::DoStep,
];

/// Checks `status` and `messages` (status, category, text) of `call` made in `state`; returns
/// whether the call was forbidden.
pub fn judge<V: Standard>(
    call: Call,
    state: State,
    status: Status,
    messages: &[(i32, String, String)],
) -> bool {
    let illegal = messages
        .iter()
        .any(|m| m.2.contains("illegal call sequence"));
    if V::is_allowed(call, state) {
        assert!(!illegal, "{call:?} in {state:?} is allowed: {messages:?}");
        return false;
    }
    assert_eq!(status, Status::Error, "{call:?} in {state:?}");
    assert!(illegal, "{call:?} in {state:?}: {messages:?}");
    assert!(
        messages
            .iter()
            .any(|m| m.2.contains(V::state_name(state)) && m.1 == "logStatusError"),
        "{call:?} in {state:?} must name the state: {messages:?}"
    );
    true
}
