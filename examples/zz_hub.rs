use expander::{build_expander, ExpanderParams, ShaftDrive};
use multibody::analysis::*;
use multibody::{State, Workspace};
fn main() {
    for n in [5usize, 50, 100, 200, 500, 1000] {
        let mut p = ExpanderParams::default();
        p.geometry.piston_count = n;
        p.operation.filling_deg = Some(45.0);
        let omega = p.omega_rad_s();
        let ex = build_expander(&p, ShaftDrive::ConstantSpeed { omega }).unwrap();
        let m = &ex.model;
        let mut s = State::initial(m);
        let t0 = std::time::Instant::now();
        let mut ws = Workspace::new(m).unwrap();
        let opts = AssemblyOptions::default();
        assemble(m, &mut s, &mut ws, &opts).unwrap();
        let setup = t0.elapsed().as_secs_f64();
        let dt = std::f64::consts::TAU / omega / 360.0;
        for k in 1..=5 {
            inverse_dynamics_step(m, &mut s, &mut ws, k as f64 * dt, &opts).unwrap();
        }
        let st0 = ws.stats();
        let t0 = std::time::Instant::now();
        let steps = 36;
        for k in 6..6 + steps {
            inverse_dynamics_step(m, &mut s, &mut ws, k as f64 * dt, &opts).unwrap();
        }
        let per = t0.elapsed().as_secs_f64() / steps as f64;
        let nb = m.bodies().len();
        let st1 = ws.stats();
        println!(
            "  per step: fact {:.2} solves {:.2} evals {:.2}",
            (st1.factorizations - st0.factorizations) as f64 / steps as f64,
            (st1.solves - st0.solves) as f64 / steps as f64,
            (st1.evaluations - st0.evaluations) as f64 / steps as f64
        );
        println!("N {n}: bodies {nb}, setup {setup:.3} s, step {:.1} us, per body {:.3} us, nnz(L) {:?}, plain {}", per*1e6, per*1e6/nb as f64, ws.factor_nnz(), ws.uses_plain_order());
    }
}
