//! Gear pair: a fixed-ratio coupling of two gears' rotations relative to a
//! carrier, whose multiplier is the tooth force at the pitch point.
//!
//! Gear k (k = 1, 2) turns about an axis fixed on the carrier, given by a
//! carrier marker (origin O_k on the axis, z = a_k); a reference marker on the
//! gear gives its angle theta_k, the twist of the gear marker relative to the
//! carrier marker about a_k. The pitch point C is fixed in the carrier frame.
//! With c_k = C - O_k, the pitch radii are r_k = |a_k x c_k| and the tangents
//! t_k = a_k x c_k / r_k; a valid pair has t_2 = s t_1, s = +1 or -1 (spur or
//! bevel, internal or external: the sign follows from the geometry).
//!
//! Equation (holonomic): r_1 theta_1 - s r_2 theta_2 = 0.
//! Velocity row: e_t . (V_1(C) - V_2(C)) = 0 with e_t = t_1, V_k(C) the velocity
//! of gear k's material point at C: no slip at the pitch point along the common
//! tangent. On the constraint manifold (gears on their axes) its derivative is
//! exactly the holonomic equation's, and its multiplier is the tooth force: the
//! reaction is a force `-lambda e_t` on gear 1 at C and `+lambda e_t` on gear 2,
//! so that the bearings of the gears carry what real bearings carry.

use super::primitives::{BodyKin, MarkerKin, RowEval};
use crate::math::{twist_angle, Vec3};
use crate::model::handles::{BodyId, MarkerId};

/// What the user gives to define a gear pair.
#[derive(Debug, Clone, Copy)]
pub struct GearPair {
    /// Carrier marker on gear 1's axis (z = the axis).
    pub carrier_axis_1: MarkerId,
    /// Reference marker on gear 1; theta_1 = 0 when it is aligned with `carrier_axis_1`.
    pub gear_1: MarkerId,
    /// Carrier marker on gear 2's axis.
    pub carrier_axis_2: MarkerId,
    /// Reference marker on gear 2.
    pub gear_2: MarkerId,
    /// The pitch point, in the carrier's body frame (from its centre of mass; world for the ground) [m].
    pub pitch_point_b: Vec3,
}

/// The gear geometry resolved in the carrier frame when the model is built.
#[derive(Debug, Clone, Copy)]
pub struct GearGeometry {
    /// The pair as given.
    pub pair: GearPair,
    /// The carrier body (ground allowed).
    pub carrier: BodyId,
    /// Common tangent at C in the carrier frame (t_1).
    pub tangent_b: Vec3,
    /// Pitch radius of gear 1 [m].
    pub radius_1: f64,
    /// Pitch radius of gear 2 [m].
    pub radius_2: f64,
    /// +1 when the tangents agree, -1 when opposite.
    pub sign: f64,
}

impl GearGeometry {
    /// Transmission ratio theta_2 / theta_1 (= r_1 / (s r_2)).
    pub fn ratio(&self) -> f64 {
        self.radius_1 / (self.sign * self.radius_2)
    }
}

/// What the equation says.
pub const EQUATIONS: [&str; 1] = ["gear: no slip at the pitch point along the common tangent"];

/// The world pitch point and tangent for a carrier state.
pub fn pitch_frame(geometry: &GearGeometry, carrier: &BodyKin) -> (Vec3, Vec3) {
    let c_w = carrier.position + carrier.matrix * geometry.pair.pitch_point_b;
    let t_w = carrier.matrix * geometry.tangent_b;
    (c_w, t_w)
}

/// Raw (wrapped) gear angles theta_1, theta_2 from the four markers.
pub fn raw_angles(ca1: &MarkerKin, g1: &MarkerKin, ca2: &MarkerKin, g2: &MarkerKin) -> (f64, f64) {
    let rel1 = ca1.rotation().inverse() * g1.rotation();
    let rel2 = ca2.rotation().inverse() * g2.rotation();
    (
        twist_angle(&rel1, &Vec3::z()),
        twist_angle(&rel2, &Vec3::z()),
    )
}

/// Evaluates the equation. `theta` are the unwrapped angles (theta_1, theta_2).
pub fn row(
    geometry: &GearGeometry,
    carrier: &BodyKin,
    g1: &BodyKin,
    g2: &BodyKin,
    theta: (f64, f64),
) -> RowEval {
    let (c_w, e_t) = pitch_frame(geometry, carrier);
    let c1 = c_w - g1.position;
    let c2 = c_w - g2.position;
    let v1 = g1.point_velocity(&c1);
    let v2 = g2.point_velocity(&c2);
    let c_dot = carrier.point_velocity(&(c_w - carrier.position));
    let e_dot = carrier.omega.cross(&e_t);
    let gamma = -(e_dot.dot(&(v1 - v2))
        + e_t.dot(
            &(g1.omega.cross(&(c_dot - g1.velocity)) - g2.omega.cross(&(c_dot - g2.velocity))),
        ));
    RowEval {
        phi: geometry.radius_1 * theta.0 - geometry.sign * geometry.radius_2 * theta.1,
        lin_i: e_t,
        ang_i: c1.cross(&e_t),
        lin_j: -e_t,
        ang_j: -c2.cross(&e_t),
        vel_rhs: 0.0,
        gamma,
    }
}
