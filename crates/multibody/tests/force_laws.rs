//! The built-in force laws (constant, harmonic and time-tabulated loads at a
//! marker, loads tabulated against a joint coordinate) against closed forms
//! of inverse dynamics on driven one-degree-of-freedom mechanisms.

use multibody::analysis::{
    applied_power, assemble, inverse_dynamics, project_velocities, AssemblyOptions,
    InverseDynamicsOptions,
};
use multibody::force::{
    ConstantLoad, CoordinateLoadAction, CoordinateTableLoad, HarmonicLoad, LoadFrame, TimeTableLoad,
};
use multibody::math::{Interpolation, Table};
use multibody::output::Frame;
use multibody::{
    Body, DrivenCoordinate, Model, ModelBuilder, MotionProfile, Rot, State, Vec3, Workspace,
};
use std::f64::consts::{FRAC_PI_2, PI, TAU};
use std::sync::Arc;

/// Assembles at time `t`, projects velocities and solves inverse dynamics
/// (the state is rebound at `t`, so that the drivers' turns start there).
fn solve_at(model: &Model, t: f64) -> (State, Workspace) {
    let mut state = State::initial(model);
    state.time = t;
    let mut state = state.rebind(model).unwrap();
    let mut ws = Workspace::new(model).unwrap();
    assemble(model, &mut state, &mut ws, &AssemblyOptions::default()).unwrap();
    let opts = InverseDynamicsOptions::default();
    project_velocities(model, &mut state, &mut ws, &opts).unwrap();
    inverse_dynamics(model, &mut state, &mut ws, &opts).unwrap();
    (state, ws)
}

/// A wheel on a revolute about world z through its centre of mass, driven at
/// constant speed omega, no gravity, loaded by a torque tabulated against
/// the revolute's angle (periodic, linear). Its angular acceleration is
/// zero, so the driver's torque on the wheel is minus the load: effort =
/// -T(theta), with T the straight line between the two table points around
/// theta (computed here by hand); the load is about the axis only, so the
/// bearing carries no moment about x or y and no force; its power is
/// T theta'.
#[test]
fn torque_tabulated_against_a_revolute_angle() {
    let omega = 2.0;
    let (xs, ys) = (
        vec![0.0, FRAC_PI_2, PI, 1.5 * PI, TAU],
        vec![1.0, 3.0, -2.0, 0.5, 1.0],
    );
    for t in [0.1, 0.5, 1.3, 2.9, 4.0] {
        let mut b = ModelBuilder::new();
        let wheel = b
            .add_body(Body::new("wheel", 3.0, [0.4, 0.4, 0.5]))
            .unwrap();
        let on_wheel = b
            .add_marker("on_wheel", wheel, Vec3::zeros(), Rot::identity())
            .unwrap();
        let axle = b
            .add_marker("axle", b.ground(), Vec3::zeros(), Rot::identity())
            .unwrap();
        let bearing = b.revolute("bearing", on_wheel, axle).unwrap();
        let motor = b
            .add_driver(
                "motor",
                bearing,
                DrivenCoordinate::Rotation,
                MotionProfile::ConstantVelocity {
                    initial: 0.0,
                    rate: omega,
                },
            )
            .unwrap();
        let table =
            Arc::new(Table::new(xs.clone(), ys.clone(), Interpolation::Linear, true).unwrap());
        let law = CoordinateTableLoad::new(
            b.joint_constraint(bearing).unwrap(),
            0,
            CoordinateLoadAction::AlongCoordinate,
            table,
        )
        .unwrap();
        b.add_force_law("load", law).unwrap();
        let model = b.build().unwrap();
        let (state, mut ws) = solve_at(&model, t);
        let theta = (omega * t).rem_euclid(TAU);
        let k = (theta / FRAC_PI_2).floor() as usize;
        let s = (theta - xs[k]) / FRAC_PI_2;
        let load = ys[k] + s * (ys[k + 1] - ys[k]);
        let sol = multibody::Solution::of(&model, &state, &ws).unwrap();
        let effort = sol.driver_effort(motor).unwrap();
        assert!((effort + load).abs() < 1e-9, "t {t}: {effort} vs {}", -load);
        let r = sol.joint_reaction(bearing, Frame::World).unwrap();
        assert!(r.force_on_i.norm() < 1e-9, "{:?}", r.force_on_i);
        assert!(r.torque_on_i.x.abs() < 1e-9 && r.torque_on_i.y.abs() < 1e-9);
        let power = applied_power(&model, &state, &mut ws).unwrap();
        assert!((power - load * omega).abs() < 1e-9, "{power}");
    }
}

/// A slider of mass m on a prismatic along world x, driven by a polynomial
/// x(t) = 0.1 + 0.2 t + 0.3 t^2, loaded at its marker by a force along world
/// -x tabulated against the slide's travel (a cubic spline through samples
/// of a line, which it reproduces exactly): f(x) = 50 + 400 x. Newton:
/// m x'' = F_driver - f(x), so the driver's force is m 0.6 + f(x(t)).
#[test]
fn force_tabulated_against_a_slider_travel() {
    let m = 2.5;
    let x_of = |t: f64| 0.1 + 0.2 * t + 0.3 * t * t;
    let xs: Vec<f64> = (0..8).map(|k| -0.5 + 0.5 * k as f64).collect();
    let ys: Vec<f64> = xs.iter().map(|x| 50.0 + 400.0 * x).collect();
    for t in [0.0, 0.7, 1.9] {
        let mut b = ModelBuilder::new();
        let slider = b
            .add_body(
                Body::new("slider", m, [0.01, 0.01, 0.01])
                    .at(Vec3::new(x_of(t), 0.0, 0.0), Rot::identity()),
            )
            .unwrap();
        let along_x = Rot::from_axis_angle(&Vec3::y_axis(), FRAC_PI_2);
        let on_slider = b
            .add_marker("on_slider", slider, Vec3::zeros(), along_x)
            .unwrap();
        let guide = b
            .add_marker("guide", b.ground(), Vec3::zeros(), along_x)
            .unwrap();
        let slide = b.prismatic("slide", on_slider, guide).unwrap();
        let push = b
            .add_driver(
                "push",
                slide,
                DrivenCoordinate::Translation,
                MotionProfile::Polynomial {
                    coefficients: vec![0.1, 0.2, 0.3],
                },
            )
            .unwrap();
        let table = Arc::new(
            Table::new(xs.clone(), ys.clone(), Interpolation::CubicSpline, false).unwrap(),
        );
        let law = CoordinateTableLoad::new(
            b.joint_constraint(slide).unwrap(),
            0,
            CoordinateLoadAction::AtMarker {
                marker: on_slider,
                frame: LoadFrame::World,
                force: Vec3::new(-1.0, 0.0, 0.0),
                torque: Vec3::zeros(),
            },
            table,
        )
        .unwrap();
        b.add_force_law("resistance", law).unwrap();
        let model = b.build().unwrap();
        let (state, ws) = solve_at(&model, t);
        let sol = multibody::Solution::of(&model, &state, &ws).unwrap();
        let expect = m * 0.6 + 50.0 + 400.0 * x_of(t);
        let effort = sol.driver_effort(push).unwrap();
        assert!(
            (effort - expect).abs() < 1e-8 * expect,
            "{effort} vs {expect}"
        );
    }
}

/// A body held still by a fixed joint to the ground at its centre of mass
/// carries three loads at a marker turned 90 deg about z (marker x = world
/// y): a constant force (1, 2, 3) N in marker components, a harmonic force
/// mean (0, 0, 5) + (0, 0, 2) sin(3 t + 0.5) N in world components, and a
/// tabulated torque (0, 0, 1) g(t) N m in world components with g linear
/// through (0, 0), (2, 4). At rest without gravity the fixed joint's
/// reaction on the body is minus their sum: force -(-2, 1, 3 + 5 + 2 sin(3 t + 0.5)),
/// torque -(0, 0, 2 t) plus the moment of the forces about the marker
/// (zero: the marker is at the joint point).
#[test]
fn constant_harmonic_and_tabulated_loads_at_a_marker() {
    for t in [0.3, 1.1] {
        let mut b = ModelBuilder::new();
        let body = b
            .add_body(Body::new("block", 1.0, [0.1, 0.1, 0.1]))
            .unwrap();
        let turned = Rot::from_axis_angle(&Vec3::z_axis(), FRAC_PI_2);
        let at = b
            .add_marker("load_point", body, Vec3::zeros(), turned)
            .unwrap();
        let base = b
            .add_marker("base", b.ground(), Vec3::zeros(), turned)
            .unwrap();
        let weld = b.fixed("weld", at, base).unwrap();
        b.add_force_law(
            "constant",
            ConstantLoad::new(
                at,
                LoadFrame::Marker,
                Vec3::new(1.0, 2.0, 3.0),
                Vec3::zeros(),
            ),
        )
        .unwrap();
        b.add_force_law(
            "shaker",
            HarmonicLoad::new(
                at,
                LoadFrame::World,
                (Vec3::new(0.0, 0.0, 5.0), Vec3::zeros()),
                (Vec3::new(0.0, 0.0, 2.0), Vec3::zeros()),
                3.0,
                0.5,
            ),
        )
        .unwrap();
        let ramp =
            Table::new(vec![0.0, 2.0], vec![0.0, 4.0], Interpolation::Linear, false).unwrap();
        b.add_force_law(
            "ramp",
            TimeTableLoad::new(
                at,
                LoadFrame::World,
                Vec3::zeros(),
                Vec3::new(0.0, 0.0, 1.0),
                Arc::new(ramp),
            ),
        )
        .unwrap();
        let model = b.build().unwrap();
        let (state, ws) = solve_at(&model, t);
        let sol = multibody::Solution::of(&model, &state, &ws).unwrap();
        let r = sol.joint_reaction(weld, Frame::World).unwrap();
        let applied = Vec3::new(-2.0, 1.0, 8.0 + 2.0 * (3.0 * t + 0.5).sin());
        assert!(
            (r.force_on_i + applied).norm() < 1e-12,
            "{:?}",
            r.force_on_i
        );
        assert!((r.torque_on_i + Vec3::new(0.0, 0.0, 2.0 * t)).norm() < 1e-12);
    }
}
