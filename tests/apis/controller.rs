// The controller FMU's two libraries under the module names the shared test code uses
// (`crate::api` for FMI 2.0, `crate::api3` for FMI 3.0), for `include!` at the root of a test or
// benchmark.

/// The controller FMU, FMI 2.0.
#[allow(unused_imports)] // a test uses one version or both
mod api {
    pub use controller_fmi2::fmi2_api::*;
    pub use flexible_joint_fmu::md::flexible_joint_controller as md;
    pub use model_exchange::*;

    /// The controller has no Model Exchange, so its library exports no fmi2 Model Exchange
    /// function; these are the generic layer's for its model, for the tests that call them on
    /// every FMU (what a controller instance answers: not available).
    #[allow(non_snake_case, clippy::missing_safety_doc, dead_code)]
    mod model_exchange {
        use controller_fmi2::ControllerFmu as M;
        use flexible_joint_fmu::fmi2::exports as x;
        use flexible_joint_fmu::fmi2::{Fmi2Boolean, Fmi2Component, Fmi2EventInfo, Fmi2Status};

        pub unsafe fn fmi2EnterEventMode(c: Fmi2Component) -> Fmi2Status {
            x::enter_event_mode::<M>(c)
        }
        pub unsafe fn fmi2NewDiscreteStates(c: Fmi2Component, i: *mut Fmi2EventInfo) -> Fmi2Status {
            x::new_discrete_states::<M>(c, i)
        }
        pub unsafe fn fmi2EnterContinuousTimeMode(c: Fmi2Component) -> Fmi2Status {
            x::enter_continuous_time_mode::<M>(c)
        }
        pub unsafe fn fmi2CompletedIntegratorStep(
            c: Fmi2Component,
            _no_prior: Fmi2Boolean,
            event: *mut Fmi2Boolean,
            terminate: *mut Fmi2Boolean,
        ) -> Fmi2Status {
            x::completed_integrator_step::<M>(c, event, terminate)
        }
        pub unsafe fn fmi2SetTime(c: Fmi2Component, t: f64) -> Fmi2Status {
            x::set_time::<M>(c, t)
        }
        pub unsafe fn fmi2SetContinuousStates(c: Fmi2Component, x: *const f64, n: usize) -> Fmi2Status {
            x::set_continuous_states::<M>(c, x, n)
        }
        pub unsafe fn fmi2GetDerivatives(c: Fmi2Component, dx: *mut f64, n: usize) -> Fmi2Status {
            x::get_derivatives::<M>(c, dx, n)
        }
        pub unsafe fn fmi2GetEventIndicators(c: Fmi2Component, z: *mut f64, n: usize) -> Fmi2Status {
            x::get_event_indicators::<M>(c, z, n)
        }
        pub unsafe fn fmi2GetContinuousStates(c: Fmi2Component, x: *mut f64, n: usize) -> Fmi2Status {
            x::get_continuous_states::<M>(c, x, n)
        }
        pub unsafe fn fmi2GetNominalsOfContinuousStates(
            c: Fmi2Component,
            x: *mut f64,
            n: usize,
        ) -> Fmi2Status {
            x::get_nominals_of_continuous_states::<M>(c, x, n)
        }
    }
}
/// The controller FMU, FMI 3.0.
#[allow(unused_imports)] // a test uses one version or both
mod api3 {
    pub use controller_fmi3::fmi3_api::*;
    pub use flexible_joint_fmu::md::flexible_joint_controller as md;
}
