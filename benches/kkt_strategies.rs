//! The KKT strategies side by side: refill + numeric factorisation + one solve
//! of the same matrix, on the expander and on spatial chains.

#[path = "support/bare_solve.rs"]
mod bare_solve;
#[path = "support/chain.rs"]
mod chain;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use expander::{build_expander, ExpanderParams, ShaftDrive};
use multibody::analysis::{assemble, AssemblyOptions};
use multibody::kkt::KktStrategy;
use multibody::{Model, State, Workspace};

fn factor_solve(
    c: &mut Criterion,
    group: &str,
    model: &Model,
    strategies: &[KktStrategy],
    label: usize,
) {
    let mut g = c.benchmark_group(group);
    if label >= 10_000 {
        g.sample_size(10);
    }
    for &s in strategies {
        let mut state = State::initial(model);
        let mut ws = Workspace::with_strategy(model, s).unwrap();
        assemble(model, &mut state, &mut ws, &AssemblyOptions::default()).unwrap();
        let values = multibody::bare::kkt_values(&ws);
        let mut rhs = vec![1.0; ws.kkt_size().0];
        g.bench_with_input(BenchmarkId::new(format!("{s:?}"), label), &label, |b, _| {
            b.iter(|| bare_solve::refill_factorize_solve(&mut ws, &values, &mut rhs))
        });
    }
    g.finish();
}

fn bench(c: &mut Criterion) {
    let all = [
        KktStrategy::SparseLdltBodyFirst,
        KktStrategy::SchurCholesky,
        KktStrategy::SparseLu,
        KktStrategy::DenseLu,
    ];
    let p = ExpanderParams::default();
    let ex = build_expander(
        &p,
        ShaftDrive::ConstantSpeed {
            omega: p.omega_rad_s(),
        },
    )
    .unwrap();
    factor_solve(c, "strategies/expander", &ex.model, &all, 12);
    for n in [10usize, 100, 1_000, 10_000] {
        let model = chain::chain(n);
        let s: &[KktStrategy] = if n <= 100 { &all } else { &all[..3] };
        factor_solve(c, "strategies/chain", &model, s, n);
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
