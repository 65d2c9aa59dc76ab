//! Cylindrical joint: marker i's origin stays on marker j's z axis and the z
//! axes stay parallel; sliding along and turning about z_j are free (its two
//! coordinates).

use super::constraint::{
    ConstraintInput, ConstraintRows, Coordinate, CoordinateRow, Equation, Unit,
};
use super::primitives::*;
use crate::math::Real;

/// What each equation says.
pub const EQUATIONS: [Equation; 4] = [
    Equation::length("cylindrical: origin i on axis z_j (along x_j)"),
    Equation::length("cylindrical: origin i on axis z_j (along y_j)"),
    Equation::angle("cylindrical: z_i perpendicular to x_j"),
    Equation::angle("cylindrical: z_i perpendicular to y_j"),
];

/// Its coordinates.
pub const COORDINATES: [Coordinate; 2] = [
    Coordinate {
        name: "rotation",
        unit: Unit::Angle,
    },
    Coordinate {
        name: "translation",
        unit: Unit::Length,
    },
];

two_marker_joint! {
    /// A cylindrical joint between marker i (markers[0]) and marker j (markers[1]).
    Cylindrical, "cylindrical", {
        fn evaluate<S: Real>(&self, input: &ConstraintInput<S>, rows: &mut ConstraintRows<S>) {
            let pair = MarkerPairKin::of(input);
            pair.put_origin_on_z_axis(rows, 0);
            pair.put_z_axes_parallel(rows, 2);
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
                1 => pair.displacement(&pair.mj.z_w()),
                _ => unreachable!("cylindrical joints have 2 coordinate(s)"),
            }
        }
    }
}
