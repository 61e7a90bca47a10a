//! FMI 3.0 Co-Simulation: the C types of the API (fmi3PlatformTypes.h, fmi3FunctionTypes.h).

use libc::{c_char, c_void};

pub type Fmi3Instance = *mut c_void;
pub type Fmi3InstanceEnvironment = *mut c_void;
pub type Fmi3FmuState = *mut c_void;
pub type Fmi3ValueReference = u32;
pub type Fmi3Float32 = f32;
pub type Fmi3Float64 = f64;
pub type Fmi3Int8 = i8;
pub type Fmi3UInt8 = u8;
pub type Fmi3Int16 = i16;
pub type Fmi3UInt16 = u16;
pub type Fmi3Int32 = i32;
pub type Fmi3UInt32 = u32;
pub type Fmi3Int64 = i64;
pub type Fmi3UInt64 = u64;
/// `fmi3Boolean` is C99 `bool` (one byte). Arrays of it coming in are read as bytes, any byte
/// but 0 being true, so that a value other than 0 or 1 from a caller cannot be an invalid
/// Rust `bool`.
pub type Fmi3Boolean = bool;
pub type Fmi3Char = c_char;
pub type Fmi3String = *const c_char;
pub type Fmi3Byte = u8;
pub type Fmi3Binary = *const u8;
/// `fmi3Clock` is a `bool` as well.
pub type Fmi3Clock = bool;

/// `fmi3Status`: the [`crate::Status`] of both versions.
pub type Fmi3Status = crate::status::Status;

/// `fmi3DependencyKind` (a C enum).
pub type Fmi3DependencyKind = libc::c_int;
/// `fmi3IntervalQualifier` (a C enum).
pub type Fmi3IntervalQualifier = libc::c_int;

/// `fmi3LogMessageCallback`: not variadic, the message already formatted.
pub type Fmi3LogMessageCallback = unsafe extern "C" fn(
    instance_environment: Fmi3InstanceEnvironment,
    status: Fmi3Status,
    category: Fmi3String,
    message: Fmi3String,
);
/// `fmi3IntermediateUpdateCallback`.
pub type Fmi3IntermediateUpdateCallback = unsafe extern "C" fn(
    instance_environment: Fmi3InstanceEnvironment,
    intermediate_update_time: Fmi3Float64,
    intermediate_variable_set_requested: Fmi3Boolean,
    intermediate_variable_get_allowed: Fmi3Boolean,
    intermediate_step_finished: Fmi3Boolean,
    can_return_early: Fmi3Boolean,
    early_return_requested: *mut Fmi3Boolean,
    early_return_time: *mut Fmi3Float64,
);
/// `fmi3ClockUpdateCallback`.
pub type Fmi3ClockUpdateCallback =
    unsafe extern "C" fn(instance_environment: Fmi3InstanceEnvironment);
/// `fmi3LockPreemptionCallback`, `fmi3UnlockPreemptionCallback`.
pub type Fmi3LockPreemptionCallback = unsafe extern "C" fn();
pub type Fmi3UnlockPreemptionCallback = unsafe extern "C" fn();

pub mod abi;
mod export_helpers;
mod export_macro;
pub mod exports;
#[cfg(test)]
mod tests;
