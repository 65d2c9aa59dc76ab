//! In-plane primitive: marker i's origin stays in marker j's xy plane (1
//! equation). Its coordinates are the origin's position along x_j and y_j.

use super::constraint::{Coordinate, Equation};

two_marker_joint! {
    /// A in-plane joint between marker i (markers[0]) and marker j (markers[1]).
    InPlane, "in-plane",
    equations: [Equation::length("in-plane: origin i in the xy plane of j")],
    coordinates(pair): [
        Coordinate::length("x") => pair.displacement(&pair.mj.x_w()),
        Coordinate::length("y") => pair.displacement(&pair.mj.y_w()),
    ],
    friction: [],
    evaluate(pair, rows) {
        rows.put(0, &pair.along_j(&pair.mj.z_w()));
    }
}
