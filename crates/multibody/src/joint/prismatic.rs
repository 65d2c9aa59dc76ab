//! Prismatic (translational) joint: marker i's origin stays on marker j's z
//! axis, and the relative rotation is locked. Its coordinate is the
//! translation z_j . (x_i - x_j).

use super::constraint::{Coordinate, Equation};

two_marker_joint! {
    /// A prismatic joint between marker i (markers[0]) and marker j (markers[1]).
    Prismatic, "prismatic",
    equations: [
        Equation::length("prismatic: origin i on axis z_j (along x_j)"),
        Equation::length("prismatic: origin i on axis z_j (along y_j)"),
        Equation::angle("prismatic: z_i perpendicular to x_j"),
        Equation::angle("prismatic: z_i perpendicular to y_j"),
        Equation::angle("prismatic: y_i perpendicular to x_j (no twist)"),
    ],
    coordinates(pair): [Coordinate::length("translation") => pair.displacement(&pair.mj.z_w())],
    friction: [Slider, Sleeve],
    evaluate(pair, rows) {
        pair.put_origin_on_z_axis(rows, 0);
        pair.put_same_orientation(rows, 2);
    }
}
