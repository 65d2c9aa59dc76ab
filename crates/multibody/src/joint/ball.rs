//! Ball (spherical) joint: the two marker origins coincide. 3 equations, the
//! multipliers are minus the world force on body i.

use super::constraint::{ConstraintInput, ConstraintRows, Equation};
use super::primitives::*;
use crate::math::Real;

/// What each equation says.
pub const EQUATIONS: [Equation; 3] = [
    Equation::length("ball: origins coincide along world x"),
    Equation::length("ball: origins coincide along world y"),
    Equation::length("ball: origins coincide along world z"),
];

two_marker_joint! {
    /// A ball joint between marker i (markers[0]) and marker j (markers[1]).
    Ball, "ball", {
        fn needs_marker_axes(&self) -> bool {
            false
        }
        fn evaluate<S: Real>(&self, input: &ConstraintInput<S>, rows: &mut ConstraintRows<S>) {
            let pair = MarkerPairKin::of(input);
            pair.put_origins_coincide(rows, 0);
        }
    }
}
