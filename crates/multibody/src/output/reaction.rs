//! Joint reactions from the multipliers: the force and torque each joint puts
//! on its two bodies, at its points, in the frame the user asks for.
//!
//! A block of equations with multipliers lambda acts on body k with the
//! generalised force -G_k^T lambda: force `-sum lambda_r lin_r` at the centre of
//! mass and torque `-sum lambda_r ang_r` (world). Moved to the joint point P:
//! `torque_P = torque_com - (P - x_com) x force`.

use crate::joint::{gear, JointKind};
use crate::math::{Rot, Vec3};
use crate::model::handles::{DriverId, JointId};
use crate::model::Model;
use crate::state::State;
use crate::workspace::Workspace;

/// The frame a reaction's components are expressed in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Frame {
    /// The world (ground) frame.
    World,
    /// Body i's frame.
    BodyI,
    /// Body j's frame.
    BodyJ,
    /// Marker i's frame.
    MarkerI,
    /// Marker j's frame.
    MarkerJ,
}

/// The reaction of a joint: ON body i BY body j, and ON body j BY body i.
#[derive(Debug, Clone, Copy)]
pub struct JointReaction {
    /// Force on body i [N].
    pub force_on_i: Vec3,
    /// Torque on body i about `point_i` [N m].
    pub torque_on_i: Vec3,
    /// Force on body j [N].
    pub force_on_j: Vec3,
    /// Torque on body j about `point_j` [N m].
    pub torque_on_j: Vec3,
    /// Point of body i where the reaction is reported (marker i origin; pitch point for gears), world [m].
    pub point_i_w: Vec3,
    /// Point of body j (marker j origin; pitch point for gears), world [m].
    pub point_j_w: Vec3,
    /// The frame of the components of forces and torques (points are always world).
    pub frame: Frame,
    /// `false` when dependent equations were dropped: then this is one of many solutions.
    pub unique: bool,
}

fn frame_rotation(model: &Model, state: &State, joint: JointId, frame: Frame) -> Rot {
    let j = model.joint(joint);
    match frame {
        Frame::World => Rot::identity(),
        Frame::BodyI => state.rotation(model.marker(j.marker_i).body),
        Frame::BodyJ => state.rotation(model.marker(j.marker_j).body),
        Frame::MarkerI => state.marker_kin(model, j.marker_i).rotation(),
        Frame::MarkerJ => state.marker_kin(model, j.marker_j).rotation(),
    }
}

/// The reaction of `joint` after an inverse-dynamics solve, expressed in `frame`.
pub fn joint_reaction(
    model: &Model,
    state: &State,
    ws: &Workspace,
    joint: JointId,
    frame: Frame,
) -> JointReaction {
    let block = model.joint_block(joint);
    let j = model.joint(joint);
    let (mut fi, mut ti, mut fj, mut tj) =
        (Vec3::zeros(), Vec3::zeros(), Vec3::zeros(), Vec3::zeros());
    for r in block.first_row..block.first_row + block.rows {
        let (l, row) = (ws.lambda[r], &ws.rows[r]);
        fi -= l * row.lin_i;
        ti -= l * row.ang_i;
        fj -= l * row.lin_j;
        tj -= l * row.ang_j;
    }
    let (xi, xj) = (state.position(block.body_i), state.position(block.body_j));
    let (pi, pj) = match &j.kind {
        JointKind::Gear(g) => {
            let (c, _) = gear::pitch_frame(g, &state.body_kin(g.carrier));
            (c, c)
        }
        _ => (
            state.marker_point(model, j.marker_i),
            state.marker_point(model, j.marker_j),
        ),
    };
    // The ground side's coefficients are those of a body at the origin, so the
    // same formula holds on both sides.
    let torque_i = ti - (pi - xi).cross(&fi);
    let torque_j = tj - (pj - xj).cross(&fj);
    let rot = frame_rotation(model, state, joint, frame).inverse();
    JointReaction {
        force_on_i: rot * fi,
        torque_on_i: rot * torque_i,
        force_on_j: rot * fj,
        torque_on_j: rot * torque_j,
        point_i_w: pi,
        point_j_w: pj,
        frame,
        unique: ws.reactions_unique(),
    }
}

/// The multipliers of a joint's equations (one per equation, unscaled).
pub fn joint_multipliers<'a>(model: &Model, ws: &'a Workspace, joint: JointId) -> &'a [f64] {
    let b = model.joint_block(joint);
    &ws.lambda[b.first_row..b.first_row + b.rows]
}

/// The effort of a driver: the torque [N m] about z_j (rotation) or the force [N]
/// along z_j (translation) that the driver applies ON body i of its joint.
pub fn driver_effort(model: &Model, ws: &Workspace, driver: DriverId) -> f64 {
    -ws.lambda[model.driver_block(driver).first_row]
}

/// The tooth force of a gear pair [N]: the component along the common tangent
/// of the force ON gear 1 BY gear 2 at the pitch point.
pub fn gear_tooth_force(model: &Model, ws: &Workspace, joint: JointId) -> f64 {
    -ws.lambda[model.joint_block(joint).first_row]
}
