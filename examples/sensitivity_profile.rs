//! Runs plain revolutions and revolutions with the sensitivities with
//! respect to the bench's 20 paths (no output files), for profiling: prints
//! the time of each and their ratio. Arguments: steps per revolution (360),
//! and the paths, comma-separated (the bench's 20).
#[path = "../benches/support/expander_case.rs"]
mod expander_case;

use expander::revolution::run_revolution_with;
use expander::study::sensitivity::run_revolution_sensitivities_with;
use expander::ExpanderParams;
use std::time::Instant;

fn main() {
    let mut p = ExpanderParams::default();
    p.operation.filling_deg = Some(45.0);
    if let Some(k) = std::env::args().nth(1).and_then(|s| s.parse().ok()) {
        p.operation.steps_per_revolution = k;
    }
    let paths: Vec<String> = match std::env::args().nth(2) {
        Some(list) => list.split(',').map(String::from).collect(),
        None => expander_case::SENSITIVITY_PATHS
            .iter()
            .map(|s| s.to_string())
            .collect(),
    };
    let start = Instant::now();
    run_revolution_with(&p, |_, _| Ok(()), |_, _| {}).expect("plain revolution");
    let plain = start.elapsed().as_secs_f64();
    let start = Instant::now();
    run_revolution_sensitivities_with(&p, &paths, |_, _, _| Ok(()), |_, _| {})
        .expect("sensitivities");
    let sens = start.elapsed().as_secs_f64();
    println!(
        "plain {:.1} ms, sensitivities ({} paths) {:.1} ms, ratio {:.2}",
        plain * 1e3,
        paths.len(),
        sens * 1e3,
        sens / plain
    );
}
