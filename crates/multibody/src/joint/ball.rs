//! Ball (spherical) joint: the two marker origins coincide. 3 equations, the
//! multipliers are minus the world force on body i.

use super::constraint::{Constraint, ConstraintInput, ConstraintRows, Equation};
use super::primitives::*;
use super::MarkerPair;
use crate::math::Real;
use crate::model::handles::{BodyId, MarkerId};

/// What each equation says.
pub const EQUATIONS: [Equation; 3] = [
    Equation::length("ball: origins coincide along world x"),
    Equation::length("ball: origins coincide along world y"),
    Equation::length("ball: origins coincide along world z"),
];

/// A ball joint between marker i (markers[0]) and marker j (markers[1]).
#[derive(Debug, Clone, Copy)]
pub struct Ball {
    pair: MarkerPair,
}

impl Ball {
    /// The joint between the two markers of `pair`.
    pub fn new(pair: MarkerPair) -> Self {
        Ball { pair }
    }
}

impl Constraint for Ball {
    fn kind(&self) -> &'static str {
        "ball"
    }
    fn markers(&self) -> &[MarkerId] {
        &self.pair.markers
    }
    fn bodies(&self) -> &[BodyId] {
        &self.pair.bodies
    }
    fn equations(&self) -> &[Equation] {
        &EQUATIONS
    }
    fn needs_marker_axes(&self) -> bool {
        false
    }
    fn evaluate<S: Real>(&self, input: &ConstraintInput<S>, rows: &mut ConstraintRows<S>) {
        let (mi, mj, need) = (&input.markers[0], &input.markers[1], input.need);
        let [ex, ey, ez] = world_axes::<S>();
        rows.put(0, &point_along(&ex, mi, mj, need));
        rows.put(1, &point_along(&ey, mi, mj, need));
        rows.put(2, &point_along(&ez, mi, mj, need));
    }
}
