//! A simple (compound) pendulum against its closed forms: the rod tension
//! m g cos(theta) + m L w^2 and the full pivot reaction over a swing.

use multibody::analysis::{
    assemble, inverse_dynamics, project_velocities, AssemblyOptions, InverseDynamicsOptions,
    LengthTolerance,
};
use multibody::output::{relative_motion, Frame};
use multibody::{Rot, State, Vec3, Workspace};

mod support;

const M: f64 = 2.0;
const L: f64 = 0.8;
const J: f64 = 0.05; // about the centre of mass, all axes
const G: f64 = 9.81;

#[test]
fn pendulum_tension_and_reaction_over_a_swing() {
    let theta0: f64 = 1.2; // release angle from the downward vertical [rad]
    for k in 0..=12 {
        let theta = theta0 * (1.0 - k as f64 / 6.0); // from +theta0 through 0 to -theta0
                                                     // Angular speed from energy conservation after release at rest at theta0.
        let w = (2.0 * M * G * L * (theta.cos() - theta0.cos()) / (J + M * L * L))
            .max(0.0)
            .sqrt();
        let com = Vec3::new(L * theta.sin(), 0.0, -L * theta.cos());
        let tangent = Vec3::new(theta.cos(), 0.0, theta.sin()); // d com / d theta / L
                                                                // A rough start: the solver must pull it onto the circle.
        let rough = com * 1.03 + Vec3::new(0.01, 0.02, 0.0);
        let (model, body, pin) = support::pendulum(theta, (M, L, J, G), |b| {
            b.at(rough, Rot::from_scaled_axis(Vec3::new(0.0, 0.0, 0.05)))
                .moving(-w * L * tangent, Vec3::zeros())
        });
        let mut state = State::initial(&model);
        let mut ws = Workspace::new(&model).unwrap();
        let report = assemble(&model, &mut state, &mut ws, &AssemblyOptions::default()).unwrap();
        assert!(
            report.max_residual_over_tolerance <= 1.0,
            "converged to its tolerance"
        );
        project_velocities(
            &model,
            &mut state,
            &mut ws,
            &InverseDynamicsOptions::default(),
        )
        .unwrap();
        let sol = inverse_dynamics(
            &model,
            &mut state,
            &mut ws,
            &InverseDynamicsOptions::default(),
        )
        .unwrap();
        let state = sol.state();

        let x = state.position_w[0];
        let th = x.x.atan2(-x.z);
        assert!((x.norm() - L).abs() < 1e-12, "on the circle");
        let rate = relative_motion(&model, state, pin).unwrap().axial_rate;
        let omega = state.angular_velocity_w(body).unwrap().y;
        assert!((rate - omega).abs() < 1e-12);
        let u = x / L;
        let r = sol.joint_reaction(pin, Frame::World).unwrap();
        let tension = -r.force_on_i.dot(&u);
        let expected = M * G * th.cos() + M * L * omega * omega;
        assert!(
            (tension - expected).abs() < 1e-9 * expected.abs().max(1.0),
            "tension {tension} vs {expected}"
        );
        // Full reaction: F = m a - m g, with the closed-form angular acceleration.
        let th_dd = -M * G * L * th.sin() / (J + M * L * L);
        let et = Vec3::new(th.cos(), 0.0, th.sin());
        let a = -L * omega * omega * u + L * th_dd * et;
        let f_expected = M * a - M * Vec3::new(0.0, 0.0, -G);
        assert!(
            (r.force_on_i - f_expected).norm() < 1e-9 * f_expected.norm(),
            "{:?} vs {:?}",
            r.force_on_i,
            f_expected
        );
        // A revolute carries no torque about its axis; Newton's third law at the pivot.
        assert!(r.torque_on_i.y.abs() < 1e-9);
        assert!((r.force_on_i + r.force_on_j).norm() < 1e-9);
        assert!(
            (r.torque_on_i + r.torque_on_j + (r.point_i_w - r.point_j_w).cross(&r.force_on_i))
                .norm()
                < 1e-9
        );
        // The angular acceleration the solver found is the closed form.
        let alpha = state.rot_wb[0] * state.angular_acceleration_b[0];
        let th_dd_solver = -alpha.y; // theta increases with rotation about -y here
        assert!(
            (th_dd_solver - th_dd).abs() < 1e-9,
            "{th_dd_solver} vs {th_dd}"
        );
    }
}

/// A marker far out on the bob (a sensor point 10 m from its centre of
/// mass) lengthens the model's length scale from L to 10 m: a relative
/// length tolerance loosens with it, an absolute one stays the same length,
/// and the assembly meets it (the pivot, computed from the pose, within
/// 1e-12 m of the ground's).
#[test]
fn an_absolute_length_tolerance_does_not_move_with_the_markers() {
    let theta: f64 = 0.3;
    let com = Vec3::new(L * theta.sin(), 0.0, -L * theta.cos());
    let (plain, _, _) = support::pendulum(theta, (M, L, J, G), |b| b);
    let (mut b, body, _) =
        support::pendulum_builder(theta, (M, L, J, G), |b| b.at(com * 1.03, Rot::identity()));
    b.add_marker(
        "far_point",
        body,
        Vec3::new(10.0, 0.0, 0.0),
        Rot::identity(),
    )
    .unwrap();
    let long = b.build().unwrap();
    assert!((plain.length_scale() - L).abs() < 1e-15);
    assert!((long.length_scale() - 10.0).abs() < 1e-15);
    let relative = LengthTolerance::Relative(1e-11);
    let absolute = LengthTolerance::Absolute(1e-12);
    assert!(relative.in_model_units(&long) > 10.0 * relative.in_model_units(&plain));
    assert_eq!(absolute.in_model_units(&long), 1e-12);
    assert_eq!(absolute.in_model_units(&plain), 1e-12);

    let mut state = State::initial(&long);
    let mut ws = Workspace::new(&long).unwrap();
    let options = AssemblyOptions {
        length_tolerance: absolute,
        ..Default::default()
    };
    let report = assemble(&long, &mut state, &mut ws, &options).unwrap();
    assert!(report.max_residual_over_tolerance <= 1.0, "{report:?}");
    // The bob's pivot marker sits at -com from its centre of mass.
    let pivot = state.position_w[0] + state.rot_wb[0] * (-com);
    assert!(pivot.norm() <= 1e-12, "pivot {pivot:?} off the ground's");
}
