//! The API fuzzer (tests/fuzz), FMI 2.0 and FMI 3.0, on the FlexibleJointController FMU.

include!("apis/controller.rs");
mod common;
mod common3;
mod fuzz;

#[test]
fn random_fmi2_calls_never_crash_hang_or_leak_non_finite_numbers() {
    fuzz::run::<fuzz::fmi2::Fmi2Api>();
}

#[test]
fn random_fmi3_calls_never_crash_hang_or_leak_non_finite_numbers() {
    fuzz::run::<fuzz::fmi3::Fmi3Api>();
}
