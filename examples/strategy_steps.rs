#[path = "../benches/support/chain.rs"]
mod chain;
use multibody::analysis::{assemble, inverse_dynamics_step, AssemblyOptions};
use multibody::kkt::KktStrategy;
use std::time::Instant;
fn main() {
    let opts = AssemblyOptions::default();
    for strategy in [KktStrategy::SparseLdltBodyFirst, KktStrategy::SchurCholesky] {
        let mut p = expander::ExpanderParams::default();
        p.operation.filling_deg = Some(45.0);
        let omega = p.omega_rad_s();
        let ex =
            expander::build_expander(&p, expander::ShaftDrive::ConstantSpeed { omega }).unwrap();
        let mut state = multibody::State::initial(&ex.model);
        let mut ws = multibody::Workspace::with_strategy(&ex.model, strategy).unwrap();
        assemble(&ex.model, &mut state, &mut ws, &opts).unwrap();
        let dt = std::f64::consts::TAU / omega / 360.0;
        let t0 = Instant::now();
        for k in 1..=3600 {
            inverse_dynamics_step(&ex.model, &mut state, &mut ws, k as f64 * dt, &opts).unwrap();
        }
        println!(
            "{strategy:?} expander {:.2} us/step",
            t0.elapsed().as_secs_f64() * 1e6 / 3600.0
        );
        for n in [1000usize, 10000, 100000] {
            let model = chain::chain(n);
            let mut state = multibody::State::initial(&model);
            let mut ws = multibody::Workspace::with_strategy(&model, strategy).unwrap();
            assemble(&model, &mut state, &mut ws, &opts).unwrap();
            multibody::analysis::project_velocities(&model, &mut state, &mut ws).unwrap();
            multibody::analysis::inverse_dynamics(&model, &mut state, &mut ws).unwrap();
            let warm = chain::warmed(&model, &state, &mut ws, 4);
            let reps = (100_000 / n).clamp(5, 50);
            let mut best = f64::MAX;
            let mut s = warm.clone();
            for _ in 0..reps {
                s.clone_from(&warm);
                let t = Instant::now();
                inverse_dynamics_step(&model, &mut s, &mut ws, warm.time + chain::STEP, &opts)
                    .unwrap();
                best = best.min(t.elapsed().as_secs_f64());
            }
            let mut bestf = f64::MAX;
            for _ in 0..reps {
                let t = Instant::now();
                ws.factorize_current().unwrap();
                bestf = bestf.min(t.elapsed().as_secs_f64());
            }
            println!(
                "{strategy:?} chain {n}: step {:.3} ms, factorize {:.3} ms",
                best * 1e3,
                bestf * 1e3
            );
        }
    }
}
