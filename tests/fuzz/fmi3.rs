//! The FMI 3.0 calls of the fuzzer (see [`super`]).

use super::{
    categories, identity, instance_name, instantiated, other_model, step, text, Draw, Fmu, Rng,
    Target,
};
use crate::api3::*;
use crate::common::Log;
use crate::common3::{log_message, CoSimulation};
use flexible_joint_fmu::fmi3::*;
use flexible_joint_fmu::Status;
use std::ffi::c_void;
use std::sync::Mutex;

// The FMI 3.0 API of the test binary's FMU.
crate::target!(Fmi3Api, "FMI 3.0",
    get_real: |c, vr: u32, v: &mut f64| fmi3GetFloat64(c, &vr, 1, v, 1),
    free: fmi3FreeInstance,
    states: fmi3GetFMUState fmi3SetFMUState fmi3FreeFMUState
        fmi3SerializedFMUStateSize fmi3SerializeFMUState fmi3DeserializeFMUState);

fn instantiate(rng: &mut Rng) -> Option<Fmu> {
    let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
    use flexible_joint_fmu::md::{flexible_joint_controller as c, flexible_joint_plant as p};
    // The other model's token, or this model's FMI 2.0 GUID.
    let other = if rng.chance(50) {
        md::GUID
    } else {
        other_model(
            md::INSTANTIATION_TOKEN,
            p::INSTANTIATION_TOKEN,
            c::INSTANTIATION_TOKEN,
        )
    };
    let token = identity(rng, md::INSTANTIATION_TOKEN, other);
    let name = instance_name(rng, " ");
    let callback = if rng.chance(10) {
        None
    } else {
        Some(log_message as Fmi3LogMessageCallback)
    };
    let logging_on = rng.chance(90);
    let event_mode_used = rng.chance(5);
    let n_required = if rng.chance(5) { 1 } else { 0 };
    let c = CoSimulation {
        name: text(&name),
        token: text(&token),
        logging_on,
        event_mode_used,
        early_return_allowed: rng.chance(50),
        required_intermediate_variables: vec![0; n_required],
        environment: &*log as *const Log as *mut c_void,
        log_message: callback,
    }
    .instantiate();
    let valid = token
        .as_ref()
        .is_some_and(|t| t.to_str() == Ok(md::INSTANTIATION_TOKEN))
        && name
            .as_ref()
            .is_some_and(|n| !n.to_bytes().is_empty() && n.to_bytes() != b" ")
        && !event_mode_used
        && n_required == 0;
    let log = instantiated(
        "fmi3InstantiateCoSimulation",
        c,
        valid,
        callback.is_some(),
        log,
    )?;
    Some(Fmu {
        c,
        log,
        time: 0.0,
        quiet: callback.is_none() || !logging_on,
        callback: callback.is_some(),
    })
}

/// One random FMI 3.0 call on `fmu`; returns its name and status.
unsafe fn random_call(
    rng: &mut Rng,
    fmu: &mut Fmu,
    states: &mut Vec<*mut c_void>,
    saved: &mut Vec<Vec<u8>>,
) -> (&'static str, Fmi3Status) {
    let c = fmu.c;
    let mut draw = Draw::new(rng, Some(md::TIME), true);
    let (n, n_values, vr_ptr) = (draw.n, draw.n_values, draw.vrs());
    let (rp, ip, bp) = (draw.reals(), draw.ints(), draw.bytes() as *mut bool);
    match rng.below(26) {
        0 => {
            let (_list, k, p) = categories(rng);
            let on = rng.chance(70);
            let s = fmi3SetDebugLogging(c, on, k, p);
            if s == Fmi3Status::Ok {
                // FMI 3.0 logs only what is switched on: all categories on, or not every
                // refusal is logged any more.
                fmu.quiet = !(fmu.callback && on && k == 0) && (fmu.quiet || !on || k > 0);
            }
            ("fmi3SetDebugLogging", s)
        }
        1 => {
            let start = if rng.chance(70) { 0.0 } else { rng.real() };
            let stop = if rng.chance(50) { 1e6 } else { rng.real() };
            let s = fmi3EnterInitializationMode(
                c,
                rng.chance(50),
                rng.real(),
                start,
                rng.chance(50),
                stop,
            );
            if s == Fmi3Status::Ok {
                fmu.time = start;
            }
            ("fmi3EnterInitializationMode", s)
        }
        2 => ("fmi3ExitInitializationMode", fmi3ExitInitializationMode(c)),
        3 => ("fmi3Terminate", fmi3Terminate(c)),
        4 => {
            let s = fmi3Reset(c);
            if s == Fmi3Status::Ok {
                fmu.time = 0.0;
            }
            ("fmi3Reset", s)
        }
        5 | 6 => ("fmi3GetFloat64", fmi3GetFloat64(c, vr_ptr, n, rp, n_values)),
        7 | 8 => ("fmi3SetFloat64", fmi3SetFloat64(c, vr_ptr, n, rp, n_values)),
        9 => ("fmi3GetInt32", fmi3GetInt32(c, vr_ptr, n, ip, n_values)),
        10 => ("fmi3SetInt32", fmi3SetInt32(c, vr_ptr, n, ip, n_values)),
        11 => ("fmi3GetBoolean", fmi3GetBoolean(c, vr_ptr, n, bp, n_values)),
        12 => ("fmi3SetBoolean", fmi3SetBoolean(c, vr_ptr, n, bp, n_values)),
        13 => match rng.below(5) {
            0 => {
                let mut v = vec![0i8; n.max(n_values)];
                (
                    "fmi3GetInt8",
                    fmi3GetInt8(c, vr_ptr, n, v.as_mut_ptr(), n_values),
                )
            }
            1 => {
                let v = vec![0u64; n.max(n_values)];
                (
                    "fmi3SetUInt64",
                    fmi3SetUInt64(c, vr_ptr, n, v.as_ptr(), n_values),
                )
            }
            2 => {
                let mut v = vec![std::ptr::null(); n.max(n_values)];
                (
                    "fmi3GetString",
                    fmi3GetString(c, vr_ptr, n, v.as_mut_ptr(), n_values),
                )
            }
            3 => {
                let mut sizes = vec![0usize; n.max(n_values)];
                let mut v = vec![std::ptr::null(); n.max(n_values)];
                (
                    "fmi3GetBinary",
                    fmi3GetBinary(c, vr_ptr, n, sizes.as_mut_ptr(), v.as_mut_ptr(), n_values),
                )
            }
            _ => ("fmi3GetClock", fmi3GetClock(c, vr_ptr, n, bp)),
        },
        14..=17 => {
            let (cp, h) = step(rng, fmu);
            let (mut e, mut t, mut r, mut l) = (false, false, false, f64::NAN);
            let last = if rng.chance(3) {
                std::ptr::null_mut()
            } else {
                &mut l as *mut f64
            };
            let s = fmi3DoStep(c, cp, h, rng.chance(50), &mut e, &mut t, &mut r, last);
            if s <= Fmi3Status::Warning {
                fmu.time = cp + h;
                assert!(!e && !r, "no events, no early return");
                assert_eq!(l, fmu.time, "lastSuccessfulTime is the time reached");
            }
            ("fmi3DoStep", s)
        }
        18..=22 => super::states::random_state_call::<Fmi3Api>(rng, c, states, saved),
        _ => match rng.below(8) {
            0 => ("fmi3EnterEventMode", fmi3EnterEventMode(c)),
            1 => ("fmi3EnterStepMode", fmi3EnterStepMode(c)),
            2 => (
                "fmi3GetDirectionalDerivative",
                fmi3GetDirectionalDerivative(c, vr_ptr, n, vr_ptr, n, rp, n, rp, n),
            ),
            3 => {
                let mut k = 0;
                (
                    "fmi3GetNumberOfVariableDependencies",
                    fmi3GetNumberOfVariableDependencies(c, rng.next() as u32, &mut k),
                )
            }
            4 => {
                let (mut a, mut b, mut d, mut e, mut f, mut g) =
                    (false, false, false, false, false, 0.0);
                (
                    "fmi3UpdateDiscreteStates",
                    fmi3UpdateDiscreteStates(c, &mut a, &mut b, &mut d, &mut e, &mut f, &mut g),
                )
            }
            5 => ("fmi3SetTime", fmi3SetTime(c, rng.real())),
            6 => (
                "fmi3GetOutputDerivatives",
                fmi3GetOutputDerivatives(c, vr_ptr, n, ip, rp, n),
            ),
            _ => (
                "fmi3SetIntervalDecimal",
                fmi3SetIntervalDecimal(c, vr_ptr, n, rp),
            ),
        },
    }
}
