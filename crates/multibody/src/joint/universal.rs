//! Universal (Cardan) joint: a ball joint plus the cross's two arms, the z axis
//! of marker i and the z axis of marker j, kept perpendicular. Its
//! coordinates: `rotation_j`, the angle of arm z_i about z_j from x_j toward
//! y_j; `rotation_i`, the rotation of body i about its arm z_i against body
//! j (minus the angle of arm z_j about z_i from x_i toward y_i).

use super::constraint::{
    ConstraintInput, ConstraintRows, Coordinate, CoordinateRow, Equation, Unit,
};
use super::primitives::*;
use crate::math::Real;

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

two_marker_joint! {
    /// A universal joint between marker i (markers[0]) and marker j (markers[1]).
    Universal, "universal", {
        fn evaluate<S: Real>(&self, input: &ConstraintInput<S>, rows: &mut ConstraintRows<S>) {
            let pair = MarkerPairKin::of(input);
            pair.put_origins_coincide(rows, 0);
            rows.put(3, &pair.perpendicular(&pair.mj.z_w(), &pair.mi.z_w()));
        }
        fn coordinates(&self) -> &[Coordinate] {
            &COORDINATES
        }
        fn coordinate<S: Real>(
            &self,
            input: &ConstraintInput<S>,
            index: usize,
        ) -> CoordinateRow<S> {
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
}
