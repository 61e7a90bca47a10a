//! The FMI 2.0 calls of the fuzzer (see [`super`]).

use super::{Fmu, Rng, Target, N_VARS};
use crate::api::*;
use crate::common::{callbacks, Log};
use flexible_joint_fmu::fmi2::*;
use flexible_joint_fmu::Status;
use std::ffi::{c_char, c_int, c_void, CString};
use std::sync::Mutex;

/// The FMI 2.0 API of the test binary's FMU.
pub struct Fmi2Api;

impl Target for Fmi2Api {
    const NAME: &'static str = "FMI 2.0";
    fn instantiate(rng: &mut Rng) -> Option<Fmu> {
        instantiate(rng)
    }
    unsafe fn random_call(
        rng: &mut Rng,
        fmu: &mut Fmu,
        states: &mut Vec<*mut c_void>,
        saved: &mut Vec<Vec<u8>>,
    ) -> (&'static str, Status) {
        random_call(rng, fmu, states, saved)
    }
    unsafe fn get_real(c: *mut c_void, vr: u32, v: &mut f64) -> Status {
        fmi2GetReal(c, &vr, 1, v)
    }
    unsafe fn free_state(c: *mut c_void, h: &mut *mut c_void) -> Status {
        fmi2FreeFMUstate(c, h)
    }
    unsafe fn free_instance(c: *mut c_void) {
        fmi2FreeInstance(c)
    }
}

/// A GUID of this library that is not this FMU's.
fn other_guid() -> &'static str {
    use flexible_joint_fmu::md::{flexible_joint_controller, flexible_joint_plant};
    if md::GUID == flexible_joint_plant::GUID {
        flexible_joint_controller::GUID
    } else {
        flexible_joint_plant::GUID
    }
}

fn instantiate(rng: &mut Rng) -> Option<Fmu> {
    let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
    let cb = callbacks(&log);
    let no_logger = Fmi2CallbackFunctions { logger: None, ..cb };
    let guid = match rng.below(10) {
        0 => None,
        1 => Some(CString::new("{not-a-guid}").unwrap()),
        2 => Some(CString::new(other_guid()).unwrap()),
        _ => Some(CString::new(md::GUID).unwrap()),
    };
    let name = match rng.below(10) {
        0 => None,
        1 => Some(CString::new("").unwrap()),
        _ => Some(CString::new("fuzz").unwrap()),
    };
    let functions: *const Fmi2CallbackFunctions = match rng.below(10) {
        0 => std::ptr::null(),
        1 => &no_logger,
        _ => &cb,
    };
    let fmu_type = rng.pick(&[
        FMI2_CO_SIMULATION,
        FMI2_CO_SIMULATION,
        FMI2_MODEL_EXCHANGE,
        7,
    ]);
    let c = unsafe {
        fmi2Instantiate(
            name.as_ref().map_or(std::ptr::null(), |s| s.as_ptr()),
            fmu_type,
            guid.as_ref().map_or(std::ptr::null(), |s| s.as_ptr()),
            std::ptr::null(),
            functions,
            rng.below(2) as c_int,
            rng.below(2) as c_int,
        )
    };
    let valid = std::ptr::eq(functions, &cb)
        && guid.as_ref().is_some_and(|g| g.to_str() == Ok(md::GUID))
        && name.as_ref().is_some_and(|n| !n.to_bytes().is_empty())
        && fmu_type == FMI2_CO_SIMULATION;
    assert_eq!(
        c.is_null(),
        !valid,
        "fmi2Instantiate accepted or refused wrongly"
    );
    if !valid && std::ptr::eq(functions, &cb) {
        assert!(
            !log.lock().unwrap().is_empty(),
            "a refused fmi2Instantiate logs why"
        );
    }
    (!c.is_null()).then_some(Fmu {
        c,
        log,
        time: 0.0,
        quiet: false,
        callback: true,
    })
}

/// One random call on `fmu`; returns its name and status.
unsafe fn random_call(
    rng: &mut Rng,
    fmu: &mut Fmu,
    states: &mut Vec<*mut c_void>,
    saved: &mut Vec<Vec<u8>>,
) -> (&'static str, Fmi2Status) {
    let c = fmu.c;
    let n = rng.below(4) as usize;
    let mut vrs: Vec<u32> = (0..n)
        .map(|_| {
            if rng.chance(90) {
                rng.below(N_VARS as u64) as u32
            } else {
                rng.next() as u32
            }
        })
        .collect();
    if n > 0 && rng.chance(3) {
        vrs.clear(); // with a NULL pointer below
    }
    let vr_ptr = if vrs.is_empty() && n > 0 {
        std::ptr::null()
    } else {
        vrs.as_ptr()
    };
    let mut reals: Vec<f64> = (0..n).map(|_| rng.real()).collect();
    let mut ints: Vec<c_int> = (0..n).map(|_| rng.next() as c_int % 8).collect();
    let null_values = rng.chance(3);
    let rp = if null_values {
        std::ptr::null_mut()
    } else {
        reals.as_mut_ptr()
    };
    let ip = if null_values {
        std::ptr::null_mut()
    } else {
        ints.as_mut_ptr()
    };
    let op = rng.below(28);
    match op {
        0 => {
            let names = [
                c"logEvents".as_ptr(),
                c"bogus".as_ptr(),
                c"logStatusError".as_ptr(),
            ];
            let k = rng.below(3) as usize;
            let list: Vec<*const c_char> = (0..k).map(|_| rng.pick(&names)).collect();
            let p = if rng.chance(5) && k > 0 {
                std::ptr::null()
            } else {
                list.as_ptr()
            };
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
            let h = rng.pick(&[
                0.001,
                0.001,
                0.002,
                0.01,
                0.1,
                0.0,
                -0.001,
                f64::NAN,
                f64::INFINITY,
                1e300,
                1e-300,
                2.5,
            ]);
            let cp = if rng.chance(85) { fmu.time } else { rng.real() };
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
        22 => {
            // A new state, or one overwritten in place.
            let mut handle: Fmi2FmuState = std::ptr::null_mut();
            let reuse = !states.is_empty() && rng.chance(30);
            let index = if reuse {
                rng.below(states.len() as u64) as usize
            } else {
                0
            };
            if reuse {
                handle = states[index];
            }
            let p = if rng.chance(5) {
                std::ptr::null_mut()
            } else {
                &mut handle as *mut _
            };
            let s = fmi2GetFMUstate(c, p);
            if s == Fmi2Status::Ok && !reuse {
                states.push(handle);
            }
            ("fmi2GetFMUstate", s)
        }
        23 => {
            // A live state, NULL, or a buffer that only looks like a handle.
            let mut foreign = [rng.next(), rng.next(), rng.next(), rng.next()];
            let handle = match rng.below(10) {
                0 => std::ptr::null_mut(),
                1 => foreign.as_mut_ptr() as Fmi2FmuState,
                _ if states.is_empty() => std::ptr::null_mut(),
                _ => rng.pick(states),
            };
            ("fmi2SetFMUstate", fmi2SetFMUstate(c, handle))
        }
        24 => {
            if states.is_empty() {
                return (
                    "fmi2FreeFMUstate",
                    fmi2FreeFMUstate(c, std::ptr::null_mut()),
                );
            }
            let i = rng.below(states.len() as u64) as usize;
            let mut handle = states[i];
            let s = fmi2FreeFMUstate(c, &mut handle);
            if s == Fmi2Status::Ok {
                assert!(handle.is_null());
                states.swap_remove(i);
            }
            ("fmi2FreeFMUstate", s)
        }
        25 => {
            let handle = if states.is_empty() {
                std::ptr::null_mut()
            } else {
                rng.pick(states)
            };
            let mut size = 0;
            let s = fmi2SerializedFMUstateSize(c, handle, &mut size);
            if s != Fmi2Status::Ok {
                return ("fmi2SerializedFMUstateSize", s);
            }
            let short = rng.chance(10);
            let len = if short { size / 2 } else { size };
            let mut bytes = vec![0 as c_char; len];
            let s = fmi2SerializeFMUstate(c, handle, bytes.as_mut_ptr(), len);
            if s == Fmi2Status::Ok {
                saved.push(bytes.iter().map(|b| *b as u8).collect());
                if saved.len() > 16 {
                    saved.remove(0);
                }
            }
            ("fmi2SerializeFMUstate", s)
        }
        26 => {
            // Random bytes, or a saved state mutated, truncated or extended.
            let mut bytes: Vec<u8> = if saved.is_empty() || rng.chance(20) {
                (0..rng.below(300)).map(|_| rng.next() as u8).collect()
            } else {
                saved[rng.below(saved.len() as u64) as usize].clone()
            };
            match rng.below(4) {
                0 if !bytes.is_empty() => {
                    let i = rng.below(bytes.len() as u64) as usize;
                    bytes[i] ^= 1 << rng.below(8);
                }
                1 => bytes.truncate(rng.below(bytes.len() as u64 + 1) as usize),
                2 => bytes.push(rng.next() as u8),
                _ => {}
            }
            let mut handle: Fmi2FmuState = std::ptr::null_mut();
            let s = fmi2DeSerializeFMUstate(
                c,
                bytes.as_ptr() as *const c_char,
                bytes.len(),
                &mut handle,
            );
            if s == Fmi2Status::Ok {
                states.push(handle);
            } else {
                assert!(
                    handle.is_null(),
                    "a refused deserialization hands out no state"
                );
            }
            ("fmi2DeSerializeFMUstate", s)
        }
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
