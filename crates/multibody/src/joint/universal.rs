//! Universal (Cardan) joint: a ball joint plus the cross's two arms, the z axis
//! of marker i and the z axis of marker j, kept perpendicular. Its
//! coordinates: `rotation_j`, the angle of arm z_i about z_j from x_j toward
//! y_j; `rotation_i`, the rotation of body i about its arm z_i against body
//! j (minus the angle of arm z_j about z_i from x_i toward y_i).

use super::constraint::{Coordinate, Equation};
use super::primitives::FixedOn;

two_marker_joint! {
    /// A universal joint between marker i (markers[0]) and marker j (markers[1]).
    Universal, "universal",
    equations: [
        Equation::length("universal: origins coincide along world x"),
        Equation::length("universal: origins coincide along world y"),
        Equation::length("universal: origins coincide along world z"),
        Equation::angle("universal: z_i perpendicular to z_j"),
    ],
    coordinates(pair): [
        Coordinate::angle("rotation_j") => pair.arm_angle(FixedOn::J),
        Coordinate::angle("rotation_i") => pair.arm_angle(FixedOn::I),
    ],
    friction: [],
    evaluate(pair, rows) {
        pair.put_origins_coincide(rows, 0);
        rows.put(3, &pair.perpendicular(&pair.mj.z_w(), &pair.mi.z_w()));
    }
}
