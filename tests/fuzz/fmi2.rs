//! The FMI 2.0 calls of the fuzzer (see [`super`]).

use super::{
    categories, finite, identity, instance_name, instantiated, other_model, step, text, time,
    vector, Draw, Fmu, Rng, Target,
};
use crate::api::*;
use crate::common::{callbacks, Log};
use flexible_joint_fmu::fmi2::*;
use flexible_joint_fmu::Status;
use std::ffi::{c_char, c_int, c_void};
use std::sync::Mutex;

// The FMI 2.0 API of the test binary's FMU.
crate::target!(Fmi2Api, "FMI 2.0",
    get_real: |c, vr: u32, v: &mut f64| fmi2GetReal(c, &vr, 1, v),
    free: fmi2FreeInstance,
    states: fmi2GetFMUstate fmi2SetFMUstate fmi2FreeFMUstate
        fmi2SerializedFMUstateSize fmi2SerializeFMUstate fmi2DeSerializeFMUstate);

fn instantiate(rng: &mut Rng) -> Option<Fmu> {
    let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
    let cb = callbacks(&log);
    let no_logger = Fmi2CallbackFunctions { logger: None, ..cb };
    use flexible_joint_fmu::md::{flexible_joint_controller as c, flexible_joint_plant as p};
    let guid = identity(rng, md::GUID, other_model(md::GUID, p::GUID, c::GUID));
    let name = instance_name(rng, "");
    let functions: *const Fmi2CallbackFunctions = match rng.below(10) {
        0 => std::ptr::null(),
        1 => &no_logger,
        _ => &cb,
    };
    let fmu_type = rng.pick(&[
        FMI2_CO_SIMULATION,
        FMI2_CO_SIMULATION,
        FMI2_MODEL_EXCHANGE,
        FMI2_MODEL_EXCHANGE,
        7,
    ]);
    let c = unsafe {
        fmi2Instantiate(
            text(&name),
            fmu_type,
            text(&guid),
            std::ptr::null(),
            functions,
            rng.below(2) as c_int,
            rng.below(2) as c_int,
        )
    };
    let valid = std::ptr::eq(functions, &cb)
        && guid.as_ref().is_some_and(|g| g.to_str() == Ok(md::GUID))
        && name.as_ref().is_some_and(|n| !n.to_bytes().is_empty())
        && (fmu_type == FMI2_CO_SIMULATION
            || (fmu_type == FMI2_MODEL_EXCHANGE && md::DESCRIPTION.model_exchange()));
    let log = instantiated(
        "fmi2Instantiate",
        c,
        valid,
        std::ptr::eq(functions, &cb),
        log,
    )?;
    Some(Fmu {
        c,
        log,
        time: 0.0,
        quiet: false,
        callback: true,
    })
}

/// One random FMI 2.0 call on `fmu`; returns its name and status.
unsafe fn random_call(
    rng: &mut Rng,
    fmu: &mut Fmu,
    states: &mut Vec<*mut c_void>,
    saved: &mut Vec<Vec<u8>>,
) -> (&'static str, Fmi2Status) {
    let c = fmu.c;
    let mut draw = Draw::new(rng, None, false);
    let (n, null_values, vr_ptr) = (draw.n, draw.null_values, draw.vrs());
    let (rp, ip) = (draw.reals(), draw.ints());
    let op = rng.below(34);
    match op {
        0 => {
            let (_list, k, p) = categories(rng);
            (
                "fmi2SetDebugLogging",
                fmi2SetDebugLogging(c, rng.below(2) as c_int, k, p),
            )
        }
        1 => {
            let start = if rng.chance(70) { 0.0 } else { rng.real() };
            let stop = if rng.chance(50) { 1e6 } else { rng.real() };
            let s = fmi2SetupExperiment(
                c,
                rng.below(2) as c_int,
                rng.real(),
                start,
                rng.below(2) as c_int,
                stop,
            );
            if s == Fmi2Status::Ok {
                fmu.time = start;
            }
            ("fmi2SetupExperiment", s)
        }
        2 => (
            "fmi2EnterInitializationMode",
            fmi2EnterInitializationMode(c),
        ),
        3 => ("fmi2ExitInitializationMode", fmi2ExitInitializationMode(c)),
        4 => ("fmi2Terminate", fmi2Terminate(c)),
        5 => {
            let s = fmi2Reset(c);
            if s == Fmi2Status::Ok {
                fmu.time = 0.0;
            }
            ("fmi2Reset", s)
        }
        6 | 7 => ("fmi2GetReal", fmi2GetReal(c, vr_ptr, n, rp)),
        8 | 9 => ("fmi2SetReal", fmi2SetReal(c, vr_ptr, n, rp)),
        10 => ("fmi2GetInteger", fmi2GetInteger(c, vr_ptr, n, ip)),
        11 => ("fmi2SetInteger", fmi2SetInteger(c, vr_ptr, n, ip)),
        12 => ("fmi2GetBoolean", fmi2GetBoolean(c, vr_ptr, n, ip)),
        13 => ("fmi2SetBoolean", fmi2SetBoolean(c, vr_ptr, n, ip)),
        14 => {
            let mut out = vec![std::ptr::null::<c_char>(); n];
            let p = if null_values {
                std::ptr::null_mut()
            } else {
                out.as_mut_ptr()
            };
            ("fmi2GetString", fmi2GetString(c, vr_ptr, n, p))
        }
        15 => {
            let values = vec![c"x".as_ptr(); n];
            let p = if null_values {
                std::ptr::null()
            } else {
                values.as_ptr()
            };
            ("fmi2SetString", fmi2SetString(c, vr_ptr, n, p))
        }
        16..=19 => {
            let (cp, h) = step(rng, fmu);
            let s = fmi2DoStep(c, cp, h, rng.below(2) as c_int);
            if s <= Fmi2Status::Warning {
                fmu.time = cp + h;
            }
            ("fmi2DoStep", s)
        }
        20 => ("fmi2CancelStep", fmi2CancelStep(c)),
        21 => {
            let kind = rng.below(6) as c_int - 1;
            let null = rng.chance(10);
            match rng.below(5) {
                0 => {
                    let mut v = Fmi2Status::Ok;
                    (
                        "fmi2GetStatus",
                        fmi2GetStatus(c, kind, if null { std::ptr::null_mut() } else { &mut v }),
                    )
                }
                1 => {
                    let mut v = 0.0;
                    (
                        "fmi2GetRealStatus",
                        fmi2GetRealStatus(
                            c,
                            kind,
                            if null { std::ptr::null_mut() } else { &mut v },
                        ),
                    )
                }
                2 => {
                    let mut v = 0;
                    (
                        "fmi2GetIntegerStatus",
                        fmi2GetIntegerStatus(
                            c,
                            kind,
                            if null { std::ptr::null_mut() } else { &mut v },
                        ),
                    )
                }
                3 => {
                    let mut v = 0;
                    (
                        "fmi2GetBooleanStatus",
                        fmi2GetBooleanStatus(
                            c,
                            kind,
                            if null { std::ptr::null_mut() } else { &mut v },
                        ),
                    )
                }
                _ => {
                    let mut v = std::ptr::null();
                    (
                        "fmi2GetStringStatus",
                        fmi2GetStringStatus(
                            c,
                            kind,
                            if null { std::ptr::null_mut() } else { &mut v },
                        ),
                    )
                }
            }
        }
        22..=26 => super::states::random_state_call::<Fmi2Api>(rng, c, states, saved),
        28..=33 => random_model_exchange_call(rng, fmu),
        _ => match rng.below(3) {
            0 => (
                "fmi2SetRealInputDerivatives",
                fmi2SetRealInputDerivatives(c, vr_ptr, n, ip, rp),
            ),
            1 => (
                "fmi2GetRealOutputDerivatives",
                fmi2GetRealOutputDerivatives(c, vr_ptr, n, ip, rp),
            ),
            _ => (
                "fmi2GetDirectionalDerivative",
                fmi2GetDirectionalDerivative(c, vr_ptr, n, vr_ptr, n, rp, rp),
            ),
        },
    }
}

/// One random FMI 2.0 Model Exchange call (of any instance: a Co-Simulation one refuses them).
unsafe fn random_model_exchange_call(rng: &mut Rng, fmu: &mut Fmu) -> (&'static str, Fmi2Status) {
    let c = fmu.c;
    let n = md::DESCRIPTION.states.len().max(1);
    let (mut values, len, p) = vector(rng, n);
    let null = rng.chance(5);
    match rng.below(10) {
        // The way to Continuous-Time Mode, as far as the instance's state lets it go.
        0 if rng.chance(60) => {
            let mut info = std::mem::zeroed::<Fmi2EventInfo>();
            if fmi2Reset(c) == Fmi2Status::Ok {
                fmu.time = 0.0;
            }
            let _ = fmi2SetupExperiment(c, 0, 0.0, fmu.time, 0, 0.0);
            let _ = fmi2EnterInitializationMode(c);
            let _ = fmi2ExitInitializationMode(c);
            let _ = fmi2EnterEventMode(c);
            let _ = fmi2NewDiscreteStates(c, &mut info);
            (
                "fmi2EnterContinuousTimeMode",
                fmi2EnterContinuousTimeMode(c),
            )
        }
        // A solver's steps: time, states, derivatives, indicators, the step completed.
        1 if rng.chance(60) => {
            let k = 1 + rng.below(3);
            solver_steps(rng, fmu, k)
        }
        0 => ("fmi2EnterEventMode", fmi2EnterEventMode(c)),
        1 => {
            let mut info = Fmi2EventInfo {
                new_discrete_states_needed: 7,
                terminate_simulation: 7,
                nominals_of_continuous_states_changed: 7,
                values_of_continuous_states_changed: 7,
                next_event_time_defined: 7,
                next_event_time: f64::NAN,
            };
            let s = fmi2NewDiscreteStates(
                c,
                if null {
                    std::ptr::null_mut()
                } else {
                    &mut info
                },
            );
            if s == Fmi2Status::Ok {
                assert_eq!(info.new_discrete_states_needed, FMI2_FALSE);
                assert!(
                    info.next_event_time_defined == FMI2_FALSE || info.next_event_time.is_finite()
                );
            }
            ("fmi2NewDiscreteStates", s)
        }
        2 => (
            "fmi2EnterContinuousTimeMode",
            fmi2EnterContinuousTimeMode(c),
        ),
        3 => {
            let (mut e, mut t) = (7, 7);
            let s = fmi2CompletedIntegratorStep(
                c,
                rng.below(2) as c_int,
                &mut e,
                if null { std::ptr::null_mut() } else { &mut t },
            );
            ("fmi2CompletedIntegratorStep", s)
        }
        4 | 5 => {
            let t = time(rng, fmu);
            let s = fmi2SetTime(c, t);
            if s == Fmi2Status::Ok {
                fmu.time = t;
            }
            ("fmi2SetTime", s)
        }
        6 => (
            "fmi2SetContinuousStates",
            fmi2SetContinuousStates(c, p, len),
        ),
        7 => {
            let s = fmi2GetDerivatives(c, p, len);
            assert!(s != Fmi2Status::Ok || finite(&values, len));
            ("fmi2GetDerivatives", s)
        }
        8 => {
            let s = fmi2GetEventIndicators(c, p, len);
            assert!(s != Fmi2Status::Ok || finite(&values, len));
            ("fmi2GetEventIndicators", s)
        }
        _ => {
            let s = if rng.chance(50) {
                fmi2GetContinuousStates(c, p, len)
            } else {
                fmi2GetNominalsOfContinuousStates(c, p, len)
            };
            values.truncate(len);
            assert!(s != Fmi2Status::Ok || finite(&values, len));
            ("fmi2GetContinuousStates/Nominals", s)
        }
    }
}

/// `k` steps of a solver on `fmu`: the time, the states, the derivatives and the indicators, the
/// step completed (mostly valid arguments, a bad one now and then); the status of the last call.
unsafe fn solver_steps(rng: &mut Rng, fmu: &mut Fmu, k: u64) -> (&'static str, Fmi2Status) {
    let c = fmu.c;
    let n = md::DESCRIPTION.states.len().max(1);
    let mut last = ("fmi2CompletedIntegratorStep", Fmi2Status::Error);
    for _ in 0..k {
        let (_values, len, p) = vector(rng, n);

        // Mostly valid arguments: the success path, with a bad one now and then.
        let t = if rng.chance(90) {
            fmu.time + 1e-4
        } else {
            time(rng, fmu)
        };
        if fmi2SetTime(c, t) == Fmi2Status::Ok {
            fmu.time = t;
        }
        let x: Vec<f64> = (0..n).map(|i| 0.01 * i as f64).collect();
        let (p, len) = if rng.chance(90) {
            (x.as_ptr() as *mut f64, n)
        } else {
            (p, len)
        };
        let _ = fmi2SetContinuousStates(c, p, len);
        let mut dx = vec![0.0; n];
        if fmi2GetDerivatives(c, dx.as_mut_ptr(), n) == Fmi2Status::Ok {
            assert!(finite(&dx, n));
        }
        if fmi2GetEventIndicators(c, dx.as_mut_ptr(), n) == Fmi2Status::Ok {
            assert!(finite(&dx, n));
        }
        let (mut e, mut t) = (7, 7);
        last = (
            "fmi2CompletedIntegratorStep",
            fmi2CompletedIntegratorStep(c, 1, &mut e, &mut t),
        );
        if last.1 != Fmi2Status::Ok {
            break;
        }
    }
    last
}
