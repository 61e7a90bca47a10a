//! The plant of Chatlatanagulchai and Meckl, in plain Rust (no FMI types): the two-link
//! flexible-joint manipulator of eq. (1) with the Section IV numbers ([`dynamics`]), the
//! actuator's deadzone (2) and backlash (3) ([`actuator`]), the white noise of d_a2, d_a3
//! ([`noise`]), the payload changes ([`payload`]) and every number of them ([`params`]); the
//! same equations as a hybrid system for a solver of the importer's ([`Discrete`]: the discrete
//! states, event indicators and time events of Model Exchange).

pub mod actuator;
pub mod dynamics;
pub mod noise;
pub mod params;
pub mod payload;

pub use dynamics::{Discrete, Jacobian, Plant, StepFailure, EVENT_INDICATORS, STATE_NAMES};
pub use params::{Disturbance, ParamError, PlantParams};
pub use payload::PayloadSchedule;

/// The plant state x̄4 as one vector: [θ1, θ2, θ̇1, θ̇2, θ5, θ6, θ̇5, θ̇6].
pub type State = nalgebra::SVector<f64, 8>;
