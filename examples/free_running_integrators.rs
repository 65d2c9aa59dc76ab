//! The free-running expander with each integrator: processor time and the
//! error of every revolution's mean speed against Dormand-Prince at rtol
//! 1e-10, at the tolerances given (default 1e-5 1e-6 1e-7 1e-8): which
//! integrator is the faster at the accuracy the command runs at.
//!
//! `cargo run --release --example free_running_integrators -- [revolutions] [rtol ...]`

use expander::free_running::run_free;
use expander::params::{BrakeLaw, FreeRunningIntegrator};
use expander::ExpanderParams;
use std::time::Instant;

/// The processor time of this thread [s] (wall-clock time where missing).
fn thread_time() -> f64 {
    let mut t = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: clock_gettime writes one timespec through a valid pointer.
    if unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut t) } == 0 {
        t.tv_sec as f64 + 1e-9 * t.tv_nsec as f64
    } else {
        thread_local!(static START: Instant = Instant::now());
        START.with(|s| s.elapsed().as_secs_f64())
    }
}

fn main() {
    let mut args = std::env::args().skip(1);
    let revolutions: usize = args.next().and_then(|s| s.parse().ok()).unwrap_or(10);
    let mut rtols: Vec<f64> = args.filter_map(|s| s.parse().ok()).collect();
    if rtols.is_empty() {
        rtols = vec![1e-5, 1e-6, 1e-7, 1e-8];
    }
    let mut p = ExpanderParams::default();
    p.operation.filling_deg = Some(15.0);
    p.free_running.brake = BrakeLaw::Proportional {
        coefficient_nm_s: 0.3,
    };
    p.free_running.revolutions = revolutions;
    let speeds = |p: &ExpanderParams| -> (Vec<f64>, f64, usize) {
        let t0 = thread_time();
        let run = run_free(p, |_| Ok(()), |_, _| {}).expect("the free run");
        let t = thread_time() - t0;
        (
            run.revolutions.iter().map(|r| r.mean_speed_rpm).collect(),
            t,
            run.steps,
        )
    };
    let mut reference = p.clone();
    reference.free_running.rtol = 1e-10;
    let (exact, t_ref, _) = speeds(&reference);
    println!(
        "reference (Dormand-Prince, rtol 1e-10): {t_ref:.2} s; last mean speed {:.6} rpm",
        exact[exact.len() - 1]
    );
    println!("| integrator | rtol | processor time [s] | steps | largest mean-speed error [rpm] |");
    println!("|---|---|---|---|---|");
    for integrator in [
        FreeRunningIntegrator::DormandPrince,
        FreeRunningIntegrator::GeneralizedAlpha,
    ] {
        for &rtol in &rtols {
            let mut q = p.clone();
            q.free_running.rtol = rtol;
            q.free_running.integrator = integrator;
            let (s, t, steps) = speeds(&q);
            let err = s
                .iter()
                .zip(&exact)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            println!("| {integrator:?} | {rtol:.0e} | {t:.2} | {steps} | {err:.2e} |");
        }
    }
}
