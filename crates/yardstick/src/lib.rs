//! The yardstick of the closed loop, on the master's side.
//!
//! A figure of merit of the controller is the error of the plant's link angles against the
//! reference the user asked for: the Section IV square wave through 1/(s + p)³, or an external
//! command through p³/(s + p)³, computed here from what the controller was given (its
//! `reference.*` parameters, the measured y(0), the commands the master set), never read from
//! the controller. This crate depends on neither model: the controller cannot move the ruler.
//!
//! - [`mod@reference`]: the user's reference, exact for the commands a master holds over its steps.
//! - [`figures`]: the figures of merit against it, how far the controller's own θd strayed from
//!   it, and the bars.

pub mod figures;
pub mod reference;

pub use figures::{Bars, Figures, Judged, BARS, DIVERGED, SETTLE, STRAY_TOLERANCE};
pub use reference::{ReferenceSpec, Source, UserReference};
