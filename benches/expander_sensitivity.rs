//! The cost of exact sensitivities: one plain revolution of the paper's
//! expander (360 steps, filling 45 deg) against the same revolution with
//! the derivatives of every step record and figure of merit with respect to
//! 20 parameter paths (masses, inertias, geometry, operation and steam), as
//! the `sensitivity` command runs them (model data seeds, the sensitivity
//! step, the derivative records). Central differences would cost 40
//! revolutions; the target is at most 5.

#[path = "support/expander_case.rs"]
mod expander_case;

use criterion::{criterion_group, criterion_main, Criterion};
use expander::revolution::run_revolution_with;
use expander::study::sensitivity::run_revolution_sensitivities_with;
use expander::ExpanderParams;
use std::time::Duration;

fn bench(c: &mut Criterion) {
    let mut p = ExpanderParams::default();
    p.operation.filling_deg = Some(45.0);
    let paths: Vec<String> = expander_case::SENSITIVITY_PATHS
        .iter()
        .map(|s| s.to_string())
        .collect();
    let mut g = c.benchmark_group("expander_sensitivity");
    g.sample_size(10).measurement_time(Duration::from_secs(8));
    g.bench_function("plain_revolution_360_steps", |b| {
        b.iter(|| {
            run_revolution_with(&p, |_, _| Ok(()), |_, _| {})
                .unwrap()
                .brake_work_j
        })
    });
    g.bench_function("sensitivities_20_parameters_360_steps", |b| {
        b.iter(|| {
            run_revolution_sensitivities_with(&p, &paths, |_, _, _| Ok(()), |_, _| {})
                .unwrap()
                .figures
                .len()
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
