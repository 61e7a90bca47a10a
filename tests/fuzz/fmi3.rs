//! The FMI 3.0 calls of the fuzzer (see [`super`]).

use super::{
    categories, finite, identity, instance_name, instantiated, other_model, step, text, time,
    vector, Draw, Fmu, Rng, Target,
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
    if rng.chance(50) {
        // Model Exchange: an instance for a model that has it.
        let c = unsafe {
            fmi3InstantiateModelExchange(
                text(&name),
                text(&token),
                std::ptr::null(),
                false,
                logging_on,
                &*log as *const Log as *mut c_void,
                callback,
            )
        };
        let valid = token
            .as_ref()
            .is_some_and(|t| t.to_str() == Ok(md::INSTANTIATION_TOKEN))
            && name
                .as_ref()
                .is_some_and(|n| !n.to_bytes().is_empty() && n.to_bytes() != b" ")
            && md::DESCRIPTION.model_exchange();
        let log = instantiated(
            "fmi3InstantiateModelExchange",
            c,
            valid,
            callback.is_some(),
            log,
        )?;
        return Some(Fmu {
            c,
            log,
            time: 0.0,
            quiet: callback.is_none() || !logging_on,
            callback: callback.is_some(),
        });
    }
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
    match rng.below(32) {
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
        26..=31 => random_model_exchange_call(rng, fmu),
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

/// One random FMI 3.0 Model Exchange call (of any instance: a Co-Simulation one refuses them).
unsafe fn random_model_exchange_call(rng: &mut Rng, fmu: &mut Fmu) -> (&'static str, Fmi3Status) {
    let c = fmu.c;
    let n = md::DESCRIPTION.states.len().max(1);
    let (values, len, p) = vector(rng, n);
    let null = rng.chance(5);
    match rng.below(11) {
        // A fresh start (an fmi3Error terminates the instance: 3.0's rule) on the way to
        // Continuous-Time Mode, then a few solver steps.
        0 if rng.chance(60) => {
            let (mut a, mut b, mut d, mut e, mut f, mut g) = (true, true, true, true, true, 0.0);
            if fmi3Reset(c) == Fmi3Status::Ok {
                fmu.time = 0.0;
            }
            if fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0) == Fmi3Status::Ok {
                let _ = fmi3ExitInitializationMode(c);
            }
            let _ = fmi3UpdateDiscreteStates(c, &mut a, &mut b, &mut d, &mut e, &mut f, &mut g);
            let s = fmi3EnterContinuousTimeMode(c);
            if s != Fmi3Status::Ok || rng.chance(30) {
                return ("fmi3EnterContinuousTimeMode", s);
            }
            let k = 1 + rng.below(5);
            solver_steps(rng, fmu, k)
        }
        // A solver's steps: time, states, derivatives, indicators, the step completed.
        1 if rng.chance(60) => {
            let k = 1 + rng.below(3);
            solver_steps(rng, fmu, k)
        }
        0 => ("fmi3EnterEventMode", fmi3EnterEventMode(c)),
        1 => {
            let (mut a, mut b, mut d, mut e, mut f, mut g) =
                (true, true, true, true, true, f64::NAN);
            let pe: *mut bool = if null { std::ptr::null_mut() } else { &mut e };
            let s = fmi3UpdateDiscreteStates(c, &mut a, &mut b, &mut d, pe, &mut f, &mut g);
            if s == Fmi3Status::Ok {
                assert!(!a && !b && !d && !e);
                assert!(!f || g.is_finite());
            }
            ("fmi3UpdateDiscreteStates", s)
        }
        2 => (
            "fmi3EnterContinuousTimeMode",
            fmi3EnterContinuousTimeMode(c),
        ),
        3 => {
            let (mut e, mut t) = (true, true);
            let pt: *mut bool = if null { std::ptr::null_mut() } else { &mut t };
            (
                "fmi3CompletedIntegratorStep",
                fmi3CompletedIntegratorStep(c, rng.chance(50), &mut e, pt),
            )
        }
        4 | 5 => {
            let t = time(rng, fmu);
            let s = fmi3SetTime(c, t);
            if s == Fmi3Status::Ok {
                fmu.time = t;
            }
            ("fmi3SetTime", s)
        }
        6 => (
            "fmi3SetContinuousStates",
            fmi3SetContinuousStates(c, p, len),
        ),
        7 => {
            let s = fmi3GetContinuousStateDerivatives(c, p, len);
            assert!(s != Fmi3Status::Ok || finite(&values, len));
            ("fmi3GetContinuousStateDerivatives", s)
        }
        8 => {
            let s = fmi3GetEventIndicators(c, p, len);
            assert!(s != Fmi3Status::Ok || finite(&values, len));
            ("fmi3GetEventIndicators", s)
        }
        9 => {
            let s = if rng.chance(50) {
                fmi3GetContinuousStates(c, p, len)
            } else {
                fmi3GetNominalsOfContinuousStates(c, p, len)
            };
            assert!(s != Fmi3Status::Ok || finite(&values, len));
            ("fmi3GetContinuousStates/Nominals", s)
        }
        _ => {
            let mut k = 7;
            let pk: *mut usize = if null { std::ptr::null_mut() } else { &mut k };
            let s = if rng.chance(50) {
                fmi3GetNumberOfContinuousStates(c, pk)
            } else {
                fmi3GetNumberOfEventIndicators(c, pk)
            };
            assert!(s != Fmi3Status::Ok || k == n || k == md::DESCRIPTION.event_indicators.len());
            ("fmi3GetNumberOf", s)
        }
    }
}

/// `k` steps of a solver on `fmu`: the time, the states, the derivatives and the indicators, the
/// step completed (mostly valid arguments, a bad one now and then); the status of the last call.
unsafe fn solver_steps(rng: &mut Rng, fmu: &mut Fmu, k: u64) -> (&'static str, Fmi3Status) {
    let c = fmu.c;
    let n = md::DESCRIPTION.states.len().max(1);
    let mut last = ("fmi3CompletedIntegratorStep", Fmi3Status::Error);
    for _ in 0..k {
        let (_values, len, p) = vector(rng, n);
        let t = if rng.chance(90) {
            fmu.time + 1e-4
        } else {
            time(rng, fmu)
        };
        if fmi3SetTime(c, t) == Fmi3Status::Ok {
            fmu.time = t;
        }
        let x: Vec<f64> = (0..n).map(|i| 0.01 * i as f64).collect();
        let (p, len) = if rng.chance(90) {
            (x.as_ptr() as *mut f64, n)
        } else {
            (p, len)
        };
        let _ = fmi3SetContinuousStates(c, p, len);
        let mut dx = vec![0.0; n];
        if fmi3GetContinuousStateDerivatives(c, dx.as_mut_ptr(), n) == Fmi3Status::Ok {
            assert!(finite(&dx, n));
        }
        if fmi3GetEventIndicators(c, dx.as_mut_ptr(), n) == Fmi3Status::Ok {
            assert!(finite(&dx, n));
        }
        let (mut e, mut t) = (true, true);
        last = (
            "fmi3CompletedIntegratorStep",
            fmi3CompletedIntegratorStep(c, true, &mut e, &mut t),
        );
        if last.1 != Fmi3Status::Ok {
            break;
        }
    }
    last
}
