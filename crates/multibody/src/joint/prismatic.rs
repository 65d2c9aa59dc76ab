//! Prismatic (translational) joint: marker i's origin stays on marker j's z
//! axis, and the relative rotation is locked. Its coordinate is the
//! translation z_j . (x_i - x_j).

use super::constraint::{
    ConstraintInput, ConstraintRows, Coordinate, CoordinateRow, Equation, Unit,
};
use super::primitives::*;
use crate::math::Real;

/// What each equation says.
pub const EQUATIONS: [Equation; 5] = [
    Equation::length("prismatic: origin i on axis z_j (along x_j)"),
    Equation::length("prismatic: origin i on axis z_j (along y_j)"),
    Equation::angle("prismatic: z_i perpendicular to x_j"),
    Equation::angle("prismatic: z_i perpendicular to y_j"),
    Equation::angle("prismatic: y_i perpendicular to x_j (no twist)"),
];

/// Its coordinates.
pub const COORDINATES: [Coordinate; 1] = [Coordinate {
    name: "translation",
    unit: Unit::Length,
}];

two_marker_joint! {
    /// A prismatic joint between marker i (markers[0]) and marker j (markers[1]).
    Prismatic, "prismatic", {
        fn evaluate<S: Real>(&self, input: &ConstraintInput<S>, rows: &mut ConstraintRows<S>) {
            let pair = MarkerPairKin::of(input);
            pair.put_origin_on_z_axis(rows, 0);
            pair.put_z_axes_parallel(rows, 2);
            pair.put_no_twist(rows, 4);
        }
        fn coordinates(&self) -> &[Coordinate] {
            &COORDINATES
        }
        fn coordinate<S: Real>(
            &self,
            input: &ConstraintInput<S>,
            index: usize,
        ) -> CoordinateRow<S> {
            let pair = MarkerPairKin::of(input);
            match index {
                0 => pair.displacement(&pair.mj.z_w()),
                _ => unreachable!("prismatic joints have 1 coordinate(s)"),
            }
        }
    }
}
