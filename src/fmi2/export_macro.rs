//! [`crate::export_fmi2`]: the 34 symbols of an FMU's library, or 44 with Model Exchange.

/// Exports the 34 functions of the FMI 2.0 common and Co-Simulation APIs for the model type
/// `$model` (an [`crate::FmuModel`]) under the standard's names, each a one-line call of its
/// implementation in [`crate::fmi2::exports`]; with `model_exchange`, also the 10 functions of
/// Model Exchange (for a model whose description declares `<ModelExchange>`). Invoke it once,
/// in the crate that builds the FMU's `cdylib`: `flexible_joint_fmu::export_fmi2!(PlantFmu,
/// model_exchange);`. A compile-time check pins each function to its C signature in
/// [`crate::fmi2::abi`].
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty, model_exchange) => {
        $crate::export_fmi2!($model);

        /// The FMI 2.0 Model Exchange functions of this FMU.
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub mod fmi2_model_exchange_api {
            use super::*;
            use $crate::fmi2::abi::*;
            use $crate::fmi2::exports as x;
            use $crate::fmi2::*;
            use $crate::libc::size_t;

            type M = $model;

            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterEventMode(c: Fmi2Component) -> Fmi2Status {
                x::enter_event_mode::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2NewDiscreteStates(
                c: Fmi2Component,
                info: *mut Fmi2EventInfo,
            ) -> Fmi2Status {
                x::new_discrete_states::<M>(c, info)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: Fmi2Component) -> Fmi2Status {
                x::enter_continuous_time_mode::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
                c: Fmi2Component,
                _no_set_fmu_state_prior_to_current_point: Fmi2Boolean,
                enter_event_mode: *mut Fmi2Boolean,
                terminate_simulation: *mut Fmi2Boolean,
            ) -> Fmi2Status {
                x::completed_integrator_step::<M>(c, enter_event_mode, terminate_simulation)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetTime(c: Fmi2Component, time: Fmi2Real) -> Fmi2Status {
                x::set_time::<M>(c, time)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetContinuousStates(
                c: Fmi2Component,
                x: *const Fmi2Real,
                nx: size_t,
            ) -> Fmi2Status {
                x::set_continuous_states::<M>(c, x, nx)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDerivatives(
                c: Fmi2Component,
                derivatives: *mut Fmi2Real,
                nx: size_t,
            ) -> Fmi2Status {
                x::get_derivatives::<M>(c, derivatives, nx)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetEventIndicators(
                c: Fmi2Component,
                event_indicators: *mut Fmi2Real,
                ni: size_t,
            ) -> Fmi2Status {
                x::get_event_indicators::<M>(c, event_indicators, ni)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetContinuousStates(
                c: Fmi2Component,
                x: *mut Fmi2Real,
                nx: size_t,
            ) -> Fmi2Status {
                x::get_continuous_states::<M>(c, x, nx)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
                c: Fmi2Component,
                x_nominal: *mut Fmi2Real,
                nx: size_t,
            ) -> Fmi2Status {
                x::get_nominals_of_continuous_states::<M>(c, x_nominal, nx)
            }

            // Each export has exactly the C type of its function (fmi2FunctionTypes.h).
            const _: (
                Fmi2EnterEventModeFn,
                Fmi2NewDiscreteStatesFn,
                Fmi2EnterContinuousTimeModeFn,
                Fmi2CompletedIntegratorStepFn,
                Fmi2SetTimeFn,
                Fmi2SetContinuousStatesFn,
                Fmi2GetDerivativesFn,
                Fmi2GetEventIndicatorsFn,
                Fmi2GetContinuousStatesFn,
                Fmi2GetNominalsOfContinuousStatesFn,
            ) = (
                fmi2EnterEventMode,
                fmi2NewDiscreteStates,
                fmi2EnterContinuousTimeMode,
                fmi2CompletedIntegratorStep,
                fmi2SetTime,
                fmi2SetContinuousStates,
                fmi2GetDerivatives,
                fmi2GetEventIndicators,
                fmi2GetContinuousStates,
                fmi2GetNominalsOfContinuousStates,
            );
        }
    };
    ($model:ty) => {
        /// The FMI 2.0 API of this FMU (see `flexible_joint_fmu::fmi2::exports`).
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub mod fmi2_api {
            use super::*;
            use $crate::fmi2::abi::*;
            use $crate::fmi2::exports as x;
            use $crate::fmi2::*;
            use $crate::libc::{c_char, size_t};

            type M = $model;

            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                x::get_types_platform()
            }
            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> *const c_char {
                x::get_version()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: Fmi2Component,
                logging_on: Fmi2Boolean,
                n_categories: size_t,
                categories: *const Fmi2String,
            ) -> Fmi2Status {
                x::set_debug_logging::<M>(c, logging_on, n_categories, categories)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                instance_name: Fmi2String,
                fmu_type: Fmi2Type,
                fmu_guid: Fmi2String,
                _fmu_resource_location: Fmi2String,
                functions: *const Fmi2CallbackFunctions,
                _visible: Fmi2Boolean,
                logging_on: Fmi2Boolean,
            ) -> Fmi2Component {
                x::instantiate::<M>(instance_name, fmu_type, fmu_guid, functions, logging_on)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: Fmi2Component) {
                x::free_instance::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: Fmi2Component,
                tolerance_defined: Fmi2Boolean,
                tolerance: Fmi2Real,
                start_time: Fmi2Real,
                stop_time_defined: Fmi2Boolean,
                stop_time: Fmi2Real,
            ) -> Fmi2Status {
                x::setup_experiment::<M>(
                    c,
                    (tolerance_defined != FMI2_FALSE).then_some(tolerance),
                    start_time,
                    (stop_time_defined != FMI2_FALSE).then_some(stop_time),
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Fmi2Component) -> Fmi2Status {
                x::enter_initialization_mode::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Fmi2Component) -> Fmi2Status {
                x::exit_initialization_mode::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Terminate(c: Fmi2Component) -> Fmi2Status {
                x::terminate::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Reset(c: Fmi2Component) -> Fmi2Status {
                x::reset::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                nvr: size_t,
                value: *mut Fmi2Real,
            ) -> Fmi2Status {
                x::get_real::<M>(c, vr, nvr, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                nvr: size_t,
                value: *mut Fmi2Integer,
            ) -> Fmi2Status {
                x::get_integer::<M>(c, vr, nvr, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                nvr: size_t,
                value: *mut Fmi2Boolean,
            ) -> Fmi2Status {
                x::get_boolean::<M>(c, vr, nvr, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                nvr: size_t,
                value: *mut Fmi2String,
            ) -> Fmi2Status {
                x::get_string::<M>(c, vr, nvr, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                nvr: size_t,
                value: *const Fmi2Real,
            ) -> Fmi2Status {
                x::set_real::<M>(c, vr, nvr, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                nvr: size_t,
                value: *const Fmi2Integer,
            ) -> Fmi2Status {
                x::set_integer::<M>(c, vr, nvr, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                nvr: size_t,
                value: *const Fmi2Boolean,
            ) -> Fmi2Status {
                x::set_boolean::<M>(c, vr, nvr, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(
                c: Fmi2Component,
                vr: *const Fmi2ValueReference,
                nvr: size_t,
                value: *const Fmi2String,
            ) -> Fmi2Status {
                x::set_string::<M>(c, vr, nvr, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: Fmi2Component,
                state: *mut Fmi2FmuState,
            ) -> Fmi2Status {
                x::get_fmu_state::<M>(c, state)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(
                c: Fmi2Component,
                state: Fmi2FmuState,
            ) -> Fmi2Status {
                x::set_fmu_state::<M>(c, state)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: Fmi2Component,
                state: *mut Fmi2FmuState,
            ) -> Fmi2Status {
                x::free_fmu_state::<M>(c, state)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: Fmi2Component,
                state: Fmi2FmuState,
                size: *mut size_t,
            ) -> Fmi2Status {
                x::serialized_fmu_state_size::<M>(c, state, size)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: Fmi2Component,
                state: Fmi2FmuState,
                serialized_state: *mut Fmi2Byte,
                size: size_t,
            ) -> Fmi2Status {
                x::serialize_fmu_state::<M>(c, state, serialized_state, size)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: Fmi2Component,
                serialized_state: *const Fmi2Byte,
                size: size_t,
                state: *mut Fmi2FmuState,
            ) -> Fmi2Status {
                x::deserialize_fmu_state::<M>(c, serialized_state, size, state)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: Fmi2Component,
                unknown: *const Fmi2ValueReference,
                n_unknown: size_t,
                known: *const Fmi2ValueReference,
                n_known: size_t,
                dv_known: *const Fmi2Real,
                dv_unknown: *mut Fmi2Real,
            ) -> Fmi2Status {
                x::get_directional_derivative::<M>(
                    c, unknown, n_unknown, known, n_known, dv_known, dv_unknown,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: Fmi2Component,
                _vr: *const Fmi2ValueReference,
                _nvr: size_t,
                _order: *const Fmi2Integer,
                _value: *const Fmi2Real,
            ) -> Fmi2Status {
                x::set_real_input_derivatives::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: Fmi2Component,
                _vr: *const Fmi2ValueReference,
                _nvr: size_t,
                _order: *const Fmi2Integer,
                _value: *mut Fmi2Real,
            ) -> Fmi2Status {
                x::get_real_output_derivatives::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(
                c: Fmi2Component,
                current_communication_point: Fmi2Real,
                communication_step_size: Fmi2Real,
                _no_set_fmu_state_prior_to_current_point: Fmi2Boolean,
            ) -> Fmi2Status {
                x::do_step::<M>(c, current_communication_point, communication_step_size)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CancelStep(c: Fmi2Component) -> Fmi2Status {
                x::cancel_step::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: Fmi2Component,
                kind: Fmi2StatusKind,
                value: *mut Fmi2Status,
            ) -> Fmi2Status {
                x::get_status::<M>(c, kind, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: Fmi2Component,
                kind: Fmi2StatusKind,
                value: *mut Fmi2Real,
            ) -> Fmi2Status {
                x::get_real_status::<M>(c, kind, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: Fmi2Component,
                kind: Fmi2StatusKind,
                value: *mut Fmi2Integer,
            ) -> Fmi2Status {
                x::get_integer_status::<M>(c, kind, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: Fmi2Component,
                kind: Fmi2StatusKind,
                value: *mut Fmi2Boolean,
            ) -> Fmi2Status {
                x::get_boolean_status::<M>(c, kind, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: Fmi2Component,
                kind: Fmi2StatusKind,
                value: *mut Fmi2String,
            ) -> Fmi2Status {
                x::get_string_status::<M>(c, kind, value)
            }

            // Each export has exactly the C type of its function (fmi2FunctionTypes.h).
            const _: (
                Fmi2GetTypesPlatformFn,
                Fmi2GetVersionFn,
                Fmi2SetDebugLoggingFn,
                Fmi2InstantiateFn,
                Fmi2FreeInstanceFn,
                Fmi2SetupExperimentFn,
                Fmi2EnterInitializationModeFn,
                Fmi2ExitInitializationModeFn,
                Fmi2TerminateFn,
                Fmi2ResetFn,
                Fmi2GetRealFn,
                Fmi2GetIntegerFn,
                Fmi2GetBooleanFn,
                Fmi2GetStringFn,
                Fmi2SetRealFn,
                Fmi2SetIntegerFn,
                Fmi2SetBooleanFn,
                Fmi2SetStringFn,
            ) = (
                fmi2GetTypesPlatform,
                fmi2GetVersion,
                fmi2SetDebugLogging,
                fmi2Instantiate,
                fmi2FreeInstance,
                fmi2SetupExperiment,
                fmi2EnterInitializationMode,
                fmi2ExitInitializationMode,
                fmi2Terminate,
                fmi2Reset,
                fmi2GetReal,
                fmi2GetInteger,
                fmi2GetBoolean,
                fmi2GetString,
                fmi2SetReal,
                fmi2SetInteger,
                fmi2SetBoolean,
                fmi2SetString,
            );
            const _: (
                Fmi2GetFmuStateFn,
                Fmi2SetFmuStateFn,
                Fmi2FreeFmuStateFn,
                Fmi2SerializedFmuStateSizeFn,
                Fmi2SerializeFmuStateFn,
                Fmi2DeSerializeFmuStateFn,
                Fmi2GetDirectionalDerivativeFn,
                Fmi2SetRealInputDerivativesFn,
                Fmi2GetRealOutputDerivativesFn,
                Fmi2DoStepFn,
                Fmi2CancelStepFn,
                Fmi2GetStatusFn,
                Fmi2GetRealStatusFn,
                Fmi2GetIntegerStatusFn,
                Fmi2GetBooleanStatusFn,
                Fmi2GetStringStatusFn,
            ) = (
                fmi2GetFMUstate,
                fmi2SetFMUstate,
                fmi2FreeFMUstate,
                fmi2SerializedFMUstateSize,
                fmi2SerializeFMUstate,
                fmi2DeSerializeFMUstate,
                fmi2GetDirectionalDerivative,
                fmi2SetRealInputDerivatives,
                fmi2GetRealOutputDerivatives,
                fmi2DoStep,
                fmi2CancelStep,
                fmi2GetStatus,
                fmi2GetRealStatus,
                fmi2GetIntegerStatus,
                fmi2GetBooleanStatus,
                fmi2GetStringStatus,
            );
        }
    };
}
