//! The FMI 3.0 calls of the fuzzer (see [`super`]).

use super::{Fmu, Rng, Target, N_VARS};
use crate::api3::*;
use crate::common::Log;
use crate::common3::{log_message, CoSimulation};
use flexible_joint_fmu::fmi3::*;
use flexible_joint_fmu::Status;
use std::ffi::{c_char, c_void, CString};
use std::sync::Mutex;

/// The FMI 3.0 API of the test binary's FMU.
pub struct Fmi3Api;

impl Target for Fmi3Api {
    const NAME: &'static str = "FMI 3.0";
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
        fmi3GetFloat64(c, &vr, 1, v, 1)
    }
    unsafe fn free_state(c: *mut c_void, h: &mut *mut c_void) -> Status {
        fmi3FreeFMUState(c, h)
    }
    unsafe fn free_instance(c: *mut c_void) {
        fmi3FreeInstance(c)
    }
}

/// An instantiation token of this library that is not this FMU's (the other model's, or this
/// model's FMI 2.0 GUID).
fn other_token(rng: &mut Rng) -> &'static str {
    use flexible_joint_fmu::md::{flexible_joint_controller, flexible_joint_plant};
    if rng.chance(50) {
        return md::GUID;
    }
    if md::INSTANTIATION_TOKEN == flexible_joint_plant::INSTANTIATION_TOKEN {
        flexible_joint_controller::INSTANTIATION_TOKEN
    } else {
        flexible_joint_plant::INSTANTIATION_TOKEN
    }
}

fn instantiate(rng: &mut Rng) -> Option<Fmu> {
    let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
    let token = match rng.below(10) {
        0 => None,
        1 => Some(CString::new("{not-a-token}").unwrap()),
        2 => Some(CString::new(other_token(rng)).unwrap()),
        _ => Some(CString::new(md::INSTANTIATION_TOKEN).unwrap()),
    };
    let name = match rng.below(10) {
        0 => None,
        1 => Some(CString::new(" ").unwrap()),
        _ => Some(CString::new("fuzz").unwrap()),
    };
    let callback = if rng.chance(10) {
        None
    } else {
        Some(log_message as Fmi3LogMessageCallback)
    };
    let logging_on = rng.chance(90);
    let event_mode_used = rng.chance(5);
    let n_required = if rng.chance(5) { 1 } else { 0 };
    let c = CoSimulation {
        name: name.as_ref().map_or(std::ptr::null(), |s| s.as_ptr()),
        token: token.as_ref().map_or(std::ptr::null(), |s| s.as_ptr()),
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
    assert_eq!(
        c.is_null(),
        !valid,
        "fmi3InstantiateCoSimulation accepted or refused wrongly"
    );
    if !valid && callback.is_some() {
        assert!(
            !log.lock().unwrap().is_empty(),
            "a refused instantiation logs why"
        );
    }
    (!c.is_null()).then_some(Fmu {
        c,
        log,
        time: 0.0,
        quiet: callback.is_none() || !logging_on,
        callback: callback.is_some(),
    })
}

/// One random call on `fmu`; returns its name and status.
unsafe fn random_call(
    rng: &mut Rng,
    fmu: &mut Fmu,
    states: &mut Vec<*mut c_void>,
    saved: &mut Vec<Vec<u8>>,
) -> (&'static str, Fmi3Status) {
    let c = fmu.c;
    let n = rng.below(4) as usize;
    let mut vrs: Vec<u32> = (0..n)
        .map(|_| match rng.below(20) {
            0 => md::TIME,
            1 => rng.next() as u32,
            _ => rng.below(N_VARS as u64) as u32,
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
    // nValues usually right, sometimes not.
    let n_values = if rng.chance(90) {
        n
    } else {
        rng.below(6) as usize
    };
    let mut reals: Vec<f64> = (0..n.max(n_values)).map(|_| rng.real()).collect();
    let mut ints: Vec<i32> = (0..n.max(n_values))
        .map(|_| rng.next() as i32 % 8)
        .collect();
    // Booleans as arbitrary bytes: the FMU must read them as bytes.
    let mut bytes: Vec<u8> = (0..n.max(n_values)).map(|_| rng.next() as u8).collect();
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
    let bp = if null_values {
        std::ptr::null_mut()
    } else {
        bytes.as_mut_ptr() as *mut bool
    };
    match rng.below(26) {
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
            let h = rng.pick(&[
                0.001,
                0.001,
                0.002,
                0.004,
                0.01,
                0.0,
                -0.001,
                f64::NAN,
                f64::INFINITY,
                1e300,
                1e-300,
                2.5,
            ]);
            let cp = if rng.chance(85) { fmu.time } else { rng.real() };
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
        18 => {
            let mut handle: Fmi3FmuState = std::ptr::null_mut();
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
            let s = fmi3GetFMUState(c, p);
            if s == Fmi3Status::Ok && !reuse {
                states.push(handle);
            }
            ("fmi3GetFMUState", s)
        }
        19 => {
            let mut foreign = [rng.next(), rng.next(), rng.next(), rng.next()];
            let handle = match rng.below(10) {
                0 => std::ptr::null_mut(),
                1 => foreign.as_mut_ptr() as Fmi3FmuState,
                _ if states.is_empty() => std::ptr::null_mut(),
                _ => rng.pick(states),
            };
            ("fmi3SetFMUState", fmi3SetFMUState(c, handle))
        }
        20 => {
            if states.is_empty() {
                return (
                    "fmi3FreeFMUState",
                    fmi3FreeFMUState(c, std::ptr::null_mut()),
                );
            }
            let i = rng.below(states.len() as u64) as usize;
            let mut handle = states[i];
            let s = fmi3FreeFMUState(c, &mut handle);
            if s == Fmi3Status::Ok {
                assert!(handle.is_null());
                states.swap_remove(i);
            }
            ("fmi3FreeFMUState", s)
        }
        21 => {
            let handle = if states.is_empty() {
                std::ptr::null_mut()
            } else {
                rng.pick(states)
            };
            let mut size = 0;
            let s = fmi3SerializedFMUStateSize(c, handle, &mut size);
            if s != Fmi3Status::Ok {
                return ("fmi3SerializedFMUStateSize", s);
            }
            let len = if rng.chance(10) { size / 2 } else { size };
            let mut bytes = vec![0u8; len];
            let s = fmi3SerializeFMUState(c, handle, bytes.as_mut_ptr(), len);
            if s == Fmi3Status::Ok {
                saved.push(bytes);
                if saved.len() > 16 {
                    saved.remove(0);
                }
            }
            ("fmi3SerializeFMUState", s)
        }
        22 => {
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
            let mut handle: Fmi3FmuState = std::ptr::null_mut();
            let s = fmi3DeserializeFMUState(c, bytes.as_ptr(), bytes.len(), &mut handle);
            if s == Fmi3Status::Ok {
                states.push(handle);
            } else {
                assert!(
                    handle.is_null(),
                    "a refused deserialization hands out no state"
                );
            }
            ("fmi3DeserializeFMUState", s)
        }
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
