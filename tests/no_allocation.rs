//! The hot step allocates nothing: a counting global allocator around
//! inverse-dynamics steps of the expander (after the first step, through the
//! driver over time with its output reading a reaction), without
//! friction and with friction on every interface (the friction fixed
//! point), around implicit forward-dynamics steps, and around
//! inverse-dynamics steps each followed by a sensitivity step (one group of
//! a kinematic parameter, the time scale, and two of masses and gravity).
//! Only the stepping thread's allocations count (the test harness's own
//! threads may allocate at any time); the tests take turns.

// The library's test helpers, shared by path rather than copied.
#[path = "../crates/multibody/tests/support/mod.rs"]
mod support;
use support::double_pendulum;
#[path = "../benches/support/expander_case.rs"]
mod expander_case;

use expander::{build_expander, ExpanderParams, ShaftDrive};
use multibody::analysis::assemble;
use multibody::analysis::{
    inverse_dynamics_over_time, inverse_dynamics_step, sensitivity_step, simulate, AssemblyOptions,
    FnTimes, ForwardOptions, Integrator, InverseOverTimeOptions, NewtonMethod, Parameter, Seed,
    Sensitivity, Start,
};
use multibody::kkt::KktStrategy;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Mutex;

/// One counting test at a time (they share the counter).
static TURN: Mutex<()> = Mutex::new(());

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

/// The allocations this thread makes in `f`, counted.
fn allocations_in(f: impl FnOnce()) -> usize {
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    STEPPING.with(|s| s.set(true));
    COUNTING.store(true, Ordering::SeqCst);
    f();
    COUNTING.store(false, Ordering::SeqCst);
    // This thread's later allocations (the harness reporting the test's end,
    // while another test counts) are not this test's.
    STEPPING.with(|s| s.set(false));
    ALLOCATIONS.load(Ordering::SeqCst) - before
}

#[test]
fn expander_steps_do_not_allocate() {
    let _turn = TURN.lock().unwrap();
    let (ex, mut state, mut ws, dt) = expander_case::assembled(KktStrategy::default());
    let m = &ex.model;
    let opts = AssemblyOptions::default();
    inverse_dynamics_step(m, &mut state, &mut ws, dt, &opts).unwrap();
    // Through the driver over time, reading a reaction at every step (a
    // report with no dropped rows is copied without allocating).
    let continued = InverseOverTimeOptions {
        start: Start::Step,
        ..Default::default()
    };
    let times = FnTimes {
        count: 360,
        time: |k| (k + 2) as f64 * dt,
    };
    let mut brake = 0.0;
    let n = allocations_in(|| {
        inverse_dynamics_over_time(m, &mut state, &mut ws, &continued, &times, |s| {
            brake += s.solution().driver_effort(ex.brake.unwrap())?;
            Ok(())
        })
        .unwrap();
    });
    assert!(brake != 0.0, "the outputs were read");
    // The counter is able to count: a Vec allocates.
    let mut v: Vec<u64> = Vec::new();
    let counted = allocations_in(|| v = Vec::with_capacity(16));
    drop(v);
    assert!(counted > 0, "the counting allocator counts");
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
    // Sensitivity steps (in this test: the counter is global).
    let mut params = vec![Parameter {
        name: "time scale".into(),
        seeds: vec![Seed::TimeScale { rate: -1e-3 }],
    }];
    for (i, &piston) in ex.pistons.iter().enumerate() {
        params.push(Parameter {
            name: format!("piston {i} mass"),
            seeds: vec![Seed::BodyMass {
                body: piston,
                d: 1.0,
            }],
        });
    }
    for k in 0..4 {
        params.push(Parameter {
            name: format!("gravity {k}"),
            seeds: vec![Seed::Gravity {
                d_w: multibody::Vec3::new(0.0, 0.0, -1.0 - k as f64),
            }],
        });
    }
    let mut sens = Sensitivity::new(m, &params).unwrap();
    let t0 = state.time;
    inverse_dynamics_step(m, &mut state, &mut ws, t0 + dt, &opts).unwrap();
    sensitivity_step(m, &state, &mut ws, &mut sens).unwrap();
    let times = FnTimes {
        count: 36,
        time: |k| t0 + (k + 2) as f64 * dt,
    };
    let n = allocations_in(|| {
        inverse_dynamics_over_time(m, &mut state, &mut ws, &continued, &times, |s| {
            let (m, state, ws) = s.parts();
            sensitivity_step(m, state, ws, &mut sens)
        })
        .unwrap();
    });
    assert_eq!(n, 0, "{n} allocations in 36 steps with sensitivities");
    // The groups did something: gravity moves the reactions.
    assert!(sens.multipliers(5).iter().any(|x| *x != 0.0));
}

/// The expander with friction on every interface: the friction fixed point
/// (its Anderson buffers included) reuses the workspace's buffers.
#[test]
fn expander_steps_with_friction_do_not_allocate() {
    let _turn = TURN.lock().unwrap();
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
    let dt = std::f64::consts::TAU / omega / 360.0;
    let ex = build_expander(&p, ShaftDrive::ConstantSpeed { omega }).unwrap();
    let m = &ex.model;
    let mut state = multibody::State::initial(m);
    let mut ws = multibody::Workspace::new(m).unwrap();
    let opts = AssemblyOptions::default();
    assemble(m, &mut state, &mut ws, &opts).unwrap();
    inverse_dynamics_step(m, &mut state, &mut ws, dt, &opts).unwrap();
    let solves = ws.stats().solves;
    let continued = InverseOverTimeOptions {
        start: Start::Step,
        ..Default::default()
    };
    let times = FnTimes {
        count: 360,
        time: |k| (k + 2) as f64 * dt,
    };
    let n = allocations_in(|| {
        inverse_dynamics_over_time(m, &mut state, &mut ws, &continued, &times, |_| Ok(())).unwrap();
    });
    assert_eq!(n, 0, "{n} allocations in 360 steps with friction");
    println!(
        "with friction: {:.1} solves per step",
        (ws.stats().solves - solves) as f64 / 360.0
    );
}

/// The allocations of one implicit simulation of the double pendulum
/// (with a spring-damper, so that force-law tangents are formed) over
/// `steps` fixed steps, outputs at the start and the end.
fn implicit_run_allocations(steps: usize, newton: NewtonMethod) -> usize {
    let model = double_pendulum::double_pendulum_with_spring();
    let mut state = multibody::State::initial(&model);
    let mut ws = multibody::Workspace::new(&model).unwrap();
    let h = 1e-3;
    let opts = ForwardOptions {
        integrator: Integrator::GeneralizedAlpha {
            spectral_radius: 0.8,
            step: h,
            error_control: None,
            newton,
        },
        ..Default::default()
    };
    let times = [0.0, steps as f64 * h];
    let mut report = None;
    let n = allocations_in(|| {
        report = Some(simulate(&model, &mut state, &mut ws, &opts, &times, |_, _| Ok(())).unwrap());
    });
    assert_eq!(report.unwrap().steps, steps);
    n
}

/// A run of 200 implicit steps allocates exactly what a run of 20 does:
/// the set-up (pattern, symbolic factorisation, buffers) allocates, the
/// steps (iterations, tangent matrices, factorisations) do not.
#[test]
fn implicit_steps_do_not_allocate() {
    let _turn = TURN.lock().unwrap();
    for newton in [NewtonMethod::Full, NewtonMethod::Modified] {
        let short = implicit_run_allocations(20, newton);
        let long = implicit_run_allocations(200, newton);
        println!("{newton:?}: {short} allocations in 20 steps, {long} in 200");
        assert!(short > 0, "the set-up allocates");
        assert_eq!(long, short, "{newton:?}: the steps allocate");
    }
}
