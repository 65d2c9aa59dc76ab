//! Parallel-axes primitive: z_i stays parallel to z_j (2 equations). Its
//! coordinate is the rotation about z_j.

use super::constraint::{
    Constraint, ConstraintInput, ConstraintRows, Coordinate, CoordinateRow, Equation, Unit,
};
use super::primitives::*;
use super::MarkerPair;
use crate::math::Real;
use crate::model::handles::{BodyId, MarkerId};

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

/// A parallel axes joint between marker i (markers[0]) and marker j (markers[1]).
#[derive(Debug, Clone, Copy)]
pub struct ParallelAxes {
    pair: MarkerPair,
}

impl ParallelAxes {
    /// The joint between the two markers of `pair`.
    pub fn new(pair: MarkerPair) -> Self {
        ParallelAxes { pair }
    }
}

impl Constraint for ParallelAxes {
    fn kind(&self) -> &'static str {
        "parallel axes"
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
        let (wi, wj) = (mi.body.omega_w, mj.body.omega_w);
        rows.put(0, &dot1(&mj.x_w(), &wj, &mi.z_w(), &wi, need));
        rows.put(1, &dot1(&mj.y_w(), &wj, &mi.z_w(), &wi, need));
    }
    fn coordinates(&self) -> &[Coordinate] {
        &COORDINATES
    }
    fn coordinate<S: Real>(&self, input: &ConstraintInput<S>, index: usize) -> CoordinateRow<S> {
        match index {
            0 => twist_coordinate(&input.markers[0], &input.markers[1]),
            _ => unreachable!("parallel axes joints have 1 coordinate(s)"),
        }
    }
}
