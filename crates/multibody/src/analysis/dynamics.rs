//! Velocity projection, applied forces and inverse dynamics (accelerations and
//! multipliers), all with the factorisation of the current configuration.

use super::evaluate::{ensure_factorized, evaluate_rates};
use crate::force::ForceElement;
use crate::math::Vec3;
use crate::model::Model;
use crate::state::State;
use crate::workspace::Workspace;
use crate::{MultibodyError, Result};

/// Replaces the velocities of `state` by the consistent velocities closest to
/// them in the kinetic-energy norm: solves [M G^T; G 0][nu; mu] = [M nu_guess; b].
/// Free motions the constraints do not fix (a rod spinning between two ball
/// joints) keep the guess's value.
pub fn project_velocities(model: &Model, state: &mut State, ws: &mut Workspace) -> Result<()> {
    ensure_factorized(model, state, ws)?;
    project_velocities_factorized(model, state, ws)
}

/// [`project_velocities`] when the workspace is known to be factorised at
/// `state` (inside a step, right after the assembly).
pub(crate) fn project_velocities_factorized(
    model: &Model,
    state: &mut State,
    ws: &mut Workspace,
) -> Result<()> {
    let n = ws.pattern.n;
    for (k, b) in model.bodies().iter().enumerate() {
        let v = b.mass * state.velocity_w[k];
        let h = b.inertia_b * state.angular_velocity_b[k];
        ws.rhs[6 * k..6 * k + 6].copy_from_slice(&[v.x, v.y, v.z, h.x, h.y, h.z]);
    }
    for r in 0..ws.pattern.m {
        ws.rhs[n + r] = ws.vel_rhs_scaled[r];
    }
    ws.stats.solves += 1;
    ws.solver.solve_in_place(&ws.pattern, &mut ws.rhs);
    for k in 0..state.velocity_w.len() {
        let d = &ws.rhs[6 * k..6 * k + 6];
        state.velocity_w[k] = Vec3::new(d[0], d[1], d[2]);
        state.angular_velocity_b[k] = Vec3::new(d[3], d[4], d[5]);
    }
    if ws.rhs[..n].iter().any(|x| !x.is_finite()) {
        return Err(MultibodyError::NonFinite {
            what: "velocities",
            time: state.time,
        });
    }
    Ok(())
}

/// Accumulates the applied generalised forces into `q` (6 per body: world force
/// at the centre of mass, body-frame torque) including gravity and the
/// gyroscopic term -w x J w. Uses `ws.kin` (must be current).
pub(crate) fn generalized_forces(model: &Model, state: &State, ws: &Workspace, q: &mut [f64]) {
    let g = model.gravity();
    let force_w = |q: &mut [f64], k: usize, f: Vec3, torque_w: Vec3| {
        let tb = ws.kin[k].matrix.transpose() * torque_w;
        for a in 0..3 {
            q[6 * k + a] += f[a];
            q[6 * k + 3 + a] += tb[a];
        }
    };
    for (k, b) in model.bodies().iter().enumerate() {
        let w = state.angular_velocity_b[k];
        let gyro = -w.cross(&(b.inertia_b * w));
        let f = b.mass * g;
        q[6 * k..6 * k + 6].copy_from_slice(&[f.x, f.y, f.z, gyro.x, gyro.y, gyro.z]);
    }
    let t = state.time;
    for force in model.forces() {
        match &force.element {
            ForceElement::PointForce { marker, force_w: f } => {
                let m = model.marker(*marker);
                if let Some(k) = m.body.moving() {
                    let arm = ws.kin[k].matrix * m.position_b;
                    let fv = f(t, state);
                    force_w(q, k, fv, arm.cross(&fv));
                }
            }
            ForceElement::BodyTorque { body, torque_w } => {
                if let Some(k) = body.moving() {
                    force_w(q, k, Vec3::zeros(), torque_w(t, state));
                }
            }
            ForceElement::TorqueBetween {
                body_i,
                body_j,
                torque_w,
            } => {
                let tq = torque_w(t, state);
                if let Some(k) = body_i.moving() {
                    force_w(q, k, Vec3::zeros(), tq);
                }
                if let Some(k) = body_j.moving() {
                    force_w(q, k, Vec3::zeros(), -tq);
                }
            }
            ForceElement::SpringDamper {
                marker_i,
                marker_j,
                stiffness,
                damping,
                free_length,
            } => {
                let mi = state.marker_kin(model, *marker_i);
                let mj = state.marker_kin(model, *marker_j);
                let d = mi.point - mj.point;
                let len = d.norm();
                if len > 0.0 {
                    let u = d / len;
                    let rate = u.dot(&(mi.velocity() - mj.velocity()));
                    let tension = stiffness * (len - free_length) + damping * rate;
                    if let Some(k) = model.marker(*marker_i).body.moving() {
                        force_w(q, k, -tension * u, mi.arm.cross(&(-tension * u)));
                    }
                    if let Some(k) = model.marker(*marker_j).body.moving() {
                        force_w(q, k, tension * u, mj.arm.cross(&(tension * u)));
                    }
                }
            }
        }
    }
}

/// Inverse dynamics at the current state (positions and velocities consistent):
/// solves [M G^T; G 0][nu_dot; lambda] = [Q; gamma], stores the accelerations
/// in `state` and the multipliers in the workspace.
pub fn inverse_dynamics(model: &Model, state: &mut State, ws: &mut Workspace) -> Result<()> {
    ensure_factorized(model, state, ws)?;
    inverse_dynamics_factorized(model, state, ws)
}

/// [`inverse_dynamics`] when the workspace is known to be factorised at `state`.
pub(crate) fn inverse_dynamics_factorized(
    model: &Model,
    state: &mut State,
    ws: &mut Workspace,
) -> Result<()> {
    // Re-evaluate for gamma at the current velocities (positions are unchanged).
    evaluate_rates(model, state, ws);
    let n = ws.pattern.n;
    let mut rhs = std::mem::take(&mut ws.rhs);
    generalized_forces(model, state, ws, &mut rhs[..n]);
    for r in 0..ws.pattern.m {
        rhs[n + r] = ws.row_scale[r] * ws.gamma[r];
    }
    ws.stats.solves += 1;
    ws.solver.solve_in_place(&ws.pattern, &mut rhs);
    ws.rhs = rhs;
    for k in 0..state.velocity_w.len() {
        let d = &ws.rhs[6 * k..6 * k + 6];
        state.acceleration_w[k] = Vec3::new(d[0], d[1], d[2]);
        state.angular_acceleration_b[k] = Vec3::new(d[3], d[4], d[5]);
    }
    for r in 0..ws.pattern.m {
        ws.lambda[r] = ws.row_scale[r] * ws.rhs[n + r];
    }
    if ws.rhs.iter().any(|x| !x.is_finite()) {
        return Err(MultibodyError::NonFinite {
            what: "accelerations and multipliers",
            time: state.time,
        });
    }
    Ok(())
}
