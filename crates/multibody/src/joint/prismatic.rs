//! Prismatic (translational) joint: a cylindrical joint whose rotation about
//! z_j is locked too. The joint coordinate is z_j . (x_i - x_j).

use super::primitives::{dot1, MarkerKin, Need, RowEval};

/// What each equation says.
pub const EQUATIONS: [&str; 5] = [
    "prismatic: origin i on axis z_j (along x_j)",
    "prismatic: origin i on axis z_j (along y_j)",
    "prismatic: z_i perpendicular to x_j",
    "prismatic: z_i perpendicular to y_j",
    "prismatic: y_i perpendicular to x_j (no twist)",
];

/// Evaluates the 5 equations.
pub fn rows(mi: &MarkerKin, mj: &MarkerKin, need: Need, out: &mut [RowEval]) {
    super::cylindrical::rows(mi, mj, need, &mut out[..4]);
    out[4] = dot1(&mj.x(), &mj.body.omega, &mi.y(), &mi.body.omega, need);
}
