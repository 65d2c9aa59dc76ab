//! Parallel-axes primitive: z_i stays parallel to z_j (2 equations). Its
//! coordinate is the rotation about z_j.

use super::constraint::{Coordinate, Equation};

two_marker_joint! {
    /// A parallel axes joint between marker i (markers[0]) and marker j (markers[1]).
    ParallelAxes, "parallel axes",
    equations: [
        Equation::angle("parallel axes: z_i perpendicular to x_j"),
        Equation::angle("parallel axes: z_i perpendicular to y_j"),
    ],
    coordinates(pair): [Coordinate::angle("rotation") => pair.twist()],
    friction: [],
    evaluate(pair, rows) {
        pair.put_z_axes_parallel(rows, 0);
    }
}
