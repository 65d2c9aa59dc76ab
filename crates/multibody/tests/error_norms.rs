//! The error control means the same at every model size: a local motion
//! embedded in a large model reaches the same error at the same tolerance.

mod support;
use multibody::analysis::LengthTolerance;
use multibody::analysis::{simulate, ForwardOptions, ForwardReport, Integrator};
use multibody::{Body, Rot, State, Vec3, Workspace};
use spring_block::spring_block;
use std::f64::consts::TAU;
use support::spring_block;

/// Oscillator frequency [rad/s] and amplitude [m].
const OMEGA: f64 = TAU;
const AMPLITUDE: f64 = 0.1;

/// The spring-loaded block (`support/spring_block.rs`, no damping, rest at
/// the origin, anchored 1 m below, no gravity): `u = A cos(omega t)`. With
/// it, `still` bodies at rest at other places, on which nothing acts. A
/// marker 0.5 m from the block's centre sets the model's length scale (the
/// largest marker arm), and with it the absolute tolerances, whatever the
/// number of bodies.
fn embedded_oscillator(still: usize) -> multibody::Model {
    let (mut b, block) = spring_block(OMEGA, 0.0, 0.0, AMPLITUDE, 1.0);
    b.add_marker("reach", block, Vec3::new(0.5, 0.0, 0.0), Rot::identity())
        .unwrap();
    for k in 0..still {
        let at = Vec3::new(1.0 + (k % 100) as f64, (k / 100) as f64, 0.0);
        b.add_body(Body::new(format!("still{k}"), 1.0, [0.01, 0.01, 0.01]).at(at, Rot::identity()))
            .unwrap();
    }
    b.build().unwrap()
}

/// The block's error after 1 s against `A cos(omega t)`, and the report.
fn error_after_one_second(still: usize, integrator: Integrator) -> (f64, ForwardReport) {
    let model = embedded_oscillator(still);
    let mut state = State::initial(&model);
    let mut ws = Workspace::new(&model).unwrap();
    let opts = ForwardOptions {
        integrator,
        ..Default::default()
    };
    let t_end = 1.0;
    let report = simulate(&model, &mut state, &mut ws, &opts, &[0.0, t_end], |_, _| {
        Ok(())
    })
    .unwrap();
    let exact = AMPLITUDE * (OMEGA * t_end).cos();
    ((state.position_w[0].z - exact).abs(), report)
}

/// The same oscillator among 99 and among 9999 bodies at rest, with
/// Dormand-Prince and with implicit generalized-alpha under error control
/// at the same tolerances: the final errors agree within 2x (the norm is
/// the largest over the bodies of each body's scaled error, so bodies that
/// do not move add nothing; a root mean square over all variables would
/// shrink by 10x from the small to the large model, and the error grow
/// with it), and so do the steps taken. The errors are the methods' own,
/// well above round-off (1e-6 to 1e-5 of the amplitude).
#[test]
fn a_local_motion_reaches_the_same_error_in_a_small_and_a_large_model() {
    let integrators = [
        (
            "Dormand-Prince",
            Integrator::DormandPrince {
                rtol: 1e-6,
                atol_length: LengthTolerance::Relative(1e-9),
                atol_angle: 1e-9,
                initial_step: 1e-3,
                min_step: 1e-12,
            },
        ),
        (
            "generalized-alpha",
            Integrator::generalized_alpha_adaptive(1e-5, 1e-3),
        ),
    ];
    for (name, integrator) in integrators {
        let (small, rs) = error_after_one_second(99, integrator);
        let (large, rl) = error_after_one_second(9_999, integrator);
        println!(
            "{name}: error {small:.3e} m in 100 bodies ({} steps), {large:.3e} m in 10 000 ({} steps)",
            rs.steps, rl.steps
        );
        assert!(
            small > 1e-9 * AMPLITUDE && large > 1e-9 * AMPLITUDE,
            "{small} {large}"
        );
        assert!(
            large < 2.0 * small && small < 2.0 * large,
            "{name}: {small} vs {large}"
        );
        let ratio = rl.steps as f64 / rs.steps as f64;
        assert!(
            ratio < 2.0 && ratio > 0.5,
            "{name}: steps {} vs {}",
            rs.steps,
            rl.steps
        );
    }
}
