//! A generic FMI 2.0 Co-Simulation layer for any [`instance::FmuModel`].

pub mod description;
pub mod instance;
pub mod logger;
pub mod state;
pub mod types;
