//! Parallel-axes primitive: z_i stays parallel to z_j (2 equations). Its
//! coordinate is the rotation about z_j.

use super::constraint::{
    ConstraintInput, ConstraintRows, Coordinate, CoordinateRow, Equation, Unit,
};
use super::primitives::*;
use crate::math::Real;

/// What each equation says.
pub const EQUATIONS: [Equation; 2] = [
    Equation::angle("parallel axes: z_i perpendicular to x_j"),
    Equation::angle("parallel axes: z_i perpendicular to y_j"),
];

/// Its coordinates.
pub const COORDINATES: [Coordinate; 1] = [Coordinate {
    name: "rotation",
    unit: Unit::Angle,
}];

two_marker_joint! {
    /// A parallel axes joint between marker i (markers[0]) and marker j (markers[1]).
    ParallelAxes, "parallel axes", {
        fn evaluate<S: Real>(&self, input: &ConstraintInput<S>, rows: &mut ConstraintRows<S>) {
            let pair = MarkerPairKin::of(input);
            pair.put_z_axes_parallel(rows, 0);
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
                0 => pair.twist(),
                _ => unreachable!("parallel axes joints have 1 coordinate(s)"),
            }
        }
    }
}
