//! Coulomb friction in joints, driven by the joint's own reaction, in the
//! manner of the established codes: a friction element on a joint turns the
//! joint's reaction into a normal load through the joint's geometry, and
//! opposes the sliding at the contact surface with a regularised Coulomb
//! law (no discontinuity at zero speed).
//!
//! Normal load N (reaction ON body i BY body j at the joint point, marker
//! j's z axis the joint axis; F_r the force across the axis, F_a along it,
//! M_b the moment across the axis, M_a about it):
//!
//! | geometry | joints | normal load | sliding speed at the surface |
//! |---|---|---|---|
//! | pin (radius r, length b) | revolute, cylindrical | `|F_r| + 2 |M_b| / b + preload` | `sqrt((r w_a)^2 + v_a^2)` |
//! | ball (radius r) | ball | `|F| + preload` | `r |w|` |
//! | slider (contact length b) | prismatic | `|F_r| + 2 |M| / b + preload` | `|v_a|` |
//!
//! A moment across a pin, or any moment on a slider, is carried by two
//! opposite contact forces a length b apart: `2 |M| / b` adds to the load.
//! The friction force has magnitude `mu(s) N` along the sliding direction,
//! scaled by `s / sqrt(s^2 + v_t^2)` (s the sliding speed, v_t the
//! transition speed): full Coulomb friction above v_t, a steep linear rise
//! through zero below it. `mu(s) = mu_d + (mu_s - mu_d) exp(-(s / v_t)^2)`
//! (static coefficient at rest, dynamic when sliding). The dissipated power
//! `mu N s^2 / sqrt(s^2 + v_t^2)` is never negative.

use crate::error::{MultibodyError, Result};
use crate::math::Vec3;

/// The joint geometry that turns a reaction into a normal load.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FrictionGeometry {
    /// A pin of radius `radius` and length `length` (revolute, cylindrical).
    Pin {
        /// [m].
        radius: f64,
        /// [m].
        length: f64,
    },
    /// A ball of radius `radius` (ball joints).
    Ball {
        /// [m].
        radius: f64,
    },
    /// A slider guided over `length` (prismatic).
    Slider {
        /// [m].
        length: f64,
    },
}

/// A friction element on a joint.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointFriction {
    /// Static coefficient (at rest).
    pub mu_static: f64,
    /// Dynamic coefficient (sliding).
    pub mu_dynamic: f64,
    /// Sliding speed below which friction is regularised, and the Stribeck speed [m/s].
    pub transition_speed: f64,
    /// A normal load present without any reaction [N].
    pub preload: f64,
    /// The joint's geometry.
    pub geometry: FrictionGeometry,
}

impl JointFriction {
    /// Checks the values; the error names the parameter.
    pub(crate) fn validate(&self, name: &str) -> Result<()> {
        let bad = |parameter: &'static str, v: f64, limit: &str| MultibodyError::InvalidParameter {
            element: "friction",
            name: name.into(),
            parameter,
            problem: format!("must be {limit}, got {v}"),
        };
        for (p, v) in [
            ("mu_static", self.mu_static),
            ("mu_dynamic", self.mu_dynamic),
            ("preload", self.preload),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(bad(p, v, "finite and non-negative"));
            }
        }
        if !(self.transition_speed.is_finite() && self.transition_speed > 0.0) {
            return Err(bad(
                "transition_speed",
                self.transition_speed,
                "finite and positive",
            ));
        }
        let positive = |p: &'static str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(bad(p, v, "finite and positive"))
            }
        };
        match self.geometry {
            FrictionGeometry::Pin { radius, length } => {
                positive("radius", radius)?;
                positive("length", length)
            }
            FrictionGeometry::Ball { radius } => positive("radius", radius),
            FrictionGeometry::Slider { length } => positive("length", length),
        }
    }

    /// The coefficient at sliding speed `s`.
    pub fn coefficient(&self, s: f64) -> f64 {
        let x = s / self.transition_speed;
        self.mu_dynamic + (self.mu_static - self.mu_dynamic) * (-x * x).exp()
    }

    /// Which joint kinds this geometry fits.
    pub(crate) fn fits(&self, kind: &str) -> bool {
        matches!(
            (self.geometry, kind),
            (FrictionGeometry::Pin { .. }, "revolute" | "cylindrical")
                | (FrictionGeometry::Ball { .. }, "ball")
                | (FrictionGeometry::Slider { .. }, "prismatic")
        )
    }

    /// The friction at a joint: from the reaction on body i (`force_w`,
    /// `torque_w` about the joint point), the relative motion at the point
    /// (`velocity_w`, `omega_w`: body i against body j) and the joint axis
    /// `axis_w` (marker j's z).
    pub fn evaluate(
        &self,
        force_w: &Vec3,
        torque_w: &Vec3,
        velocity_w: &Vec3,
        omega_w: &Vec3,
        axis_w: &Vec3,
    ) -> FrictionState {
        let z = axis_w;
        let across = |v: &Vec3| v - z * z.dot(v);
        let (normal, slip_w, arm) = match self.geometry {
            FrictionGeometry::Pin { radius, length } => {
                let n = across(force_w).norm() + 2.0 * across(torque_w).norm() / length;
                // Sliding at the pin surface: tangential r w_a and axial v_a,
                // as a vector of (rotation, axial) parts.
                (
                    n,
                    Vec3::new(radius * z.dot(omega_w), z.dot(velocity_w), 0.0),
                    radius,
                )
            }
            FrictionGeometry::Ball { radius } => (force_w.norm(), radius * omega_w, radius),
            FrictionGeometry::Slider { length } => (
                across(force_w).norm() + 2.0 * torque_w.norm() / length,
                Vec3::new(0.0, z.dot(velocity_w), 0.0),
                0.0,
            ),
        };
        let normal = normal + self.preload;
        let s = slip_w.norm();
        let mu = self.coefficient(s);
        let f = mu * normal;
        // Regularised direction: slip / sqrt(s^2 + v_t^2).
        let reg = 1.0 / (s * s + self.transition_speed * self.transition_speed).sqrt();
        let (force_on_i_w, torque_on_i_w) = match self.geometry {
            FrictionGeometry::Pin { .. } => {
                let torque = -f * arm * slip_w.x * reg;
                let axial = -f * slip_w.y * reg;
                (z * axial, z * torque)
            }
            FrictionGeometry::Ball { .. } => (Vec3::zeros(), -f * arm * slip_w * reg),
            FrictionGeometry::Slider { .. } => (z * (-f * slip_w.y * reg), Vec3::zeros()),
        };
        FrictionState {
            normal_load: normal,
            sliding_speed: s,
            coefficient: mu,
            force_on_i_w,
            torque_on_i_w,
            power: f * s * s * reg,
        }
    }
}

/// The friction of a joint at one state.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct FrictionState {
    /// Normal load [N].
    pub normal_load: f64,
    /// Sliding speed at the contact surface [m/s].
    pub sliding_speed: f64,
    /// The coefficient at that speed.
    pub coefficient: f64,
    /// Friction force ON body i BY body j [N] (the opposite on j).
    pub force_on_i_w: Vec3,
    /// Friction torque ON body i about the joint point [N m].
    pub torque_on_i_w: Vec3,
    /// Dissipated power [W], never negative.
    pub power: f64,
}
