//! The primitive constraints (in-line, in-plane, orientation, parallel axes,
//! perpendicular) and the planar joint, each on a small mechanism with a
//! closed-form motion and reaction, including the joint's coordinates.
//!
//! Most rigs share a turntable T: a body on a revolute to the ground about a
//! world axis `a`, driven at the constant rate `W`, carrying the reference
//! marker j of the primitive; the test body (marker i at its centre of mass)
//! is held by the primitive alone. The reference moves, so every gamma term
//! of the primitive (the rates of the reference's axes) enters. Gravity is
//! along `a`, so that it is constant in the turning frame.
//!
//! * In-line, a bead on a wire turning about the vertical z: the wire is
//!   z_j = e_r = (cos W t, sin W t, 0) through the axis. In polar form the
//!   wire takes no force along itself, so `r'' - W^2 r = 0`:
//!   `r = r0 cosh W t + (v0 / W) sinh W t` (the coordinate "translation").
//!   The bead's acceleration is `(r'' - W^2 r) e_r + 2 W r' e_theta`, so the
//!   wire's force on it is `F = 2 m W r' e_theta + m g z` (g upward support);
//!   no torque (the bead does not turn).
//! * In-plane, a body on a paddle turning about world x: normal
//!   `n = (0, -sin W t, cos W t)`, in-plane axes x and `y_j = (0, cos W t,
//!   sin W t)`, `y_j' = W n`, `n' = -W y_j`. With `p = x x + y y_j`:
//!   `p'' = x'' x + (y'' - W^2 y) y_j + 2 W y' n`. No in-plane force, gravity
//!   `g_x` along x: `x = x0 + u t + g_x t^2 / 2` and
//!   `y = y0 cosh W t + (v / W) sinh W t` (the coordinates "x", "y"); the
//!   normal force is `N n`, `N = 2 m W y'` (Coriolis), no torque.
//! * Planar, an axisymmetric puck (inertia Jt, Jt, Ja about its axis) on the
//!   paddle, spinning at s about the normal: its translation is the in-plane
//!   body's; `w = W x + s n` with the transverse part W x constant, so its
//!   angular momentum `H = Jt W x + Ja s n` changes at `H' = Ja s n' =
//!   -Ja s W y_j`: that torque, about the centre of mass, is the planar
//!   joint's, besides the normal force `N n`. Coordinate "rotation" = s t.
//! * Parallel axes, the puck with its axis held parallel to a reference
//!   axis `n = R_x(W t) n0` oblique to the turning axis (`cos beta = x . n0`,
//!   generic marker frames, so that every gamma term of the primitive is
//!   non-zero) and its translation free: free fall along x. Its angular
//!   velocity `W x + s n` has the constant axial part `W cos beta + s` and
//!   the transverse part `W (x - cos beta n)`, so the torque is
//!   `H' = (Ja (W cos beta + s) - Jt W cos beta) W x x n`; no force;
//!   "rotation" = s t.
//! * Orientation, a body of full inertia tensor J_b (products of inertia)
//!   locked in orientation to the paddle: `w = W x` constant, so the torque
//!   on it is `H' = w x H = W^2 x x (R J_b R^T x)`, `R = R_x(W t)`; with
//!   `J_b x = (a, d, e)` that is `W^2 (0, -(d sin W t + e cos W t),
//!   d cos W t - e sin W t)`, whatever the markers' (equal, generic)
//!   frames. No force; free fall.
//! * Perpendicular (reference: the ground), body axis z_i = body x kept
//!   perpendicular to the world z, principal inertias (J1, J2, J3) along the
//!   world axes at the instant, `w = (wx, 0, wz)` and an applied torque T.
//!   `(z_i . z)'' = 0` with `z_i = x`, `z_i'' = alpha x x + w x (w x x)`
//!   gives `alpha_y = wx wz`; Euler `J alpha + w x J w = T + tau` with
//!   `w x J w = (0, (J1 - J3) wx wz, 0)` gives `alpha_x = Tx / J1`,
//!   `alpha_z = Tz / J3` and the primitive's torque (along z_i x z = -y):
//!   `tau_y = (J1 + J2 - J3) wx wz - Ty`. Free, torque-free motion keeps the
//!   kinetic energy (the constraint does no work) and z_i . z = 0.
//!
//! Tolerances: at an instant, accelerations and reactions are exact linear
//! solves, compared to 1e-11 of their scale; along a motion the numbers come
//! from the integrator (Dormand-Prince at 1e-12): 1e-8 of the scale.

mod support;
use multibody::analysis::{
    assemble, inverse_dynamics, project_velocities, simulate, AssemblyOptions,
    InverseDynamicsOptions, Solution,
};
use multibody::math::{frame_from_z_axis, Mat3};
use multibody::output::Frame;
use multibody::{
    Body, BodyId, DrivenCoordinate, ForceElement, JointId, JointKind, Model, ModelBuilder,
    MotionProfile, Rot, State, Vec3, Workspace,
};
use std::f64::consts::FRAC_PI_2;
use std::sync::Arc;
use support::tight_forward_options;
use support::{close, close3};

const W: f64 = 3.0; // turntable rate [rad/s]
const G: f64 = 9.81;

/// A test body held on a turning reference by one primitive.
struct Rig {
    model: Model,
    body: BodyId,
    joint: JointId,
}

/// The turntable's centre of mass, off its axis (body frame = world at t =
/// 0), so that its markers, all on the axis at the world origin, have arms.
const TABLE_COM: [f64; 3] = [0.03, -0.02, 0.01];

/// Builds the turntable about `axis` (world x or z) through the origin, the
/// test body `body` and the primitive `kind` between marker i (at the body's
/// centre of mass, orientation `rot_i` on the body) and marker j (at the
/// world origin, on the axis, orientation `rot_j` on the turntable, which
/// starts at the world orientation).
fn rig(axis: Vec3, gravity: Vec3, body: Body, kind: JointKind, rot_i: Rot, rot_j: Rot) -> Rig {
    let mut b = ModelBuilder::named("turntable rig");
    b.gravity(gravity);
    let com = Vec3::from(TABLE_COM);
    let table = b
        .add_body(
            Body::new("turntable", 2.0, [0.02, 0.03, 0.04])
                .at(com, Rot::identity())
                .moving(W * axis.cross(&com), W * axis),
        )
        .unwrap();
    let body = b.add_body(body).unwrap();
    let axis_frame = frame_from_z_axis(&axis);
    let bearing = b.add_marker("bearing", table, -com, axis_frame).unwrap();
    let seat = b
        .add_marker("seat", b.ground(), Vec3::zeros(), axis_frame)
        .unwrap();
    let spindle = b.revolute("spindle", bearing, seat).unwrap();
    b.add_driver(
        "spin",
        spindle,
        DrivenCoordinate::Rotation,
        MotionProfile::ConstantVelocity {
            initial: 0.0,
            rate: W,
        },
    )
    .unwrap();
    let mi = b.add_marker("held", body, Vec3::zeros(), rot_i).unwrap();
    let mj = b.add_marker("guide", table, -com, rot_j).unwrap();
    let joint = b.add_joint("primitive", kind, mi, mj).unwrap();
    Rig {
        model: b.build().unwrap(),
        body,
        joint,
    }
}

/// Assembles (the start is consistent: nothing must move), projects the
/// velocities (consistent: they must stay) and solves at t = 0.
fn start(rig: &Rig) -> (State, Workspace) {
    let mut state = State::initial(&rig.model);
    let mut ws = Workspace::new(&rig.model).unwrap();
    let before = state.clone();
    assemble(&rig.model, &mut state, &mut ws, &AssemblyOptions::default()).unwrap();
    let opts = InverseDynamicsOptions::default();
    project_velocities(&rig.model, &mut state, &mut ws, &opts).unwrap();
    for k in 0..state.position_w.len() {
        assert!((state.position_w[k] - before.position_w[k]).norm() < 1e-14);
        assert!((state.velocity_w[k] - before.velocity_w[k]).norm() < 1e-13);
        assert!((state.angular_velocity_b[k] - before.angular_velocity_b[k]).norm() < 1e-13);
    }
    inverse_dynamics(&rig.model, &mut state, &mut ws, &opts).unwrap();
    (state, ws)
}

/// Force and torque (about marker i) on the test body, world; checks
/// Newton's third law on the way.
fn reaction(sol: &Solution, joint: JointId) -> (Vec3, Vec3) {
    let r = sol.joint_reaction(joint, Frame::World).unwrap();
    let scale = r.force_on_i.norm() + r.torque_on_i.norm() + 1.0;
    close3(
        "third law, forces",
        r.force_on_j,
        -r.force_on_i,
        1e-12 * scale,
    );
    let moment_j = r.torque_on_j + (r.point_j_w - r.point_i_w).cross(&r.force_on_j);
    close3(
        "third law, torques",
        moment_j,
        -r.torque_on_i,
        1e-12 * scale,
    );
    assert!(r.unique);
    (r.force_on_i, r.torque_on_i)
}

/// Runs `simulate` over 1 s and calls `check` at 10 output times.
fn along_motion(rig: &Rig, mut check: impl FnMut(&Solution)) {
    let mut state = State::initial(&rig.model);
    let mut ws = Workspace::new(&rig.model).unwrap();
    let times: Vec<f64> = (0..=10).map(|k| 0.1 * k as f64).collect();
    let mut count = 0;
    simulate(
        &rig.model,
        &mut state,
        &mut ws,
        &tight_forward_options(),
        &times,
        |sol, _| {
            check(sol);
            count += 1;
            Ok(())
        },
    )
    .unwrap();
    assert_eq!(count, times.len());
}

/// `(q, q')` of `q'' = W^2 q` from `(q0, v0)` at time t.
fn hyperbolic(q0: f64, v0: f64, t: f64) -> (f64, f64) {
    let (c, s) = ((W * t).cosh(), (W * t).sinh());
    (q0 * c + v0 / W * s, q0 * W * s + v0 * c)
}

// ---------------------------------------------------------------------------
// In-line: a bead on a turning wire
// ---------------------------------------------------------------------------

const BEAD_M: f64 = 0.4;
const R0: f64 = 0.1;
const V0: f64 = 0.05;

fn bead() -> Rig {
    rig(
        Vec3::z(),
        Vec3::new(0.0, 0.0, -G),
        Body::new("bead", BEAD_M, [1e-4, 2e-4, 3e-4])
            .at(Vec3::new(R0, 0.0, 0.0), Rot::identity())
            .moving(Vec3::new(V0, W * R0, 0.0), Vec3::zeros()),
        JointKind::InLine,
        Rot::identity(),
        Rot::from_axis_angle(&Vec3::y_axis(), FRAC_PI_2), // z_j along world x at t = 0
    )
}

fn check_bead(rig: &Rig, sol: &Solution, tol: f64) {
    let t = sol.time();
    let (r, rd) = hyperbolic(R0, V0, t);
    let (e_r, e_th) = (
        Vec3::new((W * t).cos(), (W * t).sin(), 0.0),
        Vec3::new(-(W * t).sin(), (W * t).cos(), 0.0),
    );
    let s = sol.state();
    let k = rig.body.index();
    close3("bead position", s.position_w[k], r * e_r, tol * R0);
    close(
        "translation",
        sol.coordinate(rig.joint, "translation").unwrap(),
        r,
        tol * R0,
    );
    let f_scale = BEAD_M * (G + W * W * r);
    let (f, tq) = reaction(sol, rig.joint);
    close3(
        "wire force",
        f,
        2.0 * BEAD_M * W * rd * e_th + BEAD_M * G * Vec3::z(),
        tol * f_scale,
    );
    close3("wire torque", tq, Vec3::zeros(), tol * f_scale * R0);
    close3(
        "bead acceleration",
        s.acceleration_w[k],
        2.0 * W * rd * e_th,
        tol * f_scale / BEAD_M,
    );
    close3("bead spin", s.angular_velocity_b[k], Vec3::zeros(), tol * W);
}

#[test]
fn in_line_bead_on_a_turning_wire() {
    let rig = bead();
    let (state, ws) = start(&rig);
    check_bead(&rig, &Solution::of(&rig.model, &state, &ws).unwrap(), 1e-11);
    along_motion(&rig, |sol| check_bead(&rig, sol, 1e-8));
}

// ---------------------------------------------------------------------------
// In-plane and planar: on a turning paddle
// ---------------------------------------------------------------------------

const P_M: f64 = 0.6;
const X0: f64 = 0.05;
const Y0: f64 = 0.08;
const U0: f64 = 0.2;
const VY0: f64 = -0.1;
const G_X: f64 = -9.81;
const JT: f64 = 2e-3;
const JA: f64 = 3e-3;
const SPIN: f64 = 5.0;

/// The paddle's normal n and in-plane axis y_j at time t.
fn paddle(t: f64) -> (Vec3, Vec3) {
    let (s, c) = (W * t).sin_cos();
    (Vec3::new(0.0, -s, c), Vec3::new(0.0, c, s))
}

fn on_paddle(kind: JointKind, spin: f64, inertia: [f64; 3]) -> Rig {
    rig(
        Vec3::x(),
        Vec3::new(G_X, 0.0, 0.0),
        Body::new("puck", P_M, inertia)
            .at(Vec3::new(X0, Y0, 0.0), Rot::identity())
            .moving(Vec3::new(U0, VY0, W * Y0), Vec3::new(W, 0.0, spin)),
        kind,
        Rot::identity(),
        Rot::identity(),
    )
}

/// The closed forms of a body on the paddle: in-plane coordinates, their
/// rates, and the normal force.
fn paddle_motion(t: f64) -> (f64, f64, f64) {
    let x = X0 + U0 * t + 0.5 * G_X * t * t;
    let (y, yd) = hyperbolic(Y0, VY0, t);
    (x, y, 2.0 * P_M * W * yd)
}

fn check_on_paddle(rig: &Rig, sol: &Solution, planar: bool, tol: f64) {
    let t = sol.time();
    let (n, y_j) = paddle(t);
    let (x, y, normal) = paddle_motion(t);
    let s = sol.state();
    let k = rig.body.index();
    close3(
        "position",
        s.position_w[k],
        x * Vec3::x() + y * y_j,
        tol * X0,
    );
    close("x", sol.coordinate(rig.joint, "x").unwrap(), x, tol * X0);
    close("y", sol.coordinate(rig.joint, "y").unwrap(), y, tol * X0);
    let f_scale = P_M * (G + W * W * X0);
    let t_scale = JA * SPIN * W;
    let (f, tq) = reaction(sol, rig.joint);
    close3("normal force", f, normal * n, tol * f_scale);
    // In the paddle's marker frame the force is along its z, whatever the turn.
    let local = sol.joint_reaction(rig.joint, Frame::MarkerJ).unwrap();
    close3(
        "normal force, marker j",
        local.force_on_i,
        Vec3::new(0.0, 0.0, normal),
        tol * f_scale,
    );
    if planar {
        close3("planar torque", tq, -JA * SPIN * W * y_j, tol * t_scale);
        close(
            "rotation",
            sol.coordinate(rig.joint, "rotation").unwrap(),
            SPIN * t,
            tol,
        );
        // The puck's axis is the normal; its spin relative to the paddle is s.
        let rot = s.rot_wb[k];
        close3("puck axis", rot * Vec3::z(), n, tol);
        let w = s.angular_velocity_w(rig.body).unwrap();
        close3("puck w", w, W * Vec3::x() + SPIN * n, tol * SPIN);
    } else {
        close3("in-plane torque", tq, Vec3::zeros(), tol * f_scale * X0);
    }
}

#[test]
fn in_plane_body_on_a_turning_paddle() {
    // The rotation is free: the body turns with W about its principal x
    // axis, steadily (no torque acts on it).
    let rig = on_paddle(JointKind::InPlane, 0.0, [1e-3, 2e-3, 3e-3]);
    let (state, ws) = start(&rig);
    check_on_paddle(
        &rig,
        &Solution::of(&rig.model, &state, &ws).unwrap(),
        false,
        1e-11,
    );
    along_motion(&rig, |sol| check_on_paddle(&rig, sol, false, 1e-8));
}

#[test]
fn planar_puck_on_a_turning_paddle() {
    let rig = on_paddle(JointKind::Planar, SPIN, [JT, JT, JA]);
    let (state, ws) = start(&rig);
    check_on_paddle(
        &rig,
        &Solution::of(&rig.model, &state, &ws).unwrap(),
        true,
        1e-11,
    );
    along_motion(&rig, |sol| check_on_paddle(&rig, sol, true, 1e-8));
}

// ---------------------------------------------------------------------------
// Parallel axes: the puck's axis follows a turning axis, translation free
// ---------------------------------------------------------------------------

const P0: [f64; 3] = [0.05, 0.08, 0.02];
const PV0: [f64; 3] = [0.2, -0.1, 0.3];

/// A generic frame: the markers' axes are not aligned with the turning axis.
fn tilted() -> Rot {
    Rot::from_axis_angle(
        &nalgebra::Unit::new_normalize(Vec3::new(1.0, 2.0, 3.0)),
        0.9,
    )
}

fn free_body(kind: JointKind, body: Body, frame: Rot) -> Rig {
    rig(
        Vec3::x(),
        Vec3::new(G_X, 0.0, 0.0),
        body.at(Vec3::from(P0), frame),
        kind,
        Rot::identity(),
        frame,
    )
}

/// Free fall along x from P0 with PV0.
fn free_fall(t: f64) -> Vec3 {
    Vec3::from(P0) + Vec3::from(PV0) * t + 0.5 * Vec3::new(G_X, 0.0, 0.0) * t * t
}

/// The puck's axis `n = R_x(W t) n0` at angle beta from the turning axis x
/// (cos beta = x . n0, constant), its spin s relative to the reference: its
/// angular velocity is `W x + s n`, of axial part `W cos beta + s` and
/// transverse part `W (x - cos beta n)`, both constant in size, so
/// `H' = (Ja (W cos beta + s) - Jt W cos beta) n'` with `n' = W x x n`.
fn check_parallel(rig: &Rig, sol: &Solution, tol: f64) {
    let t = sol.time();
    let n0 = tilted() * Vec3::z();
    let n = Rot::from_axis_angle(&Vec3::x_axis(), W * t) * n0;
    let cos_beta = n0.x;
    let s = sol.state();
    let k = rig.body.index();
    close3("free fall", s.position_w[k], free_fall(t), tol * X0);
    close3("puck axis", s.rot_wb[k] * Vec3::z(), n, tol);
    let t_scale = JA * SPIN * W;
    let (f, tq) = reaction(sol, rig.joint);
    close3("no force", f, Vec3::zeros(), tol * t_scale / X0);
    let want = (JA * (W * cos_beta + SPIN) - JT * W * cos_beta) * W * Vec3::x().cross(&n);
    close3("gyroscopic torque", tq, want, tol * t_scale);
    close(
        "rotation",
        sol.coordinate(rig.joint, "rotation").unwrap(),
        SPIN * t,
        tol,
    );
}

#[test]
fn parallel_axes_puck_follows_a_turning_axis() {
    let n0 = tilted() * Vec3::z();
    assert!(n0.x.abs() > 0.3, "the axis is oblique to the turning axis");
    let rig = free_body(
        JointKind::ParallelAxes,
        Body::new("puck", P_M, [JT, JT, JA]).moving(
            Vec3::from(PV0),
            tilted().inverse() * (W * Vec3::x() + SPIN * n0),
        ),
        tilted(),
    );
    let (state, ws) = start(&rig);
    check_parallel(&rig, &Solution::of(&rig.model, &state, &ws).unwrap(), 1e-11);
    // Over 1 s the relative spin reaches 5 rad: read unwrapped past pi.
    along_motion(&rig, |sol| check_parallel(&rig, sol, 1e-8));
}

// ---------------------------------------------------------------------------
// Orientation: a body with products of inertia locked to the paddle
// ---------------------------------------------------------------------------

/// Inertia tensor with products: J_b x = (A_XX, D_XY, E_XZ).
const A_XX: f64 = 4e-3;
const D_XY: f64 = 6e-4;
const E_XZ: f64 = -9e-4;

fn inertia_with_products() -> Mat3 {
    Mat3::new(A_XX, D_XY, E_XZ, D_XY, 5e-3, 2e-4, E_XZ, 2e-4, 6e-3)
}

fn check_orientation(rig: &Rig, sol: &Solution, tol: f64) {
    let t = sol.time();
    let (s_, c_) = (W * t).sin_cos();
    let s = sol.state();
    let k = rig.body.index();
    close3("free fall", s.position_w[k], free_fall(t), tol * X0);
    let turned = Rot::from_axis_angle(&Vec3::x_axis(), W * t);
    assert!(
        (s.rot_wb[k].inverse() * turned).angle() < tol,
        "orientation follows the paddle"
    );
    let t_scale = W * W * A_XX;
    let (f, tq) = reaction(sol, rig.joint);
    close3("no force", f, Vec3::zeros(), tol * t_scale / X0);
    let want = W * W * Vec3::new(0.0, -(D_XY * s_ + E_XZ * c_), D_XY * c_ - E_XZ * s_);
    close3("torque w x H", tq, want, tol * t_scale);
}

#[test]
fn orientation_locks_a_body_with_products_of_inertia() {
    // The markers' frames are generic (the same on both sides); the body's
    // frame is the world's at the start.
    let rig = rig(
        Vec3::x(),
        Vec3::new(G_X, 0.0, 0.0),
        Body::with_inertia_tensor("block", P_M, inertia_with_products())
            .at(Vec3::from(P0), Rot::identity())
            .moving(Vec3::from(PV0), Vec3::new(W, 0.0, 0.0)),
        JointKind::Orientation,
        tilted(),
        tilted(),
    );
    let (state, ws) = start(&rig);
    check_orientation(&rig, &Solution::of(&rig.model, &state, &ws).unwrap(), 1e-11);
    along_motion(&rig, |sol| check_orientation(&rig, sol, 1e-8));
}

// ---------------------------------------------------------------------------
// Perpendicular: a body axis kept perpendicular to the world z
// ---------------------------------------------------------------------------

const J_P: [f64; 3] = [2e-3, 3e-3, 5e-3];

fn perpendicular_body(w: Vec3, torque_w: Vec3) -> (Model, BodyId, JointId) {
    let mut b = ModelBuilder::named("perpendicular");
    let body = b
        .add_body(
            Body::new("top", 0.5, J_P)
                .at(Vec3::new(0.1, 0.0, 0.0), Rot::identity())
                .moving(Vec3::zeros(), w),
        )
        .unwrap();
    // Marker i: its z along the body x; marker j: the world z.
    let mi = b
        .add_marker(
            "arm",
            body,
            Vec3::new(0.02, 0.0, 0.0),
            Rot::from_axis_angle(&Vec3::y_axis(), FRAC_PI_2),
        )
        .unwrap();
    let mj = b
        .add_marker("vertical", b.ground(), Vec3::zeros(), Rot::identity())
        .unwrap();
    let joint = b.perpendicular("square", mi, mj).unwrap();
    b.add_force(
        "twist",
        ForceElement::BodyTorque {
            body,
            torque_w: Arc::new(move |_, _| torque_w),
        },
    )
    .unwrap();
    (b.build().unwrap(), body, joint)
}

#[test]
fn perpendicular_torque_and_accelerations_at_an_instant() {
    let [j1, j2, j3] = J_P;
    for (w, torque) in [
        (Vec3::new(4.0, 0.0, -7.0), Vec3::new(0.01, -0.02, 0.03)),
        (Vec3::new(-3.0, 0.0, 2.0), Vec3::new(0.0, 0.05, 0.0)),
        (Vec3::new(6.0, 0.0, 5.0), Vec3::zeros()),
    ] {
        let (model, body, joint) = perpendicular_body(w, torque);
        let r = Rig { model, body, joint };
        let (state, ws) = start(&r);
        let sol = Solution::of(&r.model, &state, &ws).unwrap();
        let (wx, wz) = (w.x, w.z);
        let scale = j2 * (wx * wz).abs() + torque.norm();
        let alpha = state.rot_wb[0] * state.angular_acceleration_b[0];
        close3(
            "alpha",
            alpha,
            Vec3::new(torque.x / j1, wx * wz, torque.z / j3),
            1e-11 * scale / j1,
        );
        let (f, tq) = reaction(&sol, joint);
        close3("no force", f, Vec3::zeros(), 1e-11 * scale / 0.02);
        close3(
            "perpendicular torque",
            tq,
            Vec3::new(0.0, (j1 + j2 - j3) * wx * wz - torque.y, 0.0),
            1e-11 * scale,
        );
    }
}

#[test]
fn perpendicular_free_motion_keeps_energy_and_the_right_angle() {
    let (model, body, joint) = perpendicular_body(Vec3::new(4.0, 0.0, -7.0), Vec3::zeros());
    let rig = Rig { model, body, joint };
    let ke0 = {
        let s = State::initial(&rig.model);
        s.kinetic_energy(&rig.model)
    };
    let mut turned = 0.0_f64;
    along_motion(&rig, |sol| {
        let s = sol.state();
        let ke = s.kinetic_energy(&rig.model);
        close("kinetic energy", ke, ke0, 1e-8 * ke0);
        let axis = s.rot_wb[0] * Vec3::x();
        close("z_i . z", axis.z, 0.0, 1e-10);
        turned = turned.max((s.rot_wb[0].angle()).abs());
    });
    assert!(turned > 1.0, "the body tumbled: {turned} rad");
}
