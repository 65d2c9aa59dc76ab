//! The expander's inverse-dynamics step with its outputs, as
//! `examples/revolutions` runs it: one revolution of 360 steps at the
//! paper's default speed, filling 45 deg, with the per-revolution set-up
//! (model build, pattern, order, symbolic analysis, assembly) and every
//! step's records (each joint's reaction and relative motion, the lateral
//! forces, efforts and energies). A step is the median over 360.

use criterion::{criterion_group, criterion_main, Criterion};
use std::time::Duration;

fn bench(c: &mut Criterion) {
    let mut p = expander::ExpanderParams::default();
    p.operation.filling_deg = Some(45.0);
    let mut g = c.benchmark_group("speed/step_with_outputs");
    g.sample_size(20).measurement_time(Duration::from_secs(6));
    g.bench_function("revolution_360_steps_with_setup", |b| {
        b.iter(|| {
            expander::run_revolution(&p, |_, _| {})
                .expect("the revolution runs")
                .steps
                .len()
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
