//! A spatial chain of N bodies with ball joints hanging under gravity:
//! one inverse-dynamics step (from a state with its predictor history, and
//! from a cold state without), the numeric factorisation alone, and the
//! one-time set-up (pattern, ordering, symbolic analysis), N = 10 .. 100 000.

#[path = "support/chain.rs"]
mod chain;

use criterion::{criterion_group, criterion_main, BatchSize, BenchmarkId, Criterion};
use multibody::analysis::{inverse_dynamics_step, AssemblyOptions};
use multibody::Workspace;

fn bench(c: &mut Criterion) {
    let opts = AssemblyOptions::default();
    let mut g = c.benchmark_group("chain");
    for n in [10usize, 100, 1_000, 10_000, 100_000] {
        if n >= 10_000 {
            g.sample_size(10);
        }
        let model = chain::chain(n);
        let (cold, mut ws) = chain::ready(&model);
        // A state four steps into the motion carries the past the step
        // predictor fits, as every step of a run but the first few does.
        let warm = chain::warmed(&model, &cold, &mut ws, 4);
        g.bench_with_input(BenchmarkId::new("setup", n), &n, |b, _| {
            b.iter(|| Workspace::new(&model).unwrap())
        });
        g.bench_with_input(BenchmarkId::new("factorize", n), &n, |b, _| {
            b.iter(|| multibody::bare::factorize(&mut ws).unwrap())
        });
        // Each sample steps from the same state (the chain is not driven, and
        // a long series of explicit predictor steps of a hanging chain is not
        // a stable integration), with and without that past.
        for (name, state0) in [
            ("inverse_dynamics_step", &warm),
            ("inverse_dynamics_step_cold", &cold),
        ] {
            g.bench_with_input(BenchmarkId::new(name, n), &n, |b, _| {
                b.iter_batched_ref(
                    || state0.clone(),
                    |state| {
                        let t = state.time + chain::STEP;
                        inverse_dynamics_step(&model, state, &mut ws, t, &opts)
                            .unwrap()
                            .time()
                    },
                    BatchSize::LargeInput,
                )
            });
        }
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
