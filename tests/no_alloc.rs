//! The success paths of fmi2DoStep, fmi2GetReal and fmi2SetReal allocate nothing: a counting
//! global allocator in this test binary sees zero allocations over a thousand closed-loop steps
//! of plant and controller through the exported C API.

use flexible_joint_fmu::export::*;
use flexible_joint_fmu::fmi::types::*;
use flexible_joint_fmu::md::{flexible_joint_controller as ctrl, flexible_joint_plant as plant};
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    /// Counting is switched on per thread, so that the test harness's own threads never count.
    static COUNTING_HERE: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// Switches counting on or off for the calling thread.
struct Counter;
impl Counter {
    fn store(&self, on: bool, _: Ordering) {
        COUNTING_HERE.with(|c| c.set(on));
    }
    fn load(&self, _: Ordering) -> bool {
        COUNTING_HERE.with(|c| c.get())
    }
}
static COUNTING: Counter = Counter;

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTING.load(Ordering::SeqCst) {
            ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        }
        System.alloc(layout)
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        System.dealloc(ptr, layout)
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        if COUNTING.load(Ordering::SeqCst) {
            ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        }
        System.realloc(ptr, layout, new_size)
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

mod common;

/// The two tests share the counter: they run one at a time.
static SERIAL: std::sync::Mutex<()> = std::sync::Mutex::new(());

/// An initialized instance logging into a log that lives as long as the test.
fn instantiate(guid: &str, parameters: &[(u32, f64)]) -> Fmi2Component {
    let log: &'static common::Log = Box::leak(Box::new(std::sync::Mutex::new(Vec::new())));
    let c = common::instantiate(guid, log);
    common::initialize(c, parameters);
    c
}

#[test]
fn do_step_get_real_and_set_real_do_not_allocate() {
    let _serial = SERIAL.lock().unwrap();
    let p = instantiate(plant::GUID, &[]);
    // A threshold the PD baseline never reaches: the alarm's warning is (rightly) formatted.
    let c = instantiate(ctrl::GUID, &[(ctrl::vr::ERROR_THRESHOLD, 100.0)]);
    let y_vr = [plant::vr::THETA1, plant::vr::THETA2];
    let all_plant_outputs = [
        plant::vr::THETA1,
        plant::vr::DTHETA2,
        plant::vr::TAU1,
        plant::vr::T2,
        plant::vr::F21,
        plant::vr::PAYLOAD_SCALE,
    ];
    let mut t = 0.0;
    let mut steps = 0;
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    unsafe {
        COUNTING.store(true, Ordering::SeqCst);
        for _ in 0..2000 {
            let mut y = [0.0; 2];
            let mut u = [0.0; 2];
            let mut other = [0.0; 6];
            assert_eq!(
                fmi2GetReal(p, y_vr.as_ptr(), 2, y.as_mut_ptr()),
                Fmi2Status::Ok
            );
            assert_eq!(
                fmi2SetReal(c, [ctrl::vr::Y1, ctrl::vr::Y2].as_ptr(), 2, y.as_ptr()),
                Fmi2Status::Ok
            );
            assert_eq!(
                fmi2GetReal(c, [ctrl::vr::U1, ctrl::vr::U2].as_ptr(), 2, u.as_mut_ptr()),
                Fmi2Status::Ok
            );
            assert_eq!(
                fmi2SetReal(p, [plant::vr::U1, plant::vr::U2].as_ptr(), 2, u.as_ptr()),
                Fmi2Status::Ok
            );
            fmi2GetReal(p, all_plant_outputs.as_ptr(), 6, other.as_mut_ptr());
            assert_eq!(fmi2DoStep(c, t, 0.001, 1), Fmi2Status::Ok);
            assert_eq!(fmi2DoStep(p, t, 0.001, 1), Fmi2Status::Ok);
            t += 0.001;
            steps += 1;
        }
        COUNTING.store(false, Ordering::SeqCst);
        fmi2FreeInstance(p);
        fmi2FreeInstance(c);
    }
    assert_eq!(steps, 2000);
    let allocations = ALLOCATIONS.load(Ordering::SeqCst) - before;
    assert_eq!(allocations, 0, "allocations on the success path");
}

#[test]
fn the_counter_sees_an_allocation() {
    // Negative control: the allocator really counts (an error path formats its message).
    let _serial = SERIAL.lock().unwrap();
    let p = instantiate(plant::GUID, &[]);
    unsafe {
        let before = ALLOCATIONS.load(Ordering::SeqCst);
        COUNTING.store(true, Ordering::SeqCst);
        let mut y = [0.0];
        let status = fmi2GetReal(p, [9999u32].as_ptr(), 1, y.as_mut_ptr());
        COUNTING.store(false, Ordering::SeqCst);
        assert_eq!(status, Fmi2Status::Error);
        assert!(ALLOCATIONS.load(Ordering::SeqCst) > before);
        fmi2FreeInstance(p);
    }
}
