//! Evaluation of every constraint equation at a state, the refill of the
//! KKT matrix values, and the constraints' memory (unwrapped angles). No
//! allocation.

use crate::joint::constraint::{ConstraintRows, Jac, Need, RowBuffers, Unit};
use crate::kinematics::BodyKin;
use crate::math::{AngleTrack, Mat3};
use crate::model::frames::{
    block_frames, block_frames_into, block_input, coordinate_rate, track_slots,
};
pub(crate) use crate::model::frames::{frame_buffer, frames_at};
use crate::model::{ConstraintBlock, Model, MAX_CONSTRAINT_BODIES};
use crate::state::State;
use crate::workspace::Workspace;

/// Computes the world kinematics of every body into the workspace.
pub(crate) fn update_kinematics(state: &State, ws: &mut Workspace) {
    for (k, kin) in ws.rows.kin_mut().iter_mut().enumerate() {
        *kin = state.kin(k);
    }
}

/// Evaluates the position level of every equation at `state`: residuals,
/// Jacobian rows and velocity right-hand sides (what the assembly and the
/// factorisation use).
pub(crate) fn evaluate_rows(model: &Model, state: &State, ws: &mut Workspace) {
    evaluate(model, state, ws, Need::Positions);
}

/// Evaluates the acceleration right-hand sides gamma only, keeping the rows'
/// residuals and Jacobians: for the acceleration solve once the velocities
/// are known, at unchanged positions.
pub(crate) fn evaluate_rates(model: &Model, state: &State, ws: &mut Workspace) {
    evaluate(model, state, ws, Need::Gamma);
}

/// Updates the velocities alone of the bodies' kinematics and of the
/// blocks' marker frames, whose poses are those of `state` already: the
/// numbers [`update_kinematics`] and the frames' evaluation would give.
fn update_velocities(model: &Model, state: &State, ws: &mut Workspace) {
    let (kin, frames) = ws.rows.velocities_mut();
    for (k, kin) in kin.iter_mut().enumerate() {
        kin.velocity_w = state.velocity_w[k];
        kin.omega_w = kin.rot_wb * state.angular_velocity_b[k];
    }
    for (frame, id) in frames.iter_mut().zip(&model.block_markers) {
        if let Some(k) = model.markers[id.index()].body.moving() {
            frame.body.velocity_w = kin[k].velocity_w;
            frame.body.omega_w = kin[k].omega_w;
        }
    }
}

fn evaluate(model: &Model, state: &State, ws: &mut Workspace, need: Need) {
    // The acceleration right-hand sides after the velocity projection are
    // evaluated at the poses of the position level: its frames are kept,
    // with new velocities.
    let poses = fingerprint(state);
    let same_poses = need == Need::Gamma && ws.rows.frames_of() == Some(poses);
    if same_poses {
        update_velocities(model, state, ws);
    } else {
        update_kinematics(state, ws);
    }
    ws.kkt.count_evaluation();
    let time = state.time;
    let w = ws.rows.split_mut();
    *w.frames_of = Some(poses);
    for block in model.constraint_blocks() {
        let frames = &mut w.frames[block.markers.clone()];
        if !same_poses {
            block_frames_into(model, w.kin, block, frames);
        }
        let input = block_input(model, block, frames, time, &state.memory, need);
        let rows = block.first_row..block.first_row + block.rows;
        let nb = block.bodies.len();
        let buffers = RowBuffers {
            phi: &mut w.phi[rows.clone()],
            vel_rhs: &mut w.vel_rhs[rows.clone()],
            gamma: &mut w.gamma[rows],
            jac: &mut w.jac[block.jac_offset..block.jac_offset + block.rows * nb],
        };
        let mut out =
            ConstraintRows::new(need, buffers, nb, &mut w.memory_next[block.memory.clone()]);
        block.constraint.evaluate_f64(&input, &mut out);
    }
    if need.positions() {
        *w.max_residual = largest_residual(w.phi, w.row_active, w.is_length, w.residual_weights);
    }
}

/// The largest residual over the active equations, each weighted by one
/// over its tolerance (`weights`: lengths, angles), and its row. A NaN wins.
fn largest_residual(
    phi: &[f64],
    active: &[bool],
    is_length: &[bool],
    weights: (f64, f64),
) -> (f64, usize) {
    let mut worst = (0.0, 0);
    let (wl, wa) = weights;
    for (r, ((&phi, &on), &len)) in phi.iter().zip(active).zip(is_length).enumerate() {
        let a = phi.abs() * if len { wl } else { wa };
        #[allow(clippy::neg_cmp_op_on_partial_ord)] // a NaN residual must win
        if on && !(a <= worst.0) {
            worst = (a, r);
        }
    }
    worst
}

/// Commits the constraints' memory at `state`, the configuration of the
/// last position-level evaluation (the converged one): each constraint's
/// own memory as it wrote it there, and the unwrapped angle coordinates
/// (continued from their last values with their rates, so that a step may
/// turn a joint by more than half a turn).
pub(crate) fn commit_memory(model: &Model, state: &mut State, ws: &Workspace) {
    let mut frames = frame_buffer();
    for block in model.constraint_blocks() {
        if !block.memory.is_empty() {
            state.memory[block.memory.clone()]
                .copy_from_slice(&ws.rows.memory_next()[block.memory.clone()]);
        }
        let c = &block.constraint;
        let coords = c.coordinates();
        if !coords.iter().any(|x| x.unit == Unit::Angle) {
            continue;
        }
        let n = block_frames(model, ws.rows.kin(), block, &mut frames);
        let frames = &frames[..n];
        let input = block_input(
            model,
            block,
            frames,
            state.time,
            ws.rows.memory_next(),
            Need::All,
        );
        for (k, x) in coords.iter().enumerate() {
            if x.unit == Unit::Angle {
                let row = c.coordinate_f64(&input, k);
                let slots = track_slots(block, k);
                let track = AngleTrack {
                    value: AngleTrack::read(&state.memory[slots.clone()])
                        .continued(row.value, state.time),
                    rate: coordinate_rate(model, ws.rows.kin(), block, &row),
                    time: state.time,
                };
                state.memory[slots].copy_from_slice(&track.values());
            }
        }
    }
}

/// The value of coordinate `k` of `block` at `state` (angles unwrapped from
/// the state's memory).
pub(crate) fn coordinate_value(
    model: &Model,
    state: &State,
    block: &ConstraintBlock,
    k: usize,
) -> f64 {
    let mut frames = frame_buffer();
    let n = frames_at(model, state, block, &mut frames);
    let input = block_input(
        model,
        block,
        &frames[..n],
        state.time,
        &state.memory,
        Need::All,
    );
    let c = &block.constraint;
    let raw = c.coordinate_f64(&input, k).value;
    match c.coordinates()[k].unit {
        Unit::Angle => {
            AngleTrack::read(&state.memory[track_slots(block, k)]).continued(raw, state.time)
        }
        Unit::Length => raw,
    }
}

/// Largest relative residual over the active equations, and its row, at the
/// last full evaluation (found while evaluating).
pub(crate) fn max_residual(ws: &Workspace) -> (f64, usize) {
    ws.rows.max_residual()
}

pub(crate) use crate::kkt::system::Metric;

/// Writes the scaled Jacobian rows into the KKT values (body columns in body
/// frame), each row scaled to a unit diagonal of G W^-1 G^T for the metric W.
pub(crate) fn fill_matrix(model: &Model, ws: &mut Workspace, metric: Metric) {
    match metric {
        Metric::Mass => fill_rows::<true>(model, ws),
        Metric::Unit => fill_rows::<false>(model, ws),
    }
}

/// [`fill_matrix`] for one metric (`MASS`: the bodies' inverse masses).
fn fill_rows<const MASS: bool>(model: &Model, ws: &mut Workspace) {
    let w = ws.rows.split_mut();
    let rows = RowInputs {
        kin: w.kin,
        jac: w.jac,
        inv_inertia: w.inv_inertia,
        active: w.row_active,
    };
    let (map, vals) = ws.kkt.rows_and_values();
    let layout = |r| (map.slots(r), map.bodies(r));
    let (row_scale, vel_rhs, vel_rhs_scaled) = (w.row_scale, &*w.vel_rhs, w.vel_rhs_scaled);
    write_scaled_rows::<MASS, false>(model, rows, layout, vals, |r, scale| {
        row_scale[r] = scale.unwrap_or(0.0);
        vel_rhs_scaled[r] = scale.map_or(0.0, |s| s * vel_rhs[r]);
    });
}

/// What the scaled Jacobian rows are made of: the bodies' kinematics and
/// inverse inertias, the equations' Jacobian blocks, and which equations
/// are active.
#[derive(Clone, Copy)]
pub(crate) struct RowInputs<'a> {
    pub kin: &'a [BodyKin<f64>],
    pub jac: &'a [Jac<f64>],
    pub inv_inertia: &'a [Mat3],
    pub active: &'a [bool],
}

/// Writes every equation's Jacobian row, scaled to a unit diagonal of
/// G W^-1 G^T ([`scaled_row`]), into the KKT values `vals` through the
/// equation's value slots and moving bodies that `layout(r)` gives (6 slots
/// per moving body, then the diagonal, 0). `ADD`: the slots are zeroed and
/// the row added onto them; otherwise the row is written over them. An
/// inactive equation gets zeros and -1 on its diagonal. `scaled(r, scale)`
/// is told each equation's scale, `None` for an inactive one. Shared by the
/// matrix of the constraint solves and the implicit integrator's iteration
/// matrix; inlined into both, as it is refilled every step.
#[inline(always)]
pub(crate) fn write_scaled_rows<'a, const MASS: bool, const ADD: bool>(
    model: &Model,
    rows: RowInputs<'_>,
    layout: impl Fn(usize) -> (&'a [u32], &'a [(u32, u32)]),
    vals: &mut [f64],
    mut scaled: impl FnMut(usize, Option<f64>),
) {
    let mut coef = [[0.0; 6]; MAX_CONSTRAINT_BODIES];
    for block in model.constraint_blocks() {
        let nb = block.bodies.len();
        for r in block.first_row..block.first_row + block.rows {
            let (slots, moving) = layout(r);
            let (diag, off_diag) = slots.split_last().expect("a diagonal slot");
            let diag = *diag as usize;
            if !rows.active[r] {
                for s in off_diag {
                    vals[*s as usize] = 0.0;
                }
                vals[diag] = -1.0;
                scaled(r, None);
                continue;
            }
            let base = block.jac_offset + (r - block.first_row) * nb;
            let scale = scaled_row::<MASS>(
                model,
                rows.kin,
                &rows.jac[base..],
                rows.inv_inertia,
                moving,
                &mut coef,
            );
            scaled(r, Some(scale));
            if ADD {
                for s in off_diag {
                    vals[*s as usize] = 0.0;
                }
            }
            for (t, c) in coef.iter().enumerate().take(moving.len()) {
                let s6 = &slots[6 * t..6 * t + 6];
                for a in 0..6 {
                    let v = &mut vals[s6[a] as usize];
                    *v = if ADD { *v + scale * c[a] } else { scale * c[a] };
                }
            }
            vals[diag] = 0.0;
        }
    }
}

/// The body columns of one equation's Jacobian row (its blocks `jac`,
/// at the positions `moving` gives: world linear part, body angular part)
/// into `coef`, one per moving body, and the scale that makes the row's
/// diagonal of G W^-1 G^T one (`MASS`: W the bodies' masses; otherwise the
/// unit metric of the rank test).
#[inline(always)]
pub(crate) fn scaled_row<const MASS: bool>(
    model: &Model,
    kin: &[BodyKin<f64>],
    jac: &[Jac<f64>],
    inv_inertia: &[Mat3],
    moving: &[(u32, u32)],
    coef: &mut [[f64; 6]; MAX_CONSTRAINT_BODIES],
) -> f64 {
    let mut schur = 0.0;
    for (t, &(k, local)) in moving.iter().enumerate() {
        let (k, jac) = (k as usize, &jac[local as usize]);
        let ang_b = kin[k].rot_wb.tr_mul(&jac.ang_w);
        let lin = jac.lin_w;
        schur += if MASS {
            lin.norm_squared() / model.bodies[k].mass + ang_b.dot(&(inv_inertia[k] * ang_b))
        } else {
            let inv_l2 = 1.0 / (model.length_scale * model.length_scale);
            lin.norm_squared() + ang_b.norm_squared() * inv_l2
        };
        coef[t] = [lin.x, lin.y, lin.z, ang_b.x, ang_b.y, ang_b.z];
    }
    if schur > 0.0 && schur.is_finite() {
        1.0 / schur.sqrt()
    } else {
        1.0
    }
}

/// One value folded into a fingerprint.
#[inline(always)]
fn mix(h: u64, x: f64) -> u64 {
    h.rotate_left(7) ^ x.to_bits().wrapping_mul(0x9E37_79B9_7F4A_7C15)
}

/// A cheap fingerprint of the configuration and time, to know whether the
/// current factorisation belongs to `state`. Each body's seven pose values
/// are named one by one (a chain of iterators over the vectors cost four
/// times as many instructions).
pub(crate) fn fingerprint(state: &State) -> u64 {
    let mut h: u64 = state.time.to_bits();
    for (p, q) in state.position_w.iter().zip(&state.rot_wb) {
        let c = &q.coords;
        for x in [p.x, p.y, p.z, c.x, c.y, c.z, c.w] {
            h = mix(h, x);
        }
    }
    h
}

/// A fingerprint of the configuration, the velocities and the time: what
/// reactions depend on.
pub(crate) fn motion_fingerprint(state: &State) -> u64 {
    let mut h = fingerprint(state);
    for (v, w) in state.velocity_w.iter().zip(&state.angular_velocity_b) {
        for x in [v.x, v.y, v.z, w.x, w.y, w.z] {
            h = mix(h, x);
        }
    }
    h
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{exp_rotation, Rot, Vec3};
    use crate::model::{Body, ModelBuilder};

    /// Two links, a revolute to the ground and a ball between them, their
    /// markers away from the centres of mass and turned, so that every
    /// acceleration right-hand side depends on poses and velocities.
    fn two_links() -> Model {
        let mut b = ModelBuilder::new();
        let turn = Rot::from_scaled_axis(Vec3::new(0.3, -0.2, 0.4));
        let l1 = b
            .add_body(Body::new("l1", 1.0, [0.1, 0.2, 0.3]).at(Vec3::new(0.1, 0.0, -0.2), turn))
            .unwrap();
        let l2 = b
            .add_body(Body::new("l2", 2.0, [0.2, 0.1, 0.3]).at(Vec3::new(0.3, 0.1, -0.4), turn))
            .unwrap();
        let g = b
            .add_marker("g", b.ground(), Vec3::zeros(), Rot::identity())
            .unwrap();
        let p1 = b
            .add_marker("p1", l1, Vec3::new(-0.1, 0.05, 0.2), turn)
            .unwrap();
        let q1 = b
            .add_marker("q1", l1, Vec3::new(0.1, -0.05, -0.1), Rot::identity())
            .unwrap();
        let q2 = b
            .add_marker("q2", l2, Vec3::new(-0.1, 0.0, 0.1), Rot::identity())
            .unwrap();
        b.revolute("pin", p1, g).unwrap();
        b.ball("ball", q2, q1).unwrap();
        b.build().unwrap()
    }

    /// The acceleration right-hand sides at `state` in a new workspace
    /// (every frame evaluated from the state).
    fn fresh_gamma(model: &Model, state: &State) -> Vec<f64> {
        let mut ws = Workspace::new(model).unwrap();
        evaluate_rates(model, state, &mut ws);
        ws.rows.gamma().to_vec()
    }

    fn assert_same_bits(got: &[f64], want: &[f64]) {
        assert!(want.iter().any(|&g| g != 0.0), "gamma {want:?}");
        for (a, b) in got.iter().zip(want) {
            assert_eq!(a.to_bits(), b.to_bits(), "{got:?} against {want:?}");
        }
    }

    /// At the poses of the last position-level evaluation the rates keep
    /// its frames and update their velocities: the numbers of a fresh
    /// evaluation, to the bit. At other poses nothing is kept.
    #[test]
    fn rates_keep_the_frames_of_the_same_poses_only() {
        let model = two_links();
        let mut state = State::initial(&model);
        let mut ws = Workspace::new(&model).unwrap();
        state.velocity_w[0] = Vec3::new(0.5, -0.2, 0.1);
        state.angular_velocity_b[0] = Vec3::new(1.0, 2.0, -0.5);
        evaluate_rows(&model, &state, &mut ws);
        // New velocities at the same poses.
        state.velocity_w[1] = Vec3::new(-0.3, 0.4, 0.2);
        state.angular_velocity_b[1] = Vec3::new(-1.5, 0.7, 2.5);
        state.angular_velocity_b[0] = Vec3::new(0.2, -3.0, 1.0);
        evaluate_rates(&model, &state, &mut ws);
        assert_same_bits(ws.rows.gamma(), &fresh_gamma(&model, &state));
        // Moved poses, no position-level evaluation in between.
        state.position_w[1] += Vec3::new(0.02, -0.01, 0.03);
        state.rot_wb[0] *= exp_rotation(&Vec3::new(0.1, 0.05, -0.2));
        evaluate_rates(&model, &state, &mut ws);
        assert_same_bits(ws.rows.gamma(), &fresh_gamma(&model, &state));
    }
}
