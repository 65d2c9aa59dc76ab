//! A hub with N arms (N = 10 .. 10 000): one inverse-dynamics step of the
//! running motion and the bare numeric factorisation. The equations of
//! every arm join the hub; the step must stay linear in N.

#[path = "support/hub.rs"]
mod hub;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use multibody::analysis::{
    inverse_dynamics_over_time, inverse_dynamics_step, AssemblyOptions, FnTimes,
    InverseOverTimeOptions, Start,
};

fn bench(c: &mut Criterion) {
    let opts = AssemblyOptions::default();
    let continued = InverseOverTimeOptions {
        start: Start::Step,
        ..Default::default()
    };
    let mut g = c.benchmark_group("hub");
    for n in [10usize, 100, 1_000, 10_000] {
        if n >= 1_000 {
            g.sample_size(10);
        }
        let model = hub::hub(n);
        let (mut state, mut ws) = hub::ready(&model);
        // Five steps into the motion, so that the predictor has its past.
        let warm_up = FnTimes {
            count: 5,
            time: |k| (k + 1) as f64 * hub::STEP,
        };
        inverse_dynamics_over_time(
            &model,
            &mut state,
            &mut ws,
            &continued,
            &warm_up,
            |_| Ok(()),
        )
        .unwrap();
        g.bench_with_input(BenchmarkId::new("factorize", n), &n, |b, _| {
            b.iter(|| multibody::bare::factorize(&mut ws).unwrap())
        });
        let mut k = 5;
        g.bench_with_input(BenchmarkId::new("inverse_dynamics_step", n), &n, |b, _| {
            b.iter(|| {
                k += 1;
                inverse_dynamics_step(&model, &mut state, &mut ws, k as f64 * hub::STEP, &opts)
                    .unwrap()
                    .time()
            })
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
