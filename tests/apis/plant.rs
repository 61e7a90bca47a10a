// The plant FMU's two libraries under the module names the shared test code uses (`crate::api`
// for FMI 2.0, `crate::api3` for FMI 3.0), for `include!` at the root of a test or benchmark.

/// The plant FMU, FMI 2.0.
#[allow(unused_imports)] // a test uses one version or both
mod api {
    pub use flexible_joint_fmu::md::flexible_joint_plant as md;
    pub use plant_fmi2::fmi2_api::*;
    pub use plant_fmi2::fmi2_model_exchange_api::*;
}
/// The plant FMU, FMI 3.0.
#[allow(unused_imports)] // a test uses one version or both
mod api3 {
    pub use flexible_joint_fmu::md::flexible_joint_plant as md;
    pub use plant_fmi3::fmi3_api::*;
}
