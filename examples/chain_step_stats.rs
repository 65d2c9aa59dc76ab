#[path = "../benches/support/chain.rs"]
mod chain;
use multibody::analysis::{inverse_dynamics_step, AssemblyOptions};
fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(1000);
    let model = chain::chain(n);
    let (cold, mut ws) = chain::ready(&model);
    let warm_steps: usize = std::env::args()
        .nth(3)
        .and_then(|s| s.parse().ok())
        .unwrap_or(0);
    let state0 = chain::warmed(&model, &cold, &mut ws, warm_steps);
    let opts = AssemblyOptions::default();
    let reps: usize = std::env::args()
        .nth(2)
        .and_then(|s| s.parse().ok())
        .unwrap_or(3);
    for _ in 0..reps {
        let s0 = ws.stats();
        let mut state = state0.clone();
        let t = state.time + 1e-3;
        let r = inverse_dynamics_step(&model, &mut state, &mut ws, t, &opts).unwrap();
        let s1 = ws.stats();
        println!(
            "iterations {} fact {} solves {} evals {} res {:.2e}",
            r.iterations,
            s1.factorizations - s0.factorizations,
            s1.solves - s0.solves,
            s1.evaluations - s0.evaluations,
            r.max_residual
        );
    }
}
