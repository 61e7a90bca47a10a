//! The C signature of every function of the FMI 3.0 API (fmi3FunctionTypes.h of FMI 3.0.2;
//! all 75 must be exported, 2.5: "The FMU must implement all API functions declared in
//! fmi3Functions.h"), as function-pointer types, one per function, named after it; the
//! parameters in the standard's order with the header's names. [`crate::export_fmi3`] checks
//! at compile time that each exported function has exactly its type here; the C header that
//! fmu-pack writes from this file with cbindgen is compiled against the standard's header in
//! the tests, so both ends are checked. (Written from the standard's header once; the test of
//! the header keeps it exact.)

use super::*;
use libc::{c_char, size_t};

pub type Fmi3GetVersionFn = unsafe extern "C" fn() -> *const c_char;
pub type Fmi3SetDebugLoggingFn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    logging_on: Fmi3Boolean,
    n_categories: size_t,
    categories: *const Fmi3String,
) -> Fmi3Status;
pub type Fmi3InstantiateModelExchangeFn = unsafe extern "C" fn(
    instance_name: Fmi3String,
    instantiation_token: Fmi3String,
    resource_path: Fmi3String,
    visible: Fmi3Boolean,
    logging_on: Fmi3Boolean,
    instance_environment: Fmi3InstanceEnvironment,
    log_message: Option<Fmi3LogMessageCallback>,
) -> Fmi3Instance;
pub type Fmi3InstantiateCoSimulationFn = unsafe extern "C" fn(
    instance_name: Fmi3String,
    instantiation_token: Fmi3String,
    resource_path: Fmi3String,
    visible: Fmi3Boolean,
    logging_on: Fmi3Boolean,
    event_mode_used: Fmi3Boolean,
    early_return_allowed: Fmi3Boolean,
    required_intermediate_variables: *const Fmi3ValueReference,
    n_required_intermediate_variables: size_t,
    instance_environment: Fmi3InstanceEnvironment,
    log_message: Option<Fmi3LogMessageCallback>,
    intermediate_update: Option<Fmi3IntermediateUpdateCallback>,
) -> Fmi3Instance;
pub type Fmi3InstantiateScheduledExecutionFn = unsafe extern "C" fn(
    instance_name: Fmi3String,
    instantiation_token: Fmi3String,
    resource_path: Fmi3String,
    visible: Fmi3Boolean,
    logging_on: Fmi3Boolean,
    instance_environment: Fmi3InstanceEnvironment,
    log_message: Option<Fmi3LogMessageCallback>,
    clock_update: Option<Fmi3ClockUpdateCallback>,
    lock_preemption: Option<Fmi3LockPreemptionCallback>,
    unlock_preemption: Option<Fmi3UnlockPreemptionCallback>,
) -> Fmi3Instance;
pub type Fmi3FreeInstanceFn = unsafe extern "C" fn(instance: Fmi3Instance);
pub type Fmi3EnterInitializationModeFn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    tolerance_defined: Fmi3Boolean,
    tolerance: Fmi3Float64,
    start_time: Fmi3Float64,
    stop_time_defined: Fmi3Boolean,
    stop_time: Fmi3Float64,
) -> Fmi3Status;
pub type Fmi3ExitInitializationModeFn = unsafe extern "C" fn(instance: Fmi3Instance) -> Fmi3Status;
pub type Fmi3EnterEventModeFn = unsafe extern "C" fn(instance: Fmi3Instance) -> Fmi3Status;
pub type Fmi3TerminateFn = unsafe extern "C" fn(instance: Fmi3Instance) -> Fmi3Status;
pub type Fmi3ResetFn = unsafe extern "C" fn(instance: Fmi3Instance) -> Fmi3Status;
pub type Fmi3GetFloat32Fn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: size_t,
    values: *mut Fmi3Float32,
    n_values: size_t,
) -> Fmi3Status;
pub type Fmi3GetFloat64Fn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: size_t,
    values: *mut Fmi3Float64,
    n_values: size_t,
) -> Fmi3Status;
pub type Fmi3GetInt8Fn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: size_t,
    values: *mut Fmi3Int8,
    n_values: size_t,
) -> Fmi3Status;
pub type Fmi3GetUInt8Fn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: size_t,
    values: *mut Fmi3UInt8,
    n_values: size_t,
) -> Fmi3Status;
pub type Fmi3GetInt16Fn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: size_t,
    values: *mut Fmi3Int16,
    n_values: size_t,
) -> Fmi3Status;
pub type Fmi3GetUInt16Fn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: size_t,
    values: *mut Fmi3UInt16,
    n_values: size_t,
) -> Fmi3Status;
pub type Fmi3GetInt32Fn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: size_t,
    values: *mut Fmi3Int32,
    n_values: size_t,
) -> Fmi3Status;
pub type Fmi3GetUInt32Fn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: size_t,
    values: *mut Fmi3UInt32,
    n_values: size_t,
) -> Fmi3Status;
pub type Fmi3GetInt64Fn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: size_t,
    values: *mut Fmi3Int64,
    n_values: size_t,
) -> Fmi3Status;
pub type Fmi3GetUInt64Fn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: size_t,
    values: *mut Fmi3UInt64,
    n_values: size_t,
) -> Fmi3Status;
pub type Fmi3GetBooleanFn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: size_t,
    values: *mut Fmi3Boolean,
    n_values: size_t,
) -> Fmi3Status;
pub type Fmi3GetStringFn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: size_t,
    values: *mut Fmi3String,
    n_values: size_t,
) -> Fmi3Status;
pub type Fmi3GetBinaryFn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: size_t,
    value_sizes: *mut size_t,
    values: *mut Fmi3Binary,
    n_values: size_t,
) -> Fmi3Status;
pub type Fmi3GetClockFn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: size_t,
    values: *mut Fmi3Clock,
) -> Fmi3Status;
pub type Fmi3SetFloat32Fn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: size_t,
    values: *const Fmi3Float32,
    n_values: size_t,
) -> Fmi3Status;
pub type Fmi3SetFloat64Fn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: size_t,
    values: *const Fmi3Float64,
    n_values: size_t,
) -> Fmi3Status;
pub type Fmi3SetInt8Fn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: size_t,
    values: *const Fmi3Int8,
    n_values: size_t,
) -> Fmi3Status;
pub type Fmi3SetUInt8Fn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: size_t,
    values: *const Fmi3UInt8,
    n_values: size_t,
) -> Fmi3Status;
pub type Fmi3SetInt16Fn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: size_t,
    values: *const Fmi3Int16,
    n_values: size_t,
) -> Fmi3Status;
pub type Fmi3SetUInt16Fn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: size_t,
    values: *const Fmi3UInt16,
    n_values: size_t,
) -> Fmi3Status;
pub type Fmi3SetInt32Fn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: size_t,
    values: *const Fmi3Int32,
    n_values: size_t,
) -> Fmi3Status;
pub type Fmi3SetUInt32Fn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: size_t,
    values: *const Fmi3UInt32,
    n_values: size_t,
) -> Fmi3Status;
pub type Fmi3SetInt64Fn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: size_t,
    values: *const Fmi3Int64,
    n_values: size_t,
) -> Fmi3Status;
pub type Fmi3SetUInt64Fn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: size_t,
    values: *const Fmi3UInt64,
    n_values: size_t,
) -> Fmi3Status;
pub type Fmi3SetBooleanFn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: size_t,
    values: *const Fmi3Boolean,
    n_values: size_t,
) -> Fmi3Status;
pub type Fmi3SetStringFn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: size_t,
    values: *const Fmi3String,
    n_values: size_t,
) -> Fmi3Status;
pub type Fmi3SetBinaryFn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: size_t,
    value_sizes: *const size_t,
    values: *const Fmi3Binary,
    n_values: size_t,
) -> Fmi3Status;
pub type Fmi3SetClockFn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: size_t,
    values: *const Fmi3Clock,
) -> Fmi3Status;
pub type Fmi3GetNumberOfVariableDependenciesFn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    value_reference: Fmi3ValueReference,
    n_dependencies: *mut size_t,
) -> Fmi3Status;
pub type Fmi3GetVariableDependenciesFn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    dependent: Fmi3ValueReference,
    element_indices_of_dependent: *mut size_t,
    independents: *mut Fmi3ValueReference,
    element_indices_of_independents: *mut size_t,
    dependency_kinds: *mut Fmi3DependencyKind,
    n_dependencies: size_t,
) -> Fmi3Status;
pub type Fmi3GetFmuStateFn =
    unsafe extern "C" fn(instance: Fmi3Instance, fmu_state: *mut Fmi3FmuState) -> Fmi3Status;
pub type Fmi3SetFmuStateFn =
    unsafe extern "C" fn(instance: Fmi3Instance, fmu_state: Fmi3FmuState) -> Fmi3Status;
pub type Fmi3FreeFmuStateFn =
    unsafe extern "C" fn(instance: Fmi3Instance, fmu_state: *mut Fmi3FmuState) -> Fmi3Status;
pub type Fmi3SerializedFmuStateSizeFn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    fmu_state: Fmi3FmuState,
    size: *mut size_t,
) -> Fmi3Status;
pub type Fmi3SerializeFmuStateFn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    fmu_state: Fmi3FmuState,
    serialized_state: *mut Fmi3Byte,
    size: size_t,
) -> Fmi3Status;
pub type Fmi3DeserializeFmuStateFn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    serialized_state: *const Fmi3Byte,
    size: size_t,
    fmu_state: *mut Fmi3FmuState,
) -> Fmi3Status;
pub type Fmi3GetDirectionalDerivativeFn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    unknowns: *const Fmi3ValueReference,
    n_unknowns: size_t,
    knowns: *const Fmi3ValueReference,
    n_knowns: size_t,
    seed: *const Fmi3Float64,
    n_seed: size_t,
    sensitivity: *mut Fmi3Float64,
    n_sensitivity: size_t,
) -> Fmi3Status;
pub type Fmi3GetAdjointDerivativeFn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    unknowns: *const Fmi3ValueReference,
    n_unknowns: size_t,
    knowns: *const Fmi3ValueReference,
    n_knowns: size_t,
    seed: *const Fmi3Float64,
    n_seed: size_t,
    sensitivity: *mut Fmi3Float64,
    n_sensitivity: size_t,
) -> Fmi3Status;
pub type Fmi3EnterConfigurationModeFn = unsafe extern "C" fn(instance: Fmi3Instance) -> Fmi3Status;
pub type Fmi3ExitConfigurationModeFn = unsafe extern "C" fn(instance: Fmi3Instance) -> Fmi3Status;
pub type Fmi3GetIntervalDecimalFn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: size_t,
    intervals: *mut Fmi3Float64,
    qualifiers: *mut Fmi3IntervalQualifier,
) -> Fmi3Status;
pub type Fmi3GetIntervalFractionFn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: size_t,
    counters: *mut Fmi3UInt64,
    resolutions: *mut Fmi3UInt64,
    qualifiers: *mut Fmi3IntervalQualifier,
) -> Fmi3Status;
pub type Fmi3GetShiftDecimalFn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: size_t,
    shifts: *mut Fmi3Float64,
) -> Fmi3Status;
pub type Fmi3GetShiftFractionFn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: size_t,
    counters: *mut Fmi3UInt64,
    resolutions: *mut Fmi3UInt64,
) -> Fmi3Status;
pub type Fmi3SetIntervalDecimalFn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: size_t,
    intervals: *const Fmi3Float64,
) -> Fmi3Status;
pub type Fmi3SetIntervalFractionFn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: size_t,
    counters: *const Fmi3UInt64,
    resolutions: *const Fmi3UInt64,
) -> Fmi3Status;
pub type Fmi3SetShiftDecimalFn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: size_t,
    shifts: *const Fmi3Float64,
) -> Fmi3Status;
pub type Fmi3SetShiftFractionFn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: size_t,
    counters: *const Fmi3UInt64,
    resolutions: *const Fmi3UInt64,
) -> Fmi3Status;
pub type Fmi3EvaluateDiscreteStatesFn = unsafe extern "C" fn(instance: Fmi3Instance) -> Fmi3Status;
pub type Fmi3UpdateDiscreteStatesFn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    discrete_states_need_update: *mut Fmi3Boolean,
    terminate_simulation: *mut Fmi3Boolean,
    nominals_of_continuous_states_changed: *mut Fmi3Boolean,
    values_of_continuous_states_changed: *mut Fmi3Boolean,
    next_event_time_defined: *mut Fmi3Boolean,
    next_event_time: *mut Fmi3Float64,
) -> Fmi3Status;
pub type Fmi3EnterContinuousTimeModeFn = unsafe extern "C" fn(instance: Fmi3Instance) -> Fmi3Status;
pub type Fmi3CompletedIntegratorStepFn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    no_set_fmu_state_prior_to_current_point: Fmi3Boolean,
    enter_event_mode: *mut Fmi3Boolean,
    terminate_simulation: *mut Fmi3Boolean,
) -> Fmi3Status;
pub type Fmi3SetTimeFn =
    unsafe extern "C" fn(instance: Fmi3Instance, time: Fmi3Float64) -> Fmi3Status;
pub type Fmi3SetContinuousStatesFn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    continuous_states: *const Fmi3Float64,
    n_continuous_states: size_t,
) -> Fmi3Status;
pub type Fmi3GetContinuousStateDerivativesFn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    derivatives: *mut Fmi3Float64,
    n_continuous_states: size_t,
) -> Fmi3Status;
pub type Fmi3GetEventIndicatorsFn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    event_indicators: *mut Fmi3Float64,
    n_event_indicators: size_t,
) -> Fmi3Status;
pub type Fmi3GetContinuousStatesFn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    continuous_states: *mut Fmi3Float64,
    n_continuous_states: size_t,
) -> Fmi3Status;
pub type Fmi3GetNominalsOfContinuousStatesFn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    nominals: *mut Fmi3Float64,
    n_continuous_states: size_t,
) -> Fmi3Status;
pub type Fmi3GetNumberOfEventIndicatorsFn =
    unsafe extern "C" fn(instance: Fmi3Instance, n_event_indicators: *mut size_t) -> Fmi3Status;
pub type Fmi3GetNumberOfContinuousStatesFn =
    unsafe extern "C" fn(instance: Fmi3Instance, n_continuous_states: *mut size_t) -> Fmi3Status;
pub type Fmi3EnterStepModeFn = unsafe extern "C" fn(instance: Fmi3Instance) -> Fmi3Status;
pub type Fmi3GetOutputDerivativesFn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    value_references: *const Fmi3ValueReference,
    n_value_references: size_t,
    orders: *const Fmi3Int32,
    values: *mut Fmi3Float64,
    n_values: size_t,
) -> Fmi3Status;
pub type Fmi3DoStepFn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    current_communication_point: Fmi3Float64,
    communication_step_size: Fmi3Float64,
    no_set_fmu_state_prior_to_current_point: Fmi3Boolean,
    event_handling_needed: *mut Fmi3Boolean,
    terminate_simulation: *mut Fmi3Boolean,
    early_return: *mut Fmi3Boolean,
    last_successful_time: *mut Fmi3Float64,
) -> Fmi3Status;
pub type Fmi3ActivateModelPartitionFn = unsafe extern "C" fn(
    instance: Fmi3Instance,
    clock_reference: Fmi3ValueReference,
    activation_time: Fmi3Float64,
) -> Fmi3Status;
