//! Universal (Cardan) joint: a ball joint plus the cross's two arms, the z axis
//! of marker i and the z axis of marker j, kept perpendicular. Its
//! coordinates: `rotation_j`, the angle of arm z_i about z_j from x_j toward
//! y_j; `rotation_i`, the rotation of body i about its arm z_i against body
//! j (minus the angle of arm z_j about z_i from x_i toward y_i).

use super::constraint::{
    Constraint, ConstraintInput, ConstraintRows, Coordinate, CoordinateRow, Equation, Unit,
};
use super::primitives::*;
use super::MarkerPair;
use crate::math::Real;
use crate::model::handles::{BodyId, MarkerId};

/// What each equation says.
pub const EQUATIONS: [Equation; 4] = [
    Equation::length("universal: origins coincide along world x"),
    Equation::length("universal: origins coincide along world y"),
    Equation::length("universal: origins coincide along world z"),
    Equation::angle("universal: z_i perpendicular to z_j"),
];

/// Its coordinates.
pub const COORDINATES: [Coordinate; 2] = [
    Coordinate {
        name: "rotation_j",
        unit: Unit::Angle,
    },
    Coordinate {
        name: "rotation_i",
        unit: Unit::Angle,
    },
];

/// A universal joint between marker i (markers[0]) and marker j (markers[1]).
#[derive(Debug, Clone, Copy)]
pub struct Universal {
    pair: MarkerPair,
}

impl Universal {
    /// The joint between the two markers of `pair`.
    pub fn new(pair: MarkerPair) -> Self {
        Universal { pair }
    }
}

impl Constraint for Universal {
    fn kind(&self) -> &'static str {
        "universal"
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
        rows.put(0, &point_along(&ex, mi, mj, need));
        rows.put(1, &point_along(&ey, mi, mj, need));
        rows.put(2, &point_along(&ez, mi, mj, need));
        rows.put(
            3,
            &dot1(
                &mj.z_w(),
                &mj.body.omega_w,
                &mi.z_w(),
                &mi.body.omega_w,
                need,
            ),
        );
    }
    fn coordinates(&self) -> &[Coordinate] {
        &COORDINATES
    }
    fn coordinate<S: Real>(&self, input: &ConstraintInput<S>, index: usize) -> CoordinateRow<S> {
        match index {
            0 => {
                let (mi, mj) = (&input.markers[0], &input.markers[1]);
                arm_angle_coordinate(
                    &mj.z_w(),
                    &mj.x_w(),
                    &mj.y_w(),
                    &mi.z_w(),
                    FixedOn::J,
                    &mi.body.omega_w,
                    &mj.body.omega_w,
                )
            }
            1 => {
                let (mi, mj) = (&input.markers[0], &input.markers[1]);
                arm_angle_coordinate(
                    &mi.z_w(),
                    &mi.x_w(),
                    &mi.y_w(),
                    &mj.z_w(),
                    FixedOn::I,
                    &mi.body.omega_w,
                    &mj.body.omega_w,
                )
            }
            _ => unreachable!("universal joints have 2 coordinate(s)"),
        }
    }
}
