//! The frame a load's force and torque vectors are given in: the world, or
//! the marker they act at (a follower load turns with its body).

use crate::kinematics::MarkerKin;
use crate::math::{cst3, Real, Vec3, V3};

/// Where a load's vectors are expressed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LoadFrame {
    /// World components: the load keeps its direction in space.
    #[default]
    World,
    /// Components in the frame of the marker it acts at: it turns with the body.
    Marker,
}

impl LoadFrame {
    /// `v` (components in this frame) in world components, at marker `at`.
    pub fn to_world<S: Real>(self, at: &MarkerKin<S>, v: &Vec3) -> V3<S> {
        let v = cst3::<S>(v);
        match self {
            LoadFrame::World => v,
            LoadFrame::Marker => at.rot_wm * v,
        }
    }
}
