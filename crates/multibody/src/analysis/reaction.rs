//! Joint reactions from the multipliers: the force and torque each joint puts
//! on its bodies, at its points, in the frame the user asks for.
//!
//! A block of equations with multipliers lambda acts on body k with the
//! generalised force -G_k^T lambda: force `-sum lambda_r lin_r` at the centre of
//! mass and torque `-sum lambda_r ang_r` (world). Moved to the joint point P:
//! `torque_P = torque_com - (P - x_com) x force`. The ground side's
//! coefficients are those of a body at the origin, so the same formula
//! holds on both sides.

use super::evaluate::{frame_buffer, frames_at};
use super::relative::RelativeMotion;
use crate::error::{MultibodyError, Result};
use crate::ids::{BodyId, JointId};
use crate::kinematics::{BodyKin, MarkerKin};
use crate::math::{Mat3, Vec3};
use crate::model::{ConstraintBlock, Model};
use crate::state::State;
use crate::workspace::Workspace;

/// The frame a reaction's components are expressed in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Frame {
    /// The world (ground) frame.
    World,
    /// Body i's frame (the joint's body 0).
    BodyI,
    /// Body j's frame (the joint's body 1).
    BodyJ,
    /// Marker i's frame (the first marker on body i).
    MarkerI,
    /// Marker j's frame (the first marker on body j).
    MarkerJ,
}

/// A force and a torque about a point, world components.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wrench {
    /// The body acted on.
    pub body: BodyId,
    /// Force [N].
    pub force_w: Vec3,
    /// Torque about `point_w` [N m].
    pub torque_w: Vec3,
    /// Where the torque is taken [m].
    pub point_w: Vec3,
}

/// The reaction of a joint: ON body i BY body j, and ON body j BY body i.
/// Components in `frame`; points in the world.
#[derive(Debug, Clone, Copy)]
pub struct JointReaction {
    /// Force on body i [N].
    pub force_on_i: Vec3,
    /// Torque on body i about `point_i_w` [N m].
    pub torque_on_i: Vec3,
    /// Force on body j [N].
    pub force_on_j: Vec3,
    /// Torque on body j about `point_j_w` [N m].
    pub torque_on_j: Vec3,
    /// Point of body i where the reaction is reported (marker i origin; pitch point for gears), world [m].
    pub point_i_w: Vec3,
    /// Point of body j (marker j origin; pitch point for gears), world [m].
    pub point_j_w: Vec3,
    /// The frame of the components of forces and torques.
    pub frame: Frame,
    /// `false` when the joint's equations take part in a dependency that was
    /// dropped: then some components are one solution of many.
    pub unique: bool,
    /// Which components of `force_on_i` are determined (all, unless `!unique`).
    pub force_unique: [bool; 3],
    /// Which components of `torque_on_i` are determined.
    pub torque_unique: [bool; 3],
}

/// The frames of a block's markers at `state`, and each body's report
/// point and frame.
struct BlockGeometry {
    frames: [MarkerKin<f64>; crate::model::MAX_CONSTRAINT_MARKERS],
}

impl BlockGeometry {
    /// Inlined, so that the frames are written where the caller keeps them
    /// (not copied out of a returned buffer of every possible marker).
    #[inline(always)]
    fn new(model: &Model, state: &State, block: &ConstraintBlock) -> Self {
        let mut frames = frame_buffer();
        frames_at(model, state, block, &mut frames);
        BlockGeometry { frames }
    }

    /// The first marker on `body` among the block's.
    fn marker_on(&self, model: &Model, block: &ConstraintBlock, body: BodyId) -> Option<usize> {
        model
            .block_markers(block)
            .iter()
            .position(|m| model.markers()[m.index()].body == body)
    }

    /// Where the reaction on local body `t` is reported.
    fn point(&self, model: &Model, state: &State, block: &ConstraintBlock, t: usize) -> Vec3 {
        match model.report_marker(block, t) {
            Some(k) => self.frames[k].point_w,
            None => state
                .position_w(model.block_bodies(block)[t])
                .unwrap_or_default(),
        }
    }
}

/// The block of a joint with at most two bodies, or an error.
fn block_of(model: &Model, joint: JointId) -> Result<&ConstraintBlock> {
    let block = model.joint_block(joint)?;
    if block.bodies.len() > 2 {
        return Err(MultibodyError::InvalidParameter {
            element: "joint",
            name: model.joint(joint)?.name.clone(),
            parameter: "reaction",
            problem: format!(
                "involves {} bodies; read its wrenches with Solution::constraint_wrenches",
                block.bodies.len()
            ),
        });
    }
    Ok(block)
}

/// Force and torque (about the centre of mass) of multipliers `lambda` on
/// local body `t` of `block`.
fn generalised_force(
    ws: &Workspace,
    block: &ConstraintBlock,
    t: usize,
    lambda: &[f64],
) -> (Vec3, Vec3) {
    let nb = block.bodies.len();
    let (mut f, mut tq) = (Vec3::zeros(), Vec3::zeros());
    for (row, &l) in lambda.iter().enumerate() {
        let jac = &ws.rows.jac()[block.jac_offset + row * nb + t];
        f -= l * jac.lin_w;
        tq -= l * jac.ang_w;
    }
    (f, tq)
}

/// The reaction of `joint` after an inverse-dynamics solve, expressed in `frame`.
pub(crate) fn joint_reaction(
    model: &Model,
    state: &State,
    ws: &Workspace,
    joint: JointId,
    frame: Frame,
) -> Result<JointReaction> {
    let block = block_of(model, joint)?;
    let geometry = BlockGeometry::new(model, state, block);
    reaction_with(model, state, ws, block, &geometry, frame)
}

/// A joint's reaction in the world frame, its relative motion and the z
/// axis of its second marker, from one evaluation of its markers' frames:
/// what a revolution records of each joint at every step (the three read
/// one by one evaluate the frames three times).
#[derive(Debug, Clone, Copy)]
pub struct JointOutputs {
    /// The reaction, components in the world frame.
    pub reaction: JointReaction,
    /// Body i's motion relative to body j at the reaction's point.
    pub motion: RelativeMotion,
    /// The z axis of the joint's second marker (unit), world components.
    pub axis_j_w: Vec3,
}

/// [`JointOutputs`] of `joint` after an inverse-dynamics solve: the same
/// numbers as [`joint_reaction`] in the world frame, [`relative_motion`]
/// and the second marker's z axis, each computed alone. `kin`: the bodies'
/// kinematics at `state` if the caller has them (the solve's evaluation),
/// else they are computed from the state.
///
/// Without dependent equations (every component unique) only the frames
/// the outputs read are computed, each as the evaluation computes it, and
/// the arithmetic of [`reaction_with`] and [`relative_motion_in`] is
/// repeated operation for operation, so that the numbers are the same to
/// the bit (`tests/joint_outputs.rs` compares them).
///
/// [`relative_motion`]: super::relative::relative_motion
pub(crate) fn joint_outputs(
    model: &Model,
    state: &State,
    ws: &Workspace,
    kin: Option<&[BodyKin<f64>]>,
    joint: JointId,
) -> Result<JointOutputs> {
    let block = block_of(model, joint)?;
    let markers = model.block_markers(block);
    if markers.len() < 2 {
        return Err(MultibodyError::InvalidParameter {
            element: "joint",
            name: model.joint(joint)?.name.clone(),
            parameter: "markers",
            problem: "has no second marker, whose axis the outputs report".into(),
        });
    }
    if !ws.rows.null_vectors().is_empty() {
        let geometry = BlockGeometry::new(model, state, block);
        let reaction = reaction_with(model, state, ws, block, &geometry, Frame::World)?;
        let motion = super::relative::relative_motion_in(model, state, block, &geometry.frames)?;
        return Ok(JointOutputs {
            reaction,
            motion,
            axis_j_w: geometry.frames[1].z_w(),
        });
    }
    let body_kin = |body: BodyId| match body.moving() {
        None => BodyKin::GROUND,
        Some(k) => kin.map_or_else(|| state.kin(k), |kin| kin[k]),
    };
    let marker = |k: usize| &model.markers()[markers[k].index()];
    // The second marker's whole frame (its axis is an output); of the
    // others only the origins the reaction is reported at.
    let m1 = marker(1);
    let frame1 = MarkerKin::new(body_kin(m1.body), &m1.position_b, &m1.rot_bm_matrix);
    let origin = |k: usize| {
        if k == 1 {
            frame1.point_w
        } else {
            let m = marker(k);
            MarkerKin::origin_only(body_kin(m.body), &m.position_b).point_w
        }
    };
    let bodies = model.block_bodies(block);
    let lambda = &ws.rows.lambda()[block.first_row..block.first_row + block.rows];
    let report = |t: usize| match model.report_marker(block, t) {
        Some(k) => origin(k),
        None => state.position_w(bodies[t]).unwrap_or_default(),
    };
    let point_i = report(0);
    let (fi, ti) = generalised_force(ws, block, 0, lambda);
    let ki = body_kin(bodies[0]);
    let ti = ti - (point_i - ki.position_w).cross(&fi);
    let (fj, tj, point_j) = if bodies.len() > 1 {
        let (f, tq) = generalised_force(ws, block, 1, lambda);
        let p = report(1);
        let x = state.position_w(bodies[1]).unwrap_or_default();
        (f, tq - (p - x).cross(&f), p)
    } else {
        (Vec3::zeros(), Vec3::zeros(), point_i)
    };
    let to_frame = Mat3::identity();
    let reaction = JointReaction {
        force_on_i: to_frame * fi,
        torque_on_i: to_frame * ti,
        force_on_j: to_frame * fj,
        torque_on_j: to_frame * tj,
        point_i_w: point_i,
        point_j_w: point_j,
        frame: Frame::World,
        unique: true,
        force_unique: [true; 3],
        torque_unique: [true; 3],
    };
    // Body i's motion relative to body j at the reaction's point.
    let other = bodies.get(1).copied().unwrap_or(BodyId::GROUND);
    let kj = body_kin(other);
    let vi = ki.point_velocity_w(&(point_i - ki.position_w));
    let vj = kj.point_velocity_w(&(point_i - kj.position_w));
    let w = ki.omega_w - kj.omega_w;
    let first_on_other = markers
        .iter()
        .position(|m| model.markers()[m.index()].body == other);
    let z = match first_on_other {
        None => Vec3::z(),
        Some(1) => frame1.z_w(),
        Some(k) => {
            let m = marker(k);
            MarkerKin::new(body_kin(m.body), &m.position_b, &m.rot_bm_matrix).z_w()
        }
    };
    let motion = RelativeMotion {
        velocity_w: vi - vj,
        angular_velocity_w: w,
        axial_speed: z.dot(&(vi - vj)),
        axial_rate: z.dot(&w),
    };
    Ok(JointOutputs {
        reaction,
        motion,
        axis_j_w: frame1.z_w(),
    })
}

/// The reaction of the joint of `block`, whose markers' frames are in
/// `geometry`, expressed in `frame`.
fn reaction_with(
    model: &Model,
    state: &State,
    ws: &Workspace,
    block: &ConstraintBlock,
    geometry: &BlockGeometry,
    frame: Frame,
) -> Result<JointReaction> {
    let bodies = model.block_bodies(block);
    let lambda = &ws.rows.lambda()[block.first_row..block.first_row + block.rows];
    let side = |t: usize| -> (Vec3, Vec3, Vec3) {
        if t >= bodies.len() {
            let p = geometry.point(model, state, block, 0);
            return (Vec3::zeros(), Vec3::zeros(), p);
        }
        let (f, tq) = generalised_force(ws, block, t, lambda);
        let p = geometry.point(model, state, block, t);
        let x = state.position_w(bodies[t]).unwrap_or_default();
        (f, tq - (p - x).cross(&f), p)
    };
    let (fi, ti, pi) = side(0);
    let (fj, tj, pj) = side(1);
    let rot: Mat3 = match frame {
        Frame::World => Mat3::identity(),
        Frame::BodyI => body_rotation(state, bodies[0]),
        Frame::BodyJ => body_rotation(state, *bodies.get(1).unwrap_or(&BodyId::GROUND)),
        Frame::MarkerI | Frame::MarkerJ => {
            let t = usize::from(frame == Frame::MarkerJ);
            let body = *bodies.get(t).unwrap_or(&BodyId::GROUND);
            match geometry.marker_on(model, block, body) {
                Some(k) => geometry.frames[k].rot_wm,
                None => body_rotation(state, body),
            }
        }
    };
    let to_frame = rot.transpose();
    let (force_unique, torque_unique) = uniqueness(model, state, ws, block, geometry, &to_frame);
    Ok(JointReaction {
        force_on_i: to_frame * fi,
        torque_on_i: to_frame * ti,
        force_on_j: to_frame * fj,
        torque_on_j: to_frame * tj,
        point_i_w: pi,
        point_j_w: pj,
        frame,
        unique: force_unique.iter().chain(&torque_unique).all(|&u| u),
        force_unique,
        torque_unique,
    })
}

fn body_rotation(state: &State, body: BodyId) -> Mat3 {
    state
        .rot_wb(body)
        .unwrap_or_default()
        .to_rotation_matrix()
        .into_inner()
}

/// Which components (in the frame `to_frame * world`) of the reaction on
/// body i are the same for every solution: those that no dependent
/// multiplier direction changes.
fn uniqueness(
    model: &Model,
    state: &State,
    ws: &Workspace,
    block: &ConstraintBlock,
    geometry: &BlockGeometry,
    to_frame: &Mat3,
) -> ([bool; 3], [bool; 3]) {
    let (mut fu, mut tu) = ([true; 3], [true; 3]);
    if ws.rows.null_vectors().is_empty() {
        return (fu, tu);
    }
    let m = ws.kkt.m();
    let nb = block.bodies.len();
    let p = geometry.point(model, state, block, 0);
    let x = state
        .position_w(model.block_bodies(block)[0])
        .unwrap_or_default();
    let arm = p - x;
    for v in ws.rows.null_vectors().chunks(m) {
        let vb = &v[block.first_row..block.first_row + block.rows];
        let (df, dt) = generalised_force(ws, block, 0, vb);
        let dt = dt - arm.cross(&df);
        // The size of the contributions, as a force (torques over the
        // length scale), for a relative test.
        let l = model.length_scale();
        let mut size = 0.0;
        for (row, &v_r) in vb.iter().enumerate() {
            let jac = &ws.rows.jac()[block.jac_offset + row * nb];
            size += v_r.abs() * (jac.lin_w.norm() + jac.ang_w.norm() / l);
        }
        let (sf, st) = (size, size * l);
        let (df, dt) = (to_frame * df, to_frame * dt);
        for c in 0..3 {
            if df[c].abs() > 1e-9 * sf.max(f64::MIN_POSITIVE) {
                fu[c] = false;
            }
            if dt[c].abs() > 1e-9 * st.max(f64::MIN_POSITIVE) {
                tu[c] = false;
            }
        }
    }
    (fu, tu)
}

/// The wrench of `joint` on each of its bodies (world), at its report points.
pub(crate) fn constraint_wrenches(
    model: &Model,
    state: &State,
    ws: &Workspace,
    joint: JointId,
) -> Result<Vec<Wrench>> {
    let block = model.joint_block(joint)?;
    let geometry = BlockGeometry::new(model, state, block);
    let lambda = &ws.rows.lambda()[block.first_row..block.first_row + block.rows];
    Ok(model
        .block_bodies(block)
        .iter()
        .enumerate()
        .map(|(t, &body)| {
            let (f, tq) = generalised_force(ws, block, t, lambda);
            let p = geometry.point(model, state, block, t);
            let x = state.position_w(body).unwrap_or_default();
            Wrench {
                body,
                force_w: f,
                torque_w: tq - (p - x).cross(&f),
                point_w: p,
            }
        })
        .collect())
}
