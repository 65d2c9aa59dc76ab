//! Times the spatial ball-joint chain for N = 10 .. 100 000 (set-up, bare
//! factorisation, one inverse-dynamics step) and prints one line per N.
#[path = "../benches/support/chain.rs"]
mod chain;

use multibody::analysis::{inverse_dynamics_step, AssemblyOptions};
use multibody::Workspace;
use std::time::Instant;

fn min_time(reps: usize, mut f: impl FnMut()) -> f64 {
    (0..reps)
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed().as_secs_f64()
        })
        .fold(f64::MAX, f64::min)
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let svg = args
        .iter()
        .position(|a| a == "--svg")
        .and_then(|i| args.get(i + 1))
        .cloned();
    let sizes: Vec<usize> = args.iter().filter_map(|s| s.parse().ok()).collect();
    let sizes = if sizes.is_empty() {
        vec![10, 100, 1_000, 10_000, 100_000]
    } else {
        sizes
    };
    println!("n,factor_nnz,setup_s,factorize_s,solve_s,evaluate_s,step_s,cold_step_s");
    let mut rows = Vec::new();
    for n in sizes {
        let model = chain::chain(n);
        let reps = (200_000 / n).clamp(3, 200);
        let setup = min_time(reps.min(20), || drop(Workspace::new(&model).unwrap()));
        let (cold, mut ws) = chain::ready(&model);
        let fact = min_time(reps, || multibody::bare::factorize(&mut ws).unwrap());
        let mut rhs = vec![1.0; ws.kkt_size().0];
        let solve = min_time(reps, || multibody::bare::solve(&mut ws, &mut rhs));
        let eval = min_time(reps, || {
            multibody::analysis::constraint_residual_norm(&model, &cold, &mut ws).unwrap();
        });
        let opts = AssemblyOptions::default();
        let warm = chain::warmed(&model, &cold, &mut ws, 4);
        let mut step_from = |start: &multibody::State| {
            let mut state = start.clone();
            min_time(reps, || {
                state.clone_from(start);
                let t = state.time + chain::STEP;
                inverse_dynamics_step(&model, &mut state, &mut ws, t, &opts).unwrap();
            })
        };
        let step = step_from(&warm);
        let cold_step = step_from(&cold);
        let nnz = ws.factor_nnz().unwrap_or(0);
        println!(
            "{n},{nnz},{setup:.6e},{fact:.6e},{solve:.6e},{eval:.6e},{step:.6e},{cold_step:.6e}"
        );
        rows.push((n as f64, setup, fact, step));
    }
    for w in rows.windows(2) {
        let e = |a: f64, b: f64| (b / a).ln() / (w[1].0 / w[0].0).ln();
        println!(
            "exponent {} -> {}: step {:.3}, factorize {:.3}",
            w[0].0,
            w[1].0,
            e(w[0].3, w[1].3),
            e(w[0].2, w[1].2)
        );
    }
    if let Some(path) = svg {
        use expander::report::plot::{render, Panel, Series};
        type Row = (f64, f64, f64, f64);
        let line = |label: &str, f: &dyn Fn(&Row) -> f64| Series {
            label: label.into(),
            points: rows.iter().map(|r| (r.0.log10(), f(r).log10())).collect(),
            shape: None,
        };
        let linear = Series {
            label: "slope 1 (through the first step)".into(),
            points: rows
                .iter()
                .map(|r| (r.0.log10(), (rows[0].3 * r.0 / rows[0].0).log10()))
                .collect(),
            shape: None,
        };
        let panel = Panel {
            title: "Spatial ball-joint chain, body-first sparse LDL^T".into(),
            x_label: "log10 N (bodies)".into(),
            y_label: "log10 time [s]".into(),
            series: vec![
                line(
                    "one inverse-dynamics step (with its predictor history)",
                    &|r| r.3,
                ),
                line("numeric factorisation", &|r| r.2),
                line("set-up (pattern, order, symbolic)", &|r| r.1),
                linear,
            ],
            equal_aspect: false,
        };
        let svg = render(
            "Scaling with the number of bodies",
            1,
            1,
            &[panel],
            900,
            650,
        )
        .unwrap();
        expander::report::files::write_atomic(std::path::Path::new(&path), svg.as_bytes()).unwrap();
    }
}
