//! The step predictor's past belongs to the state, not to the workspace.
//!
//! A body held at its centre of mass by a ball joint tumbles freely: no
//! equation touches its rotation, so its orientation and angular velocity
//! come from the step predictor alone (the Newton corrections and the
//! velocity projection move only the centre). Two such motions, tumbling at
//! different rates, stepped in turn with one workspace must give exactly what
//! each gives with a workspace of its own; with a predictor history kept in
//! the workspace, each would extrapolate from the other's accelerations.

use multibody::analysis::{
    inverse_dynamics, inverse_dynamics_step, project_velocities, AssemblyOptions,
    InverseDynamicsOptions,
};
use multibody::{Body, ModelBuilder, Rot, State, Vec3, Workspace};

#[test]
fn one_workspace_serves_two_motions_in_turn() {
    let mut b = ModelBuilder::new();
    let body = b
        .add_body(
            Body::new("top", 2.0, [0.01, 0.02, 0.03])
                .moving(Vec3::zeros(), Vec3::new(3.0, 0.2, 1.0)),
        )
        .unwrap();
    let centre = b
        .add_marker("centre", body, Vec3::zeros(), Rot::identity())
        .unwrap();
    let anchor = b
        .add_marker("anchor", b.ground(), Vec3::zeros(), Rot::identity())
        .unwrap();
    b.ball("hold", centre, anchor).unwrap();
    let model = b.build().unwrap();
    let k = body.moving().unwrap();

    let start = |w: Vec3| {
        let mut s = State::initial(&model);
        s.angular_velocity_b[k] = w;
        let mut ws = Workspace::new(&model).unwrap();
        project_velocities(&model, &mut s, &mut ws, &InverseDynamicsOptions::default()).unwrap();
        inverse_dynamics(&model, &mut s, &mut ws, &InverseDynamicsOptions::default()).unwrap();
        (s, ws)
    };
    let (mut alone_a, mut ws_a) = start(Vec3::new(3.0, 0.2, 1.0));
    let (mut alone_b, mut ws_b) = start(Vec3::new(-1.0, 4.0, 0.5));
    let (mut shared_a, mut shared_b) = (alone_a.clone(), alone_b.clone());
    let mut ws = Workspace::new(&model).unwrap();
    let opts = AssemblyOptions::default();
    let dt = 2e-3;
    let energy = |w: Vec3| 0.5 * (0.01 * w.x * w.x + 0.02 * w.y * w.y + 0.03 * w.z * w.z);
    let mut e_warm = 0.0;
    // Stepped by hand, not through the driver over time: the point is two
    // motions interleaved step by step in one workspace, which a run of
    // one motion at a time cannot do.
    for step in 1..=200 {
        let t = step as f64 * dt;
        inverse_dynamics_step(&model, &mut alone_a, &mut ws_a, t, &opts).unwrap();
        inverse_dynamics_step(&model, &mut alone_b, &mut ws_b, t, &opts).unwrap();
        inverse_dynamics_step(&model, &mut shared_a, &mut ws, t, &opts).unwrap();
        inverse_dynamics_step(&model, &mut shared_b, &mut ws, t, &opts).unwrap();
        for (alone, shared) in [(&alone_a, &shared_a), (&alone_b, &shared_b)] {
            let dw = (alone.angular_velocity_b[k] - shared.angular_velocity_b[k]).norm();
            let dr = (alone.rot_wb[k].inverse() * shared.rot_wb[k]).angle();
            assert!(
                dw <= 1e-13 && dr <= 1e-13,
                "step {step}: |dw| {dw:.2e}, rotation {dr:.2e}"
            );
        }
        if step == 10 {
            e_warm = energy(shared_a.angular_velocity_b[k]);
        }
    }
    // The two motions do differ, and each keeps its kinetic energy (a free
    // rotation). The first steps, with no past to fit, are of low order
    // (the very first is a second-order Taylor step, error ~ (w dt)^2); once
    // the history is full, the drift over the remaining 190 steps is that of
    // a sixth-order prediction.
    let w = |s: &State| s.angular_velocity_b[k];
    assert!((w(&shared_a) - w(&shared_b)).norm() > 1.0);
    let drift = (energy(w(&shared_a)) - e_warm).abs() / e_warm;
    assert!(
        drift < 1e-10,
        "relative energy drift with a full history {drift:.2e}"
    );
}
