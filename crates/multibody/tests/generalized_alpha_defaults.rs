//! Generalized-alpha at its default options on the IFToMM A01 pendulum and
//! on a long chain in tension: the error falls with the step at the
//! method's order, spectral radius 1 is correct, and large coordinates do
//! not stall the Newton iterations.

use multibody::analysis::{
    constraint_residual_norm, simulate, ForwardOptions, ForwardReport, Integrator, NewtonMethod,
};
use multibody::{Model, State, Vec3, Workspace};

mod support;
use support::a01_pendulum::{pendulum, reference, G, LENGTH, MASS};

/// The bob's positions and energy balances at `times`, and the report.
fn run(
    model: &Model,
    integrator: Integrator,
    times: &[f64],
) -> multibody::Result<(Vec<Vec3>, Vec<f64>, ForwardReport)> {
    let mut state = State::initial(model);
    let mut ws = Workspace::new(model).unwrap();
    let opts = ForwardOptions {
        integrator,
        ..Default::default()
    };
    let (mut pos, mut balance) = (Vec::new(), Vec::new());
    let report = simulate(model, &mut state, &mut ws, &opts, times, |sol, e| {
        pos.push(sol.state().position_w[0]);
        balance.push(e.balance());
        Ok(())
    })?;
    Ok((pos, balance, report))
}

fn largest_error(got: &[Vec3], want: &[Vec3]) -> f64 {
    got.iter()
        .zip(want)
        .map(|(a, b)| (a - b).norm())
        .fold(0.0, f64::max)
}

/// The output times: `rows` equally spaced over [0, 10 s].
fn grid(rows: usize) -> Vec<f64> {
    (0..rows)
        .map(|k| 10.0 * k as f64 / (rows - 1) as f64)
        .collect()
}

/// Generalized-alpha at its defaults (`Integrator::generalized_alpha`:
/// spectral radius 0.8, modified Newton; `ForwardOptions::default()`) on
/// the pendulum for 10 s: the largest error of the bob's position over
/// 101 outputs falls 4x (3.5x to 4.5x) each time the step halves from
/// 2 ms to 0.5 ms (measured 5.09e-4, 1.27e-4, 3.18e-5 m), as for a
/// second-order method. (With iterations stopped at corrections of
/// 1e-10 m it did not fall: 3.2e-4, 1.7e-4, 2.6e-4 m.) The run's steps
/// and the state at its end do not depend on the outputs asked for: 11
/// and 801 rows give the same steps, iterations and final position (to
/// 1e-12 m), and the 801 rows, most between steps, are as close to the
/// reference as the method is (within 2e-4 m).
#[test]
fn the_pendulum_error_falls_fourfold_when_the_step_halves() {
    let model = pendulum();
    let times = grid(101);
    let want = reference(&times);
    let mut errors = Vec::new();
    for h in [2e-3, 1e-3, 5e-4] {
        let (got, _, report) = run(&model, Integrator::generalized_alpha(h), &times).unwrap();
        let e = largest_error(&got, &want);
        println!("h = {h:e} s: largest error {e:.3e} m, {report:?}");
        assert_eq!(report.rejected, 0, "{report:?}");
        errors.push(e);
    }
    for w in errors.windows(2) {
        let ratio = w[0] / w[1];
        assert!(
            (3.5..=4.5).contains(&ratio),
            "errors {errors:?}: ratio {ratio}"
        );
    }
    let (few, many) = (grid(11), grid(801));
    let (a, _, ra) = run(&model, Integrator::generalized_alpha(1e-3), &few).unwrap();
    let (b, _, rb) = run(&model, Integrator::generalized_alpha(1e-3), &many).unwrap();
    assert_eq!(ra.steps, rb.steps);
    assert_eq!(ra.newton_iterations, rb.newton_iterations);
    let gap = (a.last().unwrap() - b.last().unwrap()).norm();
    assert!(gap < 1e-12, "final positions {gap:e} m apart");
    let e = largest_error(&b, &reference(&many));
    println!("801 rows: largest error {e:.3e} m");
    assert!(e < 2e-4, "interpolated outputs off by {e} m");
}

/// Spectral radius 1 on the pendulum: undamped generalized-alpha is
/// unstable on the index-3 equations of a mechanism whose constraint
/// directions turn with it (Cardona and Geradin 1989): the energy grows
/// until the Newton iterations fail or the bob swings over its pivot. A
/// run either matches the reference (within 1e-2 m, its energy balance
/// within 1e-2 of m g L) or ends with an error; it never returns a wrong
/// motion. (Before, a 10 ms run "succeeded" with the bob 2 m from where
/// it should be and the balance 5e7 J off.)
#[test]
fn spectral_radius_one_is_correct_or_an_error() {
    let model = pendulum();
    // Outputs at 0.1 k s (the times of the run that used to succeed).
    let times: Vec<f64> = (0..=100).map(|k| 0.1 * k as f64).collect();
    let want = reference(&times);
    for h in [1e-3, 1e-2] {
        let integrator = Integrator::GeneralizedAlpha {
            spectral_radius: 1.0,
            step: h,
            error_control: None,
            newton: NewtonMethod::Modified,
        };
        match run(&model, integrator, &times) {
            Ok((got, balance, _)) => {
                let e = largest_error(&got, &want);
                let drift = balance
                    .iter()
                    .map(|b| (b - balance[0]).abs())
                    .fold(0.0, f64::max);
                println!("h = {h:e} s: error {e:.3e} m, balance drift {drift:.3e} J");
                assert!(e < 1e-2, "h = {h}: error {e} m");
                assert!(drift < 1e-2 * MASS * G * LENGTH, "h = {h}: drift {drift} J");
            }
            Err(err) => {
                let text = err.to_string();
                println!("h = {h:e} s: {text}");
                assert!(
                    text.contains("blew up") || text.contains("did not converge"),
                    "{text}"
                );
            }
        }
    }
}

/// The steel chain of 3 000 rods (300 m; the rocking mode near the top
/// at 1880 rad/s, 1.5 ms for RK4) runs 0.05 s in five fixed steps of
/// 10 ms at the defaults, none shortened or rejected, every joint closed
/// to 1e-9 m at the end; a fixed-step run may no longer shorten its step
/// silently, so any stalled iteration would fail this test.
#[test]
fn a_tensioned_steel_chain_keeps_its_ten_millisecond_steps() {
    let model = support::hanging_chain::steel_chain(3000);
    let mut state = State::initial(&model);
    let mut ws = Workspace::new(&model).unwrap();
    let opts = ForwardOptions {
        integrator: Integrator::generalized_alpha(0.01),
        ..Default::default()
    };
    let report = simulate(&model, &mut state, &mut ws, &opts, &[0.0, 0.05], |_, _| {
        Ok(())
    })
    .unwrap();
    let gap =
        constraint_residual_norm(&model, &state, &mut Workspace::new(&model).unwrap()).unwrap();
    println!("{report:?}, gap {gap:.2e} m");
    assert_eq!(report.steps, 5, "{report:?}");
    assert_eq!(report.rejected, 0, "{report:?}");
    assert!(report.min_step >= 0.01 * (1.0 - 1e-9), "{report:?}");
    assert!(gap < 1e-9, "joint gap {gap} m");
}
