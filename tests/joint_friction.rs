//! Joint friction against closed forms.
//!
//! The friction law (crates/multibody/src/friction.rs): magnitude
//! `mu(s) N s / sqrt(s^2 + v_t^2)` against the sliding, with
//! `mu(s) = mu_d + (mu_s - mu_d) exp(-(s / v_t)^2)`, N the normal load from
//! the joint's reaction and geometry, s the sliding speed at the contact
//! surface. Each mechanism below is chosen so that the friction does not
//! change the normal load (it acts along the slide, or about the pin
//! axis), so that the closed form follows in one line.

use multibody::analysis::{
    inverse_dynamics_step, simulate, AssemblyOptions, ForwardOptions, Integrator, Solution,
};
use multibody::math::frame_from_z_axis;
use multibody::{
    Body, DrivenCoordinate, FrictionGeometry, JointFriction, ModelBuilder, MotionProfile, Rot,
    State, Vec3, Workspace,
};

mod support;
use support::solved_start;

const G: f64 = 9.81;

fn law(mu_s: f64, mu_d: f64, vt: f64, geometry: FrictionGeometry) -> JointFriction {
    JointFriction {
        mu_static: mu_s,
        mu_dynamic: mu_d,
        transition_speed: vt,
        preload: 0.0,
        geometry,
    }
}

/// The law's force factor at sliding speed s: mu(s) s / sqrt(s^2 + vt^2).
fn factor(mu_s: f64, mu_d: f64, vt: f64, s: f64) -> f64 {
    let mu = mu_d + (mu_s - mu_d) * (-(s / vt).powi(2)).exp();
    mu * s / (s * s + vt * vt).sqrt()
}

/// A block of mass m driven at constant speed v along an incline of angle
/// theta (prismatic joint along the slope, z_j up the slope). Along the
/// slope: F_d - m g sin(theta) - f = 0 with f the friction on the block
/// (against v); across it the joint carries N = m g cos(theta) and no
/// moment (the marker sits at the centre of mass). So the driver's force is
/// F_d = m g sin(theta) + N factor(v) sign(v), for both directions and in
/// the stick band |v| < v_t alike.
#[test]
fn block_on_an_incline_in_both_directions_and_the_stick_band() {
    let (m, theta) = (3.0, 0.4f64);
    let (mu_s, mu_d, vt) = (0.5, 0.3, 1e-3);
    let slope = Vec3::new(theta.cos(), 0.0, theta.sin());
    for v in [0.2, -0.2, 5e-4, -3e-4, 0.0, 2e-3] {
        let mut b = ModelBuilder::new();
        b.gravity(Vec3::new(0.0, 0.0, -G));
        let block = b
            .add_body(Body::new("block", m, [0.01, 0.01, 0.01]))
            .unwrap();
        let axes = frame_from_z_axis(&slope);
        let on_block = b
            .add_marker("on_block", block, Vec3::zeros(), axes)
            .unwrap();
        let on_slope = b
            .add_marker("on_slope", b.ground(), Vec3::zeros(), axes)
            .unwrap();
        let slide = b.prismatic("slide", on_block, on_slope).unwrap();
        b.add_friction(
            "slide_friction",
            slide,
            law(mu_s, mu_d, vt, FrictionGeometry::Slider { length: 0.1 }),
        )
        .unwrap();
        let push = b
            .add_driver(
                "push",
                slide,
                DrivenCoordinate::Translation,
                MotionProfile::ConstantVelocity {
                    initial: 0.0,
                    rate: v,
                },
            )
            .unwrap();
        let model = b.build().unwrap();
        let (state, ws) = solved_start(&model);
        let sol = Solution::of(&model, &state, &ws).unwrap();
        let n = m * G * theta.cos();
        let want = m * G * theta.sin() + n * factor(mu_s, mu_d, vt, v.abs()) * v.signum();
        let got = sol.driver_effort(push).unwrap();
        assert!(
            (got - want).abs() < 1e-12 * m * G,
            "v = {v}: driver force {got} against {want}"
        );
        let fr = sol.joint_friction(slide).unwrap();
        assert!(
            (fr.normal_load - n).abs() < 1e-12 * n,
            "normal load {}",
            fr.normal_load
        );
        assert!((fr.sliding_speed - v.abs()).abs() < 1e-14);
        // Dissipated power: friction force times sliding speed, never negative.
        let p = n * factor(mu_s, mu_d, vt, v.abs()) * v.abs();
        assert!(
            fr.power >= 0.0 && (fr.power - p).abs() <= 1e-12 * (p + 1e-12),
            "{}",
            fr.power
        );
    }
}

/// A pendulum (mass m, centre of mass at L from the pin) driven at constant
/// speed w by its revolute. Without friction the driver's torque is the
/// gravity moment m g L sin(theta); pin friction adds mu r |F_pin| sign(w)
/// (radius r, no bending moment: the motion is planar and the centre of
/// mass in the pin's plane), and a torque about the axis does not change the
/// pin force, m (a - g). Power balance: T w = d(KE + PE)/dt + P_friction.
#[test]
fn driven_pendulum_with_pin_friction() {
    let (m, l, j, w) = (2.0, 0.5, 0.03, 6.0);
    let (mu, r, vt) = (0.15, 0.01, 1e-4);
    let mut b = ModelBuilder::new();
    b.gravity(Vec3::new(0.0, 0.0, -G));
    let axis = frame_from_z_axis(&Vec3::y());
    let bob = b
        .add_body(Body::new("bob", m, [j, j, j]).at(Vec3::new(0.0, 0.0, -l), Rot::identity()))
        .unwrap();
    let pin_b = b
        .add_marker("pin_b", bob, Vec3::new(0.0, 0.0, l), axis)
        .unwrap();
    let pin_g = b
        .add_marker("pin_g", b.ground(), Vec3::zeros(), axis)
        .unwrap();
    let pin = b.revolute("pin", pin_b, pin_g).unwrap();
    b.add_friction(
        "pin_friction",
        pin,
        law(
            mu,
            mu,
            vt,
            FrictionGeometry::Pin {
                radius: r,
                length: 0.02,
            },
        ),
    )
    .unwrap();
    let motor = b
        .add_driver(
            "motor",
            pin,
            DrivenCoordinate::Rotation,
            MotionProfile::ConstantVelocity {
                initial: 0.0,
                rate: w,
            },
        )
        .unwrap();
    let model = b.build().unwrap();
    let (mut state, mut ws) = solved_start(&model);
    let opts = AssemblyOptions::default();
    let dt = 0.01;
    for k in 1..=60 {
        let sol = inverse_dynamics_step(&model, &mut state, &mut ws, k as f64 * dt, &opts).unwrap();
        let s = sol.state();
        let x = s.position_w[0];
        // Rotation about y by theta = w t moves the bob from -z toward... the
        // moment of gravity about the pin, along y: (x cross m g)_y.
        let gravity_moment = x.cross(&Vec3::new(0.0, 0.0, -m * G)).y;
        let a = s.acceleration_w[0];
        let f_pin = m * (a - Vec3::new(0.0, 0.0, -G));
        let want = -gravity_moment
            + mu * r * f_pin.norm() * w.signum() * (r * w) / ((r * w).powi(2) + vt * vt).sqrt();
        let got = sol.driver_effort(motor).unwrap();
        assert!(
            (got - want).abs() < 1e-10 * m * G * l,
            "step {k}: torque {got} against {want}"
        );
        let fr = sol.joint_friction(pin).unwrap();
        assert!((fr.normal_load - f_pin.norm()).abs() < 1e-10 * m * G);
        // Power balance: T w = d(PE)/dt + P_friction (KE is constant).
        let pe_rate = -m * Vec3::new(0.0, 0.0, -G).dot(&s.velocity_w[0]);
        assert!(
            (got * w - pe_rate - fr.power).abs() < 1e-8 * m * G * l * w,
            "step {k}: power {} against {}",
            got * w,
            pe_rate + fr.power
        );
    }
}

/// A turntable A driven at w about z by a revolute; a disc B on a ball at
/// its centre of mass on A, held from turning by an orientation primitive
/// to the ground. The ball carries B's weight, N = m_B g; its friction
/// torque mu r N opposes the relative rotation (w about z) and is passed by
/// B's orientation primitive to the ground and by A to its driver: the
/// driver's torque is mu r m_B g (sliding speed r w much above v_t).
#[test]
fn ball_friction_on_a_turntable() {
    let (mb, mu, r, w, vt) = (4.0, 0.2, 0.015, 10.0, 1e-5);
    let mut b = ModelBuilder::new();
    b.gravity(Vec3::new(0.0, 0.0, -G));
    let table = b
        .add_body(Body::new("table", 1.0, [0.01, 0.01, 0.02]))
        .unwrap();
    let disc = b
        .add_body(Body::new("disc", mb, [0.02, 0.02, 0.04]))
        .unwrap();
    let g0 = b
        .add_marker("g0", b.ground(), Vec3::zeros(), Rot::identity())
        .unwrap();
    let t0 = b
        .add_marker("t0", table, Vec3::zeros(), Rot::identity())
        .unwrap();
    let d0 = b
        .add_marker("d0", disc, Vec3::zeros(), Rot::identity())
        .unwrap();
    let spin = b.revolute("spin", t0, g0).unwrap();
    let ball = b.ball("ball", d0, t0).unwrap();
    b.orientation("hold", d0, g0).unwrap();
    b.add_friction(
        "ball_friction",
        ball,
        law(mu, mu, vt, FrictionGeometry::Ball { radius: r }),
    )
    .unwrap();
    let motor = b
        .add_driver(
            "motor",
            spin,
            DrivenCoordinate::Rotation,
            MotionProfile::ConstantVelocity {
                initial: 0.0,
                rate: w,
            },
        )
        .unwrap();
    let model = b.build().unwrap();
    let (state, ws) = solved_start(&model);
    let sol = Solution::of(&model, &state, &ws).unwrap();
    let n = mb * G;
    let s = r * w;
    let want = mu * r * n * s / (s * s + vt * vt).sqrt();
    let got = sol.driver_effort(motor).unwrap();
    assert!((got - want).abs() < 1e-12 * want, "{got} against {want}");
    let fr = sol.joint_friction(ball).unwrap();
    assert!((fr.normal_load - n).abs() < 1e-12 * n);
    assert!(
        (fr.power - got * w).abs() < 1e-12 * got * w,
        "the driver's power is all dissipated"
    );
}

/// A free pendulum with pin friction, integrated forward: the mechanical
/// energy only decreases, and KE + PE + dissipated stays constant to the
/// integration tolerance; without friction nothing is dissipated.
#[test]
fn friction_dissipates_energy_in_forward_dynamics() {
    for mu in [0.0, 0.3] {
        let (m, l, j) = (1.5, 0.4, 0.02);
        let mut b = ModelBuilder::new();
        b.gravity(Vec3::new(0.0, 0.0, -G));
        let axis = frame_from_z_axis(&Vec3::y());
        let theta0 = 1.0f64;
        let com = Vec3::new(l * theta0.sin(), 0.0, -l * theta0.cos());
        let bob = b
            .add_body(
                Body::new("bob", m, [j, j, j])
                    .at(com, Rot::from_scaled_axis(Vec3::new(0.0, -theta0, 0.0))),
            )
            .unwrap();
        let pin_b = b
            .add_marker(
                "pin_b",
                bob,
                Rot::from_scaled_axis(Vec3::new(0.0, theta0, 0.0)) * -com,
                axis,
            )
            .unwrap();
        let pin_g = b
            .add_marker("pin_g", b.ground(), Vec3::zeros(), axis)
            .unwrap();
        let pin = b.revolute("pin", pin_b, pin_g).unwrap();
        b.add_friction(
            "pin_friction",
            pin,
            law(
                mu,
                mu,
                1e-3,
                FrictionGeometry::Pin {
                    radius: 0.02,
                    length: 0.03,
                },
            ),
        )
        .unwrap();
        let model = b.build().unwrap();
        let mut state = State::initial(&model);
        let mut ws = Workspace::new(&model).unwrap();
        let opts = ForwardOptions {
            integrator: Integrator::DormandPrince {
                rtol: 1e-9,
                atol_length: 1e-11,
                atol_angle: 1e-11,
                initial_step: 1e-4,
                min_step: 1e-12,
            },
            ..Default::default()
        };
        let times: Vec<f64> = (0..=40).map(|k| k as f64 * 0.025).collect();
        let mut mech = Vec::new();
        let mut balance = Vec::new();
        simulate(&model, &mut state, &mut ws, &opts, &times, |_, e| {
            mech.push(e.kinetic + e.potential);
            balance.push(e.balance());
            assert!(e.dissipated >= 0.0);
        })
        .unwrap();
        for w in mech.windows(2) {
            assert!(
                w[1] <= w[0] + 1e-9,
                "mechanical energy rose: {} -> {}",
                w[0],
                w[1]
            );
        }
        let scale = m * G * l;
        for b1 in &balance {
            assert!(
                (b1 - balance[0]).abs() < 1e-6 * scale,
                "balance drift {}",
                b1 - balance[0]
            );
        }
        let lost = mech[0] - mech[mech.len() - 1];
        if mu > 0.0 {
            assert!(lost > 1e-3 * scale, "friction must dissipate ({lost})");
        } else {
            assert!(lost.abs() < 1e-6 * scale);
        }
    }
}

/// Bad friction data are errors naming the parameter, and a geometry that
/// does not fit the joint is refused.
#[test]
fn bad_friction_is_an_error_naming_the_parameter() {
    let mut b = ModelBuilder::new();
    let body = b.add_body(Body::new("body", 1.0, [1.0, 1.0, 1.0])).unwrap();
    let mb = b
        .add_marker("mb", body, Vec3::zeros(), Rot::identity())
        .unwrap();
    let mg = b
        .add_marker("mg", b.ground(), Vec3::zeros(), Rot::identity())
        .unwrap();
    let pin = b.revolute("pin", mb, mg).unwrap();
    let pin_geometry = FrictionGeometry::Pin {
        radius: 0.01,
        length: 0.02,
    };
    let cases = [
        (law(-0.1, 0.1, 1e-3, pin_geometry), "mu_static"),
        (law(0.1, f64::NAN, 1e-3, pin_geometry), "mu_dynamic"),
        (law(0.1, 0.1, 0.0, pin_geometry), "transition_speed"),
        (
            law(
                0.1,
                0.1,
                1e-3,
                FrictionGeometry::Pin {
                    radius: 0.0,
                    length: 0.02,
                },
            ),
            "radius",
        ),
        (
            law(0.1, 0.1, 1e-3, FrictionGeometry::Ball { radius: 0.01 }),
            "geometry",
        ),
    ];
    for (f, parameter) in cases {
        let e = b.add_friction("f", pin, f).unwrap_err().to_string();
        assert!(e.contains(parameter) && e.contains("friction 'f'"), "{e}");
    }
}
