//! Planar joint: marker i's xy plane stays in marker j's xy plane (z axes
//! parallel, origin i in the plane of j). Free: translation along x_j and
//! y_j and rotation about z_j, its three coordinates. Three planar joints to
//! one reference body and in-line pins between the links give a planar
//! mechanism in 3-D without redundant equations.

use super::constraint::{
    ConstraintInput, ConstraintRows, Coordinate, CoordinateRow, Equation, Unit,
};
use super::primitives::*;
use crate::math::Real;

/// What each equation says.
pub const EQUATIONS: [Equation; 3] = [
    Equation::angle("planar: z_i perpendicular to x_j"),
    Equation::angle("planar: z_i perpendicular to y_j"),
    Equation::length("planar: origin i in the xy plane of j"),
];

/// Its coordinates.
pub const COORDINATES: [Coordinate; 3] = [
    Coordinate {
        name: "x",
        unit: Unit::Length,
    },
    Coordinate {
        name: "y",
        unit: Unit::Length,
    },
    Coordinate {
        name: "rotation",
        unit: Unit::Angle,
    },
];

two_marker_joint! {
    /// A planar joint between marker i (markers[0]) and marker j (markers[1]).
    Planar, "planar", {
        fn evaluate<S: Real>(&self, input: &ConstraintInput<S>, rows: &mut ConstraintRows<S>) {
            let pair = MarkerPairKin::of(input);
            pair.put_z_axes_parallel(rows, 0);
            rows.put(2, &pair.along_j(&pair.mj.z_w()));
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
                0 => pair.displacement(&pair.mj.x_w()),
                1 => pair.displacement(&pair.mj.y_w()),
                2 => pair.twist(),
                _ => unreachable!("planar joints have 3 coordinate(s)"),
            }
        }
    }
}
