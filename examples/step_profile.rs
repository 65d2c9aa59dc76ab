//! Runs the bare inverse-dynamics steps of many constant-speed revolutions of
//! the expander (no output), for profiling: prints the time per step, the
//! operation counts and the size of the factor.
#[path = "../benches/support/expander_case.rs"]
mod expander_case;

use multibody::analysis::{inverse_dynamics_step, AssemblyOptions};
use multibody::kkt::KktStrategy;

fn main() {
    let (ex, mut state, mut ws, dt) = expander_case::assembled(KktStrategy::default());
    let opts = AssemblyOptions::default();
    let revolutions: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(10);
    let start = std::time::Instant::now();
    for k in 1..=360 * revolutions {
        inverse_dynamics_step(&ex.model, &mut state, &mut ws, k as f64 * dt, &opts).unwrap();
    }
    let steps = (360 * revolutions) as f64;
    let s = ws.stats();
    println!(
        "{:.2} us per step; per step: {:.2} factorisations, {:.2} solves, {:.2} evaluations; nnz(L) = {:?}",
        start.elapsed().as_secs_f64() * 1e6 / steps,
        s.factorizations as f64 / steps,
        s.solves as f64 / steps,
        s.evaluations as f64 / steps,
        ws.factor_nnz()
    );
}
