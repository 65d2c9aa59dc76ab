//! The hot step allocates nothing: a counting global allocator around
//! inverse-dynamics steps of the expander (after the first step), without
//! friction and with friction on every interface (the friction fixed point). Only the
//! stepping thread's allocations count (the test harness's own threads may
//! allocate at any time).

#[path = "../benches/support/expander_case.rs"]
mod expander_case;

use expander::{build_expander, ExpanderParams, ShaftDrive};
use multibody::analysis::{assemble, inverse_dynamics_step, AssemblyOptions};
use multibody::kkt::KktStrategy;
use multibody::{State, Workspace};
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

/// Allocations of steps 2..362 of `model` (after the first step).
fn allocations_of_steps(
    model: &multibody::Model,
    state: &mut State,
    ws: &mut Workspace,
    dt: f64,
) -> usize {
    let opts = AssemblyOptions::default();
    inverse_dynamics_step(model, state, ws, dt, &opts).unwrap();
    STEPPING.with(|s| s.set(true));
    ALLOCATIONS.store(0, Ordering::SeqCst);
    COUNTING.store(true, Ordering::SeqCst);
    for k in 2..362 {
        inverse_dynamics_step(model, state, ws, k as f64 * dt, &opts).unwrap();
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
    n
}

#[test]
fn expander_steps_do_not_allocate() {
    let (ex, mut state, mut ws, dt) = expander_case::assembled(KktStrategy::default());
    let n = allocations_of_steps(&ex.model, &mut state, &mut ws, dt);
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

    // Friction on every interface: the fixed point reuses its buffers.
    let mut p = ExpanderParams::default();
    p.operation.filling_deg = Some(45.0);
    let t = &mut p.tribology;
    t.piston_cylinder.friction_coefficient = 0.05;
    t.rod_plate_ball.friction_coefficient = 0.05;
    t.rod_piston_ball.friction_coefficient = 0.05;
    t.shaft_bearing.friction_coefficient = 0.01;
    t.plate_bearing.friction_coefficient = 0.01;
    t.gear_mesh.friction_coefficient = 0.05;
    let omega = p.omega_rad_s();
    let ex = build_expander(&p, ShaftDrive::ConstantSpeed { omega }).unwrap();
    let mut state = State::initial(&ex.model);
    let mut ws = Workspace::new(&ex.model).unwrap();
    assemble(&ex.model, &mut state, &mut ws, &AssemblyOptions::default()).unwrap();
    let before = ws.stats().solves;
    let n = allocations_of_steps(&ex.model, &mut state, &mut ws, dt);
    assert_eq!(n, 0, "{n} allocations in 360 steps with friction");
    println!(
        "with friction: {:.1} solves per step",
        (ws.stats().solves - before) as f64 / 361.0
    );
}
