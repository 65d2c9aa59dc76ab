//! Perpendicular primitive: z_i stays perpendicular to z_j (1 equation).

use super::constraint::Equation;

two_marker_joint! {
    /// A perpendicular joint between marker i (markers[0]) and marker j (markers[1]).
    Perpendicular, "perpendicular",
    equations: [Equation::angle("perpendicular: z_i perpendicular to z_j")],
    friction: [],
    evaluate(pair, rows) {
        rows.put(0, &pair.perpendicular(&pair.mj.z_w(), &pair.mi.z_w()));
    }
}
