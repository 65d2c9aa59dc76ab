//! The planar slider-crank of `slider_crank.rs` and
//! `planar_mechanisms.rs`: dimensions, masses, and its closed forms: the
//! textbook slider kinematics and a planar Newton-Euler analysis of the
//! three links done by hand (every pin force, the slide's side force and
//! moment, the driving torque), on exact second-order jets of the motion.
#![allow(dead_code)]

use super::jet::Jet;
use multibody::{BodyId, JointId, JointKind, ModelBuilder, Rot, Vec3};

pub const R: f64 = 0.08; // crank radius O-A [m]
pub const L: f64 = 0.30; // rod length A-B [m]
pub const A_CG: f64 = 0.03; // crank centre of mass from O along O-A [m]
pub const B_CG: f64 = 0.11; // rod centre of mass from A along A-B [m]
pub const D_SLIDER: [f64; 2] = [0.015, 0.02]; // slider centre of mass minus wrist pin B [m]
pub const M1: f64 = 1.2;
pub const M2: f64 = 0.7;
pub const M3: f64 = 0.9;
pub const J1: [f64; 3] = [1.0e-3, 2.0e-3, 2.5e-3];
pub const J2: [f64; 3] = [1.0e-4, 5.3e-3, 5.3e-3]; // rod body x along the rod
pub const J3: [f64; 3] = [4.0e-4, 5.0e-4, 6.0e-4];
pub const OMEGA: f64 = 12.0; // crank speed [rad/s]
pub const THETA0: f64 = 0.3; // crank angle at t = 0 [rad]
pub const G: f64 = 9.81; // gravity along -y (in the plane of motion)

pub type V2 = [f64; 2];
pub fn cross2(a: V2, b: V2) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}
pub fn v3(a: V2) -> Vec3 {
    Vec3::new(a[0], a[1], 0.0)
}

/// The lengths of a planar slider-crank: crank radius O-A, rod A-B, the
/// crank's centre of mass from O along O-A, the rod's from A along A-B, and
/// the slider's centre of mass minus the wrist pin B [m].
pub struct Dimensions {
    pub r: f64,
    pub l: f64,
    pub a_cg: f64,
    pub b_cg: f64,
    pub d_slider: V2,
}

/// The dimensions of this module's slider-crank.
pub const DIMENSIONS: Dimensions = Dimensions {
    r: R,
    l: L,
    a_cg: A_CG,
    b_cg: B_CG,
    d_slider: D_SLIDER,
};

/// The joints of a planar slider-crank on `[crank, rod, slider]` (bodies x
/// along O-A, along A-B, and of the slider any), counted to be
/// non-redundant: the crank pivot about z at the origin (revolute, 5), the
/// crank pin (universal, 4; cross arms z of the crank and the rod's
/// in-plane normal, body y), the wrist pin (ball, 3), the slide along x
/// through the origin (prismatic, 5). Returns them in that order.
pub fn slider_crank_joints(
    b: &mut ModelBuilder,
    [crank, rod, slider]: [BodyId; 3],
    d: &Dimensions,
) -> [JointId; 4] {
    let id = Rot::identity();
    let x_at = |k: f64| Vec3::new(k, 0.0, 0.0);
    let (crank_a, pivot) = super::crank_pivot(b, crank, d.r, d.a_cg);
    let g_slide = b
        .add_axis_marker("ground_slide", b.ground(), Vec3::zeros(), Vec3::x())
        .unwrap();
    let rod_a = b
        .add_axis_marker("rod_A", rod, x_at(-d.b_cg), Vec3::y())
        .unwrap();
    let rod_b = b.add_marker("rod_B", rod, x_at(d.l - d.b_cg), id).unwrap();
    let slider_b = b
        .add_marker("slider_B", slider, -v3(d.d_slider), id)
        .unwrap();
    let slider_slide = b
        .add_axis_marker("slider_slide", slider, -v3(d.d_slider), Vec3::x())
        .unwrap();
    [
        pivot,
        b.add_joint("crank_pin", JointKind::Universal, rod_a, crank_a)
            .unwrap(),
        b.ball("wrist_pin", rod_b, slider_b).unwrap(),
        b.prismatic("slide", slider_slide, g_slide).unwrap(),
    ]
}

// ---------------------------------------------------------------------------
// Closed forms
// ---------------------------------------------------------------------------

/// Textbook slider position, velocity, acceleration at crank angle `th`
/// (constant crank speed OMEGA).
pub fn slider_closed_form(th: f64) -> [f64; 3] {
    let (s, c) = th.sin_cos();
    let q = (L * L - R * R * s * s).sqrt();
    let x = R * c + q;
    let xd = -R * OMEGA * s - R * R * OMEGA * s * c / q;
    let xdd = -R * OMEGA * OMEGA * c
        - OMEGA * OMEGA * (R * R * (2.0 * th).cos() / q + R.powi(4) * s * s * c * c / q.powi(3));
    [x, xd, xdd]
}

/// The planar Newton-Euler solution of the three links (9 equations, 9 unknowns).
#[derive(Debug)]
pub struct NewtonEuler {
    /// pin A (crank-pin centre), B (wrist pin), crank and rod centres of mass
    pub a: V2,
    pub b: V2,
    /// rod angle and its derivatives
    pub beta: [f64; 3],
    /// force ON the crank BY the ground at O
    pub f_o: V2,
    /// force ON the rod BY the crank at A
    pub f_a: V2,
    /// force ON the rod BY the slider at B
    pub f_b: V2,
    /// force ON the slider BY the ground, perpendicular to the slide (y)
    pub side_force: f64,
    /// moment about z ON the slider BY the ground, about the wrist pin B
    /// (the slide's line and its marker pass through B)
    pub slide_moment: f64,
    /// driving torque ON the crank about z
    pub torque: f64,
}

pub fn planar_newton_euler(th: f64) -> NewtonEuler {
    let t = Jet {
        v: th,
        d: OMEGA,
        dd: 0.0,
    };
    let (c, s) = (t.cos(), t.sin());
    let a = [R * c, R * s];
    let x = R * c + (Jet::cst(L * L) - (R * R) * (s * s)).sqrt();
    let b = [x, Jet::cst(0.0)];
    let u = [(1.0 / L) * (b[0] - a[0]), (1.0 / L) * (b[1] - a[1])];
    let c1 = [A_CG * c, A_CG * s];
    let c2 = [a[0] + B_CG * u[0], a[1] + B_CG * u[1]];
    // u' = beta' u_perp, u'' = beta'' u_perp - beta'^2 u, u_perp = (-u_y, u_x)
    let beta = u[1].v.atan2(u[0].v);
    let beta_d = -u[1].v * u[0].d + u[0].v * u[1].d;
    let beta_dd = -u[1].v * u[0].dd + u[0].v * u[1].dd;
    let g = [0.0, -G];
    let a1 = [c1[0].dd, c1[1].dd];
    let a2 = [c2[0].dd, c2[1].dd];
    let val = |p: [Jet; 2]| [p[0].v, p[1].v];
    let (av, bv, c1v, c2v) = (val(a), val(b), val(c1), val(c2));
    // Slider (translation only, no x force from the slide): m3 x'' = -F_Bx.
    let f_bx = -M3 * x.dd;
    // Rod: F_A + F_B + m2 g = m2 a2 and J2 beta'' = (A-c2) x F_A + (B-c2) x F_B,
    // i.e. (B - A) x F_B = J2 beta'' - (A - c2) x m2 (a2 - g).
    let m2ag = [M2 * (a2[0] - g[0]), M2 * (a2[1] - g[1])];
    let rhs = J2[2] * beta_dd - cross2([av[0] - c2v[0], av[1] - c2v[1]], m2ag);
    let ba = [bv[0] - av[0], bv[1] - av[1]];
    let f_by = (rhs + ba[1] * f_bx) / ba[0];
    let f_b = [f_bx, f_by];
    let f_a = [m2ag[0] - f_b[0], m2ag[1] - f_b[1]];
    // Slider y: 0 = -F_By + N + m3 g_y; moments about its centre of mass c3
    // (the slide's force N y and moment M act at B):
    // 0 = (B - c3) x (-F_B) + (B - c3) x (N y) + M.
    let side_force = f_by - M3 * g[1];
    let slide_moment = cross2([-D_SLIDER[0], -D_SLIDER[1]], [f_b[0], f_b[1] - side_force]);
    // Crank about the fixed O (alpha = 0, c1 x a1 = 0): T + A x (-F_A) + c1 x m1 g = 0.
    let torque = cross2(av, f_a) - cross2(c1v, [M1 * g[0], M1 * g[1]]);
    let f_o = [M1 * (a1[0] - g[0]) + f_a[0], M1 * (a1[1] - g[1]) + f_a[1]];
    NewtonEuler {
        a: av,
        b: bv,
        beta: [beta, beta_d, beta_dd],
        f_o,
        f_a,
        f_b,
        side_force,
        slide_moment,
        torque,
    }
}
