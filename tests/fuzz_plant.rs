//! The API fuzzer (tests/fuzz), FMI 2.0 and FMI 3.0, on the FlexibleJointPlant FMU.

include!("apis/plant.rs");
mod common;
mod common3;
mod fuzz;

fuzz_both_versions!();
