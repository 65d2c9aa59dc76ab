//! Runs many constant-speed revolutions of the expander (for profiling).
fn main() {
    let mut p = expander::ExpanderParams::default();
    p.operation.filling_deg = Some(45.0);
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(50);
    let ex = expander::build_expander(
        &p,
        expander::ShaftDrive::ConstantSpeed {
            omega: p.omega_rad_s(),
        },
    )
    .unwrap();
    let ws = multibody::Workspace::new(&ex.model).unwrap();
    println!(
        "KKT dimension and stored lower-triangle entries: {:?}; total mass {} kg",
        ws.kkt_size(),
        ex.model.total_mass()
    );
    let t = std::time::Instant::now();
    for _ in 0..n {
        expander::run_revolution(&p, |_, _| {}).unwrap();
    }
    println!(
        "{:.1} us per step",
        t.elapsed().as_secs_f64() * 1e6 / (n as f64 * 360.0)
    );
}
