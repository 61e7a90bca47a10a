//! What the C pointers of the FMI APIs point to, and the checks that turn a pointer back into
//! a safe reference: an `fmi2Component` or `fmi3Instance` is a [`Component`], an
//! `fmi2FMUstate` or `fmi3FMUState` a [`StateHandle`], each tagged with its model's and its
//! standard's numbers so that a NULL, freed or foreign pointer is recognised and refused.
//! Both versions' exports go through these functions.

use crate::instance::{FmuModel, Instance, Snapshot};
use crate::logger::Category;
use crate::standard::Standard;
use crate::status::Status;
use libc::{c_void, size_t};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// An instance pointer of either version (`fmi2Component`, `fmi3Instance`).
pub(crate) type Handle = *mut c_void;

/// Marks the handles of this library ("FJ-FMU"), combined with the model's tag.
const COMPONENT_MAGIC: u64 = 0x464A_2D46_4D55_0001;
const STATE_MAGIC: u64 = 0x464A_2D53_5441_5445;

/// The magic number of a live component of model `M` under standard `V`.
pub(crate) fn component_magic<M: FmuModel, V: Standard>() -> u64 {
    COMPONENT_MAGIC ^ M::description().handle_tag ^ V::HANDLE_TAG
}

fn state_magic<M: FmuModel, V: Standard>() -> u64 {
    STATE_MAGIC ^ M::description().handle_tag ^ V::HANDLE_TAG
}

/// What an instance pointer points to (`repr(C)`: the magic number comes first).
#[repr(C)]
pub(crate) struct Component<M: FmuModel, V: Standard> {
    pub(crate) magic: u64,
    pub(crate) instance: Instance<M, V>,
}

/// A new component, as the pointer handed to the importer.
pub(crate) fn new_component<M: FmuModel, V: Standard>(instance: Instance<M, V>) -> Handle {
    Box::into_raw(Box::new(Component {
        magic: component_magic::<M, V>(),
        instance,
    })) as Handle
}

/// The component behind `c`, or None for NULL or a pointer that is not a live component of
/// model `M` under standard `V`.
///
/// # Safety
/// `c` must be NULL or a pointer returned by the instantiation function (the standard's
/// contract); the magic check catches the commonest violations (a freed instance whose memory
/// was not reused, another FMU's component) but cannot make arbitrary pointers safe.
pub(crate) unsafe fn component<'a, M: FmuModel, V: Standard>(
    c: Handle,
) -> Option<&'a mut Component<M, V>> {
    if c.is_null() || !(c as usize).is_multiple_of(std::mem::align_of::<Component<M, V>>()) {
        return None;
    }
    let magic = *(c as *const u64);
    (magic == component_magic::<M, V>()).then(|| &mut *(c as *mut Component<M, V>))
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

/// Runs `f` on the instance behind `c`, turning a NULL or foreign component into Error and a
/// panic into Fatal (the instance is poisoned: only FreeInstance is accepted afterwards).
pub(crate) fn with_instance<M: FmuModel, V: Standard>(
    c: Handle,
    function: &'static str,
    f: impl FnOnce(&mut Instance<M, V>) -> Status,
) -> Status {
    let Some(comp) = (unsafe { component::<M, V>(c) }) else {
        // No instance, so no logger: nothing to log to.
        return Status::Error;
    };
    let instance: *mut Instance<M, V> = &mut comp.instance;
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
                instance.logger().log(Status::Fatal, Category::Fatal, &text)
            }));
            Status::Fatal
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
pub(crate) fn null_array<M: FmuModel, V: Standard>(
    instance: &Instance<M, V>,
    function: &str,
    what: &str,
    n: size_t,
) -> Status {
    instance.refuse_call(
        Status::Error,
        function,
        &format!("argument {what} is NULL (or too long) with a length of {n}"),
    )
}

/// What an FMU-state pointer points to (`repr(C)`: the magic number comes first).
#[repr(C)]
pub(crate) struct StateHandle<M: FmuModel, V: Standard> {
    magic: u64,
    pub(crate) snapshot: Snapshot<M>,
    standard: std::marker::PhantomData<V>,
}

/// The handle behind `state`, or None for NULL or a pointer that is not a live FMU state of
/// model `M` under standard `V`.
///
/// # Safety
/// As for [`component`]: NULL or a pointer this library returned and did not free.
pub(crate) unsafe fn state_handle<'a, M: FmuModel, V: Standard>(
    state: Handle,
) -> Option<&'a mut StateHandle<M, V>> {
    if state.is_null()
        || !(state as usize).is_multiple_of(std::mem::align_of::<StateHandle<M, V>>())
    {
        return None;
    }
    let magic = *(state as *const u64);
    (magic == state_magic::<M, V>()).then(|| &mut *(state as *mut StateHandle<M, V>))
}

/// Stores `snapshot` in `*slot`: in the handle already there, or in a new one.
pub(crate) unsafe fn store_state<M: FmuModel, V: Standard>(
    slot: *mut Handle,
    snapshot: Snapshot<M>,
) {
    match state_handle::<M, V>(*slot) {
        Some(h) => h.snapshot = snapshot,
        None => {
            *slot = Box::into_raw(Box::new(StateHandle::<M, V> {
                magic: state_magic::<M, V>(),
                snapshot,
                standard: std::marker::PhantomData,
            })) as Handle;
        }
    }
}

/// Frees the handle behind `state` (checked live by the caller) and clears its magic number.
pub(crate) unsafe fn free_state<M: FmuModel, V: Standard>(state: Handle) {
    let h = &mut *(state as *mut StateHandle<M, V>);
    h.magic = 0;
    drop(Box::from_raw(state as *mut StateHandle<M, V>));
}

/// Frees the component behind `c` (checked live by the caller) and clears its magic number.
pub(crate) unsafe fn free_component<M: FmuModel, V: Standard>(c: Handle) {
    let comp = &mut *(c as *mut Component<M, V>);
    comp.magic = 0;
    drop(Box::from_raw(c as *mut Component<M, V>));
}
