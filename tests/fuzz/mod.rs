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
use std::ffi::c_void;

pub mod fmi2;
pub mod fmi3;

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
    /// # Safety
    /// `c` is a live instance.
    unsafe fn free_state(c: *mut c_void, h: &mut *mut c_void) -> Status;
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
        }
        drop(log);
        // Every Real the FMU hands out is finite.
        for vr in 0..N_VARS {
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
}
