//! Revolute joint: a ball joint plus the z axes of both markers kept parallel.
//! The joint coordinate is the rotation of marker i relative to marker j about z_j.

use super::primitives::{dot1, MarkerKin, Need, RowEval};

/// What each equation says.
pub const EQUATIONS: [&str; 5] = [
    "revolute: origins coincide along world x",
    "revolute: origins coincide along world y",
    "revolute: origins coincide along world z",
    "revolute: z_i perpendicular to x_j",
    "revolute: z_i perpendicular to y_j",
];

/// Evaluates the 5 equations.
pub fn rows(mi: &MarkerKin, mj: &MarkerKin, need: Need, out: &mut [RowEval]) {
    super::ball::rows(mi, mj, need, &mut out[..3]);
    let (wi, wj) = (mi.body.omega, mj.body.omega);
    out[3] = dot1(&mj.x(), &wj, &mi.z(), &wi, need);
    out[4] = dot1(&mj.y(), &wj, &mi.z(), &wi, need);
}
