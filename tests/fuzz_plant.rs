//! The API fuzzer (tests/fuzz) on the FlexibleJointPlant FMU.

mod api {
    pub use flexible_joint_fmu::md::flexible_joint_plant as md;
    pub use plant_fmi2::fmi2_api::*;
}
mod common;
mod fuzz;

#[test]
fn random_calls_never_crash_hang_or_leak_non_finite_numbers() {
    fuzz::run();
}
