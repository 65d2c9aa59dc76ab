//! Evaluation of every constraint equation at a state, and the refill of the
//! KKT matrix values. No allocation.

use crate::joint::primitives::{MarkerKin, Need, RowEval};
use crate::joint::{driver, gear, JointKind};
use crate::math::wrap_angle;
use crate::model::{ConstraintOwner, Model};
use crate::state::State;
use crate::workspace::Workspace;

/// Computes the world kinematics of every body into the workspace.
pub(crate) fn update_kinematics(state: &State, ws: &mut Workspace) {
    for (k, kin) in ws.kin.iter_mut().enumerate() {
        *kin = state.body_kin(crate::model::handles::BodyId(k));
    }
}

fn marker_kin(model: &Model, ws: &Workspace, id: crate::model::handles::MarkerId) -> MarkerKin {
    let m = model.marker(id);
    MarkerKin::with_matrix(
        body_kin(ws, m.body),
        &m.position_b,
        &m.orientation_b,
        &m.matrix_b,
    )
}

/// The marker frames of a two-marker joint, without axes for a ball joint.
fn joint_markers(
    model: &Model,
    ws: &Workspace,
    joint: &crate::joint::Joint,
) -> (MarkerKin, MarkerKin) {
    if matches!(joint.kind, JointKind::Ball) {
        let origin = |id| {
            let m = model.marker(id);
            MarkerKin::origin_only(body_kin(ws, m.body), &m.position_b, &m.orientation_b)
        };
        (origin(joint.marker_i), origin(joint.marker_j))
    } else {
        (
            marker_kin(model, ws, joint.marker_i),
            marker_kin(model, ws, joint.marker_j),
        )
    }
}

fn body_kin(ws: &Workspace, b: crate::model::handles::BodyId) -> crate::joint::primitives::BodyKin {
    b.moving()
        .map_or(crate::joint::primitives::BodyKin::GROUND, |k| ws.kin[k])
}

/// The unwrapped gear angles of joint `k` for the current kinematics.
fn gear_angles(
    model: &Model,
    ws: &Workspace,
    state: &State,
    k: usize,
    g: &gear::GearGeometry,
) -> (f64, f64) {
    let p = &g.pair;
    let (r1, r2) = gear::raw_angles(
        &marker_kin(model, ws, p.carrier_axis_1),
        &marker_kin(model, ws, p.gear_1),
        &marker_kin(model, ws, p.carrier_axis_2),
        &marker_kin(model, ws, p.gear_2),
    );
    let (m1, m2) = state.gear_angles[k];
    (m1 + wrap_angle(r1 - m1), m2 + wrap_angle(r2 - m2))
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

/// Where a block's evaluated rows go: the stored rows for the position
/// level, a scratch buffer for gamma alone (the stored rows keep the rest).
fn block_rows<'a>(
    rows: &'a mut [RowEval],
    buffer: &'a mut [RowEval; MAX_BLOCK_ROWS],
    range: std::ops::Range<usize>,
    need: Need,
) -> &'a mut [RowEval] {
    if need.positions() {
        &mut rows[range]
    } else {
        &mut buffer[..range.len()]
    }
}

/// The most equations one block has (the fixed joint).
const MAX_BLOCK_ROWS: usize = 6;

fn evaluate(model: &Model, state: &State, ws: &mut Workspace, need: Need) {
    update_kinematics(state, ws);
    ws.stats.evaluations += 1;
    let t = state.time;
    let mut worst = (0.0, 0);
    // Gamma alone goes through a small buffer, so that the stored rows keep
    // their residuals and Jacobians.
    let mut buffer = [RowEval::default(); MAX_BLOCK_ROWS];
    for block in model.constraint_blocks() {
        let range = block.first_row..block.first_row + block.rows;
        match block.owner {
            ConstraintOwner::Joint(jid) => {
                let joint = model.joint(jid);
                if let JointKind::Gear(g) = &joint.kind {
                    if need.positions() {
                        ws.gear_theta[jid.index()] = gear_angles(model, ws, state, jid.index(), g);
                    }
                    let row = gear::row(
                        g,
                        &body_kin(ws, g.carrier),
                        &body_kin(ws, block.body_i),
                        &body_kin(ws, block.body_j),
                        ws.gear_theta[jid.index()],
                    );
                    block_rows(&mut ws.rows, &mut buffer, range.clone(), need)[0] = row;
                } else {
                    let (mi, mj) = joint_markers(model, ws, joint);
                    let out = block_rows(&mut ws.rows, &mut buffer, range.clone(), need);
                    joint.kind.rows(&mi, &mj, need, out);
                }
            }
            ConstraintOwner::Driver(did) => {
                let d = model.driver(did);
                let joint = model.joint(d.joint);
                let mi = marker_kin(model, ws, joint.marker_i);
                let mj = marker_kin(model, ws, joint.marker_j);
                let row = driver::row(d.coordinate, &d.profile, t, &mi, &mj, need);
                block_rows(&mut ws.rows, &mut buffer, range.clone(), need)[0] = row;
            }
        }
        // While the block's rows are in cache: gamma to its compact copy,
        // the residuals into the largest one.
        let out: &[RowEval] = if need.positions() {
            &ws.rows[range.clone()]
        } else {
            &buffer[..block.rows]
        };
        if need.gamma() {
            for (r, row) in range.clone().zip(out) {
                ws.gamma[r] = row.gamma;
            }
        }
        if need.positions() {
            fold_residuals(&mut worst, block.first_row, out, &ws.row_active[range]);
        }
    }
    if need.positions() {
        ws.max_residual = worst;
    }
}

/// Sets the stored gear angles to the raw angles of the state (at model start).
pub(crate) fn reset_gear_angles(model: &Model, state: &mut State) {
    for (k, j) in model.joints().iter().enumerate() {
        if let JointKind::Gear(g) = &j.kind {
            let p = &g.pair;
            let (r1, r2) = gear::raw_angles(
                &state.marker_kin(model, p.carrier_axis_1),
                &state.marker_kin(model, p.gear_1),
                &state.marker_kin(model, p.carrier_axis_2),
                &state.marker_kin(model, p.gear_2),
            );
            state.gear_angles[k] = (r1, r2);
        }
    }
}

/// Stores the current unwrapped gear angles in the state (after convergence).
/// The last full evaluation must have been at `state`.
pub(crate) fn commit_gear_angles(state: &mut State, ws: &Workspace) {
    for &k in &ws.gear_joints {
        state.gear_angles[k] = ws.gear_theta[k];
    }
}

/// Largest absolute residual over the active equations, and its row, at the
/// last full evaluation (found while evaluating, when the rows are in cache).
pub(crate) fn max_residual(ws: &Workspace) -> (f64, usize) {
    ws.max_residual
}

/// Folds the residuals of `rows` (starting at row `first`) into `worst`; a NaN wins.
fn fold_residuals(worst: &mut (f64, usize), first: usize, rows: &[RowEval], active: &[bool]) {
    for (i, (row, &on)) in rows.iter().zip(active).enumerate() {
        let a = row.phi.abs();
        if on && !(a <= worst.0) {
            *worst = (a, first + i);
        }
    }
}

/// Writes the scaled Jacobian rows into the KKT values (body columns in body frame).
pub(crate) fn fill_matrix(model: &Model, ws: &mut Workspace) {
    let vals = ws.pattern.lower.val_mut();
    for block in model.constraint_blocks() {
        let sides = [block.body_i.moving(), block.body_j.moving()];
        for r in block.first_row..block.first_row + block.rows {
            let slots = &ws.pattern.row_slots[r];
            if !ws.row_active[r] {
                for s in slots.iter().take(12) {
                    if *s != crate::kkt::pattern::NO_VALUE {
                        vals[*s as usize] = 0.0;
                    }
                }
                vals[slots[12] as usize] = -1.0;
                ws.row_scale[r] = 0.0;
                ws.vel_rhs_scaled[r] = 0.0;
                continue;
            }
            let row = &ws.rows[r];
            let mut coef = [[0.0; 6]; 2];
            let mut schur = 0.0;
            for (side, body) in sides.iter().enumerate() {
                if let Some(k) = body {
                    let (lin, ang) = if side == 0 {
                        (row.lin_i, row.ang_i)
                    } else {
                        (row.lin_j, row.ang_j)
                    };
                    let ang_b = ws.kin[*k].matrix.transpose() * ang;
                    let b = &model.bodies()[*k];
                    schur += lin.norm_squared() / b.mass + ang_b.dot(&(ws.inv_inertia[*k] * ang_b));
                    coef[side] = [lin.x, lin.y, lin.z, ang_b.x, ang_b.y, ang_b.z];
                }
            }
            let scale = if schur > 0.0 && schur.is_finite() {
                1.0 / schur.sqrt()
            } else {
                1.0
            };
            ws.row_scale[r] = scale;
            ws.vel_rhs_scaled[r] = scale * row.vel_rhs;
            for side in 0..2 {
                if sides[side].is_some() {
                    for c in 0..6 {
                        vals[slots[6 * side + c] as usize] = scale * coef[side][c];
                    }
                }
            }
            vals[slots[12] as usize] = 0.0;
        }
    }
}

/// A cheap fingerprint of the configuration and time, to know whether the
/// current factorisation belongs to `state`.
pub(crate) fn fingerprint(state: &State) -> u64 {
    let mut h: u64 = state.time.to_bits();
    for (p, q) in state.position_w.iter().zip(&state.orientation) {
        for x in p.iter().chain(q.coords.iter()) {
            h = h.rotate_left(7) ^ x.to_bits().wrapping_mul(0x9E37_79B9_7F4A_7C15);
        }
    }
    h
}

/// Evaluates, fills and factorises at `state`, remembering the fingerprint.
pub(crate) fn factorize_at(model: &Model, state: &State, ws: &mut Workspace) -> crate::Result<()> {
    evaluate_rows(model, state, ws);
    fill_matrix(model, ws);
    ws.stats.factorizations += 1;
    ws.solver.factorize(&ws.pattern)?;
    ws.factored_for = Some(fingerprint(state));
    Ok(())
}

/// Makes sure the factorisation belongs to `state` (refactorises if not).
pub(crate) fn ensure_factorized(
    model: &Model,
    state: &State,
    ws: &mut Workspace,
) -> crate::Result<()> {
    if ws.factored_for != Some(fingerprint(state)) {
        factorize_at(model, state, ws)?;
    }
    Ok(())
}
