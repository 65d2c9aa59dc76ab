//! Prismatic (translational) joint: marker i's origin stays on marker j's z
//! axis, and the relative rotation is locked. Its coordinate is the
//! translation z_j . (x_i - x_j).

use super::constraint::{
    Constraint, ConstraintInput, ConstraintRows, Coordinate, CoordinateRow, Equation, Unit,
};
use super::primitives::*;
use super::MarkerPair;
use crate::math::Real;
use crate::model::handles::{BodyId, MarkerId};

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

/// A prismatic joint between marker i (markers[0]) and marker j (markers[1]).
#[derive(Debug, Clone, Copy)]
pub struct Prismatic {
    pair: MarkerPair,
}

impl Prismatic {
    /// The joint between the two markers of `pair`.
    pub fn new(pair: MarkerPair) -> Self {
        Prismatic { pair }
    }
}

impl Constraint for Prismatic {
    fn kind(&self) -> &'static str {
        "prismatic"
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
        rows.put(0, &dot2(&mj.x_w(), mi, mj, need));
        rows.put(1, &dot2(&mj.y_w(), mi, mj, need));
        rows.put(2, &dot1(&mj.x_w(), &wj, &mi.z_w(), &wi, need));
        rows.put(3, &dot1(&mj.y_w(), &wj, &mi.z_w(), &wi, need));
        rows.put(4, &dot1(&mj.x_w(), &wj, &mi.y_w(), &wi, need));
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
            _ => unreachable!("prismatic joints have 1 coordinate(s)"),
        }
    }
}
