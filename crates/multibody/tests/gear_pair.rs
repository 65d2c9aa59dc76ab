//! Gear pairs on a fixed carrier (the ground) against the statics/dynamics of
//! two gears on fixed axes, derived by hand.
//!
//! Geometry (both axes along world z): gear 1 (driven, pitch radius r1) turns
//! about O1 = 0; the pitch point is C = (r1, 0, h), offset by h along the axes
//! from the gears' centres of mass so that the bearings carry a moment too.
//! External pair: gear 2 about O2 = (r1 + r2, 0, 0); internal pair (gear 2 a
//! ring): O2 = (r1 - r2, 0, 0). With s = -1 (external) or +1 (internal):
//! C - O2 = (s r2, 0, h), both tangents a_k x (C - O_k) are along +-y, and the
//! rolling condition r1 th1 = s r2 th2 gives w2 = (r1 / (s r2)) w1.
//!
//! Let F_t be the tooth force ON gear 1 BY gear 2 along e_t = +y (gear 2 gets
//! -F_t e_t at C), tau_L the load torque (about z) on gear 2, T_d the driver
//! torque on gear 1, J_kz the axial inertias, alpha_k the angular
//! accelerations. Moments about z:
//!   gear 2: J2z alpha2 = tau_L + ((C - O2) x (-F_t y))_z = tau_L - s r2 F_t
//!   gear 1: J1z alpha1 = T_d + ((C - O1) x (F_t y))_z = T_d + r1 F_t
//! so F_t = (tau_L - J2z alpha2) / (s r2) and T_d = J1z alpha1 - r1 F_t.
//! Without gravity the bearings carry exactly the opposite of the tooth force,
//! and, about O_k, the moment (C - O_k) x F_k has the x part -h F_ky that the
//! bearing must cancel: bearing torque (h F_ky, 0, 0), no torque about z.
//!
//! Tolerances: no discretisation (states assembled to 1e-12, exact linear
//! solves), so 1e-9 of the natural scale of each quantity.

use multibody::analysis::{
    applied_power, inverse_dynamics_over_time, FnTimes, InverseOverTimeOptions, Solution, Start,
};
use multibody::output::Frame;
use multibody::{
    Body, BodyId, DrivenCoordinate, DriverId, ForceElement, JointId, Model, ModelBuilder,
    MotionProfile, Rot, State, Vec3, Workspace,
};
use std::f64::consts::{PI, TAU};
use std::sync::Arc;

mod support;
use support::spur_pair::{spur_pair, SpurPair};
use support::{close, close3};

const J1: [f64; 3] = [2.0e-4, 2.0e-4, 3.5e-4];
const J2: [f64; 3] = [3.0e-3, 3.0e-3, 5.6e-3];

struct Pair {
    model: Model,
    g1: BodyId,
    g2: BodyId,
    rev1: JointId,
    rev2: JointId,
    gear: JointId,
    motor: DriverId,
    /// -1 external, +1 internal
    s: f64,
    r1: f64,
    r2: f64,
    c: Vec3,
}

/// A pair with a load torque of magnitude `load` opposing gear 2's rotation.
fn build(internal: bool, r1: f64, r2: f64, h: f64, load: f64, profile: MotionProfile) -> Pair {
    let s = if internal { 1.0 } else { -1.0 };
    let o2 = Vec3::new(r1 - s * r2, 0.0, 0.0);
    let c = Vec3::new(r1, 0.0, h);
    let mut b = ModelBuilder::new();
    // Rough initial angles: the assembly must bring them onto the gear equation.
    let g1 = b
        .add_body(Body::new("gear_1", 0.6, J1).at(
            Vec3::new(1e-3, 0.0, 0.0),
            Rot::from_axis_angle(&Vec3::z_axis(), 0.01),
        ))
        .unwrap();
    let g2 = b
        .add_body(Body::new("gear_2", 2.0, J2).at(
            o2 + Vec3::new(0.0, -1e-3, 1e-3),
            Rot::from_axis_angle(&Vec3::z_axis(), -0.02),
        ))
        .unwrap();
    let SpurPair {
        bearing_1: rev1,
        bearing_2: rev2,
        mesh: gear,
        ..
    } = spur_pair(&mut b, g1, g2, o2, c);
    let motor = b
        .add_driver("motor", rev1, DrivenCoordinate::Rotation, profile)
        .unwrap();
    b.add_force(
        "load",
        ForceElement::BodyTorque {
            body: g2,
            torque_w: Arc::new(move |_t, st: &State| {
                -load * st.angular_velocity_w(g2).unwrap().z.signum() * Vec3::z()
            }),
        },
    )
    .unwrap();
    Pair {
        model: b.build().unwrap(),
        g1,
        g2,
        rev1,
        rev2,
        gear,
        motor,
        s,
        r1,
        r2,
        c,
    }
}

fn wrap(a: f64) -> f64 {
    (a + PI).rem_euclid(TAU) - PI
}

fn planar_angle(q: &Rot) -> f64 {
    let x = q * Vec3::x();
    x.y.atan2(x.x)
}

/// All the hand-derived checks at the current state. `load` is the load magnitude.
fn check_state(p: &Pair, state: &State, ws: &mut Workspace, load: f64) {
    let sol = Solution::of(&p.model, state, ws).unwrap();
    let ratio = p.r1 / (p.s * p.r2);
    let w1 = state.angular_velocity_w(p.g1).unwrap();
    let w2 = state.angular_velocity_w(p.g2).unwrap();
    let (i1, i2) = (p.g1.index(), p.g2.index());
    let al1 = (state.rot_wb[i1] * state.angular_acceleration_b[i1]).z;
    let al2 = (state.rot_wb[i2] * state.angular_acceleration_b[i2]).z;
    let w_ref = w1.norm().max(1.0);
    close3("w2", w2, ratio * w1, 1e-12 * w_ref);
    close3("w1 axis", w1, Vec3::new(0.0, 0.0, w1.z), 1e-12 * w_ref);
    close("alpha2", al2, ratio * al1, 1e-9 * w_ref * w_ref);

    // Hand statics/dynamics (see the header).
    let tau_l = -load * w2.z.signum();
    let f_t = (tau_l - J2[2] * al2) / (p.s * p.r2);
    let t_d = J1[2] * al1 - p.r1 * f_t;
    let f_ref = (load / p.r2).max(1.0) + (J1[2] + J2[2]) * w_ref * w_ref / p.r1;
    let tol_f = 1e-9 * f_ref;
    let tol_t = 1e-9 * f_ref * p.r2;
    let h = p.c.z;
    assert!(f_t.abs() > 1e-3 * f_ref, "tooth force {f_t} vanishes");

    close(
        "tooth force",
        sol.gear_tooth_force(p.gear).unwrap(),
        f_t,
        tol_f,
    );
    let mesh = sol.joint_reaction(p.gear, Frame::World).unwrap();
    close3("mesh point i", mesh.point_i_w, p.c, 1e-12);
    close3("mesh point j", mesh.point_j_w, p.c, 1e-12);
    close3("tooth force on 1", mesh.force_on_i, f_t * Vec3::y(), tol_f);
    close3("tooth force on 2", mesh.force_on_j, -f_t * Vec3::y(), tol_f);
    close3("mesh torque on 1", mesh.torque_on_i, Vec3::zeros(), tol_t);
    close3("mesh torque on 2", mesh.torque_on_j, Vec3::zeros(), tol_t);
    assert!(mesh.unique);

    let b1 = sol.joint_reaction(p.rev1, Frame::World).unwrap();
    let b2 = sol.joint_reaction(p.rev2, Frame::World).unwrap();
    close3("bearing 1 force", b1.force_on_i, -mesh.force_on_i, tol_f);
    close3("bearing 2 force", b2.force_on_i, -mesh.force_on_j, tol_f);
    close3(
        "bearing 1 force (hand)",
        b1.force_on_i,
        -f_t * Vec3::y(),
        tol_f,
    );
    close3(
        "bearing 2 force (hand)",
        b2.force_on_i,
        f_t * Vec3::y(),
        tol_f,
    );
    close3(
        "bearing 1 torque",
        b1.torque_on_i,
        Vec3::new(h * f_t, 0.0, 0.0),
        tol_t,
    );
    close3(
        "bearing 2 torque",
        b2.torque_on_i,
        Vec3::new(-h * f_t, 0.0, 0.0),
        tol_t,
    );

    let torque = sol.driver_effort(p.motor).unwrap();
    close("driver torque", torque, t_d, tol_t);
    // Power: T_d w1 + tau_L w2 = d KE / dt.
    let ke_rate = J1[2] * w1.z * al1 + J2[2] * w2.z * al2;
    let p_app = applied_power(&p.model, state, ws).unwrap();
    close("load power", p_app, tau_l * w2.z, tol_t * w_ref);
    close(
        "power balance",
        torque * w1.z + p_app,
        ke_rate,
        tol_t * w_ref,
    );
}

fn constant(rate: f64) -> MotionProfile {
    MotionProfile::ConstantVelocity { initial: 0.0, rate }
}

#[test]
fn external_pair_ratio_tooth_force_bearings_and_torque() {
    let (r1, r2, load, w1) = (0.03, 0.075, 3.0, 20.0);
    let p = build(false, r1, r2, 0.012, load, constant(w1));
    let (mut state, mut ws) = support::start(&p.model);
    check_state(&p, &state, &mut ws, load);
    let sol = Solution::of(&p.model, &state, &ws).unwrap();
    // At constant speed: tooth force magnitude load / r2 along the tangent,
    // driver torque r1 load / r2, gear 2 opposite to gear 1.
    close(
        "|F_t|",
        sol.gear_tooth_force(p.gear).unwrap().abs(),
        load / r2,
        1e-9 * load / r2,
    );
    close(
        "T_d",
        sol.driver_effort(p.motor).unwrap(),
        r1 * load / r2,
        1e-9 * load,
    );
    assert!(state.angular_velocity_w(p.g2).unwrap().z < 0.0);
    support::step_loop(&p.model, &mut state, &mut ws, 24, 0.01, |_, state, ws| {
        check_state(&p, state, ws, load)
    });
}

#[test]
fn internal_pair_turns_the_same_way() {
    let (r1, r2, load, w1) = (0.03, 0.09, 2.0, 15.0);
    let p = build(true, r1, r2, 0.008, load, constant(w1));
    let (mut state, mut ws) = support::start(&p.model);
    check_state(&p, &state, &mut ws, load);
    let sol = Solution::of(&p.model, &state, &ws).unwrap();
    close(
        "w2",
        state.angular_velocity_w(p.g2).unwrap().z,
        r1 / r2 * w1,
        1e-12 * w1,
    );
    close(
        "T_d",
        sol.driver_effort(p.motor).unwrap(),
        r1 * load / r2,
        1e-9 * load,
    );
    support::step_loop(&p.model, &mut state, &mut ws, 24, 0.01, |_, state, ws| {
        check_state(&p, state, ws, load)
    });
}

#[test]
fn accelerating_pair_needs_the_inertia_torques() {
    // th1 = w0 t + a t^2 / 2: T_d and F_t pick up the J alpha terms of the header.
    let (w0, a) = (5.0, 50.0);
    let profile =
        MotionProfile::Function(Arc::new(move |t| [w0 * t + 0.5 * a * t * t, w0 + a * t, a]));
    let p = build(false, 0.037, 0.0913, 0.01, 1.5, profile);
    let (mut state, mut ws) = support::start(&p.model);
    support::step_loop(&p.model, &mut state, &mut ws, 50, 0.01, |_, state, ws| {
        let al1 = (state.rot_wb[p.g1.index()] * state.angular_acceleration_b[p.g1.index()]).z;
        close("alpha1", al1, a, 1e-9 * a);
        check_state(&p, state, ws, 1.5);
    });
}

/// Many revolutions with a non-trivial ratio: the angle coupling must hold on
/// the unwrapped angles (th2 = ratio th1 exactly, not modulo 2 pi of th1).
fn many_revolutions(internal: bool) {
    let (r1, r2, w1) = (0.037, 0.0913, 30.0);
    let p = build(internal, r1, r2, 0.0, 0.5, constant(w1));
    let ratio = r1 / (p.s * r2);
    let (mut state, mut ws) = support::start(&p.model);
    let steps_per_rev = 36; // 10 degrees of gear 1 per step: unwrapping is unambiguous
    let revs = 20;
    let dt = TAU / w1 / steps_per_rev as f64;
    let mut th1 = planar_angle(&state.rot_wb[p.g1.index()]);
    let mut th2 = planar_angle(&state.rot_wb[p.g2.index()]);
    close("th1(0)", th1, 0.0, 1e-12);
    close("th2(0)", th2, 0.0, 1e-12);
    let continued = InverseOverTimeOptions {
        start: Start::Step,
        ..Default::default()
    };
    let times = FnTimes {
        count: steps_per_rev * revs,
        time: |k| (k + 1) as f64 * dt,
    };
    inverse_dynamics_over_time(&p.model, &mut state, &mut ws, &continued, &times, |s| {
        let t = (s.index() + 1) as f64 * dt;
        let state = s.state();
        // The test's own unwrapping of the body orientations.
        let raw1 = planar_angle(&state.rot_wb[p.g1.index()]);
        let raw2 = planar_angle(&state.rot_wb[p.g2.index()]);
        th1 += wrap(raw1 - wrap(th1));
        th2 += wrap(raw2 - wrap(th2));
        // Gear 1 follows its driver; the residual of the gear equation is in
        // metres (1e-12), i.e. 1e-12 / r2 = 1.1e-11 rad on th2.
        close("th1", th1, w1 * t, 1e-10);
        close("th2", th2, ratio * w1 * t, 1e-9);
        close(
            "w2",
            state.angular_velocity_w(p.g2).unwrap().z,
            ratio * w1,
            1e-12 * w1,
        );
        Ok(())
    })
    .unwrap();
    // Gear 2 really turned several times.
    assert!(th2.abs() > 8.0 * TAU, "th2 = {th2}");
}

#[test]
fn external_pair_angle_coupling_over_many_revolutions() {
    many_revolutions(false);
}

#[test]
fn internal_pair_angle_coupling_over_many_revolutions() {
    many_revolutions(true);
}
