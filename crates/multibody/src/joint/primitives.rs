//! The scalar constraint equations every joint is built from (Haug's basic
//! constraints), each with its residual, its velocity Jacobian row and its
//! acceleration right-hand side gamma.
//!
//! Convention: body `i` is the moving body of a joint, body `j` its reference.
//! Jacobian coefficients are stored against the world linear velocity of each
//! centre of mass and the *world* angular velocity; the assembler turns the
//! angular part into body-frame columns (`c_b = A^T c_w`).

use crate::math::{Mat3, Rot, Vec3};

/// Kinematic state of one body (or the ground), world quantities.
#[derive(Debug, Clone, Copy)]
pub struct BodyKin {
    /// Centre of mass.
    pub position: Vec3,
    /// Orientation, body -> world.
    pub rotation: Rot,
    /// Rotation matrix of `rotation`.
    pub matrix: Mat3,
    /// Centre-of-mass velocity.
    pub velocity: Vec3,
    /// Angular velocity in the world frame.
    pub omega: Vec3,
}

impl BodyKin {
    /// The ground.
    pub const GROUND: BodyKin = BodyKin {
        position: Vec3::new(0.0, 0.0, 0.0),
        rotation: Rot::new_unchecked(nalgebra::Quaternion::new(1.0, 0.0, 0.0, 0.0)),
        matrix: Mat3::new(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0),
        velocity: Vec3::new(0.0, 0.0, 0.0),
        omega: Vec3::new(0.0, 0.0, 0.0),
    };

    /// Velocity of the material point at world arm `s` from the centre of mass.
    pub fn point_velocity(&self, arm: &Vec3) -> Vec3 {
        self.velocity + self.omega.cross(arm)
    }
}

/// A marker's world frame on a moving body.
#[derive(Debug, Clone, Copy)]
pub struct MarkerKin {
    /// The owning body's kinematics.
    pub body: BodyKin,
    /// Arm from the body's centre of mass to the marker origin (world).
    pub arm: Vec3,
    /// Marker origin (world).
    pub point: Vec3,
    /// Marker orientation relative to its body (marker -> body).
    pub orientation_b: Rot,
    /// Marker axes as columns (world).
    pub axes: Mat3,
}

impl MarkerKin {
    /// Builds the marker frame from its body's state and its body-frame placement.
    pub fn new(body: BodyKin, position_b: &Vec3, orientation_b: &Rot) -> Self {
        Self::with_matrix(
            body,
            position_b,
            orientation_b,
            &orientation_b.to_rotation_matrix().into_inner(),
        )
    }

    /// As [`MarkerKin::new`] with the marker's rotation matrix (marker -> body) given.
    pub fn with_matrix(
        body: BodyKin,
        position_b: &Vec3,
        orientation_b: &Rot,
        matrix_b: &Mat3,
    ) -> Self {
        MarkerKin {
            axes: body.matrix * matrix_b,
            ..Self::origin_only(body, position_b, orientation_b)
        }
    }

    /// As [`MarkerKin::with_matrix`] without the world axes (left NaN, so a
    /// use shows as a non-finite residual): for joints that constrain the
    /// origin only, where the 27 multiplications of the axes are wasted.
    pub fn origin_only(body: BodyKin, position_b: &Vec3, orientation_b: &Rot) -> Self {
        let arm = body.matrix * position_b;
        MarkerKin {
            body,
            arm,
            point: body.position + arm,
            orientation_b: *orientation_b,
            axes: Mat3::from_element(f64::NAN),
        }
    }

    /// Marker orientation, marker -> world.
    pub fn rotation(&self) -> Rot {
        self.body.rotation * self.orientation_b
    }
    /// The marker's x axis (world).
    pub fn x(&self) -> Vec3 {
        self.axes.column(0).into()
    }
    /// The marker's y axis (world).
    pub fn y(&self) -> Vec3 {
        self.axes.column(1).into()
    }
    /// The marker's z axis (world).
    pub fn z(&self) -> Vec3 {
        self.axes.column(2).into()
    }
    /// Velocity of the marker origin.
    pub fn velocity(&self) -> Vec3 {
        self.body.point_velocity(&self.arm)
    }
}

/// One evaluated constraint equation.
#[derive(Debug, Clone, Copy, Default)]
pub struct RowEval {
    /// Position-level residual.
    pub phi: f64,
    /// Coefficients of body i's centre-of-mass velocity (world).
    pub lin_i: Vec3,
    /// Coefficients of body i's angular velocity (world).
    pub ang_i: Vec3,
    /// Coefficients of body j's centre-of-mass velocity (world).
    pub lin_j: Vec3,
    /// Coefficients of body j's angular velocity (world).
    pub ang_j: Vec3,
    /// Velocity right-hand side: G nu = vel_rhs (minus the explicit time derivative).
    pub vel_rhs: f64,
    /// Acceleration right-hand side: G nu_dot = gamma.
    pub gamma: f64,
}

/// Which parts of an equation an evaluation computes: a step evaluates the
/// position level (residual, Jacobian row, velocity right-hand side) at the
/// new poses, and after the velocity projection the acceleration right-hand
/// side alone. The parts not asked for are left 0.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Need {
    /// Residual, Jacobian row and velocity right-hand side.
    Positions,
    /// The acceleration right-hand side gamma.
    Gamma,
}

impl Need {
    /// Whether the residual and Jacobian row are computed.
    pub fn positions(self) -> bool {
        self == Need::Positions
    }
    /// Whether gamma is computed.
    pub fn gamma(self) -> bool {
        self == Need::Gamma
    }
}

/// Coincidence of the two marker origins along a fixed world direction `e`:
/// `phi = e . (x_i - x_j)`.
pub fn point_along(e: &Vec3, mi: &MarkerKin, mj: &MarkerKin, need: Need) -> RowEval {
    let mut r = RowEval::default();
    if need.gamma() {
        let (wi, wj) = (mi.body.omega, mj.body.omega);
        let centripetal = wi.cross(&wi.cross(&mi.arm)) - wj.cross(&wj.cross(&mj.arm));
        r.gamma = -e.dot(&centripetal);
    }
    if need.positions() {
        r.phi = e.dot(&(mi.point - mj.point));
        r.lin_i = *e;
        r.ang_i = mi.arm.cross(e);
        r.lin_j = -e;
        r.ang_j = -mj.arm.cross(e);
    }
    r
}

/// Perpendicularity of a vector `a` fixed on body j and a vector `b` fixed on
/// body i: `phi = a . b` (Haug's dot-1).
pub fn dot1(a_j: &Vec3, wj: &Vec3, b_i: &Vec3, wi: &Vec3, need: Need) -> RowEval {
    let mut r = RowEval::default();
    if need.gamma() {
        let ad = wj.cross(a_j);
        let bd = wi.cross(b_i);
        let add = wj.cross(&ad);
        let bdd = wi.cross(&bd);
        r.gamma = -(add.dot(b_i) + 2.0 * ad.dot(&bd) + a_j.dot(&bdd));
    }
    if need.positions() {
        r.phi = a_j.dot(b_i);
        r.ang_i = b_i.cross(a_j);
        r.ang_j = a_j.cross(b_i);
    }
    r
}

/// Distance along a vector `a` fixed on body j between the marker origins:
/// `phi = a . (x_i - x_j)` (Haug's dot-2).
pub fn dot2(a_j: &Vec3, mi: &MarkerKin, mj: &MarkerKin, need: Need) -> RowEval {
    let mut r = RowEval::default();
    let d = mi.point - mj.point;
    if need.gamma() {
        let (wi, wj) = (mi.body.omega, mj.body.omega);
        let d_dot = mi.velocity() - mj.velocity();
        let ad = wj.cross(a_j);
        let add = wj.cross(&ad);
        let centripetal = wi.cross(&wi.cross(&mi.arm)) - wj.cross(&wj.cross(&mj.arm));
        r.gamma = -(add.dot(&d) + 2.0 * ad.dot(&d_dot) + a_j.dot(&centripetal));
    }
    if need.positions() {
        r.phi = a_j.dot(&d);
        r.lin_i = *a_j;
        r.ang_i = mi.arm.cross(a_j);
        r.lin_j = -a_j;
        r.ang_j = a_j.cross(&(d + mj.arm));
    }
    r
}

/// Relative rotation rate about an axis `a` fixed on body j:
/// velocity row `a . (w_i - w_j)`; the residual is set by the caller.
pub fn relative_rotation(a_j: &Vec3, wi: &Vec3, wj: &Vec3, need: Need) -> RowEval {
    let mut r = RowEval::default();
    if need.gamma() {
        let ad = wj.cross(a_j);
        r.gamma = -ad.dot(&(wi - wj));
    }
    if need.positions() {
        r.ang_i = *a_j;
        r.ang_j = -a_j;
    }
    r
}
