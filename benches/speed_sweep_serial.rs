//! `expander sweep` of 100 speeds x 9 fillings (900 revolutions of 360
//! steps) on one thread, through the library calls the command makes:
//! the cases taken by whichever thread is free, `sweep.csv` written row by
//! row by the calling thread, `sweep.json` and the figures, all into a
//! scratch directory. `speed_sweep` is the same on two threads.

#[path = "support/study.rs"]
mod study;

use criterion::{criterion_group, criterion_main, Criterion, SamplingMode};
use std::time::Duration;

fn bench(c: &mut Criterion) {
    let (base, design) = study::grid(&study::SWEEP_900);
    assert_eq!(design.case_count(), 900);
    let out = study::scratch("sweep900-serial");
    let mut g = c.benchmark_group("speed/sweep_900_cases");
    g.sample_size(10)
        .sampling_mode(SamplingMode::Flat)
        .warm_up_time(Duration::from_millis(1))
        .measurement_time(Duration::from_secs(100));
    g.bench_function("one_thread", |b| {
        b.iter(|| assert_eq!(study::sweep(&base, &design, 1, &out), 0))
    });
    g.finish();
    study::remove_scratch(&out);
}

criterion_group!(benches, bench);
criterion_main!(benches);
