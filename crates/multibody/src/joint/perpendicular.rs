//! Perpendicular primitive: z_i stays perpendicular to z_j (1 equation).

use super::constraint::{Constraint, ConstraintInput, ConstraintRows, Equation};
use super::primitives::*;
use super::MarkerPair;
use crate::math::Real;
use crate::model::handles::{BodyId, MarkerId};

/// What each equation says.
pub const EQUATIONS: [Equation; 1] = [Equation::angle("perpendicular: z_i perpendicular to z_j")];

/// A perpendicular joint between marker i (markers[0]) and marker j (markers[1]).
#[derive(Debug, Clone, Copy)]
pub struct Perpendicular {
    pair: MarkerPair,
}

impl Perpendicular {
    /// The joint between the two markers of `pair`.
    pub fn new(pair: MarkerPair) -> Self {
        Perpendicular { pair }
    }
}

impl Constraint for Perpendicular {
    fn kind(&self) -> &'static str {
        "perpendicular"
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
        rows.put(
            0,
            &dot1(
                &mj.z_w(),
                &mj.body.omega_w,
                &mi.z_w(),
                &mi.body.omega_w,
                need,
            ),
        );
    }
}
