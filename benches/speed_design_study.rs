//! The paper's design study as a user runs it, one command after the
//! other: `paper` (six revolutions with their records), the 33-case sweep
//! `--vary operation.speed_rpm=1000:6000:11 --vary
//! operation.filling_deg=15,45,90` (on two threads, its files written),
//! `sensitivity --rpm 6000` (the default paths) and the counterweight
//! optimisation of `docs/design-studies.md` with exact gradients; the
//! whole, and each part alone.

#[path = "support/study.rs"]
mod study;

use criterion::{criterion_group, criterion_main, Criterion, SamplingMode};
use std::time::Duration;

fn bench(c: &mut Criterion) {
    let (base, design) = study::grid(&study::SWEEP_33);
    assert_eq!(design.case_count(), 33);
    let problem = study::counterweight_problem();
    let out = study::scratch("sweep33");
    let mut g = c.benchmark_group("speed/design_study");
    g.sample_size(10)
        .sampling_mode(SamplingMode::Flat)
        .warm_up_time(Duration::from_millis(1))
        .measurement_time(Duration::from_secs(5));
    g.bench_function("paper", |b| b.iter(study::paper_revolutions));
    g.bench_function("sweep_33_cases", |b| {
        b.iter(|| assert_eq!(study::sweep(&base, &design, 2, &out), 0))
    });
    g.bench_function("sensitivity_6000rpm", |b| b.iter(study::sensitivity_6000));
    g.measurement_time(Duration::from_secs(50));
    g.bench_function("whole", |b| {
        b.iter(|| {
            study::paper_revolutions();
            assert_eq!(study::sweep(&base, &design, 2, &out), 0);
            study::sensitivity_6000();
            study::optimise(&problem, study::Gradients::Exact).revolutions
        })
    });
    g.finish();
    study::remove_scratch(&out);
}

criterion_group!(benches, bench);
criterion_main!(benches);
