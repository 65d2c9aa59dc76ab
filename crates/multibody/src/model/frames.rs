//! The marker frames and the input of a constraint block from the bodies'
//! kinematics, and the constraints' memory of a state at the model's
//! start: what the evaluation of the equations and a state's set-up share.

use crate::joint::constraint::{ConstraintInput, CoordinateRow, Need};
use crate::kinematics::{BodyKin, MarkerKin};
use crate::math::{AngleTrack, Mat3, Vec3};
use crate::model::{ConstraintBlock, Model, MAX_CONSTRAINT_MARKERS};
use crate::state::State;

/// The frames of a block's markers from the bodies' kinematics `kin`.
#[inline(always)]
pub(crate) fn block_frames(
    model: &Model,
    kin: &[BodyKin<f64>],
    block: &ConstraintBlock,
    out: &mut [MarkerKin<f64>; MAX_CONSTRAINT_MARKERS],
) -> usize {
    marker_frames(model, block, block.axes, |k| kin[k], out)
}

/// [`block_frames`] into a slice of the block's marker count.
#[inline(always)]
pub(crate) fn block_frames_into(
    model: &Model,
    kin: &[BodyKin<f64>],
    block: &ConstraintBlock,
    out: &mut [MarkerKin<f64>],
) {
    let ids = model.block_markers(block);
    for (slot, id) in out.iter_mut().zip(ids) {
        let m = &model.markers[id.index()];
        let body = m.body.moving().map_or(BodyKin::GROUND, |k| kin[k]);
        *slot = if block.axes {
            MarkerKin::new(body, &m.position_b, &m.rot_bm_matrix)
        } else {
            MarkerKin::origin_only(body, &m.position_b)
        };
    }
}

/// The frames of a block's markers at `state` (outputs; computes the
/// kinematics of the bodies involved from the state).
pub(crate) fn frames_at(
    model: &Model,
    state: &State,
    block: &ConstraintBlock,
    out: &mut [MarkerKin<f64>; MAX_CONSTRAINT_MARKERS],
) -> usize {
    marker_frames(model, block, true, |k| state.kin(k), out)
}

/// The frames of a block's markers into `out`, with `body_kin(k)` the
/// kinematics of moving body `k` (`axes`: with their axes, else origins
/// only); returns how many there are.
#[inline(always)]
pub(crate) fn marker_frames(
    model: &Model,
    block: &ConstraintBlock,
    axes: bool,
    body_kin: impl Fn(usize) -> BodyKin<f64>,
    out: &mut [MarkerKin<f64>; MAX_CONSTRAINT_MARKERS],
) -> usize {
    let ids = model.block_markers(block);
    for (slot, id) in out.iter_mut().zip(ids) {
        let m = &model.markers[id.index()];
        let body = m.body.moving().map_or(BodyKin::GROUND, &body_kin);
        *slot = if axes {
            MarkerKin::new(body, &m.position_b, &m.rot_bm_matrix)
        } else {
            MarkerKin::origin_only(body, &m.position_b)
        };
    }
    ids.len()
}

/// The input of `block`'s constraint at `time`: its markers' `frames`, its
/// parameters, and its part of `memory` (the model's whole memory).
#[inline(always)]
pub(crate) fn block_input<'a>(
    model: &'a Model,
    block: &ConstraintBlock,
    frames: &'a [MarkerKin<f64>],
    time: f64,
    memory: &'a [f64],
    need: Need,
) -> ConstraintInput<'a, f64> {
    ConstraintInput {
        markers: frames,
        time,
        params: &model.parameter_values[block.params.clone()],
        memory: &memory[block.memory.clone()],
        need,
    }
}

/// A frame buffer (contents are overwritten before use).
#[inline(always)]
pub(crate) fn frame_buffer() -> [MarkerKin<f64>; MAX_CONSTRAINT_MARKERS] {
    [MarkerKin {
        body: BodyKin::GROUND,
        arm_w: Vec3::zeros(),
        point_w: Vec3::zeros(),
        rot_wm: Mat3::identity(),
    }; MAX_CONSTRAINT_MARKERS]
}

/// The rate of a two-body coordinate of row `c` at the bodies' kinematics `kin`.
pub(crate) fn coordinate_rate(
    model: &Model,
    kin: &[BodyKin<f64>],
    block: &ConstraintBlock,
    c: &CoordinateRow<f64>,
) -> f64 {
    let bodies = model.block_bodies(block);
    [c.i, c.j]
        .iter()
        .zip(bodies)
        .map(|(jac, b)| {
            let k = b.moving().map_or(BodyKin::GROUND, |k| kin[k]);
            jac.lin_w.dot(&k.velocity_w) + jac.ang_w.dot(&k.omega_w)
        })
        .sum()
}

/// The memory slots of coordinate `k`'s track.
pub(crate) fn track_slots(block: &ConstraintBlock, k: usize) -> std::ops::Range<usize> {
    let start = block.coordinate_memory.start + k * AngleTrack::LEN;
    start..start + AngleTrack::LEN
}

/// Sets the constraints' memory of `state` from its configuration (at model start).
pub(crate) fn init_memory(model: &Model, state: &mut State) {
    let kin: Vec<BodyKin<f64>> = (0..state.position_w.len()).map(|k| state.kin(k)).collect();
    let mut frames = frame_buffer();
    for block in model.constraint_blocks() {
        let n = block_frames(model, &kin, block, &mut frames);
        let c = &block.constraint;
        let mut own = vec![0.0; block.memory.len()];
        let tracks: Vec<AngleTrack> = {
            let frames = &frames[..n];
            let input = block_input(model, block, frames, state.time, &state.memory, Need::All);
            c.init_memory(&input, &mut own);
            (0..c.coordinates().len())
                .map(|k| {
                    let row = c.coordinate_f64(&input, k);
                    AngleTrack {
                        value: row.value,
                        rate: coordinate_rate(model, &kin, block, &row),
                        time: state.time,
                    }
                })
                .collect()
        };
        state.memory[block.memory.clone()].copy_from_slice(&own);
        for (k, track) in tracks.iter().enumerate() {
            state.memory[track_slots(block, k)].copy_from_slice(&track.values());
        }
    }
}
