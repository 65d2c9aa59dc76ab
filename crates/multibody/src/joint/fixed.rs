//! Fixed joint: a ball joint plus all three relative rotations locked.

use super::constraint::{Constraint, ConstraintInput, ConstraintRows, Equation};
use super::primitives::*;
use super::MarkerPair;
use crate::math::Real;
use crate::model::handles::{BodyId, MarkerId};

/// What each equation says.
pub const EQUATIONS: [Equation; 6] = [
    Equation::length("fixed: origins coincide along world x"),
    Equation::length("fixed: origins coincide along world y"),
    Equation::length("fixed: origins coincide along world z"),
    Equation::angle("fixed: z_i perpendicular to x_j"),
    Equation::angle("fixed: z_i perpendicular to y_j"),
    Equation::angle("fixed: y_i perpendicular to x_j"),
];

/// A fixed joint between marker i (markers[0]) and marker j (markers[1]).
#[derive(Debug, Clone, Copy)]
pub struct Fixed {
    pair: MarkerPair,
}

impl Fixed {
    /// The joint between the two markers of `pair`.
    pub fn new(pair: MarkerPair) -> Self {
        Fixed { pair }
    }
}

impl Constraint for Fixed {
    fn kind(&self) -> &'static str {
        "fixed"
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
    fn evaluate<S: Real>(&self, input: &ConstraintInput<S>, rows: &mut ConstraintRows<S>) {
        let (mi, mj, need) = (&input.markers[0], &input.markers[1], input.need);
        let [ex, ey, ez] = world_axes::<S>();
        let (wi, wj) = (mi.body.omega_w, mj.body.omega_w);
        rows.put(0, &point_along(&ex, mi, mj, need));
        rows.put(1, &point_along(&ey, mi, mj, need));
        rows.put(2, &point_along(&ez, mi, mj, need));
        rows.put(3, &dot1(&mj.x_w(), &wj, &mi.z_w(), &wi, need));
        rows.put(4, &dot1(&mj.y_w(), &wj, &mi.z_w(), &wi, need));
        rows.put(5, &dot1(&mj.x_w(), &wj, &mi.y_w(), &wi, need));
    }
}
