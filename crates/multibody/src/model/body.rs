//! Rigid bodies: mass properties and initial state.

use crate::error::{MultibodyError, Result};
use crate::math::{finite3, finite33, Mat3, Rot, Vec3};

/// A rigid body. Its frame's origin is its centre of mass; the inertia tensor is
/// about the centre of mass, expressed in the body frame.
#[derive(Debug, Clone)]
pub struct Body {
    /// Unique name, used in errors and outputs.
    pub name: String,
    /// Mass [kg].
    pub mass: f64,
    /// Inertia about the centre of mass in the body frame [kg m^2].
    pub inertia_b: Mat3,
    /// Initial (or guessed) centre-of-mass position in the world [m].
    pub position_w: Vec3,
    /// Initial (or guessed) orientation, body to world.
    pub rot_wb: Rot,
    /// Initial centre-of-mass velocity in the world [m/s].
    pub velocity_w: Vec3,
    /// Initial angular velocity in the body frame [rad/s].
    pub angular_velocity_b: Vec3,
}

impl Body {
    /// A body at rest at the origin with a principal inertia (Jxx, Jyy, Jzz).
    pub fn new(name: impl Into<String>, mass: f64, principal_inertia: [f64; 3]) -> Self {
        Self::with_inertia_tensor(
            name,
            mass,
            Mat3::from_diagonal(&Vec3::from(principal_inertia)),
        )
    }

    /// A body with a full inertia tensor (about the centre of mass, body frame).
    pub fn with_inertia_tensor(name: impl Into<String>, mass: f64, inertia_b: Mat3) -> Self {
        Body {
            name: name.into(),
            mass,
            inertia_b,
            position_w: Vec3::zeros(),
            rot_wb: Rot::identity(),
            velocity_w: Vec3::zeros(),
            angular_velocity_b: Vec3::zeros(),
        }
    }

    /// Sets the initial pose: centre of mass `position_w`, orientation `rot_wb`.
    pub fn at(mut self, position_w: Vec3, rot_wb: Rot) -> Self {
        self.position_w = position_w;
        self.rot_wb = rot_wb;
        self
    }

    /// Sets the initial velocity (centre of mass in world, angular in body frame).
    pub fn moving(mut self, velocity_w: Vec3, angular_velocity_b: Vec3) -> Self {
        self.velocity_w = velocity_w;
        self.angular_velocity_b = angular_velocity_b;
        self
    }

    /// Checks mass, inertia (symmetric positive definite, triangle inequality) and finiteness.
    pub(crate) fn validate(&self) -> Result<()> {
        let bad = |parameter: &'static str, problem: String| MultibodyError::InvalidParameter {
            element: "body",
            name: self.name.clone(),
            parameter,
            problem,
        };
        if self.name.trim().is_empty() {
            return Err(bad("name", "is empty".into()));
        }
        if !self.mass.is_finite() || self.mass <= 0.0 {
            return Err(bad(
                "mass",
                format!("must be positive and finite, got {} kg", self.mass),
            ));
        }
        if !finite33(&self.inertia_b) {
            return Err(bad("inertia", "has a non-finite entry".into()));
        }
        let j = &self.inertia_b;
        let scale = j.abs().max().max(f64::MIN_POSITIVE);
        if (j - j.transpose()).abs().max() > 1e-12 * scale {
            return Err(bad("inertia", "is not symmetric".into()));
        }
        let eig = j.symmetric_eigenvalues();
        let mut e = [eig[0], eig[1], eig[2]];
        e.sort_by(|a, b| a.total_cmp(b));
        if e[0] <= 0.0 {
            return Err(bad(
                "inertia",
                format!(
                    "is not positive definite (principal moments {:.3e}, {:.3e}, {:.3e} kg m^2)",
                    e[0], e[1], e[2]
                ),
            ));
        }
        if e[2] > (e[0] + e[1]) * (1.0 + 1e-9) {
            return Err(bad(
                "inertia",
                format!(
                    "violates the triangle inequality: {:.3e} > {:.3e} + {:.3e} kg m^2",
                    e[2], e[0], e[1]
                ),
            ));
        }
        if !finite3(&self.position_w)
            || !finite3(&self.velocity_w)
            || !finite3(&self.angular_velocity_b)
        {
            return Err(bad("initial state", "has a non-finite component".into()));
        }
        if !self
            .rot_wb
            .quaternion()
            .coords
            .iter()
            .all(|x| x.is_finite())
        {
            return Err(bad("orientation", "has a non-finite component".into()));
        }
        Ok(())
    }
}
