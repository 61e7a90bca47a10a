//! A fuzzer of the exported C API of one FMU, in either version of the standard (the test
//! binary's `api` and `api3`, see tests/common and tests/common3): random call sequences with
//! random arguments (value references, lengths, NaN/Inf/huge numbers, NULL pointers where the
//! standard lets an FMU check, random step sizes and communication points, FMU states live,
//! freed or foreign, the other model's GUID or token), and random or mutated bytes for the
//! deserialization of FMU states.
//!
//! It checks that no call panics (Fatal would mean a caught panic), that every refused call
//! logs why (FMI 3.0: the instances log with logging on), and that every Real an FMU hands out
//! is finite. The run is bounded and seeded: `FUZZ_CALLS` (default 20000) calls from
//! `FUZZ_SEED` (default 1). A longer run:
//! `FUZZ_CALLS=5000000 cargo test --release --test fuzz_controller -- --nocapture`.

use crate::api::md;
use crate::common::Log;
use flexible_joint_common::rng::SplitMix64;
use flexible_joint_fmu::Status;
use std::ffi::{c_char, c_void, CString};

pub mod fmi2;
pub mod fmi3;
pub mod states;

/// The project's generator, with the draws the fuzzer needs.
pub struct Rng(SplitMix64);

impl Rng {
    pub fn next(&mut self) -> u64 {
        self.0.next_u64()
    }
    pub fn below(&mut self, n: u64) -> u64 {
        self.0.below(n)
    }
    pub fn chance(&mut self, percent: u64) -> bool {
        self.below(100) < percent
    }
    pub fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[self.below(items.len() as u64) as usize]
    }
    pub fn real(&mut self) -> f64 {
        match self.below(12) {
            0 => f64::NAN,
            1 => f64::INFINITY,
            2 => f64::NEG_INFINITY,
            3 => f64::MAX,
            4 => -1e300,
            5 => 0.0,
            6 => f64::MIN_POSITIVE,
            7 => f64::from_bits(self.next()),
            _ => (self.next() as f64 / u64::MAX as f64 - 0.5) * 4.0,
        }
    }
}

/// The arguments of one random Get or Set call: up to 3 value references (mostly valid, some
/// random, in FMI 3.0 some the independent variable; sometimes a NULL array), values of each
/// kind (reals from [`Rng::real`], small integers, arbitrary bytes for Booleans), a NULL values
/// pointer now and then, and in FMI 3.0 an `nValues` that is sometimes wrong.
pub struct Draw {
    pub n: usize,
    pub n_values: usize,
    vrs: Vec<u32>,
    reals: Vec<f64>,
    ints: Vec<i32>,
    bytes: Vec<u8>,
    pub null_values: bool,
}

impl Draw {
    /// `time`: the value reference of the independent variable (FMI 3.0); `n_values`: whether
    /// to draw `nValues` apart from `n`.
    pub fn new(rng: &mut Rng, time: Option<u32>, n_values: bool) -> Draw {
        let n = rng.below(4) as usize;
        let mut vrs: Vec<u32> = (0..n)
            .map(|_| match rng.below(20) {
                0 => time.unwrap_or_else(|| rng.next() as u32),
                1 => rng.next() as u32,
                _ => rng.below(N_VARS as u64 + 1) as u32, // 0 is no variable, 1..=N_VARS are
            })
            .collect();
        if n > 0 && rng.chance(3) {
            vrs.clear(); // a NULL pointer
        }
        let n_values = if n_values && rng.chance(10) {
            rng.below(6) as usize
        } else {
            n
        };
        let len = n.max(n_values);
        Draw {
            n,
            n_values,
            vrs,
            reals: (0..len).map(|_| rng.real()).collect(),
            ints: (0..len).map(|_| rng.next() as i32 % 8).collect(),
            bytes: (0..len).map(|_| rng.next() as u8).collect(),
            null_values: rng.chance(3),
        }
    }

    /// The value references (NULL when they were cleared).
    pub fn vrs(&self) -> *const u32 {
        if self.vrs.is_empty() && self.n > 0 {
            std::ptr::null()
        } else {
            self.vrs.as_ptr()
        }
    }

    fn or_null<T>(null: bool, p: *mut T) -> *mut T {
        if null {
            std::ptr::null_mut()
        } else {
            p
        }
    }

    pub fn reals(&mut self) -> *mut f64 {
        Self::or_null(self.null_values, self.reals.as_mut_ptr())
    }

    pub fn ints(&mut self) -> *mut i32 {
        Self::or_null(self.null_values, self.ints.as_mut_ptr())
    }

    pub fn bytes(&mut self) -> *mut u8 {
        Self::or_null(self.null_values, self.bytes.as_mut_ptr())
    }
}

/// A random vector argument of a Model Exchange function: mostly the right length (`n`), now
/// and then another or a NULL pointer; the values of [`Rng::real`] (NaN, infinities, huge) or
/// small states. Returns the values (to keep alive), the length passed and the pointer.
pub fn vector(rng: &mut Rng, n: usize) -> (Vec<f64>, usize, *mut f64) {
    let len = if rng.chance(80) {
        n
    } else {
        rng.below(2 * n as u64 + 2) as usize
    };
    let mut values: Vec<f64> = (0..len.max(n))
        .map(|_| {
            if rng.chance(70) {
                (rng.next() as f64 / u64::MAX as f64 - 0.5) * 2.0
            } else {
                rng.real()
            }
        })
        .collect();
    let p = if len > 0 && rng.chance(5) {
        std::ptr::null_mut()
    } else {
        values.as_mut_ptr()
    };
    (values, len, p)
}

/// A random time for fmiSetTime: mostly a little after the instance's time (a solver's trial
/// point), sometimes before it, or anything.
pub fn time(rng: &mut Rng, fmu: &Fmu) -> f64 {
    match rng.below(10) {
        0..=5 => fmu.time + rng.below(1000) as f64 * 1e-6,
        6 => fmu.time - 1e-3,
        _ => rng.real(),
    }
}

/// Whether every value a Model Exchange getter wrote is finite (the FMU answers OK only then).
pub fn finite(values: &[f64], n: usize) -> bool {
    values.iter().take(n).all(|v| v.is_finite())
}

/// A random list of log categories for SetDebugLogging, known or not: the list (to keep alive)
/// and its count; the pointer is NULL now and then.
pub fn categories(rng: &mut Rng) -> (Vec<*const c_char>, usize, *const *const c_char) {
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
    (list, k, p)
}

/// The GUID or instantiation token of a random instantiation: NULL, a wrong one, another FMU's
/// (`other`), or the right one (`right`).
pub fn identity(rng: &mut Rng, right: &str, other: &str) -> Option<CString> {
    match rng.below(10) {
        0 => None,
        1 => Some(c"{not-an-identity}".to_owned()),
        2 => Some(CString::new(other).unwrap()),
        _ => Some(CString::new(right).unwrap()),
    }
}

/// The identity (GUID or token) of the other model of this library: `plant`'s or
/// `controller`'s, whichever `mine` is not.
pub fn other_model<'a>(mine: &str, plant: &'a str, controller: &'a str) -> &'a str {
    if mine == plant {
        controller
    } else {
        plant
    }
}

/// The instance name of a random instantiation: NULL, `blank` (to be refused), or "fuzz".
pub fn instance_name(rng: &mut Rng, blank: &str) -> Option<CString> {
    match rng.below(10) {
        0 => None,
        1 => Some(CString::new(blank).unwrap()),
        _ => Some(c"fuzz".to_owned()),
    }
}

/// The pointer of a drawn text: NULL for none.
pub fn text(s: &Option<CString>) -> *const c_char {
    s.as_ref().map_or(std::ptr::null(), |s| s.as_ptr())
}

/// A random communication step and communication point for `fmu`: steps of every kind (the
/// usual ones, zero, negative, not finite, huge, tiny, longer than the controller serves), the
/// point mostly the FMU's time.
pub fn step(rng: &mut Rng, fmu: &Fmu) -> (f64, f64) {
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
    (cp, h)
}

/// The fuzzer's verdict on a random instantiation by `function`: an instance if and only if the
/// arguments were `valid`, and a message for a refusal when the logger was given (`logs`).
pub fn instantiated(
    function: &str,
    c: *mut c_void,
    valid: bool,
    logs: bool,
    log: Box<Log>,
) -> Option<Box<Log>> {
    assert_eq!(
        c.is_null(),
        !valid,
        "{function} accepted or refused wrongly"
    );
    if !valid && logs {
        assert!(
            !log.lock().unwrap().is_empty(),
            "a refused {function} logs why"
        );
    }
    (!c.is_null()).then_some(log)
}

/// A live instance and its log.
pub struct Fmu {
    pub c: *mut c_void,
    pub log: Box<Log>,
    pub time: f64,
    /// No messages are expected (an FMI 3.0 instance with logging off, some categories
    /// switched off, or no callback).
    pub quiet: bool,
    /// Whether the instance has a logger callback at all.
    pub callback: bool,
}

pub const N_VARS: u32 = md::VARIABLES.len() as u32;

/// One version's API of the FMU under test.
pub trait Target {
    const NAME: &'static str;
    /// A random instantiation: Some if it was accepted (the fuzzer checks it should be).
    fn instantiate(rng: &mut Rng) -> Option<Fmu>;
    /// One random call on `fmu`; returns its name and status.
    ///
    /// # Safety
    /// `fmu.c` is a live instance of this API; `states` are live FMU states of it.
    unsafe fn random_call(
        rng: &mut Rng,
        fmu: &mut Fmu,
        states: &mut Vec<*mut c_void>,
        saved: &mut Vec<Vec<u8>>,
    ) -> (&'static str, Status);
    /// # Safety
    /// `c` is a live instance.
    unsafe fn get_real(c: *mut c_void, vr: u32, v: &mut f64) -> Status;
    /// The names of the six FMU-state functions: get, set, free, serialized size, serialize,
    /// deserialize.
    const STATE_FUNCTIONS: [&'static str; 6];
    /// # Safety
    /// `c` is a live instance, `p` NULL or a handle's place.
    unsafe fn get_state(c: *mut c_void, p: *mut *mut c_void) -> Status;
    /// # Safety
    /// `c` is a live instance.
    unsafe fn set_state(c: *mut c_void, h: *mut c_void) -> Status;
    /// # Safety
    /// `c` is a live instance, `p` NULL or a handle's place.
    unsafe fn free_state(c: *mut c_void, p: *mut *mut c_void) -> Status;
    /// # Safety
    /// `c` is a live instance.
    unsafe fn serialized_size(c: *mut c_void, h: *mut c_void, size: *mut usize) -> Status;
    /// # Safety
    /// `c` is a live instance, `bytes` has `len` bytes.
    unsafe fn serialize(c: *mut c_void, h: *mut c_void, bytes: *mut u8, len: usize) -> Status;
    /// # Safety
    /// `c` is a live instance, `bytes` has `len` bytes.
    unsafe fn deserialize(
        c: *mut c_void,
        bytes: *const u8,
        len: usize,
        h: *mut *mut c_void,
    ) -> Status;
    /// # Safety
    /// `c` is a live instance.
    unsafe fn free_instance(c: *mut c_void);
}

/// The fuzzer's run: `FUZZ_CALLS` calls from `FUZZ_SEED`.
pub fn run<T: Target>() {
    let calls: u64 = std::env::var("FUZZ_CALLS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(20_000);
    let seed: u64 = std::env::var("FUZZ_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1);
    let mut rng = Rng(SplitMix64::new(seed));
    let mut live: Vec<Fmu> = Vec::new();
    let mut states: Vec<*mut c_void> = Vec::new();
    let mut saved: Vec<Vec<u8>> = Vec::new();
    let mut refused = 0u64;
    let mut accepted = 0u64;
    // The Model Exchange calls of the solver that did their work (their instance in
    // Continuous-Time Mode with valid arguments).
    let mut solver_calls = std::collections::BTreeMap::<&str, u64>::new();
    for call in 0..calls {
        if live.is_empty() || (live.len() < 3 && rng.chance(2)) {
            if let Some(f) = T::instantiate(&mut rng) {
                live.push(f);
            }
            continue;
        }
        if rng.chance(1) {
            let f = live.swap_remove(rng.below(live.len() as u64) as usize);
            unsafe { T::free_instance(f.c) };
            continue;
        }
        let i = rng.below(live.len() as u64) as usize;
        let fmu = &mut live[i];
        let before = fmu.log.lock().unwrap().len();
        let (name, status) = unsafe { T::random_call(&mut rng, fmu, &mut states, &mut saved) };
        let log = fmu.log.lock().unwrap();
        assert_ne!(
            status,
            Status::Fatal,
            "call {call}: {name} panicked inside the FMU: {:?}",
            log.last()
        );
        if status >= Status::Discard {
            refused += 1;
            assert!(
                fmu.quiet || log.len() > before,
                "call {call}: {name} returned {status:?} without a message"
            );
        } else {
            accepted += 1;
            if name.contains("Derivatives")
                || name.contains("EventIndicators")
                || name.contains("SetContinuousStates")
                || name.contains("CompletedIntegratorStep")
            {
                *solver_calls.entry(name).or_default() += 1;
            }
        }
        drop(log);
        // Every Real the FMU hands out is finite.
        for vr in 1..=N_VARS {
            let v = &mut 0.0;
            if unsafe { T::get_real(fmu.c, vr, v) } == Status::Ok {
                assert!(
                    v.is_finite(),
                    "call {call} ({name}): value reference {vr} = {v}"
                );
            }
        }
        fmu.log.lock().unwrap().clear();
    }
    // Clean up: free the states through a live instance.
    let f = loop {
        if let Some(f) = T::instantiate(&mut rng) {
            break f;
        }
    };
    states.retain(|&h| {
        let mut h = h;
        let status = unsafe { T::free_state(f.c, &mut h) };
        status != Status::Ok
    });
    assert!(states.is_empty(), "every state was freed");
    live.push(f);
    for f in live {
        unsafe { T::free_instance(f.c) };
    }
    println!(
        "fuzz {} {}: seed {seed}, {calls} calls: {accepted} accepted, {refused} refused with a message",
        md::MODEL_IDENTIFIER,
        T::NAME
    );
    assert!(
        accepted > calls / 10 && refused > calls / 10,
        "the fuzzer explores both outcomes"
    );
    if md::DESCRIPTION.model_exchange() {
        println!("  solver calls that did their work: {solver_calls:?}");
        // A completed integrator step is the end of a solver's step in Continuous-Time Mode
        // (its time and states set, the derivatives and indicators read).
        let count = |part: &str| -> u64 {
            solver_calls
                .iter()
                .filter(|(name, _)| name.contains(part))
                .map(|(_, n)| n)
                .sum()
        };
        let least = (calls / 2000).max(1);
        assert!(
            count("CompletedIntegratorStep") >= least
                && count("Derivatives") >= least
                && count("EventIndicators") >= least,
            "the fuzzer reaches Continuous-Time Mode: {solver_calls:?}"
        );
    } else {
        assert!(solver_calls.is_empty(), "{solver_calls:?}");
    }
}

/// The two tests of a fuzzer binary (one per version), for the FMU its `api` and `api3` name.
#[macro_export]
macro_rules! fuzz_both_versions {
    () => {
        #[test]
        fn random_fmi2_calls_never_crash_hang_or_leak_non_finite_numbers() {
            fuzz::run::<fuzz::fmi2::Fmi2Api>();
        }

        #[test]
        fn random_fmi3_calls_never_crash_hang_or_leak_non_finite_numbers() {
            fuzz::run::<fuzz::fmi3::Fmi3Api>();
        }
    };
}

/// The [`Target`] `$api` of one version (its module defines `instantiate` and `random_call`):
/// its name, how it reads one Real, how it frees an instance, and its six FMU-state functions
/// (get, set, free, serialized size, serialize, deserialize).
#[macro_export]
macro_rules! target {
    ($api:ident, $name:literal, get_real: $get_real:expr, free: $free_instance:ident,
     states: $get:ident $set:ident $free:ident $size:ident $serialize:ident $deserialize:ident) => {
        pub struct $api;

        impl Target for $api {
            const NAME: &'static str = $name;
            const STATE_FUNCTIONS: [&'static str; 6] = [
                stringify!($get),
                stringify!($set),
                stringify!($free),
                stringify!($size),
                stringify!($serialize),
                stringify!($deserialize),
            ];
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
                ($get_real)(c, vr, v)
            }
            unsafe fn get_state(c: *mut c_void, p: *mut *mut c_void) -> Status {
                $get(c, p)
            }
            unsafe fn set_state(c: *mut c_void, h: *mut c_void) -> Status {
                $set(c, h)
            }
            unsafe fn free_state(c: *mut c_void, p: *mut *mut c_void) -> Status {
                $free(c, p)
            }
            unsafe fn serialized_size(c: *mut c_void, h: *mut c_void, n: *mut usize) -> Status {
                $size(c, h, n)
            }
            unsafe fn serialize(c: *mut c_void, h: *mut c_void, b: *mut u8, n: usize) -> Status {
                $serialize(c, h, b as _, n)
            }
            unsafe fn deserialize(
                c: *mut c_void,
                bytes: *const u8,
                len: usize,
                h: *mut *mut c_void,
            ) -> Status {
                $deserialize(c, bytes as _, len, h)
            }
            unsafe fn free_instance(c: *mut c_void) {
                $free_instance(c)
            }
        }
    };
}
