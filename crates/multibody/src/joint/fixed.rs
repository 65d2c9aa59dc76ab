//! Fixed joint: a ball joint plus all three relative rotations locked.

use super::primitives::{dot1, MarkerKin, Need, RowEval};

/// What each equation says.
pub const EQUATIONS: [&str; 6] = [
    "fixed: origins coincide along world x",
    "fixed: origins coincide along world y",
    "fixed: origins coincide along world z",
    "fixed: z_i perpendicular to x_j",
    "fixed: z_i perpendicular to y_j",
    "fixed: y_i perpendicular to x_j",
];

/// Evaluates the 6 equations.
pub fn rows(mi: &MarkerKin, mj: &MarkerKin, need: Need, out: &mut [RowEval]) {
    super::revolute::rows(mi, mj, need, &mut out[..5]);
    out[5] = dot1(&mj.x(), &mj.body.omega, &mi.y(), &mi.body.omega, need);
}
