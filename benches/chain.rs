//! A spatial chain of N bodies with ball joints hanging under gravity:
//! one inverse-dynamics step, the numeric factorisation alone, and the one-time
//! set-up (pattern, ordering, symbolic analysis), N = 10 .. 100 000.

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
        let (state0, mut ws) = chain::ready(&model);
        let dt = 1e-3;
        g.bench_with_input(BenchmarkId::new("setup", n), &n, |b, _| {
            b.iter(|| Workspace::new(&model).unwrap())
        });
        g.bench_with_input(BenchmarkId::new("factorize", n), &n, |b, _| {
            b.iter(|| ws.factorize_current().unwrap())
        });
        // Each sample steps from the same consistent state (the chain is not
        // driven, so a long series of steps would be a crude time integration).
        g.bench_with_input(BenchmarkId::new("inverse_dynamics_step", n), &n, |b, _| {
            b.iter_batched_ref(
                || state0.clone(),
                |state| {
                    let t = state.time + dt;
                    inverse_dynamics_step(&model, state, &mut ws, t, &opts).unwrap()
                },
                BatchSize::LargeInput,
            )
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
