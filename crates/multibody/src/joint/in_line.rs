//! In-line primitive: marker i's origin stays on marker j's z axis (2
//! equations). Between two links that are each held in one plane (normal
//! z_j), it is the planar mechanism's pin. Its coordinate is the
//! translation along z_j.

use super::constraint::{
    Constraint, ConstraintInput, ConstraintRows, Coordinate, CoordinateRow, Equation, Unit,
};
use super::primitives::*;
use super::MarkerPair;
use crate::math::Real;
use crate::model::handles::{BodyId, MarkerId};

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

/// A in-line joint between marker i (markers[0]) and marker j (markers[1]).
#[derive(Debug, Clone, Copy)]
pub struct InLine {
    pair: MarkerPair,
}

impl InLine {
    /// The joint between the two markers of `pair`.
    pub fn new(pair: MarkerPair) -> Self {
        InLine { pair }
    }
}

impl Constraint for InLine {
    fn kind(&self) -> &'static str {
        "in-line"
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
        rows.put(0, &dot2(&mj.x_w(), mi, mj, need));
        rows.put(1, &dot2(&mj.y_w(), mi, mj, need));
    }
    fn coordinates(&self) -> &[Coordinate] {
        &COORDINATES
    }
    fn coordinate<S: Real>(&self, input: &ConstraintInput<S>, index: usize) -> CoordinateRow<S> {
        match index {
            0 => displacement_coordinate(
                &input.markers[1].z_w(),
                &input.markers[0],
                &input.markers[1],
            ),
            _ => unreachable!("in-line joints have 1 coordinate(s)"),
        }
    }
}
