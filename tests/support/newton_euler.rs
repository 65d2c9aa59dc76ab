#![allow(dead_code)]
#![allow(
    clippy::too_many_arguments,
    clippy::needless_range_loop,
    clippy::field_reassign_with_default,
    clippy::useless_vec
)]
//! Independent reference computation of the joint reactions of the Ranotor
//! steam expander (12 rigid bodies), by body-by-body Newton-Euler equations
//! with the joint reactions as unknowns, solved by dense least squares (SVD).
//!
//! This is deliberately *not* a Lagrange-multiplier / constraint-Jacobian
//! solver: the motion is taken from the closed-form kinematics of
//! `shared/spec/expander.md`, differentiated exactly (second-order Taylor
//! jets, i.e. forward-mode automatic differentiation, on the analytic
//! positions), and the 72 Newton-Euler equations (6 per body, ground frame N,
//! moments about each body's centre of mass) are written with 67 unknown
//! reaction components:
//!
//! | joint | unknowns | meaning (ON first BY second) |
//! |---|---|---|
//! | shaft-ground revolute at O | 6 | force (3), moment x, y, and the brake torque T_zz about z |
//! | plate-shaft revolute at O, axis n | 5 | force (3), moment (2) perpendicular to n |
//! | gear | 1 | tooth force F_t e_t ON the plate at the pitch point C |
//! | rod-plate balls | 5 x 3 | force ON rod i BY the plate |
//! | rod-piston balls | 5 x 3 | force ON rod i BY piston i |
//! | piston-cylinder prismatic | 5 x 5 | force x, y and moment (3) ON piston BY cylinder |
//!
//! The 5 rod-spin equations are identically 0 = 0 (zero-spin rods, ball
//! forces through the rod axis), so the rank must be 67 and the residual zero.
//!
//! Gear sign convention: e_t = Rz(phi) e_x. At the pitch point
//! C = -(R_c / cos(alpha/2)) u one has n . (C x e_t) = +R_c > 0 at every phi,
//! so F_t > 0 means a positive moment about the plate axis n, as the spec
//! asks; no flip is needed (checked by a test).
//!
//! Only nalgebra 0.35 and std are used.

use nalgebra::{DMatrix, DVector, Matrix3, Vector3};
use std::f64::consts::PI;

// ---------------------------------------------------------------------------
// Parameters
// ---------------------------------------------------------------------------

/// Model parameters (SI units, angles in radians). Defaults are the spec's.
#[derive(Clone, Debug)]
pub struct Params {
    pub m_shaft: f64,
    /// principal inertias (Jxx, Jyy, Jzz) about the CoM, body z = shaft axis
    pub j_shaft: [f64; 3],
    pub m_plate: f64,
    /// principal inertias in the plate frame W (z = plate normal)
    pub j_plate: [f64; 3],
    pub m_piston: f64,
    /// principal inertias, piston body frame = ground axes
    pub j_piston: [f64; 3],
    pub m_rod: f64,
    /// principal inertias, rod z along its axis; Jxx must equal Jyy
    pub j_rod: [f64; 3],
    /// rod length between the ball centres [m]
    pub l_pr: f64,
    /// plate tilt angle [rad]
    pub alpha: f64,
    /// plate ball radius R [m]
    pub r: f64,
    /// gear pitch radius R_c [m]
    pub r_c: f64,
    /// bore D [m]
    pub bore: f64,
    /// gravity [m/s^2], acting along -z
    pub g: f64,
}

impl Default for Params {
    fn default() -> Self {
        let r = 0.0585;
        Params {
            m_shaft: 1.565,
            j_shaft: [21e-3, 21e-3, 1e-3],
            m_plate: 1.639,
            j_plate: [3e-3, 3e-3, 6e-3],
            m_piston: 0.408,
            j_piston: [0.437e-3, 0.437e-3, 0.093e-3],
            m_rod: 0.465,
            j_rod: [0.754e-3, 0.754e-3, 0.034e-3],
            l_pr: 0.2,
            alpha: 20.0_f64.to_radians(),
            r,
            r_c: 1.5 * r,
            bore: 0.04,
            g: 9.81,
        }
    }
}

impl Params {
    /// Cylinder axis radius y_cyl = R (1 + cos alpha) / 2.
    pub fn y_cyl(&self) -> f64 {
        self.r * (1.0 + self.alpha.cos()) / 2.0
    }
    /// Piston area A = pi D^2 / 4.
    pub fn piston_area(&self) -> f64 {
        PI * self.bore * self.bore / 4.0
    }
    /// Sum of the 12 body masses.
    pub fn total_mass(&self) -> f64 {
        self.m_shaft + self.m_plate + 5.0 * (self.m_piston + self.m_rod)
    }
    /// theta_i = 90 deg + 72 deg * i, i = 0..4 (i = 0 is the spec's piston 1).
    pub fn theta(i: usize) -> f64 {
        (90.0 + 72.0 * i as f64).to_radians()
    }
}

use crate::support::jet::Jet;

type JVec = [Jet; 3];
type JMat = [[Jet; 3]; 3];

fn jm_mul(a: &JMat, b: &JMat) -> JMat {
    let mut out = [[Jet::cst(0.0); 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            let mut s = Jet::cst(0.0);
            for k in 0..3 {
                s = s + a[i][k] * b[k][j];
            }
            out[i][j] = s;
        }
    }
    out
}

fn jm_vec(a: &JMat, x: &Vector3<f64>) -> JVec {
    let mut out = [Jet::cst(0.0); 3];
    for i in 0..3 {
        out[i] = a[i][0].scale(x[0]) + a[i][1].scale(x[1]) + a[i][2].scale(x[2]);
    }
    out
}

fn jm_split(a: &JMat) -> (Matrix3<f64>, Matrix3<f64>, Matrix3<f64>) {
    let m0 = Matrix3::from_fn(|i, j| a[i][j].v);
    let m1 = Matrix3::from_fn(|i, j| a[i][j].d);
    let m2 = Matrix3::from_fn(|i, j| a[i][j].dd);
    (m0, m1, m2)
}

fn jv_split(v: &JVec) -> (Vector3<f64>, Vector3<f64>, Vector3<f64>) {
    (
        Vector3::new(v[0].v, v[1].v, v[2].v),
        Vector3::new(v[0].d, v[1].d, v[2].d),
        Vector3::new(v[0].dd, v[1].dd, v[2].dd),
    )
}

/// vee of (the antisymmetric part of) a 3x3 matrix.
fn vee(s: &Matrix3<f64>) -> Vector3<f64> {
    Vector3::new(
        0.5 * (s[(2, 1)] - s[(1, 2)]),
        0.5 * (s[(0, 2)] - s[(2, 0)]),
        0.5 * (s[(1, 0)] - s[(0, 1)]),
    )
}

pub fn rot_z(a: f64) -> Matrix3<f64> {
    let (s, c) = a.sin_cos();
    Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

pub fn rot_x(a: f64) -> Matrix3<f64> {
    let (s, c) = a.sin_cos();
    Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c)
}

// ---------------------------------------------------------------------------
// Kinematics
// ---------------------------------------------------------------------------

/// Positions, velocities, accelerations (ground frame N) at one instant.
#[derive(Clone, Debug)]
pub struct Kinematics {
    pub phi: f64,
    pub omega: f64,
    pub omega_dot: f64,
    pub shaft_rot: Matrix3<f64>,
    pub shaft_omega: Vector3<f64>,
    pub shaft_alpha: Vector3<f64>,
    /// W = Rz(phi) Rx(alpha) Rz(-phi)
    pub plate_rot: Matrix3<f64>,
    pub plate_omega: Vector3<f64>,
    pub plate_alpha: Vector3<f64>,
    /// plate normal n = T e_z
    pub plate_normal: Vector3<f64>,
    /// T = Rz(phi) Rx(alpha)
    pub tilted_rot: Matrix3<f64>,
    /// gear pitch point C and tangent e_t
    pub pitch_point: Vector3<f64>,
    pub gear_tangent: Vector3<f64>,
    pub plate_ball: [[Vector3<f64>; 3]; 5],
    pub piston: [[Vector3<f64>; 3]; 5],
    pub rod_com: [[Vector3<f64>; 3]; 5],
    /// unit rod axis u (plate ball -> piston ball) and its derivatives
    pub rod_axis: [[Vector3<f64>; 3]; 5],
    pub rod_omega: [Vector3<f64>; 5],
    pub rod_alpha: [Vector3<f64>; 5],
}

/// Kinematics for shaft angle phi, speed omega and angular acceleration
/// omega_dot (the spec's cases have omega_dot = 0).
pub fn kinematics(p: &Params, phi: f64, omega: f64, omega_dot: f64) -> Kinematics {
    let ph = Jet {
        v: phi,
        d: omega,
        dd: omega_dot,
    };
    let (c, s) = (ph.cos(), ph.sin());
    let z0 = Jet::cst(0.0);
    let o1 = Jet::cst(1.0);
    let rz: JMat = [[c, -s, z0], [s, c, z0], [z0, z0, o1]];
    let rzt: JMat = [[c, s, z0], [-s, c, z0], [z0, z0, o1]];
    let rx = rot_x(p.alpha);
    let rxj: JMat = [
        [
            Jet::cst(rx[(0, 0)]),
            Jet::cst(rx[(0, 1)]),
            Jet::cst(rx[(0, 2)]),
        ],
        [
            Jet::cst(rx[(1, 0)]),
            Jet::cst(rx[(1, 1)]),
            Jet::cst(rx[(1, 2)]),
        ],
        [
            Jet::cst(rx[(2, 0)]),
            Jet::cst(rx[(2, 1)]),
            Jet::cst(rx[(2, 2)]),
        ],
    ];
    let tj = jm_mul(&rz, &rxj);
    let wj = jm_mul(&tj, &rzt);

    // shaft
    let (zr0, zr1, zr2) = jm_split(&rz);
    let shaft_omega = vee(&(zr1 * zr0.transpose()));
    let shaft_alpha = vee(&(zr2 * zr0.transpose() + zr1 * zr1.transpose()));

    // plate: Omega~ = W' W^T, d/dt Omega~ = W'' W^T + W' W'^T
    let (w0, w1, w2) = jm_split(&wj);
    let plate_omega = vee(&(w1 * w0.transpose()));
    let plate_alpha = vee(&(w2 * w0.transpose() + w1 * w1.transpose()));
    let (t0, _, _) = jm_split(&tj);
    let n = t0 * Vector3::z();

    // gear
    let ez = Vector3::z();
    let u = (ez - n).normalize();
    let pitch_point = -(p.r_c / (p.alpha / 2.0).cos()) * u;
    let gear_tangent = rot_z(phi) * Vector3::x();

    let ycyl = p.y_cyl();
    let l = p.l_pr;
    let zero3 = [Vector3::zeros(); 3];
    let mut plate_ball = [zero3; 5];
    let mut piston = [zero3; 5];
    let mut rod_com = [zero3; 5];
    let mut rod_axis = [zero3; 5];
    let mut rod_omega = [Vector3::zeros(); 5];
    let mut rod_alpha = [Vector3::zeros(); 5];
    for i in 0..5 {
        let th = Params::theta(i);
        let bw = Vector3::new(p.r * th.cos(), p.r * th.sin(), 0.0);
        let b = jm_vec(&wj, &bw);
        let px = Jet::cst(ycyl * th.cos());
        let py = Jet::cst(ycyl * th.sin());
        let dx = px - b[0];
        let dy = py - b[1];
        let dz2 = Jet::cst(l * l) - dx * dx - dy * dy;
        assert!(dz2.v > 0.0, "rod cannot reach the cylinder axis");
        let pz = b[2] + dz2.sqrt(); // root above the plate
        let pj: JVec = [px, py, pz];
        let uj: JVec = [
            (pj[0] - b[0]).scale(1.0 / l),
            (pj[1] - b[1]).scale(1.0 / l),
            (pj[2] - b[2]).scale(1.0 / l),
        ];
        let cj: JVec = [
            (pj[0] + b[0]).scale(0.5),
            (pj[1] + b[1]).scale(0.5),
            (pj[2] + b[2]).scale(0.5),
        ];
        let (b0, b1, b2) = jv_split(&b);
        let (p0, p1, p2) = jv_split(&pj);
        let (u0, u1, u2) = jv_split(&uj);
        let (c0, c1, c2) = jv_split(&cj);
        plate_ball[i] = [b0, b1, b2];
        piston[i] = [p0, p1, p2];
        rod_com[i] = [c0, c1, c2];
        rod_axis[i] = [u0, u1, u2];
        // zero spin: omega = u x u', alpha = d/dt(u x u') = u x u''
        rod_omega[i] = u0.cross(&u1);
        rod_alpha[i] = u0.cross(&u2);
    }

    Kinematics {
        phi,
        omega,
        omega_dot,
        shaft_rot: zr0,
        shaft_omega,
        shaft_alpha,
        plate_rot: w0,
        plate_omega,
        plate_alpha,
        plate_normal: n,
        tilted_rot: t0,
        pitch_point,
        gear_tangent,
        plate_ball,
        piston,
        rod_com,
        rod_axis,
        rod_omega,
        rod_alpha,
    }
}

// ---------------------------------------------------------------------------
// Reactions
// ---------------------------------------------------------------------------

/// Joint reactions, all in the ground frame N, SI units. "ON a BY b".
#[derive(Clone, Debug)]
pub struct Reactions {
    /// lateral force ON piston i BY cylinder, along (cos th_i, sin th_i, 0)
    pub lateral_radial_n: [f64; 5],
    /// lateral force ON piston i BY cylinder, along (-sin th_i, cos th_i, 0)
    pub lateral_tangential_n: [f64; 5],
    /// lateral force vector ON piston i BY cylinder (z component is 0)
    pub piston_lateral_force_n: [[f64; 3]; 5],
    /// moment ON piston i BY cylinder, about the ball centre
    pub piston_moment_nm: [[f64; 3]; 5],
    /// T_zz: torque ON the shaft BY the brake about +z
    pub brake_torque_nm: f64,
    /// F_t: tooth force ON the plate BY the case gear, along e_t at C;
    /// positive <=> positive moment about n
    pub gear_tooth_force_n: f64,
    /// F_t e_t (ON the plate); the ground gets the opposite
    pub gear_tooth_force_vec_n: [f64; 3],
    pub gear_pitch_point_m: [f64; 3],
    pub gear_tangent: [f64; 3],
    /// force ON the shaft BY the ground at O
    pub shaft_bearing_force_n: [f64; 3],
    /// moment ON the shaft BY the ground revolute at O, WITHOUT the brake:
    /// [Mx, My, 0]
    pub shaft_bearing_moment_nm: [f64; 3],
    /// moment ON the shaft BY the ground at O INCLUDING the brake:
    /// [Mx, My, T_zz]
    pub shaft_bearing_moment_with_brake_nm: [f64; 3],
    /// force ON the plate BY the shaft at O
    pub plate_bearing_force_n: [f64; 3],
    /// moment ON the plate BY the shaft at O (perpendicular to n)
    pub plate_bearing_moment_nm: [f64; 3],
    /// force ON rod i BY the plate (at plate ball i)
    pub rod_plate_ball_force_n: [[f64; 3]; 5],
    /// force ON rod i BY piston i (at piston ball i)
    pub rod_piston_ball_force_n: [[f64; 3]; 5],
    pub piston_z_m: [f64; 5],
    pub piston_vz_mps: [f64; 5],
    pub piston_az_mps2: [f64; 5],
    /// gas force on piston i along z: -p_i A
    pub gas_force_n: [f64; 5],
    /// d/dt of the total kinetic energy (from kinematics)
    pub kinetic_energy_rate_w: f64,
    /// sum_i (-p_i A) vz_i
    pub gas_power_w: f64,
    /// sum_k m_k g_vec . v_k
    pub gravity_power_w: f64,
    /// sum_k m_k a_k
    pub momentum_rate_n: [f64; 3],
    /// |A x - b| / max(|b|, 1e-300)
    pub residual: f64,
    /// |A x - b|
    pub residual_abs: f64,
    /// numerical rank of the 72 x 67 matrix (tolerance 1e-9 * sigma_max)
    pub rank: usize,
    pub sigma_max: f64,
    /// smallest of the 67 singular values
    pub sigma_min: f64,
}

pub const N_EQ: usize = 72;
pub const N_UNK: usize = 67;

const BODY_SHAFT: usize = 0;
const BODY_PLATE: usize = 1;
fn body_piston(i: usize) -> usize {
    2 + i
}
fn body_rod(i: usize) -> usize {
    7 + i
}
const C_FSG: usize = 0; // 3
const C_MSG: usize = 3; // 3 (z = brake)
const C_FPS: usize = 6; // 3
const C_MPS: usize = 9; // 2
const C_FT: usize = 11; // 1
fn c_frp(i: usize) -> usize {
    12 + 3 * i
}
fn c_frq(i: usize) -> usize {
    27 + 3 * i
}
fn c_cyl(i: usize) -> usize {
    42 + 5 * i
}

struct System {
    a: DMatrix<f64>,
    b: DVector<f64>,
}

impl System {
    /// unknown `col` times unit direction `dir`, applied to `body` at `arm`
    /// (point minus the body's CoM)
    fn force(&mut self, body: usize, col: usize, dir: Vector3<f64>, arm: Vector3<f64>) {
        let m = arm.cross(&dir);
        for k in 0..3 {
            self.a[(6 * body + k, col)] += dir[k];
            self.a[(6 * body + 3 + k, col)] += m[k];
        }
    }
    fn moment(&mut self, body: usize, col: usize, dir: Vector3<f64>) {
        for k in 0..3 {
            self.a[(6 * body + 3 + k, col)] += dir[k];
        }
    }
    /// Newton-Euler right-hand side: m a - F_known, I alpha + w x I w - M_known
    fn rhs(
        &mut self,
        body: usize,
        mass: f64,
        acc: Vector3<f64>,
        inertia: Matrix3<f64>,
        w: Vector3<f64>,
        wd: Vector3<f64>,
        f_known: Vector3<f64>,
        m_known: Vector3<f64>,
    ) {
        let f = mass * acc - f_known;
        let m = euler_moment(&inertia, &w, &wd) - m_known;
        for k in 0..3 {
            self.b[6 * body + k] = f[k];
            self.b[6 * body + 3 + k] = m[k];
        }
    }
}

fn arr(v: &Vector3<f64>) -> [f64; 3] {
    [v[0], v[1], v[2]]
}

/// Joint reactions at constant shaft speed `omega` [rad/s], shaft angle
/// `phi` [rad], cylinder pressures [Pa] (gas force -p_i A along z).
pub fn reactions(p: &Params, phi: f64, omega: f64, pressures_pa: [f64; 5]) -> Reactions {
    reactions_general(p, phi, omega, 0.0, pressures_pa)
}

/// As `reactions`, with a shaft angular acceleration `omega_dot` [rad/s^2].
pub fn reactions_general(
    p: &Params,
    phi: f64,
    omega: f64,
    omega_dot: f64,
    pressures_pa: [f64; 5],
) -> Reactions {
    let k = kinematics(p, phi, omega, omega_dot);
    let mut sys = System {
        a: DMatrix::zeros(N_EQ, N_UNK),
        b: DVector::zeros(N_EQ),
    };
    let e = [Vector3::x(), Vector3::y(), Vector3::z()];
    let o = Vector3::zeros();
    let gvec = Vector3::new(0.0, 0.0, -p.g);
    let area = p.piston_area();

    // --- unknowns ---------------------------------------------------------
    // shaft-ground at O
    for j in 0..3 {
        sys.force(BODY_SHAFT, C_FSG + j, e[j], o);
        sys.moment(BODY_SHAFT, C_MSG + j, e[j]);
    }
    // plate-shaft at O: force 3, moment 2 perpendicular to n (T x, T y)
    let t1 = k.tilted_rot * Vector3::x();
    let t2 = k.tilted_rot * Vector3::y();
    for j in 0..3 {
        sys.force(BODY_PLATE, C_FPS + j, e[j], o);
        sys.force(BODY_SHAFT, C_FPS + j, -e[j], o);
    }
    for (j, t) in [t1, t2].iter().enumerate() {
        sys.moment(BODY_PLATE, C_MPS + j, *t);
        sys.moment(BODY_SHAFT, C_MPS + j, -*t);
    }
    // gear tooth force ON the plate at C (reaction on the ground, not a body)
    sys.force(BODY_PLATE, C_FT, k.gear_tangent, k.pitch_point);
    for i in 0..5 {
        let b = k.plate_ball[i][0];
        let q = k.piston[i][0];
        let c = k.rod_com[i][0];
        for j in 0..3 {
            // ON rod BY plate at b; opposite ON plate (CoM O)
            sys.force(body_rod(i), c_frp(i) + j, e[j], b - c);
            sys.force(BODY_PLATE, c_frp(i) + j, -e[j], b);
            // ON rod BY piston at q; opposite ON piston (CoM q)
            sys.force(body_rod(i), c_frq(i) + j, e[j], q - c);
            sys.force(body_piston(i), c_frq(i) + j, -e[j], o);
        }
        // prismatic: force x, y and moment 3 ON piston BY cylinder
        sys.force(body_piston(i), c_cyl(i), e[0], o);
        sys.force(body_piston(i), c_cyl(i) + 1, e[1], o);
        for j in 0..3 {
            sys.moment(body_piston(i), c_cyl(i) + 2 + j, e[j]);
        }
    }

    // --- right-hand sides ---------------------------------------------------
    let diag = |j: &[f64; 3]| Matrix3::from_diagonal(&Vector3::new(j[0], j[1], j[2]));
    let i_shaft = k.shaft_rot * diag(&p.j_shaft) * k.shaft_rot.transpose();
    let i_plate = k.plate_rot * diag(&p.j_plate) * k.plate_rot.transpose();
    let i_piston = diag(&p.j_piston);
    sys.rhs(
        BODY_SHAFT,
        p.m_shaft,
        o,
        i_shaft,
        k.shaft_omega,
        k.shaft_alpha,
        p.m_shaft * gvec,
        o,
    );
    sys.rhs(
        BODY_PLATE,
        p.m_plate,
        o,
        i_plate,
        k.plate_omega,
        k.plate_alpha,
        p.m_plate * gvec,
        o,
    );
    let mut gas = [0.0; 5];
    let mut i_rods = [Matrix3::zeros(); 5];
    for i in 0..5 {
        gas[i] = -pressures_pa[i] * area;
        sys.rhs(
            body_piston(i),
            p.m_piston,
            k.piston[i][2],
            i_piston,
            o,
            o,
            p.m_piston * gvec + Vector3::new(0.0, 0.0, gas[i]),
            o,
        );
        let u = k.rod_axis[i][0];
        let uu = u * u.transpose();
        i_rods[i] = p.j_rod[0] * (Matrix3::identity() - uu) + p.j_rod[2] * uu;
        sys.rhs(
            body_rod(i),
            p.m_rod,
            k.rod_com[i][2],
            i_rods[i],
            k.rod_omega[i],
            k.rod_alpha[i],
            p.m_rod * gvec,
            o,
        );
    }

    // --- solve ----------------------------------------------------------------
    let svd = sys.a.clone().svd(true, true);
    let sigma_max = svd.singular_values.max();
    let sigma_min = svd.singular_values.min();
    let tol = 1e-9 * sigma_max;
    let rank = svd.rank(tol);
    let x = svd.solve(&sys.b, tol).expect("SVD solve");
    let res = &sys.a * &x - &sys.b;
    let residual_abs = res.norm();
    let residual = residual_abs / sys.b.norm().max(1e-300);

    // --- energy / momentum diagnostics ------------------------------------------
    let mut ke_rate = i_shaft_rate(&i_shaft, &k.shaft_omega, &k.shaft_alpha)
        + i_shaft_rate(&i_plate, &k.plate_omega, &k.plate_alpha);
    let mut grav_pow = 0.0;
    let mut gas_pow = 0.0;
    let mut mom = Vector3::zeros();
    for i in 0..5 {
        let (v, a) = (k.piston[i][1], k.piston[i][2]);
        ke_rate += p.m_piston * v.dot(&a);
        grav_pow += p.m_piston * gvec.dot(&v);
        gas_pow += gas[i] * v[2];
        mom += p.m_piston * a;
        let (v, a) = (k.rod_com[i][1], k.rod_com[i][2]);
        ke_rate += p.m_rod * v.dot(&a) + i_shaft_rate(&i_rods[i], &k.rod_omega[i], &k.rod_alpha[i]);
        grav_pow += p.m_rod * gvec.dot(&v);
        mom += p.m_rod * a;
    }

    // --- unpack -----------------------------------------------------------------
    let v3 = |c: usize| Vector3::new(x[c], x[c + 1], x[c + 2]);
    let msg = v3(C_MSG);
    let mps = x[C_MPS] * t1 + x[C_MPS + 1] * t2;
    let ft = x[C_FT];
    let mut r = Reactions {
        lateral_radial_n: [0.0; 5],
        lateral_tangential_n: [0.0; 5],
        piston_lateral_force_n: [[0.0; 3]; 5],
        piston_moment_nm: [[0.0; 3]; 5],
        brake_torque_nm: msg[2],
        gear_tooth_force_n: ft,
        gear_tooth_force_vec_n: arr(&(ft * k.gear_tangent)),
        gear_pitch_point_m: arr(&k.pitch_point),
        gear_tangent: arr(&k.gear_tangent),
        shaft_bearing_force_n: arr(&v3(C_FSG)),
        shaft_bearing_moment_nm: [msg[0], msg[1], 0.0],
        shaft_bearing_moment_with_brake_nm: arr(&msg),
        plate_bearing_force_n: arr(&v3(C_FPS)),
        plate_bearing_moment_nm: arr(&mps),
        rod_plate_ball_force_n: [[0.0; 3]; 5],
        rod_piston_ball_force_n: [[0.0; 3]; 5],
        piston_z_m: [0.0; 5],
        piston_vz_mps: [0.0; 5],
        piston_az_mps2: [0.0; 5],
        gas_force_n: gas,
        kinetic_energy_rate_w: ke_rate,
        gas_power_w: gas_pow,
        gravity_power_w: grav_pow,
        momentum_rate_n: arr(&mom),
        residual,
        residual_abs,
        rank,
        sigma_max,
        sigma_min,
    };
    for i in 0..5 {
        let th = Params::theta(i);
        let (fx, fy) = (x[c_cyl(i)], x[c_cyl(i) + 1]);
        r.lateral_radial_n[i] = fx * th.cos() + fy * th.sin();
        r.lateral_tangential_n[i] = -fx * th.sin() + fy * th.cos();
        r.piston_lateral_force_n[i] = [fx, fy, 0.0];
        r.piston_moment_nm[i] = [x[c_cyl(i) + 2], x[c_cyl(i) + 3], x[c_cyl(i) + 4]];
        r.rod_plate_ball_force_n[i] = arr(&v3(c_frp(i)));
        r.rod_piston_ball_force_n[i] = arr(&v3(c_frq(i)));
        r.piston_z_m[i] = k.piston[i][0][2];
        r.piston_vz_mps[i] = k.piston[i][1][2];
        r.piston_az_mps2[i] = k.piston[i][2][2];
    }
    r
}

/// Euler's rate of angular momentum about the CoM, ground frame:
/// dH/dt = I_N alpha + w x (I_N w).
pub fn euler_moment(i_n: &Matrix3<f64>, w: &Vector3<f64>, wd: &Vector3<f64>) -> Vector3<f64> {
    i_n * wd + w.cross(&(i_n * w))
}

/// d/dt (1/2 w^T I_N w) = w . (I_N alpha) for a rigid body (the w x I w
/// term is orthogonal to w).
fn i_shaft_rate(i_n: &Matrix3<f64>, w: &Vector3<f64>, wd: &Vector3<f64>) -> f64 {
    w.dot(&(i_n * wd))
}

/// Swept-volume rate dV_i/dphi = -A dz_i/dphi (the volume grows as the
/// piston goes down). Handy for T_zz = -sum p_i dV_i/dphi.
pub fn dvolume_dphi(p: &Params, phi: f64) -> [f64; 5] {
    let k = kinematics(p, phi, 1.0, 0.0);
    let mut out = [0.0; 5];
    for i in 0..5 {
        out[i] = -p.piston_area() * k.piston[i][1][2];
    }
    out
}

/// rpm -> rad/s
pub fn rpm_to_rad_s(n: f64) -> f64 {
    n * 2.0 * PI / 60.0
}

// ---------------------------------------------------------------------------
// Self-tests
// ---------------------------------------------------------------------------

#[cfg(test)]
mod tests {
    use super::*;

    fn v(a: [f64; 3]) -> Vector3<f64> {
        Vector3::new(a[0], a[1], a[2])
    }

    struct Lcg(u64);
    impl Lcg {
        fn next(&mut self) -> f64 {
            self.0 = self
                .0
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    const ANGLES_DEG: [f64; 7] = [0.0, 13.0, 30.0, 72.0, 111.0, 200.0, 333.3];

    #[test]
    fn kinematics_closed_forms() {
        let p = Params::default();
        let a = p.alpha;
        let d = p.r * (1.0 - a.cos()) / 2.0;
        let h = (p.l_pr * p.l_pr - d * d).sqrt();
        assert!((d - 1.764e-3).abs() < 1e-6);
        let w = rpm_to_rad_s(2000.0);
        for &deg in &ANGLES_DEG {
            let phi = deg.to_radians();
            let k = kinematics(&p, phi, w, 0.0);
            for i in 0..5 {
                let th = Params::theta(i);
                let z = p.r * a.sin() * (th - phi).sin() + h;
                let vz = -p.r * a.sin() * w * (th - phi).cos();
                let az = -p.r * a.sin() * w * w * (th - phi).sin();
                assert!((k.piston[i][0][2] - z).abs() < 1e-14, "z");
                assert!((k.piston[i][1][2] - vz).abs() < 1e-11 * w, "vz");
                assert!((k.piston[i][2][2] - az).abs() < 1e-10 * w * w, "az");
                // rod length and constant deflection asin(d/l)
                let du = k.piston[i][0] - k.plate_ball[i][0];
                assert!((du.norm() - p.l_pr).abs() < 1e-15);
                let defl = du.z.clamp(-p.l_pr, p.l_pr) / p.l_pr;
                let defl = defl.acos().to_degrees();
                assert!((defl - 0.5054).abs() < 1e-4, "deflection {defl}");
                // rod omega perpendicular to its axis, u' = w x u
                let u = k.rod_axis[i];
                assert!(k.rod_omega[i].dot(&u[0]).abs() < 1e-12);
                assert!(k.rod_alpha[i].dot(&u[0]).abs() < 1e-10);
                assert!((k.rod_omega[i].cross(&u[0]) - u[1]).norm() < 1e-10);
                // plate ball velocity = w_plate x b
                let b = k.plate_ball[i];
                assert!((k.plate_omega.cross(&b[0]) - b[1]).norm() < 1e-12 * w);
                let ab = k.plate_alpha.cross(&b[0]) + k.plate_omega.cross(&b[1]);
                assert!((ab - b[2]).norm() < 1e-10 * w * w);
            }
            // eq. 7: piston 1 (i = 0) velocity
            let vz0 = -p.r * a.sin() * w * phi.sin();
            assert!((k.piston[0][1][2] - vz0).abs() < 1e-11 * w);
            // plate: omega = phi' (e_z - n), alpha = -phi' n' (constant speed)
            let n = k.plate_normal;
            let wp = w * (Vector3::z() - n);
            assert!((k.plate_omega - wp).norm() < 1e-12 * w);
            let ndot = (w * Vector3::z()).cross(&n);
            assert!((k.plate_alpha + w * ndot).norm() < 1e-10 * w * w);
            assert!((k.shaft_omega - w * Vector3::z()).norm() < 1e-12 * w);
            assert!(k.shaft_alpha.norm() < 1e-12 * w * w);
        }
    }

    #[test]
    fn jets_match_high_order_finite_differences() {
        // 8th-order central differences of the analytic positions in time.
        let p = Params::default();
        let w = rpm_to_rad_s(3000.0);
        let wd = 1234.0;
        let t0 = 0.37;
        let hstep = 1e-4 / w;
        let c1 = [4.0 / 5.0, -1.0 / 5.0, 4.0 / 105.0, -1.0 / 280.0];
        let c2 = [8.0 / 5.0, -1.0 / 5.0, 8.0 / 315.0, -1.0 / 560.0];
        let c20 = -205.0 / 72.0;
        let phi_at = |t: f64| 0.3 + w * t + 0.5 * wd * t * t;
        let pos = |t: f64| {
            let k = kinematics(&p, phi_at(t), 0.0, 0.0);
            (
                k.piston[2][0],
                k.rod_com[3][0],
                k.plate_ball[1][0],
                k.plate_rot,
            )
        };
        let k = kinematics(&p, phi_at(t0), w + wd * t0, wd);
        let (q0, r0, b0, w0) = pos(t0);
        let mut d1 = (
            Vector3::zeros(),
            Vector3::zeros(),
            Vector3::zeros(),
            Matrix3::zeros(),
        );
        let mut d2 = (c20 * q0, c20 * r0, c20 * b0, c20 * w0);
        for j in 0..4 {
            let s = (j + 1) as f64 * hstep;
            let (qp, rp, bp, wp) = pos(t0 + s);
            let (qm, rm, bm, wm) = pos(t0 - s);
            d1.0 += c1[j] * (qp - qm);
            d1.1 += c1[j] * (rp - rm);
            d1.2 += c1[j] * (bp - bm);
            d1.3 += c1[j] * (wp - wm);
            d2.0 += c2[j] * (qp + qm);
            d2.1 += c2[j] * (rp + rm);
            d2.2 += c2[j] * (bp + bm);
            d2.3 += c2[j] * (wp + wm);
        }
        let h1 = 1.0 / hstep;
        let h2 = h1 * h1;
        let rel = |a: Vector3<f64>, b: Vector3<f64>| (a - b).norm() / b.norm().max(1e-30);
        assert!(rel(d1.0 * h1, k.piston[2][1]) < 1e-8);
        assert!(rel(d1.1 * h1, k.rod_com[3][1]) < 1e-8);
        assert!(rel(d1.2 * h1, k.plate_ball[1][1]) < 1e-8);
        assert!(rel(d2.0 * h2, k.piston[2][2]) < 1e-5);
        assert!(rel(d2.1 * h2, k.rod_com[3][2]) < 1e-5);
        assert!(rel(d2.2 * h2, k.plate_ball[1][2]) < 1e-5);
        let om = vee(&(d1.3 * h1 * w0.transpose()));
        assert!(rel(om, k.plate_omega) < 1e-8);
    }

    #[test]
    fn rank_and_residual() {
        let p = Params::default();
        let mut rng = Lcg(7);
        for &deg in &ANGLES_DEG {
            for &n in &[0.0, 2000.0, 6000.0] {
                let pr = [0, 1, 2, 3, 4].map(|_| 250e5 * rng.next());
                let r = reactions(&p, deg.to_radians(), rpm_to_rad_s(n), pr);
                assert_eq!(r.rank, N_UNK, "rank at {deg} deg {n} rpm");
                assert!(r.residual < 1e-10, "residual {} at {deg} {n}", r.residual);
                assert!(r.sigma_min > 1e-6 * r.sigma_max);
            }
        }
    }

    #[test]
    fn at_rest_shaft_bearing_carries_the_weight() {
        let p = Params::default();
        for &deg in &ANGLES_DEG {
            let r = reactions(&p, deg.to_radians(), 0.0, [0.0; 5]);
            let wgt = p.total_mass() * p.g;
            assert!(
                (r.shaft_bearing_force_n[2] - wgt).abs() < 1e-9 * wgt,
                "{}",
                r.shaft_bearing_force_n[2]
            );
            // other ground joints: no axial force
            assert!(r.gear_tooth_force_vec_n[2].abs() < 1e-12 * wgt);
            for i in 0..5 {
                assert!(r.piston_lateral_force_n[i][2].abs() < 1e-12 * wgt);
            }
            // and the full vertical balance of the ground reactions
            let mut fz = r.shaft_bearing_force_n[2] + r.gear_tooth_force_vec_n[2];
            for i in 0..5 {
                fz += r.piston_lateral_force_n[i][2];
            }
            assert!((fz - wgt).abs() < 1e-9 * wgt);
            assert!(
                r.brake_torque_nm.abs() < 1e-9,
                "T_zz at rest {}",
                r.brake_torque_nm
            );
        }
    }

    #[test]
    fn equal_pressure_no_gravity_gives_zero_brake_torque() {
        let mut p = Params::default();
        p.g = 0.0;
        for &pr in &[0.0, 1e5, 37e5, 250e5] {
            for &deg in &ANGLES_DEG {
                for &n in &[0.0, 2000.0, 6000.0] {
                    let r = reactions(&p, deg.to_radians(), rpm_to_rad_s(n), [pr; 5]);
                    let scale = 1.0 + pr * p.piston_area() * p.r;
                    assert!(
                        r.brake_torque_nm.abs() < 1e-9 * scale,
                        "T_zz {} at p={pr} {deg} {n}",
                        r.brake_torque_nm
                    );
                }
            }
        }
        // with gravity and no steam too (gravity power is zero: sum of heights constant)
        let p = Params::default();
        for &deg in &ANGLES_DEG {
            let r = reactions(&p, deg.to_radians(), rpm_to_rad_s(2000.0), [0.0; 5]);
            assert!(r.brake_torque_nm.abs() < 1e-9);
        }
    }

    #[test]
    fn power_balance_random_pressures() {
        let p = Params::default();
        let mut rng = Lcg(42);
        for &deg in &ANGLES_DEG {
            for &n in &[500.0, 2000.0, 6000.0] {
                let w = rpm_to_rad_s(n);
                let pr = [0, 1, 2, 3, 4].map(|_| 250e5 * rng.next());
                let r = reactions(&p, deg.to_radians(), w, pr);
                // constant speed, 5-fold symmetry: KE constant
                assert!(
                    r.kinetic_energy_rate_w.abs() < 1e-9 * (1.0 + w * w * w),
                    "dKE/dt {}",
                    r.kinetic_energy_rate_w
                );
                let lhs = r.brake_torque_nm * w;
                let rhs = -(r.gas_power_w + r.gravity_power_w);
                let scale = 250e5 * p.piston_area() * p.r * w;
                assert!((lhs - rhs).abs() < 1e-10 * scale, "{lhs} vs {rhs}");
                // pointwise T_zz = -sum p_i dV_i/dphi
                let dv = dvolume_dphi(&p, deg.to_radians());
                let t: f64 = -(0..5).map(|i| pr[i] * dv[i]).sum::<f64>();
                assert!((r.brake_torque_nm - t).abs() < 1e-10 * (1.0 + t.abs()));
            }
        }
        // accelerating shaft: T w + gas + gravity = dKE/dt != 0
        for &deg in &ANGLES_DEG {
            let w = rpm_to_rad_s(1500.0);
            let pr = [0, 1, 2, 3, 4].map(|_| 250e5 * rng.next());
            let r = reactions_general(&p, deg.to_radians(), w, 5000.0, pr);
            assert!(r.kinetic_energy_rate_w.abs() > 1.0);
            let bal =
                r.brake_torque_nm * w + r.gas_power_w + r.gravity_power_w - r.kinetic_energy_rate_w;
            assert!(
                bal.abs() < 1e-9 * r.kinetic_energy_rate_w.abs().max(1.0) * 1e3,
                "balance {bal}"
            );
        }
    }

    #[test]
    fn body_by_body_newton_euler_with_third_law_pairs() {
        // Re-check each body's Newton equation and the piston/rod/plate moment
        // equations from the reported reactions, using action = -reaction.
        let p = Params::default();
        let gvec = Vector3::new(0.0, 0.0, -p.g);
        let mut rng = Lcg(3);
        for &deg in &ANGLES_DEG {
            let phi = deg.to_radians();
            let w = rpm_to_rad_s(4000.0);
            let pr = [0, 1, 2, 3, 4].map(|_| 250e5 * rng.next());
            let r = reactions(&p, phi, w, pr);
            let k = kinematics(&p, phi, w, 0.0);
            let tol = 1e-8 * 250e5 * p.piston_area();
            let mut plate_f =
                v(r.plate_bearing_force_n) + v(r.gear_tooth_force_vec_n) + p.m_plate * gvec;
            let mut plate_m = v(r.plate_bearing_moment_nm)
                + v(r.gear_pitch_point_m).cross(&v(r.gear_tooth_force_vec_n));
            for i in 0..5 {
                let frp = v(r.rod_plate_ball_force_n[i]);
                let frq = v(r.rod_piston_ball_force_n[i]);
                // rod
                let f = frp + frq + p.m_rod * gvec - p.m_rod * k.rod_com[i][2];
                assert!(f.norm() < tol, "rod {i} {f}");
                // piston: lateral - frq + gas + weight = m a
                let f = v(r.piston_lateral_force_n[i]) - frq
                    + Vector3::new(0.0, 0.0, r.gas_force_n[i])
                    + p.m_piston * gvec
                    - p.m_piston * k.piston[i][2];
                assert!(f.norm() < tol, "piston {i} {f}");
                assert!(v(r.piston_moment_nm[i]).norm() < tol);
                plate_f -= frp;
                plate_m -= k.plate_ball[i][0].cross(&frp);
            }
            assert!(plate_f.norm() < tol, "plate force {plate_f}");
            let ip = k.plate_rot * Matrix3::from_diagonal(&v(p.j_plate)) * k.plate_rot.transpose();
            let m_in = euler_moment(&ip, &k.plate_omega, &k.plate_alpha);
            assert!((plate_m - m_in).norm() < tol * 0.1, "plate moment");
            // plate bearing moment is perpendicular to n
            assert!(v(r.plate_bearing_moment_nm).dot(&k.plate_normal).abs() < tol * 1e-2);
            // shaft: ground - plate bearing + weight = 0
            let fs = v(r.shaft_bearing_force_n) - v(r.plate_bearing_force_n) + p.m_shaft * gvec;
            assert!(fs.norm() < tol, "shaft force");
            let ms = v(r.shaft_bearing_moment_with_brake_nm) - v(r.plate_bearing_moment_nm);
            assert!(ms.norm() < tol * 0.1, "shaft moment {ms}");
            assert_eq!(r.shaft_bearing_moment_nm[2], 0.0);
            assert_eq!(r.shaft_bearing_moment_with_brake_nm[2], r.brake_torque_nm);
        }
    }

    #[test]
    fn external_force_sum_equals_momentum_rate() {
        let p = Params::default();
        let mut rng = Lcg(11);
        for &deg in &ANGLES_DEG {
            for &n in &[0.0, 2000.0, 6000.0] {
                let pr = [0, 1, 2, 3, 4].map(|_| 250e5 * rng.next());
                let r = reactions(&p, deg.to_radians(), rpm_to_rad_s(n), pr);
                let mut f = v(r.shaft_bearing_force_n)
                    + v(r.gear_tooth_force_vec_n)
                    + Vector3::new(0.0, 0.0, -p.total_mass() * p.g);
                for i in 0..5 {
                    f += v(r.piston_lateral_force_n[i]) + Vector3::new(0.0, 0.0, r.gas_force_n[i]);
                }
                let mr = v(r.momentum_rate_n);
                let tol = 1e-9 * 250e5 * p.piston_area();
                assert!((f - mr).norm() < tol, "{f} vs {mr}");
                assert!(
                    mr.norm() < 1e-9 * (1.0 + rpm_to_rad_s(n).powi(2)),
                    "CoM acceleration {mr}"
                );
            }
        }
    }

    #[test]
    fn euler_moments_match_angular_momentum_rate() {
        // dH/dt by 8th-order central differences of H(t) = I_N(t) w(t), an
        // independent check of the I alpha + w x I w terms (plate, rods).
        let p = Params::default();
        let w = rpm_to_rad_s(2000.0);
        let phi0 = 0.7;
        let hstep = 1e-4 / w;
        let c1 = [4.0 / 5.0, -1.0 / 5.0, 4.0 / 105.0, -1.0 / 280.0];
        let inert = |k: &Kinematics| {
            let ip = k.plate_rot * Matrix3::from_diagonal(&v(p.j_plate)) * k.plate_rot.transpose();
            let mut out = vec![(ip, k.plate_omega, k.plate_alpha)];
            for i in 0..5 {
                let u = k.rod_axis[i][0];
                let uu = u * u.transpose();
                let ir = p.j_rod[0] * (Matrix3::identity() - uu) + p.j_rod[2] * uu;
                out.push((ir, k.rod_omega[i], k.rod_alpha[i]));
            }
            out
        };
        let k0 = kinematics(&p, phi0, w, 0.0);
        let b0 = inert(&k0);
        let mut dh = vec![Vector3::zeros(); 6];
        for j in 0..4 {
            let s = (j + 1) as f64 * hstep;
            let kp = inert(&kinematics(&p, phi0 + w * s, w, 0.0));
            let km = inert(&kinematics(&p, phi0 - w * s, w, 0.0));
            for b in 0..6 {
                dh[b] += c1[j] / hstep * (kp[b].0 * kp[b].1 - km[b].0 * km[b].1);
            }
        }
        for b in 0..6 {
            let (i, om, al) = b0[b];
            let euler = euler_moment(&i, &om, &al);
            assert!(
                (dh[b] - euler).norm() < 1e-6 * euler.norm().max(1e-3),
                "body {b}: {} vs {}",
                dh[b],
                euler
            );
        }
    }

    #[test]
    fn shaft_bending_moment_about_155_nm_at_2000_rpm() {
        // spec: the revolute at O carries a rotating bending moment of about
        // 155 N m at 2000 rpm without steam
        let p = Params::default();
        for &deg in &ANGLES_DEG {
            let r = reactions(&p, deg.to_radians(), rpm_to_rad_s(2000.0), [0.0; 5]);
            let m = v(r.shaft_bearing_moment_nm).norm();
            assert!((m - 155.0).abs() < 1.0, "|M| = {m}");
        }
    }

    #[test]
    fn gear_sign_convention() {
        let p = Params::default();
        for &deg in &ANGLES_DEG {
            let k = kinematics(&p, deg.to_radians(), 1.0, 0.0);
            let c = k.pitch_point;
            let m = k.plate_normal.dot(&c.cross(&k.gear_tangent));
            assert!((m - p.r_c).abs() < 1e-14, "n.(C x e_t) = {m}");
            // C at distance R_c from both gear axes, below the plate
            let n = k.plate_normal;
            assert!((c.cross(&Vector3::z()).norm() - p.r_c).abs() < 1e-14);
            assert!((c.cross(&n).norm() - p.r_c).abs() < 1e-14);
            assert!(c.z < 0.0);
            // C has zero velocity on the plate (no-slip, the tooth force does no work)
            assert!(k.plate_omega.cross(&c).norm() < 1e-14);
        }
    }

    #[test]
    #[ignore]
    fn print_reference_numbers() {
        let p = Params::default();
        for &deg in &[0.0, 30.0] {
            let r = reactions(&p, f64::to_radians(deg), rpm_to_rad_s(2000.0), [0.0; 5]);
            println!("phi = {deg} deg, 2000 rpm, no steam");
            println!(
                "  rank {} residual {:.3e} (abs {:.3e}) sigma {:.3e}..{:.3e}",
                r.rank, r.residual, r.residual_abs, r.sigma_min, r.sigma_max
            );
            println!(
                "  piston0 lateral radial {:.6} tangential {:.6}",
                r.lateral_radial_n[0], r.lateral_tangential_n[0]
            );
            println!(
                "  T_zz {:.3e}  F_t {:.6}",
                r.brake_torque_nm, r.gear_tooth_force_n
            );
            println!("  shaft F {:?}", r.shaft_bearing_force_n);
            println!(
                "  shaft M {:?} |M| {:.6}",
                r.shaft_bearing_moment_nm,
                v(r.shaft_bearing_moment_nm).norm()
            );
            println!("  plate F {:?}", r.plate_bearing_force_n);
            println!("  plate M {:?}", r.plate_bearing_moment_nm);
            println!("  piston z {:?} vz {:?}", r.piston_z_m, r.piston_vz_mps);
        }
        let r = reactions(
            &p,
            f64::to_radians(30.0),
            rpm_to_rad_s(2000.0),
            [250e5, 0.0, 0.0, 0.0, 1e5],
        );
        println!("phi = 30 deg, 2000 rpm, p = [250e5, 0, 0, 0, 1e5]");
        println!("  rank {} residual {:.3e}", r.rank, r.residual);
        println!(
            "  piston0 lateral radial {:.6} tangential {:.6}",
            r.lateral_radial_n[0], r.lateral_tangential_n[0]
        );
        println!(
            "  T_zz {:.6}  F_t {:.6}",
            r.brake_torque_nm, r.gear_tooth_force_n
        );
        println!("  shaft F {:?}", r.shaft_bearing_force_n);
        println!("  shaft M {:?}", r.shaft_bearing_moment_nm);
    }
}
