//! A global allocator that counts the allocations of the threads that switch it on; each
//! no-alloc test binary installs it (`mod alloc_counter;`).

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;

pub static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    /// Counting is switched on per thread, so that the test harness's own threads never count.
    static COUNTING_HERE: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// Switches counting on or off for the calling thread.
pub struct Counter;
impl Counter {
    pub fn store(&self, on: bool, _: Ordering) {
        COUNTING_HERE.with(|c| c.set(on));
    }
    pub fn load(&self, _: Ordering) -> bool {
        COUNTING_HERE.with(|c| c.get())
    }
}
pub static COUNTING: Counter = Counter;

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

/// The tests of a binary share the counter: they run one at a time.
pub static SERIAL: std::sync::Mutex<()> = std::sync::Mutex::new(());

/// The allocations `f` makes on this thread.
pub fn allocations_of<T>(f: impl FnOnce() -> T) -> (T, usize) {
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    COUNTING.store(true, Ordering::SeqCst);
    let out = f();
    COUNTING.store(false, Ordering::SeqCst);
    (out, ALLOCATIONS.load(Ordering::SeqCst) - before)
}
