//! Perpendicular primitive: z_i stays perpendicular to z_j (1 equation).

use super::constraint::{ConstraintInput, ConstraintRows, Equation};
use super::primitives::*;
use crate::math::Real;

/// What each equation says.
pub const EQUATIONS: [Equation; 1] = [Equation::angle("perpendicular: z_i perpendicular to z_j")];

two_marker_joint! {
    /// A perpendicular joint between marker i (markers[0]) and marker j (markers[1]).
    Perpendicular, "perpendicular", {
        fn evaluate<S: Real>(&self, input: &ConstraintInput<S>, rows: &mut ConstraintRows<S>) {
            let pair = MarkerPairKin::of(input);
            rows.put(0, &pair.perpendicular(&pair.mj.z_w(), &pair.mi.z_w()));
        }
    }
}
