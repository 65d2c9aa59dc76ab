//! The cost of exact sensitivities: one plain revolution of the paper's
//! expander (360 steps, filling 45 deg) against the same revolution with
//! the derivatives of every step record and figure of merit with respect to
//! 20 parameter paths (masses, inertias, geometry, operation and steam), as
//! the `sensitivity` command runs them (model data seeds, the sensitivity
//! step, the derivative records). Central differences would cost 40
//! revolutions; the target is at most 5.

use criterion::{criterion_group, criterion_main, Criterion};
use expander::revolution::run_revolution_with;
use expander::study::sensitivity::run_revolution_sensitivities_with;
use expander::ExpanderParams;
use std::time::Duration;

/// Twenty paths over every part of the parameter file.
const PATHS: [&str; 20] = [
    "bodies.shaft.mass_kg",
    "bodies.plate.mass_kg",
    "bodies.piston.mass_kg",
    "bodies.rod.mass_kg",
    "bodies.shaft.inertia_kgm2[2]",
    "bodies.plate.inertia_kgm2[2]",
    "bodies.piston.inertia_kgm2[2]",
    "bodies.rod.inertia_kgm2[2]",
    "geometry.tilt_deg",
    "geometry.rod_length_m",
    "geometry.plate_radius_m",
    "geometry.cylinder_radius_m",
    "geometry.rod_com_fraction",
    "geometry.pitch_radius_factor",
    "operation.speed_rpm",
    "operation.filling_deg",
    "operation.gravity_mps2",
    "steam.admission_pressure_pa",
    "steam.kappa",
    "steam.bore_m",
];

fn bench(c: &mut Criterion) {
    let mut p = ExpanderParams::default();
    p.operation.filling_deg = Some(45.0);
    let paths: Vec<String> = PATHS.iter().map(|s| s.to_string()).collect();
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
