//! Constraints defined here, outside the crate, through the public trait
//! `multibody::Constraint` and the public primitives
//! (`multibody::joint::primitives`).
//!
//! 1. `Hinge` and `Socket` re-implement the revolute and the ball joint from
//!    the same primitives. A spatial slider-crank (revolute crank pin, ball
//!    crank-rod joint, universal, prismatic) built once with the built-in
//!    joints and once with these must give the same numbers to the last bit:
//!    the solver sees the same equations in the same order and does the same
//!    arithmetic, so any difference (a sign, a coefficient, a missing gamma
//!    term, another unwrapping of the driven angle) is a difference in how
//!    the solver treats a constraint from another crate. Compared at every
//!    step of a driven motion over 2.5 crank turns (inverse-dynamics steps:
//!    poses, velocities, accelerations, every multiplier, every reaction,
//!    the driver torque, the unwrapped crank angle) and over a free motion
//!    (`simulate`). A hinge with one wrong gamma sign must be caught by the
//!    same comparison.
//!
//! 2. `Lever`, one equation on three bodies: the x coordinate of a point on
//!    body C is the mean of those of points on A and B,
//!    `phi = e . (p_C - (p_A + p_B) / 2)`, `e` the world x axis. Its Jacobian
//!    blocks are `c_k [e, s_k x e]` with `c_C = 1`, `c_A = c_B = -1/2` (`s_k`
//!    the world arm of the point from body k's centre of mass), and
//!    `gamma = -e . sum_k c_k w_k x (w_k x s_k)`. Three sliders on prismatic
//!    joints along x: A driven, `X_A = X sin(W t)`; B and C free; gravity `g`
//!    along x. With `Lambda` the force the lever takes from C, the forces
//!    along x are `-Lambda` on C and `Lambda / 2` on A and on B (virtual work
//!    of the constraint zero: `Lambda/2 dX_A + Lambda/2 dX_B - Lambda dX_C = 0`
//!    whenever `dX_C = (dX_A + dX_B) / 2`). Newton for B and C with
//!    `X_C'' = (X_A'' + X_B'') / 2`:
//!    `m_B X_B'' = m_B g + Lambda / 2`, `m_C X_C'' = m_C g - Lambda`, so
//!    `Lambda = 2 m_B m_C (g - X_A'') / (m_C + 4 m_B)` and
//!    `X_B'' = g + Lambda / (2 m_B)`; the driver's force on A is
//!    `P_A = m_A (X_A'' - g) - Lambda / 2`. Integrated twice with
//!    `kappa = m_C / (m_C + 4 m_B)`:
//!    `X_B(t) = X_B0 + V_B0 t + (1 + kappa) g t^2 / 2 - kappa (X_A(t) - X_A0 - V_A0 t)`.
//!    The multiplier is the generalised force of the equation with the
//!    crate's sign (`force = -lambda * lin`): `lambda = Lambda`.
//!
//! Tolerances: the inverse-dynamics quantities are exact linear solves at
//! assembled states, compared to 1e-12 of their scale (round-off of a
//! system of condition ~10); the integrated trajectory of B to 1e-9 m
//! (Dormand-Prince at rtol 1e-11 over 0.5 s).

mod support;
use multibody::analysis::{
    inverse_dynamics, inverse_dynamics_over_time, simulate, FnTimes, InverseDynamicsOptions,
    InverseOverTimeOptions, Solution, Start, UniformTimes,
};
use multibody::joint::primitives::{dot1, point_along, twist_coordinate, world_axes};
use multibody::math::V3;
use multibody::output::Frame;
use multibody::{
    Body, BodyId, Constraint, ConstraintInput, ConstraintRows, Coordinate, CoordinateRow,
    DrivenCoordinate, Equation, Jac, MarkerId, Model, ModelBuilder, MotionProfile, MultibodyError,
    Real, Rot, State, Vec3, Workspace,
};
use slider_crank::{slider_crank_with, PinJoints, BUILT_IN};
use std::f64::consts::{FRAC_PI_2, TAU};
use std::sync::Arc;
use support::slider_crank;
use support::{dormand_prince, projected_start, solved_start};

// ---------------------------------------------------------------------------
// A revolute and a ball of our own
// ---------------------------------------------------------------------------

/// The methods of a `Constraint` that only name what it is and what it
/// joins: its kind, its markers and bodies (the fields `markers` and
/// `bodies`) and its equations.
macro_rules! constraint_names {
    ($kind:literal, $equations:expr) => {
        fn kind(&self) -> &'static str {
            $kind
        }
        fn markers(&self) -> &[MarkerId] {
            &self.markers
        }
        fn bodies(&self) -> &[BodyId] {
            &self.bodies
        }
        fn equations(&self) -> &[Equation] {
            &$equations
        }
    };
}

const HINGE_EQUATIONS: [Equation; 5] = [
    Equation::length("hinge: pins coincide along world x"),
    Equation::length("hinge: pins coincide along world y"),
    Equation::length("hinge: pins coincide along world z"),
    Equation::angle("hinge: axis of i perpendicular to x_j"),
    Equation::angle("hinge: axis of i perpendicular to y_j"),
];

const HINGE_COORDINATES: [Coordinate; 1] = [Coordinate::angle("rotation")];

/// A revolute joint: the marker origins coincide and z_i stays along z_j.
#[derive(Debug)]
struct Hinge {
    markers: [MarkerId; 2],
    bodies: [BodyId; 2],
    /// Flips the sign of gamma of the first equation (a deliberate bug).
    wrong_gamma_sign: bool,
}

impl Constraint for Hinge {
    constraint_names!("hinge", HINGE_EQUATIONS);
    fn evaluate<S: Real>(&self, input: &ConstraintInput<S>, rows: &mut ConstraintRows<S>) {
        let (mi, mj, need) = (&input.markers[0], &input.markers[1], input.need);
        for (row, e) in world_axes::<S>().iter().enumerate() {
            let mut r = point_along(e, mi, mj, need);
            if self.wrong_gamma_sign && row == 0 {
                r.gamma = -r.gamma;
            }
            rows.put(row, &r);
        }
        let (wi, wj) = (mi.body.omega_w, mj.body.omega_w);
        rows.put(3, &dot1(&mj.x_w(), &wj, &mi.z_w(), &wi, need));
        rows.put(4, &dot1(&mj.y_w(), &wj, &mi.z_w(), &wi, need));
    }
    fn coordinates(&self) -> &[Coordinate] {
        &HINGE_COORDINATES
    }
    fn coordinate<S: Real>(&self, input: &ConstraintInput<S>, _index: usize) -> CoordinateRow<S> {
        twist_coordinate(&input.markers[0], &input.markers[1])
    }
}

const SOCKET_EQUATIONS: [Equation; 3] = [
    Equation::length("socket: centres coincide along world x"),
    Equation::length("socket: centres coincide along world y"),
    Equation::length("socket: centres coincide along world z"),
];

/// A ball joint: the marker origins coincide.
#[derive(Debug)]
struct Socket {
    markers: [MarkerId; 2],
    bodies: [BodyId; 2],
}

impl Constraint for Socket {
    constraint_names!("socket", SOCKET_EQUATIONS);
    fn needs_marker_axes(&self) -> bool {
        false
    }
    fn evaluate<S: Real>(&self, input: &ConstraintInput<S>, rows: &mut ConstraintRows<S>) {
        let (mi, mj, need) = (&input.markers[0], &input.markers[1], input.need);
        for (row, e) in world_axes::<S>().iter().enumerate() {
            rows.put(row, &point_along(e, mi, mj, need));
        }
    }
}

/// Adds a [`Hinge`] named `name` on `markers` of `bodies`.
fn add_hinge(
    b: &mut ModelBuilder,
    name: &str,
    markers: [MarkerId; 2],
    bodies: [BodyId; 2],
    wrong_gamma_sign: bool,
) -> multibody::JointId {
    let hinge = Hinge {
        markers,
        bodies,
        wrong_gamma_sign,
    };
    b.add_constraint(name, hinge).unwrap()
}

const USER_PINS: PinJoints = PinJoints {
    revolute: |b, name, markers, bodies| add_hinge(b, name, markers, bodies, false),
    ball: |b, name, markers, bodies| b.add_constraint(name, Socket { markers, bodies }).unwrap(),
};

const BUGGY_PINS: PinJoints = PinJoints {
    revolute: |b, name, markers, bodies| add_hinge(b, name, markers, bodies, true),
    ball: USER_PINS.ball,
};

// ---------------------------------------------------------------------------
// The slider-crank, built-in against user joints
// ---------------------------------------------------------------------------

const CRANK: f64 = 0.08;
const ROD: f64 = 0.3;
const THETA0: f64 = 0.7;
const OMEGA: f64 = 40.0;
const G: f64 = 9.81;

/// The slider-crank of CRANK and ROD at THETA0 under gravity G along -y,
/// its pins made by `pins`.
fn slider_crank_of(pins: &PinJoints) -> slider_crank::SliderCrank {
    slider_crank_with(
        CRANK,
        ROD,
        THETA0,
        Vec3::new(0.0, -G, 0.0),
        Rot::identity(),
        pins,
    )
}

/// The slider-crank of `pins`, its crank pin "crank_pin" driven at OMEGA
/// (or held, without `drive`) by "motor".
fn driven(pins: &PinJoints, drive: bool) -> Model {
    let sc = slider_crank_of(pins);
    let mut b = sc.builder;
    // The crank's pin marker turns with the crank: the pin angle is THETA0
    // at the start.
    b.add_driver(
        "motor",
        sc.crank_pin,
        DrivenCoordinate::Rotation,
        MotionProfile::ConstantVelocity {
            initial: THETA0,
            rate: if drive { OMEGA } else { 0.0 },
        },
    )
    .unwrap();
    b.build().unwrap()
}

/// Every number a user reads from a solved state of [`driven`], in a fixed
/// order.
fn readings(sol: &Solution) -> Vec<f64> {
    let model = sol.model();
    let crank_pin = model.joint_by_name("crank_pin").unwrap();
    let motor = model.driver_by_name("motor").unwrap();
    let s = sol.state();
    let mut out = vec![s.time];
    for k in 0..s.position_w.len() {
        out.extend(s.position_w[k].iter());
        out.extend(s.rot_wb[k].coords.iter());
        out.extend(s.velocity_w[k].iter());
        out.extend(s.angular_velocity_b[k].iter());
        out.extend(s.acceleration_w[k].iter());
        out.extend(s.angular_acceleration_b[k].iter());
    }
    for j in model.joint_ids() {
        out.extend(sol.joint_multipliers(j).unwrap());
        for frame in [Frame::World, Frame::MarkerI, Frame::BodyJ] {
            let r = sol.joint_reaction(j, frame).unwrap();
            for v in [r.force_on_i, r.torque_on_i, r.force_on_j, r.torque_on_j] {
                out.extend(v.iter());
            }
            out.push(f64::from(u8::from(r.unique)));
        }
        let rel = sol.relative_motion(j).unwrap();
        out.extend(rel.velocity_w.iter());
        out.extend(rel.angular_velocity_w.iter());
    }
    out.push(sol.driver_effort(motor).unwrap());
    out.push(sol.coordinate(crank_pin, "rotation").unwrap());
    out
}

fn assert_bit_identical(what: &str, got: &[f64], want: &[f64]) {
    assert_eq!(got.len(), want.len(), "{what}: lengths");
    for (k, (g, w)) in got.iter().zip(want).enumerate() {
        assert!(
            g.to_bits() == w.to_bits(),
            "{what}: reading {k}: {g:e} (user joints) vs {w:e} (built-in)"
        );
    }
}

/// The readings of a driven motion over 2.5 crank turns, at each step.
fn driven_run(pins: &PinJoints) -> Vec<Vec<f64>> {
    let model = driven(pins, true);
    let mut state = State::initial(&model);
    let mut ws = Workspace::new(&model).unwrap();
    let steps = 150;
    let dt = 2.5 * TAU / OMEGA / steps as f64;
    let mut out = Vec::new();
    // The assembled start (k = 0), then `steps` steps.
    let times = UniformTimes {
        start: 0.0,
        step: dt,
        count: steps + 1,
    };
    let opts = InverseOverTimeOptions::default();
    inverse_dynamics_over_time(&model, &mut state, &mut ws, &opts, &times, |s| {
        out.push(readings(&s.solution()));
        Ok(())
    })
    .unwrap();
    // The driven angle, unwrapped: 2.5 turns = 5 pi.
    let crank_pin = model.joint_by_name("crank_pin").unwrap();
    let angle = multibody::output::coordinate(&model, &state, crank_pin, "rotation").unwrap();
    let want = THETA0 + 5.0 * std::f64::consts::PI;
    assert!((angle - want).abs() < 1e-9, "{angle} vs {want}");
    out
}

#[test]
fn user_revolute_and_ball_reproduce_the_built_ins_over_a_driven_motion() {
    let built_in = driven_run(&BUILT_IN);
    let user = driven_run(&USER_PINS);
    assert_eq!(built_in.len(), user.len());
    for (k, (u, b)) in user.iter().zip(&built_in).enumerate() {
        assert_bit_identical(&format!("step {k}"), u, b);
    }
    // The readings are not trivial: the driver torque varies over the turn.
    let torques: Vec<f64> = built_in.iter().map(|r| r[r.len() - 2]).collect();
    let range = torques.iter().fold(f64::MIN, |a, &b| a.max(b))
        - torques.iter().fold(f64::MAX, |a, &b| a.min(b));
    assert!(range > 1.0, "torque range {range} N m");
}

#[test]
fn a_wrong_gamma_sign_in_a_user_hinge_is_caught() {
    let built_in = driven_run(&BUILT_IN);
    let model = driven(&BUGGY_PINS, true);
    let (state, ws) = solved_start(&model);
    let sol = Solution::of(&model, &state, &ws).unwrap();
    let buggy = readings(&sol);
    let differs = buggy
        .iter()
        .zip(&built_in[0])
        .any(|(a, b)| (a - b).abs() > 1e-6 * b.abs().max(1.0));
    assert!(differs, "the comparison does not see a wrong gamma sign");
}

#[test]
fn user_revolute_and_ball_reproduce_the_built_ins_in_forward_dynamics() {
    let run = |pins: &PinJoints| -> Vec<Vec<f64>> {
        // No drive: the mechanism swings under gravity from its start.
        let sc = slider_crank_of(pins);
        let model = sc.builder.build().unwrap();
        let mut state = State::initial(&model);
        let mut ws = Workspace::new(&model).unwrap();
        let opts = dormand_prince(1e-9, 1e-9);
        let times: Vec<f64> = (0..=20).map(|k| 0.01 * k as f64).collect();
        let mut out = Vec::new();
        let report = simulate(&model, &mut state, &mut ws, &opts, &times, |sol, e| {
            let s = sol.state();
            let mut r = vec![s.time, e.kinetic, e.potential];
            for k in 0..s.position_w.len() {
                r.extend(s.position_w[k].iter());
                r.extend(s.angular_velocity_b[k].iter());
            }
            for j in sol.model().joint_ids() {
                r.extend(sol.joint_multipliers(j).unwrap());
            }
            r.push(sol.coordinate(sc.crank_pin, "rotation").unwrap());
            out.push(r);
            Ok(())
        })
        .unwrap();
        assert!(report.steps > 10);
        out
    };
    let built_in = run(&BUILT_IN);
    let user = run(&USER_PINS);
    assert_eq!(built_in.len(), 21);
    for (k, (u, b)) in user.iter().zip(&built_in).enumerate() {
        assert_bit_identical(&format!("output {k}"), u, b);
    }
    // It moved: the crank turned by more than a few degrees.
    let angle = built_in.last().unwrap().last().unwrap();
    assert!(angle.abs() > 0.05, "crank angle {angle}");
}

// ---------------------------------------------------------------------------
// A constraint on three bodies
// ---------------------------------------------------------------------------

const LEVER_EQUATIONS: [Equation; 1] = [Equation::length(
    "lever: x of C's point is the mean of A's and B's",
)];

/// `e . (p_C - (p_A + p_B) / 2) = 0` for points p (marker origins) on
/// bodies A, B, C and the world x axis e.
#[derive(Debug)]
struct Lever {
    /// The points on A, B, C.
    markers: [MarkerId; 3],
    bodies: [BodyId; 3],
}

/// The coefficients of the three points.
const LEVER_COEFFICIENTS: [f64; 3] = [-0.5, -0.5, 1.0];

impl Constraint for Lever {
    constraint_names!("lever", LEVER_EQUATIONS);
    fn needs_marker_axes(&self) -> bool {
        false
    }
    fn evaluate<S: Real>(&self, input: &ConstraintInput<S>, rows: &mut ConstraintRows<S>) {
        let e = world_axes::<S>()[0];
        let (mut phi, mut gamma) = (S::zero(), S::zero());
        for (k, (m, &c)) in input.markers.iter().zip(&LEVER_COEFFICIENTS).enumerate() {
            phi += e.dot(&m.point_w).scale(c);
            let w = m.body.omega_w;
            gamma -= e.dot(&w.cross(&w.cross(&m.arm_w))).scale(c);
            let lin_w: V3<S> = e * S::cst(c);
            rows.put_jac(
                0,
                k,
                Jac {
                    lin_w,
                    ang_w: m.arm_w.cross(&lin_w),
                },
            );
        }
        rows.put_phi(0, phi);
        rows.put_vel_rhs(0, S::zero());
        rows.put_gamma(0, gamma);
    }
}

const M_A: f64 = 1.5;
const M_B: f64 = 0.7;
const M_C: f64 = 2.2;
const G_X: f64 = -9.81;
const X_AMP: f64 = 0.05;
const W_A: f64 = 9.0;
const V_B0: f64 = 0.3;

struct LeverRig {
    model: Model,
    sliders: [BodyId; 3],
    lever: multibody::JointId,
    drive: multibody::DriverId,
}

/// Three sliders along world x at heights y = 0, 0.2, 0.4, the lever's
/// points off their centres of mass (arms along y and z), A driven.
fn lever_rig() -> LeverRig {
    let mut b = ModelBuilder::named("lever rig");
    b.gravity(Vec3::new(G_X, 0.0, 0.0));
    let along_x = Rot::from_axis_angle(&Vec3::y_axis(), FRAC_PI_2);
    let names = ["A", "B", "C"];
    let masses = [M_A, M_B, M_C];
    // X_C = (X_A + X_B) / 2 at the start; consistent velocities.
    let x0 = [0.0, 0.1, 0.05];
    let v0 = [X_AMP * W_A, V_B0, 0.5 * (X_AMP * W_A + V_B0)];
    let mut sliders = [BodyId::GROUND; 3];
    let mut points = Vec::new();
    let mut rails = Vec::new();
    for k in 0..3 {
        let y = 0.2 * k as f64;
        sliders[k] = b
            .add_body(
                Body::new(names[k], masses[k], [1e-3, 2e-3, 3e-3])
                    .at(Vec3::new(x0[k], y, 0.0), Rot::identity())
                    .moving(Vec3::new(v0[k], 0.0, 0.0), Vec3::zeros()),
            )
            .unwrap();
        let slide_m = b
            .add_marker(
                &format!("{}_slide", names[k]),
                sliders[k],
                Vec3::zeros(),
                along_x,
            )
            .unwrap();
        let rail = b
            .add_marker(
                &format!("{}_rail", names[k]),
                b.ground(),
                Vec3::new(0.0, y, 0.0),
                along_x,
            )
            .unwrap();
        rails.push(
            b.prismatic(&format!("{}_slide", names[k]), slide_m, rail)
                .unwrap(),
        );
        points.push(
            b.add_marker(
                &format!("{}_point", names[k]),
                sliders[k],
                Vec3::new(0.0, 0.03 * (k as f64 + 1.0), -0.02),
                Rot::identity(),
            )
            .unwrap(),
        );
    }
    let lever = b
        .add_constraint(
            "lever",
            Lever {
                markers: [points[0], points[1], points[2]],
                bodies: sliders,
            },
        )
        .unwrap();
    let drive = b
        .add_driver(
            "drive_A",
            rails[0],
            DrivenCoordinate::Translation,
            MotionProfile::Function(Arc::new(|t: f64| {
                let (s, c) = (W_A * t).sin_cos();
                [X_AMP * s, X_AMP * W_A * c, -X_AMP * W_A * W_A * s]
            })),
        )
        .unwrap();
    LeverRig {
        model: b.build().unwrap(),
        sliders,
        lever,
        drive,
    }
}

/// The lever's force `Lambda`, B's acceleration and the drive's force at
/// A's acceleration `xa_dd` (see the header).
fn lever_closed_form(xa_dd: f64) -> (f64, f64, f64) {
    let lambda = 2.0 * M_B * M_C * (G_X - xa_dd) / (M_C + 4.0 * M_B);
    let xb_dd = G_X + lambda / (2.0 * M_B);
    let drive = M_A * (xa_dd - G_X) - lambda / 2.0;
    (lambda, xb_dd, drive)
}

fn check_lever_solution(rig: &LeverRig, sol: &Solution) {
    let s = sol.state();
    let t = s.time;
    let xa_dd = -X_AMP * W_A * W_A * (W_A * t).sin();
    let (lambda, xb_dd, drive) = lever_closed_form(xa_dd);
    let f_scale = (M_A + M_B + M_C) * (G_X.abs() + X_AMP * W_A * W_A);
    let a_scale = G_X.abs() + X_AMP * W_A * W_A;
    let [a, bb, c] = rig.sliders.map(|k| s.acceleration_w[k.index()]);
    assert!((a.x - xa_dd).abs() < 1e-12 * a_scale, "t {t}: A {a:?}");
    assert!(
        (bb.x - xb_dd).abs() < 1e-12 * a_scale,
        "t {t}: B {bb:?} vs {xb_dd}"
    );
    assert!(
        (c.x - 0.5 * (xa_dd + xb_dd)).abs() < 1e-12 * a_scale,
        "t {t}: C {c:?}"
    );
    let lam = sol.joint_multipliers(rig.lever).unwrap();
    assert!(
        (lam[0] - lambda).abs() < 1e-12 * f_scale,
        "t {t}: {lam:?} vs {lambda}"
    );
    let wrenches = sol.constraint_wrenches(rig.lever).unwrap();
    assert_eq!(wrenches.len(), 3);
    let want = [0.5 * lambda, 0.5 * lambda, -lambda];
    for (k, w) in wrenches.iter().enumerate() {
        assert_eq!(w.body, rig.sliders[k]);
        let expected = Vec3::new(want[k], 0.0, 0.0);
        assert!(
            (w.force_w - expected).norm() < 1e-12 * f_scale,
            "t {t}: force on {k}: {:?} vs {expected:?}",
            w.force_w
        );
        // The force acts at the point: no torque about it.
        assert!(
            w.torque_w.norm() < 1e-12 * f_scale * 0.1,
            "{:?}",
            w.torque_w
        );
        let point = s
            .marker_point_w(
                sol.model(),
                sol.model().joint(rig.lever).unwrap().markers()[k],
            )
            .unwrap();
        assert!((w.point_w - point).norm() < 1e-15);
    }
    let p = sol.driver_effort(rig.drive).unwrap();
    assert!(
        (p - drive).abs() < 1e-12 * f_scale,
        "t {t}: drive {p} vs {drive}"
    );
}

#[test]
fn three_body_lever_against_its_closed_form() {
    let rig = lever_rig();
    // One equation on three bodies, no redundancy under the default policy.
    let (mut state, mut ws) = projected_start(&rig.model);
    let opts = InverseDynamicsOptions::default();
    let v = |k: usize| state.velocity_w[rig.sliders[k].index()].x;
    assert!(
        (v(1) - V_B0).abs() < 1e-14,
        "the start velocities were consistent"
    );
    let sol = inverse_dynamics(&rig.model, &mut state, &mut ws, &opts).unwrap();
    check_lever_solution(&rig, &sol);
    // A reaction "ON body i BY body j" does not exist for three bodies: an
    // error naming the joint, not a wrong number.
    let e = sol.joint_reaction(rig.lever, Frame::World).unwrap_err();
    assert!(
        matches!(e, MultibodyError::InvalidParameter { .. }),
        "{e:?}"
    );
    assert!(e.to_string().contains("lever"), "{e}");

    // Inverse-dynamics steps: the closed form holds at every state reached.
    let continued = InverseOverTimeOptions {
        start: Start::Step,
        ..Default::default()
    };
    let times = FnTimes {
        count: 40,
        time: |k| 0.01 * (k + 1) as f64,
    };
    inverse_dynamics_over_time(&rig.model, &mut state, &mut ws, &continued, &times, |s| {
        check_lever_solution(&rig, &s.solution());
        Ok(())
    })
    .unwrap();
}

#[test]
fn three_body_lever_trajectory_in_forward_dynamics() {
    let rig = lever_rig();
    let mut state = State::initial(&rig.model);
    let mut ws = Workspace::new(&rig.model).unwrap();
    let opts = dormand_prince(1e-11, 1e-11);
    let times: Vec<f64> = (0..=10).map(|k| 0.05 * k as f64).collect();
    let kappa = M_C / (M_C + 4.0 * M_B);
    let (xa0, va0, xb0) = (0.0, X_AMP * W_A, 0.1);
    let mut count = 0;
    simulate(&rig.model, &mut state, &mut ws, &opts, &times, |sol, _| {
        check_lever_solution(&rig, sol);
        let t = sol.time();
        let s = sol.state();
        let xa = X_AMP * (W_A * t).sin();
        let xb = xb0 + V_B0 * t + 0.5 * (1.0 + kappa) * G_X * t * t - kappa * (xa - xa0 - va0 * t);
        let got = s.position_w[rig.sliders[1].index()].x;
        assert!((got - xb).abs() < 1e-9, "t {t}: X_B {got} vs {xb}");
        count += 1;
        Ok(())
    })
    .unwrap();
    assert_eq!(count, times.len());
}
