//! The Model Exchange functions' bodies that FMI 2.0 and FMI 3.0 share, for any [`FmuModel`]:
//! the instance pointer, every array pointer and length, then the generic instance
//! ([`crate::instance::model_exchange`]). Each version's module adds the C types of its output
//! arguments (fmi2EventInfo, the six pointers of fmi3UpdateDiscreteStates, fmi2Boolean or
//! fmi3Boolean). See [`crate::exports`] for the safety contract.
#![allow(clippy::missing_safety_doc)]

use super::with_instance;
use crate::handles::{array, array_mut, null_array, Handle};
use crate::instance::{DiscreteUpdate, FmuModel, Instance};
use crate::standard::Standard;
use crate::state::Call;
use crate::status::Status;
use libc::size_t;

/// The typed vector getters of the generic instance (`Instance::get_derivatives` and the
/// others).
pub type VectorGetter<M, V> = fn(&mut Instance<M, V>, &mut [f64]) -> Status;

/// fmiEnterEventMode.
pub unsafe fn enter_event_mode<M: FmuModel, V: Standard>(c: Handle) -> Status {
    with_instance::<M, V>(c, V::name(Call::EnterEventMode), |s| s.enter_event_mode())
}

/// fmiEnterContinuousTimeMode.
pub unsafe fn enter_continuous_time_mode<M: FmuModel, V: Standard>(c: Handle) -> Status {
    with_instance::<M, V>(c, V::name(Call::EnterContinuousTimeMode), |s| {
        s.enter_continuous_time_mode()
    })
}

/// fmiSetTime.
pub unsafe fn set_time<M: FmuModel, V: Standard>(c: Handle, time: f64) -> Status {
    with_instance::<M, V>(c, V::name(Call::SetTime), |s| s.set_time(time))
}

/// fmiSetContinuousStates: `x` holds `n` values.
pub unsafe fn set_continuous_states<M: FmuModel, V: Standard>(
    c: Handle,
    x: *const f64,
    n: size_t,
    name: &str,
) -> Status {
    let f = V::name(Call::SetContinuousStates);
    with_instance::<M, V>(c, f, |s| match array(x, n) {
        Some(values) => s.set_continuous_states(values),
        None => null_array(s, f, name, n),
    })
}

/// fmiGetDerivatives, fmiGetEventIndicators, fmiGetContinuousStates,
/// fmiGetNominalsOfContinuousStates: `out` holds `n` values; `name` is the array's argument name.
pub unsafe fn get_vector<M: FmuModel, V: Standard>(
    c: Handle,
    call: Call,
    out: *mut f64,
    n: size_t,
    name: &str,
    getter: VectorGetter<M, V>,
) -> Status {
    let f = V::name(call);
    with_instance::<M, V>(c, f, |s| match array_mut(out, n) {
        Some(values) => getter(s, values),
        None => null_array(s, f, name, n),
    })
}

/// fmiCompletedIntegratorStep: the two output arguments written through `write(enter event
/// mode, terminate simulation)` once the pointers are checked (`null`: the name of a NULL one).
pub unsafe fn completed_integrator_step<M: FmuModel, V: Standard>(
    c: Handle,
    null: Option<&str>,
    write: impl FnOnce(bool, bool),
) -> Status {
    let f = V::name(Call::CompletedIntegratorStep);
    with_instance::<M, V>(c, f, |s| {
        if let Some(name) = null {
            // The state check first: a call out of sequence says so.
            let status = s.check_call(Call::CompletedIntegratorStep, f);
            if status != Status::Ok {
                return status;
            }
            return s.refuse_call(Status::Error, f, &format!("argument {name} is NULL"));
        }
        match s.completed_integrator_step() {
            Ok(event) => {
                write(event, false);
                Status::Ok
            }
            Err(status) => status,
        }
    })
}

/// fmiNewDiscreteStates, fmiUpdateDiscreteStates: the update written through `write` once the
/// pointers are checked (`null`: the name of a NULL output argument).
pub unsafe fn update_discrete_states<M: FmuModel, V: Standard>(
    c: Handle,
    null: Option<&str>,
    write: impl FnOnce(&DiscreteUpdate),
) -> Status {
    let f = V::name(Call::NewDiscreteStates);
    with_instance::<M, V>(c, f, |s| {
        if let Some(name) = null {
            let status = s.check_call(Call::NewDiscreteStates, f);
            if status != Status::Ok {
                return status;
            }
            return s.refuse_call(Status::Error, f, &format!("argument {name} is NULL"));
        }
        match s.update_discrete_states() {
            Ok(update) => {
                write(&update);
                Status::Ok
            }
            Err(status) => status,
        }
    })
}

/// The arrays of a directional derivative, as the C caller passes them (FMI 3.0 also passes the
/// lengths of the seed and the sensitivity; FMI 2.0 implies them).
pub struct DirectionalArrays {
    pub unknowns: *const u32,
    pub n_unknowns: size_t,
    pub knowns: *const u32,
    pub n_knowns: size_t,
    pub seed: *const f64,
    pub n_seed: Option<size_t>,
    pub sensitivity: *mut f64,
    pub n_sensitivity: Option<size_t>,
}

/// fmiGetDirectionalDerivative of a Model Exchange instance; a Co-Simulation one (whose
/// capability flag is false) answers `unsupported`.
pub unsafe fn directional_derivative<M: FmuModel, V: Standard>(
    c: Handle,
    a: DirectionalArrays,
    unsupported: &str,
) -> Status {
    let f = V::name(Call::GetDirectionalDerivative);
    with_instance::<M, V>(c, f, |s| {
        if s.interface() != crate::state::Interface::ModelExchange {
            return s.unsupported(f, Call::GetDirectionalDerivative, unsupported);
        }
        let status = s.check_call(Call::GetDirectionalDerivative, f);
        if status != Status::Ok {
            return status;
        }
        for (name, given, expected) in [
            ("nSeed", a.n_seed, a.n_knowns),
            ("nSensitivity", a.n_sensitivity, a.n_unknowns),
        ] {
            if let Some(n) = given.filter(|&n| n != expected) {
                return s.refuse_call(
                    Status::Error,
                    f,
                    &format!("{name} = {n}, but the value references are all scalars: expected {expected}"),
                );
            }
        }
        // The inputs are copied before the output is borrowed: a caller may pass the same
        // memory for the seed and the sensitivity (what is read is read before anything is
        // written, and no Rust reference to the one aliases the other).
        let Some(unknowns) = array(a.unknowns, a.n_unknowns).map(<[u32]>::to_vec) else {
            return null_array(s, f, "unknowns", a.n_unknowns);
        };
        let Some(knowns) = array(a.knowns, a.n_knowns).map(<[u32]>::to_vec) else {
            return null_array(s, f, "knowns", a.n_knowns);
        };
        let Some(seed) = array(a.seed, a.n_knowns).map(<[f64]>::to_vec) else {
            return null_array(s, f, "seed", a.n_knowns);
        };
        let Some(out) = array_mut(a.sensitivity, a.n_unknowns) else {
            return null_array(s, f, "sensitivity", a.n_unknowns);
        };
        s.directional_derivative(&unknowns, &knowns, &seed, out)
    })
}
