//! Planar joint: marker i's xy plane stays in marker j's xy plane (z axes
//! parallel, origin i in the plane of j). Free: translation along x_j and
//! y_j and rotation about z_j, its three coordinates. Three planar joints to
//! one reference body and in-line pins between the links give a planar
//! mechanism in 3-D without redundant equations.

use super::constraint::{Coordinate, Equation};

two_marker_joint! {
    /// A planar joint between marker i (markers[0]) and marker j (markers[1]).
    Planar, "planar",
    equations: [
        Equation::angle("planar: z_i perpendicular to x_j"),
        Equation::angle("planar: z_i perpendicular to y_j"),
        Equation::length("planar: origin i in the xy plane of j"),
    ],
    coordinates(pair): [
        Coordinate::length("x") => pair.displacement(&pair.mj.x_w()),
        Coordinate::length("y") => pair.displacement(&pair.mj.y_w()),
        Coordinate::angle("rotation") => pair.twist(),
    ],
    friction: [],
    evaluate(pair, rows) {
        pair.put_z_axes_parallel(rows, 0);
        rows.put(2, &pair.along_j(&pair.mj.z_w()));
    }
}
