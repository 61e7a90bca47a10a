//! The controller of Chatlatanagulchai and Meckl, Section III, in plain Rust (no FMI types),
//! from the measured link angles only. It depends on nothing of the plant.
//!
//! Each file is a part of the paper:
//! - [`identifier`]: the HODNN identifier, eqs. (4)–(5);
//! - [`output_derivatives`]: the output-derivative map Ĥ, eq. (6), and its Jacobian;
//! - [`observer`]: the observer, eq. (7);
//! - [`backstepping`]: backstepping with the smooth VSC terms, eq. (8), on the Taylor jets of
//!   [`jet`];
//! - [`adaptation`]: the adaptation laws, eq. (9);
//! - [`hodnn`]: the whole law: prediction, correction, control and adaptation;
//! - [`supervisor`]: what keeps the observer, the identifier and the weights bounded (not in
//!   the paper); [`governor`]: what keeps the loop of (8) from chattering when the arm's input
//!   gain is larger than the identifier's ĝ4 (not in the paper);
//! - [`edge_read`]: the read of a payload edge from the link angles, and [`programme`]: the
//!   planned answer to it (neither in the paper; the re-run from the edge is in [`sampled`]);
//! - [`mod@reference`]: the Section IV reference (square wave through 1/(s + 2)³);
//! - [`sampled`]: the timing (u for the end of each communication step from the observer's
//!   prediction), the saturation ±u_max and the health signals around the law; [`baseline`]:
//!   the link-angle PD law it is compared with (not in the paper);
//! - [`presets`]: the default configuration and Section IV as printed.

pub mod adaptation;
pub mod backstepping;
pub mod baseline;
pub mod edge_read;
pub mod governor;
pub mod hodnn;
pub mod identifier;
pub mod jet;
pub mod observer;
pub mod output_derivatives;
pub mod presets;
pub mod programme;
pub mod reference;
pub mod sampled;
pub mod supervisor;

pub use hodnn::{HodnnController, HodnnParams};
pub use sampled::{
    ControlLaw, ControllerParams, ControllerState, Measurement, OutputTiming, SampledController,
    StepReport,
};
pub use supervisor::SupervisorCause;
