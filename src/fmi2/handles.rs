//! What the C pointers of the FMI 2.0 API point to, and the checks that turn a pointer back
//! into a safe reference: an `fmi2Component` is a [`Component`], an `fmi2FMUstate` a
//! [`StateHandle`], each tagged with its model's number so that a NULL, freed or foreign
//! pointer is recognised and refused.

use super::{Fmi2Component, Fmi2FmuState, Fmi2Status};
use crate::instance::{FmuModel, Instance, Snapshot};
use crate::logger::Category;
use libc::size_t;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// Marks the handles of this library ("FJ-FMU"), combined with the model's tag.
const COMPONENT_MAGIC: u64 = 0x464A_2D46_4D55_0001;
const STATE_MAGIC: u64 = 0x464A_2D53_5441_5445;

/// The magic number of a live component of model `M`.
pub(crate) fn component_magic<M: FmuModel>() -> u64 {
    COMPONENT_MAGIC ^ M::description().handle_tag
}

fn state_magic<M: FmuModel>() -> u64 {
    STATE_MAGIC ^ M::description().handle_tag
}

/// What an `fmi2Component` points to (`repr(C)`: the magic number comes first).
#[repr(C)]
pub(crate) struct Component<M: FmuModel> {
    pub(crate) magic: u64,
    pub(crate) instance: Instance<M>,
}

/// The component behind `c`, or None for NULL or a pointer that is not a live component of
/// model `M`.
///
/// # Safety
/// `c` must be NULL or a pointer returned by `fmi2Instantiate` (the standard's contract);
/// the magic check catches the commonest violations (a freed instance whose memory was not
/// reused, another FMU's component) but cannot make arbitrary pointers safe.
pub(crate) unsafe fn component<'a, M: FmuModel>(c: Fmi2Component) -> Option<&'a mut Component<M>> {
    if c.is_null() || !(c as usize).is_multiple_of(std::mem::align_of::<Component<M>>()) {
        return None;
    }
    let magic = *(c as *const u64);
    (magic == component_magic::<M>()).then(|| &mut *(c as *mut Component<M>))
}

fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic".to_string()
    }
}

/// Runs `f` on the instance behind `c`, turning a NULL or foreign component into fmi2Error
/// and a panic into fmi2Fatal (the instance is poisoned: only fmi2FreeInstance is accepted
/// afterwards).
pub(crate) fn with_instance<M: FmuModel>(
    c: Fmi2Component,
    function: &'static str,
    f: impl FnOnce(&mut Instance<M>) -> Fmi2Status,
) -> Fmi2Status {
    let Some(comp) = (unsafe { component::<M>(c) }) else {
        // No instance, so no logger: nothing to log to.
        return Fmi2Status::Error;
    };
    let instance: *mut Instance<M> = &mut comp.instance;
    match catch_unwind(AssertUnwindSafe(|| f(unsafe { &mut *instance }))) {
        Ok(status) => status,
        Err(payload) => {
            let instance = unsafe { &mut *instance };
            instance.poison();
            let text = format!(
                "{function}: internal error ({}); the instance is unusable, free it",
                panic_text(&*payload)
            );
            let _ = catch_unwind(AssertUnwindSafe(|| {
                instance
                    .logger()
                    .log(Fmi2Status::Fatal, Category::Fatal, &text)
            }));
            Fmi2Status::Fatal
        }
    }
}

/// A slice from a C array, checked: NULL is accepted only with length 0.
pub(crate) unsafe fn array<'a, T>(ptr: *const T, n: size_t) -> Option<&'a [T]> {
    if n == 0 {
        return Some(&[]);
    }
    if ptr.is_null() || n > (isize::MAX as usize) / std::mem::size_of::<T>().max(1) {
        return None;
    }
    Some(std::slice::from_raw_parts(ptr, n))
}

pub(crate) unsafe fn array_mut<'a, T>(ptr: *mut T, n: size_t) -> Option<&'a mut [T]> {
    if n == 0 {
        return Some(&mut []);
    }
    if ptr.is_null() || n > (isize::MAX as usize) / std::mem::size_of::<T>().max(1) {
        return None;
    }
    Some(std::slice::from_raw_parts_mut(ptr, n))
}

/// The refusal of an array argument that is NULL (or absurdly long) with a non-zero length.
pub(crate) fn null_array<M: FmuModel>(
    instance: &Instance<M>,
    function: &str,
    what: &str,
    n: size_t,
) -> Fmi2Status {
    instance.refuse_call(
        Fmi2Status::Error,
        function,
        &format!("argument {what} is NULL (or too long) with a length of {n}"),
    )
}

/// What an `fmi2FMUstate` points to (`repr(C)`: the magic number comes first).
#[repr(C)]
pub(crate) struct StateHandle<M: FmuModel> {
    magic: u64,
    pub(crate) snapshot: Snapshot<M>,
}

/// The handle behind `state`, or None for NULL or a pointer that is not a live FMU state of
/// model `M`.
///
/// # Safety
/// As for [`component`]: NULL or a pointer this library returned and did not free.
pub(crate) unsafe fn state_handle<'a, M: FmuModel>(
    state: Fmi2FmuState,
) -> Option<&'a mut StateHandle<M>> {
    if state.is_null() || !(state as usize).is_multiple_of(std::mem::align_of::<StateHandle<M>>()) {
        return None;
    }
    let magic = *(state as *const u64);
    (magic == state_magic::<M>()).then(|| &mut *(state as *mut StateHandle<M>))
}

/// Stores `snapshot` in `*slot`: in the handle already there, or in a new one.
pub(crate) unsafe fn store_state<M: FmuModel>(slot: *mut Fmi2FmuState, snapshot: Snapshot<M>) {
    match state_handle::<M>(*slot) {
        Some(h) => h.snapshot = snapshot,
        None => {
            *slot = Box::into_raw(Box::new(StateHandle {
                magic: state_magic::<M>(),
                snapshot,
            })) as Fmi2FmuState;
        }
    }
}

/// Frees the handle behind `state` (checked live by the caller) and clears its magic number.
pub(crate) unsafe fn free_state<M: FmuModel>(state: Fmi2FmuState) {
    let h = &mut *(state as *mut StateHandle<M>);
    h.magic = 0;
    drop(Box::from_raw(state as *mut StateHandle<M>));
}

/// Frees the component behind `c` (checked live by the caller) and clears its magic number.
pub(crate) unsafe fn free_component<M: FmuModel>(c: Fmi2Component) {
    let comp = &mut *(c as *mut Component<M>);
    comp.magic = 0;
    drop(Box::from_raw(c as *mut Component<M>));
}
