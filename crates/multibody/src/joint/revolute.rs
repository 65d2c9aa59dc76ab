//! Revolute joint: a ball joint plus the z axes of both markers kept parallel.
//! Its coordinate is the rotation of marker i relative to marker j about z_j.

use super::constraint::{Coordinate, Equation};

two_marker_joint! {
    /// A revolute joint between marker i (markers[0]) and marker j (markers[1]).
    Revolute, "revolute",
    equations: [
        Equation::length("revolute: origins coincide along world x"),
        Equation::length("revolute: origins coincide along world y"),
        Equation::length("revolute: origins coincide along world z"),
        Equation::angle("revolute: z_i perpendicular to x_j"),
        Equation::angle("revolute: z_i perpendicular to y_j"),
    ],
    coordinates(pair): [Coordinate::angle("rotation") => pair.twist()],
    friction: [Pin, Sleeve],
    evaluate(pair, rows) {
        pair.put_origins_coincide(rows, 0);
        pair.put_z_axes_parallel(rows, 3);
    }
}
