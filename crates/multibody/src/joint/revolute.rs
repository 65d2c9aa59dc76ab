//! Revolute joint: a ball joint plus the z axes of both markers kept parallel.
//! Its coordinate is the rotation of marker i relative to marker j about z_j.

use super::constraint::{
    ConstraintInput, ConstraintRows, Coordinate, CoordinateRow, Equation, Unit,
};
use super::primitives::*;
use crate::math::Real;

/// What each equation says.
pub const EQUATIONS: [Equation; 5] = [
    Equation::length("revolute: origins coincide along world x"),
    Equation::length("revolute: origins coincide along world y"),
    Equation::length("revolute: origins coincide along world z"),
    Equation::angle("revolute: z_i perpendicular to x_j"),
    Equation::angle("revolute: z_i perpendicular to y_j"),
];

/// Its coordinates.
pub const COORDINATES: [Coordinate; 1] = [Coordinate {
    name: "rotation",
    unit: Unit::Angle,
}];

two_marker_joint! {
    /// A revolute joint between marker i (markers[0]) and marker j (markers[1]).
    Revolute, "revolute", {
        fn evaluate<S: Real>(&self, input: &ConstraintInput<S>, rows: &mut ConstraintRows<S>) {
            let pair = MarkerPairKin::of(input);
            pair.put_origins_coincide(rows, 0);
            pair.put_z_axes_parallel(rows, 3);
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
                _ => unreachable!("revolute joints have 1 coordinate(s)"),
            }
        }
    }
}
