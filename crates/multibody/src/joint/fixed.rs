//! Fixed joint: a ball joint plus all three relative rotations locked.

use super::constraint::Equation;

two_marker_joint! {
    /// A fixed joint between marker i (markers[0]) and marker j (markers[1]).
    Fixed, "fixed",
    equations: [
        Equation::length("fixed: origins coincide along world x"),
        Equation::length("fixed: origins coincide along world y"),
        Equation::length("fixed: origins coincide along world z"),
        Equation::angle("fixed: z_i perpendicular to x_j"),
        Equation::angle("fixed: z_i perpendicular to y_j"),
        Equation::angle("fixed: y_i perpendicular to x_j"),
    ],
    friction: [],
    evaluate(pair, rows) {
        pair.put_origins_coincide(rows, 0);
        pair.put_same_orientation(rows, 3);
    }
}
