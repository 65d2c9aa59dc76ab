//! Universal (Cardan) joint: a ball joint plus the cross's two arms, the z axis
//! of marker i and the z axis of marker j, kept perpendicular.

use super::primitives::{dot1, MarkerKin, Need, RowEval};

/// What each equation says.
pub const EQUATIONS: [&str; 4] = [
    "universal: origins coincide along world x",
    "universal: origins coincide along world y",
    "universal: origins coincide along world z",
    "universal: z_i perpendicular to z_j",
];

/// Evaluates the 4 equations.
pub fn rows(mi: &MarkerKin, mj: &MarkerKin, need: Need, out: &mut [RowEval]) {
    super::ball::rows(mi, mj, need, &mut out[..3]);
    out[3] = dot1(&mj.z(), &mj.body.omega, &mi.z(), &mi.body.omega, need);
}
