//! Revolute joint: a ball joint plus the z axes of both markers kept parallel.
//! Its coordinate is the rotation of marker i relative to marker j about z_j.

use super::constraint::{
    Constraint, ConstraintInput, ConstraintRows, Coordinate, CoordinateRow, Equation, Unit,
};
use super::primitives::*;
use super::MarkerPair;
use crate::math::Real;
use crate::model::handles::{BodyId, MarkerId};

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

/// A revolute joint between marker i (markers[0]) and marker j (markers[1]).
#[derive(Debug, Clone, Copy)]
pub struct Revolute {
    pair: MarkerPair,
}

impl Revolute {
    /// The joint between the two markers of `pair`.
    pub fn new(pair: MarkerPair) -> Self {
        Revolute { pair }
    }
}

impl Constraint for Revolute {
    fn kind(&self) -> &'static str {
        "revolute"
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
        let [ex, ey, ez] = world_axes::<S>();
        let (wi, wj) = (mi.body.omega_w, mj.body.omega_w);
        rows.put(0, &point_along(&ex, mi, mj, need));
        rows.put(1, &point_along(&ey, mi, mj, need));
        rows.put(2, &point_along(&ez, mi, mj, need));
        rows.put(3, &dot1(&mj.x_w(), &wj, &mi.z_w(), &wi, need));
        rows.put(4, &dot1(&mj.y_w(), &wj, &mi.z_w(), &wi, need));
    }
    fn coordinates(&self) -> &[Coordinate] {
        &COORDINATES
    }
    fn coordinate<S: Real>(&self, input: &ConstraintInput<S>, index: usize) -> CoordinateRow<S> {
        match index {
            0 => twist_coordinate(&input.markers[0], &input.markers[1]),
            _ => unreachable!("revolute joints have 1 coordinate(s)"),
        }
    }
}
