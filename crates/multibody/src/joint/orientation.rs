//! Orientation primitive: the two marker frames keep the same orientation
//! (3 equations); the origins are free.

use super::constraint::{ConstraintInput, ConstraintRows, Equation};
use super::primitives::*;
use crate::math::Real;

/// What each equation says.
pub const EQUATIONS: [Equation; 3] = [
    Equation::angle("orientation: z_i perpendicular to x_j"),
    Equation::angle("orientation: z_i perpendicular to y_j"),
    Equation::angle("orientation: y_i perpendicular to x_j"),
];

two_marker_joint! {
    /// A orientation joint between marker i (markers[0]) and marker j (markers[1]).
    Orientation, "orientation", {
        fn evaluate<S: Real>(&self, input: &ConstraintInput<S>, rows: &mut ConstraintRows<S>) {
            let pair = MarkerPairKin::of(input);
            pair.put_z_axes_parallel(rows, 0);
            pair.put_no_twist(rows, 2);
        }
    }
}
