//! Orientation primitive: the two marker frames keep the same orientation
//! (3 equations); the origins are free.

use super::constraint::{Constraint, ConstraintInput, ConstraintRows, Equation};
use super::primitives::*;
use super::MarkerPair;
use crate::math::Real;
use crate::model::handles::{BodyId, MarkerId};

/// What each equation says.
pub const EQUATIONS: [Equation; 3] = [
    Equation::angle("orientation: z_i perpendicular to x_j"),
    Equation::angle("orientation: z_i perpendicular to y_j"),
    Equation::angle("orientation: y_i perpendicular to x_j"),
];

/// A orientation joint between marker i (markers[0]) and marker j (markers[1]).
#[derive(Debug, Clone, Copy)]
pub struct Orientation {
    pair: MarkerPair,
}

impl Orientation {
    /// The joint between the two markers of `pair`.
    pub fn new(pair: MarkerPair) -> Self {
        Orientation { pair }
    }
}

impl Constraint for Orientation {
    fn kind(&self) -> &'static str {
        "orientation"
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
        let (wi, wj) = (mi.body.omega_w, mj.body.omega_w);
        rows.put(0, &dot1(&mj.x_w(), &wj, &mi.z_w(), &wi, need));
        rows.put(1, &dot1(&mj.y_w(), &wj, &mi.z_w(), &wi, need));
        rows.put(2, &dot1(&mj.x_w(), &wj, &mi.y_w(), &wi, need));
    }
}
