//! In-plane primitive: marker i's origin stays in marker j's xy plane (1
//! equation). Its coordinates are the origin's position along x_j and y_j.

use super::constraint::{
    ConstraintInput, ConstraintRows, Coordinate, CoordinateRow, Equation, Unit,
};
use super::primitives::*;
use crate::math::Real;

/// What each equation says.
pub const EQUATIONS: [Equation; 1] = [Equation::length("in-plane: origin i in the xy plane of j")];

/// Its coordinates.
pub const COORDINATES: [Coordinate; 2] = [
    Coordinate {
        name: "x",
        unit: Unit::Length,
    },
    Coordinate {
        name: "y",
        unit: Unit::Length,
    },
];

two_marker_joint! {
    /// A in-plane joint between marker i (markers[0]) and marker j (markers[1]).
    InPlane, "in-plane", {
        fn evaluate<S: Real>(&self, input: &ConstraintInput<S>, rows: &mut ConstraintRows<S>) {
            let pair = MarkerPairKin::of(input);
            rows.put(0, &pair.along_j(&pair.mj.z_w()));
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
                _ => unreachable!("in-plane joints have 2 coordinate(s)"),
            }
        }
    }
}
