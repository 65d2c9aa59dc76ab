//! Markers: frames fixed on a body, where joints and forces attach.

use super::handles::BodyId;
use crate::math::{Mat3, Rot, Vec3};

/// A frame fixed on a body (or the ground).
#[derive(Debug, Clone)]
pub struct Marker {
    /// Unique name.
    pub name: String,
    /// The body it is fixed on.
    pub body: BodyId,
    /// Origin, from the body's centre of mass, in the body frame [m]
    /// (for the ground: the world position).
    pub position_b: Vec3,
    /// Orientation of the marker frame relative to the body frame (marker -> body).
    pub orientation_b: Rot,
    /// `orientation_b` as a matrix (cached: evaluations use it every step).
    pub matrix_b: Mat3,
}
