//! In-line primitive: marker i's origin stays on marker j's z axis (2
//! equations). Between two links that are each held in one plane (normal
//! z_j), it is the planar mechanism's pin. Its coordinate is the
//! translation along z_j.

use super::constraint::{
    ConstraintInput, ConstraintRows, Coordinate, CoordinateRow, Equation, Unit,
};
use super::primitives::*;
use crate::math::Real;

/// What each equation says.
pub const EQUATIONS: [Equation; 2] = [
    Equation::length("in-line: origin i on axis z_j (along x_j)"),
    Equation::length("in-line: origin i on axis z_j (along y_j)"),
];

/// Its coordinates.
pub const COORDINATES: [Coordinate; 1] = [Coordinate {
    name: "translation",
    unit: Unit::Length,
}];

two_marker_joint! {
    /// A in-line joint between marker i (markers[0]) and marker j (markers[1]).
    InLine, "in-line", {
        fn evaluate<S: Real>(&self, input: &ConstraintInput<S>, rows: &mut ConstraintRows<S>) {
            let pair = MarkerPairKin::of(input);
            pair.put_origin_on_z_axis(rows, 0);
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
                _ => unreachable!("in-line joints have 1 coordinate(s)"),
            }
        }
    }
}
