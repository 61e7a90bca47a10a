//! The bindings of each model to its FMU variables.

pub mod plant;
