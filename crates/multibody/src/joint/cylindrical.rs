//! Cylindrical joint: marker i's origin stays on marker j's z axis and the z
//! axes stay parallel; sliding along and turning about z_j are free.

use super::primitives::{dot1, dot2, MarkerKin, Need, RowEval};

/// What each equation says.
pub const EQUATIONS: [&str; 4] = [
    "cylindrical: origin i on axis z_j (along x_j)",
    "cylindrical: origin i on axis z_j (along y_j)",
    "cylindrical: z_i perpendicular to x_j",
    "cylindrical: z_i perpendicular to y_j",
];

/// Evaluates the 4 equations.
pub fn rows(mi: &MarkerKin, mj: &MarkerKin, need: Need, out: &mut [RowEval]) {
    let (wi, wj) = (mi.body.omega, mj.body.omega);
    out[0] = dot2(&mj.x(), mi, mj, need);
    out[1] = dot2(&mj.y(), mi, mj, need);
    out[2] = dot1(&mj.x(), &wj, &mi.z(), &wi, need);
    out[3] = dot1(&mj.y(), &wj, &mi.z(), &wi, need);
}
