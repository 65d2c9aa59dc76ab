//! Planar joint: marker i's xy plane stays in marker j's xy plane (z axes
//! parallel, origin i in the plane of j). Free: translation along x_j and
//! y_j and rotation about z_j, its three coordinates. Three planar joints to
//! one reference body and in-line pins between the links give a planar
//! mechanism in 3-D without redundant equations.

use super::constraint::{
    Constraint, ConstraintInput, ConstraintRows, Coordinate, CoordinateRow, Equation, Unit,
};
use super::primitives::*;
use super::MarkerPair;
use crate::math::Real;
use crate::model::handles::{BodyId, MarkerId};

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

/// A planar joint between marker i (markers[0]) and marker j (markers[1]).
#[derive(Debug, Clone, Copy)]
pub struct Planar {
    pair: MarkerPair,
}

impl Planar {
    /// The joint between the two markers of `pair`.
    pub fn new(pair: MarkerPair) -> Self {
        Planar { pair }
    }
}

impl Constraint for Planar {
    fn kind(&self) -> &'static str {
        "planar"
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
        rows.put(2, &dot2(&mj.z_w(), mi, mj, need));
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
            2 => twist_coordinate(&input.markers[0], &input.markers[1]),
            _ => unreachable!("planar joints have 3 coordinate(s)"),
        }
    }
}
