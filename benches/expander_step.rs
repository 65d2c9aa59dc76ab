//! The expander: one inverse-dynamics step, one revolution of 360 steps, and
//! the bare linear algebra of that step (refill + numeric factorisation +
//! solve of the same matrix), with the default sparse LDL^T and with a dense LU
//! of the same KKT matrix.

#[path = "support/bare_solve.rs"]
mod bare_solve;
#[path = "support/expander_case.rs"]
mod expander_case;

use criterion::{criterion_group, criterion_main, BatchSize, Criterion};
use multibody::analysis::{
    inverse_dynamics_over_time, inverse_dynamics_step, AssemblyOptions, FnTimes,
    InverseOverTimeOptions, Start,
};
use multibody::kkt::KktStrategy;
use multibody::{State, Workspace};

fn setup(strategy: KktStrategy) -> (expander::Expander, State, Workspace, f64) {
    let (ex, mut state, mut ws, dt) = expander_case::assembled(strategy);
    inverse_dynamics_step(
        &ex.model,
        &mut state,
        &mut ws,
        dt,
        &AssemblyOptions::default(),
    )
    .unwrap();
    (ex, state, ws, dt)
}

fn bench(c: &mut Criterion) {
    let opts = AssemblyOptions::default();
    let continued = InverseOverTimeOptions {
        start: Start::Step,
        ..Default::default()
    };
    for (name, strategy) in [
        ("sparse_ldlt", KktStrategy::SparseLdltBodyFirst),
        ("dense_lu", KktStrategy::DenseLu),
    ] {
        let mut g = c.benchmark_group(format!("expander/{name}"));
        let (ex, state0, mut ws, dt) = setup(strategy);
        let m = &ex.model;
        // One step of a running revolution: each sample is the next step of
        // the motion (the expander is driven and periodic), so the predictor
        // and the chord iterations see what they see in a real run.
        let mut running = state0.clone();
        g.bench_function("inverse_dynamics_step", |b| {
            b.iter(|| {
                let t = running.time + dt;
                inverse_dynamics_step(m, &mut running, &mut ws, t, &opts)
                    .unwrap()
                    .time()
            })
        });
        let values = multibody::bare::kkt_values(&ws);
        let n = ws.kkt_size().0;
        let mut rhs = vec![1.0; n];
        g.bench_function("bare_refill_factorize_solve", |b| {
            b.iter(|| bare_solve::refill_factorize_solve(&mut ws, &values, &mut rhs))
        });
        g.sample_size(20);
        g.bench_function("revolution_360_steps", |b| {
            b.iter_batched_ref(
                || state0.clone(),
                |s| {
                    let t0 = s.time;
                    let times = FnTimes {
                        count: 360,
                        time: |k| t0 + (k + 1) as f64 * dt,
                    };
                    inverse_dynamics_over_time(m, s, &mut ws, &continued, &times, |_| Ok(()))
                        .unwrap();
                },
                BatchSize::SmallInput,
            )
        });
        g.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
