//! Cylindrical joint: marker i's origin stays on marker j's z axis and the z
//! axes stay parallel; sliding along and turning about z_j are free (its two
//! coordinates).

use super::constraint::{Coordinate, Equation};

two_marker_joint! {
    /// A cylindrical joint between marker i (markers[0]) and marker j (markers[1]).
    Cylindrical, "cylindrical",
    equations: [
        Equation::length("cylindrical: origin i on axis z_j (along x_j)"),
        Equation::length("cylindrical: origin i on axis z_j (along y_j)"),
        Equation::angle("cylindrical: z_i perpendicular to x_j"),
        Equation::angle("cylindrical: z_i perpendicular to y_j"),
    ],
    coordinates(pair): [
        Coordinate::angle("rotation") => pair.twist(),
        Coordinate::length("translation") => pair.displacement(&pair.mj.z_w()),
    ],
    friction: [Pin, Sleeve],
    evaluate(pair, rows) {
        pair.put_origin_on_z_axis(rows, 0);
        pair.put_z_axes_parallel(rows, 2);
    }
}
