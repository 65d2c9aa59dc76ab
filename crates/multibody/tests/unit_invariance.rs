//! Property tests: the closed-form mechanisms (a pendulum, a slider-crank,
//! a four-bar) give the same reactions whatever the units, and their
//! closed-form reactions whatever the ratio of their bodies' masses.
//!
//! Units. A unit of mass f times smaller multiplies every mass and inertia
//! by f; a unit of length s times smaller multiplies lengths and gravity by
//! s and inertias by s^2 (times are kept). Forces must then be f s times
//! the base model's and torques f s^2 times, for f in 1e-6..1e6 and s in
//! 1e-3..1e3. The models start at their exact closed-form configuration,
//! so no Newton iteration runs and both solves see the same mechanism: the
//! results differ by round-off of the evaluation and of one KKT solve whose
//! rows are scaled to unit Schur diagonals, a few hundred operations on a
//! system of condition about 1e3 (the links' mass and inertia spread): we
//! allow 1e-12 of the mechanism's force scale F = sum m (|a| + g) (and F
//! times its size for torques). Nothing in the solver may notice the units:
//! tolerances are relative to the length scale, dependent rows are decided
//! without the masses, and body pivots are not regularised.
//!
//! Mass ratios. Each body's mass and inertia are multiplied by 10^k, k in
//! -6..6 (ratios between bodies up to 1e12), and the reactions compared
//! with the planar Newton-Euler closed forms for those masses, to 1e-10 of
//! F: the refinement in extended precision must make up for the
//! conditioning (about the mass ratio).
//!
//! Closed forms. The motion is planar, each link's angle and its
//! derivatives at crank angle theta (crank speed W constant) come from the
//! loop closure: position by circle intersection (four-bar) or the slider
//! formula, velocities and accelerations from the derivatives of the loop
//! equation, two linear equations each. Points of a link move rigidly:
//! r = P + R(phi) d, v = v_P + phi' k x (r - P),
//! a = a_P + phi'' k x (r - P) - phi'^2 (r - P). The reactions follow from each link's Newton-Euler
//! equations, solved link by link (derivations at each mechanism). The
//! links' inertias are diagonal with z principal, so the out-of-plane
//! reactions vanish.

use multibody::analysis::{
    assemble, inverse_dynamics, project_velocities, AssemblyOptions, InverseDynamicsOptions,
};
use multibody::math::frame_from_z_axis;
use multibody::output::Frame;
use multibody::{
    Body, BodyId, DrivenCoordinate, DriverId, JointId, JointKind, ModelBuilder, MotionProfile, Rot,
    State, Vec3, Workspace,
};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};
use std::f64::consts::TAU;

mod support;
use support::planar_slider_crank::{slider_crank_joints, Dimensions};

const G: f64 = 9.81;
const W: f64 = 9.0; // crank speed [rad/s]

type V2 = [f64; 2];

fn e(a: f64) -> V2 {
    [a.cos(), a.sin()]
}
fn perp(v: V2) -> V2 {
    [-v[1], v[0]]
}
fn add(a: V2, b: V2) -> V2 {
    [a[0] + b[0], a[1] + b[1]]
}
fn sub(a: V2, b: V2) -> V2 {
    [a[0] - b[0], a[1] - b[1]]
}
fn mul(k: f64, a: V2) -> V2 {
    [k * a[0], k * a[1]]
}
fn cross(a: V2, b: V2) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}
fn norm(a: V2) -> f64 {
    a[0].hypot(a[1])
}
fn v3(a: V2) -> Vec3 {
    Vec3::new(a[0], a[1], 0.0)
}
/// Solves `x u + y v = r` for (x, y).
fn solve2(u: V2, v: V2, r: V2) -> (f64, f64) {
    let det = cross(u, v);
    (cross(r, v) / det, cross(u, r) / det)
}

/// A point's position, velocity and acceleration in the plane.
#[derive(Debug, Clone, Copy)]
struct Point {
    p: V2,
    v: V2,
    a: V2,
}

impl Point {
    const FIXED: Point = Point {
        p: [0.0, 0.0],
        v: [0.0, 0.0],
        a: [0.0, 0.0],
    };
    fn at(p: V2) -> Point {
        Point { p, ..Point::FIXED }
    }
}

/// A link: angle phi and its derivatives, and the motion of one of its points.
#[derive(Debug, Clone, Copy)]
struct Link {
    phi: [f64; 3],
    origin: Point,
}

impl Link {
    /// The motion of the link's point `along` the link's x axis from its origin.
    fn point(&self, along: f64) -> Point {
        let d = mul(along, e(self.phi[0]));
        let [_, w, al] = self.phi;
        Point {
            p: add(self.origin.p, d),
            v: add(self.origin.v, mul(w, perp(d))),
            a: add(self.origin.a, sub(mul(al, perp(d)), mul(w * w, d))),
        }
    }
}

/// A link's body: mass, principal inertia (x along the link, z normal to
/// the plane) and centre of mass at `com_along` on the link's line, or
/// offset (the slider).
#[derive(Debug, Clone, Copy)]
struct LinkBody {
    mass: f64,
    inertia: [f64; 3],
}

/// What a mechanism is scaled by.
#[derive(Debug, Clone, Copy)]
struct Scale {
    /// Masses and inertias times `mass`, lengths and gravity times `length`,
    /// inertias times `length^2`.
    mass: f64,
    length: f64,
    /// Each body's mass and inertia times its ratio.
    ratios: [f64; 3],
}

impl Scale {
    const BASE: Scale = Scale {
        mass: 1.0,
        length: 1.0,
        ratios: [1.0; 3],
    };
    /// Three links' bodies from their base (mass [kg], principal inertia [kg m^2]).
    fn bodies(&self, base: [(f64, [f64; 3]); 3]) -> [LinkBody; 3] {
        let mut k = 0;
        base.map(|(mass, inertia)| {
            k += 1;
            self.body(k - 1, LinkBody { mass, inertia })
        })
    }
    fn body(&self, k: usize, b: LinkBody) -> LinkBody {
        let m = self.mass * self.ratios[k];
        LinkBody {
            mass: b.mass * m,
            inertia: b.inertia.map(|j| j * m * self.length * self.length),
        }
    }
}

/// Reactions ON body i of each joint (world, at the joint's point), the
/// driver torque, and the force scale F and size of the mechanism.
#[derive(Debug, Clone)]
struct Reactions {
    forces: Vec<Vec3>,
    torques: Vec<Vec3>,
    effort: f64,
    force_scale: f64,
    size: f64,
}

/// Drives the crank (`joints[0]`) at W from `theta`, solves, and returns the
/// reactions beside the closed form's `reference`.
fn driven(
    mut b: ModelBuilder,
    joints: &[JointId],
    theta: f64,
    reference: Reactions,
) -> (Reactions, Reactions) {
    let motor = b
        .add_driver(
            "motor",
            joints[0],
            DrivenCoordinate::Rotation,
            MotionProfile::ConstantVelocity {
                initial: theta,
                rate: W,
            },
        )
        .unwrap();
    let (forces, torques, effort) = solve(b, joints, motor);
    let got = Reactions {
        forces,
        torques,
        effort,
        ..reference.clone()
    };
    (got, reference)
}

/// Sets the bodies at the closed-form motion (centre of mass, angle, rates),
/// solves, and returns the reactions of `joints` and the driver's effort.
fn solve(
    builder: ModelBuilder,
    joints: &[JointId],
    motor: DriverId,
) -> (Vec<Vec3>, Vec<Vec3>, f64) {
    let model = builder.build().expect("a valid model");
    let mut state = State::initial(&model);
    let mut ws = Workspace::new(&model).unwrap();
    let report =
        assemble(&model, &mut state, &mut ws, &AssemblyOptions::default()).expect("assembles");
    assert_eq!(report.iterations, 0, "the closed-form start is assembled");
    let io = InverseDynamicsOptions::default();
    project_velocities(&model, &mut state, &mut ws, &io).unwrap();
    let sol = inverse_dynamics(&model, &mut state, &mut ws, &io).unwrap();
    let (mut f, mut t) = (Vec::new(), Vec::new());
    for &j in joints {
        let r = sol.joint_reaction(j, Frame::World).unwrap();
        f.push(r.force_on_i);
        t.push(r.torque_on_i);
    }
    (f, t, sol.driver_effort(motor).unwrap())
}

/// Adds a planar link's body at its closed-form motion.
fn add_link_body(
    b: &mut ModelBuilder,
    name: &str,
    body: LinkBody,
    angle: [f64; 3],
    com: Point,
) -> BodyId {
    b.add_body(
        Body::new(name, body.mass, body.inertia)
            .at(v3(com.p), Rot::from_axis_angle(&Vec3::z_axis(), angle[0]))
            .moving(v3(com.v), Vec3::new(0.0, 0.0, angle[1])),
    )
    .expect("a valid body")
}

fn force_scale(g: f64, parts: &[(LinkBody, Point)]) -> f64 {
    parts.iter().map(|(b, c)| b.mass * (norm(c.a) + g)).sum()
}

// ---------------------------------------------------------------------------
// Pendulum
// ---------------------------------------------------------------------------

/// A compound pendulum (0.8 m, 2 kg, 0.05 kg m^2) on a revolute about y at
/// the origin, at angle `theta` from the downward vertical, turning at 1.3
/// rad/s. Closed form: theta'' = -m g L sin(theta) / (J + m L^2), and the
/// pivot force on the bob F = m a - m g with a the centre's acceleration.
fn pendulum(theta: f64, scale: Scale) -> (Reactions, Reactions) {
    let s = scale.length;
    let body = scale.body(
        0,
        LinkBody {
            mass: 2.0,
            inertia: [0.05; 3],
        },
    );
    let (m, j, l, g) = (body.mass, body.inertia[0], 0.8 * s, G * s);
    let w: f64 = 1.3;
    let com = Vec3::new(l * theta.sin(), 0.0, -l * theta.cos());
    let tangent = Vec3::new(theta.cos(), 0.0, theta.sin());
    let mut b = ModelBuilder::new();
    b.gravity(Vec3::new(0.0, 0.0, -g));
    let bob = b
        .add_body(
            Body::new("bob", m, [j; 3])
                .at(com, Rot::identity())
                .moving(w * l * tangent, Vec3::new(0.0, -w, 0.0)),
        )
        .unwrap();
    // Rotation about +y turns the bob from -z toward -x: theta grows about -y.
    let axis = frame_from_z_axis(&-Vec3::y());
    let mb = b.add_marker("bob_pivot", bob, -com, axis).unwrap();
    let mg = b
        .add_marker("ground_pivot", b.ground(), Vec3::zeros(), axis)
        .unwrap();
    let pin = b.revolute("pin", mb, mg).unwrap();
    // Free (not driven): its angular acceleration is the closed form's.
    let model = b.build().unwrap();
    let mut state = State::initial(&model);
    let mut ws = Workspace::new(&model).unwrap();
    assert_eq!(
        assemble(&model, &mut state, &mut ws, &AssemblyOptions::default())
            .unwrap()
            .iterations,
        0
    );
    let io = InverseDynamicsOptions::default();
    project_velocities(&model, &mut state, &mut ws, &io).unwrap();
    let sol = inverse_dynamics(&model, &mut state, &mut ws, &io).unwrap();
    let r = sol.joint_reaction(pin, Frame::World).unwrap();
    let th_dd = -m * g * l * theta.sin() / (j + m * l * l);
    let u = com / l;
    let a = -l * w * w * u + l * th_dd * tangent;
    let f = m * a - m * Vec3::new(0.0, 0.0, -g);
    let reference = Reactions {
        forces: vec![f],
        torques: vec![Vec3::zeros()],
        effort: 0.0,
        force_scale: m * (a.norm() + g),
        size: l,
    };
    let got = Reactions {
        forces: vec![r.force_on_i],
        torques: vec![r.torque_on_i],
        effort: 0.0,
        ..reference.clone()
    };
    (got, reference)
}

// ---------------------------------------------------------------------------
// Slider-crank
// ---------------------------------------------------------------------------

/// Crank r = 0.08 m (centre of mass 0.03 m from O), rod l = 0.30 m (centre
/// of mass 0.11 m from A), slider centre of mass (0.015, 0.02) m from the
/// wrist pin B, slide along x through O, gravity -y. Joints: crank pivot
/// revolute, crank pin universal (arms: the crank's z, the rod's in-plane
/// normal), wrist ball, slide prismatic along x: not redundant.
///
/// Kinematics: A = r e(theta); B = (x, 0), x = r cos(theta) + sqrt(l^2 -
/// r^2 sin^2(theta)); the rod's angle beta from B - A. Loop r e(theta) + l
/// e(beta) = x e_x: velocities r W e'(theta) + l beta' e'(beta) = x' e_x
/// and accelerations -r W^2 e(theta) + l beta'' e'(beta) - l beta'^2
/// e(beta) = x'' e_x, each two equations in (beta', x') and (beta'', x'').
///
/// Reactions (F_A ON the rod BY the crank, F_B ON the rod BY the slider):
/// slider along x, -F_Bx = m3 x''; the rod's moment about its centre c2,
/// (A - c2) x F_A + (B - c2) x F_B = J2 beta'' with F_A = m2 (a2 - g) - F_B,
/// gives (B - A) x F_B = J2 beta'' - (A - c2) x m2 (a2 - g), so F_By; the
/// slide's side force N = F_By - m3 g_y and its moment about B, M = (c3 - B)
/// x (N e_y - F_B) (the slider does not turn: its moments about its centre
/// cancel); the crank:
/// F_O = m1 (a1 - g) + F_A and T = A x F_A + c1 x m1 (a1 - g) about O.
fn slider_crank(theta: f64, scale: Scale) -> (Reactions, Reactions) {
    let s = scale.length;
    let (r, l, a_cg, b_cg) = (0.08 * s, 0.30 * s, 0.03 * s, 0.11 * s);
    let d_slider = mul(s, [0.015, 0.02]);
    let g = [0.0, -G * s];
    let bodies = scale.bodies([
        (1.2, [1.0e-3, 2.0e-3, 2.5e-3]),
        (0.7, [1.0e-4, 5.3e-3, 5.3e-3]),
        (0.9, [4.0e-4, 5.0e-4, 6.0e-4]),
    ]);
    // Kinematics.
    let crank = Link {
        phi: [theta, W, 0.0],
        origin: Point::FIXED,
    };
    let a = crank.point(r);
    let x = r * theta.cos() + (l * l - (r * theta.sin()).powi(2)).sqrt();
    let beta0 = (-a.p[1]).atan2(x - a.p[0]);
    let ex = [1.0, 0.0];
    let (beta_d, x_d) = solve2(mul(l, perp(e(beta0))), mul(-1.0, ex), mul(-1.0, a.v));
    let rhs = sub(mul(l * beta_d * beta_d, e(beta0)), a.a);
    let (beta_dd, x_dd) = solve2(mul(l, perp(e(beta0))), mul(-1.0, ex), rhs);
    let rod = Link {
        phi: [beta0, beta_d, beta_dd],
        origin: a,
    };
    let b_pt = rod.point(l);
    assert!((b_pt.p[0] - x).abs() < 1e-12 * s && b_pt.p[1].abs() < 1e-12 * s);
    assert!((b_pt.v[0] - x_d).abs() < 1e-9 * s * W && (b_pt.a[0] - x_dd).abs() < 1e-9 * s * W * W);
    let c1 = crank.point(a_cg);
    let c2 = rod.point(b_cg);
    let c3 = Point {
        p: add(b_pt.p, d_slider),
        ..b_pt
    };
    // Newton-Euler.
    let [m1, m2, m3] = bodies.map(|b| b.mass);
    let j2 = bodies[1].inertia[2];
    let f_bx = -m3 * c3.a[0];
    let m2ag = mul(m2, sub(c2.a, g));
    let ba = sub(b_pt.p, a.p);
    let rhs = j2 * beta_dd - cross(sub(a.p, c2.p), m2ag);
    let f_b = [f_bx, (rhs + ba[1] * f_bx) / ba[0]];
    let f_a = sub(m2ag, f_b);
    let side = f_b[1] - m3 * g[1];
    let moment = cross(sub(c3.p, b_pt.p), sub([0.0, side], f_b));
    let m1ag = mul(m1, sub(c1.a, g));
    let f_o = add(m1ag, f_a);
    let torque = cross(a.p, f_a) + cross(c1.p, m1ag);

    // The model.
    let mut b = ModelBuilder::new();
    b.gravity(v3(g));
    let crank_body = add_link_body(&mut b, "crank", bodies[0], crank.phi, c1);
    let rod_body = add_link_body(&mut b, "rod", bodies[1], rod.phi, c2);
    let slider_body = add_link_body(&mut b, "slider", bodies[2], [0.0; 3], c3);
    let dimensions = Dimensions {
        r,
        l,
        a_cg,
        b_cg,
        d_slider,
    };
    let joints = slider_crank_joints(&mut b, [crank_body, rod_body, slider_body], &dimensions);
    driven(
        b,
        &joints,
        theta,
        Reactions {
            forces: vec![v3(f_o), v3(f_a), v3(f_b), v3([0.0, side])],
            torques: vec![
                Vec3::zeros(),
                Vec3::zeros(),
                Vec3::zeros(),
                Vec3::new(0.0, 0.0, moment),
            ],
            effort: torque,
            force_scale: force_scale(G * s, &[(bodies[0], c1), (bodies[1], c2), (bodies[2], c3)]),
            size: l,
        },
    )
}

// ---------------------------------------------------------------------------
// Four-bar
// ---------------------------------------------------------------------------

/// Crank O2-A 0.10 m, coupler A-B 0.35 m, rocker O4-B 0.25 m, ground O2-O4
/// 0.30 m along x, centres of mass at 0.3, 0.4, 0.6 of each link from its
/// first end, gravity -y, the open branch (B above the ground line).
/// Joints: crank and rocker pivots revolute, coupler-crank universal (arms
/// the crank's z and the coupler's in-plane normal), coupler-rocker ball:
/// not redundant.
///
/// Kinematics: B is the intersection of the circles about A (radius b) and
/// O4 (radius c) above the line A-O4; the loop A + b e(th3) = O4 + c e(th4)
/// gives b w3 e'(th3) - c w4 e'(th4) = -v_A and b al3 e'(th3) - c al4
/// e'(th4) = -a_A + b w3^2 e(th3) - c w4^2 e(th4).
///
/// Reactions (F_A ON the coupler BY the crank, F_B ON the coupler BY the
/// rocker): the coupler's F_A + F_B = m3 (a3 - g) and moment about c3 give
/// (B - A) x F_B = J3 al3 - (A - c3) x m3 (a3 - g); the rocker's moment
/// about O4, (B - O4) x (-F_B) + (c4 - O4) x m4 g = J4 al4 + (c4 - O4) x m4
/// a4; two equations for F_B. Then F_O4 = m4 (a4 - g) + F_B on the rocker,
/// F_O2 = m2 (a2 - g) + F_A on the crank, T = A x F_A + c2 x m2 (a2 - g).
fn four_bar(theta: f64, scale: Scale) -> (Reactions, Reactions) {
    let s = scale.length;
    let (la, lb, lc, ld) = (0.10 * s, 0.35 * s, 0.25 * s, 0.30 * s);
    let kappa = [0.3, 0.4, 0.6];
    let g = [0.0, -G * s];
    let bodies = scale.bodies([
        (0.5, [1.0e-4, 6.0e-4, 6.5e-4]),
        (0.8, [2.0e-4, 8.0e-3, 8.1e-3]),
        (0.6, [1.5e-4, 3.0e-3, 3.1e-3]),
    ]);
    let o4 = Point::at([ld, 0.0]);
    let crank = Link {
        phi: [theta, W, 0.0],
        origin: Point::FIXED,
    };
    let a = crank.point(la);
    let to = sub(o4.p, a.p);
    let dist = norm(to);
    let along = (lb * lb - lc * lc + dist * dist) / (2.0 * dist);
    let h = (lb * lb - along * along).sqrt();
    let mut bp = add(a.p, mul(along / dist, to));
    let up = mul(h / dist, perp(to));
    bp = if add(bp, up)[1] > sub(bp, up)[1] {
        add(bp, up)
    } else {
        sub(bp, up)
    };
    let (th3, th4) = (
        (bp[1] - a.p[1]).atan2(bp[0] - a.p[0]),
        (bp[1] - o4.p[1]).atan2(bp[0] - o4.p[0]),
    );
    let (u, v) = (mul(lb, perp(e(th3))), mul(-lc, perp(e(th4))));
    let (w3, w4) = solve2(u, v, mul(-1.0, a.v));
    let rhs = add(
        mul(-1.0, a.a),
        sub(mul(lb * w3 * w3, e(th3)), mul(lc * w4 * w4, e(th4))),
    );
    let (al3, al4) = solve2(u, v, rhs);
    let coupler = Link {
        phi: [th3, w3, al3],
        origin: a,
    };
    let rocker = Link {
        phi: [th4, w4, al4],
        origin: o4,
    };
    let (b_c, b_r) = (coupler.point(lb), rocker.point(lc));
    assert!(norm(sub(b_c.p, b_r.p)) < 1e-12 * s, "the loop closes");
    assert!(
        norm(sub(b_c.a, b_r.a)) < 1e-9 * s * W * W,
        "and moves as one"
    );
    let c2 = crank.point(kappa[0] * la);
    let c3 = coupler.point(kappa[1] * lb);
    let c4 = rocker.point(kappa[2] * lc);
    let [m2, m3, m4] = bodies.map(|b| b.mass);
    let (j3, j4) = (bodies[1].inertia[2], bodies[2].inertia[2]);
    let m3ag = mul(m3, sub(c3.a, g));
    let r1 = j3 * al3 - cross(sub(a.p, c3.p), m3ag);
    let r2 = -(j4 * al4 + cross(sub(c4.p, o4.p), mul(m4, sub(c4.a, g))));
    // (B - A) x F = r1, (B - O4) x F = r2: F = (r1 (B - O4) - r2 (B - A)) / det.
    let (ba, bo) = (sub(bp, a.p), sub(bp, o4.p));
    let det = cross(ba, bo);
    let f_b = mul(1.0 / det, sub(mul(r1, bo), mul(r2, ba)));
    let f_a = sub(m3ag, f_b);
    let f_o4 = add(mul(m4, sub(c4.a, g)), f_b);
    let m2ag = mul(m2, sub(c2.a, g));
    let f_o2 = add(m2ag, f_a);
    let torque = cross(a.p, f_a) + cross(c2.p, m2ag);

    let mut b = ModelBuilder::new();
    b.gravity(v3(g));
    let crank_body = add_link_body(&mut b, "crank", bodies[0], crank.phi, c2);
    let coupler_body = add_link_body(&mut b, "coupler", bodies[1], coupler.phi, c3);
    let rocker_body = add_link_body(&mut b, "rocker", bodies[2], rocker.phi, c4);
    let id = Rot::identity();
    let x_at = |k: f64| Vec3::new(k, 0.0, 0.0);
    let g2 = b
        .add_marker("ground_O2", b.ground(), Vec3::zeros(), id)
        .unwrap();
    let g4 = b.add_marker("ground_O4", b.ground(), v3(o4.p), id).unwrap();
    let crank_o = b
        .add_marker("crank_O", crank_body, x_at(-kappa[0] * la), id)
        .unwrap();
    let crank_a = b
        .add_marker("crank_A", crank_body, x_at((1.0 - kappa[0]) * la), id)
        .unwrap();
    let coupler_a = b
        .add_axis_marker("coupler_A", coupler_body, x_at(-kappa[1] * lb), Vec3::y())
        .unwrap();
    let coupler_b = b
        .add_marker("coupler_B", coupler_body, x_at((1.0 - kappa[1]) * lb), id)
        .unwrap();
    let rocker_o = b
        .add_marker("rocker_O", rocker_body, x_at(-kappa[2] * lc), id)
        .unwrap();
    let rocker_b = b
        .add_marker("rocker_B", rocker_body, x_at((1.0 - kappa[2]) * lc), id)
        .unwrap();
    let joints = [
        b.revolute("crank_pivot", crank_o, g2).unwrap(),
        b.revolute("rocker_pivot", rocker_o, g4).unwrap(),
        b.add_joint("coupler_A", JointKind::Universal, coupler_a, crank_a)
            .unwrap(),
        b.ball("coupler_B", coupler_b, rocker_b).unwrap(),
    ];
    driven(
        b,
        &joints,
        theta,
        Reactions {
            forces: vec![v3(f_o2), v3(f_o4), v3(f_a), v3(f_b)],
            torques: vec![Vec3::zeros(); 4],
            effort: torque,
            force_scale: force_scale(G * s, &[(bodies[0], c2), (bodies[1], c3), (bodies[2], c4)]),
            size: lb,
        },
    )
}

// ---------------------------------------------------------------------------
// The properties
// ---------------------------------------------------------------------------

type Mechanism = fn(f64, Scale) -> (Reactions, Reactions);

const MECHANISMS: [(&str, Mechanism); 3] = [
    ("pendulum", pendulum),
    ("slider-crank", slider_crank),
    ("four-bar", four_bar),
];

/// `got` against `want` (forces and torques, in `want`'s units): each force
/// within `tol` of F, each torque and the driver torque within `tol` F size.
fn compare(what: &str, got: &Reactions, want: &Reactions, tol: f64) -> Result<(), TestCaseError> {
    let (f, t) = (want.force_scale, want.force_scale * want.size);
    for (k, (a, b)) in got.forces.iter().zip(&want.forces).enumerate() {
        prop_assert!(
            (a - b).norm() <= tol * f,
            "{what}: joint {k} force {a:?} vs {b:?} (|diff| {:e} > {tol:e} x {f:e} N)",
            (a - b).norm()
        );
    }
    for (k, (a, b)) in got.torques.iter().zip(&want.torques).enumerate() {
        prop_assert!(
            (a - b).norm() <= tol * t,
            "{what}: joint {k} torque {a:?} vs {b:?} (|diff| {:e} > {tol:e} x {t:e} N m)",
            (a - b).norm()
        );
    }
    prop_assert!(
        (got.effort - want.effort).abs() <= tol * t,
        "{what}: driver torque {} vs {}",
        got.effort,
        want.effort
    );
    Ok(())
}

fn config() -> Config {
    Config {
        cases: std::env::var("PROPTEST_CASES")
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(32),
        rng_seed: RngSeed::Fixed(
            std::env::var("PROPTEST_RNG_SEED")
                .ok()
                .and_then(|s| s.parse().ok())
                .unwrap_or(0x0017_5ca1e),
        ),
        failure_persistence: None,
        ..Config::default()
    }
}

proptest! {
    #![proptest_config(config())]

    /// Units of mass 1e-6..1e6 and of length 1e-3..1e3 change the reactions
    /// by the units' factors and nothing else, to 1e-12 of the force scale.
    #[test]
    fn reactions_do_not_depend_on_the_units(
        log_mass in -6.0..6.0_f64,
        log_length in -3.0..3.0_f64,
        theta in 0.3..(TAU - 0.3),
    ) {
        let (f, s) = (10f64.powf(log_mass), 10f64.powf(log_length));
        let scaled = Scale { mass: f, length: s, ratios: [1.0; 3] };
        for (name, mechanism) in MECHANISMS {
            let (base, base_closed) = mechanism(theta, Scale::BASE);
            let (got, closed) = mechanism(theta, scaled);
            // Back to the base units: forces / (f s), torques / (f s^2).
            let back = Reactions {
                forces: got.forces.iter().map(|x| x / (f * s)).collect(),
                torques: got.torques.iter().map(|x| x / (f * s * s)).collect(),
                effort: got.effort / (f * s * s),
                ..base.clone()
            };
            compare(&format!("{name} in units 1/{f:e} kg, 1/{s:e} m"), &back, &base, 1e-12)?;
            compare(&format!("{name}, base units, closed form"), &base, &base_closed, 1e-12)?;
            compare(&format!("{name} in units 1/{f:e} kg, 1/{s:e} m, closed form"), &got, &closed, 1e-12)?;
        }
    }

    /// Each body's mass and inertia times 10^-6..10^6 (ratios up to 1e12):
    /// the mechanism assembles and its reactions are the closed forms for
    /// those masses, to 1e-10 of the force scale.
    #[test]
    fn mass_ratios_up_to_1e12_give_the_closed_form_reactions(
        log_ratios in prop::array::uniform3(-6.0..6.0_f64),
        theta in 0.3..(TAU - 0.3),
    ) {
        let ratios = log_ratios.map(|k| 10f64.powf(k));
        for (name, mechanism) in MECHANISMS {
            let (got, closed) = mechanism(theta, Scale { ratios, ..Scale::BASE });
            compare(&format!("{name} with mass ratios {ratios:?}"), &got, &closed, 1e-10)?;
        }
    }
}
