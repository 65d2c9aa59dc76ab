//! Drivers: one equation prescribing a joint coordinate as a function of
//! time, `q(x) - q_p(t) = 0`. An angle is read on the turn closest to the
//! prescribed value, which the converged configuration meets, so that a
//! step may turn the joint by any amount (a steadily spinning rotor under
//! an integrator taking long steps). The multiplier gives the driver's
//! effort: `-lambda` is the torque (or force) along the coordinate that the
//! driver applies ON body 0 of the joint.

use super::constraint::{
    Constraint, ConstraintInput, ConstraintRows, DynConstraint, Equation, Unit,
};
use crate::math::{unwrap_from, Real};
use crate::model::handles::{BodyId, JointId, MarkerId};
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
    /// `[q, q', q'']` at time `t` (f64).
    pub fn eval(&self, t: f64) -> [f64; 3] {
        self.eval_generic(t, &self.parameter_values())
    }

    /// The profile's parameters (`initial`, `rate` for a constant velocity).
    pub fn parameters(&self) -> Vec<(&'static str, f64)> {
        match self {
            MotionProfile::ConstantVelocity { initial, rate } => {
                vec![("initial", *initial), ("rate", *rate)]
            }
            MotionProfile::Function(_) => Vec::new(),
        }
    }

    fn parameter_values(&self) -> Vec<f64> {
        self.parameters().into_iter().map(|(_, v)| v).collect()
    }

    /// `[q, q', q'']` at time `t` with the parameter values `params`. A
    /// function profile carries the time derivatives through its own
    /// `q'` and `q''` (the derivative of `q''` with respect to time is not
    /// available and taken as zero).
    pub fn eval_generic<S: Real>(&self, t: S, params: &[S]) -> [S; 3] {
        match self {
            MotionProfile::ConstantVelocity { .. } => {
                let (initial, rate) = (params[0], params[1]);
                [initial + rate * t, rate, S::zero()]
            }
            MotionProfile::Function(f) => {
                let [q, qd, qdd] = f(t.re());
                [t.lift(q, qd), t.lift(qd, qdd), S::cst(qdd)]
            }
        }
    }
}

/// Which coordinate of a joint a driver prescribes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DrivenCoordinate {
    /// The joint's coordinate named "rotation" (revolute, cylindrical, planar, parallel axes).
    Rotation,
    /// The joint's coordinate named "translation" (prismatic, cylindrical, in-line).
    Translation,
    /// The joint's coordinate of this name (e.g. "x" of a planar joint).
    Named(&'static str),
}

impl DrivenCoordinate {
    /// The coordinate's name.
    pub fn name(self) -> &'static str {
        match self {
            DrivenCoordinate::Rotation => "rotation",
            DrivenCoordinate::Translation => "translation",
            DrivenCoordinate::Named(n) => n,
        }
    }
}

/// The equations of a rotation driver and of a translation driver.
const EQUATIONS: [[Equation; 1]; 2] = [
    [Equation::angle(
        "driver: joint coordinate equals its prescribed value",
    )],
    [Equation::length(
        "driver: joint coordinate equals its prescribed value",
    )],
];

/// A driver: the constraint `q(x) = q_p(t)` on coordinate `coordinate` of a joint.
#[derive(Debug, Clone)]
pub struct Driver {
    /// The driven joint.
    pub joint: JointId,
    /// The index of the driven coordinate among the joint's coordinates.
    pub coordinate: usize,
    /// The prescribed motion.
    pub profile: MotionProfile,
    target: Arc<dyn DynConstraint>,
    /// Number of the profile's parameters (the joint's follow).
    profile_params: usize,
    unit: Unit,
}

impl Driver {
    /// A driver of coordinate `coordinate` of `target` (the joint `joint`).
    pub(crate) fn new(
        joint: JointId,
        target: Arc<dyn DynConstraint>,
        coordinate: usize,
        profile: MotionProfile,
    ) -> Self {
        let unit = target.coordinates()[coordinate].unit;
        Driver {
            joint,
            coordinate,
            profile_params: profile.parameters().len(),
            profile,
            target,
            unit,
        }
    }

    fn sub_input<'a, S: Real>(&self, input: &ConstraintInput<'a, S>) -> ConstraintInput<'a, S> {
        ConstraintInput {
            markers: input.markers,
            time: input.time,
            params: &input.params[self.profile_params..],
            memory: &[],
            need: input.need,
        }
    }

    /// The coordinate value on the turn closest to `prescribed` (angles).
    fn continued(&self, prescribed: f64, raw: f64) -> f64 {
        match self.unit {
            Unit::Angle => unwrap_from(prescribed, raw),
            Unit::Length => raw,
        }
    }
}

impl Constraint for Driver {
    fn kind(&self) -> &'static str {
        "driver"
    }
    fn markers(&self) -> &[MarkerId] {
        self.target.markers()
    }
    fn bodies(&self) -> &[BodyId] {
        self.target.bodies()
    }
    fn equations(&self) -> &[Equation] {
        match self.unit {
            Unit::Angle => &EQUATIONS[0],
            Unit::Length => &EQUATIONS[1],
        }
    }
    fn needs_marker_axes(&self) -> bool {
        self.target.needs_marker_axes()
    }
    fn parameters(&self) -> Vec<(&'static str, f64)> {
        let mut p = self.profile.parameters();
        p.extend(self.target.parameters());
        p
    }
    fn evaluate<S: Real>(&self, input: &ConstraintInput<S>, rows: &mut ConstraintRows<S>) {
        let c = S::coordinate_dyn(&*self.target, &self.sub_input(input), self.coordinate);
        let [q, q_dot, q_ddot] = self
            .profile
            .eval_generic(input.time, &input.params[..self.profile_params]);
        if input.need.positions() {
            let value = c.value.with_re(self.continued(q.re(), c.value.re()));
            rows.put_phi(0, value - q);
            rows.put_vel_rhs(0, q_dot);
            rows.put_jac(0, 0, c.i);
            rows.put_jac(0, 1, c.j);
        }
        rows.put_gamma(0, c.gamma + q_ddot);
    }
}
