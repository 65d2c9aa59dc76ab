//! Ball (spherical) joint: the two marker origins coincide. 3 equations, the
//! multipliers are minus the world force on body i.

use super::primitives::{point_along, MarkerKin, Need, RowEval};
use crate::math::Vec3;

/// What each equation says.
pub const EQUATIONS: [&str; 3] = [
    "ball: origins coincide along world x",
    "ball: origins coincide along world y",
    "ball: origins coincide along world z",
];

/// Evaluates the 3 equations.
pub fn rows(mi: &MarkerKin, mj: &MarkerKin, need: Need, out: &mut [RowEval]) {
    out[0] = point_along(&Vec3::x(), mi, mj, need);
    out[1] = point_along(&Vec3::y(), mi, mj, need);
    out[2] = point_along(&Vec3::z(), mi, mj, need);
}
