//! Where the plant and the controller meet, in plain Rust: the closed loop and its figures of
//! merit ([`closed_loop`]), and the offline fit of the controller's initial identifier weights
//! to the plant's equations ([`fit`]), the robustness study's runs ([`study`]). The FMUs never contain this crate.

pub mod closed_loop;
pub mod fit;
pub mod study;
