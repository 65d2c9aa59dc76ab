//! The inverse-dynamics driver over time: a driven planar slider-crank over a
//! revolution against the closed-form crank reaction and driving torque
//! (a planar Newton-Euler analysis done by hand, `support::planar_slider_crank`),
//! the times it visits against its rule, a stop from the output, and a run
//! continued from a solved state against the steps taken one by one.
//!
//! Tolerances: nothing is discretised (each time is assembled to 1e-12 and
//! the accelerations and reactions are exact linear solves), so the closed
//! forms hold to round-off amplified by a modest condition number: 1e-9 of
//! the natural scale, (sum m)(r w^2 + g) for forces, times L for torques.

mod support;
use multibody::analysis::{
    inverse_dynamics_over_time, inverse_dynamics_over_time_with_progress, inverse_dynamics_step,
    AssemblyOptions, InverseOverTimeOptions, OutputTimes, Start, UniformTimes,
};
use multibody::output::Frame;
use multibody::Workspace;
use multibody::{Body, DriverId, JointId, Model, ModelBuilder, MultibodyError, Rot, State, Vec3};
use planar_slider_crank::*;
use std::f64::consts::TAU;
use support::{close, close3, planar_slider_crank};

/// The slider-crank of `support::planar_slider_crank`, its bodies placed
/// roughly (in and out of the plane) so that the first assembly has work
/// to do; the crank pivot and the motor turning it.
fn slider_crank() -> (Model, JointId, DriverId) {
    let p = planar_newton_euler(THETA0);
    let mut b = ModelBuilder::new();
    b.gravity(Vec3::new(0.0, -G, 0.0));
    let rot_z = |a: f64| Rot::from_axis_angle(&Vec3::z_axis(), a);
    let e = Vec3::new(THETA0.cos(), THETA0.sin(), 0.0);
    let u = Vec3::new(p.beta[0].cos(), p.beta[0].sin(), 0.0);
    let crank = b
        .add_body(Body::new("crank", M1, J1).at(
            e * A_CG + Vec3::new(1e-3, -2e-3, 1e-3),
            rot_z(THETA0 + 0.01),
        ))
        .unwrap();
    let rod = b
        .add_body(Body::new("rod", M2, J2).at(
            v3(p.a) + B_CG * u + Vec3::new(-2e-3, 1e-3, -1e-3),
            rot_z(p.beta[0] - 0.01),
        ))
        .unwrap();
    let slider = b
        .add_body(Body::new("slider", M3, J3).at(v3(p.b) + v3(D_SLIDER), rot_z(0.005)))
        .unwrap();
    let [pivot, ..] = slider_crank_joints(&mut b, [crank, rod, slider], &DIMENSIONS);
    let motor = support::motor(&mut b, pivot, THETA0, OMEGA);
    (b.build().unwrap(), pivot, motor)
}

#[test]
fn a_revolution_of_the_slider_crank_gives_the_closed_form_crank_reaction_and_torque() {
    let (model, pivot, motor) = slider_crank();
    let mut state = State::initial(&model);
    let mut ws = Workspace::new(&model).unwrap();
    let steps = 72;
    let times = UniformTimes {
        start: 0.0,
        step: TAU / OMEGA / steps as f64,
        count: steps + 1,
    };
    let f_ref = (M1 + M2 + M3) * (R * OMEGA * OMEGA + G);
    let (tol_f, tol_t) = (1e-9 * f_ref, 1e-9 * f_ref * L);
    let mut seen = 0;
    let mut first_iterations = 0;
    let report = inverse_dynamics_over_time(
        &model,
        &mut state,
        &mut ws,
        &InverseOverTimeOptions::default(),
        &times,
        |s| {
            let sol = s.solution();
            let th = THETA0 + OMEGA * sol.time();
            let p = planar_newton_euler(th);
            let at = |what: &str| format!("time {}: {what}", s.index());
            let f = sol.joint_reaction(pivot, Frame::World)?;
            close3(at("F_O on crank"), f.force_on_i, v3(p.f_o), tol_f);
            close3(at("pivot torque"), f.torque_on_i, Vec3::zeros(), tol_t);
            close(
                at("crank torque"),
                sol.driver_effort(motor)?,
                p.torque,
                tol_t,
            );
            if s.index() == 0 {
                first_iterations = s.assembly().iterations;
            }
            seen += 1;
            Ok(())
        },
    )
    .unwrap();
    assert_eq!((report.solved, seen), (steps + 1, steps + 1));
    // The rough start took Newton corrections of a full assembly.
    assert!(first_iterations >= 2, "{first_iterations} corrections");
    assert!(report.iterations >= first_iterations);
    close("end time", state.time, TAU / OMEGA, 1e-15);
}

/// Times that are no grid (nor ascending by a constant): the run must
/// visit exactly these, in order, each once.
struct Irregular;

impl OutputTimes for Irregular {
    fn count(&self) -> usize {
        9
    }
    fn time(&self, k: usize) -> f64 {
        0.013 * (k * k) as f64 + 1e-3 * (k % 3) as f64
    }
}

#[test]
fn the_times_visited_are_exactly_those_of_the_rule() {
    let (model, ..) = slider_crank();
    let mut state = State::initial(&model);
    let mut ws = Workspace::new(&model).unwrap();
    let mut visited = Vec::new();
    let mut started_from = Vec::new();
    inverse_dynamics_over_time_with_progress(
        &model,
        &mut state,
        &mut ws,
        &InverseOverTimeOptions::default(),
        &Irregular,
        |s| {
            assert_eq!(s.time(), s.state().time);
            visited.push((s.index(), s.solution().time()));
            Ok(())
        },
        &mut |t| started_from.push(t),
    )
    .unwrap();
    let want: Vec<(usize, f64)> = (0..9).map(|k| (k, Irregular.time(k))).collect();
    assert_eq!(visited, want);
    // Progress before each solve, from the time reached (the initial state's 0 first).
    let mut from = vec![0.0];
    from.extend(want[..8].iter().map(|w| w.1));
    assert_eq!(started_from, from);
}

#[test]
fn an_error_of_the_output_stops_the_run_and_is_returned() {
    #[derive(Debug)]
    struct Enough(usize);
    impl std::fmt::Display for Enough {
        fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
            write!(f, "enough at output {}", self.0)
        }
    }
    impl std::error::Error for Enough {}

    let (model, ..) = slider_crank();
    let mut state = State::initial(&model);
    let mut ws = Workspace::new(&model).unwrap();
    let times = [0.0, 0.01, 0.02, 0.03, 0.04, 0.05];
    let mut calls = 0;
    let e = inverse_dynamics_over_time(
        &model,
        &mut state,
        &mut ws,
        &InverseOverTimeOptions::default(),
        &times,
        |s| {
            calls += 1;
            if s.index() == 3 {
                return Err(MultibodyError::Stopped(Box::new(Enough(s.index()))));
            }
            Ok(())
        },
    )
    .unwrap_err();
    assert_eq!(calls, 4, "no output after the one that stopped");
    assert_eq!(state.time, 0.03, "no step after the one that stopped");
    match e {
        MultibodyError::Stopped(v) => assert_eq!(v.downcast_ref::<Enough>().unwrap().0, 3),
        other => panic!("not the output's own error: {other}"),
    }
    // A solve that fails is returned as it is: a time that is not finite.
    let e = inverse_dynamics_over_time(
        &model,
        &mut state,
        &mut ws,
        &InverseOverTimeOptions {
            start: Start::Step,
            ..Default::default()
        },
        &[0.04, f64::NAN],
        |_| Ok(()),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("time 1 must be finite"), "{e}");
    assert_eq!(state.time, 0.04);
}

/// Continuing a solved state (`Start::Step`) takes the very steps of
/// [`inverse_dynamics_step`] called one by one: the same bits.
#[test]
fn a_continued_run_is_the_steps_taken_one_by_one() {
    let (model, pivot, _) = slider_crank();
    // Two solved starts alike (the start is deterministic).
    let (mut by_hand, mut ws_hand) = support::solved_start(&model);
    let (mut state, mut ws) = support::solved_start(&model);
    assert_eq!(state.position_w, by_hand.position_w);
    let times = UniformTimes {
        start: 0.005,
        step: 0.005,
        count: 40,
    };
    let mut want = Vec::new();
    // By hand on purpose: the single steps are what the driver is checked against.
    for k in 0..times.count {
        let sol = inverse_dynamics_step(
            &model,
            &mut by_hand,
            &mut ws_hand,
            times.time(k),
            &AssemblyOptions::default(),
        )
        .unwrap();
        want.push(sol.joint_reaction(pivot, Frame::World).unwrap().force_on_i);
    }
    let mut got = Vec::new();
    inverse_dynamics_over_time(
        &model,
        &mut state,
        &mut ws,
        &InverseOverTimeOptions {
            start: Start::Step,
            ..Default::default()
        },
        &times,
        |s| {
            got.push(s.solution().joint_reaction(pivot, Frame::World)?.force_on_i);
            Ok(())
        },
    )
    .unwrap();
    assert_eq!(got, want);
    assert_eq!(state.position_w, by_hand.position_w);
}
