//! The models, in plain Rust: no FMI types.

pub mod actuator;
pub mod noise;
pub mod plant;
pub mod reference;
