//! `expander optimize` of the counterweight example of
//! `docs/design-studies.md` (one counterweight at 6000 rpm without steam,
//! the shaft bearing's peak moment over its mass and angle) with the
//! default exact gradients and with central differences. The optimisation
//! alone: the command's files add two plain revolutions (its figure).

#[path = "support/study.rs"]
mod study;

use criterion::{criterion_group, criterion_main, Criterion, SamplingMode};
use std::time::Duration;

fn bench(c: &mut Criterion) {
    let problem = study::counterweight_problem();
    // What each run costs, printed once beside criterion's times.
    for gradients in [study::Gradients::Exact, study::Gradients::Differences] {
        let o = study::optimise(&problem, gradients);
        println!(
            "counterweight, {gradients:?} gradients: {} iterations, {} revolutions, objective {:.6e} -> {:.3e} N m",
            o.history.len().saturating_sub(1),
            o.revolutions,
            o.objective_start,
            o.objective
        );
    }
    let mut g = c.benchmark_group("speed/optimize_counterweight");
    g.sample_size(10)
        .sampling_mode(SamplingMode::Flat)
        .warm_up_time(Duration::from_millis(1))
        .measurement_time(Duration::from_secs(30));
    g.bench_function("exact_gradients", |b| {
        b.iter(|| study::optimise(&problem, study::Gradients::Exact).revolutions)
    });
    g.bench_function("differences", |b| {
        b.iter(|| study::optimise(&problem, study::Gradients::Differences).revolutions)
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
