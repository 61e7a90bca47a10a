//! The two shapes [`crate::export_fmi3`] repeats: the getters and setters of the types this FMU
//! has no variable of, and the functions of the interfaces it does not implement.

/// One getter or setter of a type this FMU declares no variable of (the numeric types but Float64,
/// Int32 and Boolean; String): every value reference is unknown, so a call with references is
/// refused by [`crate::fmi3::exports::no_variables_of_type`], an empty one succeeds. For
/// [`crate::export_fmi3`] only; `M` is the model type of the invoking module.
#[doc(hidden)]
#[macro_export]
macro_rules! fmi3_absent_type {
    (get $name:ident, $value:ty, $type_name:literal, $signature:ty) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            instance: $crate::fmi3::Fmi3Instance,
            value_references: *const $crate::fmi3::Fmi3ValueReference,
            n_value_references: $crate::libc::size_t,
            values: *mut $value,
            n_values: $crate::libc::size_t,
        ) -> $crate::fmi3::Fmi3Status {
            $crate::fmi3::exports::no_variables_of_type::<M>(
                instance,
                stringify!($name),
                $type_name,
                false,
                value_references,
                n_value_references,
                !values.is_null(),
                Some(n_values),
            )
        }
        const _: $signature = $name;
    };
    (set $name:ident, $value:ty, $type_name:literal, $signature:ty) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            instance: $crate::fmi3::Fmi3Instance,
            value_references: *const $crate::fmi3::Fmi3ValueReference,
            n_value_references: $crate::libc::size_t,
            values: *const $value,
            n_values: $crate::libc::size_t,
        ) -> $crate::fmi3::Fmi3Status {
            $crate::fmi3::exports::no_variables_of_type::<M>(
                instance,
                stringify!($name),
                $type_name,
                true,
                value_references,
                n_value_references,
                !values.is_null(),
                Some(n_values),
            )
        }
        const _: $signature = $name;
    };
}

/// A function of an interface this FMU does not implement (its capability is false): fmi3Error
/// with a message naming the function and `$reason`, through
/// [`crate::fmi3::exports::unsupported`]. For [`crate::export_fmi3`] only; `M` is the model type
/// of the invoking module.
#[doc(hidden)]
#[macro_export]
macro_rules! fmi3_unsupported {
    ($name:ident($($argument:ident: $type:ty),*) => $reason:expr, $signature:ty) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            instance: $crate::fmi3::Fmi3Instance,
            $($argument: $type),*
        ) -> $crate::fmi3::Fmi3Status {
            $crate::fmi3::exports::unsupported::<M>(instance, stringify!($name), $reason)
        }
        const _: $signature = $name;
    };
}
