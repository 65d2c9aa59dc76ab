//! Drivers: one equation prescribing a joint coordinate as a function of time.
//! The multiplier gives the driver's effort (torque or force on body i).

use super::primitives::{dot2, relative_rotation, MarkerKin, Need, RowEval};
use crate::math::{twist_angle, wrap_angle, Vec3};
use crate::model::handles::JointId;
use std::sync::Arc;

/// A prescribed coordinate: value, first and second time derivatives.
#[derive(Clone)]
pub enum MotionProfile {
    /// `q(t) = initial + rate t`.
    ConstantVelocity {
        /// Value at t = 0 [rad or m].
        initial: f64,
        /// Rate [rad/s or m/s].
        rate: f64,
    },
    /// Any function returning `[q, q', q'']` at time t.
    Function(Arc<dyn Fn(f64) -> [f64; 3] + Send + Sync>),
}

impl std::fmt::Debug for MotionProfile {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            MotionProfile::ConstantVelocity { initial, rate } => {
                write!(f, "ConstantVelocity {{ initial: {initial}, rate: {rate} }}")
            }
            MotionProfile::Function(_) => write!(f, "Function(..)"),
        }
    }
}

impl MotionProfile {
    /// `[q, q', q'']` at time `t`.
    pub fn eval(&self, t: f64) -> [f64; 3] {
        match self {
            MotionProfile::ConstantVelocity { initial, rate } => [initial + rate * t, *rate, 0.0],
            MotionProfile::Function(f) => f(t),
        }
    }
}

/// Which coordinate of the joint is driven.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DrivenCoordinate {
    /// Rotation of marker i relative to marker j about z_j (revolute, cylindrical).
    Rotation,
    /// Translation z_j . (x_i - x_j) (prismatic, cylindrical).
    Translation,
}

/// A driver on a joint.
#[derive(Debug, Clone)]
pub struct Driver {
    /// Unique name.
    pub name: String,
    /// The driven joint.
    pub joint: JointId,
    /// The coordinate driven.
    pub coordinate: DrivenCoordinate,
    /// The prescribed motion.
    pub profile: MotionProfile,
}

/// What the equation says.
pub const EQUATIONS: [&str; 1] = ["driver: joint coordinate equals its prescribed value"];

/// The rotation coordinate of a joint: twist of marker i relative to marker j about z_j.
pub fn joint_angle(mi: &MarkerKin, mj: &MarkerKin) -> f64 {
    twist_angle(&(mj.rotation().inverse() * mi.rotation()), &Vec3::z())
}

/// Evaluates the driver equation at time t (the parts `need` asks for).
pub fn row(
    coordinate: DrivenCoordinate,
    profile: &MotionProfile,
    t: f64,
    mi: &MarkerKin,
    mj: &MarkerKin,
    need: Need,
) -> RowEval {
    let [q, q_dot, q_ddot] = profile.eval(t);
    let mut r = match coordinate {
        DrivenCoordinate::Rotation => {
            let mut r = relative_rotation(&mj.z(), &mi.body.omega, &mj.body.omega, need);
            if need.positions() {
                r.phi = wrap_angle(joint_angle(mi, mj) - q);
            }
            r
        }
        DrivenCoordinate::Translation => {
            let mut r = dot2(&mj.z(), mi, mj, need);
            if need.positions() {
                r.phi -= q;
            }
            r
        }
    };
    if need.positions() {
        r.vel_rhs = q_dot;
    }
    if need.gamma() {
        r.gamma += q_ddot;
    }
    r
}
