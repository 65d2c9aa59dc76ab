//! Orientation primitive: the two marker frames keep the same orientation
//! (3 equations); the origins are free.

use super::constraint::Equation;

two_marker_joint! {
    /// A orientation joint between marker i (markers[0]) and marker j (markers[1]).
    Orientation, "orientation",
    equations: [
        Equation::angle("orientation: z_i perpendicular to x_j"),
        Equation::angle("orientation: z_i perpendicular to y_j"),
        Equation::angle("orientation: y_i perpendicular to x_j"),
    ],
    friction: [],
    evaluate(pair, rows) {
        pair.put_same_orientation(rows, 0);
    }
}
