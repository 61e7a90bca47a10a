//! The two shapes [`crate::export_fmi3`] repeats: the getters and setters of values (of the types
//! this FMU has variables of, and of the types it has none of), and the functions of the
//! interfaces it does not implement.

/// The getters and setters `fmi3Get<Type>` / `fmi3Set<Type>` of the standard's signature
/// (`instance, valueReferences, nValueReferences, values, nValues`), one pair per line:
///
/// - `Fmi3Float64: fmi3GetFloat64 => get_float64, Fmi3GetFloat64Fn; fmi3SetFloat64 => set_float64,
///   Fmi3SetFloat64Fn;`: calls of `crate::fmi3::exports::get_float64` and `set_float64`;
/// - `absent "Int8" Fmi3Int8 [] [n_values]: fmi3GetInt8 Fmi3GetInt8Fn, fmi3SetInt8
///   Fmi3SetInt8Fn;`: a type this FMU declares no variable of: every value reference is unknown,
///   so a call with references is refused by [`crate::fmi3::exports::no_variables_of_type`], an
///   empty one succeeds. The brackets name the arguments a type adds (Binary: `[value_sizes]`)
///   or lacks (Clock: no `nValues`, `[]`).
///
/// Each is pinned to its signature type of [`crate::fmi3::abi`]. For [`crate::export_fmi3`]
/// only; `M` is the model type of the invoking module.
#[doc(hidden)]
#[macro_export]
macro_rules! fmi3_values {
    ($($value:ty: $get:ident => $get_with:ident, $get_signature:ty;
        $set:ident => $set_with:ident, $set_signature:ty;)*) => {
        $(
            $crate::fmi3_values!(@with $get, mut, $value, $get_with, $get_signature);
            $crate::fmi3_values!(@with $set, const, $value, $set_with, $set_signature);
        )*
    };
    ($(absent $type_name:literal $value:ty [$($sizes:ident)?] [$($count:ident)?]:
        $get:ident $get_signature:ty, $set:ident $set_signature:ty;)*) => {
        $(
            $crate::fmi3_values!(@absent $get, mut, $value, false, $type_name, $get_signature,
                [$($sizes)?], [$($count)?]);
            $crate::fmi3_values!(@absent $set, const, $value, true, $type_name, $set_signature,
                [$($sizes)?], [$($count)?]);
        )*
    };
    (@with $name:ident, $pointer:tt, $value:ty, $implementation:ident, $signature:ty) => {
        $crate::fmi3_delegate!(
            $name(
                value_references: *const $crate::fmi3::Fmi3ValueReference,
                n_value_references: $crate::libc::size_t,
                values: *$pointer $value,
                n_values: $crate::libc::size_t
            ) => $implementation,
            $signature
        );
    };
    (@absent $name:ident, $pointer:tt, $value:ty, $set:literal, $type_name:literal,
        $signature:ty, [$($sizes:ident)?], [$($count:ident)?]) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            instance: $crate::fmi3::Fmi3Instance,
            value_references: *const $crate::fmi3::Fmi3ValueReference,
            n_value_references: $crate::libc::size_t,
            $($sizes: *$pointer $crate::libc::size_t,)?
            values: *$pointer $value,
            $($count: $crate::libc::size_t,)?
        ) -> $crate::fmi3::Fmi3Status {
            $crate::fmi3::exports::no_variables_of_type::<M>(
                instance,
                stringify!($name),
                $type_name,
                $set,
                value_references,
                n_value_references,
                !values.is_null() $(&& !$sizes.is_null())?,
                None $(.or(Some($count)))?,
            )
        }
        const _: $signature = $name;
    };
}

/// A function of an interface this FMU does not implement (its capability is false), given by the
/// types of its arguments after the instance: fmi3Error with a message naming the function and
/// `$reason`, through
/// [`crate::fmi3::exports::unsupported`]. For [`crate::export_fmi3`] only; `M` is the model type
/// of the invoking module.
#[doc(hidden)]
#[macro_export]
macro_rules! fmi3_unsupported {
    ($name:ident($($type:ty),*) => $reason:expr, $signature:ty) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            instance: $crate::fmi3::Fmi3Instance,
            $(_: $type),*
        ) -> $crate::fmi3::Fmi3Status {
            $crate::fmi3::exports::unsupported::<M>(instance, stringify!($name), $reason)
        }
        const _: $signature = $name;
    };
}

/// A function whose arguments after the instance go unchanged to its implementation of the same
/// arguments in [`crate::fmi3::exports`]:
/// `fmi3Terminate() => terminate, Fmi3TerminateFn`. For [`crate::export_fmi3`] only; `M` is the
/// model type of the invoking module.
#[doc(hidden)]
#[macro_export]
macro_rules! fmi3_delegate {
    ($name:ident($($argument:ident: $type:ty),*) => $implementation:ident, $signature:ty) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            instance: $crate::fmi3::Fmi3Instance,
            $($argument: $type),*
        ) -> $crate::fmi3::Fmi3Status {
            $crate::fmi3::exports::$implementation::<M>(instance, $($argument),*)
        }
        const _: $signature = $name;
    };
}

/// `fmi3InstantiateScheduledExecution`, given by the types of its arguments between the instance
/// name and the environment and after the logger: NULL, with a message through the logger
/// saying which interfaces this FMU implements ([`crate::fmi3::exports::instantiate_other`]).
/// For [`crate::export_fmi3`] only; `M` is the model type of the invoking module.
#[doc(hidden)]
#[macro_export]
macro_rules! fmi3_other_instantiation {
    ($name:ident($($between:ty),*; $($after:ty),*), $signature:ty) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            instance_name: $crate::fmi3::Fmi3String,
            $(_: $between,)*
            instance_environment: $crate::fmi3::Fmi3InstanceEnvironment,
            log_message: Option<$crate::fmi3::Fmi3LogMessageCallback>,
            $(_: $after),*
        ) -> $crate::fmi3::Fmi3Instance {
            $crate::fmi3::exports::instantiate_other::<M>(
                stringify!($name),
                instance_name,
                instance_environment,
                log_message,
            )
        }
        const _: $signature = $name;
    };
}
