//! The hot step allocates nothing: a counting global allocator around
//! inverse-dynamics steps of the expander (after the first step). Only the
//! stepping thread's allocations count (the test harness's own threads may
//! allocate at any time).

#[path = "../benches/support/expander_case.rs"]
mod expander_case;

use multibody::analysis::{inverse_dynamics_step, AssemblyOptions};
use multibody::kkt::KktStrategy;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

struct Counting;
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);
static OTHER_THREADS: AtomicUsize = AtomicUsize::new(0);
static COUNTING: AtomicBool = AtomicBool::new(false);

thread_local! {
    /// Set on the thread whose allocations count.
    static STEPPING: Cell<bool> = const { Cell::new(false) };
}

fn count() {
    if COUNTING.load(Ordering::SeqCst) {
        if STEPPING.with(Cell::get) {
            ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        } else {
            OTHER_THREADS.fetch_add(1, Ordering::SeqCst);
        }
    }
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn expander_steps_do_not_allocate() {
    let (ex, mut state, mut ws, dt) = expander_case::assembled(KktStrategy::default());
    let m = &ex.model;
    let opts = AssemblyOptions::default();
    inverse_dynamics_step(m, &mut state, &mut ws, dt, &opts).unwrap();
    STEPPING.with(|s| s.set(true));
    COUNTING.store(true, Ordering::SeqCst);
    for k in 2..362 {
        inverse_dynamics_step(m, &mut state, &mut ws, k as f64 * dt, &opts).unwrap();
    }
    COUNTING.store(false, Ordering::SeqCst);
    let n = ALLOCATIONS.load(Ordering::SeqCst);
    // The counter is able to count: a Vec allocates.
    COUNTING.store(true, Ordering::SeqCst);
    let v: Vec<u64> = Vec::with_capacity(16);
    COUNTING.store(false, Ordering::SeqCst);
    drop(v);
    assert!(
        ALLOCATIONS.load(Ordering::SeqCst) > n,
        "the counting allocator counts"
    );
    assert_eq!(
        n,
        0,
        "{n} allocations in 360 steps ({} on other threads)",
        OTHER_THREADS.load(Ordering::SeqCst)
    );
    let s = ws.stats();
    println!(
        "stats after 362 steps: {s:?}; allocations on other threads meanwhile: {}",
        OTHER_THREADS.load(Ordering::SeqCst)
    );
}
