//! In-line primitive: marker i's origin stays on marker j's z axis (2
//! equations). Between two links that are each held in one plane (normal
//! z_j), it is the planar mechanism's pin. Its coordinate is the
//! translation along z_j.

use super::constraint::{Coordinate, Equation};

two_marker_joint! {
    /// A in-line joint between marker i (markers[0]) and marker j (markers[1]).
    InLine, "in-line",
    equations: [
        Equation::length("in-line: origin i on axis z_j (along x_j)"),
        Equation::length("in-line: origin i on axis z_j (along y_j)"),
    ],
    coordinates(pair): [Coordinate::length("translation") => pair.displacement(&pair.mj.z_w())],
    friction: [],
    evaluate(pair, rows) {
        pair.put_origin_on_z_axis(rows, 0);
    }
}
