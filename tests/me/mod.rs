//! The Model Exchange API of the plant FMU in either version behind one trait ([`Me`]), and a
//! master written once on it: initialization with the initial event iteration, events with new
//! inputs, and a classical RK4 step through fmiGetDerivatives (the integrator of the plant's
//! Co-Simulation, so that both interfaces can be compared bit for bit). The test binary
//! includes tests/apis/plant.rs and the modules `common` and `common3`.
#![allow(dead_code)] // each test crate uses a part

use crate::common::Log;
use flexible_joint_fmu::md::flexible_joint_plant as md;
use flexible_joint_fmu::Status;
use std::ffi::{c_char, c_void, CString};

/// The number of continuous states and of event indicators of the plant.
pub const NX: usize = 8;
pub const NZ: usize = 8;

/// One version's Model Exchange API (and what the tests need around it).
pub trait Me {
    const VERSION: u8;
    /// A new Model Exchange instance logging into `log` (logging on).
    fn instantiate(log: &Log) -> *mut c_void {
        Self::instantiate_logging(log, true)
    }
    /// A new Model Exchange instance with logging on or off.
    fn instantiate_logging(log: &Log, logging_on: bool) -> *mut c_void;
    /// A new Co-Simulation instance.
    fn instantiate_cs(log: &Log) -> *mut c_void;
    /// The experiment (start time 0, `stop`) and Initialization Mode.
    unsafe fn enter_initialization(c: *mut c_void, stop: Option<f64>) -> Status;
    unsafe fn exit_initialization(c: *mut c_void) -> Status;
    unsafe fn enter_event_mode(c: *mut c_void) -> Status;
    /// fmi2NewDiscreteStates / fmi3UpdateDiscreteStates: the status, whether another update is
    /// needed, and the next time event; with `null`, a NULL output argument.
    unsafe fn update(c: *mut c_void, null: bool) -> (Status, bool, Option<f64>);
    unsafe fn enter_continuous_time_mode(c: *mut c_void) -> Status;
    /// The status and enterEventMode; with `null`, a NULL output argument.
    unsafe fn completed_integrator_step(c: *mut c_void, null: bool) -> (Status, bool);
    unsafe fn set_time(c: *mut c_void, t: f64) -> Status;
    unsafe fn set_continuous_states(c: *mut c_void, x: *const f64, n: usize) -> Status;
    unsafe fn get_continuous_states(c: *mut c_void, x: *mut f64, n: usize) -> Status;
    unsafe fn get_derivatives(c: *mut c_void, dx: *mut f64, n: usize) -> Status;
    unsafe fn get_event_indicators(c: *mut c_void, z: *mut f64, n: usize) -> Status;
    unsafe fn get_nominals(c: *mut c_void, x: *mut f64, n: usize) -> Status;
    unsafe fn set_real(c: *mut c_void, vrs: &[u32], values: &[f64]) -> Status;
    unsafe fn get_real(c: *mut c_void, vrs: &[u32], values: &mut [f64]) -> Status;
    unsafe fn set_integer(c: *mut c_void, vrs: &[u32], values: &[i32]) -> Status;
    unsafe fn directional_derivative(
        c: *mut c_void,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Status;
    unsafe fn terminate(c: *mut c_void) -> Status;
    unsafe fn reset(c: *mut c_void) -> Status;
    unsafe fn free(c: *mut c_void);
    unsafe fn do_step(c: *mut c_void, t: f64, h: f64) -> Status;
    unsafe fn get_state(c: *mut c_void, s: *mut *mut c_void) -> Status;
    unsafe fn set_state(c: *mut c_void, s: *mut c_void) -> Status;
    unsafe fn free_state(c: *mut c_void, s: *mut *mut c_void) -> Status;
    /// The serialized bytes of FMU state `s`.
    unsafe fn serialize(c: *mut c_void, s: *mut c_void) -> Vec<u8>;
    unsafe fn deserialize(c: *mut c_void, bytes: &[u8], s: *mut *mut c_void) -> Status;
}

pub struct Fmi2Me;
pub struct Fmi3Me;

fn status(code: i32) -> Status {
    Status::from_c(code).expect("a status of the standard")
}

impl Me for Fmi2Me {
    const VERSION: u8 = 2;
    fn instantiate_logging(log: &Log, logging_on: bool) -> *mut c_void {
        let cb = crate::common::callbacks(log);
        let guid = CString::new(md::GUID).unwrap();
        let c = unsafe {
            crate::api::fmi2Instantiate(
                c"me".as_ptr(),
                flexible_joint_fmu::fmi2::FMI2_MODEL_EXCHANGE,
                guid.as_ptr(),
                std::ptr::null(),
                &cb,
                0,
                logging_on as i32,
            )
        };
        assert!(!c.is_null());
        c
    }
    fn instantiate_cs(log: &Log) -> *mut c_void {
        crate::common::instantiate(log)
    }
    unsafe fn enter_initialization(c: *mut c_void, stop: Option<f64>) -> Status {
        let s = crate::api::fmi2SetupExperiment(
            c,
            0,
            0.0,
            0.0,
            stop.is_some() as i32,
            stop.unwrap_or(0.0),
        );
        if s != Status::Ok {
            return s;
        }
        crate::api::fmi2EnterInitializationMode(c)
    }
    unsafe fn exit_initialization(c: *mut c_void) -> Status {
        crate::api::fmi2ExitInitializationMode(c)
    }
    unsafe fn enter_event_mode(c: *mut c_void) -> Status {
        crate::api::fmi2EnterEventMode(c)
    }
    unsafe fn update(c: *mut c_void, null: bool) -> (Status, bool, Option<f64>) {
        let mut info = flexible_joint_fmu::fmi2::Fmi2EventInfo {
            new_discrete_states_needed: 1,
            terminate_simulation: 1,
            nominals_of_continuous_states_changed: 1,
            values_of_continuous_states_changed: 1,
            next_event_time_defined: 1,
            next_event_time: f64::NAN,
        };
        let p = if null {
            std::ptr::null_mut()
        } else {
            &mut info
        };
        let s = crate::api::fmi2NewDiscreteStates(c, p);
        if s == Status::Ok {
            assert_eq!(
                (
                    info.terminate_simulation,
                    info.nominals_of_continuous_states_changed,
                    info.values_of_continuous_states_changed
                ),
                (0, 0, 0)
            );
        }
        (
            s,
            info.new_discrete_states_needed != 0,
            (info.next_event_time_defined != 0).then_some(info.next_event_time),
        )
    }
    unsafe fn enter_continuous_time_mode(c: *mut c_void) -> Status {
        crate::api::fmi2EnterContinuousTimeMode(c)
    }
    unsafe fn completed_integrator_step(c: *mut c_void, null: bool) -> (Status, bool) {
        let (mut event, mut terminate) = (1, 1);
        let p = if null {
            std::ptr::null_mut()
        } else {
            &mut terminate as *mut i32
        };
        let s = crate::api::fmi2CompletedIntegratorStep(c, 1, &mut event, p);
        if s == Status::Ok {
            assert_eq!(terminate, 0);
        }
        (s, event != 0)
    }
    unsafe fn set_time(c: *mut c_void, t: f64) -> Status {
        crate::api::fmi2SetTime(c, t)
    }
    unsafe fn set_continuous_states(c: *mut c_void, x: *const f64, n: usize) -> Status {
        crate::api::fmi2SetContinuousStates(c, x, n)
    }
    unsafe fn get_continuous_states(c: *mut c_void, x: *mut f64, n: usize) -> Status {
        crate::api::fmi2GetContinuousStates(c, x, n)
    }
    unsafe fn get_derivatives(c: *mut c_void, dx: *mut f64, n: usize) -> Status {
        crate::api::fmi2GetDerivatives(c, dx, n)
    }
    unsafe fn get_event_indicators(c: *mut c_void, z: *mut f64, n: usize) -> Status {
        crate::api::fmi2GetEventIndicators(c, z, n)
    }
    unsafe fn get_nominals(c: *mut c_void, x: *mut f64, n: usize) -> Status {
        crate::api::fmi2GetNominalsOfContinuousStates(c, x, n)
    }
    unsafe fn set_real(c: *mut c_void, vrs: &[u32], values: &[f64]) -> Status {
        crate::api::fmi2SetReal(c, vrs.as_ptr(), vrs.len(), values.as_ptr())
    }
    unsafe fn get_real(c: *mut c_void, vrs: &[u32], values: &mut [f64]) -> Status {
        crate::api::fmi2GetReal(c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr())
    }
    unsafe fn set_integer(c: *mut c_void, vrs: &[u32], values: &[i32]) -> Status {
        crate::api::fmi2SetInteger(c, vrs.as_ptr(), vrs.len(), values.as_ptr())
    }
    unsafe fn directional_derivative(
        c: *mut c_void,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Status {
        assert_eq!(seed.len(), knowns.len());
        assert_eq!(out.len(), unknowns.len());
        crate::api::fmi2GetDirectionalDerivative(
            c,
            unknowns.as_ptr(),
            unknowns.len(),
            knowns.as_ptr(),
            knowns.len(),
            seed.as_ptr(),
            out.as_mut_ptr(),
        )
    }
    unsafe fn terminate(c: *mut c_void) -> Status {
        crate::api::fmi2Terminate(c)
    }
    unsafe fn reset(c: *mut c_void) -> Status {
        crate::api::fmi2Reset(c)
    }
    unsafe fn free(c: *mut c_void) {
        crate::api::fmi2FreeInstance(c)
    }
    unsafe fn do_step(c: *mut c_void, t: f64, h: f64) -> Status {
        crate::api::fmi2DoStep(c, t, h, 1)
    }
    unsafe fn get_state(c: *mut c_void, s: *mut *mut c_void) -> Status {
        crate::api::fmi2GetFMUstate(c, s)
    }
    unsafe fn set_state(c: *mut c_void, s: *mut c_void) -> Status {
        crate::api::fmi2SetFMUstate(c, s)
    }
    unsafe fn free_state(c: *mut c_void, s: *mut *mut c_void) -> Status {
        crate::api::fmi2FreeFMUstate(c, s)
    }
    unsafe fn serialize(c: *mut c_void, s: *mut c_void) -> Vec<u8> {
        let mut size = 0;
        assert_eq!(
            crate::api::fmi2SerializedFMUstateSize(c, s, &mut size),
            Status::Ok
        );
        let mut bytes = vec![0 as c_char; size];
        assert_eq!(
            crate::api::fmi2SerializeFMUstate(c, s, bytes.as_mut_ptr(), size),
            Status::Ok
        );
        bytes.into_iter().map(|b| b as u8).collect()
    }
    unsafe fn deserialize(c: *mut c_void, bytes: &[u8], s: *mut *mut c_void) -> Status {
        crate::api::fmi2DeSerializeFMUstate(c, bytes.as_ptr() as *const c_char, bytes.len(), s)
    }
}

impl Me for Fmi3Me {
    const VERSION: u8 = 3;
    fn instantiate_logging(log: &Log, logging_on: bool) -> *mut c_void {
        let token = CString::new(md::INSTANTIATION_TOKEN).unwrap();
        let c = unsafe {
            crate::api3::fmi3InstantiateModelExchange(
                c"me".as_ptr(),
                token.as_ptr(),
                std::ptr::null(),
                false,
                logging_on,
                log as *const Log as *mut c_void,
                Some(crate::common3::log_message),
            )
        };
        assert!(!c.is_null());
        c
    }
    fn instantiate_cs(log: &Log) -> *mut c_void {
        crate::common3::instantiate(log)
    }
    unsafe fn enter_initialization(c: *mut c_void, stop: Option<f64>) -> Status {
        crate::api3::fmi3EnterInitializationMode(
            c,
            false,
            0.0,
            0.0,
            stop.is_some(),
            stop.unwrap_or(0.0),
        )
    }
    unsafe fn exit_initialization(c: *mut c_void) -> Status {
        crate::api3::fmi3ExitInitializationMode(c)
    }
    unsafe fn enter_event_mode(c: *mut c_void) -> Status {
        crate::api3::fmi3EnterEventMode(c)
    }
    unsafe fn update(c: *mut c_void, null: bool) -> (Status, bool, Option<f64>) {
        let (mut need, mut terminate, mut nominals, mut values, mut defined, mut next) =
            (true, true, true, true, true, f64::NAN);
        let p: *mut bool = if null {
            std::ptr::null_mut()
        } else {
            &mut values
        };
        let s = crate::api3::fmi3UpdateDiscreteStates(
            c,
            &mut need,
            &mut terminate,
            &mut nominals,
            p,
            &mut defined,
            &mut next,
        );
        if s == Status::Ok {
            assert_eq!((terminate, nominals, values), (false, false, false));
        }
        (s, need, defined.then_some(next))
    }
    unsafe fn enter_continuous_time_mode(c: *mut c_void) -> Status {
        crate::api3::fmi3EnterContinuousTimeMode(c)
    }
    unsafe fn completed_integrator_step(c: *mut c_void, null: bool) -> (Status, bool) {
        let (mut event, mut terminate) = (true, true);
        let p: *mut bool = if null {
            std::ptr::null_mut()
        } else {
            &mut terminate
        };
        let s = crate::api3::fmi3CompletedIntegratorStep(c, true, &mut event, p);
        if s == Status::Ok {
            assert!(!terminate);
        }
        (s, event)
    }
    unsafe fn set_time(c: *mut c_void, t: f64) -> Status {
        crate::api3::fmi3SetTime(c, t)
    }
    unsafe fn set_continuous_states(c: *mut c_void, x: *const f64, n: usize) -> Status {
        crate::api3::fmi3SetContinuousStates(c, x, n)
    }
    unsafe fn get_continuous_states(c: *mut c_void, x: *mut f64, n: usize) -> Status {
        crate::api3::fmi3GetContinuousStates(c, x, n)
    }
    unsafe fn get_derivatives(c: *mut c_void, dx: *mut f64, n: usize) -> Status {
        crate::api3::fmi3GetContinuousStateDerivatives(c, dx, n)
    }
    unsafe fn get_event_indicators(c: *mut c_void, z: *mut f64, n: usize) -> Status {
        crate::api3::fmi3GetEventIndicators(c, z, n)
    }
    unsafe fn get_nominals(c: *mut c_void, x: *mut f64, n: usize) -> Status {
        crate::api3::fmi3GetNominalsOfContinuousStates(c, x, n)
    }
    unsafe fn set_real(c: *mut c_void, vrs: &[u32], values: &[f64]) -> Status {
        crate::api3::fmi3SetFloat64(c, vrs.as_ptr(), vrs.len(), values.as_ptr(), values.len())
    }
    unsafe fn get_real(c: *mut c_void, vrs: &[u32], values: &mut [f64]) -> Status {
        crate::api3::fmi3GetFloat64(
            c,
            vrs.as_ptr(),
            vrs.len(),
            values.as_mut_ptr(),
            values.len(),
        )
    }
    unsafe fn set_integer(c: *mut c_void, vrs: &[u32], values: &[i32]) -> Status {
        crate::api3::fmi3SetInt32(c, vrs.as_ptr(), vrs.len(), values.as_ptr(), values.len())
    }
    unsafe fn directional_derivative(
        c: *mut c_void,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Status {
        crate::api3::fmi3GetDirectionalDerivative(
            c,
            unknowns.as_ptr(),
            unknowns.len(),
            knowns.as_ptr(),
            knowns.len(),
            seed.as_ptr(),
            seed.len(),
            out.as_mut_ptr(),
            out.len(),
        )
    }
    unsafe fn terminate(c: *mut c_void) -> Status {
        crate::api3::fmi3Terminate(c)
    }
    unsafe fn reset(c: *mut c_void) -> Status {
        crate::api3::fmi3Reset(c)
    }
    unsafe fn free(c: *mut c_void) {
        crate::api3::fmi3FreeInstance(c)
    }
    unsafe fn do_step(c: *mut c_void, t: f64, h: f64) -> Status {
        crate::common3::do_step(c, t, h).0
    }
    unsafe fn get_state(c: *mut c_void, s: *mut *mut c_void) -> Status {
        crate::api3::fmi3GetFMUState(c, s)
    }
    unsafe fn set_state(c: *mut c_void, s: *mut c_void) -> Status {
        crate::api3::fmi3SetFMUState(c, s)
    }
    unsafe fn free_state(c: *mut c_void, s: *mut *mut c_void) -> Status {
        crate::api3::fmi3FreeFMUState(c, s)
    }
    unsafe fn serialize(c: *mut c_void, s: *mut c_void) -> Vec<u8> {
        let mut size = 0;
        assert_eq!(
            crate::api3::fmi3SerializedFMUStateSize(c, s, &mut size),
            Status::Ok
        );
        let mut bytes = vec![0u8; size];
        assert_eq!(
            crate::api3::fmi3SerializeFMUState(c, s, bytes.as_mut_ptr(), size),
            Status::Ok
        );
        bytes
    }
    unsafe fn deserialize(c: *mut c_void, bytes: &[u8], s: *mut *mut c_void) -> Status {
        crate::api3::fmi3DeserializeFMUState(c, bytes.as_ptr(), bytes.len(), s)
    }
}

/// `parameters` set, initialization at t = 0 (`stop`: the stop time), the initial event
/// iteration and Continuous-Time Mode; returns the next time event.
pub unsafe fn start<A: Me>(
    c: *mut c_void,
    parameters: &[(u32, f64)],
    stop: Option<f64>,
) -> Option<f64> {
    for &(vr, value) in parameters {
        assert_eq!(A::set_real(c, &[vr], &[value]), Status::Ok);
    }
    assert_eq!(A::enter_initialization(c, stop), Status::Ok);
    assert_eq!(A::exit_initialization(c), Status::Ok);
    let (s, need, next) = A::update(c, false);
    assert_eq!((s, need), (Status::Ok, false));
    assert_eq!(A::enter_continuous_time_mode(c), Status::Ok);
    next
}

/// An event at the present time with the inputs `u` set in Event Mode; returns the next time
/// event.
pub unsafe fn event<A: Me>(c: *mut c_void, u: [f64; 2]) -> Option<f64> {
    assert_eq!(A::enter_event_mode(c), Status::Ok);
    assert_eq!(A::set_real(c, &[md::vr::U1, md::vr::U2], &u), Status::Ok);
    let (s, need, next) = A::update(c, false);
    assert_eq!((s, need), (Status::Ok, false));
    assert_eq!(A::enter_continuous_time_mode(c), Status::Ok);
    next
}

/// The continuous states.
pub unsafe fn states<A: Me>(c: *mut c_void) -> [f64; NX] {
    let mut x = [0.0; NX];
    assert_eq!(A::get_continuous_states(c, x.as_mut_ptr(), NX), Status::Ok);
    x
}

/// The derivatives at time `t` and state `x`.
pub unsafe fn derivatives_at<A: Me>(c: *mut c_void, t: f64, x: &[f64; NX]) -> [f64; NX] {
    assert_eq!(A::set_time(c, t), Status::Ok);
    assert_eq!(A::set_continuous_states(c, x.as_ptr(), NX), Status::Ok);
    let mut dx = [0.0; NX];
    assert_eq!(A::get_derivatives(c, dx.as_mut_ptr(), NX), Status::Ok);
    dx
}

/// One classical RK4 step from `t` over `h` through fmiGetDerivatives, with the same operations
/// in the same order as crates/common's `rk4_step` (x + (k1 + 2 k2 + 2 k3 + k4) h/6), then the
/// accepted step completed.
pub unsafe fn rk4_step<A: Me>(c: *mut c_void, t: f64, h: f64) {
    let x = states::<A>(c);
    let add = |x: &[f64; NX], k: &[f64; NX], f: f64| -> [f64; NX] {
        std::array::from_fn(|i| x[i] + k[i] * f)
    };
    let k1 = derivatives_at::<A>(c, t, &x);
    let k2 = derivatives_at::<A>(c, t + h / 2.0, &add(&x, &k1, h / 2.0));
    let k3 = derivatives_at::<A>(c, t + h / 2.0, &add(&x, &k2, h / 2.0));
    let k4 = derivatives_at::<A>(c, t + h, &add(&x, &k3, h));
    let next: [f64; NX] =
        std::array::from_fn(|i| x[i] + (k1[i] + k2[i] * 2.0 + k3[i] * 2.0 + k4[i]) * (h / 6.0));
    assert_eq!(A::set_time(c, t + h), Status::Ok);
    assert_eq!(A::set_continuous_states(c, next.as_ptr(), NX), Status::Ok);
    let (s, event) = A::completed_integrator_step(c, false);
    assert_eq!((s, event), (Status::Ok, false));
}

/// The torque profile of the bit-for-bit comparison: crosses both corners of the deadzone and
/// both edges of the backlash gap.
pub fn torque(t: f64) -> [f64; 2] {
    [0.6 * (7.0 * t).sin() + 0.2, -0.45 * (5.0 * t).cos()]
}
