//! The API fuzzer (tests/fuzz) on the FlexibleJointController FMU.

mod api {
    pub use controller_fmi2::fmi2_api::*;
    pub use flexible_joint_fmu::md::flexible_joint_controller as md;
}
mod common;
mod fuzz;

#[test]
fn random_calls_never_crash_hang_or_leak_non_finite_numbers() {
    fuzz::run();
}
