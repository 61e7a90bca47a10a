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
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterEventMode(
                instance: Fmi3Instance,
            ) -> Fmi3Status {
                x::unsupported::<M>(instance, "fmi3EnterEventMode", NO_EVENT_MODE)
            }
            const _: Fmi3EnterEventModeFn = fmi3EnterEventMode;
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
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFloat32(
                instance: Fmi3Instance,
                value_references: *const Fmi3ValueReference,
                n_value_references: size_t,
                values: *mut Fmi3Float32,
                n_values: size_t,
            ) -> Fmi3Status {
                x::no_variables_of_type::<M>(
                    instance,
                    "fmi3GetFloat32",
                    "Float32",
                    false,
                    value_references,
                    n_value_references,
                    !values.is_null(),
                    Some(n_values),
                )
            }
            const _: Fmi3GetFloat32Fn = fmi3GetFloat32;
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
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt8(
                instance: Fmi3Instance,
                value_references: *const Fmi3ValueReference,
                n_value_references: size_t,
                values: *mut Fmi3Int8,
                n_values: size_t,
            ) -> Fmi3Status {
                x::no_variables_of_type::<M>(
                    instance,
                    "fmi3GetInt8",
                    "Int8",
                    false,
                    value_references,
                    n_value_references,
                    !values.is_null(),
                    Some(n_values),
                )
            }
            const _: Fmi3GetInt8Fn = fmi3GetInt8;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetUInt8(
                instance: Fmi3Instance,
                value_references: *const Fmi3ValueReference,
                n_value_references: size_t,
                values: *mut Fmi3UInt8,
                n_values: size_t,
            ) -> Fmi3Status {
                x::no_variables_of_type::<M>(
                    instance,
                    "fmi3GetUInt8",
                    "UInt8",
                    false,
                    value_references,
                    n_value_references,
                    !values.is_null(),
                    Some(n_values),
                )
            }
            const _: Fmi3GetUInt8Fn = fmi3GetUInt8;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt16(
                instance: Fmi3Instance,
                value_references: *const Fmi3ValueReference,
                n_value_references: size_t,
                values: *mut Fmi3Int16,
                n_values: size_t,
            ) -> Fmi3Status {
                x::no_variables_of_type::<M>(
                    instance,
                    "fmi3GetInt16",
                    "Int16",
                    false,
                    value_references,
                    n_value_references,
                    !values.is_null(),
                    Some(n_values),
                )
            }
            const _: Fmi3GetInt16Fn = fmi3GetInt16;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetUInt16(
                instance: Fmi3Instance,
                value_references: *const Fmi3ValueReference,
                n_value_references: size_t,
                values: *mut Fmi3UInt16,
                n_values: size_t,
            ) -> Fmi3Status {
                x::no_variables_of_type::<M>(
                    instance,
                    "fmi3GetUInt16",
                    "UInt16",
                    false,
                    value_references,
                    n_value_references,
                    !values.is_null(),
                    Some(n_values),
                )
            }
            const _: Fmi3GetUInt16Fn = fmi3GetUInt16;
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
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetUInt32(
                instance: Fmi3Instance,
                value_references: *const Fmi3ValueReference,
                n_value_references: size_t,
                values: *mut Fmi3UInt32,
                n_values: size_t,
            ) -> Fmi3Status {
                x::no_variables_of_type::<M>(
                    instance,
                    "fmi3GetUInt32",
                    "UInt32",
                    false,
                    value_references,
                    n_value_references,
                    !values.is_null(),
                    Some(n_values),
                )
            }
            const _: Fmi3GetUInt32Fn = fmi3GetUInt32;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt64(
                instance: Fmi3Instance,
                value_references: *const Fmi3ValueReference,
                n_value_references: size_t,
                values: *mut Fmi3Int64,
                n_values: size_t,
            ) -> Fmi3Status {
                x::no_variables_of_type::<M>(
                    instance,
                    "fmi3GetInt64",
                    "Int64",
                    false,
                    value_references,
                    n_value_references,
                    !values.is_null(),
                    Some(n_values),
                )
            }
            const _: Fmi3GetInt64Fn = fmi3GetInt64;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetUInt64(
                instance: Fmi3Instance,
                value_references: *const Fmi3ValueReference,
                n_value_references: size_t,
                values: *mut Fmi3UInt64,
                n_values: size_t,
            ) -> Fmi3Status {
                x::no_variables_of_type::<M>(
                    instance,
                    "fmi3GetUInt64",
                    "UInt64",
                    false,
                    value_references,
                    n_value_references,
                    !values.is_null(),
                    Some(n_values),
                )
            }
            const _: Fmi3GetUInt64Fn = fmi3GetUInt64;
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
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetString(
                instance: Fmi3Instance,
                value_references: *const Fmi3ValueReference,
                n_value_references: size_t,
                values: *mut Fmi3String,
                n_values: size_t,
            ) -> Fmi3Status {
                x::no_variables_of_type::<M>(
                    instance,
                    "fmi3GetString",
                    "String",
                    false,
                    value_references,
                    n_value_references,
                    !values.is_null(),
                    Some(n_values),
                )
            }
            const _: Fmi3GetStringFn = fmi3GetString;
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
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFloat32(
                instance: Fmi3Instance,
                value_references: *const Fmi3ValueReference,
                n_value_references: size_t,
                values: *const Fmi3Float32,
                n_values: size_t,
            ) -> Fmi3Status {
                x::no_variables_of_type::<M>(
                    instance,
                    "fmi3SetFloat32",
                    "Float32",
                    true,
                    value_references,
                    n_value_references,
                    !values.is_null(),
                    Some(n_values),
                )
            }
            const _: Fmi3SetFloat32Fn = fmi3SetFloat32;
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
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt8(
                instance: Fmi3Instance,
                value_references: *const Fmi3ValueReference,
                n_value_references: size_t,
                values: *const Fmi3Int8,
                n_values: size_t,
            ) -> Fmi3Status {
                x::no_variables_of_type::<M>(
                    instance,
                    "fmi3SetInt8",
                    "Int8",
                    true,
                    value_references,
                    n_value_references,
                    !values.is_null(),
                    Some(n_values),
                )
            }
            const _: Fmi3SetInt8Fn = fmi3SetInt8;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetUInt8(
                instance: Fmi3Instance,
                value_references: *const Fmi3ValueReference,
                n_value_references: size_t,
                values: *const Fmi3UInt8,
                n_values: size_t,
            ) -> Fmi3Status {
                x::no_variables_of_type::<M>(
                    instance,
                    "fmi3SetUInt8",
                    "UInt8",
                    true,
                    value_references,
                    n_value_references,
                    !values.is_null(),
                    Some(n_values),
                )
            }
            const _: Fmi3SetUInt8Fn = fmi3SetUInt8;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt16(
                instance: Fmi3Instance,
                value_references: *const Fmi3ValueReference,
                n_value_references: size_t,
                values: *const Fmi3Int16,
                n_values: size_t,
            ) -> Fmi3Status {
                x::no_variables_of_type::<M>(
                    instance,
                    "fmi3SetInt16",
                    "Int16",
                    true,
                    value_references,
                    n_value_references,
                    !values.is_null(),
                    Some(n_values),
                )
            }
            const _: Fmi3SetInt16Fn = fmi3SetInt16;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetUInt16(
                instance: Fmi3Instance,
                value_references: *const Fmi3ValueReference,
                n_value_references: size_t,
                values: *const Fmi3UInt16,
                n_values: size_t,
            ) -> Fmi3Status {
                x::no_variables_of_type::<M>(
                    instance,
                    "fmi3SetUInt16",
                    "UInt16",
                    true,
                    value_references,
                    n_value_references,
                    !values.is_null(),
                    Some(n_values),
                )
            }
            const _: Fmi3SetUInt16Fn = fmi3SetUInt16;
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
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetUInt32(
                instance: Fmi3Instance,
                value_references: *const Fmi3ValueReference,
                n_value_references: size_t,
                values: *const Fmi3UInt32,
                n_values: size_t,
            ) -> Fmi3Status {
                x::no_variables_of_type::<M>(
                    instance,
                    "fmi3SetUInt32",
                    "UInt32",
                    true,
                    value_references,
                    n_value_references,
                    !values.is_null(),
                    Some(n_values),
                )
            }
            const _: Fmi3SetUInt32Fn = fmi3SetUInt32;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt64(
                instance: Fmi3Instance,
                value_references: *const Fmi3ValueReference,
                n_value_references: size_t,
                values: *const Fmi3Int64,
                n_values: size_t,
            ) -> Fmi3Status {
                x::no_variables_of_type::<M>(
                    instance,
                    "fmi3SetInt64",
                    "Int64",
                    true,
                    value_references,
                    n_value_references,
                    !values.is_null(),
                    Some(n_values),
                )
            }
            const _: Fmi3SetInt64Fn = fmi3SetInt64;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetUInt64(
                instance: Fmi3Instance,
                value_references: *const Fmi3ValueReference,
                n_value_references: size_t,
                values: *const Fmi3UInt64,
                n_values: size_t,
            ) -> Fmi3Status {
                x::no_variables_of_type::<M>(
                    instance,
                    "fmi3SetUInt64",
                    "UInt64",
                    true,
                    value_references,
                    n_value_references,
                    !values.is_null(),
                    Some(n_values),
                )
            }
            const _: Fmi3SetUInt64Fn = fmi3SetUInt64;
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
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetString(
                instance: Fmi3Instance,
                value_references: *const Fmi3ValueReference,
                n_value_references: size_t,
                values: *const Fmi3String,
                n_values: size_t,
            ) -> Fmi3Status {
                x::no_variables_of_type::<M>(
                    instance,
                    "fmi3SetString",
                    "String",
                    true,
                    value_references,
                    n_value_references,
                    !values.is_null(),
                    Some(n_values),
                )
            }
            const _: Fmi3SetStringFn = fmi3SetString;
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
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
                instance: Fmi3Instance,
                _value_reference: Fmi3ValueReference,
                _n_dependencies: *mut size_t,
            ) -> Fmi3Status {
                x::unsupported::<M>(instance, "fmi3GetNumberOfVariableDependencies", NO_DEPENDENCIES)
            }
            const _: Fmi3GetNumberOfVariableDependenciesFn = fmi3GetNumberOfVariableDependencies;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetVariableDependencies(
                instance: Fmi3Instance,
                _dependent: Fmi3ValueReference,
                _element_indices_of_dependent: *mut size_t,
                _independents: *mut Fmi3ValueReference,
                _element_indices_of_independents: *mut size_t,
                _dependency_kinds: *mut Fmi3DependencyKind,
                _n_dependencies: size_t,
            ) -> Fmi3Status {
                x::unsupported::<M>(instance, "fmi3GetVariableDependencies", NO_DEPENDENCIES)
            }
            const _: Fmi3GetVariableDependenciesFn = fmi3GetVariableDependencies;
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
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
                instance: Fmi3Instance,
                _unknowns: *const Fmi3ValueReference,
                _n_unknowns: size_t,
                _knowns: *const Fmi3ValueReference,
                _n_knowns: size_t,
                _seed: *const Fmi3Float64,
                _n_seed: size_t,
                _sensitivity: *mut Fmi3Float64,
                _n_sensitivity: size_t,
            ) -> Fmi3Status {
                x::unsupported::<M>(instance, "fmi3GetDirectionalDerivative", "providesDirectionalDerivatives is false")
            }
            const _: Fmi3GetDirectionalDerivativeFn = fmi3GetDirectionalDerivative;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetAdjointDerivative(
                instance: Fmi3Instance,
                _unknowns: *const Fmi3ValueReference,
                _n_unknowns: size_t,
                _knowns: *const Fmi3ValueReference,
                _n_knowns: size_t,
                _seed: *const Fmi3Float64,
                _n_seed: size_t,
                _sensitivity: *mut Fmi3Float64,
                _n_sensitivity: size_t,
            ) -> Fmi3Status {
                x::unsupported::<M>(instance, "fmi3GetAdjointDerivative", "providesAdjointDerivatives is false")
            }
            const _: Fmi3GetAdjointDerivativeFn = fmi3GetAdjointDerivative;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterConfigurationMode(
                instance: Fmi3Instance,
            ) -> Fmi3Status {
                x::unsupported::<M>(instance, "fmi3EnterConfigurationMode", NO_STRUCTURAL_PARAMETERS)
            }
            const _: Fmi3EnterConfigurationModeFn = fmi3EnterConfigurationMode;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3ExitConfigurationMode(
                instance: Fmi3Instance,
            ) -> Fmi3Status {
                x::unsupported::<M>(instance, "fmi3ExitConfigurationMode", NO_STRUCTURAL_PARAMETERS)
            }
            const _: Fmi3ExitConfigurationModeFn = fmi3ExitConfigurationMode;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetIntervalDecimal(
                instance: Fmi3Instance,
                _value_references: *const Fmi3ValueReference,
                _n_value_references: size_t,
                _intervals: *mut Fmi3Float64,
                _qualifiers: *mut Fmi3IntervalQualifier,
            ) -> Fmi3Status {
                x::unsupported::<M>(instance, "fmi3GetIntervalDecimal", NO_CLOCKS)
            }
            const _: Fmi3GetIntervalDecimalFn = fmi3GetIntervalDecimal;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetIntervalFraction(
                instance: Fmi3Instance,
                _value_references: *const Fmi3ValueReference,
                _n_value_references: size_t,
                _counters: *mut Fmi3UInt64,
                _resolutions: *mut Fmi3UInt64,
                _qualifiers: *mut Fmi3IntervalQualifier,
            ) -> Fmi3Status {
                x::unsupported::<M>(instance, "fmi3GetIntervalFraction", NO_CLOCKS)
            }
            const _: Fmi3GetIntervalFractionFn = fmi3GetIntervalFraction;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetShiftDecimal(
                instance: Fmi3Instance,
                _value_references: *const Fmi3ValueReference,
                _n_value_references: size_t,
                _shifts: *mut Fmi3Float64,
            ) -> Fmi3Status {
                x::unsupported::<M>(instance, "fmi3GetShiftDecimal", NO_CLOCKS)
            }
            const _: Fmi3GetShiftDecimalFn = fmi3GetShiftDecimal;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetShiftFraction(
                instance: Fmi3Instance,
                _value_references: *const Fmi3ValueReference,
                _n_value_references: size_t,
                _counters: *mut Fmi3UInt64,
                _resolutions: *mut Fmi3UInt64,
            ) -> Fmi3Status {
                x::unsupported::<M>(instance, "fmi3GetShiftFraction", NO_CLOCKS)
            }
            const _: Fmi3GetShiftFractionFn = fmi3GetShiftFraction;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetIntervalDecimal(
                instance: Fmi3Instance,
                _value_references: *const Fmi3ValueReference,
                _n_value_references: size_t,
                _intervals: *const Fmi3Float64,
            ) -> Fmi3Status {
                x::unsupported::<M>(instance, "fmi3SetIntervalDecimal", NO_CLOCKS)
            }
            const _: Fmi3SetIntervalDecimalFn = fmi3SetIntervalDecimal;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetIntervalFraction(
                instance: Fmi3Instance,
                _value_references: *const Fmi3ValueReference,
                _n_value_references: size_t,
                _counters: *const Fmi3UInt64,
                _resolutions: *const Fmi3UInt64,
            ) -> Fmi3Status {
                x::unsupported::<M>(instance, "fmi3SetIntervalFraction", NO_CLOCKS)
            }
            const _: Fmi3SetIntervalFractionFn = fmi3SetIntervalFraction;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetShiftDecimal(
                instance: Fmi3Instance,
                _value_references: *const Fmi3ValueReference,
                _n_value_references: size_t,
                _shifts: *const Fmi3Float64,
            ) -> Fmi3Status {
                x::unsupported::<M>(instance, "fmi3SetShiftDecimal", NO_CLOCKS)
            }
            const _: Fmi3SetShiftDecimalFn = fmi3SetShiftDecimal;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetShiftFraction(
                instance: Fmi3Instance,
                _value_references: *const Fmi3ValueReference,
                _n_value_references: size_t,
                _counters: *const Fmi3UInt64,
                _resolutions: *const Fmi3UInt64,
            ) -> Fmi3Status {
                x::unsupported::<M>(instance, "fmi3SetShiftFraction", NO_CLOCKS)
            }
            const _: Fmi3SetShiftFractionFn = fmi3SetShiftFraction;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(
                instance: Fmi3Instance,
            ) -> Fmi3Status {
                x::unsupported::<M>(instance, "fmi3EvaluateDiscreteStates", "providesEvaluateDiscreteStates is false")
            }
            const _: Fmi3EvaluateDiscreteStatesFn = fmi3EvaluateDiscreteStates;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
                instance: Fmi3Instance,
                _discrete_states_need_update: *mut Fmi3Boolean,
                _terminate_simulation: *mut Fmi3Boolean,
                _nominals_of_continuous_states_changed: *mut Fmi3Boolean,
                _values_of_continuous_states_changed: *mut Fmi3Boolean,
                _next_event_time_defined: *mut Fmi3Boolean,
                _next_event_time: *mut Fmi3Float64,
            ) -> Fmi3Status {
                x::unsupported::<M>(instance, "fmi3UpdateDiscreteStates", NO_EVENT_MODE)
            }
            const _: Fmi3UpdateDiscreteStatesFn = fmi3UpdateDiscreteStates;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(
                instance: Fmi3Instance,
            ) -> Fmi3Status {
                x::unsupported::<M>(instance, "fmi3EnterContinuousTimeMode", CO_SIMULATION_ONLY)
            }
            const _: Fmi3EnterContinuousTimeModeFn = fmi3EnterContinuousTimeMode;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
                instance: Fmi3Instance,
                _no_set_fmu_state_prior_to_current_point: Fmi3Boolean,
                _enter_event_mode: *mut Fmi3Boolean,
                _terminate_simulation: *mut Fmi3Boolean,
            ) -> Fmi3Status {
                x::unsupported::<M>(instance, "fmi3CompletedIntegratorStep", CO_SIMULATION_ONLY)
            }
            const _: Fmi3CompletedIntegratorStepFn = fmi3CompletedIntegratorStep;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetTime(
                instance: Fmi3Instance,
                _time: Fmi3Float64,
            ) -> Fmi3Status {
                x::unsupported::<M>(instance, "fmi3SetTime", CO_SIMULATION_ONLY)
            }
            const _: Fmi3SetTimeFn = fmi3SetTime;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetContinuousStates(
                instance: Fmi3Instance,
                _continuous_states: *const Fmi3Float64,
                _n_continuous_states: size_t,
            ) -> Fmi3Status {
                x::unsupported::<M>(instance, "fmi3SetContinuousStates", CO_SIMULATION_ONLY)
            }
            const _: Fmi3SetContinuousStatesFn = fmi3SetContinuousStates;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
                instance: Fmi3Instance,
                _derivatives: *mut Fmi3Float64,
                _n_continuous_states: size_t,
            ) -> Fmi3Status {
                x::unsupported::<M>(instance, "fmi3GetContinuousStateDerivatives", CO_SIMULATION_ONLY)
            }
            const _: Fmi3GetContinuousStateDerivativesFn = fmi3GetContinuousStateDerivatives;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetEventIndicators(
                instance: Fmi3Instance,
                _event_indicators: *mut Fmi3Float64,
                _n_event_indicators: size_t,
            ) -> Fmi3Status {
                x::unsupported::<M>(instance, "fmi3GetEventIndicators", CO_SIMULATION_ONLY)
            }
            const _: Fmi3GetEventIndicatorsFn = fmi3GetEventIndicators;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetContinuousStates(
                instance: Fmi3Instance,
                _continuous_states: *mut Fmi3Float64,
                _n_continuous_states: size_t,
            ) -> Fmi3Status {
                x::unsupported::<M>(instance, "fmi3GetContinuousStates", CO_SIMULATION_ONLY)
            }
            const _: Fmi3GetContinuousStatesFn = fmi3GetContinuousStates;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
                instance: Fmi3Instance,
                _nominals: *mut Fmi3Float64,
                _n_continuous_states: size_t,
            ) -> Fmi3Status {
                x::unsupported::<M>(instance, "fmi3GetNominalsOfContinuousStates", CO_SIMULATION_ONLY)
            }
            const _: Fmi3GetNominalsOfContinuousStatesFn = fmi3GetNominalsOfContinuousStates;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
                instance: Fmi3Instance,
                _n_event_indicators: *mut size_t,
            ) -> Fmi3Status {
                x::unsupported::<M>(instance, "fmi3GetNumberOfEventIndicators", CO_SIMULATION_ONLY)
            }
            const _: Fmi3GetNumberOfEventIndicatorsFn = fmi3GetNumberOfEventIndicators;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
                instance: Fmi3Instance,
                _n_continuous_states: *mut size_t,
            ) -> Fmi3Status {
                x::unsupported::<M>(instance, "fmi3GetNumberOfContinuousStates", CO_SIMULATION_ONLY)
            }
            const _: Fmi3GetNumberOfContinuousStatesFn = fmi3GetNumberOfContinuousStates;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterStepMode(
                instance: Fmi3Instance,
            ) -> Fmi3Status {
                x::unsupported::<M>(instance, "fmi3EnterStepMode", "hasEventMode is false: Step Mode is entered by fmi3ExitInitializationMode")
            }
            const _: Fmi3EnterStepModeFn = fmi3EnterStepMode;
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetOutputDerivatives(
                instance: Fmi3Instance,
                _value_references: *const Fmi3ValueReference,
                _n_value_references: size_t,
                _orders: *const Fmi3Int32,
                _values: *mut Fmi3Float64,
                _n_values: size_t,
            ) -> Fmi3Status {
                x::unsupported::<M>(instance, "fmi3GetOutputDerivatives", "maxOutputDerivativeOrder is 0")
            }
            const _: Fmi3GetOutputDerivativesFn = fmi3GetOutputDerivatives;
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
            #[no_mangle]
            pub unsafe extern "C" fn fmi3ActivateModelPartition(
                instance: Fmi3Instance,
                _clock_reference: Fmi3ValueReference,
                _activation_time: Fmi3Float64,
            ) -> Fmi3Status {
                x::unsupported::<M>(instance, "fmi3ActivateModelPartition", "this FMU implements Co-Simulation only: no Scheduled Execution")
            }
            const _: Fmi3ActivateModelPartitionFn = fmi3ActivateModelPartition;
        }
    };
}
