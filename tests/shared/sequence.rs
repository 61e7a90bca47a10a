//! The verdict of the state-machine tests of both versions and both interfaces on one call in
//! one state: an allowed call is not refused for its sequence; a forbidden one answers Error
//! with a message that says "illegal call sequence" and names the state (or, for a function of
//! the other interface, "not available" and names both), in the category logStatusError.

use flexible_joint_fmu::state::{Call, Interface, State};
use flexible_joint_fmu::{Standard, Status};

/// The calls both versions have, tested in every reachable state.
#[allow(dead_code)] // not every test binary of the state tables uses it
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

/// Checks `status` and `messages` (status, category, text) of `call` made in `state` of an
/// instance of `interface`; returns whether the call was forbidden.
pub fn judge<V: Standard>(
    call: Call,
    state: State,
    interface: Interface,
    status: Status,
    messages: &[(i32, String, String)],
) -> bool {
    let illegal = messages
        .iter()
        .any(|m| m.2.contains("illegal call sequence") || m.2.contains("not available"));
    if V::is_allowed(call, state, interface) {
        assert!(!illegal, "{call:?} in {state:?} is allowed: {messages:?}");
        return false;
    }
    assert_eq!(status, Status::Error, "{call:?} in {state:?}");
    if let Some(other) = call.interface().filter(|&i| i != interface) {
        assert!(
            messages.iter().any(|m| m.2.contains("not available")
                && m.2.contains(other.name())
                && m.2.contains(interface.name())
                && m.1 == "logStatusError"),
            "{call:?} of {other:?} on a {interface:?} instance: {messages:?}"
        );
        return true;
    }
    assert!(illegal, "{call:?} in {state:?}: {messages:?}");
    assert!(
        messages
            .iter()
            .any(|m| m.2.contains(V::state_name(state)) && m.1 == "logStatusError"),
        "{call:?} in {state:?} must name the state: {messages:?}"
    );
    true
}
