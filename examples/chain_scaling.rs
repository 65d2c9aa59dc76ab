//! Times the spatial ball-joint chain for N = 10 .. 100 000 (set-up, bare
//! factorisation, one inverse-dynamics step) and prints one line per N.
#[path = "../benches/support/chain.rs"]
mod chain;

use multibody::analysis::{inverse_dynamics_step, AssemblyOptions};
use multibody::Workspace;
use std::time::Instant;

fn min_time(reps: usize, mut f: impl FnMut()) -> f64 {
    (0..reps)
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed().as_secs_f64()
        })
        .fold(f64::MAX, f64::min)
}

fn main() {
    let sizes: Vec<usize> = std::env::args()
        .skip(1)
        .filter_map(|s| s.parse().ok())
        .collect();
    let sizes = if sizes.is_empty() {
        vec![10, 100, 1_000, 10_000, 100_000]
    } else {
        sizes
    };
    println!("n,setup_s,factorize_s,solve_s,evaluate_s,step_s");
    for n in sizes {
        let model = chain::chain(n);
        let reps = (200_000 / n).clamp(3, 200);
        let setup = min_time(reps.min(20), || drop(Workspace::new(&model).unwrap()));
        let (mut state, mut ws) = chain::ready(&model);
        let fact = min_time(reps, || ws.factorize_current().unwrap());
        let mut rhs = vec![1.0; ws.kkt_size().0];
        let solve = min_time(reps, || ws.solve_current(&mut rhs));
        let eval = min_time(reps, || {
            multibody::analysis::constraint_residual_norm(&model, &state, &mut ws);
        });
        let opts = AssemblyOptions::default();
        let step = min_time(reps, || {
            let t = state.time + 1e-3;
            inverse_dynamics_step(&model, &mut state, &mut ws, t, &opts).unwrap();
        });
        println!("{n},{setup:.6e},{fact:.6e},{solve:.6e},{eval:.6e},{step:.6e}");
    }
}
