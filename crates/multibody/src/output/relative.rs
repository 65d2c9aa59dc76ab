//! Relative motion at a joint: what a bearing designer pairs with the reaction.

use crate::joint::driver::joint_angle;
use crate::joint::{gear, JointKind};
use crate::math::Vec3;
use crate::model::handles::JointId;
use crate::model::Model;
use crate::state::State;

/// Motion of body i relative to body j at a joint (world components).
#[derive(Debug, Clone, Copy)]
pub struct RelativeMotion {
    /// Velocity of body i's material point minus body j's at the joint point
    /// (marker i origin; pitch point for gears) [m/s]: the slip velocity.
    pub velocity_w: Vec3,
    /// Angular velocity of body i minus body j [rad/s].
    pub angular_velocity_w: Vec3,
    /// Sliding speed along z_j [m/s] (the prismatic / cylindrical coordinate rate).
    pub axial_speed: f64,
    /// Relative rotation rate about z_j [rad/s] (the revolute coordinate rate).
    pub axial_rate: f64,
    /// Rotation of marker i relative to marker j about z_j [rad].
    pub angle: f64,
    /// Translation z_j . (x_i - x_j) [m].
    pub displacement: f64,
}

/// The relative motion at `joint` for the current state.
pub fn relative_motion(model: &Model, state: &State, joint: JointId) -> RelativeMotion {
    let j = model.joint(joint);
    let mi = state.marker_kin(model, j.marker_i);
    let mj = state.marker_kin(model, j.marker_j);
    let point = match &j.kind {
        JointKind::Gear(g) => gear::pitch_frame(g, &state.body_kin(g.carrier)).0,
        _ => mi.point,
    };
    let vi = mi.body.point_velocity(&(point - mi.body.position));
    let vj = mj.body.point_velocity(&(point - mj.body.position));
    let w = mi.body.omega - mj.body.omega;
    let z = mj.z();
    RelativeMotion {
        velocity_w: vi - vj,
        angular_velocity_w: w,
        axial_speed: z.dot(&(vi - vj)),
        axial_rate: z.dot(&w),
        angle: joint_angle(&mi, &mj),
        displacement: z.dot(&(mi.point - mj.point)),
    }
}
