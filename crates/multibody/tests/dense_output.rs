//! Outputs do not bound the steps: every integrator takes its own steps
//! whatever the output times, and an output between steps is the method's
//! continuous extension (Dormand-Prince's of order 4, a cubic Hermite
//! interpolant for RK4 and generalized-alpha) projected onto the
//! constraints.

use multibody::analysis::{simulate, ForwardOptions, ForwardReport, Integrator, LengthTolerance};
use multibody::math::frame_from_z_axis;
use multibody::{Body, Model, ModelBuilder, Rot, State, Vec3, Workspace};

/// The pendulum: a 1 m massless rod, a 1 kg bob (a sphere of radius
/// 1 cm: 2/5 m r^2 about its centre, so that the inertia is positive
/// definite), released from rest with the rod horizontal, g = 9.81 m/s^2.
const LENGTH: f64 = 1.0;
const MASS: f64 = 1.0;
const BOB_INERTIA: f64 = 0.4 * MASS * 0.01 * 0.01;
const G: f64 = 9.81;

fn pendulum() -> Model {
    let mut b = ModelBuilder::named("A01 pendulum");
    b.gravity(Vec3::new(0.0, 0.0, -G));
    let com = Vec3::new(LENGTH, 0.0, 0.0);
    let bob = b
        .add_body(Body::new("bob", MASS, [BOB_INERTIA; 3]).at(com, Rot::identity()))
        .unwrap();
    let axis = frame_from_z_axis(&Vec3::y());
    let mb = b.add_marker("bob_pivot", bob, -com, axis).unwrap();
    let mg = b
        .add_marker("ground_pivot", b.ground(), Vec3::zeros(), axis)
        .unwrap();
    b.revolute("pin", mb, mg).unwrap();
    b.build().unwrap()
}

/// The bob's position at `times`, from an independent integration of the
/// pendulum's minimal coordinate: theta (from the downward vertical, the
/// bob at (L sin theta, 0, -L cos theta)) with
/// theta'' = -m g L / (m L^2 + J) sin theta, classical Runge-Kutta at
/// 1e-5 s (its error, of order (1e-5 s)^4 times the motion's fourth
/// derivative, is far below the errors measured here).
fn reference(times: &[f64]) -> Vec<Vec3> {
    let k = MASS * G * LENGTH / (MASS * LENGTH * LENGTH + BOB_INERTIA);
    let f = |th: f64, om: f64| (om, -k * th.sin());
    let (mut t, mut th, mut om) = (0.0, std::f64::consts::FRAC_PI_2, 0.0);
    let mut out = Vec::new();
    for &t_out in times {
        while t_out - t > 1e-12 {
            let h = (t_out - t).min(1e-5);
            let (k1t, k1o) = f(th, om);
            let (k2t, k2o) = f(th + 0.5 * h * k1t, om + 0.5 * h * k1o);
            let (k3t, k3o) = f(th + 0.5 * h * k2t, om + 0.5 * h * k2o);
            let (k4t, k4o) = f(th + h * k3t, om + h * k3o);
            th += h / 6.0 * (k1t + 2.0 * k2t + 2.0 * k3t + k4t);
            om += h / 6.0 * (k1o + 2.0 * k2o + 2.0 * k3o + k4o);
            t += h;
        }
        out.push(Vec3::new(LENGTH * th.sin(), 0.0, -LENGTH * th.cos()));
    }
    out
}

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
