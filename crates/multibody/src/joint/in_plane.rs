//! In-plane primitive: marker i's origin stays in marker j's xy plane (1
//! equation). Its coordinates are the origin's position along x_j and y_j.

use super::constraint::{
    Constraint, ConstraintInput, ConstraintRows, Coordinate, CoordinateRow, Equation, Unit,
};
use super::primitives::*;
use super::MarkerPair;
use crate::math::Real;
use crate::model::handles::{BodyId, MarkerId};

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

/// A in-plane joint between marker i (markers[0]) and marker j (markers[1]).
#[derive(Debug, Clone, Copy)]
pub struct InPlane {
    pair: MarkerPair,
}

impl InPlane {
    /// The joint between the two markers of `pair`.
    pub fn new(pair: MarkerPair) -> Self {
        InPlane { pair }
    }
}

impl Constraint for InPlane {
    fn kind(&self) -> &'static str {
        "in-plane"
    }
    fn markers(&self) -> &[MarkerId] {
        &self.pair.markers
    }
    fn bodies(&self) -> &[BodyId] {
        &self.pair.bodies
    }
    fn equations(&self) -> &[Equation] {
        &EQUATIONS
    }
    fn evaluate<S: Real>(&self, input: &ConstraintInput<S>, rows: &mut ConstraintRows<S>) {
        let (mi, mj, need) = (&input.markers[0], &input.markers[1], input.need);
        rows.put(0, &dot2(&mj.z_w(), mi, mj, need));
    }
    fn coordinates(&self) -> &[Coordinate] {
        &COORDINATES
    }
    fn coordinate<S: Real>(&self, input: &ConstraintInput<S>, index: usize) -> CoordinateRow<S> {
        match index {
            0 => displacement_coordinate(
                &input.markers[1].x_w(),
                &input.markers[0],
                &input.markers[1],
            ),
            1 => displacement_coordinate(
                &input.markers[1].y_w(),
                &input.markers[0],
                &input.markers[1],
            ),
            _ => unreachable!("in-plane joints have 2 coordinate(s)"),
        }
    }
}
