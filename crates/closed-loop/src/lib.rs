//! Where the plant and the controller meet, in plain Rust: the closed loop and its figures of
//! merit ([`closed_loop`]), the offline fit of the controller's initial identifier weights to
//! the plant's equations ([`fit`]), the robustness study's runs ([`study`]), and the plant
//! linearised along a run for a bound on what any controller can do through a payload edge
//! ([`bound`]). The FMUs never contain this crate.

pub mod bound;
pub mod closed_loop;
pub mod fit;
pub mod study;
