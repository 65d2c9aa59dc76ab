//! Work against precision of every integrator on the tensioned hanging
//! chain (100 rods, 0.5 s) and the double pendulum (1 s), and the largest
//! stable step of each: first a table (the final position error against
//! Dormand-Prince at rtol 1e-12, the processor time of the run, the
//! largest step), all measured in this one run so that their ratios can be
//! read, then criterion timings of one setting of each integrator per
//! model. `INTEGRATOR_TABLE=0` skips the table.
//!
//! The table's times are the thread's processor time
//! (`CLOCK_THREAD_CPUTIME_ID`; wall-clock time where it is missing), the
//! shortest of five runs: on a shared machine the wall clock also counts
//! the other processes' turns.

#[path = "../crates/multibody/tests/support/double_pendulum.rs"]
mod double_pendulum;
#[path = "../crates/multibody/tests/support/hanging_chain.rs"]
mod hanging_chain;

use criterion::{BatchSize, Criterion};
use multibody::analysis::LengthTolerance;
use multibody::analysis::{simulate, ForwardOptions, ForwardReport, Integrator, NewtonMethod};
use multibody::{Model, State, Workspace};
use std::time::Instant;

/// A model to integrate, its duration [s] and its fixed steps to try [s].
struct Case {
    name: &'static str,
    model: Model,
    duration: f64,
    explicit_steps: Vec<f64>,
    implicit_steps: Vec<f64>,
}

fn cases() -> Vec<Case> {
    vec![
        Case {
            name: "tensioned chain, 100 rods, 0.5 s",
            model: hanging_chain::hanging_chain(100),
            duration: 0.5,
            explicit_steps: vec![8e-3, 4e-3, 2e-3, 1e-3],
            implicit_steps: vec![8e-2, 4e-2, 2e-2, 1e-2, 5e-3],
        },
        Case {
            name: "double pendulum, 1 s",
            model: double_pendulum::double_pendulum(),
            duration: 1.0,
            explicit_steps: vec![8e-3, 4e-3, 2e-3, 1e-3],
            implicit_steps: vec![8e-3, 4e-3, 2e-3, 1e-3, 5e-4],
        },
    ]
}

fn dormand_prince(rtol: f64) -> Integrator {
    Integrator::DormandPrince {
        rtol,
        atol_length: LengthTolerance::Relative(1e-2 * rtol),
        atol_angle: 1e-2 * rtol,
        initial_step: 1e-4,
        min_step: 1e-12,
    }
}

/// The outputs: ten per run, for the energy check.
fn times(duration: f64) -> Vec<f64> {
    (0..=10).map(|k| k as f64 * duration / 10.0).collect()
}

/// One run with ten outputs: the final state, the largest energy change and
/// the largest kinetic energy [J] over them, and the report; or the failure.
fn run(case: &Case, integrator: Integrator) -> multibody::Result<(State, f64, f64, ForwardReport)> {
    run_through(case, integrator, &times(case.duration))
}

/// [`run`] with the outputs `outputs`.
fn run_through(
    case: &Case,
    integrator: Integrator,
    outputs: &[f64],
) -> multibody::Result<(State, f64, f64, ForwardReport)> {
    let mut state = State::initial(&case.model);
    let mut ws = Workspace::new(&case.model).unwrap();
    let opts = ForwardOptions {
        integrator,
        ..Default::default()
    };
    let (mut e0, mut drift, mut kinetic) = (None, 0.0f64, 0.0f64);
    let report = simulate(&case.model, &mut state, &mut ws, &opts, outputs, |_, e| {
        let total = e.kinetic + e.potential - e.applied_work;
        let e0 = *e0.get_or_insert(total);
        drift = drift.max((total - e0).abs());
        kinetic = kinetic.max(e.kinetic);
        Ok(())
    })?;
    Ok((state, drift, kinetic, report))
}

/// The processor time this thread has used [s], if the system says.
fn thread_time() -> Option<f64> {
    let mut t = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: clock_gettime writes one timespec through a valid pointer.
    let ok = unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut t) } == 0;
    ok.then_some(t.tv_sec as f64 + 1e-9 * t.tv_nsec as f64)
}

/// The shortest time of five runs [s].
fn timed(case: &Case, integrator: Integrator) -> f64 {
    (0..5)
        .map(|_| {
            let (started, cpu) = (Instant::now(), thread_time());
            let _ = run(case, integrator);
            match (cpu, thread_time()) {
                (Some(a), Some(b)) => b - a,
                _ => started.elapsed().as_secs_f64(),
            }
        })
        .fold(f64::INFINITY, f64::min)
}

/// Largest distance between the bodies' final positions [m].
fn position_error(a: &State, b: &State) -> f64 {
    a.position_w
        .iter()
        .zip(&b.position_w)
        .map(|(x, y)| (x - y).norm())
        .fold(0.0, f64::max)
}

/// Whether a fixed step runs: the run completes and its energy, checked
/// after every step (outputs at the start and the end only, so that they
/// do not shorten the steps), moves by less than a tenth of `scale` (an
/// unstable one fails or grows it without bound).
fn stable(case: &Case, integrator: Integrator, scale: f64) -> bool {
    let mut state = State::initial(&case.model);
    let mut ws = Workspace::new(&case.model).unwrap();
    let opts = ForwardOptions {
        integrator,
        record_internal_steps: true,
        ..Default::default()
    };
    let (mut e0, mut drift) = (None, 0.0f64);
    let ran = simulate(
        &case.model,
        &mut state,
        &mut ws,
        &opts,
        &[0.0, case.duration],
        |_, e| {
            let total = e.kinetic + e.potential - e.applied_work;
            let e0 = *e0.get_or_insert(total);
            drift = drift.max((total - e0).abs());
            Ok(())
        },
    );
    ran.is_ok() && drift < 0.1 * scale
}

/// The largest fixed step of `make` that runs, by bisection (to 2 %)
/// between `low` (runs) and the duration; `None` if `low` does not run,
/// the duration itself if it does.
fn largest_stable(
    case: &Case,
    make: impl Fn(f64) -> Integrator,
    low: f64,
    scale: f64,
) -> Option<f64> {
    if !stable(case, make(low), scale) {
        return None;
    }
    let mut high = case.duration;
    if stable(case, make(high), scale) {
        return Some(high);
    }
    let mut low = low;
    while high / low > 1.02 {
        let mid = (low * high).sqrt();
        if stable(case, make(mid), scale) {
            low = mid;
        } else {
            high = mid;
        }
    }
    Some(low)
}

fn table() {
    println!("| model | integrator | setting | final position error [m] | processor time [ms] | steps | rejected | Newton iterations |");
    println!("|---|---|---|---|---|---|---|---|");
    let mut limits = Vec::new();
    for case in cases() {
        // The energy scale of the stability test: the largest kinetic
        // energy of the reference motion.
        let (reference, _, scale, _) = run(&case, dormand_prince(1e-12)).unwrap();
        let mut settings: Vec<(&str, String, Integrator)> = Vec::new();
        for &h in &case.explicit_steps {
            settings.push((
                "RK4",
                format!("h = {} ms", h * 1e3),
                Integrator::Rk4 { step: h },
            ));
        }
        for rtol in [1e-4, 1e-6, 1e-8, 1e-10] {
            settings.push((
                "Dormand-Prince",
                format!("rtol {rtol:.0e}"),
                dormand_prince(rtol),
            ));
        }
        for &h in &case.implicit_steps {
            settings.push((
                "generalized-alpha",
                format!("h = {} ms", h * 1e3),
                Integrator::generalized_alpha(h),
            ));
        }
        let h = case.implicit_steps[1];
        settings.push((
            "generalized-alpha, full Newton",
            format!("h = {} ms", h * 1e3),
            Integrator::GeneralizedAlpha {
                spectral_radius: 0.8,
                step: h,
                error_control: None,
                newton: NewtonMethod::Full,
            },
        ));
        for rtol in [1e-3, 1e-4, 1e-5, 1e-6] {
            settings.push((
                "generalized-alpha, error control",
                format!("rtol {rtol:.0e}"),
                Integrator::generalized_alpha_adaptive(rtol, 1e-4),
            ));
        }
        for (name, setting, integrator) in settings {
            match run(&case, integrator) {
                Ok((state, _, _, r)) => println!(
                    "| {} | {name} | {setting} | {:.2e} | {:.2} | {} | {} | {} |",
                    case.name,
                    position_error(&state, &reference),
                    1e3 * timed(&case, integrator),
                    r.steps,
                    r.rejected,
                    r.newton_iterations
                ),
                Err(e) => {
                    let why: String = e.to_string().chars().take(60).collect();
                    println!(
                        "| {} | {name} | {setting} | fails: {why}... | | | | |",
                        case.name
                    )
                }
            }
        }
        let rk4 = largest_stable(&case, |h| Integrator::Rk4 { step: h }, 1e-4, scale);
        let ga = largest_stable(&case, Integrator::generalized_alpha, 1e-4, scale);
        // The adaptive methods' largest step, outputs at the ends only.
        let loose = |integrator| {
            run_through(&case, integrator, &[0.0, case.duration])
                .map(|r| r.3.max_step)
                .ok()
        };
        limits.push((
            case.name,
            rk4,
            loose(dormand_prince(1e-3)),
            ga,
            loose(Integrator::generalized_alpha_adaptive(1e-2, 1e-4)),
        ));
    }
    println!();
    long_chain();
    println!();
    println!("| model | RK4, largest stable step | Dormand-Prince, largest step at rtol 1e-3 | generalized-alpha, largest stable step | generalized-alpha, largest step at rtol 1e-2 |");
    println!("|---|---|---|---|---|");
    let show = |h: Option<f64>| h.map_or("none".to_string(), |h| format!("{:.3} ms", 1e3 * h));
    for (name, rk4, dp, ga, gaa) in limits {
        println!(
            "| {name} | {} | {} | {} | {} |",
            show(rk4),
            show(dp),
            show(ga),
            show(gaa)
        );
    }
    println!();
}

/// The tensioned chain of 10 000 rods over 0.05 s: RK4 at its largest
/// stable step (found by bisection, to 2 %) against generalized-alpha at
/// ten times that step, processor time of one run and the final joint gap
/// (no reference solution at this size: Dormand-Prince at rtol 1e-12 would
/// take hours).
fn long_chain() {
    let case = Case {
        name: "tensioned chain, 10 000 rods, 0.05 s",
        model: hanging_chain::hanging_chain(10_000),
        duration: 0.05,
        explicit_steps: Vec::new(),
        implicit_steps: Vec::new(),
    };
    let kinetic = {
        let (_, _, k, _) = run_through(&case, Integrator::generalized_alpha(0.05), &[0.0]).unwrap();
        k
    };
    let rk4 = |h| Integrator::Rk4 { step: h };
    let mut low = 0.5 * hanging_chain::explicit_limit(10_000);
    let mut high = 2.0 * hanging_chain::explicit_limit(10_000);
    while high / low > 1.02 {
        let mid = (low * high).sqrt();
        if stable(&case, rk4(mid), kinetic) {
            low = mid;
        } else {
            high = mid;
        }
    }
    println!(
        "| {} | setting | processor time [s] | steps | final joint gap [m] |",
        case.name
    );
    println!("|---|---|---|---|---|");
    for (name, integrator) in [
        (
            format!("RK4, h = {:.3} ms (largest stable)", 1e3 * low),
            rk4(low),
        ),
        (
            format!("generalized-alpha, h = {:.2} ms", 1e4 * low),
            Integrator::generalized_alpha(10.0 * low),
        ),
    ] {
        let (started, cpu) = (Instant::now(), thread_time());
        let result = run_through(&case, integrator, &[0.0, case.duration]);
        let time = match (cpu, thread_time()) {
            (Some(a), Some(b)) => b - a,
            _ => started.elapsed().as_secs_f64(),
        };
        match result {
            Ok((state, _, _, r)) => println!(
                "| | {name} | {time:.2} | {} | {:.1e} |",
                r.steps,
                hanging_chain::joint_gap(&case.model, &state)
            ),
            Err(e) => println!("| | {name} | fails: {e} | | |"),
        }
    }
}

fn bench(c: &mut Criterion) {
    for case in cases() {
        let mut g = c.benchmark_group(format!("integrators/{}", case.name));
        g.sample_size(10);
        let settings = if case.name.starts_with("double") {
            [
                ("rk4_2ms", Integrator::Rk4 { step: 2e-3 }),
                ("dormand_prince_1e-8", dormand_prince(1e-8)),
                ("generalized_alpha_1ms", Integrator::generalized_alpha(1e-3)),
                (
                    "generalized_alpha_rtol_1e-5",
                    Integrator::generalized_alpha_adaptive(1e-5, 1e-4),
                ),
            ]
        } else {
            [
                ("rk4_4ms", Integrator::Rk4 { step: 4e-3 }),
                ("dormand_prince_1e-6", dormand_prince(1e-6)),
                (
                    "generalized_alpha_40ms",
                    Integrator::generalized_alpha(4e-2),
                ),
                (
                    "generalized_alpha_rtol_1e-4",
                    Integrator::generalized_alpha_adaptive(1e-4, 1e-4),
                ),
            ]
        };
        for (name, integrator) in settings {
            g.bench_function(name, |b| {
                b.iter_batched(
                    || (),
                    |_| run(&case, integrator).map(|r| r.3.steps).unwrap_or(0),
                    BatchSize::SmallInput,
                )
            });
        }
        g.finish();
    }
}

/// The 10 000-rod steel chain, 0.05 s in five generalized-alpha steps of
/// 10 ms at the defaults (RK4's largest stable step is about 0.9 ms):
/// checked once (five steps, none rejected, joint gaps below 1e-9 m),
/// then timed.
fn steel_chain_bench(c: &mut Criterion) {
    let case = Case {
        name: "steel chain, 10 000 rods, 0.05 s",
        model: hanging_chain::steel_chain(10_000),
        duration: 0.05,
        explicit_steps: Vec::new(),
        implicit_steps: Vec::new(),
    };
    let integrator = Integrator::generalized_alpha(0.01);
    let (state, _, _, report) = run_through(&case, integrator, &[0.0, 0.05])
        .unwrap_or_else(|e| panic!("{}: {e}", case.name));
    let gap = hanging_chain::joint_gap(&case.model, &state);
    println!("{}: {report:?}, joint gap {gap:.2e} m", case.name);
    assert!(
        report.steps == 5 && report.rejected == 0 && gap < 1e-9,
        "{}: {report:?}, gap {gap} m",
        case.name
    );
    let mut g = c.benchmark_group(format!("integrators/{}", case.name));
    g.sample_size(10);
    g.bench_function("generalized_alpha_10ms", |b| {
        b.iter_batched(
            || (),
            |_| {
                run_through(&case, integrator, &[0.0, 0.05])
                    .map(|r| r.3.steps)
                    .unwrap_or(0)
            },
            BatchSize::SmallInput,
        )
    });
    g.finish();
}

fn main() {
    if std::env::var("INTEGRATOR_TABLE").map_or(true, |v| v != "0") {
        table();
    }
    let mut c = Criterion::default().configure_from_args();
    bench(&mut c);
    steel_chain_bench(&mut c);
    c.final_summary();
}
