//! Couplers: linear relations `sum_k c_k q_k = offset` between joint
//! coordinates, against closed forms. A coupler transmits efforts along the
//! coordinates it couples; by virtual work (the coupler does none:
//! `sum_k E_k dq_k = 0` whenever `sum_k c_k dq_k = 0`) its efforts are
//! `E_k = mu c_k` for one scalar mu.
//!
//! * Rack and pinion, `x - r theta = 0`: a pinion on a revolute about z,
//!   driven at constant angular acceleration alpha over several turns
//!   (`theta = theta0 + w0 t + alpha t^2 / 2`), a rack of mass m on a
//!   prismatic along x with an applied force P along x. Kinematics
//!   `x = r theta`, `x'' = r alpha`. The coupler's force on the rack is
//!   `F = m x'' - P` (Newton along x) and its torque on the pinion is
//!   `T = -r F` (virtual work, `dx = r dtheta`): the rack force is the
//!   pinion torque over r. The drive's torque is `tau = J alpha - T`.
//! * Screw, `x - lead theta / (2 pi) = 0` on one cylindrical joint: a nut
//!   on a vertical screw, its rotation driven at constant angular
//!   acceleration, gravity the axial load. It advances one lead per turn.
//!   The axial force on the nut is `F = m x'' - m g_z`, the torque
//!   `T = -(lead / 2 pi) F` (so `|F| = |T| 2 pi / lead`), the drive's
//!   `tau = J_z alpha - T`.
//! * Differential, `theta_a + theta_b - 2 theta_c = 0`, three coaxial
//!   bodies on revolutes to the ground (the row touches four bodies, the
//!   ground included): the carrier c driven at constant rate, torques
//!   `T_a`, `T_b` applied on the outputs. The coupler's torques are
//!   `Q, Q, -2 Q` on a, b, c (the effort split: each output gets half the
//!   carrier's, with the opposite sign) and nothing on the ground. With
//!   `alpha_a + alpha_b = 2 alpha_c = 0`:
//!   `J_a alpha_a = T_a + Q`, `J_b alpha_b = T_b + Q` give
//!   `Q = -(T_a J_b + T_b J_a) / (J_a + J_b)`; the carrier's drive takes
//!   `2 Q`. The outputs turn at constant angular accelerations:
//!   `theta_a = theta_a0 + w_a0 t + alpha_a t^2 / 2` over several turns.
//!
//! Errors: a coupler on a coordinate its joint does not have, or with a
//! wrong number of terms, or a zero coefficient, is an error naming the
//! coupler and the joint.
//!
//! Tolerances: inverse-dynamics steps are exact solves at assembled states
//! (1e-10 of the scale); the simulated differential is integrated at 1e-12
//! (1e-8).

mod support;
use multibody::analysis::{simulate, ForwardOptions, Solution};
use multibody::output::{coordinate, Frame};
use multibody::{
    Body, BodyId, CouplerTerm, DrivenCoordinate, DriverId, ForceElement, JointId, Model,
    ModelBuilder, MotionProfile, MultibodyError, Rot, State, Vec3, Workspace,
};
use std::f64::consts::{FRAC_PI_2, TAU};
use std::sync::Arc;
use support::{close, close3};
use support::{solved_start, tight_forward_options};

/// `theta = w0 t + alpha t^2 / 2` from `theta0`.
fn accelerating(theta0: f64, w0: f64, alpha: f64) -> MotionProfile {
    MotionProfile::Function(Arc::new(move |t: f64| {
        [theta0 + w0 * t + 0.5 * alpha * t * t, w0 + alpha * t, alpha]
    }))
}

/// The wrench the coupler puts on `body` (world, about its report point).
fn wrench_on(sol: &Solution, coupler: JointId, body: BodyId) -> (Vec3, Vec3) {
    let w = sol.constraint_wrenches(coupler).unwrap();
    let w = w
        .iter()
        .find(|w| w.body == body)
        .expect("the body is coupled");
    (w.force_w, w.torque_w)
}

// ---------------------------------------------------------------------------
// Rack and pinion
// ---------------------------------------------------------------------------

const PITCH_R: f64 = 0.05;
const RACK_M: f64 = 2.0;
const PINION_JZ: f64 = 4e-3;
const PUSH: f64 = -7.0;
const THETA0: f64 = 0.2;
const W0: f64 = 3.0;
const ALPHA: f64 = 4.0;

struct RackAndPinion {
    model: Model,
    pinion: BodyId,
    rack: BodyId,
    pinion_joint: JointId,
    rack_joint: JointId,
    coupler: JointId,
    drive: DriverId,
}

fn rack_and_pinion() -> RackAndPinion {
    let mut b = ModelBuilder::named("rack and pinion");
    let pinion = b
        .add_body(
            Body::new("pinion", 0.5, [3e-3, 3e-3, PINION_JZ])
                .at(Vec3::zeros(), Rot::from_axis_angle(&Vec3::z_axis(), THETA0))
                .moving(Vec3::zeros(), Vec3::new(0.0, 0.0, W0)),
        )
        .unwrap();
    let x0 = PITCH_R * THETA0;
    let rack = b
        .add_body(
            Body::new("rack", RACK_M, [1e-3, 2e-2, 2e-2])
                .at(Vec3::new(x0, -PITCH_R, 0.0), Rot::identity())
                .moving(Vec3::new(PITCH_R * W0, 0.0, 0.0), Vec3::zeros()),
        )
        .unwrap();
    let id = Rot::identity();
    let hub = b.add_marker("hub", pinion, Vec3::zeros(), id).unwrap();
    let axle = b.add_marker("axle", b.ground(), Vec3::zeros(), id).unwrap();
    let along_x = Rot::from_axis_angle(&Vec3::y_axis(), FRAC_PI_2);
    let rack_m = b
        .add_marker("rack_guide", rack, Vec3::zeros(), along_x)
        .unwrap();
    let way = b
        .add_marker("way", b.ground(), Vec3::new(0.0, -PITCH_R, 0.0), along_x)
        .unwrap();
    let tooth = b
        .add_marker("tooth", rack, Vec3::new(0.02, PITCH_R * 0.5, 0.0), id)
        .unwrap();
    let pinion_joint = b.revolute("pinion_bearing", hub, axle).unwrap();
    let rack_joint = b.prismatic("rack_way", rack_m, way).unwrap();
    let coupler = b
        .rack_and_pinion("mesh", rack_joint, pinion_joint, PITCH_R)
        .unwrap();
    b.add_force(
        "push",
        ForceElement::PointForce {
            marker: tooth,
            force_w: Arc::new(|_, _| Vec3::new(PUSH, 0.0, 0.0)),
        },
    )
    .unwrap();
    let drive = b
        .add_driver(
            "drive",
            pinion_joint,
            DrivenCoordinate::Rotation,
            accelerating(THETA0, W0, ALPHA),
        )
        .unwrap();
    RackAndPinion {
        model: b.build().unwrap(),
        pinion,
        rack,
        pinion_joint,
        rack_joint,
        coupler,
        drive,
    }
}

#[test]
fn rack_and_pinion_kinematics_and_efforts() {
    let m = rack_and_pinion();
    let (mut state, mut ws) = solved_start(&m.model);
    let f_scale = PUSH.abs() + RACK_M * PITCH_R * ALPHA;
    let mut last_theta = 0.0;
    support::step_loop_at(
        &m.model,
        &mut state,
        &mut ws,
        60,
        |k| 0.05 * k as f64,
        |k, state, ws| {
            let t = 0.05 * k as f64;
            let sol = Solution::of(&m.model, state, ws).unwrap();
            let theta = THETA0 + W0 * t + 0.5 * ALPHA * t * t;
            let s = sol.state();
            close(
                "pinion angle",
                sol.coordinate(m.pinion_joint, "rotation").unwrap(),
                theta,
                1e-10,
            );
            close(
                "rack travel",
                sol.coordinate(m.rack_joint, "translation").unwrap(),
                PITCH_R * theta,
                1e-10 * PITCH_R,
            );
            close(
                "rack x",
                s.position_w[m.rack.index()].x,
                PITCH_R * theta,
                1e-10 * PITCH_R,
            );
            close(
                "rack acceleration",
                s.acceleration_w[m.rack.index()].x,
                PITCH_R * ALPHA,
                1e-10 * PITCH_R * ALPHA,
            );
            let force = RACK_M * PITCH_R * ALPHA - PUSH;
            let torque = -PITCH_R * force;
            let (f, tq) = wrench_on(&sol, m.coupler, m.rack);
            close3("rack force", f, Vec3::new(force, 0.0, 0.0), 1e-10 * f_scale);
            close3(
                "no torque about the rack's guide",
                tq,
                Vec3::zeros(),
                1e-10 * f_scale * PITCH_R,
            );
            let (f, tq) = wrench_on(&sol, m.coupler, m.pinion);
            close3("no force on the pinion", f, Vec3::zeros(), 1e-10 * f_scale);
            close3(
                "pinion torque",
                tq,
                Vec3::new(0.0, 0.0, torque),
                1e-10 * f_scale * PITCH_R,
            );
            close(
                "drive torque",
                sol.driver_effort(m.drive).unwrap(),
                PINION_JZ * ALPHA - torque,
                1e-10 * f_scale * PITCH_R,
            );
            // The rack's guide carries nothing along x: the coupler does.
            let guide = sol.joint_reaction(m.rack_joint, Frame::World).unwrap();
            close(
                "guide force along x",
                guide.force_on_i.x,
                0.0,
                1e-10 * f_scale,
            );
            last_theta = theta;
        },
    );
    // Several turns: the coupler's angle is unwrapped too.
    assert!(last_theta > 4.0 * TAU, "{last_theta}");
}

// ---------------------------------------------------------------------------
// Screw
// ---------------------------------------------------------------------------

const LEAD: f64 = 0.01;
const NUT_M: f64 = 3.0;
const NUT_JZ: f64 = 6e-3;
const G: f64 = 9.81;

#[test]
fn screw_advances_one_lead_per_turn_and_converts_torque_to_thrust() {
    let (w0, alpha) = (5.0, -2.0);
    let mut b = ModelBuilder::named("screw");
    b.gravity(Vec3::new(0.0, 0.0, -G));
    let nut = b
        .add_body(Body::new("nut", NUT_M, [4e-3, 4e-3, NUT_JZ]).moving(
            Vec3::new(0.0, 0.0, LEAD * w0 / TAU),
            Vec3::new(0.0, 0.0, w0),
        ))
        .unwrap();
    let id = Rot::identity();
    let bore = b
        .add_marker("bore", nut, Vec3::new(0.0, 0.0, -0.01), id)
        .unwrap();
    let shaft = b
        .add_marker("shaft", b.ground(), Vec3::new(0.0, 0.0, -0.01), id)
        .unwrap();
    let thread = b.cylindrical("thread", bore, shaft).unwrap();
    let screw = b.screw("lead_screw", thread, LEAD).unwrap();
    let drive = b
        .add_driver(
            "turn",
            thread,
            DrivenCoordinate::Rotation,
            accelerating(0.0, w0, alpha),
        )
        .unwrap();
    let model = b.build().unwrap();
    let (mut state, mut ws) = solved_start(&model);
    let force = NUT_M * LEAD * alpha / TAU + NUT_M * G;
    let torque = -LEAD / TAU * force;
    assert!((force.abs() - torque.abs() * TAU / LEAD).abs() < 1e-12 * force.abs());
    support::step_loop_at(
        &model,
        &mut state,
        &mut ws,
        40,
        |k| 0.05 * k as f64,
        |k, state, ws| {
            let t = 0.05 * k as f64;
            let sol = Solution::of(&model, state, ws).unwrap();
            let theta = w0 * t + 0.5 * alpha * t * t;
            close(
                "rotation",
                sol.coordinate(thread, "rotation").unwrap(),
                theta,
                1e-10,
            );
            // One lead per turn.
            let x = sol.coordinate(thread, "translation").unwrap();
            close("advance", x, LEAD * theta / TAU, 1e-10 * LEAD);
            close(
                "nut height",
                sol.state().position_w[0].z,
                LEAD * theta / TAU,
                1e-10 * LEAD,
            );
            // A screw on one joint has two bodies: read it as a reaction.
            let r = sol.joint_reaction(screw, Frame::World).unwrap();
            let f_scale = NUT_M * G;
            close3(
                "thrust",
                r.force_on_i,
                Vec3::new(0.0, 0.0, force),
                1e-10 * f_scale,
            );
            close3(
                "screw torque",
                r.torque_on_i,
                Vec3::new(0.0, 0.0, torque),
                1e-10 * f_scale * LEAD,
            );
            close(
                "drive torque",
                sol.driver_effort(drive).unwrap(),
                NUT_JZ * alpha - torque,
                1e-10 * f_scale * LEAD,
            );
        },
    );
    // 2 s: w0 t + alpha t^2 / 2 = 6 rad, about one turn: one lead.
    let turns = coordinate(&model, &state, thread, "rotation").unwrap() / TAU;
    let advance = coordinate(&model, &state, thread, "translation").unwrap();
    close("advance per turn", advance / turns, LEAD, 1e-10 * LEAD);
}

// ---------------------------------------------------------------------------
// Differential
// ---------------------------------------------------------------------------

const J_A: f64 = 2e-3;
const J_B: f64 = 5e-3;
const J_C: f64 = 1e-2;
const T_A: f64 = 0.3;
const T_B: f64 = -0.1;
const W_C: f64 = 5.0;
const W_A0: f64 = 4.0;
const TH_C0: f64 = 0.3;
const TH_A0: f64 = -0.5;

struct Differential {
    model: Model,
    outputs: [BodyId; 2],
    carrier: BodyId,
    joints: [JointId; 3],
    coupler: JointId,
    drive: DriverId,
}

fn differential() -> Differential {
    let mut b = ModelBuilder::named("differential");
    let th = [TH_A0, 2.0 * TH_C0 - TH_A0, TH_C0];
    let w = [W_A0, 2.0 * W_C - W_A0, W_C];
    let names = ["output_a", "output_b", "carrier"];
    let jz = [J_A, J_B, J_C];
    let mut bodies = [BodyId::GROUND; 3];
    let mut joints = Vec::new();
    for k in 0..3 {
        let z = 0.1 * k as f64;
        bodies[k] = b
            .add_body(
                Body::new(names[k], 1.0, [0.6 * jz[k], 0.7 * jz[k], jz[k]])
                    .at(
                        Vec3::new(0.0, 0.0, z),
                        Rot::from_axis_angle(&Vec3::z_axis(), th[k]),
                    )
                    .moving(Vec3::zeros(), Vec3::new(0.0, 0.0, w[k])),
            )
            .unwrap();
        let id = Rot::identity();
        let on_body = b
            .add_marker(&format!("{}_hub", names[k]), bodies[k], Vec3::zeros(), id)
            .unwrap();
        let on_ground = b
            .add_marker(
                &format!("{}_seat", names[k]),
                b.ground(),
                Vec3::new(0.0, 0.0, z),
                id,
            )
            .unwrap();
        joints.push(b.revolute(names[k], on_body, on_ground).unwrap());
    }
    let coupler = b
        .differential("spider", joints[0], joints[1], joints[2])
        .unwrap();
    for (k, t) in [(0, T_A), (1, T_B)] {
        b.add_force(
            &format!("load_{k}"),
            ForceElement::BodyTorque {
                body: bodies[k],
                torque_w: Arc::new(move |_, _| Vec3::new(0.0, 0.0, t)),
            },
        )
        .unwrap();
    }
    let drive = b
        .add_driver(
            "carrier_drive",
            joints[2],
            DrivenCoordinate::Rotation,
            MotionProfile::ConstantVelocity {
                initial: TH_C0,
                rate: W_C,
            },
        )
        .unwrap();
    Differential {
        model: b.build().unwrap(),
        outputs: [bodies[0], bodies[1]],
        carrier: bodies[2],
        joints: [joints[0], joints[1], joints[2]],
        coupler,
        drive,
    }
}

/// The coupler's torque Q on each output and the outputs' accelerations.
fn differential_closed_form() -> (f64, f64, f64) {
    let q = -(T_A * J_B + T_B * J_A) / (J_A + J_B);
    (q, (T_A + q) / J_A, (T_B + q) / J_B)
}

fn check_differential(d: &Differential, sol: &Solution, tol: f64) {
    let t = sol.time();
    let (q, alpha_a, alpha_b) = differential_closed_form();
    let th_a = TH_A0 + W_A0 * t + 0.5 * alpha_a * t * t;
    let th_b = (2.0 * TH_C0 - TH_A0) + (2.0 * W_C - W_A0) * t + 0.5 * alpha_b * t * t;
    let th_c = TH_C0 + W_C * t;
    let [a, b, c] = d.joints.map(|j| sol.coordinate(j, "rotation").unwrap());
    close("theta_a", a, th_a, tol);
    close("theta_b", b, th_b, tol);
    close("theta_c", c, th_c, tol);
    close("theta_a + theta_b - 2 theta_c", a + b - 2.0 * c, 0.0, tol);
    let s = sol.state();
    let alpha = |body: BodyId| (s.rot_wb[body.index()] * s.angular_acceleration_b[body.index()]).z;
    let a_scale = alpha_a.abs();
    close("alpha_a", alpha(d.outputs[0]), alpha_a, tol * a_scale);
    close("alpha_b", alpha(d.outputs[1]), alpha_b, tol * a_scale);
    let t_scale = T_A.abs();
    for (body, want) in [
        (d.outputs[0], q),
        (d.outputs[1], q),
        (d.carrier, -2.0 * q),
        (BodyId::GROUND, 0.0),
    ] {
        let (f, tq) = wrench_on(sol, d.coupler, body);
        close3("no coupler force", f, Vec3::zeros(), tol * t_scale);
        close3(
            "coupler torque",
            tq,
            Vec3::new(0.0, 0.0, want),
            tol * t_scale,
        );
    }
    close(
        "carrier drive",
        sol.driver_effort(d.drive).unwrap(),
        2.0 * q,
        tol * t_scale,
    );
}

#[test]
fn differential_splits_the_effort_in_inverse_dynamics_steps() {
    let d = differential();
    // The coupler's row touches the two outputs, the carrier and the ground.
    let block = d.model.joint_block(d.coupler).unwrap();
    assert_eq!(d.model.block_bodies(block).len(), 4);
    let (mut state, mut ws) = solved_start(&d.model);
    // The outputs' free motion is integrated by the step's predictor, exact
    // for constant accelerations.
    support::step_loop(&d.model, &mut state, &mut ws, 40, 0.05, |k, state, ws| {
        let tol = if k == 0 { 1e-10 } else { 1e-9 };
        check_differential(&d, &Solution::of(&d.model, state, ws).unwrap(), tol);
    });
    // Over 2 s the carrier made more than a turn and a half.
    assert!(state.time * W_C > 1.5 * TAU);
}

#[test]
fn differential_in_forward_dynamics() {
    let d = differential();
    let mut state = State::initial(&d.model);
    let mut ws = Workspace::new(&d.model).unwrap();
    // Steps of at most 0.2 s (the output spacing, which bounded them when
    // outputs set the steps): the coupler's unwrapped angles are continued
    // from their rates over a step, and the outputs' free motion, exact for
    // the method, would otherwise grow the steps to several turns.
    let opts = ForwardOptions {
        max_step: 0.2,
        ..tight_forward_options()
    };
    let times: Vec<f64> = (0..=10).map(|k| 0.2 * k as f64).collect();
    let mut count = 0;
    simulate(&d.model, &mut state, &mut ws, &opts, &times, |sol, _| {
        check_differential(&d, sol, 1e-8);
        count += 1;
        Ok(())
    })
    .unwrap();
    assert_eq!(count, times.len());
}

// ---------------------------------------------------------------------------
// Errors
// ---------------------------------------------------------------------------

/// The error of `r`, checking that its message names every string of `names`.
fn error_naming<T: std::fmt::Debug>(r: multibody::Result<T>, names: &[&str]) -> MultibodyError {
    let e = r.expect_err("expected an error");
    let text = e.to_string();
    for n in names {
        assert!(text.contains(n), "message {text:?} does not name {n:?}");
    }
    e
}

#[test]
fn coupler_errors_name_the_coupler_and_the_joint() {
    let mut b = ModelBuilder::named("errors");
    let link = b.add_body(Body::new("link", 1.0, [0.1, 0.1, 0.1])).unwrap();
    let other = b
        .add_body(Body::new("other", 1.0, [0.1, 0.1, 0.1]))
        .unwrap();
    let id = Rot::identity();
    let mk = |b: &mut ModelBuilder, name: &str, body| {
        b.add_marker(name, body, Vec3::zeros(), id).unwrap()
    };
    let (m1, m2, m3, m4) = (
        mk(&mut b, "m1", link),
        mk(&mut b, "m2", link),
        mk(&mut b, "m3", other),
        mk(&mut b, "m4", other),
    );
    let g = b.add_marker("g", b.ground(), Vec3::zeros(), id).unwrap();
    let hinge = b.revolute("hinge", m1, g).unwrap();
    let socket = b.ball("socket", m2, g).unwrap();
    let slide = b.prismatic("slide", m3, g).unwrap();
    let barrel = b.cylindrical("barrel", m4, g).unwrap();

    let coordinate_error = |e: MultibodyError, coupler: &str, joint: &str, kind: &str| {
        assert!(
            matches!(&e, MultibodyError::InvalidCoordinate { element: "coupler", name, joint: j, kind: k, .. }
                if name == coupler && j == joint && *k == kind),
            "{e:?}"
        );
    };
    // The rack must translate, the pinion turn.
    let e = error_naming(
        b.rack_and_pinion("mesh", hinge, slide, 0.05),
        &["mesh", "hinge", "revolute", "translation", "rotation"],
    );
    coordinate_error(e, "mesh", "hinge", "revolute");
    let e = error_naming(
        b.rack_and_pinion("mesh", slide, slide, 0.05),
        &["mesh", "slide", "prismatic", "rotation"],
    );
    coordinate_error(e, "mesh", "slide", "prismatic");
    // A screw needs a joint that turns and slides.
    let e = error_naming(
        b.screw("lead", hinge, 0.01),
        &["lead", "hinge", "translation"],
    );
    coordinate_error(e, "lead", "hinge", "revolute");
    // A ball joint has no coordinate at all.
    let e = error_naming(
        b.differential("spider", hinge, socket, barrel),
        &["spider", "socket", "ball", "no coordinate"],
    );
    coordinate_error(e, "spider", "socket", "ball");
    let e = error_naming(
        b.coupler(
            "named",
            &[
                CouplerTerm {
                    joint: barrel,
                    coordinate: "twist",
                    coefficient: 1.0,
                },
                CouplerTerm {
                    joint: hinge,
                    coordinate: "rotation",
                    coefficient: 1.0,
                },
            ],
            0.0,
        ),
        &["named", "barrel", "twist", "rotation, translation"],
    );
    coordinate_error(e, "named", "barrel", "cylindrical");

    // Two or three terms, non-zero finite coefficients, a finite offset.
    let term = |joint, coefficient| CouplerTerm {
        joint,
        coordinate: "rotation",
        coefficient,
    };
    let invalid = |e: &MultibodyError, coupler: &str| {
        assert!(
            matches!(e, MultibodyError::InvalidParameter { element: "coupler", name, parameter: "terms", .. } if name == coupler),
            "{e:?}"
        );
    };
    let e = error_naming(
        b.coupler("lonely", &[term(hinge, 1.0)], 0.0),
        &["lonely", "got 1"],
    );
    invalid(&e, "lonely");
    let four = [
        term(hinge, 1.0),
        term(barrel, 1.0),
        term(hinge, 2.0),
        term(barrel, 3.0),
    ];
    let e = error_naming(b.coupler("crowd", &four, 0.0), &["crowd", "got 4"]);
    invalid(&e, "crowd");
    let e = error_naming(
        b.coupler("idle", &[term(hinge, 1.0), term(barrel, 0.0)], 0.0),
        &["idle", "barrel", "non-zero"],
    );
    invalid(&e, "idle");
    let e = error_naming(
        b.coupler("wild", &[term(hinge, f64::NAN), term(barrel, 1.0)], 0.0),
        &["wild", "hinge"],
    );
    invalid(&e, "wild");
    let e = error_naming(
        b.coupler(
            "drift",
            &[term(hinge, 1.0), term(barrel, 1.0)],
            f64::INFINITY,
        ),
        &["drift", "offset"],
    );
    invalid(&e, "drift");

    // A joint of another model.
    let mut other_model = ModelBuilder::named("elsewhere");
    let body = other_model
        .add_body(Body::new("far", 1.0, [0.1, 0.1, 0.1]))
        .unwrap();
    let fm = other_model
        .add_marker("fm", body, Vec3::zeros(), id)
        .unwrap();
    let fg = other_model
        .add_marker("fg", other_model.ground(), Vec3::zeros(), id)
        .unwrap();
    let far = other_model.revolute("far_hinge", fm, fg).unwrap();
    let e = error_naming(
        b.coupler("foreign", &[term(hinge, 1.0), term(far, 1.0)], 0.0),
        &["joint", "errors"],
    );
    assert!(
        matches!(e, MultibodyError::ForeignObject { kind: "joint", .. }),
        "{e:?}"
    );

    // None of the failures claimed its name, and valid couplers build.
    b.rack_and_pinion("mesh", slide, hinge, 0.05).unwrap();
    b.screw("lead", barrel, 0.01).unwrap();
    b.build().unwrap();
}
