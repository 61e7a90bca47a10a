//! [`crate::export_fmi3`]: the 75 symbols of an FMI 3.0 FMU's library.

/// Exports the 75 functions of the FMI 3.0 API (all of fmi3Functions.h, as 2.5 requires) for
/// the model type `$model` (an [`crate::FmuModel`]) under the standard's names, each a call of
/// its implementation in [`crate::fmi3::exports`]; each is pinned at compile time to its C
/// signature in [`crate::fmi3::abi`]. Invoke it once, in the crate that builds the FMU's
/// `cdylib`: `flexible_joint_fmu::export_fmi3!(PlantFmu);`.
#[macro_export]
macro_rules! export_fmi3 {
    ($model:ty) => {
        /// The FMI 3.0 API of this FMU (see `flexible_joint_fmu::fmi3::exports`).
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub mod fmi3_api {
            use super::*;
            use $crate::fmi3::abi::*;
            use $crate::fmi3::exports as x;
            use $crate::fmi3::*;
            use $crate::libc::{c_char, size_t};

            type M = $model;
            /// The value references and their count that many functions start with.
            type References = *const Fmi3ValueReference;

            const NO_DEPENDENCIES: &str =
                "providesPerElementDependencies is false: the dependencies are those of <ModelStructure>";
            const NO_STRUCTURAL_PARAMETERS: &str = "this FMU has no structural parameters";
            const NO_CLOCKS: &str = "this FMU has no clocks";

            #[no_mangle]
            pub extern "C" fn fmi3GetVersion() -> *const c_char {
                x::get_version()
            }
            const _: Fmi3GetVersionFn = fmi3GetVersion;
            $crate::fmi3_delegate!(
                fmi3SetDebugLogging(
                    logging_on: Fmi3Boolean,
                    n_categories: size_t,
                    categories: *const Fmi3String
                ) => set_debug_logging,
                Fmi3SetDebugLoggingFn
            );
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateModelExchange(
                instance_name: Fmi3String,
                instantiation_token: Fmi3String,
                _resource_path: Fmi3String,
                _visible: Fmi3Boolean,
                logging_on: Fmi3Boolean,
                instance_environment: Fmi3InstanceEnvironment,
                log_message: Option<Fmi3LogMessageCallback>,
            ) -> Fmi3Instance {
                x::instantiate_model_exchange::<M>(x::ModelExchangeRequest {
                    instance_name,
                    instantiation_token,
                    logging_on,
                    instance_environment,
                    log_message,
                })
            }
            const _: Fmi3InstantiateModelExchangeFn = fmi3InstantiateModelExchange;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
                instance_name: Fmi3String,
                instantiation_token: Fmi3String,
                _resource_path: Fmi3String,
                _visible: Fmi3Boolean,
                logging_on: Fmi3Boolean,
                event_mode_used: Fmi3Boolean,
                _early_return_allowed: Fmi3Boolean,
                _required_intermediate_variables: *const Fmi3ValueReference,
                n_required_intermediate_variables: size_t,
                instance_environment: Fmi3InstanceEnvironment,
                log_message: Option<Fmi3LogMessageCallback>,
                _intermediate_update: Option<Fmi3IntermediateUpdateCallback>,
            ) -> Fmi3Instance {
                x::instantiate_co_simulation::<M>(x::CoSimulationRequest {
                    instance_name,
                    instantiation_token,
                    logging_on,
                    event_mode_used,
                    n_required_intermediate_variables,
                    instance_environment,
                    log_message,
                })
            }
            const _: Fmi3InstantiateCoSimulationFn = fmi3InstantiateCoSimulation;
            $crate::fmi3_other_instantiation!(fmi3InstantiateScheduledExecution(
                Fmi3String, Fmi3String, Fmi3Boolean, Fmi3Boolean;
                    Option<Fmi3ClockUpdateCallback>, Option<Fmi3LockPreemptionCallback>,
                    Option<Fmi3UnlockPreemptionCallback>
            ), Fmi3InstantiateScheduledExecutionFn);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeInstance(
                instance: Fmi3Instance,
            ) {
                x::free_instance::<M>(instance)
            }
            const _: Fmi3FreeInstanceFn = fmi3FreeInstance;
            $crate::fmi3_delegate!(fmi3EnterInitializationMode(
                tolerance_defined: Fmi3Boolean, tolerance: Fmi3Float64, start_time: Fmi3Float64,
                stop_time_defined: Fmi3Boolean, stop_time: Fmi3Float64
            ) => enter_initialization_mode, Fmi3EnterInitializationModeFn);
            $crate::fmi3_delegate!(
                fmi3ExitInitializationMode() => exit_initialization_mode,
                Fmi3ExitInitializationModeFn
            );
            $crate::fmi3_delegate!(fmi3EnterEventMode() => enter_event_mode, Fmi3EnterEventModeFn);
            $crate::fmi3_delegate!(fmi3Terminate() => terminate, Fmi3TerminateFn);
            $crate::fmi3_delegate!(fmi3Reset() => reset, Fmi3ResetFn);
            $crate::fmi3_values! {
                Fmi3Float64: fmi3GetFloat64 => get_float64, Fmi3GetFloat64Fn; fmi3SetFloat64 => set_float64, Fmi3SetFloat64Fn;
                Fmi3Int32: fmi3GetInt32 => get_int32, Fmi3GetInt32Fn; fmi3SetInt32 => set_int32, Fmi3SetInt32Fn;
                Fmi3Boolean: fmi3GetBoolean => get_boolean, Fmi3GetBooleanFn; fmi3SetBoolean => set_boolean, Fmi3SetBooleanFn;
            }
            $crate::fmi3_values! {
                absent "Float32" Fmi3Float32 [] [n_values]: fmi3GetFloat32 Fmi3GetFloat32Fn, fmi3SetFloat32 Fmi3SetFloat32Fn;
                absent "Int8" Fmi3Int8 [] [n_values]: fmi3GetInt8 Fmi3GetInt8Fn, fmi3SetInt8 Fmi3SetInt8Fn;
                absent "UInt8" Fmi3UInt8 [] [n_values]: fmi3GetUInt8 Fmi3GetUInt8Fn, fmi3SetUInt8 Fmi3SetUInt8Fn;
                absent "Int16" Fmi3Int16 [] [n_values]: fmi3GetInt16 Fmi3GetInt16Fn, fmi3SetInt16 Fmi3SetInt16Fn;
                absent "UInt16" Fmi3UInt16 [] [n_values]: fmi3GetUInt16 Fmi3GetUInt16Fn, fmi3SetUInt16 Fmi3SetUInt16Fn;
                absent "UInt32" Fmi3UInt32 [] [n_values]: fmi3GetUInt32 Fmi3GetUInt32Fn, fmi3SetUInt32 Fmi3SetUInt32Fn;
                absent "Int64" Fmi3Int64 [] [n_values]: fmi3GetInt64 Fmi3GetInt64Fn, fmi3SetInt64 Fmi3SetInt64Fn;
                absent "UInt64" Fmi3UInt64 [] [n_values]: fmi3GetUInt64 Fmi3GetUInt64Fn, fmi3SetUInt64 Fmi3SetUInt64Fn;
                absent "String" Fmi3String [] [n_values]: fmi3GetString Fmi3GetStringFn, fmi3SetString Fmi3SetStringFn;
                absent "Binary" Fmi3Binary [value_sizes] [n_values]: fmi3GetBinary Fmi3GetBinaryFn, fmi3SetBinary Fmi3SetBinaryFn;
                absent "Clock" Fmi3Clock [] []: fmi3GetClock Fmi3GetClockFn, fmi3SetClock Fmi3SetClockFn;
            }
            $crate::fmi3_unsupported!(fmi3GetNumberOfVariableDependencies(
                Fmi3ValueReference, *mut size_t
            ) => NO_DEPENDENCIES, Fmi3GetNumberOfVariableDependenciesFn);
            $crate::fmi3_unsupported!(fmi3GetVariableDependencies(
                Fmi3ValueReference, *mut size_t, *mut Fmi3ValueReference, *mut size_t,
                *mut Fmi3DependencyKind, size_t
            ) => NO_DEPENDENCIES, Fmi3GetVariableDependenciesFn);
            $crate::fmi3_delegate!(
                fmi3GetFMUState(
                    fmu_state: *mut Fmi3FmuState
                ) => get_fmu_state,
                Fmi3GetFmuStateFn
            );
            $crate::fmi3_delegate!(
                fmi3SetFMUState(
                    fmu_state: Fmi3FmuState
                ) => set_fmu_state,
                Fmi3SetFmuStateFn
            );
            $crate::fmi3_delegate!(
                fmi3FreeFMUState(
                    fmu_state: *mut Fmi3FmuState
                ) => free_fmu_state,
                Fmi3FreeFmuStateFn
            );
            $crate::fmi3_delegate!(
                fmi3SerializedFMUStateSize(
                    fmu_state: Fmi3FmuState,
                    size: *mut size_t
                ) => serialized_fmu_state_size,
                Fmi3SerializedFmuStateSizeFn
            );
            $crate::fmi3_delegate!(
                fmi3SerializeFMUState(
                    fmu_state: Fmi3FmuState,
                    serialized_state: *mut Fmi3Byte,
                    size: size_t
                ) => serialize_fmu_state,
                Fmi3SerializeFmuStateFn
            );
            $crate::fmi3_delegate!(
                fmi3DeserializeFMUState(
                    serialized_state: *const Fmi3Byte,
                    size: size_t,
                    fmu_state: *mut Fmi3FmuState
                ) => deserialize_fmu_state,
                Fmi3DeserializeFmuStateFn
            );
            $crate::fmi3_delegate!(fmi3GetDirectionalDerivative(
                unknowns: References, n_unknowns: size_t, knowns: References, n_knowns: size_t,
                seed: *const Fmi3Float64, n_seed: size_t, sensitivity: *mut Fmi3Float64,
                n_sensitivity: size_t
            ) => get_directional_derivative, Fmi3GetDirectionalDerivativeFn);
            $crate::fmi3_unsupported!(fmi3GetAdjointDerivative(
                References, size_t, References, size_t,
                *const Fmi3Float64, size_t, *mut Fmi3Float64, size_t
            ) => "providesAdjointDerivatives is false", Fmi3GetAdjointDerivativeFn);
            $crate::fmi3_unsupported!(fmi3EnterConfigurationMode()
                => NO_STRUCTURAL_PARAMETERS, Fmi3EnterConfigurationModeFn);
            $crate::fmi3_unsupported!(fmi3ExitConfigurationMode()
                => NO_STRUCTURAL_PARAMETERS, Fmi3ExitConfigurationModeFn);
            $crate::fmi3_unsupported!(fmi3GetIntervalDecimal(
                References, size_t, *mut Fmi3Float64, *mut Fmi3IntervalQualifier
            ) => NO_CLOCKS, Fmi3GetIntervalDecimalFn);
            $crate::fmi3_unsupported!(fmi3GetIntervalFraction(
                References, size_t, *mut Fmi3UInt64, *mut Fmi3UInt64,
                *mut Fmi3IntervalQualifier
            ) => NO_CLOCKS, Fmi3GetIntervalFractionFn);
            $crate::fmi3_unsupported!(fmi3GetShiftDecimal(References, size_t, *mut Fmi3Float64)
                => NO_CLOCKS, Fmi3GetShiftDecimalFn);
            $crate::fmi3_unsupported!(fmi3GetShiftFraction(
                References, size_t, *mut Fmi3UInt64, *mut Fmi3UInt64
            ) => NO_CLOCKS, Fmi3GetShiftFractionFn);
            $crate::fmi3_unsupported!(fmi3SetIntervalDecimal(References, size_t, *const Fmi3Float64)
                => NO_CLOCKS, Fmi3SetIntervalDecimalFn);
            $crate::fmi3_unsupported!(fmi3SetIntervalFraction(
                References, size_t, *const Fmi3UInt64, *const Fmi3UInt64
            ) => NO_CLOCKS, Fmi3SetIntervalFractionFn);
            $crate::fmi3_unsupported!(fmi3SetShiftDecimal(References, size_t, *const Fmi3Float64)
                => NO_CLOCKS, Fmi3SetShiftDecimalFn);
            $crate::fmi3_unsupported!(fmi3SetShiftFraction(
                References, size_t, *const Fmi3UInt64, *const Fmi3UInt64
            ) => NO_CLOCKS, Fmi3SetShiftFractionFn);
            $crate::fmi3_unsupported!(fmi3EvaluateDiscreteStates()
                => "providesEvaluateDiscreteStates is false", Fmi3EvaluateDiscreteStatesFn);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
                instance: Fmi3Instance,
                discrete_states_need_update: *mut Fmi3Boolean,
                terminate_simulation: *mut Fmi3Boolean,
                nominals_of_continuous_states_changed: *mut Fmi3Boolean,
                values_of_continuous_states_changed: *mut Fmi3Boolean,
                next_event_time_defined: *mut Fmi3Boolean,
                next_event_time: *mut Fmi3Float64,
            ) -> Fmi3Status {
                x::update_discrete_states::<M>(
                    instance,
                    x::UpdateOutputs {
                        discrete_states_need_update,
                        terminate_simulation,
                        nominals_changed: nominals_of_continuous_states_changed,
                        values_changed: values_of_continuous_states_changed,
                        next_event_time_defined,
                        next_event_time,
                    },
                )
            }
            const _: Fmi3UpdateDiscreteStatesFn = fmi3UpdateDiscreteStates;
            $crate::fmi3_delegate!(fmi3EnterContinuousTimeMode() => enter_continuous_time_mode,
                Fmi3EnterContinuousTimeModeFn);
            $crate::fmi3_delegate!(fmi3CompletedIntegratorStep(
                no_set_fmu_state_prior_to_current_point: Fmi3Boolean,
                enter_event_mode: *mut Fmi3Boolean,
                terminate_simulation: *mut Fmi3Boolean
            ) => completed_integrator_step, Fmi3CompletedIntegratorStepFn);
            $crate::fmi3_delegate!(fmi3SetTime(time: Fmi3Float64) => set_time, Fmi3SetTimeFn);
            $crate::fmi3_delegate!(fmi3SetContinuousStates(
                continuous_states: *const Fmi3Float64, n_continuous_states: size_t
            ) => set_continuous_states, Fmi3SetContinuousStatesFn);
            $crate::fmi3_delegate!(fmi3GetContinuousStateDerivatives(
                derivatives: *mut Fmi3Float64, n_continuous_states: size_t
            ) => get_continuous_state_derivatives, Fmi3GetContinuousStateDerivativesFn);
            $crate::fmi3_delegate!(fmi3GetEventIndicators(
                event_indicators: *mut Fmi3Float64, n_event_indicators: size_t
            ) => get_event_indicators, Fmi3GetEventIndicatorsFn);
            $crate::fmi3_delegate!(fmi3GetContinuousStates(
                continuous_states: *mut Fmi3Float64, n_continuous_states: size_t
            ) => get_continuous_states, Fmi3GetContinuousStatesFn);
            $crate::fmi3_delegate!(fmi3GetNominalsOfContinuousStates(
                nominals: *mut Fmi3Float64, n_continuous_states: size_t
            ) => get_nominals_of_continuous_states, Fmi3GetNominalsOfContinuousStatesFn);
            $crate::fmi3_delegate!(fmi3GetNumberOfEventIndicators(
                n_event_indicators: *mut size_t
            ) => get_number_of_event_indicators, Fmi3GetNumberOfEventIndicatorsFn);
            $crate::fmi3_delegate!(fmi3GetNumberOfContinuousStates(
                n_continuous_states: *mut size_t
            ) => get_number_of_continuous_states, Fmi3GetNumberOfContinuousStatesFn);
            $crate::fmi3_unsupported!(fmi3EnterStepMode()
                => "hasEventMode is false: Step Mode is entered by fmi3ExitInitializationMode",
                Fmi3EnterStepModeFn);
            $crate::fmi3_unsupported!(fmi3GetOutputDerivatives(
                References, size_t, *const Fmi3Int32, *mut Fmi3Float64, size_t
            ) => "maxOutputDerivativeOrder is 0", Fmi3GetOutputDerivativesFn);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3DoStep(
                instance: Fmi3Instance,
                current_communication_point: Fmi3Float64,
                communication_step_size: Fmi3Float64,
                _no_set_fmu_state_prior_to_current_point: Fmi3Boolean,
                event_handling_needed: *mut Fmi3Boolean,
                terminate_simulation: *mut Fmi3Boolean,
                early_return: *mut Fmi3Boolean,
                last_successful_time: *mut Fmi3Float64,
            ) -> Fmi3Status {
                x::do_step::<M>(
                    instance,
                    current_communication_point,
                    communication_step_size,
                    x::StepOutputs {
                        event_handling_needed,
                        terminate_simulation,
                        early_return,
                        last_successful_time,
                    },
                )
            }
            const _: Fmi3DoStepFn = fmi3DoStep;
            $crate::fmi3_unsupported!(fmi3ActivateModelPartition(
                Fmi3ValueReference, Fmi3Float64
            ) => "this FMU does not implement Scheduled Execution",
                Fmi3ActivateModelPartitionFn);
        }
    };
}
