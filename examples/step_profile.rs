//! Runs the bare inverse-dynamics steps of many constant-speed revolutions of
//! the expander (no output), for profiling: prints the time per step, the
//! operation counts and the size of the factor.
use multibody::analysis::{assemble, inverse_dynamics_step, AssemblyOptions};

fn main() {
    let mut p = expander::ExpanderParams::default();
    p.operation.filling_deg = Some(45.0);
    let omega = p.omega_rad_s();
    let ex = expander::build_expander(&p, expander::ShaftDrive::ConstantSpeed { omega }).unwrap();
    let mut state = multibody::State::initial(&ex.model);
    let mut ws = multibody::Workspace::new(&ex.model).unwrap();
    let opts = AssemblyOptions::default();
    assemble(&ex.model, &mut state, &mut ws, &opts).unwrap();
    let dt = std::f64::consts::TAU / omega / 360.0;
    let revolutions: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(10);
    let start = std::time::Instant::now();
    for k in 1..=360 * revolutions {
        inverse_dynamics_step(&ex.model, &mut state, &mut ws, k as f64 * dt, &opts).unwrap();
    }
    let steps = (360 * revolutions) as f64;
    let s = ws.stats();
    println!(
        "{:.2} us per step; per step: {:.2} factorisations, {:.2} solves, {:.2} evaluations; nnz(L) = {:?}",
        start.elapsed().as_secs_f64() * 1e6 / steps,
        s.factorizations as f64 / steps,
        s.solves as f64 / steps,
        s.evaluations as f64 / steps,
        ws.factor_nnz()
    );
}
