//! Outputs do not bound the steps: every integrator takes its own steps
//! whatever the output times, and an output between steps is the method's
//! continuous extension (Dormand-Prince's of order 4, a cubic Hermite
//! interpolant for RK4 and generalized-alpha) projected onto the
//! constraints.

use multibody::analysis::{simulate, ForwardOptions, ForwardReport, Integrator, LengthTolerance};
use multibody::{Model, State, Vec3, Workspace};

mod support;
use support::a01_pendulum::{pendulum, reference};

/// The bob's positions at `times` and the report.
fn run(model: &Model, integrator: Integrator, times: &[f64]) -> (Vec<Vec3>, ForwardReport) {
    let mut state = State::initial(model);
    let mut ws = Workspace::new(model).unwrap();
    let opts = ForwardOptions {
        integrator,
        ..Default::default()
    };
    let mut pos = Vec::new();
    let report = simulate(model, &mut state, &mut ws, &opts, times, |sol, _| {
        pos.push(sol.state().position_w[0]);
        Ok(())
    })
    .unwrap();
    (pos, report)
}

fn dormand_prince(rtol: f64) -> Integrator {
    Integrator::DormandPrince {
        rtol,
        atol_length: LengthTolerance::Relative(1e-3 * rtol),
        atol_angle: 1e-3 * rtol,
        initial_step: 1e-4,
        min_step: 1e-12,
    }
}

/// `rows` output times equally spaced over [0, 10 s].
fn grid(rows: usize) -> Vec<f64> {
    (0..rows)
        .map(|k| 10.0 * k as f64 / (rows - 1) as f64)
        .collect()
}

fn largest_error(got: &[Vec3], want: &[Vec3]) -> f64 {
    got.iter()
        .zip(want)
        .map(|(a, b)| (a - b).norm())
        .fold(0.0, f64::max)
}

/// Dormand-Prince on the pendulum for 10 s at rtol 1e-6 and 1e-8, with
/// 1 001 and with 11 output rows: at each tolerance both take the same
/// steps and rejections (the report's counts), their rows at the 11
/// common times agree to 1e-9 m (the projection's tolerance, 1e-10 of
/// the length scale, with room for its chord iterations), the tighter
/// tolerance takes more steps, and every one of the 1 001 rows is within
/// 100 rtol m of the independent reference. (When output times bounded
/// the steps, 1 001 rows took the same 1 003 steps at both tolerances.)
#[test]
fn dormand_prince_takes_the_same_steps_whatever_the_outputs() {
    let model = pendulum();
    let (many, few) = (grid(1001), grid(11));
    let want = reference(&many);
    let mut steps = Vec::new();
    for rtol in [1e-6, 1e-8] {
        let (a, ra) = run(&model, dormand_prince(rtol), &many);
        let (b, rb) = run(&model, dormand_prince(rtol), &few);
        let e = largest_error(&a, &want);
        println!(
            "rtol {rtol:e}: {} / {} steps, {} / {} rejected, error over 1001 rows {e:.3e} m",
            ra.steps, rb.steps, ra.rejected, rb.rejected
        );
        assert_eq!(ra.steps, rb.steps);
        assert_eq!(ra.rejected, rb.rejected);
        for (k, pb) in b.iter().enumerate() {
            let gap = (a[100 * k] - pb).norm();
            assert!(
                gap < 1e-9,
                "rtol {rtol}: rows at t = {} s {gap:e} m apart",
                few[k]
            );
        }
        assert!(e < 100.0 * rtol, "rtol {rtol}: error {e} m");
        steps.push(ra.steps);
    }
    assert!(steps[1] > steps[0], "steps {steps:?}");
}

/// RK4 at 10 ms and generalized-alpha at 1 ms with outputs every 2.5 ms
/// over 10 s (three of four between steps): the steps are those of the
/// run with outputs only on the grid of steps, and the interpolated rows
/// are as close to the reference as the rows on the grid (within 1.5x
/// of the largest error there).
#[test]
fn fixed_step_outputs_between_steps_are_interpolated() {
    let model = pendulum();
    for (integrator, h) in [
        (Integrator::Rk4 { step: 1e-2 }, 1e-2_f64),
        (Integrator::generalized_alpha(1e-3), 1e-3),
    ] {
        let fine = grid(4001);
        let on_steps: Vec<f64> = (0..=(10.0 / h).round() as usize)
            .map(|k| k as f64 * h)
            .collect();
        let (a, ra) = run(&model, integrator, &fine);
        let (b, rb) = run(&model, integrator, &on_steps);
        assert_eq!(ra.steps, rb.steps);
        let e_fine = largest_error(&a, &reference(&fine));
        let e_steps = largest_error(&b, &reference(&on_steps));
        println!(
            "{integrator:?}: {} steps, error {e_fine:.3e} m between steps, {e_steps:.3e} m on them",
            ra.steps
        );
        assert!(e_fine <= 1.5 * e_steps, "{e_fine} vs {e_steps}");
    }
}
