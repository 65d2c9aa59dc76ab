//! Ball (spherical) joint: the two marker origins coincide. 3 equations, the
//! multipliers are minus the world force on body i.

use super::constraint::Equation;

two_marker_joint! {
    /// A ball joint between marker i (markers[0]) and marker j (markers[1]).
    Ball, "ball",
    equations: [
        Equation::length("ball: origins coincide along world x"),
        Equation::length("ball: origins coincide along world y"),
        Equation::length("ball: origins coincide along world z"),
    ],
    needs_marker_axes: false,
    friction: [Ball, LoadedBall],
    evaluate(pair, rows) {
        pair.put_origins_coincide(rows, 0);
    }
}
