//! Fixed joint: a ball joint plus all three relative rotations locked.

use super::constraint::{ConstraintInput, ConstraintRows, Equation};
use super::primitives::*;
use crate::math::Real;

/// What each equation says.
pub const EQUATIONS: [Equation; 6] = [
    Equation::length("fixed: origins coincide along world x"),
    Equation::length("fixed: origins coincide along world y"),
    Equation::length("fixed: origins coincide along world z"),
    Equation::angle("fixed: z_i perpendicular to x_j"),
    Equation::angle("fixed: z_i perpendicular to y_j"),
    Equation::angle("fixed: y_i perpendicular to x_j"),
];

two_marker_joint! {
    /// A fixed joint between marker i (markers[0]) and marker j (markers[1]).
    Fixed, "fixed", {
        fn evaluate<S: Real>(&self, input: &ConstraintInput<S>, rows: &mut ConstraintRows<S>) {
            let pair = MarkerPairKin::of(input);
            pair.put_origins_coincide(rows, 0);
            pair.put_z_axes_parallel(rows, 3);
            pair.put_no_twist(rows, 5);
        }
    }
}
