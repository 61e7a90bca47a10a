//! The models, in plain Rust: no FMI types.

pub mod actuator;
pub mod baseline;
pub mod closed_loop;
pub mod controller;
pub mod hodnn;
pub mod hodnn_fit;
pub mod noise;
pub mod plant;
pub mod reference;
