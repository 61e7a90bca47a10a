//! The one declaration of every variable of an FMU (`modelDescription/<Model>.xml`), and what
//! is written from it:
//! - [`fmi2`]: the FMI 2.0 `modelDescription.xml`, checked against the rules of the standard
//!   that a declaration could break;
//! - [`fmi3`]: the FMI 3.0 `modelDescription.xml` of the same variables;
//! - [`rust`]: the value references, the variable table, the get/set binding of the FMU
//!   crate and the parameter presets of the model crate;
//! - [`units`]: the base units of every unit name, from which `<UnitDefinitions>` is written.
//!
//! The declaration's vocabulary is FMI's, more compact: an array of variables is one element
//! (`size="4"`, names `c[1]` … `c[4]`, or a name template), and each element names the Rust
//! field or expression it binds to. docs/architecture.md describes it with an example.

pub mod fmi2;
pub mod fmi3;
mod parse;
pub mod rust;
pub mod ssv;
pub mod units;
mod xml;

pub use parse::{parse, Model, Preset, Var};
