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

            const NO_EVENT_MODE: &str = "hasEventMode is false: this FMU has no Event Mode";
            const NO_DEPENDENCIES: &str =
                "providesPerElementDependencies is false: the dependencies are those of <ModelStructure>";
            const NO_STRUCTURAL_PARAMETERS: &str = "this FMU has no structural parameters";
            const NO_CLOCKS: &str = "this FMU has no clocks";
            const CO_SIMULATION_ONLY: &str =
                "this FMU implements Co-Simulation only: no Model Exchange";

            #[no_mangle]
            pub extern "C" fn fmi3GetVersion() -> *const c_char {
                x::get_version()
            }
            const _: Fmi3GetVersionFn = fmi3GetVersion;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetDebugLogging(
                instance: Fmi3Instance,
                logging_on: Fmi3Boolean,
                n_categories: size_t,
                categories: *const Fmi3String,
            ) -> Fmi3Status {
                x::set_debug_logging::<M>(instance, logging_on, n_categories, categories)
            }
            const _: Fmi3SetDebugLoggingFn = fmi3SetDebugLogging;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateModelExchange(
                instance_name: Fmi3String,
                _instantiation_token: Fmi3String,
                _resource_path: Fmi3String,
                _visible: Fmi3Boolean,
                _logging_on: Fmi3Boolean,
                instance_environment: Fmi3InstanceEnvironment,
                log_message: Option<Fmi3LogMessageCallback>,
            ) -> Fmi3Instance {
                x::instantiate_other(
                    "fmi3InstantiateModelExchange",
                    instance_name,
                    instance_environment,
                    log_message,
                )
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
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
                instance_name: Fmi3String,
                _instantiation_token: Fmi3String,
                _resource_path: Fmi3String,
                _visible: Fmi3Boolean,
                _logging_on: Fmi3Boolean,
                instance_environment: Fmi3InstanceEnvironment,
                log_message: Option<Fmi3LogMessageCallback>,
                _clock_update: Option<Fmi3ClockUpdateCallback>,
                _lock_preemption: Option<Fmi3LockPreemptionCallback>,
                _unlock_preemption: Option<Fmi3UnlockPreemptionCallback>,
            ) -> Fmi3Instance {
                x::instantiate_other(
                    "fmi3InstantiateScheduledExecution",
                    instance_name,
                    instance_environment,
                    log_message,
                )
            }
            const _: Fmi3InstantiateScheduledExecutionFn = fmi3InstantiateScheduledExecution;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeInstance(
                instance: Fmi3Instance,
            ) {
                x::free_instance::<M>(instance)
            }
            const _: Fmi3FreeInstanceFn = fmi3FreeInstance;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterInitializationMode(
                instance: Fmi3Instance,
                tolerance_defined: Fmi3Boolean,
                tolerance: Fmi3Float64,
                start_time: Fmi3Float64,
                stop_time_defined: Fmi3Boolean,
                stop_time: Fmi3Float64,
            ) -> Fmi3Status {
                x::enter_initialization_mode::<M>(
                    instance,
                    tolerance_defined.then_some(tolerance),
                    start_time,
                    stop_time_defined.then_some(stop_time),
                )
            }
            const _: Fmi3EnterInitializationModeFn = fmi3EnterInitializationMode;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3ExitInitializationMode(
                instance: Fmi3Instance,
            ) -> Fmi3Status {
                x::exit_initialization_mode::<M>(instance)
            }
            const _: Fmi3ExitInitializationModeFn = fmi3ExitInitializationMode;
            $crate::fmi3_unsupported!(fmi3EnterEventMode() => NO_EVENT_MODE, Fmi3EnterEventModeFn);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3Terminate(
                instance: Fmi3Instance,
            ) -> Fmi3Status {
                x::terminate::<M>(instance)
            }
            const _: Fmi3TerminateFn = fmi3Terminate;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3Reset(
                instance: Fmi3Instance,
            ) -> Fmi3Status {
                x::reset::<M>(instance)
            }
            const _: Fmi3ResetFn = fmi3Reset;
            $crate::fmi3_absent_type!(get fmi3GetFloat32, Fmi3Float32, "Float32", Fmi3GetFloat32Fn);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFloat64(
                instance: Fmi3Instance,
                value_references: *const Fmi3ValueReference,
                n_value_references: size_t,
                values: *mut Fmi3Float64,
                n_values: size_t,
            ) -> Fmi3Status {
                x::get_float64::<M>(instance, value_references, n_value_references, values, n_values)
            }
            const _: Fmi3GetFloat64Fn = fmi3GetFloat64;
            $crate::fmi3_absent_type!(get fmi3GetInt8, Fmi3Int8, "Int8", Fmi3GetInt8Fn);
            $crate::fmi3_absent_type!(get fmi3GetUInt8, Fmi3UInt8, "UInt8", Fmi3GetUInt8Fn);
            $crate::fmi3_absent_type!(get fmi3GetInt16, Fmi3Int16, "Int16", Fmi3GetInt16Fn);
            $crate::fmi3_absent_type!(get fmi3GetUInt16, Fmi3UInt16, "UInt16", Fmi3GetUInt16Fn);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt32(
                instance: Fmi3Instance,
                value_references: *const Fmi3ValueReference,
                n_value_references: size_t,
                values: *mut Fmi3Int32,
                n_values: size_t,
            ) -> Fmi3Status {
                x::get_int32::<M>(instance, value_references, n_value_references, values, n_values)
            }
            const _: Fmi3GetInt32Fn = fmi3GetInt32;
            $crate::fmi3_absent_type!(get fmi3GetUInt32, Fmi3UInt32, "UInt32", Fmi3GetUInt32Fn);
            $crate::fmi3_absent_type!(get fmi3GetInt64, Fmi3Int64, "Int64", Fmi3GetInt64Fn);
            $crate::fmi3_absent_type!(get fmi3GetUInt64, Fmi3UInt64, "UInt64", Fmi3GetUInt64Fn);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBoolean(
                instance: Fmi3Instance,
                value_references: *const Fmi3ValueReference,
                n_value_references: size_t,
                values: *mut Fmi3Boolean,
                n_values: size_t,
            ) -> Fmi3Status {
                x::get_boolean::<M>(instance, value_references, n_value_references, values, n_values)
            }
            const _: Fmi3GetBooleanFn = fmi3GetBoolean;
            $crate::fmi3_absent_type!(get fmi3GetString, Fmi3String, "String", Fmi3GetStringFn);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBinary(
                instance: Fmi3Instance,
                value_references: *const Fmi3ValueReference,
                n_value_references: size_t,
                value_sizes: *mut size_t,
                values: *mut Fmi3Binary,
                n_values: size_t,
            ) -> Fmi3Status {
                x::no_variables_of_type::<M>(
                    instance,
                    "fmi3GetBinary",
                    "Binary",
                    false,
                    value_references,
                    n_value_references,
                    !values.is_null() && !value_sizes.is_null(),
                    Some(n_values),
                )
            }
            const _: Fmi3GetBinaryFn = fmi3GetBinary;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetClock(
                instance: Fmi3Instance,
                value_references: *const Fmi3ValueReference,
                n_value_references: size_t,
                values: *mut Fmi3Clock,
            ) -> Fmi3Status {
                x::no_variables_of_type::<M>(
                    instance,
                    "fmi3GetClock",
                    "Clock",
                    false,
                    value_references,
                    n_value_references,
                    !values.is_null(),
                    None,
                )
            }
            const _: Fmi3GetClockFn = fmi3GetClock;
            $crate::fmi3_absent_type!(set fmi3SetFloat32, Fmi3Float32, "Float32", Fmi3SetFloat32Fn);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFloat64(
                instance: Fmi3Instance,
                value_references: *const Fmi3ValueReference,
                n_value_references: size_t,
                values: *const Fmi3Float64,
                n_values: size_t,
            ) -> Fmi3Status {
                x::set_float64::<M>(instance, value_references, n_value_references, values, n_values)
            }
            const _: Fmi3SetFloat64Fn = fmi3SetFloat64;
            $crate::fmi3_absent_type!(set fmi3SetInt8, Fmi3Int8, "Int8", Fmi3SetInt8Fn);
            $crate::fmi3_absent_type!(set fmi3SetUInt8, Fmi3UInt8, "UInt8", Fmi3SetUInt8Fn);
            $crate::fmi3_absent_type!(set fmi3SetInt16, Fmi3Int16, "Int16", Fmi3SetInt16Fn);
            $crate::fmi3_absent_type!(set fmi3SetUInt16, Fmi3UInt16, "UInt16", Fmi3SetUInt16Fn);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt32(
                instance: Fmi3Instance,
                value_references: *const Fmi3ValueReference,
                n_value_references: size_t,
                values: *const Fmi3Int32,
                n_values: size_t,
            ) -> Fmi3Status {
                x::set_int32::<M>(instance, value_references, n_value_references, values, n_values)
            }
            const _: Fmi3SetInt32Fn = fmi3SetInt32;
            $crate::fmi3_absent_type!(set fmi3SetUInt32, Fmi3UInt32, "UInt32", Fmi3SetUInt32Fn);
            $crate::fmi3_absent_type!(set fmi3SetInt64, Fmi3Int64, "Int64", Fmi3SetInt64Fn);
            $crate::fmi3_absent_type!(set fmi3SetUInt64, Fmi3UInt64, "UInt64", Fmi3SetUInt64Fn);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBoolean(
                instance: Fmi3Instance,
                value_references: *const Fmi3ValueReference,
                n_value_references: size_t,
                values: *const Fmi3Boolean,
                n_values: size_t,
            ) -> Fmi3Status {
                x::set_boolean::<M>(instance, value_references, n_value_references, values, n_values)
            }
            const _: Fmi3SetBooleanFn = fmi3SetBoolean;
            $crate::fmi3_absent_type!(set fmi3SetString, Fmi3String, "String", Fmi3SetStringFn);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBinary(
                instance: Fmi3Instance,
                value_references: *const Fmi3ValueReference,
                n_value_references: size_t,
                value_sizes: *const size_t,
                values: *const Fmi3Binary,
                n_values: size_t,
            ) -> Fmi3Status {
                x::no_variables_of_type::<M>(
                    instance,
                    "fmi3SetBinary",
                    "Binary",
                    true,
                    value_references,
                    n_value_references,
                    !values.is_null() && !value_sizes.is_null(),
                    Some(n_values),
                )
            }
            const _: Fmi3SetBinaryFn = fmi3SetBinary;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetClock(
                instance: Fmi3Instance,
                value_references: *const Fmi3ValueReference,
                n_value_references: size_t,
                values: *const Fmi3Clock,
            ) -> Fmi3Status {
                x::no_variables_of_type::<M>(
                    instance,
                    "fmi3SetClock",
                    "Clock",
                    true,
                    value_references,
                    n_value_references,
                    !values.is_null(),
                    None,
                )
            }
            const _: Fmi3SetClockFn = fmi3SetClock;
            $crate::fmi3_unsupported!(
                fmi3GetNumberOfVariableDependencies(
                    _value_reference: Fmi3ValueReference,
                    _n_dependencies: *mut size_t
                ) => NO_DEPENDENCIES,
                Fmi3GetNumberOfVariableDependenciesFn
            );
            $crate::fmi3_unsupported!(
                fmi3GetVariableDependencies(
                    _dependent: Fmi3ValueReference,
                    _element_indices_of_dependent: *mut size_t,
                    _independents: *mut Fmi3ValueReference,
                    _element_indices_of_independents: *mut size_t,
                    _dependency_kinds: *mut Fmi3DependencyKind,
                    _n_dependencies: size_t
                ) => NO_DEPENDENCIES,
                Fmi3GetVariableDependenciesFn
            );
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFMUState(
                instance: Fmi3Instance,
                fmu_state: *mut Fmi3FmuState,
            ) -> Fmi3Status {
                x::get_fmu_state::<M>(instance, fmu_state)
            }
            const _: Fmi3GetFmuStateFn = fmi3GetFMUState;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFMUState(
                instance: Fmi3Instance,
                fmu_state: Fmi3FmuState,
            ) -> Fmi3Status {
                x::set_fmu_state::<M>(instance, fmu_state)
            }
            const _: Fmi3SetFmuStateFn = fmi3SetFMUState;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeFMUState(
                instance: Fmi3Instance,
                fmu_state: *mut Fmi3FmuState,
            ) -> Fmi3Status {
                x::free_fmu_state::<M>(instance, fmu_state)
            }
            const _: Fmi3FreeFmuStateFn = fmi3FreeFMUState;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
                instance: Fmi3Instance,
                fmu_state: Fmi3FmuState,
                size: *mut size_t,
            ) -> Fmi3Status {
                x::serialized_fmu_state_size::<M>(instance, fmu_state, size)
            }
            const _: Fmi3SerializedFmuStateSizeFn = fmi3SerializedFMUStateSize;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializeFMUState(
                instance: Fmi3Instance,
                fmu_state: Fmi3FmuState,
                serialized_state: *mut Fmi3Byte,
                size: size_t,
            ) -> Fmi3Status {
                x::serialize_fmu_state::<M>(instance, fmu_state, serialized_state, size)
            }
            const _: Fmi3SerializeFmuStateFn = fmi3SerializeFMUState;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3DeserializeFMUState(
                instance: Fmi3Instance,
                serialized_state: *const Fmi3Byte,
                size: size_t,
                fmu_state: *mut Fmi3FmuState,
            ) -> Fmi3Status {
                x::deserialize_fmu_state::<M>(instance, serialized_state, size, fmu_state)
            }
            const _: Fmi3DeserializeFmuStateFn = fmi3DeserializeFMUState;
            $crate::fmi3_unsupported!(
                fmi3GetDirectionalDerivative(
                    _unknowns: *const Fmi3ValueReference,
                    _n_unknowns: size_t,
                    _knowns: *const Fmi3ValueReference,
                    _n_knowns: size_t,
                    _seed: *const Fmi3Float64,
                    _n_seed: size_t,
                    _sensitivity: *mut Fmi3Float64,
                    _n_sensitivity: size_t
                ) => "providesDirectionalDerivatives is false",
                Fmi3GetDirectionalDerivativeFn
            );
            $crate::fmi3_unsupported!(
                fmi3GetAdjointDerivative(
                    _unknowns: *const Fmi3ValueReference,
                    _n_unknowns: size_t,
                    _knowns: *const Fmi3ValueReference,
                    _n_knowns: size_t,
                    _seed: *const Fmi3Float64,
                    _n_seed: size_t,
                    _sensitivity: *mut Fmi3Float64,
                    _n_sensitivity: size_t
                ) => "providesAdjointDerivatives is false",
                Fmi3GetAdjointDerivativeFn
            );
            $crate::fmi3_unsupported!(
                fmi3EnterConfigurationMode(

                ) => NO_STRUCTURAL_PARAMETERS,
                Fmi3EnterConfigurationModeFn
            );
            $crate::fmi3_unsupported!(
                fmi3ExitConfigurationMode(

                ) => NO_STRUCTURAL_PARAMETERS,
                Fmi3ExitConfigurationModeFn
            );
            $crate::fmi3_unsupported!(
                fmi3GetIntervalDecimal(
                    _value_references: *const Fmi3ValueReference,
                    _n_value_references: size_t,
                    _intervals: *mut Fmi3Float64,
                    _qualifiers: *mut Fmi3IntervalQualifier
                ) => NO_CLOCKS,
                Fmi3GetIntervalDecimalFn
            );
            $crate::fmi3_unsupported!(
                fmi3GetIntervalFraction(
                    _value_references: *const Fmi3ValueReference,
                    _n_value_references: size_t,
                    _counters: *mut Fmi3UInt64,
                    _resolutions: *mut Fmi3UInt64,
                    _qualifiers: *mut Fmi3IntervalQualifier
                ) => NO_CLOCKS,
                Fmi3GetIntervalFractionFn
            );
            $crate::fmi3_unsupported!(
                fmi3GetShiftDecimal(
                    _value_references: *const Fmi3ValueReference,
                    _n_value_references: size_t,
                    _shifts: *mut Fmi3Float64
                ) => NO_CLOCKS,
                Fmi3GetShiftDecimalFn
            );
            $crate::fmi3_unsupported!(
                fmi3GetShiftFraction(
                    _value_references: *const Fmi3ValueReference,
                    _n_value_references: size_t,
                    _counters: *mut Fmi3UInt64,
                    _resolutions: *mut Fmi3UInt64
                ) => NO_CLOCKS,
                Fmi3GetShiftFractionFn
            );
            $crate::fmi3_unsupported!(
                fmi3SetIntervalDecimal(
                    _value_references: *const Fmi3ValueReference,
                    _n_value_references: size_t,
                    _intervals: *const Fmi3Float64
                ) => NO_CLOCKS,
                Fmi3SetIntervalDecimalFn
            );
            $crate::fmi3_unsupported!(
                fmi3SetIntervalFraction(
                    _value_references: *const Fmi3ValueReference,
                    _n_value_references: size_t,
                    _counters: *const Fmi3UInt64,
                    _resolutions: *const Fmi3UInt64
                ) => NO_CLOCKS,
                Fmi3SetIntervalFractionFn
            );
            $crate::fmi3_unsupported!(
                fmi3SetShiftDecimal(
                    _value_references: *const Fmi3ValueReference,
                    _n_value_references: size_t,
                    _shifts: *const Fmi3Float64
                ) => NO_CLOCKS,
                Fmi3SetShiftDecimalFn
            );
            $crate::fmi3_unsupported!(
                fmi3SetShiftFraction(
                    _value_references: *const Fmi3ValueReference,
                    _n_value_references: size_t,
                    _counters: *const Fmi3UInt64,
                    _resolutions: *const Fmi3UInt64
                ) => NO_CLOCKS,
                Fmi3SetShiftFractionFn
            );
            $crate::fmi3_unsupported!(
                fmi3EvaluateDiscreteStates(

                ) => "providesEvaluateDiscreteStates is false",
                Fmi3EvaluateDiscreteStatesFn
            );
            $crate::fmi3_unsupported!(
                fmi3UpdateDiscreteStates(
                    _discrete_states_need_update: *mut Fmi3Boolean,
                    _terminate_simulation: *mut Fmi3Boolean,
                    _nominals_of_continuous_states_changed: *mut Fmi3Boolean,
                    _values_of_continuous_states_changed: *mut Fmi3Boolean,
                    _next_event_time_defined: *mut Fmi3Boolean,
                    _next_event_time: *mut Fmi3Float64
                ) => NO_EVENT_MODE,
                Fmi3UpdateDiscreteStatesFn
            );
            $crate::fmi3_unsupported!(
                fmi3EnterContinuousTimeMode(

                ) => CO_SIMULATION_ONLY,
                Fmi3EnterContinuousTimeModeFn
            );
            $crate::fmi3_unsupported!(
                fmi3CompletedIntegratorStep(
                    _no_set_fmu_state_prior_to_current_point: Fmi3Boolean,
                    _enter_event_mode: *mut Fmi3Boolean,
                    _terminate_simulation: *mut Fmi3Boolean
                ) => CO_SIMULATION_ONLY,
                Fmi3CompletedIntegratorStepFn
            );
            $crate::fmi3_unsupported!(
                fmi3SetTime(
                    _time: Fmi3Float64
                ) => CO_SIMULATION_ONLY,
                Fmi3SetTimeFn
            );
            $crate::fmi3_unsupported!(
                fmi3SetContinuousStates(
                    _continuous_states: *const Fmi3Float64,
                    _n_continuous_states: size_t
                ) => CO_SIMULATION_ONLY,
                Fmi3SetContinuousStatesFn
            );
            $crate::fmi3_unsupported!(
                fmi3GetContinuousStateDerivatives(
                    _derivatives: *mut Fmi3Float64,
                    _n_continuous_states: size_t
                ) => CO_SIMULATION_ONLY,
                Fmi3GetContinuousStateDerivativesFn
            );
            $crate::fmi3_unsupported!(
                fmi3GetEventIndicators(
                    _event_indicators: *mut Fmi3Float64,
                    _n_event_indicators: size_t
                ) => CO_SIMULATION_ONLY,
                Fmi3GetEventIndicatorsFn
            );
            $crate::fmi3_unsupported!(
                fmi3GetContinuousStates(
                    _continuous_states: *mut Fmi3Float64,
                    _n_continuous_states: size_t
                ) => CO_SIMULATION_ONLY,
                Fmi3GetContinuousStatesFn
            );
            $crate::fmi3_unsupported!(
                fmi3GetNominalsOfContinuousStates(
                    _nominals: *mut Fmi3Float64,
                    _n_continuous_states: size_t
                ) => CO_SIMULATION_ONLY,
                Fmi3GetNominalsOfContinuousStatesFn
            );
            $crate::fmi3_unsupported!(
                fmi3GetNumberOfEventIndicators(
                    _n_event_indicators: *mut size_t
                ) => CO_SIMULATION_ONLY,
                Fmi3GetNumberOfEventIndicatorsFn
            );
            $crate::fmi3_unsupported!(
                fmi3GetNumberOfContinuousStates(
                    _n_continuous_states: *mut size_t
                ) => CO_SIMULATION_ONLY,
                Fmi3GetNumberOfContinuousStatesFn
            );
            $crate::fmi3_unsupported!(
                fmi3EnterStepMode(

                ) => "hasEventMode is false: Step Mode is entered by fmi3ExitInitializationMode",
                Fmi3EnterStepModeFn
            );
            $crate::fmi3_unsupported!(
                fmi3GetOutputDerivatives(
                    _value_references: *const Fmi3ValueReference,
                    _n_value_references: size_t,
                    _orders: *const Fmi3Int32,
                    _values: *mut Fmi3Float64,
                    _n_values: size_t
                ) => "maxOutputDerivativeOrder is 0",
                Fmi3GetOutputDerivativesFn
            );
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
            $crate::fmi3_unsupported!(
                fmi3ActivateModelPartition(
                    _clock_reference: Fmi3ValueReference,
                    _activation_time: Fmi3Float64
                ) => "this FMU implements Co-Simulation only: no Scheduled Execution",
                Fmi3ActivateModelPartitionFn
            );
        }
    };
}
